//! Where the autosave, its kept-aside versions and the session lock live: a small file-like
//! interface ([`Storage`]) with two backends. [`FileSystem`] is the desktop's data directory,
//! written through `crate::files` exactly as before; [`Flat`] is a flat key-value store (a
//! browser's `localStorage`, or [`Memory`] for tests) in which a "path" is a key. The autosave
//! and the keep-aside rules (`app::autosave`, `app::kept_aside`) are written once, against
//! this interface, so the same rules hold in a page as on a desktop.

mod file_system;
mod flat;

use std::path::{Path, PathBuf};
use std::time::SystemTime;

pub use file_system::FileSystem;
pub use flat::{Flat, KeyValue, Memory};

use crate::files::FileError;

/// Files by path: what the autosave needs of a directory.
pub trait Storage: Send {
    /// The bytes of `path`, at most `cap` of them; `NotFound` when there is none.
    fn read(&self, path: &Path, cap: u64) -> std::io::Result<Vec<u8>>;
    /// Writes `bytes` as `path` so that a failure half way leaves `path` as it was, running
    /// `before_replace` once the new bytes are safely kept and just before they replace it.
    fn write_then(
        &self,
        path: &Path,
        bytes: &[u8],
        before_replace: &mut dyn FnMut() -> Result<(), FileError>,
    ) -> Result<(), FileError>;
    fn rename(&self, from: &Path, to: &Path) -> std::io::Result<()>;
    fn remove(&self, path: &Path) -> std::io::Result<()>;
    fn exists(&self, path: &Path) -> bool;
    /// Every entry directly in `dir`.
    fn list(&self, dir: &Path) -> Vec<PathBuf>;
    /// When `path` was last written, if the backend knows.
    fn modified(&self, path: &Path) -> Option<SystemTime>;
    fn create_dir_all(&self, dir: &Path);
    /// What the session lock holds while this program runs (a process id on a desktop).
    fn owner(&self) -> String;

    /// Writes `bytes` as `path` atomically.
    fn write(&self, path: &Path, bytes: &[u8]) -> Result<(), FileError> {
        self.write_then(path, bytes, &mut || Ok(()))
    }
}

/// A write failure as the file writers report it.
pub(crate) fn io_error(action: &'static str, path: &Path, error: std::io::Error) -> FileError {
    FileError::Io {
        action,
        path: path.to_owned(),
        error,
    }
}
