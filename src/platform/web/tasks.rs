//! Threads in a browser: wasm32-unknown-unknown has none (spawning panics), so CPU work runs on
//! the caller's thread.

/// Worker threads the CPU work may start: none here (see the native one).
pub fn worker_threads() -> usize {
    0
}
