//! The in-app file dialog (`file_dialog/in_app.rs`) as one of the app's windows: open from
//! the moment the app asks for a file where the desktop's dialog cannot open, until answered.

use crate::app::file_dialog::in_app::{Answer, InAppDialog};
use crate::app::open_windows::WindowId;
use crate::app::window::{AppContext, AppRequest, AppWindow};

/// The dialog asked for last, until answered.
#[derive(Default)]
pub struct FileDialogWindow {
    pub dialog: Option<InAppDialog>,
}

impl AppWindow for FileDialogWindow {
    fn id(&self) -> WindowId {
        WindowId::FileDialog
    }

    fn show(
        &mut self,
        ui: &mut egui::Ui,
        open: &mut bool,
        cx: &mut AppContext<'_>,
    ) -> Option<AppRequest> {
        let answer = self.dialog.as_mut().map_or(Some(Answer::Cancelled), |d| {
            d.show(ui.ctx(), &cx.state.recent_files)
        })?;
        *open = false;
        let purpose = self.dialog.take()?.purpose;
        match answer {
            Answer::Chosen(path) => Some(AppRequest::TakeFile(purpose, path)),
            Answer::Cancelled => None,
        }
    }
}
