//! The traced side's scheduling (with a fake trace) and the real trace's slices.

use super::*;
use crate::platform::runner::Limit;

/// A "trace" of 20 units of 1 ms, checking for cancellation, then filling the image with
/// the scene's light count.
struct Fake {
    key: TraceKey,
    left: u32,
}

impl Trace for Fake {
    fn advance(&mut self, control: &TraceControl, budget: &mut Budget) -> Option<RgbaImage> {
        while self.left > 0 && budget.left() {
            if control.cancelled() {
                return None;
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
            self.left -= 1;
            budget.spend(1);
        }
        let v = self.key.scene.lights.len() as u8;
        let [w, h] = self.key.size;
        (self.left == 0).then(|| RgbaImage::from_pixel(w, h, image::Rgba([v, v, v, 255])))
    }
}

fn fake(key: TraceKey) -> Box<dyn Trace> {
    Box::new(Fake { key, left: 20 })
}

/// Each test runs on a thread and in the browser's slices (3 units each).
const RUNNERS: [Runner; 2] = [Runner::Thread, Runner::Sliced(Limit::Units(3))];

fn wait_until(traced: &mut TracedReference, key: &TraceKey, now: f64) -> TracedImage {
    for _ in 0..5000 {
        if let Some(image) = traced.request(key.clone(), now)
            && traced.status() == TraceStatus::Done
        {
            return image;
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    panic!("the trace did not finish: {:?}", traced.status());
}

#[test]
fn waits_for_the_view_to_settle_then_traces_once_and_keeps_the_image() {
    for runner in RUNNERS {
        waits_for_the_view_to_settle_then_traces_once_and_keeps_the_image_on(runner);
    }
}

fn waits_for_the_view_to_settle_then_traces_once_and_keeps_the_image_on(runner: Runner) {
    let mut traced = TracedReference::new(fake).with_runner(runner);
    let key = TraceKey {
        scene: Scene::default(),
        size: [4, 3],
    };
    assert!(traced.request(key.clone(), 0.0).is_none());
    assert_eq!(traced.status(), TraceStatus::Waiting, "not settled yet");
    assert!(traced.running.is_none());
    let image = wait_until(&mut traced, &key, SETTLE_S);
    assert_eq!(image.generation, 1);
    assert_eq!(image.image.dimensions(), (4, 3));
    assert_eq!(image.image.get_pixel(0, 0).0[0], 1, "one light");
    // Asked again for the same view: the same image, nothing started.
    let again = traced.request(key.clone(), 5.0).expect("kept");
    assert_eq!(again.generation, 1);
    assert!(traced.running.is_none());
    // A camera move keeps showing the old image until its own is done.
    let mut moved = key.clone();
    moved.scene.camera.position.x += 1.0;
    let shown = traced
        .request(moved.clone(), 6.0)
        .expect("the last view's image");
    assert_eq!(shown.generation, 1);
    let image = wait_until(&mut traced, &moved, 7.0);
    assert_eq!(image.generation, 2);
}

#[test]
fn another_scene_never_shows_the_image_traced_for_the_old_one() {
    for runner in RUNNERS {
        another_scene_never_shows_the_image_traced_for_the_old_one_on(runner);
    }
}

fn another_scene_never_shows_the_image_traced_for_the_old_one_on(runner: Runner) {
    let mut traced = TracedReference::new(fake).with_runner(runner);
    let old = TraceKey {
        scene: Scene::default(),
        size: [4, 3],
    };
    traced.request(old.clone(), 0.0);
    wait_until(&mut traced, &old, SETTLE_S);
    // Another scene (a sphere beside the cube, two lights): nothing to show while it
    // waits, settles and traces.
    let mut other = old.clone();
    let mut sphere = other.scene.objects[0].clone();
    sphere.mesh = crate::scene::MeshKind::Sphere {
        segments: 8,
        rings: 6,
    };
    other.scene.objects.push(sphere);
    other.scene.lights.push(Default::default());
    let mut now = 10.0;
    let image = loop {
        let shown = traced.request(other.clone(), now);
        if traced.status() == TraceStatus::Done {
            break shown.expect("its own image");
        }
        assert!(
            shown.is_none(),
            "B showed the old scene's image at {:?}",
            traced.status()
        );
        now += 0.01;
        std::thread::sleep(std::time::Duration::from_millis(1));
    };
    assert_eq!(
        image.image.get_pixel(0, 0).0[0],
        2,
        "traced of the new scene"
    );
    // Back to the first scene: its image was replaced, so again nothing until traced.
    assert!(traced.request(old.clone(), now).is_none());
}

#[test]
fn an_edit_shows_the_image_before_it_until_its_own_is_traced() {
    for runner in RUNNERS {
        an_edit_shows_the_image_before_it_until_its_own_is_traced_on(runner);
    }
}

fn an_edit_shows_the_image_before_it_until_its_own_is_traced_on(runner: Runner) {
    let mut traced = TracedReference::new(fake).with_runner(runner);
    let key = TraceKey {
        scene: Scene::default(),
        size: [4, 3],
    };
    traced.request(key.clone(), 0.0);
    wait_until(&mut traced, &key, SETTLE_S);
    // A second light and a new material: the same objects, so the old image stays up.
    let mut edited = key.clone();
    edited.scene.lights.push(Default::default());
    edited.scene.objects[0].material.shininess *= 2.0;
    let shown = traced
        .request(edited.clone(), 10.0)
        .expect("the image before the edit");
    assert_eq!(shown.generation, 1);
    assert_ne!(
        traced.status(),
        TraceStatus::Done,
        "the edit is not traced yet"
    );
    let image = wait_until(&mut traced, &edited, 10.0 + SETTLE_S);
    assert_eq!(image.generation, 2);
    assert_eq!(
        image.image.get_pixel(0, 0).0[0],
        2,
        "traced with both lights"
    );
}

/// The browser's slices trace the image the threads do, pixel for pixel, with shadows and
/// AO on, and no slice does more than its budget.
#[test]
fn a_sliced_trace_is_the_threaded_trace() {
    let mut scene = Scene::default();
    scene.settings.shadows.technique = ShadowTechnique::Map;
    scene.settings.ambient_occlusion.technique = AoTechnique::Ssao;
    let key = TraceKey {
        scene,
        size: [24, 18],
    };
    let trace = |runner: Runner| {
        let (image, _, stats) = run_trace(&key, runner);
        (image, stats)
    };
    let (threaded, _) = trace(Runner::Thread);
    let (sliced, stats) = trace(Runner::Sliced(Limit::Units(40)));
    assert_eq!(sliced.as_raw(), threaded.as_raw());
    assert!(stats.max_units <= 40, "{stats:?}");
    // The world meshes, the BVH of the cube's 12 triangles (a unit), then 24 × 18 pixels.
    assert_eq!(stats.total_units, 2 + 24 * 18);
    let background = *sliced.get_pixel(0, 0);
    let cube = sliced.pixels().filter(|&&p| p != background).count();
    assert!(cube > 20, "{cube} pixels of the cube");
}

/// `key`'s real trace on `runner`: its image, note and the runner's statistics.
fn run_trace(
    key: &TraceKey,
    runner: Runner,
) -> (RgbaImage, TraceNote, crate::platform::runner::SliceStats) {
    let result = Arc::new(Mutex::new(None));
    let job = TraceTask {
        trace: trace_view(key.clone()),
        control: Arc::new(TraceControl::default()),
        result: result.clone(),
    };
    let mut task = Task::start(runner, "test-trace", job).expect("started");
    for _ in 0..1_000_000 {
        task.poll();
        if task.finished() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_micros(100));
    }
    let (image, note) = result.lock().expect("result").take().expect("traced");
    (image, note, task.stats())
}

/// With an environment on (the procedural sky) and every light off, the traced side is lit
/// by the environment alone: without it the cube is black; with it the cube's pixels are lit
/// and bluish-white from the sky above, the note gives the samples and a small noise, and the
/// browser's slices trace the same image, a pixel's environment samples counted as units.
#[test]
fn the_traced_side_shows_the_environments_light() {
    let mut scene = Scene::default();
    for light in &mut scene.lights {
        light.enabled = false;
    }
    for object in &mut scene.objects {
        object.material.ambient = glam::Vec3::ZERO;
        object.material.emission = glam::Vec3::ZERO;
    }
    scene.settings.background = glam::Vec3::ZERO;
    let dark = TraceKey {
        scene: scene.clone(),
        size: [24, 18],
    };
    let (unlit, note, _) = run_trace(&dark, Runner::Thread);
    assert_eq!(note, TraceNote::NoEnvironment);
    assert!(
        unlit.pixels().all(|p| p.0[..3] == [0, 0, 0]),
        "no light, no picture"
    );
    let mut lit = dark.clone();
    lit.scene.settings.environment.source = crate::scene::EnvironmentSource::Sky;
    let (image, note, _) = run_trace(&lit, Runner::Thread);
    let covered = image.pixels().filter(|p| p.0[..3] != [0, 0, 0]).count();
    assert!(covered > 20, "{covered} pixels lit by the sky");
    match note {
        TraceNote::Environment { samples, sigma } => {
            assert_eq!(samples, WINDOW_ENVIRONMENT_SAMPLES);
            assert!(sigma > 0.0 && sigma < 0.05, "noise σ {sigma}");
        }
        other => panic!("{other:?}"),
    }
    let (sliced, _, stats) = run_trace(&lit, Runner::Sliced(Limit::Units(2000)));
    assert_eq!(sliced.as_raw(), image.as_raw());
    // Each covered pixel costs 1 + its samples: a slice holds only a few.
    assert!(
        stats.total_units > 20 * u64::from(WINDOW_ENVIRONMENT_SAMPLES),
        "{stats:?}"
    );
}
