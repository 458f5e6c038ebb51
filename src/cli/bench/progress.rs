//! The bench's progress on stderr, so stdout holds only the results: which case runs, the time
//! so far and an estimate of the time left.
//!
//! Cases differ in cost by orders of magnitude (an 8×8 sphere at 640×360 against a 1024×1024
//! one at 1920×1080), so the estimate weighs each case by the work it draws (see
//! [`case_weight`]) and scales the time spent so far per unit of weight.

use std::io::{IsTerminal, Write as _};
use std::time::Instant;

/// A bar redrawn in place on a terminal, a line per step otherwise (a log keeps every line).
pub struct Progress {
    /// Each step's weight, in the order they run.
    weights: Vec<f64>,
    tty: bool,
    start: Instant,
}

/// The relative cost of a case: its pixels, and its vertices lit once per light (the per-vertex
/// models) and transformed by every model.
pub fn case_weight(width: u32, height: u32, vertices: u64, lights: usize) -> f64 {
    f64::from(width) * f64::from(height) + 4.0 * vertices as f64 * (1 + lights) as f64
}

impl Progress {
    pub fn new(weights: Vec<f64>) -> Self {
        Self {
            weights,
            tty: std::io::stderr().is_terminal(),
            start: Instant::now(),
        }
    }

    /// Step `done` (0-based) of the total begins.
    pub fn step(&mut self, done: usize, label: &str) {
        let elapsed = self.start.elapsed().as_secs_f64();
        let total = self.weights.len();
        let left = match eta(&self.weights, done, elapsed) {
            Some(s) => format!(", about {} left", duration(s)),
            None => String::new(),
        };
        if self.tty {
            const BAR: usize = 24;
            let filled = BAR * done / total.max(1);
            eprint!(
                "\r\x1b[K[{}{}] {}/{total} {}{left}  {label}",
                "#".repeat(filled),
                "-".repeat(BAR - filled),
                done + 1,
                duration(elapsed),
            );
            let _ = std::io::stderr().flush();
        } else {
            eprintln!(
                "bench: {}/{total} ({}{left}): {label}",
                done + 1,
                duration(elapsed)
            );
        }
    }

    pub fn finish(&self) {
        let elapsed = duration(self.start.elapsed().as_secs_f64());
        if self.tty {
            eprintln!("\r\x1b[Kbench: done in {elapsed}");
        } else {
            eprintln!("bench: done in {elapsed}");
        }
    }
}

/// Seconds left when step `done` begins after `elapsed` seconds: the rate of the steps done so
/// far, per unit of weight, times the weight left. `None` before anything has been measured.
fn eta(weights: &[f64], done: usize, elapsed: f64) -> Option<f64> {
    let finished: f64 = weights.iter().take(done).sum();
    let left: f64 = weights.iter().skip(done).sum();
    (finished > 0.0 && elapsed > 0.0).then(|| elapsed / finished * left)
}

/// "42 s", "3 min 05 s".
fn duration(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    if s < 60 {
        format!("{s} s")
    } else {
        format!("{} min {:02} s", s / 60, s % 60)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_estimate_scales_by_weight_not_by_step_count() {
        // One light case done in 10 s; a case three times as heavy is left: 30 s.
        assert_eq!(eta(&[1.0, 3.0], 1, 10.0), Some(30.0));
        assert_eq!(eta(&[1.0, 3.0], 0, 0.0), None);
        assert_eq!(eta(&[2.0, 2.0], 2, 8.0), Some(0.0));
        assert!(case_weight(1920, 1080, 0, 1) > case_weight(640, 360, 0, 1));
        assert!(case_weight(640, 360, 1 << 20, 8) > case_weight(640, 360, 1 << 20, 1));
    }

    #[test]
    fn durations_read_as_people_write_them() {
        assert_eq!(duration(42.4), "42 s");
        assert_eq!(duration(185.0), "3 min 05 s");
    }
}
