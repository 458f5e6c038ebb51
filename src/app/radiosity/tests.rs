//! The job's commands, restarts and errors, with a stand-in form-factor source (these test the
//! window's threading, not form factors: `tests/radiosity/` tests the real sources).

use super::*;
use crate::scene::StopCriterion;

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
) -> Result<Box<dyn FormFactors>, RadiosityError> {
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
    let scene = glowing(StopCriterion::Steps(5));
    let mut job = RadiosityJob::new(uniform, None, None);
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
    let scene = glowing(StopCriterion::Steps(100_000));
    let mut job = RadiosityJob::new(uniform, None, None);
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
    let mut scene = glowing(StopCriterion::Steps(3));
    let mut job = RadiosityJob::new(uniform, None, None);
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
    let mut scene = glowing(StopCriterion::Steps(2));
    let mut job = RadiosityJob::new(uniform, None, None);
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
    let mut scene = glowing(StopCriterion::Steps(2));
    scene.objects[0].material.emission = Vec3::ZERO;
    let mut job = RadiosityJob::new(uniform, None, None);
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
    let mut scene = glowing(StopCriterion::Steps(2));
    scene.settings.radiosity.method = FormFactorMethod::Hemicube;
    let mut job = RadiosityJob::new(form_factors, None, None);
    job.command(UserCommand::Start, &scene);
    until(&mut job, &scene, 0.0, |j| {
        j.status() == JobStatus::Working(Phase::Failed)
    });
    let error = job.latest().error.clone().expect("an error");
    assert!(error.contains("choose Ray cast"), "{error}");
}
