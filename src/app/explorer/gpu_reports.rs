//! GPU problems into the message log: a driver with a known problem (once, at the first frame),
//! an uncaptured GPU error (with how often it happened) and the viewport's last rendering
//! error. The errors are polled every frame but reported only when they change, so the log
//! holds each once.

use crate::app::messages::Messages;
use crate::app::viewport::WindowGpu;
use crate::render::gpu_errors::LoggedError;

#[derive(Default)]
pub(super) struct GpuReports {
    driver_checked: bool,
    last_error: Option<LoggedError>,
    last_render_error: Option<String>,
}

impl GpuReports {
    pub fn poll(&mut self, gpu: &WindowGpu, messages: &mut Messages) {
        if !self.driver_checked {
            self.driver_checked = true;
            if let Some(warning) = gpu.driver_warning() {
                log::warn!("{warning}");
                messages.warn(format!("Driver: {warning}"));
            }
        }
        let render_error = gpu.render_error();
        if render_error.is_some() && render_error != self.last_render_error {
            messages.warn(render_error.clone().unwrap_or_default());
        }
        self.last_render_error = render_error;
        if let Some(latest) = gpu.latest_error()
            && self.last_error.as_ref() != Some(&latest)
        {
            messages.warn(describe(&latest));
            self.last_error = Some(latest);
        }
    }
}

fn describe(error: &LoggedError) -> String {
    if error.count > 1 {
        format!("GPU error (×{}): {}", error.count, error.message)
    } else {
        format!("GPU error: {}", error.message)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_repeated_gpu_error_says_how_often() {
        let once = LoggedError {
            message: "Buffer usage".into(),
            count: 1,
        };
        assert_eq!(describe(&once), "GPU error: Buffer usage");
        let twice = LoggedError { count: 2, ..once };
        assert_eq!(describe(&twice), "GPU error (×2): Buffer usage");
    }
}
