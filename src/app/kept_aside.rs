//! Files moved out of the way instead of deleted: an autosave or window state that could not
//! be read, an autosave the user declined. A kind of file is a name prefix
//! (`autosave.unreadable`); a kept file is `PREFIX-<time>.ron` beside the original, and at
//! most [`LIMIT`] of each kind are kept, so a file broken at every start cannot fill the disk.

use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use super::timestamp;
use crate::platform::storage::{FileSystem, Storage};

/// Files kept of each kind; the oldest go first.
pub const LIMIT: usize = 5;

/// Renames `file` to `PREFIX-<now>.ron` in its directory and drops the oldest of that kind
/// beyond [`LIMIT`]. Returns where the file is now.
pub fn move_aside(file: &Path, prefix: &str, now: SystemTime) -> std::io::Result<PathBuf> {
    move_aside_in(&FileSystem, file, prefix, now)
}

/// [`move_aside`] in a given storage (the autosave's: a browser keeps it in localStorage).
pub fn move_aside_in(
    storage: &dyn Storage,
    file: &Path,
    prefix: &str,
    now: SystemTime,
) -> std::io::Result<PathBuf> {
    let dir = file.parent().unwrap_or(Path::new("."));
    let kept = free_name(storage, dir, prefix, now)
        .ok_or_else(|| std::io::Error::other(format!("no free name for {prefix}-<time>.ron")))?;
    storage.rename(file, &kept)?;
    prune(storage, dir, prefix, LIMIT, Some(&kept));
    Ok(kept)
}

/// `PREFIX-<now>.ron`, or a millisecond later: free, and sorting after every kept file of
/// the kind, so the newest is always last (two files kept in one millisecond, or a name freed
/// by pruning, must not put the newest first). With the clock set back more than a second,
/// any free name.
fn free_name(storage: &dyn Storage, dir: &Path, prefix: &str, now: SystemTime) -> Option<PathBuf> {
    let newest = list_in(storage, dir, prefix).pop();
    let mut first_free = None;
    for ms in 0..1000 {
        let stamp = timestamp::for_file_name(now + Duration::from_millis(ms));
        let candidate = dir.join(format!("{prefix}-{stamp}.ron"));
        if storage.exists(&candidate) {
            continue;
        }
        if newest.as_ref().is_none_or(|n| candidate > *n) {
            return Some(candidate);
        }
        first_free.get_or_insert(candidate);
    }
    first_free
}

/// The kept files of one kind in `dir`, oldest first (the time in the name sorts).
pub fn list(dir: &Path, prefix: &str) -> Vec<PathBuf> {
    list_in(&FileSystem, dir, prefix)
}

/// [`list`] in a given storage.
pub fn list_in(storage: &dyn Storage, dir: &Path, prefix: &str) -> Vec<PathBuf> {
    let start = format!("{prefix}-");
    let mut files: Vec<PathBuf> = storage
        .list(dir)
        .into_iter()
        .filter(|path| {
            path.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(&start) && n.ends_with(".ron"))
        })
        .collect();
    files.sort();
    files
}

/// Keeps the newest `keep` files of one kind, and `spare` (the file just kept) whatever its
/// name says.
fn prune(storage: &dyn Storage, dir: &Path, prefix: &str, keep: usize, spare: Option<&Path>) {
    let files: Vec<PathBuf> = list_in(storage, dir, prefix)
        .into_iter()
        .filter(|f| Some(f.as_path()) != spare)
        .collect();
    let keep = keep.saturating_sub(usize::from(spare.is_some()));
    let excess = files.len().saturating_sub(keep);
    for old in &files[..excess] {
        let _ = storage.remove(old);
    }
}

/// Removes every kept file of one kind (declined autosaves, at a clean exit).
pub fn remove_all(dir: &Path, prefix: &str) {
    remove_all_in(&FileSystem, dir, prefix);
}

/// [`remove_all`] in a given storage.
pub fn remove_all_in(storage: &dyn Storage, dir: &Path, prefix: &str) {
    prune(storage, dir, prefix, 0, None);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_most_the_limit_are_kept_and_they_are_the_newest() {
        let dir = std::env::temp_dir().join(format!("shadelab-aside-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("dir");
        let now = SystemTime::now();
        let mut kept = Vec::new();
        for i in 0..LIMIT + 3 {
            let file = dir.join("autosave.ron");
            std::fs::write(&file, format!("broken {i}")).expect("write");
            // The same instant every time: names must still be distinct and ordered.
            kept.push(move_aside(&file, "autosave.unreadable", now).expect("moved"));
        }
        let left = list(&dir, "autosave.unreadable");
        assert_eq!(left, kept[3..].to_vec(), "not the newest {LIMIT}");
        let text = std::fs::read_to_string(&left[LIMIT - 1]).expect("read");
        assert_eq!(text, format!("broken {}", LIMIT + 2));
        // Another kind in the same directory is not touched by this one's limit.
        std::fs::write(dir.join("autosave.ron"), "declined").expect("write");
        move_aside(&dir.join("autosave.ron"), "autosave.declined", now).expect("moved");
        assert_eq!(list(&dir, "autosave.unreadable").len(), LIMIT);
        remove_all(&dir, "autosave.declined");
        assert!(list(&dir, "autosave.declined").is_empty());
        assert_eq!(list(&dir, "autosave.unreadable").len(), LIMIT);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
