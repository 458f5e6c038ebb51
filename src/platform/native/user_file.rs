//! The user's own files, natively: a path chosen in a dialog (or given on the command line),
//! read from and written to the file system, atomically, by `crate::files`. (The web's
//! version offers a download instead, and reads the files picked in the page.)

use std::io::Read as _;
use std::path::{Path, PathBuf};

use crate::files::FileError;

/// Writes a scene file, keeping the previous version as `FILE.bak`; returns the backup's path.
pub fn save_keeping_backup(
    path: &Path,
    bytes: &[u8],
    _mime: &str,
) -> Result<Option<PathBuf>, FileError> {
    crate::files::write_keeping_backup(path, bytes)
}

/// Writes a file (measurements) atomically.
pub fn save(path: &Path, bytes: &[u8], _mime: &str) -> Result<(), FileError> {
    crate::files::write_atomically(path, bytes)
}

/// Writes an image as PNG, atomically.
pub fn save_png(image: &image::RgbaImage, path: &Path) -> Result<(), FileError> {
    crate::files::save_png_atomically(image, path)
}

/// Where a saved file went, for the status line: its path.
pub fn describe(path: &Path) -> String {
    path.display().to_string()
}

/// Why a file cannot be reopened by its path (the File menu's Recent): never, natively.
pub fn no_reopening() -> Option<&'static str> {
    None
}

/// What Save does, where it differs from saving a file in place: nothing to say natively.
pub fn save_note() -> Option<&'static str> {
    None
}

/// A file's size and kind, without reading it (an OBJ mesh's, before it is read).
pub fn metadata(path: &Path) -> std::io::Result<std::fs::Metadata> {
    std::fs::metadata(path)
}

/// At most `max` bytes of the file at `path`.
pub fn read_up_to(path: &Path, max: u64) -> std::io::Result<Vec<u8>> {
    let mut data = Vec::new();
    std::fs::File::open(path)?
        .take(max)
        .read_to_end(&mut data)?;
    Ok(data)
}

/// The whole file at `path` if it is a regular file of at most `cap` bytes
/// ([`crate::files::read_regular`]: a FIFO or device is refused, never waited on).
pub fn read_regular(path: &Path, cap: u64) -> std::io::Result<Vec<u8>> {
    crate::files::read_regular(path, cap)
}

/// Keeps a file picked in a page for [`metadata`] and [`read_up_to`]: natively files are
/// read from their path, and nothing is picked without one (so nothing to say about it).
pub fn keep_picked(_name: &str, _bytes: Vec<u8>) -> Option<String> {
    None
}
