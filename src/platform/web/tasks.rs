//! Threads in a browser: wasm32-unknown-unknown has none (spawning panics), so CPU work runs on
//! the caller's thread.

/// Does not wait: the page's one thread cannot sleep (std's sleep panics here).
pub fn pause(_duration: std::time::Duration) {}

/// Worker threads the CPU work may start: none here (see the native one).
pub fn worker_threads() -> usize {
    0
}
