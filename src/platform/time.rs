//! Clocks. `web_time` is std's own `Instant` natively and the browser's `performance.now()` on
//! the web, where `std::time::Instant::now` panics: one type, so nothing else needs a seam.
//! (Wall-clock times stay `std::time::SystemTime`: they are only read beside files, which a
//! browser build never touches.)

pub use web_time::Instant;
