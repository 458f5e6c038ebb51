//! The process's CPU time (user + system, every thread) from `getrusage(RUSAGE_SELF)`.
//!
//! A software adapter (llvmpipe) rasterises on worker threads of this very process, so the CPU
//! time they spend is the frame's cost in cycles actually run: a core taken away by another
//! process stops the clock instead of stretching the figure, as it stretches wall-clock and
//! timestamp times. The standard library cannot read it, hence `libc` on unix; elsewhere
//! (Windows, the web) there is no figure, never a zero.

use std::time::Duration;

/// User + system CPU time this process has used so far; `None` where the platform has no
/// `getrusage` or the call failed.
pub fn process_cpu_time() -> Option<Duration> {
    imp::process_cpu_time()
}

#[cfg(unix)]
mod imp {
    use std::time::Duration;

    #[allow(unsafe_code)]
    pub fn process_cpu_time() -> Option<Duration> {
        // SAFETY: `getrusage` only writes the struct it is given, which lives on this stack
        // frame and is plain data (all-zero is a valid value); RUSAGE_SELF is always valid.
        let usage = unsafe {
            let mut usage: libc::rusage = std::mem::zeroed();
            (libc::getrusage(libc::RUSAGE_SELF, &mut usage) == 0).then_some(usage)
        }?;
        let time = |t: libc::timeval| {
            let seconds = u64::try_from(t.tv_sec).ok()?;
            let micros = u32::try_from(t.tv_usec).ok()?;
            Some(Duration::from_secs(seconds) + Duration::from_micros(u64::from(micros)))
        };
        Some(time(usage.ru_utime)? + time(usage.ru_stime)?)
    }
}

#[cfg(not(unix))]
mod imp {
    pub fn process_cpu_time() -> Option<std::time::Duration> {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Spinning for a while uses CPU time; how much is not asserted (no timed tests), only
    /// that the clock exists on unix and does not run backwards.
    #[test]
    fn the_process_clock_moves_forward_with_work() {
        let before = process_cpu_time();
        assert_eq!(
            before.is_some(),
            cfg!(unix),
            "getrusage on unix, nothing elsewhere"
        );
        let Some(before) = before else {
            return;
        };
        let mut x = 0u64;
        for i in 0..2_000_000u64 {
            x = std::hint::black_box(x.wrapping_mul(31).wrapping_add(i));
        }
        let after = process_cpu_time().expect("a second reading");
        assert!(after >= before, "{before:?} then {after:?}");
        std::hint::black_box(x);
    }
}
