//! The window's Radiosity section driven with egui_kittest: its buttons act on a solution that
//! runs off the UI thread, an edit restarts it, a scene it cannot solve says why in one
//! sentence, and the convergence plot appears once there are steps. Ray-cast form factors
//! throughout (the hemicube's own tests are in tests/radiosity/).

use crate::common;

use std::time::{Duration, Instant};

use crate::common::explorer::{explorer, show_section, show_tab};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shadelab::app::ShadelabApp;
use shadelab::app::radiosity::{JobStatus, Phase};
use shadelab::scene::{FormFactorMethod, RadiosityView, Scene, StopCriterion, load_scene_file};

/// What the section says of radiosity's needs before anyone asks for a solution.
const NEEDS: &str = "Radiosity needs an object whose material emits light (emission above 0, as \
the Cornell box's lamp) and every reflectance (diffuse colour) below 1.";
const CONVERGENCE: &str = "Convergence: unshot light against step (log scale)";
/// What the section says before Start while the view shows radiosity (the Cornell box's does).
const NOT_STARTED: &str =
    "Not started: the radiosity views stay black until you press Start (or Step).";

/// The explorer on `scene`, tall enough for the whole section, with the Radiosity section open.
fn opened(scene: Scene) -> Harness<'static, ShadelabApp> {
    let mut harness = explorer();
    harness.set_size(egui::vec2(1200.0, 2600.0));
    harness.state_mut().state.set_scene(scene);
    harness.run_steps(2);
    show_section(&mut harness, "Radiosity");
    harness.get_by_label("Radiosity").click();
    harness.run_steps(2);
    harness
}

/// The Cornell box, solved by ray cast with few rays (fast, and a real scene), until `stop`.
fn cornell(stop: StopCriterion) -> Scene {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/cornell-box.ron");
    let mut scene = load_scene_file(std::path::Path::new(path)).expect("the Cornell box loads");
    scene.settings.radiosity.method = FormFactorMethod::Raycast;
    scene.settings.radiosity.raycast_samples = 2;
    scene.settings.radiosity.stop = stop;
    scene
}

/// Steps the window until `done` holds; at most 30 s (the worker shoots on its own thread).
fn until(harness: &mut Harness<'_, ShadelabApp>, what: &str, done: impl Fn(&ShadelabApp) -> bool) {
    let began = Instant::now();
    while began.elapsed() < Duration::from_secs(30) {
        harness.step();
        if done(harness.state()) {
            return;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let job = harness.state().radiosity();
    panic!(
        "{what}: not within 30 s ({:?}, {:?})",
        job.status(),
        job.latest().progress
    );
}

fn steps(app: &ShadelabApp) -> u32 {
    app.radiosity().latest().progress.steps
}

fn status(app: &ShadelabApp) -> JobStatus {
    app.radiosity().status()
}

#[test]
fn start_pause_step_and_reset_act_on_the_solution() {
    // With the direct view nothing starts by itself.
    let mut scene = cornell(StopCriterion::Steps(1_000_000));
    scene.settings.radiosity.view = RadiosityView::Direct;
    let mut harness = opened(scene);
    harness.get_by_label("Not started: press Start, or Step for one shot.");
    assert!(
        harness.query_by_label(CONVERGENCE).is_none(),
        "no plot before any step"
    );

    harness.get_by_label("Start").click();
    until(&mut harness, "steps after Start", |app| steps(app) >= 3);
    // Start shows the solution rather than leaving the view on direct lighting.
    assert_eq!(
        harness.state().state.scene.settings.radiosity.view,
        RadiosityView::Radiosity
    );
    harness.run_steps(1);
    harness.get_by_label(CONVERGENCE);
    harness.get_by_label("steps/s");
    let frame = harness
        .state()
        .radiosity()
        .frame()
        .expect("a frame to draw");
    assert!(frame.mesh.patches.len() > 500, "the Cornell box's patches");

    harness.get_by_label("Pause").click();
    until(&mut harness, "paused", |app| {
        status(app) == JobStatus::Working(Phase::Paused)
    });
    let paused_at = steps(harness.state());
    std::thread::sleep(Duration::from_millis(100));
    harness.run_steps(3);
    assert_eq!(steps(harness.state()), paused_at, "shots while paused");
    harness.get_by_label("Paused.");

    harness.get_by_label("Step").click();
    until(&mut harness, "one step", |app| steps(app) > paused_at);
    std::thread::sleep(Duration::from_millis(100));
    harness.run_steps(3);
    assert_eq!(
        steps(harness.state()),
        paused_at + 1,
        "Step shoots exactly once"
    );

    harness.get_by_label("Reset").click();
    harness.run_steps(2);
    assert_eq!(status(harness.state()), JobStatus::Idle);
    assert_eq!(steps(harness.state()), 0);
    assert!(harness.state().radiosity().frame().is_none());
    harness.get_by_label(NOT_STARTED);
}

/// Opening a scene whose view shows the solution starts it, so the view is not left black;
/// Reset leaves it stopped.
#[test]
fn a_scene_opened_in_a_radiosity_view_starts_solving() {
    let mut harness = opened(cornell(StopCriterion::Steps(1_000_000)));
    until(&mut harness, "steps without pressing Start", |app| {
        steps(app) >= 2
    });
    harness.get_by_label("Reset").click();
    harness.run_steps(3);
    assert_eq!(status(harness.state()), JobStatus::Idle);
    harness.get_by_label(NOT_STARTED);
}

#[test]
fn an_edit_restarts_the_solution_and_a_camera_move_does_not() {
    let mut harness = opened(cornell(StopCriterion::Steps(4)));
    harness.get_by_label("Start").click();
    until(&mut harness, "the first solution", |app| {
        status(app) == JobStatus::Working(Phase::Met)
    });
    harness.get_by_label("Done: the stop criterion is met.");
    assert_eq!(harness.state().radiosity().started(), 1);

    harness.state_mut().state.scene.camera.position.x += 0.5;
    harness.run_steps(30);
    assert_eq!(
        harness.state().radiosity().started(),
        1,
        "a camera move restarted it"
    );
    assert_eq!(steps(harness.state()), 4);

    // The selected object's patch subdivision, through its slider in the Object section.
    let patches = |app: &ShadelabApp| app.radiosity().latest().progress.patches;
    let before = patches(harness.state());
    let selected = harness.state().state.selected_object;
    let n = harness.state().state.scene.objects[selected].patch_subdivision;
    show_section(&mut harness, "Object");
    harness
        .get_by_role_and_label(Role::Slider, "radiosity patches N")
        .set_value_accesskit(f64::from(n + 1));
    // The frame after the edit sees it.
    harness.run_steps(2);
    assert_eq!(status(harness.state()), JobStatus::Restarting);
    // Back to the tab with the Radiosity section, before the restart settles.
    show_tab(&mut harness, "Compare");
    harness.get_by_label("The scene changed: the solution restarts.");
    until(&mut harness, "the restarted solution", |app| {
        status(app) == JobStatus::Working(Phase::Met)
    });
    assert_eq!(harness.state().radiosity().started(), 2);
    assert!(
        patches(harness.state()) > before,
        "more patches after the edit"
    );
    assert_eq!(steps(harness.state()), 4, "it ran again, as it was running");
}

#[test]
fn a_scene_with_no_emitter_says_so_in_one_sentence() {
    let mut scene = Scene::default();
    scene.settings.radiosity.method = FormFactorMethod::Raycast;
    // Pearl reflects all of one colour, which the solver refuses first.
    scene.objects[0].material.diffuse = glam::Vec3::splat(0.5);
    let mut harness = opened(scene);
    harness.get_by_label("Start").click();
    until(&mut harness, "the error", |app| {
        status(app) == JobStatus::Working(Phase::Failed)
    });
    harness.run_steps(1);
    let error = harness
        .state()
        .radiosity()
        .latest()
        .error
        .clone()
        .expect("an error");
    assert!(
        error.starts_with("Nothing in the scene emits light"),
        "{error}"
    );
    assert!(
        error.ends_with('.') && !error.contains(". "),
        "one sentence: {error}"
    );
    harness.get_by_label(&error);
    assert_eq!(
        harness.state().state.scene.objects.len(),
        1,
        "the scene is left alone"
    );
}

#[test]
fn the_section_writes_the_method_view_and_stop_criterion() {
    let mut harness = opened(Scene::default());
    harness.get_by_label("form factors").click();
    harness.run_steps(2);
    harness.get_by_label("Ray cast (CPU)").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "rays per patch")
        .set_value_accesskit(32.0);
    harness.run_steps(2);
    harness.get_by_label("after").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "steps")
        .set_value_accesskit(250.0);
    harness.run_steps(2);
    let r = &harness.state().state.scene.settings.radiosity;
    assert_eq!(r.method, FormFactorMethod::Raycast);
    assert_eq!(r.raycast_samples, 32);
    assert_eq!(r.stop, StopCriterion::Steps(250));
    // Back to the hemicube: its resolution combo offers the powers of two.
    harness.get_by_label("form factors").click();
    harness.run_steps(2);
    harness.get_by_label("Hemicube (GPU)").click();
    harness.run_steps(2);
    harness.get_by_label("hemicube resolution").click();
    harness.run_steps(2);
    harness.get_by_label("64 × 64").click();
    harness.run_steps(2);
    assert_eq!(
        harness
            .state()
            .state
            .scene
            .settings
            .radiosity
            .hemicube_resolution,
        64
    );
    // Last, as it starts the solution (which fails here: nothing emits) and the error line
    // moves what is below it.
    harness.get_by_label("view").click();
    harness.run_steps(2);
    harness.get_by_label("Patches (flat)").click();
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.settings.radiosity.view,
        RadiosityView::Patches
    );
}

#[test]
fn a_finished_solution_lets_the_window_go_idle() {
    // Few steps per run, so that a window that keeps asking for frames fails `try_run`.
    let builder = Harness::builder()
        .with_step_dt(1.0 / 60.0)
        .with_max_steps(6)
        .wgpu();
    let options = shadelab::app::AppOptions {
        reset: true,
        ..Default::default()
    };
    let mut harness = common::explorer::explorer_on(builder, options);
    harness.set_size(egui::vec2(1200.0, 2600.0));
    harness
        .state_mut()
        .state
        .set_scene(cornell(StopCriterion::Steps(3)));
    harness.run_steps(2);
    show_section(&mut harness, "Radiosity");
    harness.get_by_label("Radiosity").click();
    harness.run_steps(2);
    harness.get_by_label("Start").click();
    until(&mut harness, "the solution", |app| {
        status(app) == JobStatus::Working(Phase::Met)
    });
    // The worker's last publication asks for one frame; after it, none.
    harness.run_steps(2);
    if let Err(e) = harness.try_run() {
        panic!("a finished solution keeps the window repainting: {e}");
    }
}

/// Pixels of the viewport brighter than a dark grey.
fn lit_pixels(harness: &mut Harness<'_, ShadelabApp>) -> usize {
    let rect = harness.state().viewport_rect();
    let image = harness.render().expect("the window renders");
    let (x0, y0) = (rect.left().max(0.0) as u32, rect.top().max(0.0) as u32);
    let (x1, y1) = (
        (rect.right() as u32).min(image.width()),
        (rect.bottom() as u32).min(image.height()),
    );
    let mut lit = 0;
    for y in y0..y1 {
        for x in x0..x1 {
            let p = image.get_pixel(x, y).0;
            if u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]) > 90 {
                lit += 1;
            }
        }
    }
    lit
}

#[test]
fn the_view_draws_the_solution_the_job_publishes() {
    let mut harness = opened(cornell(StopCriterion::Steps(20)));
    // Opening it started a solution (auto-start): Reset stops and forgets it, so "before" is
    // measured with none, whatever the worker managed meanwhile.
    harness.get_by_label("Reset").click();
    harness.run_steps(3);
    assert!(harness.state().radiosity().frame().is_none());
    // "Radiosity only" with no solution yet: black, but for the selection's outline and gizmo.
    let before = lit_pixels(&mut harness);
    harness.get_by_label("Start").click();
    until(&mut harness, "the solution", |app| {
        status(app) == JobStatus::Working(Phase::Met)
    });
    harness.run_steps(2);
    let after = lit_pixels(&mut harness);
    let area = harness.state().viewport_rect().area() as usize;
    assert!(
        after > before + area / 4,
        "the solved box lights {after} pixels, {before} before, of {area}"
    );
}

#[test]
fn the_hemicube_solves_on_the_windows_own_device() {
    let mut scene = cornell(StopCriterion::Steps(5));
    scene.settings.radiosity.method = FormFactorMethod::Hemicube;
    scene.settings.radiosity.hemicube_resolution = 64;
    let mut harness = opened(scene);
    harness.get_by_label("Start").click();
    until(&mut harness, "the hemicube's solution", |app| {
        matches!(status(app), JobStatus::Working(Phase::Met | Phase::Failed))
    });
    let latest = harness.state().radiosity().latest();
    assert_eq!(latest.error, None);
    assert_eq!(latest.progress.steps, 5);
    assert!(latest.progress.unshot_fraction < 1.0);
}

/// Every text drawn in the last frame in `colour` (a `colored_label`'s, say).
fn texts_in(harness: &Harness<'_, ShadelabApp>, colour: egui::Color32) -> Vec<String> {
    fn walk(shape: &egui::Shape, colour: egui::Color32, found: &mut Vec<String>) {
        match shape {
            egui::Shape::Vec(shapes) => shapes.iter().for_each(|s| walk(s, colour, found)),
            egui::Shape::Text(text) => {
                let job = &text.galley.job;
                let coloured = text.override_text_color == Some(colour)
                    || job.sections.iter().any(|s| s.format.color == colour);
                if coloured {
                    found.push(job.text.clone());
                }
            }
            _ => {}
        }
    }
    let mut found = Vec::new();
    for clipped in &harness.output().shapes {
        walk(&clipped.shape, colour, &mut found);
    }
    found
}

/// Issue 23: after the Cornell box's solution (its radiosity view starts it), opening a scene
/// made for local lighting restarts the solution, which cannot solve there. Until the user
/// presses Start the section says, in its ordinary colour, what radiosity needs and what this
/// scene lacks (objects numbered from 1, as a person counts them); after Start it is an error.
#[test]
fn an_ordinary_scene_shows_what_radiosity_needs_not_an_error_until_start() {
    let mut harness = opened(cornell(StopCriterion::Steps(1_000_000)));
    until(&mut harness, "the box's first steps", |app| steps(app) > 0);
    let error_colour = harness.ctx.global_style().visuals.error_fg_color;
    let thesis = "Object 1 (\"pearl cube\") reflects 1 of the light";
    let examples = [
        (None, thesis),
        (
            Some("gouraud-vs-phong.ron"),
            "Nothing in the scene emits light",
        ),
    ];
    for (example, why) in examples {
        match example {
            None => harness.state_mut().new_scene(),
            Some(name) => harness.state_mut().open_example(name),
        }
        until(&mut harness, "the restart to fail", |app| {
            status(app) == JobStatus::Working(Phase::Failed)
        });
        harness.run_steps(2);
        harness.get_by_label(NEEDS);
        let error = harness.state().radiosity().latest().error.clone();
        let error = error.expect("the restart's failure");
        assert!(error.starts_with(why), "{example:?}: {error}");
        harness.get_by_label(&format!("This scene: {error}"));
        let red = texts_in(&harness, error_colour);
        assert!(
            red.is_empty(),
            "{example:?} before Start: error-coloured {red:?}"
        );
    }
    harness.get_by_label("Start").click();
    until(&mut harness, "Start's failure", |app| {
        app.radiosity().asked() && status(app) == JobStatus::Working(Phase::Failed)
    });
    harness.run_steps(2);
    let red = texts_in(&harness, error_colour);
    assert!(
        red.iter()
            .any(|t| t.starts_with("Nothing in the scene emits light")),
        "after Start the failure is an error: {red:?}"
    );
}
