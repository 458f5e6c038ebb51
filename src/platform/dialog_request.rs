//! What a file dialog is asked for: the same question on both targets (the desktop's dialog
//! and a browser's picker answer it differently, in `native/dialog.rs` and `web/dialog.rs`).

use std::path::PathBuf;

/// What a file dialog is asked for.
pub struct DialogRequest<'a> {
    pub title: &'a str,
    /// The filter's name and its extensions.
    pub filter: (&'a str, &'a [&'a str]),
    /// `Some(name)`: a save dialog suggesting `name`; `None`: an open dialog.
    pub save_as: Option<&'a str>,
    pub folder: PathBuf,
}
