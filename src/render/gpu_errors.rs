//! wgpu reports validation errors nobody caught to a handler that panics by default. This log
//! replaces it: each distinct message is kept once with a count, so the app can show it in its
//! status bar and keep running. Bounded: at most [`MAX_DISTINCT`] messages are remembered.

use std::sync::{Arc, Mutex};

pub const MAX_DISTINCT: usize = 32;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoggedError {
    pub message: String,
    pub count: u64,
}

#[derive(Clone, Default)]
pub struct GpuErrorLog {
    errors: Arc<Mutex<Vec<LoggedError>>>,
}

impl GpuErrorLog {
    /// Makes a log and installs it as `device`'s uncaptured-error handler.
    pub fn install(device: &wgpu::Device) -> Self {
        let log = Self::default();
        let sink = log.clone();
        device.on_uncaptured_error(Arc::new(move |error: wgpu::Error| {
            let message = error.to_string();
            log::error!("GPU error: {message}");
            sink.record(message);
        }));
        log
    }

    pub fn record(&self, message: String) {
        let Ok(mut errors) = self.errors.lock() else {
            return;
        };
        if let Some(known) = errors.iter_mut().find(|e| e.message == message) {
            known.count += 1;
        } else {
            if errors.len() >= MAX_DISTINCT {
                errors.remove(0);
            }
            errors.push(LoggedError { message, count: 1 });
        }
    }

    /// The distinct errors so far, oldest first.
    pub fn errors(&self) -> Vec<LoggedError> {
        self.errors.lock().map(|e| e.clone()).unwrap_or_default()
    }

    /// The newest error, for a one-line status.
    pub fn latest(&self) -> Option<LoggedError> {
        self.errors.lock().ok().and_then(|e| e.last().cloned())
    }
}

/// Runs `create` inside a validation error scope: a failure comes back as an error naming
/// `what` was being created, instead of reaching the uncaptured-error handler.
pub fn catch<T>(
    device: &wgpu::Device,
    what: &str,
    create: impl FnOnce() -> T,
) -> Result<T, String> {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let value = create();
    match crate::platform::gpu::scope_error(scope) {
        None => Ok(value),
        Some(error) => Err(format!("creating {what} failed: {error}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeats_are_counted_not_stored_again() {
        let log = GpuErrorLog::default();
        for _ in 0..3 {
            log.record("a".into());
        }
        log.record("b".into());
        assert_eq!(
            log.errors(),
            vec![
                LoggedError {
                    message: "a".into(),
                    count: 3
                },
                LoggedError {
                    message: "b".into(),
                    count: 1
                }
            ]
        );
        for i in 0..100 {
            log.record(format!("distinct {i}"));
        }
        assert_eq!(log.errors().len(), MAX_DISTINCT);
    }
}
