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

/// What the panel says of a finished trace besides its image: the environment's part.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum TraceNote {
    /// No environment lights the scene.
    #[default]
    NoEnvironment,
    /// The environment's file cannot be read: B is lit without it (the Environment section
    /// says why).
    EnvironmentUnreadable,
    /// The environment integrated by Monte Carlo with `samples` per site; `sigma`: the median
    /// noise of a covered pixel at the exposure, in units of white.
    Environment { samples: u32, sigma: f32 },
}

/// A trace in progress, done a unit at a time ([`crate::platform::runner`]): a whole trace
/// with the machine's threads per unit on a thread ([`Budget::sliced`] false), pixels in
/// slices.
pub trait Trace: Send + 'static {
    /// Works while `budget` has units left: the image once it is complete, `None` before
    /// (and when cancelled).
    fn advance(&mut self, control: &TraceControl, budget: &mut Budget) -> Option<RgbaImage>;

    /// What the panel says of the image, once complete.
    fn note(&self) -> TraceNote {
        TraceNote::NoEnvironment
    }
}

/// Makes the trace of a key.
pub type TraceJob = fn(TraceKey) -> Box<dyn Trace>;

/// A trace as the runner runs it: it hands its image over through `result`.
struct TraceTask {
    trace: Box<dyn Trace>,
    control: Arc<TraceControl>,
    result: Arc<Mutex<Option<(RgbaImage, TraceNote)>>>,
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
                    *result = Some((image, self.trace.note()));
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
    pub note: TraceNote,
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
    result: Arc<Mutex<Option<(RgbaImage, TraceNote)>>>,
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

    /// What the last finished trace says of the environment, while it is of the view asked
    /// for.
    pub fn note(&self) -> Option<TraceNote> {
        let (key, image) = self.finished.as_ref()?;
        (self.wanted.as_ref().is_some_and(|(k, _)| k == key)).then_some(image.note)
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
        if let Some((image, note)) = image {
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
                    note,
                },
            ));
        }
    }
}

/// AO rays per evaluation in the window's traced view: a 8×8 grid (σ ≤ 0.5/8 ≈ 0.06), a
/// quarter of `render --ao traced`'s default, so a view traces in seconds, not minutes.
pub const WINDOW_AO_SAMPLES: u32 = 64;

/// Environment samples per site in the window's traced view (each a ray against the scene):
/// a 640×400 view of `environment-lobby` (AO and shadows traced too) took 28 s on 2 cores
/// busy with other builds, `environment-spheres` 7 s (docs/environments.md); the noise is
/// shown beside it.
pub const WINDOW_ENVIRONMENT_SAMPLES: u32 = 128;

/// The CPU reference's trace of `key`'s view with the scene's model, shadows and AO traced
/// where the scene has them on: what B shows.
pub fn trace_view(key: TraceKey) -> Box<dyn Trace> {
    Box::new(ViewTrace {
        key,
        stage: Stage::Start,
        note: TraceNote::NoEnvironment,
    })
}

/// [`trace_view`]'s trace: on a thread the whole image on the machine's cores at once; in
/// slices the world meshes are a unit, the BVH is built in parts, then each pixel is a unit.
struct ViewTrace {
    key: TraceKey,
    stage: Stage,
    note: TraceNote,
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
            environment_samples: WINDOW_ENVIRONMENT_SAMPLES,
        };
        if !budget.sliced() {
            budget.spend(1);
            let renderer = ReferenceRenderer::new(&self.key.scene, width, height);
            let (image, noise) = renderer.render_traced_until(
                settings.model,
                options,
                &|f| control.set_progress(f),
                &control.cancelled,
            )?;
            self.note = note_of(&renderer, options, noise);
            return Some(image);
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
                        self.note = note_of(&renderer, options, partial.environment_noise());
                        return Some(partial.into_image());
                    }
                    self.stage = Stage::Tracing(Box::new(renderer.into_prepared()), partial);
                    return None;
                }
                Stage::Taken => return None,
            }
        }
    }

    fn note(&self) -> TraceNote {
        self.note
    }
}

/// What a finished trace says of its environment.
fn note_of(renderer: &ReferenceRenderer, options: TraceOptions, noise: Option<f32>) -> TraceNote {
    if renderer.environment_error().is_some() {
        TraceNote::EnvironmentUnreadable
    } else if renderer.has_environment() {
        TraceNote::Environment {
            samples: options.environment_samples,
            sigma: noise.unwrap_or(0.0),
        }
    } else {
        TraceNote::NoEnvironment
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
#[path = "traced_reference_tests.rs"]
mod tests;
