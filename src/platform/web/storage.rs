//! The browser's localStorage as a [`KeyValue`]: strings by key, per site, kept across
//! reloads. Its quota is about 5 MB per site in Chromium and Firefox: a value over it is
//! refused with a sentence (the autosave reports it; the scene in the page is untouched).

use crate::platform::storage::KeyValue;

/// The page's `window.localStorage`, looked up at each use (nothing to hold across frames).
pub struct LocalStorage;

fn store() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok()?
}

impl KeyValue for LocalStorage {
    fn get(&self, key: &str) -> Option<String> {
        store()?.get_item(key).ok()?
    }

    fn set(&self, key: &str, value: &str) -> Result<(), String> {
        let store =
            store().ok_or("this page has no localStorage (a private window may refuse it)")?;
        store.set_item(key, value).map_err(|_| {
            format!(
                "the browser's storage for this site is full (about 5 MB; this entry is {} kB): \
                 use File › Save to keep the scene as a download",
                value.len().div_ceil(1024)
            )
        })
    }

    fn remove(&self, key: &str) {
        if let Some(store) = store() {
            let _ = store.remove_item(key);
        }
    }

    fn keys(&self) -> Vec<String> {
        let Some(store) = store() else {
            return Vec::new();
        };
        let count = store.length().unwrap_or(0);
        (0..count)
            .filter_map(|i| store.key(i).ok().flatten())
            .collect()
    }
}
