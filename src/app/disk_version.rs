//! What a file held when the app last read or wrote it, and whether another program changed
//! it since: the current scene file's version persists with the user's choices (`state.rs`),
//! so an edit made while shadelab was closed is noticed too.

use std::path::Path;

use serde::{Deserialize, Serialize};

/// What a scene file held when the app last read or wrote it: its length and a hash of its
/// bytes. Comparing contents, not modification times, notices an edit whatever the clocks say
/// (an edit within the file system's time resolution, a clock set back, a copy that keeps
/// the old time) and ignores a `touch` that changed nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct DiskVersion {
    pub len: u64,
    /// 64-bit FNV-1a: stable across builds and runs (it is persisted with the current file),
    /// unlike std's hasher.
    pub hash: u64,
}

impl DiskVersion {
    pub fn of(bytes: &[u8]) -> Self {
        let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
        for &byte in bytes {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0100_0000_01b3);
        }
        Self {
            len: bytes.len() as u64,
            hash,
        }
    }
}

/// The current file on disk, compared with what the app last read or wrote.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OnDisk {
    /// As the app left it, or nothing is known to compare with (state from an older version).
    AsLastSeen,
    /// Another program changed it.
    Changed,
    /// It is gone.
    Deleted,
}

/// Compares `path` with `known`, what the app last read or wrote there.
pub fn on_disk(path: &Path, known: Option<DiskVersion>) -> OnDisk {
    // Only a regular file is compared: a FIFO here must not block the window.
    match crate::files::read_regular(path, crate::files::MAX_READ_BYTES) {
        Ok(bytes) if known.is_some_and(|k| k != DiskVersion::of(&bytes)) => OnDisk::Changed,
        Ok(_) => OnDisk::AsLastSeen,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => OnDisk::Deleted,
        // Unreadable: the save itself fails on it and says why.
        Err(_) => OnDisk::AsLastSeen,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_edit_is_noticed_by_its_contents_and_a_touch_is_not() {
        let dir = std::env::temp_dir().join(format!("shadelab-on-disk-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("dir");
        let file = dir.join("scene.ron");
        std::fs::write(&file, "(version: 1)").expect("write");
        let known = Some(DiskVersion::of(b"(version: 1)"));
        assert_eq!(on_disk(&file, known), OnDisk::AsLastSeen);
        assert_eq!(
            on_disk(&file, None),
            OnDisk::AsLastSeen,
            "nothing to compare"
        );
        // Same contents, another time: not a change.
        let later = std::time::SystemTime::now() + std::time::Duration::from_secs(3600);
        std::fs::File::options()
            .write(true)
            .open(&file)
            .and_then(|f| f.set_modified(later))
            .expect("touch");
        assert_eq!(on_disk(&file, known), OnDisk::AsLastSeen);
        // Same length, one byte different.
        std::fs::write(&file, "(version: 2)").expect("write");
        assert_eq!(on_disk(&file, known), OnDisk::Changed);
        std::fs::remove_file(&file).expect("remove");
        assert_eq!(on_disk(&file, known), OnDisk::Deleted);
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Published FNV-1a 64 test vectors (the empty input is the offset basis).
    #[test]
    fn the_hash_is_fnv1a() {
        assert_eq!(DiskVersion::of(b"").hash, 0xcbf2_9ce4_8422_2325);
        assert_eq!(DiskVersion::of(b"a").hash, 0xaf63_dc4c_8601_ec8c);
        assert_eq!(DiskVersion::of(b"foobar").hash, 0x8594_4171_f739_67e8);
        assert_eq!(DiskVersion::of(b"foobar").len, 6);
    }
}
