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
