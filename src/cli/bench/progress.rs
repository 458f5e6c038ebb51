//! The bench's progress on stderr, so stdout holds only the results.

use std::io::{IsTerminal, Write as _};
use std::time::Instant;

/// A bar redrawn in place on a terminal, a line per step otherwise (a log keeps every line).
pub struct Progress {
    total: usize,
    tty: bool,
    start: Instant,
}

impl Progress {
    pub fn new(total: usize) -> Self {
        Self {
            total,
            tty: std::io::stderr().is_terminal(),
            start: Instant::now(),
        }
    }

    /// Step `done` (0-based) of the total begins.
    pub fn step(&mut self, done: usize, label: &str) {
        let elapsed = self.start.elapsed().as_secs_f64();
        if self.tty {
            const BAR: usize = 24;
            let filled = BAR * done / self.total.max(1);
            eprint!(
                "\r\x1b[K[{}{}] {}/{} {elapsed:.0} s  {label}",
                "#".repeat(filled),
                "-".repeat(BAR - filled),
                done + 1,
                self.total,
            );
            let _ = std::io::stderr().flush();
        } else {
            eprintln!(
                "bench: {}/{} ({elapsed:.0} s): {label}",
                done + 1,
                self.total
            );
        }
    }

    pub fn finish(&self) {
        let elapsed = self.start.elapsed().as_secs_f64();
        if self.tty {
            eprintln!("\r\x1b[Kbench: done in {elapsed:.1} s");
        } else {
            eprintln!("bench: done in {elapsed:.1} s");
        }
    }
}
