//! Writing files so that a crash or a full disk never leaves a half-written one: write beside
//! the destination under a temporary name, then rename over it (atomic on one file system).
//! Saving over a user's file first keeps its previous version as `FILE.bak`.

use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum FileError {
    #[error("cannot {action} {}: {source}", path.display())]
    Io {
        action: &'static str,
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("cannot encode the PNG: {0}")]
    Png(#[from] image::ImageError),
}

impl FileError {
    fn io(action: &'static str, path: &Path) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.to_owned();
        move |source| Self::Io {
            action,
            path,
            source,
        }
    }
}

fn temporary_beside(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "file".into());
    path.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), FileError> {
    write_atomically_then(path, bytes, || Ok(()))
}

/// Writes `bytes` to `path` atomically, running `before_replace` once the new bytes are safely
/// on disk and just before they replace `path` (the autosave rotates its versions there, so a
/// write that fails half way leaves every version as it was).
pub fn write_atomically_then(
    path: &Path,
    bytes: &[u8],
    before_replace: impl FnOnce() -> Result<(), FileError>,
) -> Result<(), FileError> {
    let temp = temporary_beside(path);
    let result = (|| {
        let mut file = std::fs::File::create(&temp).map_err(FileError::io("create", &temp))?;
        file.write_all(bytes)
            .and_then(|()| file.sync_all())
            .map_err(FileError::io("write", &temp))?;
        before_replace()?;
        std::fs::rename(&temp, path).map_err(FileError::io("replace", path))
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    result
}

/// Where [`write_keeping_backup`] keeps the previous version: `scene.ron` → `scene.ron.bak`.
pub fn backup_path(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_owned();
    name.push(".bak");
    path.with_file_name(name)
}

/// Writes `bytes` to `path` atomically, first keeping what `path` held as [`backup_path`] (as
/// Blender keeps `.blend1`). Returns the backup's path, or `None` if there was no file. If the
/// old file exists but cannot be read, nothing is written: it would be lost without a copy.
pub fn write_keeping_backup(path: &Path, bytes: &[u8]) -> Result<Option<PathBuf>, FileError> {
    let backup = match std::fs::read(path) {
        Ok(old) => {
            let backup = backup_path(path);
            write_atomically(&backup, &old)?;
            Some(backup)
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => return Err(FileError::io("keep the previous version of", path)(e)),
    };
    write_atomically(path, bytes)?;
    Ok(backup)
}

/// Encodes `image` as PNG and writes it to `path` atomically.
pub fn save_png_atomically(image: &image::RgbaImage, path: &Path) -> Result<(), FileError> {
    let mut bytes = Vec::new();
    image.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )?;
    write_atomically(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("shadelab-files-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir");
        dir
    }

    #[test]
    fn the_backup_holds_the_version_before_the_last_save() {
        let dir = temp_dir("backup");
        let file = dir.join("scene.ron");
        assert_eq!(backup_path(&file), dir.join("scene.ron.bak"));
        assert_eq!(write_keeping_backup(&file, b"one").expect("first"), None);
        assert!(!dir.join("scene.ron.bak").exists(), "a backup of nothing");
        let backup = write_keeping_backup(&file, b"two").expect("second");
        assert_eq!(backup, Some(dir.join("scene.ron.bak")));
        write_keeping_backup(&file, b"three").expect("third");
        assert_eq!(std::fs::read(&file).expect("file"), b"three");
        assert_eq!(
            std::fs::read(dir.join("scene.ron.bak")).expect("bak"),
            b"two"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_failed_step_before_the_rename_leaves_the_old_file_and_no_temporary() {
        let dir = temp_dir("hook");
        let file = dir.join("a.txt");
        write_atomically(&file, b"old").expect("write");
        let err = write_atomically_then(&file, b"new", || {
            Err(FileError::io("rotate", &file)(std::io::Error::other(
                "refused",
            )))
        })
        .expect_err("the hook failed");
        assert!(err.to_string().contains("a.txt"), "{err}");
        assert_eq!(std::fs::read(&file).expect("file"), b"old");
        let left: Vec<_> = std::fs::read_dir(&dir).expect("dir").collect();
        assert_eq!(left.len(), 1, "a temporary file was left behind");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
