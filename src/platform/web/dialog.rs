//! File dialogs in a browser: the page has no file system to pick a path in. (The browser's
//! own picker hands over bytes, not a path; wiring it into Open and Save is issue 26's next
//! step.)

use std::path::PathBuf;

/// What a file dialog is asked for (as natively).
pub struct DialogRequest<'a> {
    pub title: &'a str,
    pub filter: (&'a str, &'a str),
    pub save_as: Option<&'a str>,
    pub folder: PathBuf,
}

/// Why no path dialog can open here.
pub fn unavailable() -> Option<String> {
    Some(
        "a browser page has no files to choose from; the examples (File › Examples) are built \
         in"
        .to_owned(),
    )
}

/// Never shows a dialog (see [`unavailable`]).
pub fn pick(_request: DialogRequest<'_>) -> Option<PathBuf> {
    None
}
