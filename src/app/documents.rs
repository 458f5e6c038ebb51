//! Opening and saving scene files from the app. A failed load never touches the current scene.

use std::path::{Path, PathBuf};

use super::state::AppState;
use crate::scene::{load_scene_file, save_scene_file};

/// How many recent files the File menu remembers.
pub const MAX_RECENT: usize = 8;

/// Loads `path` into `state`; on error the state is unchanged and the message says why.
pub fn open(state: &mut AppState, path: &Path) -> Result<(), String> {
    let scene = load_scene_file(path).map_err(|e| e.to_string())?;
    state.home_camera = scene.camera.clone();
    state.scene = scene;
    state.selected_object = 0;
    state.selected_light = 0;
    state.current_file = Some(path.to_owned());
    remember(&mut state.recent_files, path);
    Ok(())
}

/// Saves the scene to `path` (atomically) and makes it the current file.
pub fn save(state: &mut AppState, path: &Path) -> Result<(), String> {
    save_scene_file(path, &state.scene).map_err(|e| e.to_string())?;
    state.current_file = Some(path.to_owned());
    remember(&mut state.recent_files, path);
    Ok(())
}

fn remember(recent: &mut Vec<PathBuf>, path: &Path) {
    recent.retain(|p| p != path);
    recent.insert(0, path.to_owned());
    recent.truncate(MAX_RECENT);
}

/// The native "open" dialog for scene files.
pub fn ask_open() -> Option<PathBuf> {
    rfd::FileDialog::new()
        .set_title("Open scene")
        .add_filter("shadelab scene", &["ron"])
        .pick_file()
}

/// The native "save" dialog for files of `extension`.
pub fn ask_save(title: &str, extension: &str, suggested: &str) -> Option<PathBuf> {
    rfd::FileDialog::new()
        .set_title(title)
        .add_filter(extension, &[extension])
        .set_file_name(suggested)
        .save_file()
        .map(|p| {
            if p.extension().is_none() {
                p.with_extension(extension)
            } else {
                p
            }
        })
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
