//! Closing the window never loses an edit without asking. A clean exit autosaves the scene and
//! the next start opens it; but when the autosave cannot write (a read-only, full or missing
//! data directory) and the scene has edits that are in no file, closing would throw them
//! away. Then the close is cancelled and a dialog asks: Save as… / Discard / Cancel.

use super::ShadelabApp;

#[derive(Default)]
pub(super) struct CloseGuard {
    /// Why the edits cannot be kept (the autosave's error), while the dialog asks.
    asking: Option<String>,
    /// The user chose Save as…: close once the scene is in a file.
    close_after_save: bool,
    /// The user chose Discard: let the next close through.
    discarded: bool,
}

enum Answer {
    SaveAs,
    Discard,
    Cancel,
}

impl ShadelabApp {
    /// Call once per frame: intercepts the window's close while edits would be lost, and shows
    /// the question.
    pub(super) fn guard_close(&mut self, ctx: &egui::Context) {
        if self.close.close_after_save && self.edits_in_a_file() {
            self.close.close_after_save = false;
            self.close.discarded = true;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        if ctx.input(|i| i.viewport().close_requested()) && !self.close.discarded {
            // The autosave is tried once more now: a disk that was full may have room again.
            let failed = self.session.save_now(&self.state.scene);
            if let Some(why) = failed.filter(|_| !self.edits_in_a_file()) {
                ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
                self.close.asking = Some(why);
            }
        }
        let Some(why) = self.close.asking.clone() else {
            return;
        };
        let mut answer = None;
        egui::Window::new("Close without your edits?")
            .collapsible(false)
            .resizable(false)
            .default_width(460.0)
            .pivot(egui::Align2::CENTER_CENTER)
            .default_pos(ctx.content_rect().center())
            .show(ctx, |ui| {
                ui.label(format!(
                    "The scene has edits that are in no file, and the autosave that would keep \
                     them for the next start failed: {why}."
                ));
                ui.label("Save the scene to a file first, or close and lose the edits?");
                ui.horizontal(|ui| {
                    if ui.button("Save as…").clicked() {
                        answer = Some(Answer::SaveAs);
                    }
                    if ui.button("Discard").clicked() {
                        answer = Some(Answer::Discard);
                    }
                    if ui.button("Cancel").clicked() {
                        answer = Some(Answer::Cancel);
                    }
                });
            });
        match answer {
            Some(Answer::SaveAs) => {
                self.close.asking = None;
                self.close.close_after_save = true;
                self.save(true);
            }
            Some(Answer::Discard) => {
                self.close.asking = None;
                self.close.discarded = true;
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
            Some(Answer::Cancel) => {
                self.close.asking = None;
                self.close.close_after_save = false;
            }
            None => {}
        }
    }

    /// Whether the scene as it is now is what its file holds (nothing to lose by closing).
    fn edits_in_a_file(&self) -> bool {
        self.document
            .saved
            .as_ref()
            .is_some_and(|edits| edits.matches(&self.state.scene))
    }
}
