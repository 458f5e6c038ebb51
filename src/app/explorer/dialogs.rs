//! The explorer's own windows: the error dialog (the message log's latest error, until
//! dismissed), "Save image" and "Scene changed on disk". Which are open is session state,
//! never persisted.

use std::path::PathBuf;

use super::ShadelabApp;
use crate::app::file_dialog::FilePurpose;

#[derive(Default)]
pub(super) struct Dialogs {
    /// The help window (F1).
    pub show_help: bool,
    /// The "Save image" window, while open.
    pub save_image: Option<SaveImageDialog>,
    /// Save found this file changed by another program: the question, until answered.
    pub changed_on_disk: Option<PathBuf>,
}

/// The answers to "Scene changed on disk".
#[derive(Clone, Copy)]
enum OnDiskChoice {
    Overwrite,
    SaveAs,
    Reload,
    Cancel,
}

/// The "Save image" window's choices.
pub(super) struct SaveImageDialog {
    pub size: [u32; 2],
}

impl ShadelabApp {
    /// "Something went wrong" while an error has not been dismissed.
    pub(super) fn error_dialog(&mut self, ctx: &egui::Context) {
        let Some(error) = self.messages.unseen_error() else {
            return;
        };
        let message = error.text.clone();
        let mut open = true;
        let mut dismissed = false;
        egui::Window::new("Something went wrong")
            .collapsible(false)
            .resizable(false)
            .open(&mut open)
            .show(ctx, |ui| {
                ui.label(message);
                ui.label("The current scene was not changed.");
                dismissed = ui.button("OK").clicked();
            });
        if dismissed || !open {
            self.messages.dismiss_error();
        }
    }

    /// "Scene changed on disk": what Save does when another program changed the current file.
    /// Nothing is written until the user says Overwrite (or picks another file).
    pub(super) fn changed_on_disk_dialog(&mut self, ctx: &egui::Context) {
        let Some(path) = self.dialogs.changed_on_disk.clone() else {
            return;
        };
        let backup = crate::files::backup_path(&path);
        let backup = backup.file_name().unwrap_or_default().to_string_lossy();
        let mut choice = None;
        egui::Window::new("Scene changed on disk")
            .collapsible(false)
            .resizable(false)
            .pivot(egui::Align2::CENTER_CENTER)
            .default_pos(ctx.content_rect().center())
            .show(ctx, |ui| {
                ui.label(format!(
                    "{} was changed by another program since shadelab opened or last saved it.",
                    path.display()
                ));
                ui.label("Saving over it would replace those changes.");
                ui.horizontal(|ui| {
                    let buttons = [
                        (
                            "Overwrite",
                            OnDiskChoice::Overwrite,
                            format!(
                                "Save this scene over it; the version on disk is kept as {backup}."
                            ),
                        ),
                        (
                            "Save as…",
                            OnDiskChoice::SaveAs,
                            "Save this scene to another file; this one stays as it is.".into(),
                        ),
                        (
                            "Reload",
                            OnDiskChoice::Reload,
                            "Open the version on disk instead of this scene (Ctrl+Z undoes it)."
                                .into(),
                        ),
                        ("Cancel", OnDiskChoice::Cancel, "Save nothing now.".into()),
                    ];
                    for (label, answer, hint) in buttons {
                        if ui.button(label).on_hover_text(hint).clicked() {
                            choice = Some(answer);
                        }
                    }
                });
            });
        let Some(choice) = choice else {
            return;
        };
        self.dialogs.changed_on_disk = None;
        match choice {
            OnDiskChoice::Overwrite => self.save_to(&path),
            OnDiskChoice::SaveAs => self.save(true),
            OnDiskChoice::Reload => self.reload(&path),
            OnDiskChoice::Cancel => self.messages.info(format!(
                "not saved: {} is as the other program left it",
                path.display()
            )),
        }
    }

    pub(super) fn save_image_dialog(&mut self, ctx: &egui::Context) {
        let area = self.below_top_bar(ctx);
        let Some(dialog) = &mut self.dialogs.save_image else {
            return;
        };
        let mut open = true;
        let mut chosen = None;
        let viewport = self.view.pixels;
        egui::Window::new("Save image")
            .collapsible(false)
            .resizable(false)
            .default_pos(area.left_top() + egui::vec2(16.0, 16.0))
            .constrain_to(area)
            .open(&mut open)
            .show(ctx, |ui| {
                ui.radio_value(
                    &mut dialog.size,
                    viewport,
                    format!("viewport size ({}×{})", viewport[0], viewport[1]),
                );
                ui.radio_value(&mut dialog.size, [1920, 1080], "1920×1080");
                ui.radio_value(&mut dialog.size, [3840, 2160], "3840×2160 (4K)");
                ui.horizontal(|ui| {
                    ui.label("custom");
                    ui.add(
                        egui::DragValue::new(&mut dialog.size[0])
                            .range(1..=16384)
                            .suffix(" px wide"),
                    );
                    ui.add(
                        egui::DragValue::new(&mut dialog.size[1])
                            .range(1..=16384)
                            .suffix(" px high"),
                    );
                });
                ui.label(
                    "Rendered offscreen with the current model, so any size works up to the \
                     GPU's limit.",
                );
                if ui.button("Save PNG…").clicked() {
                    chosen = Some(dialog.size);
                }
            });
        if !open {
            self.dialogs.save_image = None;
        }
        if let Some(size) = chosen {
            self.dialogs.save_image = None;
            self.ask_file(FilePurpose::SaveImage { size });
        }
    }
}
