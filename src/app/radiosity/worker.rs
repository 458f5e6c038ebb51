//! The solving thread: it owns the [`Solver`] and the form-factor source, takes commands from
//! the window and publishes what it has done at a bounded rate.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::platform::time::Instant;

use crate::radiosity::{FormFactors, PatchMesh, RadiosityError, RadiosityFrame, Solver};
use crate::scene::{Scene, StopCriterion};

use super::{FormFactorRequest, MakeFormFactors};

/// The shortest time between two published frames while solving: the window redraws at most
/// this often for the solution, and a copy of it is made at most this often.
pub const PUBLISH_INTERVAL: Duration = Duration::from_millis(100);

/// Shots a run of Step presses may queue; more are dropped (a held key cannot queue minutes).
const MAX_QUEUED_STEPS: u32 = 100;

/// What the window asks of a running solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// Shoot until the stop criterion is met.
    Run,
    Pause,
    /// Pause, then shoot once.
    Step,
    /// The criterion changed (it does not restart the solution).
    Stop(StopCriterion),
}

/// How far a solution is, for the panel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Progress {
    pub steps: u32,
    /// Over the current run (since the last Start), 0 before a run has shot.
    pub steps_per_second: f32,
    /// The power shot so far over all that has entered the solution (shot + still unshot):
    /// 0 before the first shot, rising towards 1.
    pub shot_share: f32,
    /// Unshot power over emitted power: 1 before the first shot, towards 0.
    pub unshot_fraction: f32,
    pub patches: usize,
}

/// Where the worker stands.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Phase {
    /// Building the patches, the solver and the form-factor source.
    #[default]
    Preparing,
    Running,
    Paused,
    /// The stop criterion is met.
    Met,
    /// Nothing is left to shoot.
    Exhausted,
    Failed,
}

/// What the worker last published; the window copies it when `generation` changes.
#[derive(Clone, Debug, Default)]
pub struct Published {
    pub generation: u64,
    pub phase: Phase,
    pub frame: Option<RadiosityFrame>,
    pub progress: Progress,
    /// (step, unshot fraction), at most `Convergence::CAPACITY` points.
    pub convergence: Vec<(u32, f32)>,
    /// Why the solution cannot go on: one sentence.
    pub error: Option<String>,
}

/// What a worker starts from.
pub struct Start {
    pub scene: Scene,
    pub request: FormFactorRequest,
    pub make: MakeFormFactors,
    pub running: bool,
    pub stop: StopCriterion,
    pub queued_steps: u32,
}

/// The worker's ends of the channels.
pub struct Links {
    pub commands: Receiver<Command>,
    pub published: Arc<Mutex<Published>>,
    pub cancelled: Arc<AtomicBool>,
    /// Asked for a repaint after each publication, so an idle window wakes for it.
    pub repaint: Option<egui::Context>,
}

impl Links {
    fn cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }

    fn publish(&self, update: impl FnOnce(&mut Published)) {
        if self.cancelled() {
            return;
        }
        // A poisoned lock means the window's side panicked; nothing to publish to then.
        if let Ok(mut p) = self.published.lock() {
            update(&mut p);
            p.generation += 1;
        }
        if let Some(ctx) = &self.repaint {
            ctx.request_repaint();
        }
    }

    fn fail(&self, error: &RadiosityError) {
        self.publish(|p| {
            p.phase = Phase::Failed;
            p.error = Some(sentence(error));
        });
    }
}

/// The error as the panel shows it: one sentence, capitalised, with a full stop.
pub fn sentence(error: &RadiosityError) -> String {
    let text = error.to_string();
    let mut chars = text.chars();
    let mut out: String = chars
        .next()
        .map(|c| c.to_uppercase().collect::<String>() + chars.as_str())
        .unwrap_or_default();
    if !out.ends_with('.') {
        out.push('.');
    }
    out
}

/// The worker's state between shots.
struct Solving {
    solver: Solver,
    running: bool,
    stop: StopCriterion,
    queued_steps: u32,
    exhausted: bool,
    /// When the current run began and its step count then, for steps per second.
    run_began: Option<(Instant, u32)>,
    last_rate: f32,
}

impl Solving {
    fn apply(&mut self, command: Command) {
        match command {
            Command::Run => {
                self.running = true;
                self.run_began = Some((Instant::now(), self.solver.steps()));
            }
            Command::Pause => {
                self.running = false;
                self.queued_steps = 0;
            }
            Command::Step => {
                self.running = false;
                self.queued_steps = (self.queued_steps + 1).min(MAX_QUEUED_STEPS);
                self.run_began = Some((Instant::now(), self.solver.steps()));
            }
            Command::Stop(stop) => self.stop = stop,
        }
    }

    fn met(&self) -> bool {
        self.stop
            .is_met(self.solver.steps(), self.solver.unshot_fraction())
    }

    /// Whether there is a shot to take now.
    fn busy(&self) -> bool {
        !self.exhausted && (self.queued_steps > 0 || (self.running && !self.met()))
    }

    fn phase(&self) -> Phase {
        if self.exhausted {
            Phase::Exhausted
        } else if self.busy() {
            Phase::Running
        } else if self.running && self.met() {
            Phase::Met
        } else {
            Phase::Paused
        }
    }

    fn progress(&mut self) -> Progress {
        let s = &self.solver;
        if let Some((began, steps)) = self.run_began {
            let seconds = began.elapsed().as_secs_f32();
            if seconds > 0.0 && s.steps() > steps {
                self.last_rate = (s.steps() - steps) as f32 / seconds;
            }
        }
        Progress {
            steps: s.steps(),
            steps_per_second: self.last_rate,
            shot_share: s.shot_power() / (s.shot_power() + s.unshot_power()),
            unshot_fraction: s.unshot_fraction(),
            patches: s.mesh().patches.len(),
        }
    }

    fn publish(&mut self, links: &Links) {
        let frame = RadiosityFrame {
            mesh: self.solver.mesh().clone(),
            solution: Arc::new(self.solver.solution()),
        };
        let progress = self.progress();
        let phase = self.phase();
        let points = self.solver.convergence().points();
        links.publish(|p| {
            p.phase = phase;
            p.frame = Some(frame);
            p.progress = progress;
            p.convergence.clear();
            p.convergence.extend_from_slice(points);
            p.error = None;
        });
    }
}

/// The worker thread's body: prepares the solution, publishes it at step 0, then shoots while
/// asked to, until the window cancels it or drops its end of the channel.
pub fn run(start: Start, links: Links) {
    let names: Vec<String> = start.scene.objects.iter().map(|o| o.name.clone()).collect();
    let prepared = PatchMesh::from_scene(&start.scene)
        .map(Arc::new)
        .and_then(|mesh| Solver::new(mesh, &names));
    let solver = match prepared {
        Ok(solver) => solver,
        Err(e) => return links.fail(&e),
    };
    let mut solving = Solving {
        solver,
        running: start.running,
        stop: start.stop,
        queued_steps: start.queued_steps,
        exhausted: false,
        run_began: Some((Instant::now(), 0)),
        last_rate: 0.0,
    };
    solving.publish(&links);
    // Made at the first shot: a solution that is only looked at needs no BVH or hemicube.
    let mut source: Option<Box<dyn FormFactors>> = None;
    let mut published_at = Instant::now();
    loop {
        if links.cancelled() {
            return;
        }
        if !solving.busy() {
            // Idle: wait for a command instead of spinning.
            match links.commands.recv() {
                Ok(command) => solving.apply(command),
                Err(_) => return,
            }
            // At once, so the panel shows "running" even while the first shot prepares.
            solving.publish(&links);
            published_at = Instant::now();
            continue;
        }
        loop {
            match links.commands.try_recv() {
                Ok(command) => solving.apply(command),
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => return,
            }
        }
        if !solving.busy() {
            solving.publish(&links);
            continue;
        }
        if source.is_none() {
            let mesh = solving.solver.mesh().clone();
            match (start.make)(&start.request, mesh) {
                Ok(made) => source = Some(made),
                Err(e) => return links.fail(&e),
            }
        }
        let Some(source) = source.as_deref_mut() else {
            return;
        };
        match solving.solver.step(source) {
            Ok(Some(_)) => {}
            Ok(None) => solving.exhausted = true,
            Err(e) => return links.fail(&e),
        }
        solving.queued_steps = solving.queued_steps.saturating_sub(1);
        // Every shot is kept, but the window sees a copy at most every PUBLISH_INTERVAL, and
        // always the last one before the worker goes idle.
        if !solving.busy() || published_at.elapsed() >= PUBLISH_INTERVAL {
            solving.publish(&links);
            published_at = Instant::now();
        }
    }
}
