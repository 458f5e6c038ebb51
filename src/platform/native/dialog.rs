//! The desktop's file dialog, through rfd (see `app::file_dialog::native` for how its
//! failures are told from a cancel).

use std::path::PathBuf;

pub use crate::platform::dialog_request::DialogRequest;

/// Why no desktop dialog can open on this platform at all: never, natively (the desktop's
/// own reasons are checked by the caller).
pub fn unavailable() -> Option<String> {
    None
}

/// What a dialog gave: natively always a path or nothing, at once.
#[derive(Debug, PartialEq, Eq)]
pub enum Picked {
    Path(PathBuf),
    /// A browser's picker answers later (see the web's); never natively.
    Later(PendingFile),
    /// Cancelled, or no dialog could open.
    Nothing,
}

/// A picker's answer still to come: never made natively (the type has no values).
#[derive(Debug, PartialEq, Eq)]
pub struct PendingFile(std::convert::Infallible);

impl PendingFile {
    /// The picked file once the user chose (`Some(Ok(None))`: cancelled).
    pub fn poll(&self) -> Option<Result<Option<crate::platform::picked::PickedFile>, String>> {
        match self.0 {}
    }
}

/// Shows the dialog; the chosen path, or nothing when cancelled or none could open.
pub fn pick(request: DialogRequest<'_>) -> Picked {
    let dialog = rfd::FileDialog::new()
        .set_title(request.title)
        .set_directory(request.folder)
        .add_filter(request.filter.0, request.filter.1);
    let path = match request.save_as {
        Some(name) => dialog.set_file_name(name).save_file(),
        None => dialog.pick_file(),
    };
    path.map_or(Picked::Nothing, Picked::Path)
}
