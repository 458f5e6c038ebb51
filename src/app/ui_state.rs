//! eframe's stored UI state (`app.ron`: the window, egui's memory and the user's choices in
//! [`AppState`]), read so that a broken file is reported and reset, never silent.
//!
//! eframe itself writes `app.ron` in place (not atomically), so a crash while it writes can
//! cut it short; reading it, eframe then logs a warning nobody sees, starts from nothing and
//! overwrites the file at its next save. So the app checks the file itself at start: a file
//! that does not parse is moved aside before eframe writes again, and the user is told.

use std::path::Path;

use super::kept_aside;
use super::state::{AppState, STORAGE_KEY};
use crate::platform::time::now;

/// eframe's state file inside the data directory (`NativeOptions::persistence_path`).
pub const FILE: &str = "app.ron";
/// Name prefix of state files that could not be read.
pub const UNREADABLE: &str = "app.unreadable";

/// Checks `dir/app.ron`: if it exists and does not parse, moves it aside and says so (with
/// line:column). `None` when there is no file or it reads.
pub fn check_file(dir: &Path) -> Option<String> {
    if let Some(note) = SET_ASIDE.lock().ok().and_then(|mut n| n.take()) {
        return Some(note);
    }
    let path = dir.join(FILE);
    // The autosave's storage: the data directory natively; in a browser, where eframe keeps
    // its state in localStorage under its own keys, there is never an `app.ron` to check.
    let storage = crate::platform::host::storage();
    let text = match storage.read(&path, crate::files::MAX_READ_BYTES) {
        Ok(bytes) => bytes,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return None,
        // Not a regular file, too large or unreadable: eframe must not read it either.
        Err(e) => return Some(unreadable(&path, &format!("{}: {e}", path.display()))),
    };
    let error = match std::str::from_utf8(&text) {
        Err(e) => format!("{}: not UTF-8 text ({e})", path.display()),
        Ok(text) => match ron::from_str::<std::collections::HashMap<String, String>>(text) {
            Ok(_) => return None,
            Err(e) => format!(
                "{}:{}:{}: {}",
                path.display(),
                e.span.start.line,
                e.span.start.col,
                e.code
            ),
        },
    };
    Some(unreadable(&path, &error))
}

/// What [`set_aside_before_eframe`] said, for [`check_file`] to report once the app exists.
static SET_ASIDE: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// Before eframe reads `dir/app.ron`: one that is not a regular file (a FIFO would block
/// eframe for good, `/dev/zero` would fill the memory) or is over the read cap is moved aside,
/// and [`check_file`] reports it.
pub fn set_aside_before_eframe(dir: &Path) {
    let path = dir.join(FILE);
    let Ok(meta) = std::fs::metadata(&path) else {
        return;
    };
    if meta.is_file() && meta.len() <= crate::files::MAX_READ_BYTES {
        return;
    }
    if let Err(e) = crate::files::read_regular(&path, crate::files::MAX_READ_BYTES) {
        let note = unreadable(&path, &format!("{}: {e}", path.display()));
        if let Ok(mut slot) = SET_ASIDE.lock() {
            *slot = Some(note);
        }
    }
}

/// Moves the state file at `path` aside and says why, with `error`.
fn unreadable(path: &Path, error: &str) -> String {
    let storage = crate::platform::host::storage();
    let kept = match kept_aside::move_aside_in(&*storage, path, UNREADABLE, now()) {
        Ok(kept) => format!("the file is kept as {}", kept.display()),
        Err(e) => format!("it could not be moved aside ({e})"),
    };
    format!(
        "The saved window state could not be read: {error}. Window layout and choices start \
         from the defaults; {kept}."
    )
}

/// The user's saved choices from eframe's storage: `Ok(None)` when there are none, an error
/// naming the line:column when they do not decode (the caller reports it and starts from the
/// defaults; eframe's `get_value` would only log it).
pub fn restore(storage: Option<&dyn eframe::Storage>) -> Result<Option<AppState>, String> {
    let Some(text) = storage.and_then(|s| s.get_string(STORAGE_KEY)) else {
        return Ok(None);
    };
    AppState::from_ron(&text).map(Some).map_err(|e| {
        format!(
            "The saved choices (\"{STORAGE_KEY}\" in {FILE}) could not be read: {}:{}: {}. \
             They start from the defaults.",
            e.span.start.line, e.span.start.col, e.code
        )
    })
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use super::*;

    /// eframe's storage, as a map in memory.
    #[derive(Default)]
    struct Memory(HashMap<String, String>);

    impl eframe::Storage for Memory {
        fn get_string(&self, key: &str) -> Option<String> {
            self.0.get(key).cloned()
        }
        fn set_string(&mut self, key: &str, value: String) {
            self.0.insert(key.to_owned(), value);
        }
        fn remove_string(&mut self, key: &str) {
            self.0.remove(key);
        }
        fn flush(&mut self) {}
    }

    #[test]
    fn saved_choices_restore_and_broken_ones_are_an_error_with_the_place() {
        assert_eq!(restore(None), Ok(None));
        let mut storage = Memory::default();
        assert_eq!(restore(Some(&storage)), Ok(None));
        let state = AppState {
            fly_speed: 9.0,
            ..AppState::default()
        };
        let text = ron::ser::to_string(&state).expect("serialise");
        eframe::Storage::set_string(&mut storage, STORAGE_KEY, text.clone());
        assert_eq!(restore(Some(&storage)), Ok(Some(state)));
        // Cut short, as a crash while eframe wrote it leaves it.
        let cut = text[..text.len() / 2].to_owned();
        eframe::Storage::set_string(&mut storage, STORAGE_KEY, cut);
        let error = restore(Some(&storage)).expect_err("truncated");
        assert!(error.contains("1:"), "no line:column: {error}");
        assert!(error.contains("defaults"), "{error}");
    }

    #[test]
    fn a_state_file_that_does_not_parse_is_moved_aside_and_reported() {
        let dir = std::env::temp_dir().join(format!("shadelab-ui-state-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("dir");
        assert_eq!(check_file(&dir), None, "no file is no problem");
        std::fs::write(dir.join(FILE), "{\"shadelab\": \"()\"}").expect("write");
        assert_eq!(check_file(&dir), None, "a good file stays");
        assert!(dir.join(FILE).exists());
        std::fs::write(dir.join(FILE), "{\n  \"shadelab\": \"(fly_").expect("write");
        let message = check_file(&dir).expect("reported");
        assert!(message.contains("app.ron:2:"), "no line:column: {message}");
        let kept = kept_aside::list(&dir, UNREADABLE);
        assert_eq!(kept.len(), 1);
        assert!(
            message.contains(&kept[0].display().to_string()),
            "{message}"
        );
        assert!(!dir.join(FILE).exists(), "left for eframe to overwrite");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
