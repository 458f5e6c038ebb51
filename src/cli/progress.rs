//! Progress of long work on stderr, the same way for every command: on a terminal one line
//! rewritten in place a few times a second; otherwise (a log, a CI job, a pipe) plain lines at
//! a modest rate, every [`PLAIN_EVERY`] or each further tenth of the work, so a log shows that
//! the job lives without filling up.

use std::io::{IsTerminal as _, Write as _};
use std::time::{Duration, Instant};

/// A terminal's line is redrawn at most this often.
const TERMINAL_EVERY: Duration = Duration::from_millis(200);
/// A plain line is written at least this far apart, unless a tenth more of the work is done.
pub const PLAIN_EVERY: Duration = Duration::from_secs(2);

pub struct Progress {
    terminal: bool,
    start: Instant,
    /// When the last line was shown, and the tenths of the work done then.
    last: Option<(Instant, u32)>,
}

impl Progress {
    /// For stderr, as it is now.
    pub fn on_stderr() -> Self {
        Self::new(std::io::stderr().is_terminal(), Instant::now())
    }

    fn new(terminal: bool, start: Instant) -> Self {
        Self {
            terminal,
            start,
            last: None,
        }
    }

    pub fn elapsed(&self) -> Duration {
        self.start.elapsed()
    }

    /// Whether a line is due at `now` with `done` (0..=1) of the work done, if that is known.
    /// A plain line comes every [`PLAIN_EVERY`], or sooner when the work has passed another
    /// tenth.
    fn due(&mut self, now: Instant, done: Option<f32>) -> bool {
        let tenths = done.map_or(0, |d| (d.clamp(0.0, 1.0) * 10.0).floor() as u32);
        let (since, tenths_then) = self.last.unwrap_or((self.start, 0));
        let waited = now.duration_since(since);
        let due = if self.terminal {
            waited >= TERMINAL_EVERY
        } else {
            waited >= PLAIN_EVERY || tenths > tenths_then
        };
        if due {
            self.last = Some((now, tenths));
        }
        due
    }

    /// Shows `line()` if one is due (see [`Progress::due`]); `line` is only built then.
    pub fn update(&mut self, done: Option<f32>, line: impl FnOnce() -> String) {
        if !self.due(Instant::now(), done) {
            return;
        }
        let mut err = std::io::stderr().lock();
        if self.terminal {
            let _ = write!(err, "\r\x1b[K{}", line());
        } else {
            let _ = writeln!(err, "{}", line());
        }
        let _ = err.flush();
    }

    /// The last line, which ends the one a terminal was rewriting.
    pub fn finish(&self, line: &str) {
        if self.terminal {
            eprintln!("\r\x1b[K{line}");
        } else {
            eprintln!("{line}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_lines_come_every_two_seconds_or_each_tenth() {
        let start = Instant::now();
        let at = |ms: u64| start + Duration::from_millis(ms);
        let mut plain = Progress::new(false, start);
        assert!(!plain.due(at(100), Some(0.05)), "nothing new yet");
        assert!(plain.due(at(150), Some(0.10)), "a tenth done");
        assert!(!plain.due(at(300), Some(0.15)));
        assert!(
            !plain.due(at(2100), Some(0.19)),
            "1.95 s since the last line"
        );
        assert!(
            plain.due(at(2200), Some(0.19)),
            "2.05 s since the last line"
        );
        // Work of unknown length: every two seconds.
        let mut unknown = Progress::new(false, start);
        let shown = (1..=100).filter(|i| unknown.due(at(i * 100), None)).count();
        assert_eq!(shown, 5, "10 s of updates every 100 ms");
    }

    #[test]
    fn a_terminal_line_is_redrawn_a_few_times_a_second() {
        let start = Instant::now();
        let mut terminal = Progress::new(true, start);
        let shown = (1..=100)
            .filter(|i| {
                terminal.due(
                    start + Duration::from_millis(i * 10),
                    Some(*i as f32 / 100.0),
                )
            })
            .count();
        assert_eq!(shown, 5, "1 s of updates every 10 ms");
    }
}
