//! The error dialog: the message log's latest error, until dismissed. A notice, not one of the
//! windows: it is open exactly while the log holds an error the user has not seen, so it has
//! no flag of its own (and nothing of it persists).

use super::ShadelabApp;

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
}
