//! A GPU error scope's answer, natively: the device answers at once, so waiting is cheap.

/// What a GPU callback (a buffer mapping) sent on `receiver`, after a waiting poll: natively
/// the poll has run it, or runs it on the next.
pub fn answer<T>(receiver: &std::sync::mpsc::Receiver<T>) -> Result<T, String> {
    receiver.recv().map_err(|e| e.to_string())
}

/// The validation error that `scope` caught, if any.
pub fn scope_error(scope: wgpu::ErrorScopeGuard) -> Option<wgpu::Error> {
    pollster::block_on(scope.pop())
}
