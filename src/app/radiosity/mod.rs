//! The window's radiosity solution, solved beside the frame so the window never waits for a
//! shot: on a worker thread, or in slices of the frames where there are no threads (a
//! browser; [`crate::platform::runner`]).
//!
//! [`RadiosityJob`] is the window's side: Start, Pause, Step and Reset become [`Command`]s for
//! the job (`worker.rs`), which owns the [`crate::radiosity::Solver`] and the form-factor
//! source (the hemicube on the window's own device, or the CPU ray caster) and publishes a
//! [`RadiosityFrame`] with its progress at most every [`PUBLISH_INTERVAL`].
//!
//! Once started, a solution belongs to what it was solved for, its [`SolveKey`]: an edit of
//! that (a mesh, transform, reflectance or emission, a patch subdivision, the form-factor
//! method and its resolution or samples) cancels the worker and, once the edits have held
//! still for [`SETTLE_S`], starts a fresh one, running if it was running. Anything else (the
//! camera, the view, the lights, which only the local models use) leaves it alone.

mod sources;
mod worker;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use glam::Vec3;

use crate::platform::runner::{Runner, Task};
use crate::radiosity::{FormFactors, PatchMesh, RadiosityError, RadiosityFrame};
use crate::scene::{FormFactorMethod, MeshKind, RadiosityView, Scene, StopCriterion, Transform};

pub use sources::form_factors;
pub use worker::{Command, PUBLISH_INTERVAL, Phase, Progress, Published, sentence};

/// Seconds the solved-for part of the scene must stay unchanged before a restarted solution
/// begins: dragging an object restarts once, not once per frame.
pub const SETTLE_S: f64 = 0.25;

/// Where a shot's form factors come from, with the one setting each method has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    Hemicube { resolution: u32 },
    Raycast { samples: u32 },
}

impl Source {
    pub fn method(self) -> FormFactorMethod {
        match self {
            Source::Hemicube { .. } => FormFactorMethod::Hemicube,
            Source::Raycast { .. } => FormFactorMethod::Raycast,
        }
    }
}

/// The window's device and queue (reference-counted handles, usable from the worker).
#[derive(Clone, Debug)]
pub struct GpuHandles {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    /// The hemicube module to build from (the embedded one, or live editing's latest).
    pub hemicube: crate::render::shaders::ShaderSource,
}

/// What a form-factor source is made from.
pub struct FormFactorRequest {
    pub source: Source,
    pub gpu: Option<GpuHandles>,
}

/// Makes a solution's form-factor source, in the job, at its first shot.
pub type MakeFormFactors =
    fn(&FormFactorRequest, Arc<PatchMesh>) -> Result<Box<dyn FormFactors + Send>, RadiosityError>;

/// The part of an object a solution depends on.
#[derive(Clone, Debug, PartialEq)]
struct ObjectKey {
    mesh: MeshKind,
    transform: Transform,
    reflectance: Vec3,
    emission: Vec3,
    patch_subdivision: u32,
}

/// Everything a solution depends on: when this changes, the solution restarts.
#[derive(Clone, Debug, PartialEq)]
pub struct SolveKey {
    objects: Vec<ObjectKey>,
    source: Source,
}

impl SolveKey {
    pub fn of(scene: &Scene) -> Self {
        let r = &scene.settings.radiosity;
        Self {
            objects: scene
                .objects
                .iter()
                .map(|o| ObjectKey {
                    mesh: o.mesh.clone(),
                    transform: o.transform.clone(),
                    reflectance: o.material.diffuse,
                    emission: o.material.emission,
                    patch_subdivision: o.patch_subdivision,
                })
                .collect(),
            source: match r.method {
                FormFactorMethod::Hemicube => Source::Hemicube {
                    resolution: r.hemicube_resolution,
                },
                FormFactorMethod::Raycast => Source::Raycast {
                    samples: r.raycast_samples,
                },
            },
        }
    }
}

/// What the user asks of the solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UserCommand {
    Start,
    Pause,
    Step,
    Reset,
}

/// Where the solution stands, for the panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JobStatus {
    /// Not started (or reset).
    Idle,
    /// The scene changed; a new solution starts once it holds still.
    Restarting,
    Working(Phase),
}

/// The window's handle on a running job.
struct Worker {
    task: Task<worker::SolveJob>,
    published: Arc<Mutex<Published>>,
    cancelled: Arc<AtomicBool>,
}

impl Drop for Worker {
    fn drop(&mut self) {
        // Not joined: a thread sees the flag after its current shot, so nothing waits.
        self.cancelled.store(true, Ordering::Relaxed);
    }
}

pub struct RadiosityJob {
    make: MakeFormFactors,
    /// Where the solution runs: the platform's, or the one a test picks.
    runner: Runner,
    /// When the progress was last logged, and at which phase.
    logged: Option<(f64, Phase)>,
    gpu: Option<GpuHandles>,
    repaint: Option<egui::Context>,
    worker: Option<Worker>,
    /// Started since the last Reset: edits restart the solution.
    armed: bool,
    /// The user asked for this solution: Start or Step since the solve key last changed, or a
    /// view that shows it. A restart nobody asked for (another scene opened, say) that cannot
    /// solve is the panel's neutral note of what radiosity needs, not an error.
    asked: bool,
    /// The user wants it to shoot (Start, not yet Pause).
    running: bool,
    /// What the solution is (or is about to be) of.
    key: Option<SolveKey>,
    /// When the key last changed, while a restart waits for it to settle.
    changed_at: Option<f64>,
    /// The stop criterion the worker has.
    sent_stop: Option<StopCriterion>,
    latest: Published,
    /// Solutions started, for the tests of restarts.
    started: u64,
    /// The view and solve key last seen while idle: choosing a view that shows the solution,
    /// or opening a scene with one, starts it (a black view until Start would be a trap), but
    /// Reset does not start it again.
    idle_seen: Option<(RadiosityView, SolveKey)>,
}

impl RadiosityJob {
    /// `repaint`: the window's context, woken when the worker publishes.
    pub fn new(
        make: MakeFormFactors,
        gpu: Option<GpuHandles>,
        repaint: Option<egui::Context>,
    ) -> Self {
        Self {
            make,
            runner: Runner::for_platform(),
            logged: None,
            gpu,
            repaint,
            worker: None,
            armed: false,
            asked: false,
            running: false,
            key: None,
            changed_at: None,
            sent_stop: None,
            latest: Published::default(),
            started: 0,
            idle_seen: None,
        }
    }

    /// Runs the solutions with `runner` (tests run the browser's slices natively).
    pub fn with_runner(mut self, runner: Runner) -> Self {
        self.runner = runner;
        self
    }

    /// A sliced solution's spending so far, in work units (zeros on a thread or without one).
    pub fn slice_stats(&self) -> crate::platform::runner::SliceStats {
        self.worker
            .as_ref()
            .map(|w| w.task.stats())
            .unwrap_or_default()
    }

    /// What the worker last published (a default one while idle or restarting).
    pub fn latest(&self) -> &Published {
        &self.latest
    }

    /// The solution to draw, if any.
    pub fn frame(&self) -> Option<&RadiosityFrame> {
        self.latest.frame.as_ref()
    }

    /// Whether the user asked for the solution there is (see the field).
    pub fn asked(&self) -> bool {
        self.asked
    }

    /// Solutions started so far (a restart is one more).
    pub fn started(&self) -> u64 {
        self.started
    }

    pub fn status(&self) -> JobStatus {
        if !self.armed {
            JobStatus::Idle
        } else if self.changed_at.is_some() {
            JobStatus::Restarting
        } else {
            JobStatus::Working(self.latest.phase)
        }
    }

    /// Whether the window should keep redrawing, in seconds: at once while a sliced job has
    /// work (each frame does a slice); a thread wakes the window itself when it publishes, so
    /// otherwise this is only the wait for a restart to settle.
    pub fn wake_in(&self, now: f64) -> Option<f64> {
        if self.worker.as_ref().is_some_and(|w| w.task.wants_poll()) {
            return Some(0.0);
        }
        self.changed_at
            .map(|t| (t + SETTLE_S - now).max(0.0) + 0.01)
    }

    /// Once a frame: takes what the worker published, and restarts the solution when `scene`
    /// has changed what it depends on.
    pub fn update(&mut self, scene: &Scene, now: f64) {
        if let Some(worker) = &mut self.worker {
            // A sliced job's slice of this frame (a thread's works by itself).
            worker.task.poll();
        }
        let mut fresh = false;
        if let Some(worker) = &self.worker
            && let Ok(published) = worker.published.lock()
            && published.generation != self.latest.generation
        {
            self.latest.clone_from(&published);
            fresh = true;
        }
        if fresh {
            self.log_progress(now);
        }
        if !self.armed {
            let seen = (scene.settings.radiosity.view, SolveKey::of(scene));
            let shows_solution = seen.0 != RadiosityView::Direct;
            if self.idle_seen.as_ref() != Some(&seen) {
                self.idle_seen = Some(seen);
                if shows_solution {
                    self.command(UserCommand::Start, scene);
                }
            }
            return;
        }
        let key = SolveKey::of(scene);
        let shows_solution = scene.settings.radiosity.view != RadiosityView::Direct;
        if self.key.as_ref() != Some(&key) {
            // The solution shown is of another scene: drop it now, restart once settled.
            self.asked = false;
            self.worker = None;
            self.latest = Published::default();
            self.key = Some(key);
            self.changed_at = Some(now);
        }
        self.asked |= shows_solution;
        if let Some(t) = self.changed_at
            && now - t >= SETTLE_S
        {
            self.spawn(scene, 0);
        }
        let stop = scene.settings.radiosity.stop;
        if self.sent_stop != Some(stop) {
            self.send(Command::Stop(stop));
            self.sent_stop = Some(stop);
        }
    }

    pub fn command(&mut self, command: UserCommand, scene: &Scene) {
        match command {
            UserCommand::Start => {
                self.running = true;
                self.asked = true;
                // A worker that failed has ended: Start tries again from the start.
                if self.worker.is_some() && self.latest.phase != Phase::Failed {
                    self.send(Command::Run);
                } else {
                    self.spawn(scene, 0);
                }
            }
            UserCommand::Pause => {
                self.running = false;
                self.send(Command::Pause);
            }
            UserCommand::Step => {
                self.running = false;
                self.asked = true;
                if self.worker.is_some() {
                    self.send(Command::Step);
                } else {
                    self.spawn(scene, 1);
                }
            }
            UserCommand::Reset => {
                self.idle_seen = Some((scene.settings.radiosity.view, SolveKey::of(scene)));
                self.worker = None;
                self.armed = false;
                self.asked = false;
                self.running = false;
                self.key = None;
                self.changed_at = None;
                self.latest = Published::default();
            }
        }
    }

    /// The progress as an info line (hidden natively unless RUST_LOG asks; a browser's console
    /// shows it, and the browser test reads it): at most once a second while running, and
    /// when the phase changes.
    fn log_progress(&mut self, now: f64) {
        let (phase, p) = (self.latest.phase, self.latest.progress);
        let due = match self.logged {
            Some((at, logged)) => logged != phase || (phase == Phase::Running && now - at >= 1.0),
            None => true,
        };
        if due {
            self.logged = Some((now, phase));
            log::info!(
                "shadelab: radiosity {phase:?}, step {}, {:.1} steps/s, unshot {:.4}, {} patches",
                p.steps,
                p.steps_per_second,
                p.unshot_fraction,
                p.patches
            );
        }
    }

    fn send(&mut self, command: Command) {
        if let Some(worker) = &mut self.worker {
            worker.task.send(command);
        }
    }

    fn spawn(&mut self, scene: &Scene, queued_steps: u32) {
        let key = SolveKey::of(scene);
        let published = Arc::new(Mutex::new(Published::default()));
        let cancelled = Arc::new(AtomicBool::new(false));
        let stop = scene.settings.radiosity.stop;
        let start = worker::Start {
            scene: scene.clone(),
            request: FormFactorRequest {
                source: key.source,
                gpu: self.gpu.clone(),
            },
            make: self.make,
            running: self.running,
            stop,
            queued_steps,
        };
        let links = worker::Links {
            published: published.clone(),
            cancelled: cancelled.clone(),
            repaint: self.repaint.clone(),
        };
        let job = worker::SolveJob::new(start, links);
        let spawned = Task::start(self.runner, "shadelab-radiosity", job);
        self.armed = true;
        self.key = Some(key);
        self.changed_at = None;
        self.sent_stop = Some(stop);
        self.latest = Published::default();
        self.started += 1;
        match spawned {
            Ok(task) => {
                self.worker = Some(Worker {
                    task,
                    published,
                    cancelled,
                })
            }
            Err(e) => {
                self.latest.phase = Phase::Failed;
                self.latest.error = Some(e);
            }
        }
    }
}

#[cfg(test)]
mod tests;
