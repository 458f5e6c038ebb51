//! Clocks. `web_time` is std's own `Instant` natively and the browser's `performance.now()` on
//! the web, where `std::time::Instant::now` panics: one type, so nothing else needs a seam.
//! Wall-clock times stay `std::time::SystemTime` (file times are); [`now`] reads one in a
//! browser too.

pub use web_time::Instant;

/// The wall clock as std's `SystemTime` (what file times and the time stamps are): std's own
/// `SystemTime::now` panics in a browser, `web_time`'s reads `Date.now()` there and is std's
/// natively.
pub fn now() -> std::time::SystemTime {
    let since = web_time::SystemTime::now()
        .duration_since(web_time::UNIX_EPOCH)
        .unwrap_or_default();
    std::time::UNIX_EPOCH + since
}

/// The clock's step: the smallest time between two readings that differ. Natively tens of
/// nanoseconds; a browser coarsens `performance.now()` (0.1 ms in Chromium without
/// cross-origin isolation, 1 ms in Firefox), so a short CPU time reads as 0 or one step there.
/// Measured once (at most a few of the clock's steps).
pub fn resolution() -> std::time::Duration {
    static STEP: std::sync::OnceLock<std::time::Duration> = std::sync::OnceLock::new();
    *STEP.get_or_init(|| {
        // The smallest of a few steps: a reading taken just before a tick gives a short one.
        (0..3)
            .map(|_| {
                let start = Instant::now();
                loop {
                    let step = start.elapsed();
                    if !step.is_zero() {
                        break step;
                    }
                }
            })
            .min()
            .unwrap_or_default()
    })
}
