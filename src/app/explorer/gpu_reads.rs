//! The window's read-backs on their way from the GPU: the inspector's GPU value, Save image's
//! pixels and the difference view's numbers. Each is started, polled at once (natively the
//! platform has waited for it, so it is there in the same frame, as before) and otherwise
//! polled from later frames, which egui repaints while any is on its way (a browser's GPU
//! answers between frames). Bounded: one texel (a newer click replaces it), one difference,
//! [`MAX_SAVES`] images.

use std::collections::VecDeque;
use std::path::PathBuf;

use super::ShadelabApp;
use crate::render::split::PendingDifference;
use crate::render::{PendingImage, PendingTexel};

/// Save image's renders on their way at once; a save beyond them is refused with a sentence.
pub const MAX_SAVES: usize = 4;

#[derive(Default)]
pub(super) struct GpuReads {
    /// The inspector's pixel (x, y) and its read.
    texel: Option<([u32; 2], PendingTexel)>,
    /// Save image's renders, oldest first.
    saves: VecDeque<ImageSave>,
    difference: Option<PendingDifference>,
}

struct ImageSave {
    read: PendingImage,
    path: PathBuf,
}

impl GpuReads {
    fn any(&self) -> bool {
        self.texel.is_some() || !self.saves.is_empty() || self.difference.is_some()
    }

    /// Whether the difference view's numbers are on their way (no second read is started).
    pub fn difference_pending(&self) -> bool {
        self.difference.is_some()
    }
}

impl ShadelabApp {
    /// Starts the inspector's read of pixel (x, y): the report shows the value when it comes,
    /// "waiting for the GPU…" until then. A newer click's read replaces an older one.
    pub(super) fn read_inspected_texel(&mut self, x: u32, y: u32) {
        let read = self.gpu.as_ref().and_then(|g| g.start_texel_read(x, y));
        self.reads.texel = read.map(|read| ([x, y], read));
        if let Some(report) = &mut self.windows.inspector.report {
            report.gpu = None;
            report.gpu_waiting = self.reads.texel.is_some();
        }
        self.poll_texel();
    }

    /// Starts Save image's read of `read` into `path`; refused while [`MAX_SAVES`] are on
    /// their way.
    pub(super) fn queue_image_save(&mut self, read: PendingImage, path: PathBuf) {
        if self.reads.saves.len() >= MAX_SAVES {
            self.messages.error(format!(
                "{MAX_SAVES} images are still waiting for the GPU: save {} again once they are \
                 saved.",
                path.display()
            ));
            return;
        }
        self.reads.saves.push_back(ImageSave { read, path });
        self.poll_saves();
    }

    /// Starts reading the difference view's numbers, unless a read is on its way.
    pub(super) fn read_difference(&mut self) {
        if self.reads.difference.is_some() {
            return;
        }
        self.reads.difference = self.gpu.as_ref().and_then(|g| g.start_difference());
        self.poll_difference();
    }

    /// Takes what has arrived; asks for another frame while anything is on its way.
    pub(super) fn poll_gpu_reads(&mut self, ctx: &egui::Context) {
        self.poll_texel();
        self.poll_saves();
        self.poll_difference();
        if self.reads.any() {
            ctx.request_repaint();
        }
    }

    fn poll_texel(&mut self) {
        let (Some(gpu), Some((at, read))) = (&self.gpu, &mut self.reads.texel) else {
            return;
        };
        let Some(value) = gpu.poll_texel(read) else {
            return;
        };
        let [x, y] = *at;
        self.reads.texel = None;
        let Some(report) = &mut self.windows.inspector.report else {
            return;
        };
        report.gpu_waiting = false;
        match value {
            Ok(p) => {
                report.gpu = Some(p);
                // The browser test reads the value from the page's console.
                log::info!(
                    "shadelab: inspected pixel ({x}, {y}): GPU ({}, {}, {})",
                    p[0],
                    p[1],
                    p[2]
                );
            }
            Err(why) => log::info!("the inspector's GPU value could not be read: {why}"),
        }
    }

    fn poll_saves(&mut self) {
        let Some(gpu) = &self.gpu else {
            return;
        };
        let mut arrived = Vec::new();
        self.reads
            .saves
            .retain_mut(|save| match gpu.poll_image(&mut save.read) {
                Some(image) => {
                    arrived.push((std::mem::take(&mut save.path), image));
                    false
                }
                None => true,
            });
        for (path, image) in arrived {
            match image {
                Ok(image) => self.write_image(&path, &image),
                Err(message) => self.messages.error(message),
            }
        }
    }

    fn poll_difference(&mut self) {
        let (Some(gpu), Some(read)) = (&self.gpu, &mut self.reads.difference) else {
            return;
        };
        if let Some(stats) = gpu.poll_difference(read) {
            self.view.difference = stats;
            self.reads.difference = None;
        }
    }
}

/// Samples across the grid of [`SAMPLES`] cells: each cell's middle pixel as "r,g,b", row by
/// row, for the browser test to compare an image that arrived with the page's view.
pub(super) fn samples(image: &image::RgbaImage) -> String {
    let (w, h) = image.dimensions();
    let [cols, rows] = SAMPLES;
    let mut out = Vec::with_capacity((cols * rows) as usize);
    for j in 0..rows {
        for i in 0..cols {
            let p = image.get_pixel((2 * i + 1) * w / (2 * cols), (2 * j + 1) * h / (2 * rows));
            out.push(format!("{},{},{}", p[0], p[1], p[2]));
        }
    }
    out.join(" ")
}

/// The grid of [`samples`]: columns, rows.
pub const SAMPLES: [u32; 2] = [16, 12];
