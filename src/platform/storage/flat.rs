//! A flat key-value store as [`Storage`]: each path is a key (`dir/name`), its text the value,
//! and when it was written a second key (`dir/name written`). A browser's `localStorage` is
//! one (`platform::web::storage`); [`Memory`] is another, for tests, so the rules the page
//! runs are tested natively.
//!
//! Values are text (localStorage holds strings): the autosave only ever writes RON. A write
//! sets a temporary key first, so that a full store (a browser gives a site about 5 MB)
//! refuses the new version before anything of the old ones has moved.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use super::{Storage, io_error};
use crate::files::FileError;

/// Strings by key. `set` fails with a sentence (a full store, say).
pub trait KeyValue: Send {
    fn get(&self, key: &str) -> Option<String>;
    fn set(&self, key: &str, value: &str) -> Result<(), String>;
    fn remove(&self, key: &str);
    fn keys(&self) -> Vec<String>;
}

/// A [`KeyValue`] in memory, with an optional size limit (in bytes of keys and values) that
/// stands in for a browser's quota.
#[derive(Default)]
pub struct Memory {
    entries: Mutex<BTreeMap<String, String>>,
    pub limit: Option<usize>,
}

impl Memory {
    /// An empty store that holds at most `limit` bytes of keys and values.
    pub fn with_limit(limit: Option<usize>) -> Self {
        Self {
            limit,
            ..Self::default()
        }
    }

    fn used(entries: &BTreeMap<String, String>) -> usize {
        entries.iter().map(|(k, v)| k.len() + v.len()).sum()
    }
}

impl KeyValue for Memory {
    fn get(&self, key: &str) -> Option<String> {
        self.entries.lock().ok()?.get(key).cloned()
    }

    fn set(&self, key: &str, value: &str) -> Result<(), String> {
        let mut entries = self.entries.lock().map_err(|e| e.to_string())?;
        let old = entries.get(key).map_or(0, |v| key.len() + v.len());
        let after = Self::used(&entries) - old + key.len() + value.len();
        if let Some(limit) = self.limit.filter(|&limit| after > limit) {
            return Err(format!("the store is full ({limit} bytes)"));
        }
        entries.insert(key.to_owned(), value.to_owned());
        Ok(())
    }

    fn remove(&self, key: &str) {
        if let Ok(mut entries) = self.entries.lock() {
            entries.remove(key);
        }
    }

    fn keys(&self) -> Vec<String> {
        self.entries
            .lock()
            .map(|e| e.keys().cloned().collect())
            .unwrap_or_default()
    }
}

/// A shared store: a test keeps one handle to look inside, the storage holds the other.
impl<K: KeyValue + Sync> KeyValue for std::sync::Arc<K> {
    fn get(&self, key: &str) -> Option<String> {
        (**self).get(key)
    }

    fn set(&self, key: &str, value: &str) -> Result<(), String> {
        (**self).set(key, value)
    }

    fn remove(&self, key: &str) {
        (**self).remove(key);
    }

    fn keys(&self) -> Vec<String> {
        (**self).keys()
    }
}

/// Paths as keys of a [`KeyValue`].
pub struct Flat<K> {
    pub store: K,
    /// What the lock holds while this program runs.
    owner: String,
}

/// The suffix of the key that holds when a value was written (milliseconds since 1970).
const WRITTEN: &str = " written";

fn key(path: &Path) -> String {
    path.to_string_lossy().replace('\\', "/")
}

fn written_key(path: &Path) -> String {
    format!("{}{WRITTEN}", key(path))
}

fn not_found(path: &Path) -> std::io::Error {
    std::io::Error::new(
        std::io::ErrorKind::NotFound,
        format!("{} is not in the store", path.display()),
    )
}

impl<K: KeyValue> Flat<K> {
    pub fn new(store: K, owner: &str) -> Self {
        Self {
            store,
            owner: owner.to_owned(),
        }
    }

    fn set(&self, path: &Path, text: &str) -> Result<(), FileError> {
        self.store
            .set(&key(path), text)
            .map_err(|why| io_error("write", path, std::io::Error::other(why)))?;
        let now = crate::platform::time::now()
            .duration_since(UNIX_EPOCH)
            .map_or(0, |d| d.as_millis());
        // The time is a nicety: a store too full for it still holds the value.
        let _ = self.store.set(&written_key(path), &now.to_string());
        Ok(())
    }
}

impl<K: KeyValue> Storage for Flat<K> {
    fn read(&self, path: &Path, cap: u64) -> std::io::Result<Vec<u8>> {
        let text = self.store.get(&key(path)).ok_or_else(|| not_found(path))?;
        if text.len() as u64 > cap {
            return Err(std::io::Error::new(
                std::io::ErrorKind::FileTooLarge,
                format!(
                    "it is {} bytes, over the limit of {cap} bytes for this kind of file",
                    text.len()
                ),
            ));
        }
        Ok(text.into_bytes())
    }

    fn write_then(
        &self,
        path: &Path,
        bytes: &[u8],
        before_replace: &mut dyn FnMut() -> Result<(), FileError>,
    ) -> Result<(), FileError> {
        let text = std::str::from_utf8(bytes).map_err(|e| {
            io_error(
                "write",
                path,
                std::io::Error::new(std::io::ErrorKind::InvalidData, e),
            )
        })?;
        let name = path.file_name().unwrap_or_default().to_string_lossy();
        let temp = path.with_file_name(format!(".{name}.{}.tmp", self.owner));
        self.set(&temp, text)?;
        let result = before_replace().and_then(|()| self.set(path, text));
        let _ = self.remove(&temp);
        result
    }

    fn rename(&self, from: &Path, to: &Path) -> std::io::Result<()> {
        let text = self.store.get(&key(from)).ok_or_else(|| not_found(from))?;
        self.store
            .set(&key(to), &text)
            .map_err(std::io::Error::other)?;
        match self.store.get(&written_key(from)) {
            Some(time) => {
                let _ = self.store.set(&written_key(to), &time);
            }
            None => self.store.remove(&written_key(to)),
        }
        self.remove(from)
    }

    fn remove(&self, path: &Path) -> std::io::Result<()> {
        if self.store.get(&key(path)).is_none() {
            return Err(not_found(path));
        }
        self.store.remove(&key(path));
        self.store.remove(&written_key(path));
        Ok(())
    }

    fn exists(&self, path: &Path) -> bool {
        self.store.get(&key(path)).is_some()
    }

    fn list(&self, dir: &Path) -> Vec<PathBuf> {
        let start = format!("{}/", key(dir));
        self.store
            .keys()
            .into_iter()
            .filter_map(|k| {
                let name = k.strip_prefix(&start)?;
                (!name.contains('/') && !name.ends_with(WRITTEN)).then(|| dir.join(name))
            })
            .collect()
    }

    fn modified(&self, path: &Path) -> Option<SystemTime> {
        let ms: u64 = self.store.get(&written_key(path))?.parse().ok()?;
        Some(UNIX_EPOCH + Duration::from_millis(ms))
    }

    fn create_dir_all(&self, _dir: &Path) {}

    fn owner(&self) -> String {
        self.owner.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_keys_and_renames_carry_the_time() {
        let store = Flat::new(Memory::default(), "page");
        let dir = Path::new("local/shadelab");
        store.write(&dir.join("a.ron"), b"one").expect("write");
        assert!(store.exists(&dir.join("a.ron")));
        assert!(store.modified(&dir.join("a.ron")).is_some());
        store
            .rename(&dir.join("a.ron"), &dir.join("b.ron"))
            .expect("rename");
        assert!(!store.exists(&dir.join("a.ron")));
        assert_eq!(store.read(&dir.join("b.ron"), 10).expect("read"), b"one");
        assert!(store.modified(&dir.join("b.ron")).is_some());
        assert_eq!(store.list(dir), [dir.join("b.ron")], "no time keys listed");
        let err = store.read(&dir.join("a.ron"), 10).expect_err("moved");
        assert_eq!(err.kind(), std::io::ErrorKind::NotFound);
        let err = store.read(&dir.join("b.ron"), 2).expect_err("over the cap");
        assert_eq!(err.kind(), std::io::ErrorKind::FileTooLarge);
        assert!(
            store.list(Path::new("local")).is_empty(),
            "only direct entries"
        );
    }

    #[test]
    fn a_full_store_refuses_the_new_version_and_keeps_the_old() {
        let store = Flat::new(Memory::with_limit(Some(200)), "page");
        let path = Path::new("s/autosave.ron");
        store.write(path, b"old").expect("fits");
        let mut moved = false;
        let big = "x".repeat(300);
        let err = store
            .write_then(path, big.as_bytes(), &mut || {
                moved = true;
                Ok(())
            })
            .expect_err("over the limit");
        assert!(err.to_string().contains("full"), "{err}");
        assert!(!moved, "nothing moves before the new bytes are kept");
        assert_eq!(store.read(path, 1000).expect("old"), b"old");
        assert_eq!(
            store.list(Path::new("s")),
            [path.to_path_buf()],
            "no temporary left"
        );
    }
}
