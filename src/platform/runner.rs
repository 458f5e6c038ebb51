//! Long CPU work beside the frame, one seam for both targets: a [`Job`] is written once as a
//! resumable state machine, and a [`Runner`] drives it either on a thread of its own (the
//! desktop: each [`Job::work`] call does one whole unit, blocking calls and worker threads
//! allowed) or in slices on the caller's thread (a browser, which has no threads: each frame
//! calls [`Task::poll`], which works until its [`Budget`] is spent). Both run the same code
//! between the same checks for messages, so a sliced solution is the threaded one.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, TryRecvError};
use std::time::Duration;

use super::time::Instant;

/// Time a sliced job may take per frame: 6 ms leaves about 10 ms of a 60 Hz frame for the UI
/// and the GPU work (a browser's rAF), while the job still gets over a third of the frame.
pub const FRAME_BUDGET: Duration = Duration::from_millis(6);

/// Where frames are slow (a software adapter in a page takes 150 ms–2 s a frame), a fixed
/// budget would leave the job a few per cent of the time (a traced reference took minutes): a
/// timed slice takes this share of the time since the previous poll when that is more than its
/// budget, so the job keeps about a quarter of the page's time, …
const FRAME_SHARE: f64 = 0.25;
/// … but never makes a frame more than this much longer.
const SLICE_CAP: Duration = Duration::from_millis(100);

/// A timed slice's length: its budget, or [`FRAME_SHARE`] of the time between polls where
/// that is longer (up to [`SLICE_CAP`]).
fn slice_time(budget: Duration, since_last_poll: Option<Duration>) -> Duration {
    since_last_poll
        .map_or(budget, |interval| {
            interval.mul_f64(FRAME_SHARE).min(SLICE_CAP)
        })
        .max(budget)
}

/// How a limit on one slice of work is counted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// One unit, however long it takes, with threads and blocking allowed: the thread's way.
    Whole,
    /// Units until this much time has passed (a browser's frame).
    Time(Duration),
    /// At most this many units (tests count work, not time).
    Units(u64),
}

/// What one call of [`Job::work`] may still do. Work is counted in units, each small and
/// indivisible (a receiving patch of a ray-cast row, a traced pixel, a hemicube): a job looks
/// at [`Budget::left`] before each unit and [`Budget::spend`]s after it.
#[derive(Debug)]
pub struct Budget {
    limit: Limit,
    began: Instant,
    spent: u64,
}

impl Budget {
    pub fn new(limit: Limit) -> Self {
        Self {
            limit,
            began: Instant::now(),
            spent: 0,
        }
    }

    /// Whether another unit may start.
    pub fn left(&self) -> bool {
        match self.limit {
            Limit::Whole => self.spent == 0,
            Limit::Time(d) => self.began.elapsed() < d,
            Limit::Units(n) => self.spent < n,
        }
    }

    pub fn spend(&mut self, units: u64) {
        self.spent += units;
    }

    pub fn spent(&self) -> u64 {
        self.spent
    }

    /// Whether the work must come back between units instead of doing a whole one at once
    /// (and may not block or start threads): every limit but [`Limit::Whole`].
    pub fn sliced(&self) -> bool {
        self.limit != Limit::Whole
    }
}

/// What a job has left after a call of [`Job::work`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Next {
    /// More to do now.
    More,
    /// Waiting for something outside (a GPU read-back): call again a little later.
    Later,
    /// Nothing to do until a message comes.
    Idle,
    /// Finished (or failed): it will do nothing more.
    Done,
}

/// Work done a unit at a time, told things by messages.
pub trait Job: Send + 'static {
    type Message: Send + 'static;

    fn receive(&mut self, message: Self::Message);

    /// Works while `budget` has units left, and says what is left.
    fn work(&mut self, budget: &mut Budget) -> Next;
}

/// Where a job runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Runner {
    /// On a thread of its own.
    Thread,
    /// In slices of `limit` on the thread that polls it.
    Sliced(Limit),
}

impl Runner {
    /// This platform's: a thread where there are worker threads, slices of [`FRAME_BUDGET`]
    /// where there are none (a browser). `SHADELAB_TASKS=sliced` picks slices natively too, to
    /// try the browser's way in the desktop window.
    pub fn for_platform() -> Self {
        let sliced = super::tasks::worker_threads() == 0
            || std::env::var("SHADELAB_TASKS").is_ok_and(|v| v == "sliced");
        if sliced {
            Runner::Sliced(Limit::Time(FRAME_BUDGET))
        } else {
            Runner::Thread
        }
    }
}

/// What the slices of a sliced task have spent, in units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SliceStats {
    pub slices: u64,
    pub max_units: u64,
    pub total_units: u64,
}

enum Place<J: Job> {
    Thread {
        messages: Sender<J::Message>,
        done: Arc<AtomicBool>,
    },
    Sliced {
        job: Box<J>,
        limit: Limit,
        next: Next,
        stats: SliceStats,
        /// When the previous slice began (a timed slice's length follows the frame rate).
        last_poll: Option<Instant>,
    },
}

/// A running job. Dropping it ends the job: a thread sees its channel closed at its next
/// check (it is not joined, so nothing waits); a sliced job is simply dropped.
pub struct Task<J: Job> {
    place: Place<J>,
}

impl<J: Job> Task<J> {
    /// Starts `job` where `runner` says; an error (in a sentence) when no thread could start.
    pub fn start(runner: Runner, name: &str, job: J) -> Result<Self, String> {
        let place = match runner {
            Runner::Sliced(limit) => Place::Sliced {
                job: Box::new(job),
                limit,
                next: Next::More,
                stats: SliceStats::default(),
                last_poll: None,
            },
            Runner::Thread => {
                let (messages, inbox) = std::sync::mpsc::channel();
                let done = Arc::new(AtomicBool::new(false));
                let finished = done.clone();
                std::thread::Builder::new()
                    .name(name.into())
                    .spawn(move || {
                        on_thread(job, inbox);
                        finished.store(true, Ordering::Relaxed);
                    })
                    .map_err(|e| format!("The {name} thread could not start: {e}."))?;
                Place::Thread { messages, done }
            }
        };
        Ok(Self { place })
    }

    /// Tells the job something (at once when sliced, at its next check on a thread).
    pub fn send(&mut self, message: J::Message) {
        match &mut self.place {
            // A thread that has ended no longer listens; nothing to do.
            Place::Thread { messages, .. } => {
                let _ = messages.send(message);
            }
            Place::Sliced { job, next, .. } => {
                job.receive(message);
                if *next != Next::Done {
                    *next = Next::More;
                }
            }
        }
    }

    /// Once a frame: a sliced job works one slice; a thread works by itself. Returns whether
    /// the caller should poll again soon (a sliced job with work left: ask for a repaint).
    pub fn poll(&mut self) -> bool {
        let Place::Sliced {
            job,
            limit,
            next,
            stats,
            last_poll,
        } = &mut self.place
        else {
            return false;
        };
        if matches!(*next, Next::Idle | Next::Done) {
            *last_poll = None;
            return false;
        }
        let now = Instant::now();
        let since_last_poll = last_poll.replace(now).map(|then| now - then);
        let limit = match *limit {
            Limit::Time(budget) => Limit::Time(slice_time(budget, since_last_poll)),
            other => other,
        };
        let mut budget = Budget::new(limit);
        *next = job.work(&mut budget);
        stats.slices += 1;
        stats.max_units = stats.max_units.max(budget.spent());
        stats.total_units += budget.spent();
        matches!(*next, Next::More | Next::Later)
    }

    /// Whether a sliced job has work for the next poll (a thread's never needs one).
    pub fn wants_poll(&self) -> bool {
        matches!(
            &self.place,
            Place::Sliced {
                next: Next::More | Next::Later,
                ..
            }
        )
    }

    /// Whether the job has finished.
    pub fn finished(&self) -> bool {
        match &self.place {
            Place::Thread { done, .. } => done.load(Ordering::Relaxed),
            Place::Sliced { next, .. } => *next == Next::Done,
        }
    }

    /// A sliced task's spending so far (zeros on a thread).
    pub fn stats(&self) -> SliceStats {
        match &self.place {
            Place::Sliced { stats, .. } => *stats,
            Place::Thread { .. } => SliceStats::default(),
        }
    }
}

/// The thread's loop: whole units, the messages taken between them, blocking while idle.
fn on_thread<J: Job>(mut job: J, inbox: Receiver<J::Message>) {
    loop {
        loop {
            match inbox.try_recv() {
                Ok(message) => job.receive(message),
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => return,
            }
        }
        match job.work(&mut Budget::new(Limit::Whole)) {
            Next::More => {}
            Next::Later => std::thread::sleep(Duration::from_millis(1)),
            Next::Idle => match inbox.recv() {
                Ok(message) => job.receive(message),
                Err(_) => return,
            },
            Next::Done => return,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MS: fn(u64) -> Duration = Duration::from_millis;

    #[test]
    fn a_timed_slice_follows_slow_frames_between_its_budget_and_the_cap() {
        // The first poll, and 60 Hz frames: the budget (a quarter of 16.7 ms is less).
        assert_eq!(slice_time(MS(6), None), MS(6));
        assert_eq!(slice_time(MS(6), Some(MS(17))), MS(6));
        // A 200 ms frame: a quarter of it.
        assert_eq!(slice_time(MS(6), Some(MS(200))), MS(50));
        // A 2 s frame (or a pause between polls): no more than the cap.
        assert_eq!(slice_time(MS(6), Some(MS(2000))), SLICE_CAP);
    }
}
