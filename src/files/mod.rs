//! Writing files so that a crash or a full disk never leaves a half-written one: write beside
//! the destination under a temporary name, then rename over it (atomic on one file system).
//! Saving over a user's file first keeps its previous version as `FILE.bak`.
//!
//! Every writer in shadelab comes here, so one rule holds for all of them ([`kind`]): a
//! destination that is a regular file or does not exist is replaced as above; a symlink is
//! followed and its target written the same way (the link stays a link); a device, FIFO,
//! socket or directory is refused with [`FileError::NotRegular`]. Reads of whole files go
//! through [`read_regular`], which refuses the same kinds and caps the size.

mod kind;
mod read;

use std::io::Write;
use std::path::{Path, PathBuf};

pub use kind::resolve_destination;
pub(crate) use kind::too_large;
pub use read::{MAX_READ_BYTES, read_regular};

#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// The OS error is part of the sentence and not a `source`, so that a chain printed with
    /// `{:#}` does not say it twice.
    #[error("cannot {action} {}: {error}", path.display())]
    Io {
        action: &'static str,
        path: PathBuf,
        error: std::io::Error,
    },
    /// A destination shadelab will not replace.
    #[error(
        "cannot write to {}: {}, and shadelab writes only regular files (or symlinks to them)",
        path.display(),
        what_it_is(target.as_deref(), kind)
    )]
    NotRegular {
        path: PathBuf,
        /// Where a symlink at `path` led, if it did.
        target: Option<PathBuf>,
        /// "a directory", "a FIFO (named pipe)", …
        kind: &'static str,
    },
    /// Not a `source` either, for the same reason as `Io`.
    #[error("cannot encode the PNG: {0}")]
    Png(image::ImageError),
}

fn what_it_is(target: Option<&Path>, kind: &str) -> String {
    match target {
        Some(target) => format!("it is a symlink to {}, which is {kind}", target.display()),
        None => format!("it is {kind}"),
    }
}

impl FileError {
    pub(crate) fn io(action: &'static str, path: &Path) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.to_owned();
        move |error| Self::Io {
            action,
            path,
            error,
        }
    }

    /// Whether this is a destination refused for what it is: the user's to change (the
    /// command line exits 2 for it).
    pub fn is_refused_destination(&self) -> bool {
        matches!(self, Self::NotRegular { .. })
    }
}

fn temporary_beside(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "file".into());
    path.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}

/// Writes `bytes` to `path` atomically (to a symlink's target; a device, FIFO, socket or
/// directory is refused, see the module's rule).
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
    let target = resolve_destination(path)?;
    let temp = temporary_beside(&target);
    let result = (|| {
        let mut file = std::fs::File::create(&temp).map_err(FileError::io("create", &temp))?;
        // A replaced file keeps its permissions (a script's mode, a shared file's group bits).
        if let Ok(old) = std::fs::metadata(&target) {
            let _ = file.set_permissions(old.permissions());
        }
        file.write_all(bytes)
            .and_then(|()| file.sync_all())
            .map_err(FileError::io("write", &temp))?;
        before_replace()?;
        kind::still_replaceable(path, &target)?;
        std::fs::rename(&temp, &target).map_err(FileError::io("replace", &target))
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
/// The backup sits beside the path given (beside a symlink, not its target) and follows the
/// same rule: a backup path that is a directory or a FIFO refuses the whole save.
pub fn write_keeping_backup(path: &Path, bytes: &[u8]) -> Result<Option<PathBuf>, FileError> {
    let target = resolve_destination(path)?;
    let backup = backup_path(path);
    resolve_destination(&backup)?;
    // The old file is a regular one (or absent), so reading it cannot block.
    let backup = match std::fs::read(&target) {
        Ok(old) => {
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
    write_atomically(path, &png_bytes(image)?)
}

/// `image` encoded as a PNG file's bytes.
pub fn png_bytes(image: &image::RgbaImage) -> Result<Vec<u8>, FileError> {
    let mut bytes = Vec::new();
    image
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(FileError::Png)?;
    Ok(bytes)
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

    #[cfg(unix)]
    fn mkfifo(path: &Path) {
        let made = std::process::Command::new("mkfifo").arg(path).status();
        assert!(made.is_ok_and(|s| s.success()), "mkfifo {}", path.display());
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_is_followed_and_stays_a_link() {
        let dir = temp_dir("symlink");
        let target = dir.join("target.png");
        std::fs::write(&target, b"old").expect("target");
        let link = dir.join("link.png");
        std::os::unix::fs::symlink("target.png", &link).expect("symlink");
        write_atomically(&link, b"new").expect("through the link");
        assert!(
            std::fs::symlink_metadata(&link)
                .expect("link")
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read(&target).expect("target"), b"new");
        // A dangling link (through a second link) creates its target.
        let second = dir.join("second.png");
        std::os::unix::fs::symlink(&link, &second).expect("symlink");
        std::fs::remove_file(&target).expect("remove");
        write_atomically(&second, b"created").expect("dangling");
        assert_eq!(std::fs::read(&target).expect("target"), b"created");
        assert!(
            std::fs::symlink_metadata(&second)
                .expect("second")
                .is_symlink()
        );
        // The backup of a save through a link is beside the link, of the target's old bytes.
        let backup = write_keeping_backup(&link, b"saved").expect("save");
        assert_eq!(backup, Some(dir.join("link.png.bak")));
        assert_eq!(
            std::fs::read(dir.join("link.png.bak")).expect("bak"),
            b"created"
        );
        assert_eq!(std::fs::read(&target).expect("target"), b"saved");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_a_directory_and_a_device_are_refused_and_left_as_they_are() {
        use std::os::unix::fs::FileTypeExt as _;
        let dir = temp_dir("refused");
        let fifo = dir.join("x.png");
        mkfifo(&fifo);
        let err = write_atomically(&fifo, b"bytes").expect_err("a FIFO");
        assert!(err.is_refused_destination());
        assert_eq!(
            err.to_string(),
            format!(
                "cannot write to {}: it is a FIFO (named pipe), and shadelab writes only \
                 regular files (or symlinks to them)",
                fifo.display()
            )
        );
        assert!(
            std::fs::symlink_metadata(&fifo)
                .expect("fifo")
                .file_type()
                .is_fifo()
        );
        let folder = dir.join("folder.csv");
        std::fs::create_dir(&folder).expect("folder");
        let err = write_atomically(&folder, b"bytes").expect_err("a directory");
        assert!(err.to_string().contains("it is a directory"), "{err}");
        assert!(folder.is_dir());
        let link = dir.join("null.json");
        std::os::unix::fs::symlink("/dev/null", &link).expect("symlink");
        let err = write_atomically(&link, b"bytes").expect_err("a device");
        assert!(
            err.to_string()
                .contains("it is a symlink to /dev/null, which is a character device"),
            "{err}"
        );
        assert!(std::fs::symlink_metadata(&link).expect("link").is_symlink());
        // A backup path that is a FIFO refuses the save before anything is written.
        let scene = dir.join("scene.ron");
        std::fs::write(&scene, b"old").expect("scene");
        mkfifo(&backup_path(&scene));
        let err = write_keeping_backup(&scene, b"new").expect_err("the backup is a FIFO");
        assert!(err.to_string().contains("scene.ron.bak"), "{err}");
        assert_eq!(std::fs::read(&scene).expect("scene"), b"old");
        // Nothing else was left behind: no temporary files.
        let mut names: Vec<String> = std::fs::read_dir(&dir)
            .expect("dir")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(
            names,
            [
                "folder.csv",
                "null.json",
                "scene.ron",
                "scene.ron.bak",
                "x.png"
            ]
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_missing_file_is_created_and_an_os_error_is_said_once() {
        let dir = temp_dir("created");
        let file = dir.join("new.json");
        write_atomically(&file, b"{}").expect("created");
        assert_eq!(std::fs::read(&file).expect("file"), b"{}");
        let err = write_atomically(&dir.join("no/such/dir/x.json"), b"{}").expect_err("no dir");
        let chained = format!("{:#}", anyhow::Error::new(err));
        let os = chained.matches("os error").count();
        assert_eq!(os, 1, "{chained}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
