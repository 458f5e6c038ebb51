//! A GPU error scope's answer, natively: the device answers at once, so waiting is cheap.

/// The validation error that `scope` caught, if any.
pub fn scope_error(scope: wgpu::ErrorScopeGuard) -> Option<wgpu::Error> {
    pollster::block_on(scope.pop())
}
