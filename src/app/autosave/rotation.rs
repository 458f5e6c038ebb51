//! The autosave's last [`VERSIONS`] versions: `autosave.ron` (newest), `autosave.1.ron`,
//! `autosave.2.ron`. Each write pushes the others one place down and drops the oldest, so one
//! bad write (a full disk, a power cut, a bug) can never take the only copy.

use std::path::{Path, PathBuf};

use crate::files::FileError;
use crate::platform::storage::{FileSystem, Storage};

/// Versions kept, the newest included.
pub const VERSIONS: usize = 3;

/// Version `age`: 0 is the newest.
pub fn path(dir: &Path, age: usize) -> PathBuf {
    match age {
        0 => dir.join("autosave.ron"),
        n => dir.join(format!("autosave.{n}.ron")),
    }
}

/// Every version's path, newest first.
pub fn paths(dir: &Path) -> impl Iterator<Item = PathBuf> + '_ {
    (0..VERSIONS).map(move |age| path(dir, age))
}

/// Writes `bytes` as the newest version. The new bytes are on disk before anything moves; a
/// failure before that leaves every version as it was.
pub fn write(dir: &Path, bytes: &[u8]) -> Result<(), FileError> {
    write_in(&FileSystem, dir, bytes)
}

/// [`write`] in a given storage.
pub fn write_in(storage: &dyn Storage, dir: &Path, bytes: &[u8]) -> Result<(), FileError> {
    storage.write_then(&path(dir, 0), bytes, &mut || {
        for age in (1..VERSIONS).rev() {
            let from = path(dir, age - 1);
            match storage.rename(&from, &path(dir, age)) {
                Ok(()) => {}
                // Fewer versions than VERSIONS so far.
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(error) => {
                    return Err(FileError::Io {
                        action: "keep the previous autosave",
                        path: from,
                        error,
                    });
                }
            }
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_writes_leave_the_last_three_newest_first_and_nothing_else() {
        let dir = std::env::temp_dir().join(format!("shadelab-rotation-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("dir");
        for i in 1..=10 {
            write(&dir, format!("version {i}").as_bytes()).expect("write");
        }
        let mut names: Vec<String> = std::fs::read_dir(&dir)
            .expect("dir")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, ["autosave.1.ron", "autosave.2.ron", "autosave.ron"]);
        let held: Vec<String> = paths(&dir)
            .map(|p| std::fs::read_to_string(p).expect("read"))
            .collect();
        assert_eq!(held, ["version 10", "version 9", "version 8"]);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
