//! The desktop's file dialog, through rfd (see `app::file_dialog::native` for how its
//! failures are told from a cancel).

use std::path::PathBuf;

/// What a file dialog is asked for.
pub struct DialogRequest<'a> {
    pub title: &'a str,
    /// The filter's name and its one extension.
    pub filter: (&'a str, &'a str),
    /// `Some(name)`: a save dialog suggesting `name`; `None`: an open dialog.
    pub save_as: Option<&'a str>,
    pub folder: PathBuf,
}

/// Why no desktop dialog can open on this platform at all: never, natively (the desktop's
/// own reasons are checked by the caller).
pub fn unavailable() -> Option<String> {
    None
}

/// Shows the dialog; the chosen path, or `None` when cancelled or none could open.
pub fn pick(request: DialogRequest<'_>) -> Option<PathBuf> {
    let dialog = rfd::FileDialog::new()
        .set_title(request.title)
        .set_directory(request.folder)
        .add_filter(request.filter.0, &[request.filter.1]);
    match request.save_as {
        Some(name) => dialog.set_file_name(name).save_file(),
        None => dialog.pick_file(),
    }
}
