//! What a path names, and where a write to it lands. shadelab reads and writes regular files
//! only: a write never replaces a device, FIFO, socket or directory (as root, renaming over
//! `/dev/full` would turn the device into a file), and a symlink is followed so that its
//! target changes and the link stays.

use std::path::{Path, PathBuf};

use super::FileError;

/// Symlinks followed in a row before a chain is taken for a loop (Linux's own limit).
const MAX_LINKS: usize = 40;

/// A file type in words, for a sentence "it is …".
pub(super) fn describe(file_type: std::fs::FileType) -> &'static str {
    if file_type.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if file_type.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if file_type.is_char_device() {
            return "a character device";
        }
        if file_type.is_block_device() {
            return "a block device";
        }
        if file_type.is_socket() {
            return "a socket";
        }
    }
    "something other than a regular file"
}

/// Where writing `path` lands: `path` itself when it is a regular file or does not exist; the
/// file at the end of the chain when it is a symlink (the target may not exist yet: it is then
/// created). A device, FIFO, socket or directory, directly or through a link, is refused with
/// [`FileError::NotRegular`].
pub fn resolve_destination(path: &Path) -> Result<PathBuf, FileError> {
    let mut current = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        let meta = match std::fs::symlink_metadata(&current) {
            Ok(meta) => meta,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(current),
            Err(e) => return Err(FileError::io("inspect", &current)(e)),
        };
        let file_type = meta.file_type();
        if file_type.is_file() {
            return Ok(current);
        }
        if !file_type.is_symlink() {
            return Err(refusal(path, &current, describe(file_type)));
        }
        // Through the whole chain at once where it ends in something (this also follows
        // /proc's links, such as /dev/stdout's, whose text is no path).
        match std::fs::metadata(&current) {
            Ok(target) if target.is_file() => {
                return std::fs::canonicalize(&current)
                    .map_err(FileError::io("follow the symlink", &current));
            }
            Ok(target) => {
                let end = std::fs::canonicalize(&current).unwrap_or(current);
                return Err(refusal(path, &end, describe(target.file_type())));
            }
            // A dangling link: follow it one step at a time to the missing file.
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(FileError::io("follow the symlink", &current)(e)),
        }
        let link =
            std::fs::read_link(&current).map_err(FileError::io("read the symlink", &current))?;
        // A relative target is relative to the link's folder; an absolute one replaces it.
        current = match current.parent() {
            Some(dir) => dir.join(link),
            None => link,
        };
    }
    Err(FileError::io("follow the symlink", path)(
        std::io::Error::other(format!("more than {MAX_LINKS} symlinks in a row (a loop?)")),
    ))
}

fn refusal(path: &Path, end: &Path, kind: &'static str) -> FileError {
    FileError::NotRegular {
        path: path.to_owned(),
        target: (end != path).then(|| end.to_owned()),
        kind,
    }
}

/// Checks, just before a rename, that `target` is still a regular file or absent: what
/// [`resolve_destination`] found may have been replaced since.
pub(super) fn still_replaceable(path: &Path, target: &Path) -> Result<(), FileError> {
    match std::fs::symlink_metadata(target) {
        Ok(meta) if meta.is_file() => Ok(()),
        Ok(meta) => Err(refusal(path, target, describe(meta.file_type()))),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(FileError::io("inspect", target)(e)),
    }
}

/// `Ok(())` if `meta` is a regular file of at most `cap` bytes; else an error saying what it
/// is, for the caller to prefix with the path ("cannot read scene file F: it is a FIFO …").
pub(super) fn check_readable(meta: &std::fs::Metadata, cap: u64) -> std::io::Result<()> {
    if !meta.is_file() {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "it is {}, and shadelab reads only regular files",
                describe(meta.file_type())
            ),
        ));
    }
    if meta.len() > cap {
        return Err(too_large(meta.len(), cap));
    }
    Ok(())
}

pub(crate) fn too_large(bytes: u64, cap: u64) -> std::io::Error {
    std::io::Error::new(
        std::io::ErrorKind::FileTooLarge,
        format!(
            "it is {}, over the limit of {} for this kind of file",
            mebibytes(bytes),
            mebibytes(cap)
        ),
    )
}

/// "64 MiB", "4096.5 MiB", "12 bytes".
fn mebibytes(bytes: u64) -> String {
    const MIB: f64 = 1024.0 * 1024.0;
    if bytes < 1024 * 1024 {
        return format!("{bytes} bytes");
    }
    let mib = bytes as f64 / MIB;
    if mib.fract() == 0.0 {
        format!("{mib:.0} MiB")
    } else {
        format!("{mib:.1} MiB")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_read_as_people_write_them() {
        assert_eq!(mebibytes(12), "12 bytes");
        assert_eq!(mebibytes(64 * 1024 * 1024), "64 MiB");
        assert_eq!(mebibytes(3 * 1024 * 1024 / 2), "1.5 MiB");
    }
}
