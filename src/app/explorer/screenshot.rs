//! `--screenshot-after N FILE`: saves the window after N frames, then closes it (CI's window
//! test and README pictures).

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set when a screenshot could not be saved, so that the command exits non-zero once the
/// window has closed (the window closes either way).
static FAILED: AtomicBool = AtomicBool::new(false);

/// Whether a `--screenshot-after` screenshot failed in this process.
pub fn failed() -> bool {
    FAILED.load(Ordering::SeqCst)
}

pub(super) struct ScreenshotPlan {
    after_frames: u64,
    path: PathBuf,
    requested: bool,
    /// Set by egui's screenshot callback, which runs after this frame.
    done: Arc<AtomicBool>,
}

impl ScreenshotPlan {
    pub fn new(after_frames: u64, path: PathBuf) -> Self {
        Self {
            after_frames,
            path,
            requested: false,
            done: Arc::new(AtomicBool::new(false)),
        }
    }

    /// Call every frame with the frames drawn so far: asks for the screenshot once they are
    /// enough, and closes the window once it is saved.
    pub fn tick(&mut self, ctx: &egui::Context, frames: u64) {
        if self.done.load(Ordering::SeqCst) {
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            return;
        }
        if frames >= self.after_frames && !self.requested {
            self.requested = true;
            let (path, done, repaint) = (self.path.clone(), self.done.clone(), ctx.clone());
            ctx.request_screenshot(move |image| {
                let pixels: Vec<u8> = image.pixels.iter().flat_map(|c| c.to_array()).collect();
                let saved =
                    image::RgbaImage::from_raw(image.size[0] as u32, image.size[1] as u32, pixels)
                        .map(|img| crate::files::save_png_atomically(&img, &path));
                // The window closes either way; the command line's caller reads stderr.
                match saved {
                    Some(Ok(())) => eprintln!("shadelab: saved screenshot to {}", path.display()),
                    Some(Err(e)) => {
                        FAILED.store(true, Ordering::SeqCst);
                        eprintln!("shadelab: error: {e:#}");
                    }
                    None => {
                        FAILED.store(true, Ordering::SeqCst);
                        eprintln!("shadelab: error: screenshot has an unexpected size");
                    }
                }
                done.store(true, Ordering::SeqCst);
                repaint.request_repaint();
            });
        }
        // Keep frames coming until the screenshot is taken, even in an idle window.
        ctx.request_repaint();
    }
}
