//! Opening and saving scene files, and rendering and saving images: the File menu's and the
//! shortcuts' actions. A failure is an error message (the dialog shows it) and never changes
//! the scene.

use std::path::Path;

use super::ShadelabApp;
use crate::app::documents;
use crate::app::state::Edits;

impl ShadelabApp {
    /// Opens a scene file; on failure the current scene stays and a dialog says why.
    pub fn open(&mut self, path: &Path) {
        let before = Edits::of(&self.state.scene);
        match documents::open(&mut self.state, path) {
            Ok(()) => self.undoer.add_undo(&before),
            Err(message) => self.messages.error(message),
        }
    }

    pub(super) fn open_dialog(&mut self) {
        if let Some(path) = documents::ask_open() {
            self.open(&path);
        }
    }

    /// Saves to the current file, or asks where when there is none or `ask` is set.
    pub fn save(&mut self, ask: bool) {
        let path = match (&self.state.current_file, ask) {
            (Some(path), false) => Some(path.clone()),
            _ => documents::ask_save("Save scene", "ron", "scene.ron"),
        };
        if let Some(path) = path {
            self.save_to(&path);
        }
    }

    pub fn save_to(&mut self, path: &Path) {
        match documents::save(&mut self.state, path) {
            Ok(()) => self.messages.info(format!("saved {}", path.display())),
            Err(message) => self.messages.error(message),
        }
    }

    /// Renders the scene offscreen at `w`×`h` and writes it to `path` as PNG.
    pub fn save_image_to(&mut self, path: &Path, w: u32, h: u32) {
        let Some(gpu) = &self.gpu else {
            self.messages
                .error("No wgpu renderer: images cannot be rendered.");
            return;
        };
        let max = gpu.max_texture_side();
        if w > max || h > max {
            self.messages.error(format!(
                "{w}×{h} is larger than this GPU allows ({max} pixels per side)."
            ));
            return;
        }
        let result = gpu
            .render_image(&self.state.scene, self.msaa(), w, h)
            .and_then(|image| {
                crate::files::save_png_atomically(&image, path).map_err(|e| format!("{e:#}"))
            });
        match result {
            Ok(()) => self
                .messages
                .info(format!("saved {w}×{h} image to {}", path.display())),
            Err(message) => self.messages.error(message),
        }
    }
}
