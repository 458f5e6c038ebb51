//! The user's own files in a browser: a page cannot write files, so a save is offered as a
//! download under the file's name (`download::offer`); and it can read only files the user
//! picks, which arrive as bytes and are kept in memory by name ([`PickedFiles`]), so that an
//! OBJ mesh added from one is found again by the name its scene gives. A picked file of up to
//! [`KEPT_BYTES`] is also kept in the browser's storage (beside the autosave), so that an
//! autosaved scene that names it still opens after a reload.

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::files::FileError;
use crate::platform::picked::PickedFiles;

thread_local! {
    /// The files picked in this page (the page has one thread).
    static PICKED: RefCell<PickedFiles> = RefCell::new(PickedFiles::default());
}

/// The largest picked file kept across reloads: localStorage's ~5 MB must still hold the
/// autosave's versions.
const KEPT_BYTES: usize = 1024 * 1024;

/// Where picked files are kept across reloads: `picked/` in the autosave's storage.
fn kept_path(name: &str) -> Option<PathBuf> {
    super::host::data_dir().map(|dir| dir.join("picked").join(name))
}

fn name_of(path: &Path) -> String {
    path.file_name().map_or_else(
        || "shadelab-file".into(),
        |n| n.to_string_lossy().into_owned(),
    )
}

fn download(path: &Path, bytes: &[u8], mime: &str) -> Result<(), FileError> {
    super::download::offer(&name_of(path), mime, bytes).map_err(|why| FileError::Io {
        action: "download",
        path: path.to_owned(),
        error: std::io::Error::other(why),
    })
}

/// Offers a scene file as a download (there is no previous version to keep).
pub fn save_keeping_backup(
    path: &Path,
    bytes: &[u8],
    mime: &str,
) -> Result<Option<PathBuf>, FileError> {
    download(path, bytes, mime).map(|()| None)
}

/// Offers a file (measurements) as a download.
pub fn save(path: &Path, bytes: &[u8], mime: &str) -> Result<(), FileError> {
    download(path, bytes, mime)
}

/// Offers an image as a PNG download.
pub fn save_png(image: &image::RgbaImage, path: &Path) -> Result<(), FileError> {
    download(path, &crate::files::png_bytes(image)?, "image/png")
}

/// Where a saved file went, for the status line.
pub fn describe(path: &Path) -> String {
    format!("{} in the browser's downloads", name_of(path))
}

/// Why the File menu's Recent cannot reopen a file here.
pub fn no_reopening() -> Option<&'static str> {
    Some("A browser page cannot reopen a file by its name: use Open… to pick it again.")
}

/// What Save does in a browser.
pub fn save_note() -> Option<&'static str> {
    Some("In a browser, saving downloads the file (to the browser's downloads folder).")
}

/// A picked file's size (every picked file is a regular file).
pub struct FileInfo {
    len: u64,
}

impl FileInfo {
    pub fn len(&self) -> u64 {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn is_file(&self) -> bool {
        true
    }
}

/// The size of the picked file that `path` names; an error that says to pick it otherwise.
pub fn metadata(path: &Path) -> std::io::Result<FileInfo> {
    let bytes = find(path)?;
    Ok(FileInfo {
        len: bytes.len() as u64,
    })
}

/// The picked file `path` names: in memory, else kept from an earlier page (then in memory
/// from now on).
fn find(path: &Path) -> std::io::Result<Arc<[u8]>> {
    PICKED
        .with(|files| files.borrow().find(path))
        .or_else(|missing| {
            let name = name_of(path);
            let kept = kept_path(&name)
                .and_then(|kept| {
                    super::host::storage()
                        .read(&kept, crate::files::MAX_READ_BYTES)
                        .ok()
                })
                .ok_or(missing)?;
            PICKED.with(|files| files.borrow_mut().keep(&name, kept));
            PICKED.with(|files| files.borrow().find(path))
        })
}

/// At most `max` bytes of the picked file that `path` names.
pub fn read_up_to(path: &Path, max: u64) -> std::io::Result<Vec<u8>> {
    let bytes = find(path)?;
    let end = bytes.len().min(usize::try_from(max).unwrap_or(usize::MAX));
    Ok(bytes[..end].to_vec())
}

/// The picked file that `path` names, whole, if it is at most `cap` bytes (as natively
/// `files::read_regular`; a picked file is always a regular one).
pub fn read_regular(path: &Path, cap: u64) -> std::io::Result<Vec<u8>> {
    let bytes = read_up_to(path, cap.saturating_add(1))?;
    if bytes.len() as u64 > cap {
        return Err(std::io::Error::other(format!(
            "it is {} MiB, over the limit of {} MiB",
            bytes.len() >> 20,
            cap >> 20
        )));
    }
    Ok(bytes)
}

/// Keeps a picked file for [`metadata`] and [`read_up_to`], by its name, and in the browser's
/// storage where it fits; a sentence when it will be gone after a reload.
pub fn keep_picked(name: &str, bytes: Vec<u8>) -> Option<String> {
    let again = "after a reload of the page, add it again before opening a scene that names it";
    let note = match kept_path(name) {
        Some(kept) if bytes.len() <= KEPT_BYTES && std::str::from_utf8(&bytes).is_ok() => {
            super::host::storage()
                .write(&kept, &bytes)
                .err()
                .map(|e| format!("{name} is kept for this page only ({e}): {again}"))
        }
        _ => Some(format!(
            "{name} is kept for this page only (the browser's storage keeps picked files of up              to {} MB): {again}",
            KEPT_BYTES / (1024 * 1024)
        )),
    };
    PICKED.with(|files| files.borrow_mut().keep(name, bytes));
    note
}
