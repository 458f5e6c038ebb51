//! Threads, natively: as many workers as the machine has cores.

/// Waits a little between polls of the GPU.
pub fn pause(duration: std::time::Duration) {
    std::thread::sleep(duration);
}

/// Worker threads the CPU work (the traced reference, ray-cast form factors) may start; 0:
/// none, run on the caller's thread.
pub fn worker_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
