//! Reading a file whole, only if it is a regular file within a size cap: a FIFO (which would
//! block forever), a device such as `/dev/zero` (which never ends) or a directory is refused at
//! once, and a file over the cap costs an error, not the memory to hold it.

use std::io::Read as _;
use std::path::Path;

use super::kind::{check_readable, too_large};

/// The cap for scene files, autosaves and the window's state: as for OBJ files
/// (`ObjLimits::DEFAULT.bytes`), far above any real one.
pub const MAX_READ_BYTES: u64 = 64 * 1024 * 1024;

/// The bytes of `path` if it is a regular file (a symlink to one is followed) of at most `cap`
/// bytes. The error names no path, for the caller to put its own in front: "it is a FIFO
/// (named pipe), and shadelab reads only regular files", "it is 4096 MiB, over the limit …".
pub fn read_regular(path: &Path, cap: u64) -> std::io::Result<Vec<u8>> {
    // Metadata never blocks, even on a FIFO.
    check_readable(&std::fs::metadata(path)?, cap)?;
    let file = open_without_waiting(path)?;
    // The path may name something else by now: check what was opened.
    let meta = file.metadata()?;
    check_readable(&meta, cap)?;
    let mut data = Vec::with_capacity(usize::try_from(meta.len()).unwrap_or(0));
    // The file may grow while it is read: never read more than the cap allows.
    file.take(cap.saturating_add(1)).read_to_end(&mut data)?;
    if data.len() as u64 > cap {
        return Err(too_large(data.len() as u64, cap));
    }
    Ok(data)
}

/// Opens for reading without waiting for a writer, should `path` have become a FIFO since its
/// metadata was read (on a regular file the flag changes nothing).
fn open_without_waiting(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt as _;
        options.custom_flags(libc::O_NONBLOCK);
    }
    options.open(path)
}

#[cfg(test)]
mod tests {
    use std::time::{Duration, Instant};

    use super::*;

    fn temp_dir(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("shadelab-read-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir");
        dir
    }

    #[test]
    fn the_cap_is_the_obj_files_cap() {
        assert_eq!(MAX_READ_BYTES, crate::scene::mesh::ObjLimits::DEFAULT.bytes);
    }

    #[test]
    fn a_regular_file_and_a_symlink_to_one_are_read() {
        let dir = temp_dir("regular");
        let file = dir.join("a.ron");
        std::fs::write(&file, b"twelve bytes").expect("write");
        assert_eq!(read_regular(&file, 12).expect("read"), b"twelve bytes");
        #[cfg(unix)]
        {
            let link = dir.join("link.ron");
            std::os::unix::fs::symlink(&file, &link).expect("symlink");
            assert_eq!(read_regular(&link, 100).expect("read"), b"twelve bytes");
        }
        let err = read_regular(&file, 11).expect_err("over the cap");
        assert_eq!(err.kind(), std::io::ErrorKind::FileTooLarge);
        assert_eq!(
            err.to_string(),
            "it is 12 bytes, over the limit of 11 bytes for this kind of file"
        );
        let err = read_regular(&dir.join("none.ron"), 100).expect_err("missing");
        assert_eq!(err.kind(), std::io::ErrorKind::NotFound);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_directory_is_refused() {
        let dir = temp_dir("directory");
        let err = read_regular(&dir, MAX_READ_BYTES).expect_err("a directory");
        assert_eq!(
            err.to_string(),
            "it is a directory, and shadelab reads only regular files"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_and_an_endless_device_are_refused_at_once() {
        let dir = temp_dir("fifo");
        let fifo = dir.join("pipe.ron");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.is_ok_and(|s| s.success()), "mkfifo");
        let zero = dir.join("zero.ron");
        std::os::unix::fs::symlink("/dev/zero", &zero).expect("symlink");
        let start = Instant::now();
        let err = read_regular(&fifo, MAX_READ_BYTES).expect_err("a FIFO");
        assert!(err.to_string().starts_with("it is a FIFO"), "{err}");
        let err = read_regular(&zero, MAX_READ_BYTES).expect_err("/dev/zero");
        assert!(
            err.to_string().starts_with("it is a character device"),
            "{err}"
        );
        assert!(
            start.elapsed() < Duration::from_secs(1),
            "{:?}",
            start.elapsed()
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
