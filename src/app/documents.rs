//! Opening and saving scene files from the app. A failed load never touches the current scene;
//! a save keeps the file's previous version as `FILE.bak`; and the app remembers what the file
//! held, to notice when another program changes it.

use std::path::{Path, PathBuf};

use super::disk_version::DiskVersion;
use super::state::AppState;
use crate::scene::{Scene, read_scene_file, scene_to_ron};

/// How many recent files the File menu remembers.
pub const MAX_RECENT: usize = 8;

/// Loads `path` into `state` if it reads and `fits` accepts it (the window's GPU memory
/// budget); on error the state is unchanged and the message says why.
pub fn open(
    state: &mut AppState,
    path: &Path,
    fits: impl FnOnce(&Scene) -> Result<(), String>,
) -> Result<(), String> {
    let (scene, bytes) = read_scene_file(path).map_err(|e| e.to_string())?;
    fits(&scene).map_err(|why| format!("cannot open {}: {why}", path.display()))?;
    state.home_camera = scene.camera.clone();
    state.scene = scene;
    state.selected_object = 0;
    state.selected_light = 0;
    make_current(state, path, DiskVersion::of(&bytes));
    Ok(())
}

/// `path`, which held `version` when read, is the current file: Save writes there, and the
/// File menu's Recent lists it first.
pub fn make_current(state: &mut AppState, path: &Path, version: DiskVersion) {
    state.current_file = Some(path.to_owned());
    state.current_file_version = Some(version);
    remember(&mut state.recent_files, path);
}

/// Saves the scene to `path` (atomically, keeping the previous version as `FILE.bak`) and
/// makes it the current file. Returns the backup's path, if there was a file before.
pub fn save(state: &mut AppState, path: &Path) -> Result<Option<PathBuf>, String> {
    let text = scene_to_ron(&state.scene).map_err(|e| e.to_string())?;
    let backup = crate::files::write_keeping_backup(path, text.as_bytes())
        .map_err(|e| format!("cannot save {}: {e}", path.display()))?;
    state.current_file = Some(path.to_owned());
    state.current_file_version = Some(DiskVersion::of(text.as_bytes()));
    remember(&mut state.recent_files, path);
    Ok(backup)
}

fn remember(recent: &mut Vec<PathBuf>, path: &Path) {
    recent.retain(|p| p != path);
    recent.insert(0, path.to_owned());
    recent.truncate(MAX_RECENT);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recent_files_are_bounded_and_unique() {
        let mut recent = Vec::new();
        for i in 0..20 {
            remember(&mut recent, Path::new(&format!("/s/{}.ron", i % 10)));
        }
        assert_eq!(recent.len(), MAX_RECENT);
        assert_eq!(recent[0], PathBuf::from("/s/9.ron"));
        let mut unique = recent.clone();
        unique.dedup();
        assert_eq!(unique.len(), recent.len());
    }
}
