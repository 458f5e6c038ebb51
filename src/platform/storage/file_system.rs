//! The desktop's backend: the data directory's files, read with `files::read_regular` and
//! written with `files::write_atomically_then` (a temporary beside, then a rename), as the
//! autosave always has.

use std::path::{Path, PathBuf};
use std::time::SystemTime;

use super::Storage;
use crate::files::FileError;

/// Files on the file system.
#[derive(Clone, Copy, Debug, Default)]
pub struct FileSystem;

impl Storage for FileSystem {
    fn read(&self, path: &Path, cap: u64) -> std::io::Result<Vec<u8>> {
        crate::files::read_regular(path, cap)
    }

    fn write_then(
        &self,
        path: &Path,
        bytes: &[u8],
        before_replace: &mut dyn FnMut() -> Result<(), FileError>,
    ) -> Result<(), FileError> {
        crate::files::write_atomically_then(path, bytes, before_replace)
    }

    fn rename(&self, from: &Path, to: &Path) -> std::io::Result<()> {
        std::fs::rename(from, to)
    }

    fn remove(&self, path: &Path) -> std::io::Result<()> {
        std::fs::remove_file(path)
    }

    fn exists(&self, path: &Path) -> bool {
        path.exists()
    }

    fn list(&self, dir: &Path) -> Vec<PathBuf> {
        std::fs::read_dir(dir)
            .into_iter()
            .flatten()
            .flatten()
            .map(|entry| entry.path())
            .collect()
    }

    fn modified(&self, path: &Path) -> Option<SystemTime> {
        std::fs::metadata(path).and_then(|m| m.modified()).ok()
    }

    fn create_dir_all(&self, dir: &Path) {
        let _ = std::fs::create_dir_all(dir);
    }

    fn owner(&self) -> String {
        std::process::id().to_string()
    }
}
