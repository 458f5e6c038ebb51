//! The split view's "traced reference" side: the CPU ray tracer's image of the current view
//! (shadows and AO traced), made beside the frame so the window never waits for it: on a
//! worker thread, or a few pixels per frame where there are no threads (a browser;
//! [`crate::platform::runner`]).
//!
//! At most one trace runs. A new view (any scene edit, camera move or resize) cancels it and,
//! once the view has held still for [`SETTLE_S`], starts the next: dragging the camera does
//! not start a trace per frame. The latest finished image is kept (one), with a generation
//! number so the viewport uploads it once. It is shown only while the scene is the one it was
//! traced of, the camera aside (a drag shows the last view until the next is traced): another
//! scene, or an edit, shows B cleared to the background with the progress, never a picture of
//! what the scene no longer is.

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex};

use image::RgbaImage;

use crate::platform::runner::{Budget, Job, Next, Runner, Task};
use crate::scene::{AoTechnique, Scene, ShadowTechnique};
use crate::shading::reference::{PartialTrace, Prepared, Preparing, ReferenceRenderer};
use crate::shading::trace::TraceOptions;

/// Seconds the view must stay unchanged before a trace starts.
pub const SETTLE_S: f64 = 0.3;

/// What a trace is of: the scene and the image's size in pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct TraceKey {
    pub scene: Scene,
    pub size: [u32; 2],
}

/// What a running trace reads and writes: whether to stop, and how far it is (0..=1000 ‰).
#[derive(Default)]
pub struct TraceControl {
    cancelled: AtomicBool,
    permille: AtomicU32,
}

impl TraceControl {
    pub fn cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }

    /// Records progress as a fraction 0..=1.
    pub fn set_progress(&self, fraction: f32) {
        let permille = (fraction.clamp(0.0, 1.0) * 1000.0) as u32;
        self.permille.store(permille, Ordering::Relaxed);
    }

    pub fn progress(&self) -> f32 {
        self.permille.load(Ordering::Relaxed) as f32 / 1000.0
    }
}

/// A trace in progress, done a unit at a time ([`crate::platform::runner`]): a whole trace
/// with the machine's threads per unit on a thread ([`Budget::sliced`] false), pixels in
/// slices.
pub trait Trace: Send + 'static {
    /// Works while `budget` has units left: the image once it is complete, `None` before
    /// (and when cancelled).
    fn advance(&mut self, control: &TraceControl, budget: &mut Budget) -> Option<RgbaImage>;
}

/// Makes the trace of a key.
pub type TraceJob = fn(TraceKey) -> Box<dyn Trace>;

/// A trace as the runner runs it: it hands its image over through `result`.
struct TraceTask {
    trace: Box<dyn Trace>,
    control: Arc<TraceControl>,
    result: Arc<Mutex<Option<RgbaImage>>>,
}

impl Job for TraceTask {
    type Message = ();

    fn receive(&mut self, (): ()) {}

    fn work(&mut self, budget: &mut Budget) -> Next {
        if self.control.cancelled() {
            return Next::Done;
        }
        match self.trace.advance(&self.control, budget) {
            Some(image) => {
                if let Ok(mut result) = self.result.lock() {
                    *result = Some(image);
                }
                Next::Done
            }
            None if self.control.cancelled() => Next::Done,
            None => Next::More,
        }
    }
}

/// A finished trace, shared with the viewport.
#[derive(Clone)]
pub struct TracedImage {
    pub image: Arc<RgbaImage>,
    /// Increases with every finished trace.
    pub generation: u64,
    pub seconds: f64,
}

/// Where the traced side stands, for the panel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TraceStatus {
    /// Nothing asked for.
    Idle,
    /// The view changed; waiting for it to settle.
    Waiting,
    /// Tracing, this far (0..=1).
    Tracing(f32),
    /// The image shown is of the current view.
    Done,
}

struct Running {
    key: TraceKey,
    control: Arc<TraceControl>,
    started_at: f64,
    task: Task<TraceTask>,
    result: Arc<Mutex<Option<RgbaImage>>>,
}

pub struct TracedReference {
    job: TraceJob,
    /// Where traces run: the platform's, or the one a test picks.
    runner: Runner,
    running: Option<Running>,
    /// The view asked for, and since when it has been asked for unchanged.
    wanted: Option<(TraceKey, f64)>,
    finished: Option<(TraceKey, TracedImage)>,
    generation: u64,
}

impl TracedReference {
    pub fn new(job: TraceJob) -> Self {
        Self {
            job,
            runner: Runner::for_platform(),
            running: None,
            wanted: None,
            finished: None,
            generation: 0,
        }
    }

    /// Traces with `runner` (tests run the browser's slices natively).
    pub fn with_runner(mut self, runner: Runner) -> Self {
        self.runner = runner;
        self
    }

    /// How soon the window should look again while the traced side waits: at once while a
    /// sliced trace has work (each frame traces a slice), else in 100 ms (a thread works by
    /// itself, and the wait to settle is longer).
    pub fn look_again_in(&self) -> std::time::Duration {
        if self.running.as_ref().is_some_and(|r| r.task.wants_poll()) {
            std::time::Duration::ZERO
        } else {
            std::time::Duration::from_millis(100)
        }
    }

    /// Asks for the image of `key` at time `now` (seconds). Call every frame the traced side
    /// is shown; returns the image to show, which may be of an older camera or of the scene
    /// before an edit but never of another scene ([`same_objects`]); `None` while that scene
    /// has none yet (B shows the background).
    pub fn request(&mut self, key: TraceKey, now: f64) -> Option<TracedImage> {
        self.collect(now);
        let fresh = self.finished.as_ref().is_some_and(|(k, _)| *k == key);
        let same_as_wanted = self.wanted.as_ref().is_some_and(|(k, _)| *k == key);
        if !same_as_wanted {
            self.wanted = Some((key.clone(), now));
        }
        if let Some(running) = &self.running
            && running.key != key
        {
            // Nobody wants that image any more.
            running.control.cancelled.store(true, Ordering::Relaxed);
        }
        let shown = self
            .finished
            .as_ref()
            .filter(|(traced, _)| same_objects(&traced.scene, &key.scene))
            .map(|(_, image)| image.clone());
        let since = self.wanted.as_ref().map_or(now, |(_, t)| *t);
        if !fresh && self.running.is_none() && now - since >= SETTLE_S {
            self.start(key, now);
        }
        shown
    }

    /// Stops wanting anything (the traced side is hidden): a running trace is cancelled.
    pub fn stop(&mut self) {
        if let Some(running) = &self.running {
            running.control.cancelled.store(true, Ordering::Relaxed);
        }
        self.wanted = None;
    }

    pub fn status(&self) -> TraceStatus {
        let Some((wanted, _)) = &self.wanted else {
            return TraceStatus::Idle;
        };
        if self.finished.as_ref().is_some_and(|(k, _)| k == wanted) {
            return TraceStatus::Done;
        }
        match &self.running {
            Some(r) if r.key == *wanted => TraceStatus::Tracing(r.control.progress()),
            _ => TraceStatus::Waiting,
        }
    }

    /// The seconds the last finished trace took.
    pub fn last_seconds(&self) -> Option<f64> {
        self.finished.as_ref().map(|(_, image)| image.seconds)
    }

    fn start(&mut self, key: TraceKey, now: f64) {
        let control = Arc::new(TraceControl::default());
        let result = Arc::new(Mutex::new(None));
        let job = TraceTask {
            trace: (self.job)(key.clone()),
            control: control.clone(),
            result: result.clone(),
        };
        match Task::start(self.runner, "shadelab-trace", job) {
            Ok(task) => {
                self.running = Some(Running {
                    key,
                    control,
                    started_at: now,
                    task,
                    result,
                })
            }
            Err(e) => log::error!("cannot start the reference tracer: {e}"),
        }
    }

    /// Works a sliced trace's slice, and takes a finished trace's image.
    fn collect(&mut self, now: f64) {
        let Some(running) = &mut self.running else {
            return;
        };
        running.task.poll();
        if !running.task.finished() {
            return;
        }
        let Some(running) = self.running.take() else {
            return;
        };
        let image = running.result.lock().ok().and_then(|mut r| r.take());
        if let Some(image) = image {
            // Hidden natively unless RUST_LOG asks; the browser test reads it.
            log::info!(
                "shadelab: traced reference {}x{} in {:.1} s",
                image.width(),
                image.height(),
                now - running.started_at
            );
            self.generation += 1;
            self.finished = Some((
                running.key,
                TracedImage {
                    image: Arc::new(image),
                    generation: self.generation,
                    seconds: now - running.started_at,
                },
            ));
        }
    }
}

/// AO rays per evaluation in the window's traced view: a 8×8 grid (σ ≤ 0.5/8 ≈ 0.06), a
/// quarter of `render --ao traced`'s default, so a view traces in seconds, not minutes.
pub const WINDOW_AO_SAMPLES: u32 = 64;

/// The CPU reference's trace of `key`'s view with the scene's model, shadows and AO traced
/// where the scene has them on: what B shows.
pub fn trace_view(key: TraceKey) -> Box<dyn Trace> {
    Box::new(ViewTrace {
        key,
        stage: Stage::Start,
    })
}

/// [`trace_view`]'s trace: on a thread the whole image on the machine's cores at once; in
/// slices the world meshes are a unit, the BVH is built in parts, then each pixel is a unit.
struct ViewTrace {
    key: TraceKey,
    stage: Stage,
}

enum Stage {
    Start,
    Preparing(Box<Preparing>),
    Tracing(Box<Prepared>, PartialTrace),
    /// Between two of the others, or done.
    Taken,
}

impl Trace for ViewTrace {
    fn advance(&mut self, control: &TraceControl, budget: &mut Budget) -> Option<RgbaImage> {
        let [width, height] = self.key.size;
        let settings = &self.key.scene.settings;
        let options = TraceOptions {
            shadows: settings.shadows.technique != ShadowTechnique::Off,
            ambient_occlusion: settings.ambient_occlusion.technique != AoTechnique::Off,
            ao_samples: WINDOW_AO_SAMPLES,
        };
        if !budget.sliced() {
            budget.spend(1);
            return ReferenceRenderer::new(&self.key.scene, width, height).render_image_until(
                settings.model,
                options,
                &|f| control.set_progress(f),
                &control.cancelled,
            );
        }
        loop {
            match std::mem::replace(&mut self.stage, Stage::Taken) {
                Stage::Start => {
                    if !budget.left() {
                        self.stage = Stage::Start;
                        return None;
                    }
                    let preparing = Preparing::new(&self.key.scene, width, height);
                    budget.spend(1);
                    self.stage = Stage::Preparing(Box::new(preparing));
                }
                Stage::Preparing(mut preparing) => {
                    if !preparing.advance(budget) {
                        self.stage = Stage::Preparing(preparing);
                        return None;
                    }
                    let renderer =
                        ReferenceRenderer::with_prepared(&self.key.scene, preparing.finish());
                    let partial = renderer.partial_trace();
                    self.stage = Stage::Tracing(Box::new(renderer.into_prepared()), partial);
                }
                Stage::Tracing(prepared, mut partial) => {
                    let renderer = ReferenceRenderer::with_prepared(&self.key.scene, *prepared);
                    let complete =
                        renderer.trace_part(settings.model, options, &mut partial, budget);
                    control.set_progress(partial.progress());
                    if complete {
                        return Some(partial.into_image());
                    }
                    self.stage = Stage::Tracing(Box::new(renderer.into_prepared()), partial);
                    return None;
                }
                Stage::Taken => return None,
            }
        }
    }
}

/// Whether `b` is `a` edited rather than another scene: the same objects with the same meshes
/// (materials, transforms, lights, settings and the camera may differ). Its old image is shown
/// while the edit is traced, so a slider drag does not blank B at every step; another scene's
/// never is.
fn same_objects(a: &Scene, b: &Scene) -> bool {
    a.objects.len() == b.objects.len()
        && a.objects
            .iter()
            .zip(&b.objects)
            .all(|(x, y)| x.mesh == y.mesh)
}

impl Drop for TracedReference {
    fn drop(&mut self) {
        // A thread checks the flag per row; it is not joined, so closing never waits.
        self.stop();
    }
}

#[cfg(test)]
mod tests {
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
            let result = Arc::new(Mutex::new(None));
            let job = TraceTask {
                trace: trace_view(key.clone()),
                control: Arc::new(TraceControl::default()),
                result: result.clone(),
            };
            let mut task = Task::start(runner, "test-trace", job).expect("started");
            for _ in 0..100_000 {
                task.poll();
                if task.finished() {
                    break;
                }
                std::thread::sleep(std::time::Duration::from_micros(100));
            }
            let image = result.lock().expect("result").take().expect("traced");
            (image, task.stats())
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
}
