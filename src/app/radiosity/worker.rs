//! The solution's job: it owns the [`Solver`] and the form-factor source, takes commands from
//! the window and publishes what it has done at a bounded rate. One state machine, run by
//! [`crate::platform::runner`] on a thread of its own or in slices of the window's frames
//! (a browser): the same shots, the same checks for commands between them.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::platform::runner::{Budget, Job, Next};
use crate::platform::time::Instant;

use crate::radiosity::{
    FormFactors, PatchBuild, PatchMesh, RadiosityError, RadiosityFrame, Solver, StepPart,
};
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

/// What the job shares with the window.
pub struct Links {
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

/// Where the job stands.
enum Stage {
    /// Checking the scene's meshes and patch count.
    Patches,
    /// Cutting the scene into patches, an object a unit.
    Cutting(Box<PatchBuild>),
    /// Setting up the solver on them.
    Solver(Arc<PatchMesh>),
    Solving(Box<Solving>),
    /// Failed (the error is published): nothing more to do.
    Ended,
}

/// A solution, prepared and solved a unit at a time (`Job::work`): checking the scene, cutting
/// each object into patches, setting up the solver, making the form-factor source and each
/// shot's row are units; sliced, a ray-cast row is as many units as receiving patches (and
/// the first builds the BVH in parts), a hemicube shot one per hemicube.
pub struct SolveJob {
    start: Start,
    links: Links,
    stage: Stage,
    /// Made at the first shot: a solution that is only looked at needs no BVH or hemicube.
    source: Option<Box<dyn FormFactors + Send>>,
    /// Commands that came before the solver was ready.
    early: Vec<Command>,
    /// A command came: publish at once, so the panel shows it even while a shot prepares.
    announce: bool,
    published_at: Instant,
}

impl SolveJob {
    pub fn new(start: Start, links: Links) -> Self {
        Self {
            start,
            links,
            stage: Stage::Patches,
            source: None,
            early: Vec::new(),
            announce: false,
            published_at: Instant::now(),
        }
    }

    fn fail(&mut self, error: &RadiosityError) -> Next {
        self.links.fail(error);
        self.stage = Stage::Ended;
        Next::Done
    }

    /// Shoots while there is budget and something to shoot.
    fn solve(&mut self, budget: &mut Budget) -> Next {
        let Stage::Solving(solving) = &mut self.stage else {
            return Next::Done;
        };
        loop {
            if std::mem::take(&mut self.announce) {
                solving.publish(&self.links);
                self.published_at = Instant::now();
            }
            if !solving.busy() {
                return Next::Idle;
            }
            if !budget.left() {
                return Next::More;
            }
            let Some(source) = self.source.as_deref_mut() else {
                let mesh = solving.solver.mesh().clone();
                let made = (self.start.make)(&self.start.request, mesh);
                budget.spend(1);
                match made {
                    Ok(made) => self.source = Some(made),
                    Err(e) => return self.fail(&e),
                }
                continue;
            };
            let part = if budget.sliced() {
                solving.solver.step_part(source, budget)
            } else {
                budget.spend(1);
                solving.solver.step(source).map(|shot| match shot {
                    Some(shot) => StepPart::Shot(shot),
                    None => StepPart::Exhausted,
                })
            };
            match part {
                Ok(StepPart::Shot(_)) => {}
                Ok(StepPart::Exhausted) => solving.exhausted = true,
                Ok(StepPart::Partial) => continue,
                Ok(StepPart::Waiting) => return Next::Later,
                Err(e) => return self.fail(&e),
            }
            solving.queued_steps = solving.queued_steps.saturating_sub(1);
            // Every shot is kept, but the window sees a copy at most every PUBLISH_INTERVAL,
            // and always the last one before the job goes idle.
            if !solving.busy() || self.published_at.elapsed() >= PUBLISH_INTERVAL {
                solving.publish(&self.links);
                self.published_at = Instant::now();
            }
        }
    }
}

impl Job for SolveJob {
    type Message = Command;

    fn receive(&mut self, command: Command) {
        match &mut self.stage {
            Stage::Solving(solving) => solving.apply(command),
            Stage::Patches | Stage::Cutting(_) | Stage::Solver(_) => self.early.push(command),
            Stage::Ended => return,
        }
        self.announce = true;
    }

    /// Prepares the solution, publishes it at step 0, then shoots while asked to, until the
    /// window drops it (or cancels it, on a thread).
    fn work(&mut self, budget: &mut Budget) -> Next {
        loop {
            if self.links.cancelled() {
                return Next::Done;
            }
            if !budget.left() && !matches!(self.stage, Stage::Solving(_) | Stage::Ended) {
                return Next::More;
            }
            match &mut self.stage {
                Stage::Patches => {
                    let build = PatchBuild::new(&self.start.scene);
                    budget.spend(1);
                    match build {
                        Ok(build) => self.stage = Stage::Cutting(Box::new(build)),
                        Err(e) => return self.fail(&e),
                    }
                }
                Stage::Cutting(build) => {
                    let done = build.advance(&self.start.scene);
                    budget.spend(1);
                    if done
                        && let Stage::Cutting(build) =
                            std::mem::replace(&mut self.stage, Stage::Ended)
                    {
                        self.stage = Stage::Solver(Arc::new(build.finish()));
                    }
                }
                Stage::Solver(mesh) => {
                    let names: Vec<String> = self
                        .start
                        .scene
                        .objects
                        .iter()
                        .map(|o| o.name.clone())
                        .collect();
                    let solver = Solver::new(mesh.clone(), &names);
                    budget.spend(1);
                    let solver = match solver {
                        Ok(solver) => solver,
                        Err(e) => return self.fail(&e),
                    };
                    let mut solving = Box::new(Solving {
                        solver,
                        running: self.start.running,
                        stop: self.start.stop,
                        queued_steps: self.start.queued_steps,
                        exhausted: false,
                        run_began: Some((Instant::now(), 0)),
                        last_rate: 0.0,
                    });
                    for command in self.early.drain(..) {
                        solving.apply(command);
                    }
                    self.stage = Stage::Solving(solving);
                    self.announce = true;
                }
                Stage::Solving(_) => return self.solve(budget),
                Stage::Ended => return Next::Done,
            }
        }
    }
}
