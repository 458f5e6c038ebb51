//! "Scene changed on disk": what Save does when another program changed the current file since
//! shadelab opened or last saved it. Nothing is written until the user says Overwrite (or picks
//! another file).

use std::path::PathBuf;

use crate::app::open_windows::WindowId;
use crate::app::window::{AppContext, AppRequest, AppWindow};

/// The question, about this file, until answered.
#[derive(Default)]
pub struct ChangedOnDiskWindow {
    pub path: PathBuf,
}

/// The answers.
#[derive(Clone, Copy)]
enum Choice {
    Overwrite,
    SaveAs,
    Reload,
    Cancel,
}

impl AppWindow for ChangedOnDiskWindow {
    fn id(&self) -> WindowId {
        WindowId::ChangedOnDisk
    }

    fn show(
        &mut self,
        ui: &mut egui::Ui,
        open: &mut bool,
        cx: &mut AppContext<'_>,
    ) -> Option<AppRequest> {
        let ctx = ui.ctx();
        let path = &self.path;
        let backup = crate::files::backup_path(path);
        let backup = backup.file_name().unwrap_or_default().to_string_lossy();
        let mut choice = None;
        // No close button: the question needs one of its answers.
        egui::Window::new(WindowId::ChangedOnDisk.name())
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
                            Choice::Overwrite,
                            format!(
                                "Save this scene over it; the version on disk is kept as {backup}."
                            ),
                        ),
                        (
                            "Save as…",
                            Choice::SaveAs,
                            "Save this scene to another file; this one stays as it is.".into(),
                        ),
                        (
                            "Reload",
                            Choice::Reload,
                            "Open the version on disk instead of this scene (Ctrl+Z undoes it)."
                                .into(),
                        ),
                        ("Cancel", Choice::Cancel, "Save nothing now.".into()),
                    ];
                    for (label, answer, hint) in buttons {
                        if ui.button(label).on_hover_text(hint).clicked() {
                            choice = Some(answer);
                        }
                    }
                });
            });
        let choice = choice?;
        *open = false;
        let path = std::mem::take(&mut self.path);
        match choice {
            Choice::Overwrite => Some(AppRequest::SaveTo(path)),
            Choice::SaveAs => Some(AppRequest::SaveAs),
            Choice::Reload => Some(AppRequest::Reload(path)),
            Choice::Cancel => {
                cx.messages.info(format!(
                    "not saved: {} is as the other program left it",
                    path.display()
                ));
                None
            }
        }
    }
}
