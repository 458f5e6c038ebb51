//! The explorer's own windows: the error dialog (the message log's latest error, until
//! dismissed) and "Save image". Which are open is session state, never persisted.

use super::ShadelabApp;
use crate::app::documents;

#[derive(Default)]
pub(super) struct Dialogs {
    /// The help window (F1).
    pub show_help: bool,
    /// The "Save image" window, while open.
    pub save_image: Option<SaveImageDialog>,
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

    pub(super) fn save_image_dialog(&mut self, ctx: &egui::Context) {
        let Some(dialog) = &mut self.dialogs.save_image else {
            return;
        };
        let mut open = true;
        let mut chosen = None;
        let viewport = self.view.pixels;
        egui::Window::new("Save image")
            .collapsible(false)
            .resizable(false)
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
        if let Some([w, h]) = chosen
            && let Some(path) = documents::ask_save("Save image", "png", "shadelab.png")
        {
            self.dialogs.save_image = None;
            self.save_image_to(&path, w, h);
        }
    }
}
