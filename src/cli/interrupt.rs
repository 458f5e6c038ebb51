//! Ctrl+C (SIGINT) and SIGTERM during long work: while an [`Interrupt`] is held, either only
//! sets a flag, which the work checks between steps to stop and save what it has (the
//! radiosity solve writes its solution so far). A second signal, or one after the
//! [`Interrupt`] is dropped, ends the process at once, as it would have without the catch.

use signal_hook::consts::{SIGINT, SIGTERM};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// The work stopped at a signal: the command exits 128 + the signal's number (130 for
/// Ctrl+C, 143 for SIGTERM), as a shell reports a process ended by it.
#[derive(Debug, thiserror::Error)]
#[error("{what}")]
pub struct Interrupted {
    pub signal: Signal,
    /// What was stopped and what was kept.
    pub what: String,
}

impl Interrupted {
    pub fn exit_code(&self) -> u8 {
        128 + self.signal.number()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    Interrupt,
    Terminate,
}

impl Signal {
    fn number(self) -> u8 {
        match self {
            Signal::Interrupt => 2,
            Signal::Terminate => 15,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Signal::Interrupt => "SIGINT (Ctrl+C)",
            Signal::Terminate => "SIGTERM",
        }
    }
}

/// Signals caught while this lives; dropped, they act as before.
pub struct Interrupt {
    interrupt: Arc<AtomicBool>,
    terminate: Arc<AtomicBool>,
}

impl Interrupt {
    /// Catches SIGINT and SIGTERM. Where they cannot be caught, the flags are never set and
    /// the signals end the process as usual.
    pub fn catch() -> Self {
        let this = Self {
            interrupt: Arc::default(),
            terminate: Arc::default(),
        };
        for (signal, flag) in [(SIGINT, &this.interrupt), (SIGTERM, &this.terminate)] {
            // First the exit for a second signal (it acts only once the flag is set),
            // then the flag: a handler's actions run in the order registered.
            // Where the first cannot be registered, neither is the second.
            let code = 128 + signal;
            if signal_hook::flag::register_conditional_shutdown(signal, code, Arc::clone(flag))
                .is_ok()
            {
                let _ = signal_hook::flag::register(signal, Arc::clone(flag));
            }
        }
        this
    }

    /// The signal that arrived, if one has.
    pub fn received(&self) -> Option<Signal> {
        if self.terminate.load(Ordering::SeqCst) {
            Some(Signal::Terminate)
        } else if self.interrupt.load(Ordering::SeqCst) {
            Some(Signal::Interrupt)
        } else {
            None
        }
    }
}

/// The handlers cannot be taken back (signal-hook leaves its handler installed), so they are
/// left armed: with the flags set, the next signal ends the process at once.
impl Drop for Interrupt {
    fn drop(&mut self) {
        self.interrupt.store(true, Ordering::SeqCst);
        self.terminate.store(true, Ordering::SeqCst);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_codes_are_the_shells() {
        let stopped = |signal| Interrupted {
            signal,
            what: String::new(),
        };
        assert_eq!(stopped(Signal::Interrupt).exit_code(), 130);
        assert_eq!(stopped(Signal::Terminate).exit_code(), 143);
    }
}
