//! Threads, natively: as many workers as the machine has cores.

/// Worker threads the CPU work (the traced reference, ray-cast form factors) may start; 0:
/// none, run on the caller's thread.
pub fn worker_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
