//! GPU answers (an error scope, a read-back's mapping), natively: the device answers at once,
//! so waiting is cheap.

/// What a GPU callback (a buffer mapping) sent on `receiver`, after a waiting poll: natively
/// the poll has run it, or runs it on the next.
pub fn answer<T>(receiver: &std::sync::mpsc::Receiver<T>) -> Result<T, String> {
    receiver.recv().map_err(|e| e.to_string())
}

/// The validation error that `scope` caught, if any.
pub fn scope_error(scope: wgpu::ErrorScopeGuard) -> Option<wgpu::Error> {
    pollster::block_on(scope.pop())
}

/// Lets a GPU answer just asked for (a read-back's mapping) arrive within the call: natively
/// the GPU answers at once, so this waits until `arrived` says it has, and the window's polled
/// read-backs behave as the blocking ones. Bounded, as a mapping's callback can come one poll
/// after its copy finished and a lost device must not hang the window.
pub fn settle(device: &wgpu::Device, arrived: &dyn Fn() -> bool) -> Result<(), wgpu::PollError> {
    for _ in 0..1000 {
        device.poll(wgpu::PollType::wait_indefinitely())?;
        if arrived() {
            break;
        }
        super::tasks::pause(std::time::Duration::from_millis(1));
    }
    Ok(())
}

/// Waits until the GPU has finished submission `index`.
pub fn wait_for_submission(
    device: &wgpu::Device,
    index: wgpu::SubmissionIndex,
) -> Result<(), wgpu::PollError> {
    device
        .poll(wgpu::PollType::Wait {
            submission_index: Some(index),
            timeout: None,
        })
        .map(|_| ())
}
