//! The job's commands, restarts and errors, with a stand-in form-factor source (these test the
//! window's threading, not form factors: `tests/radiosity/` tests the real sources), each on a
//! thread and in the browser's slices; then the sliced solution against the threaded one.

use super::*;
use crate::platform::runner::Limit;
use crate::scene::StopCriterion;

/// Each test of the job runs on a thread and in slices of 5 work units (run natively, the
/// browser's code path).
const RUNNERS: [Runner; 2] = [Runner::Thread, Runner::Sliced(Limit::Units(5))];

/// Every patch sees every other in proportion to its area, as in a closed box seen from its
/// centre: rows sum to 1, and reciprocity holds.
struct Uniform {
    mesh: Arc<PatchMesh>,
    total_area: f32,
}

impl FormFactors for Uniform {
    fn row(&mut self, shooter: usize, out: &mut [f32]) -> Result<(), RadiosityError> {
        let others = self.total_area - self.mesh.patches[shooter].area;
        for (j, p) in self.mesh.patches.iter().enumerate() {
            if j != shooter {
                out[j] = p.area / others;
            }
        }
        // Slow enough that a test can see a run in progress.
        std::thread::sleep(std::time::Duration::from_millis(1));
        Ok(())
    }

    fn method(&self) -> FormFactorMethod {
        FormFactorMethod::Raycast
    }
}

fn uniform(
    _request: &FormFactorRequest,
    mesh: Arc<PatchMesh>,
) -> Result<Box<dyn FormFactors + Send>, RadiosityError> {
    let total_area = mesh.patches.iter().map(|p| p.area).sum();
    Ok(Box::new(Uniform { mesh, total_area }))
}

/// The default cube, glowing, solved by ray cast until `stop`.
fn glowing(stop: StopCriterion) -> Scene {
    let mut scene = Scene::default();
    scene.objects[0].material.emission = Vec3::splat(1.0);
    scene.objects[0].material.diffuse = Vec3::splat(0.5);
    scene.objects[0].patch_subdivision = 2;
    scene.settings.radiosity.method = FormFactorMethod::Raycast;
    scene.settings.radiosity.stop = stop;
    scene
}

/// Updates the job (its clock at `now`) until `done` holds, for at most 5 s.
fn until(job: &mut RadiosityJob, scene: &Scene, now: f64, done: impl Fn(&RadiosityJob) -> bool) {
    for _ in 0..5000 {
        job.update(scene, now);
        if done(job) {
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    panic!("timed out: {:?}, {:?}", job.status(), job.latest().progress);
}

fn steps(job: &RadiosityJob) -> u32 {
    job.latest().progress.steps
}

#[test]
fn start_shoots_until_the_stop_criterion_then_reset_forgets_it() {
    for runner in RUNNERS {
        start_shoots_until_the_stop_criterion_then_reset_forgets_it_on(runner);
    }
}

fn start_shoots_until_the_stop_criterion_then_reset_forgets_it_on(runner: Runner) {
    let scene = glowing(StopCriterion::Steps(5));
    let mut job = RadiosityJob::new(uniform, None, None).with_runner(runner);
    job.update(&scene, 0.0);
    assert_eq!(job.status(), JobStatus::Idle);
    assert!(job.frame().is_none(), "nothing solved before Start");
    job.command(UserCommand::Start, &scene);
    until(&mut job, &scene, 0.0, |j| {
        j.status() == JobStatus::Working(Phase::Met)
    });
    let latest = job.latest();
    assert_eq!(latest.progress.steps, 5);
    // A cube of 6 faces at 2×2 patches each.
    assert_eq!(latest.progress.patches, 24);
    assert!(latest.progress.unshot_fraction < 1.0);
    assert!(latest.progress.shot_share > 0.0 && latest.progress.shot_share < 1.0);
    assert_eq!(latest.convergence.len(), 6, "step 0 and one point per shot");
    let frame = job.frame().expect("a frame");
    assert_eq!(frame.solution.steps, 5);
    assert_eq!(frame.solution.revision, frame.mesh.revision);
    job.command(UserCommand::Reset, &scene);
    job.update(&scene, 1.0);
    assert_eq!(job.status(), JobStatus::Idle);
    assert!(job.frame().is_none());
    assert_eq!(steps(&job), 0);
}

#[test]
fn step_shoots_exactly_once_and_pause_stops_a_run() {
    for runner in RUNNERS {
        step_shoots_exactly_once_and_pause_stops_a_run_on(runner);
    }
}

fn step_shoots_exactly_once_and_pause_stops_a_run_on(runner: Runner) {
    let scene = glowing(StopCriterion::Steps(100_000));
    let mut job = RadiosityJob::new(uniform, None, None).with_runner(runner);
    job.command(UserCommand::Step, &scene);
    until(&mut job, &scene, 0.0, |j| steps(j) == 1);
    // The worker is idle after its one shot: nothing more comes.
    std::thread::sleep(std::time::Duration::from_millis(30));
    job.update(&scene, 0.0);
    assert_eq!(steps(&job), 1);
    assert_eq!(job.status(), JobStatus::Working(Phase::Paused));
    job.command(UserCommand::Step, &scene);
    until(&mut job, &scene, 0.0, |j| steps(j) == 2);

    job.command(UserCommand::Start, &scene);
    until(&mut job, &scene, 0.0, |j| steps(j) > 5);
    job.command(UserCommand::Pause, &scene);
    until(&mut job, &scene, 0.0, |j| {
        j.status() == JobStatus::Working(Phase::Paused)
    });
    let paused_at = steps(&job);
    std::thread::sleep(std::time::Duration::from_millis(30));
    job.update(&scene, 0.0);
    assert_eq!(steps(&job), paused_at, "no shots while paused");
}

#[test]
fn an_edit_restarts_the_solution_but_the_camera_and_view_do_not() {
    for runner in RUNNERS {
        an_edit_restarts_the_solution_but_the_camera_and_view_do_not_on(runner);
    }
}

fn an_edit_restarts_the_solution_but_the_camera_and_view_do_not_on(runner: Runner) {
    let mut scene = glowing(StopCriterion::Steps(3));
    let mut job = RadiosityJob::new(uniform, None, None).with_runner(runner);
    job.command(UserCommand::Start, &scene);
    until(&mut job, &scene, 0.0, |j| steps(j) == 3);
    let first = job.frame().expect("solved").mesh.revision;

    scene.camera.position += Vec3::X;
    scene.settings.radiosity.view = crate::scene::RadiosityView::Radiosity;
    scene.lights.clear();
    job.update(&scene, 1.0);
    assert_eq!(job.started(), 1, "not restarted");
    assert_eq!(steps(&job), 3);

    scene.objects[0].transform.translation.y += 0.5;
    job.update(&scene, 2.0);
    assert_eq!(job.status(), JobStatus::Restarting);
    assert!(
        job.frame().is_none(),
        "the old solution is of another scene"
    );
    // Not before the edit has settled.
    job.update(&scene, 2.0 + SETTLE_S * 0.5);
    assert_eq!(job.started(), 1);
    until(&mut job, &scene, 2.0 + SETTLE_S, |j| {
        j.status() == JobStatus::Working(Phase::Met)
    });
    assert_eq!(job.started(), 2);
    let frame = job.frame().expect("solved again");
    assert_ne!(frame.mesh.revision, first);
    assert_eq!(frame.solution.steps, 3, "ran again, as it was running");
}

#[test]
fn raising_the_stop_criterion_goes_on_without_restarting() {
    for runner in RUNNERS {
        raising_the_stop_criterion_goes_on_without_restarting_on(runner);
    }
}

fn raising_the_stop_criterion_goes_on_without_restarting_on(runner: Runner) {
    let mut scene = glowing(StopCriterion::Steps(2));
    let mut job = RadiosityJob::new(uniform, None, None).with_runner(runner);
    job.command(UserCommand::Start, &scene);
    until(&mut job, &scene, 0.0, |j| {
        j.status() == JobStatus::Working(Phase::Met)
    });
    scene.settings.radiosity.stop = StopCriterion::Steps(4);
    until(&mut job, &scene, 0.0, |j| {
        steps(j) == 4 && j.status() == JobStatus::Working(Phase::Met)
    });
    assert_eq!(job.started(), 1);
}

#[test]
fn a_scene_without_an_emitter_fails_with_one_sentence() {
    for runner in RUNNERS {
        a_scene_without_an_emitter_fails_with_one_sentence_on(runner);
    }
}

fn a_scene_without_an_emitter_fails_with_one_sentence_on(runner: Runner) {
    let mut scene = glowing(StopCriterion::Steps(2));
    scene.objects[0].material.emission = Vec3::ZERO;
    let mut job = RadiosityJob::new(uniform, None, None).with_runner(runner);
    job.command(UserCommand::Start, &scene);
    until(&mut job, &scene, 0.0, |j| {
        j.status() == JobStatus::Working(Phase::Failed)
    });
    let error = job.latest().error.clone().expect("an error");
    assert!(
        error.starts_with("Nothing in the scene emits light"),
        "{error}"
    );
    assert_eq!(error.matches(". ").count(), 0, "one sentence: {error}");
    assert!(error.ends_with('.'));
    // Giving it emission restarts it, and it runs.
    scene.objects[0].material.emission = Vec3::ONE;
    job.update(&scene, 1.0);
    until(&mut job, &scene, 2.0, |j| steps(j) == 2);
}

#[test]
fn the_hemicube_without_a_gpu_says_so() {
    for runner in RUNNERS {
        the_hemicube_without_a_gpu_says_so_on(runner);
    }
}

fn the_hemicube_without_a_gpu_says_so_on(runner: Runner) {
    let mut scene = glowing(StopCriterion::Steps(2));
    scene.settings.radiosity.method = FormFactorMethod::Hemicube;
    let mut job = RadiosityJob::new(form_factors, None, None).with_runner(runner);
    job.command(UserCommand::Start, &scene);
    until(&mut job, &scene, 0.0, |j| {
        j.status() == JobStatus::Working(Phase::Failed)
    });
    let error = job.latest().error.clone().expect("an error");
    assert!(error.contains("choose Ray cast"), "{error}");
}

/// The Cornell box at 3×3 patches a wall, ray cast: a solution run in slices (the browser's
/// way, here with budgets of 7 receiving patches, so every row spans several slices) is the
/// threaded one, bit for bit: the same shooters, and each form factor is computed alone,
/// whichever thread or slice computes it.
#[test]
fn a_sliced_solution_is_the_threaded_solution() {
    let mut scene = crate::app::examples::load("cornell-box.ron").expect("the example");
    for object in &mut scene.objects {
        object.patch_subdivision = 3;
    }
    scene.settings.radiosity.method = FormFactorMethod::Raycast;
    scene.settings.radiosity.raycast_samples = 4;
    scene.settings.radiosity.stop = StopCriterion::Steps(12);
    let solve = |runner: Runner| {
        let mut job = RadiosityJob::new(form_factors, None, None).with_runner(runner);
        job.command(UserCommand::Start, &scene);
        until(&mut job, &scene, 0.0, |j| {
            j.status() == JobStatus::Working(Phase::Met)
        });
        let frame = job.frame().expect("solved").clone();
        (frame, job.slice_stats())
    };
    let (threaded, _) = solve(Runner::Thread);
    let (sliced, stats) = solve(Runner::Sliced(Limit::Units(7)));
    assert_eq!(threaded.solution.steps, 12);
    assert_eq!(sliced.solution.steps, 12);
    assert_eq!(sliced.solution.radiosity, threaded.solution.radiosity);
    assert_eq!(sliced.solution.direct, threaded.solution.direct);
    assert_eq!(
        sliced.solution.unshot_fraction,
        threaded.solution.unshot_fraction
    );
    // Light went round: the shots reached patches that do not emit.
    let lit = sliced
        .solution
        .radiosity
        .iter()
        .filter(|b| b.max_element() > 0.0)
        .count();
    assert!(lit > sliced.mesh.patches.len() / 2, "{lit} patches lit");
    assert!(
        stats.max_units <= 7,
        "a slice spent {} units",
        stats.max_units
    );
    // The scene's check, a unit per object cut, solver and source, a unit per receiver of
    // each of the 12 rows, and the BVH of the box's few hundred triangles (sorted some six
    // times over: a unit or two).
    let n = sliced.mesh.patches.len() as u64;
    let objects = scene.objects.len() as u64;
    let bvh = stats.total_units - (3 + objects + 12 * n);
    assert!((1..=2).contains(&bvh), "{stats:?}, {n} patches");
    assert!(stats.slices >= stats.total_units / 7, "{stats:?}");
}

/// In slices, Pause stops shooting within the row being filled, Step finishes exactly one
/// shot, and a scene change drops the sliced job (a new one starts, from nothing).
#[test]
fn a_sliced_run_pauses_steps_and_is_cancelled_by_an_edit() {
    let mut scene = crate::app::examples::load("cornell-box.ron").expect("the example");
    for object in &mut scene.objects {
        object.patch_subdivision = 3;
    }
    scene.settings.radiosity.method = FormFactorMethod::Raycast;
    scene.settings.radiosity.raycast_samples = 1;
    scene.settings.radiosity.stop = StopCriterion::Steps(100_000);
    let runner = Runner::Sliced(Limit::Units(4));
    let mut job = RadiosityJob::new(form_factors, None, None).with_runner(runner);
    job.command(UserCommand::Step, &scene);
    assert_eq!(job.wake_in(0.0), Some(0.0), "a slice is asked for at once");
    until(&mut job, &scene, 0.0, |j| steps(j) == 1);
    for _ in 0..50 {
        job.update(&scene, 0.0);
    }
    assert_eq!(steps(&job), 1, "one step, then idle");
    assert_eq!(job.status(), JobStatus::Working(Phase::Paused));
    assert_eq!(job.wake_in(0.0), None, "idle: no frames asked for");

    job.command(UserCommand::Start, &scene);
    until(&mut job, &scene, 0.0, |j| steps(j) >= 3);
    job.command(UserCommand::Pause, &scene);
    let units = job.slice_stats().total_units;
    for _ in 0..50 {
        job.update(&scene, 0.0);
    }
    assert_eq!(job.slice_stats().total_units, units, "no work while paused");
    let paused_at = steps(&job);
    job.command(UserCommand::Step, &scene);
    until(&mut job, &scene, 0.0, |j| steps(j) == paused_at + 1);
    assert!(job.latest().progress.steps_per_second > 0.0);

    let started = job.started();
    scene.objects[0].material.diffuse *= 0.5;
    job.update(&scene, 1.0);
    assert_eq!(job.status(), JobStatus::Restarting);
    assert_eq!(job.slice_stats(), Default::default(), "the old job is gone");
    job.update(&scene, 1.0 + SETTLE_S);
    assert_eq!(job.started(), started + 1);
}
