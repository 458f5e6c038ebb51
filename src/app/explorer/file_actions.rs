//! Opening and saving scene files, and rendering and saving images: the File menu's and the
//! shortcuts' actions. A failure is an error message (the dialog shows it) and never changes
//! the scene; a save never overwrites another program's edit without asking.

use std::path::{Path, PathBuf};

use super::ShadelabApp;
use super::memory_guard;
use crate::app::disk_version::{OnDisk, on_disk};
use crate::app::documents;
use crate::app::file_dialog::FilePurpose;
use crate::app::open_windows::WindowId;
use crate::app::state::{AppState, Edits};
use crate::scene::Scene;

/// The scene as a document: what its file holds, for the window's title, which names the file
/// and marks unsaved changes.
#[derive(Default)]
pub(super) struct Document {
    /// The edits as last opened or saved; `None`: never saved, and not the default scene.
    pub saved: Option<Edits>,
    /// The title last sent to the window.
    pub title: String,
}

impl Document {
    /// The document at start: the current file's contents if it reads, else the default scene
    /// counts as saved (nothing to lose) and any other as unsaved.
    pub fn at_start(state: &AppState) -> Self {
        let from_file = state
            .current_file
            .as_deref()
            .and_then(|p| crate::scene::read_scene_file(p).ok())
            .map(|(scene, _)| Edits::of(&scene));
        let untouched = Edits::of(&Scene::default());
        let saved = from_file.or_else(|| {
            (state.current_file.is_none() && Edits::of(&state.scene) == untouched)
                .then_some(untouched)
        });
        Self {
            saved,
            title: String::new(),
        }
    }
}

impl ShadelabApp {
    /// The current scene file's name ("thesis.ron"), if it has one.
    pub(super) fn current_file_name(&self) -> Option<String> {
        let name = self.state.current_file.as_ref()?.file_name()?;
        Some(name.to_string_lossy().into_owned())
    }

    /// "thesis.ron * — shadelab": the scene's file (or "untitled") and "*" while it has edits
    /// that are not in it.
    pub fn window_title(&self) -> String {
        let name = self
            .current_file_name()
            .unwrap_or_else(|| "untitled".to_owned());
        let saved = self
            .document
            .saved
            .as_ref()
            .is_some_and(|edits| edits.matches(&self.state.scene));
        let marker = if saved { "" } else { " *" };
        format!("{name}{marker} — shadelab")
    }

    /// Sends the title to the window when it changed.
    pub(super) fn update_title(&mut self, ctx: &egui::Context) {
        let title = self.window_title();
        if title != self.document.title {
            crate::platform::host::set_title(ctx, &title);
            self.document.title = title;
        }
    }

    /// The scene as it is now is what its file holds.
    pub(super) fn mark_saved(&mut self) {
        self.document.saved = Some(Edits::of(&self.state.scene));
    }

    /// Opens a scene file; on failure the current scene stays and a dialog says why.
    pub fn open(&mut self, path: &Path) {
        self.open_with(path, |state, fits| documents::open(state, path, fits));
    }

    /// Opens a scene file's bytes, picked in a browser, as [`ShadelabApp::open`] opens a file.
    pub(super) fn open_bytes(&mut self, path: &Path, bytes: &[u8]) {
        self.open_with(path, |state, fits| {
            documents::open_bytes(state, path, bytes, fits)
        });
    }

    /// Adopts the scene that `read` makes of `path` (a file's or picked bytes'), refused like a
    /// bad file when the viewport could not draw it within the GPU budget.
    fn open_with(
        &mut self,
        path: &Path,
        read: impl FnOnce(&mut AppState, &dyn Fn(&Scene) -> Result<(), String>) -> Result<(), String>,
    ) {
        let before = Edits::of(&self.state.scene);
        let (gpu, size, msaa) = (self.gpu.as_ref(), self.view.pixels, self.state.msaa());
        let fits = |scene: &Scene| memory_guard::fits(gpu, scene, size, msaa);
        match read(&mut self.state, &fits) {
            Ok(()) => {
                self.undoer.add_undo(&before);
                self.mark_saved();
                self.messages.info(format!(
                    "Opened {}. Ctrl+Z brings back the scene you had.",
                    path.display()
                ));
            }
            Err(message) => self.messages.error(message),
        }
    }

    pub(super) fn open_dialog(&mut self) {
        self.ask_file(FilePurpose::OpenScene);
    }

    /// Saves to the current file, or asks where when there is none or `ask` is set. A current
    /// file that another program changed since it was opened or saved is not overwritten: the
    /// "changed on disk" dialog asks first (Ctrl+S comes here too).
    pub fn save(&mut self, ask: bool) {
        let current = self.state.current_file.clone().filter(|_| !ask);
        let Some(path) = current else {
            return self.ask_file(FilePurpose::SaveScene);
        };
        match on_disk(&path, self.state.current_file_version) {
            OnDisk::AsLastSeen => self.save_to(&path),
            OnDisk::Changed => {
                self.windows.changed_on_disk.path = path;
                self.state.windows.open(WindowId::ChangedOnDisk);
            }
            OnDisk::Deleted => {
                if self.write_scene(&path).is_some() {
                    self.messages.warn(format!(
                        "{} had been deleted by another program: saved it again",
                        path.display()
                    ));
                }
            }
        }
    }

    /// Saves to `path` now, whatever is there (its previous version is kept as `.bak`).
    pub fn save_to(&mut self, path: &Path) {
        if let Some(backup) = self.write_scene(path) {
            let line = match backup {
                Some(backup) => format!(
                    "saved {} (the previous version is {})",
                    crate::platform::user_file::describe(path),
                    backup.file_name().unwrap_or_default().to_string_lossy()
                ),
                None => format!("saved {}", crate::platform::user_file::describe(path)),
            };
            self.messages.info(line);
        }
    }

    /// Writes the scene; `Some(backup)` on success, else the error is reported.
    fn write_scene(&mut self, path: &Path) -> Option<Option<PathBuf>> {
        match documents::save(&mut self.state, path) {
            Ok(backup) => {
                self.mark_saved();
                Some(backup)
            }
            Err(message) => {
                self.messages.error(message);
                None
            }
        }
    }

    /// Replaces the scene with the file's version on disk, only if that version loads; else an
    /// error, and the scene stays. Undo brings the replaced scene's edits back.
    pub fn reload(&mut self, path: &Path) {
        let before = Edits::of(&self.state.scene);
        // Refused like a bad file when the viewport could not draw it within the GPU budget.
        let (gpu, size, msaa) = (self.gpu.as_ref(), self.view.pixels, self.state.msaa());
        let fits = |scene: &Scene| memory_guard::fits(gpu, scene, size, msaa);
        match documents::open(&mut self.state, path, fits) {
            Ok(()) => {
                self.undoer.add_undo(&before);
                self.mark_saved();
                self.messages
                    .info(format!("reloaded {} from disk", path.display()));
            }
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
        // The pixels come back when the GPU answers: at once natively, a frame or more later
        // in a browser (`gpu_reads`), and then go to `write_image`.
        match gpu.render_image(&self.state.scene, self.state.msaa(), w, h) {
            Ok(read) => self.queue_image_save(read, path.to_path_buf()),
            Err(message) => self.messages.error(message),
        }
    }

    /// Writes Save image's rendered `image` to `path` as PNG, once its pixels have arrived.
    pub(super) fn write_image(&mut self, path: &Path, image: &image::RgbaImage) {
        let (w, h) = image.dimensions();
        // The browser test compares these with the page's view.
        log::info!(
            "shadelab: image read back, {w}x{h}, samples {}",
            super::gpu_reads::samples(image)
        );
        // Natively the file at `path`; in a browser, a download of that name.
        match crate::platform::user_file::save_png(image, path).map_err(|e| format!("{e:#}")) {
            Ok(()) => self.messages.info(format!(
                "saved {w}×{h} image to {}",
                crate::platform::user_file::describe(path)
            )),
            Err(message) => self.messages.error(message),
        }
    }
}
