//! Opening and saving scene files from the app. A failed load never touches the current scene;
//! a save keeps the file's previous version as `FILE.bak`; and the app remembers what the file
//! held, to notice when another program changes it.

use std::path::{Path, PathBuf};

use super::disk_version::DiskVersion;
use super::state::AppState;
use crate::scene::{Scene, read_scene_file, scene_from_bytes, scene_to_ron};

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
    adopt(state, path, scene, &bytes, fits)
}

/// [`open`] for a file's bytes (a browser's picker hands over bytes, not a path): the same
/// checks, the same errors naming `path` (the file's name), the state unchanged on error.
pub fn open_bytes(
    state: &mut AppState,
    path: &Path,
    bytes: &[u8],
    fits: impl FnOnce(&Scene) -> Result<(), String>,
) -> Result<(), String> {
    let scene = scene_from_bytes(bytes, path).map_err(|e| e.to_string())?;
    adopt(state, path, scene, bytes, fits)
}

/// Makes a checked `scene`, read from `path`, the current one, if `fits` accepts it.
fn adopt(
    state: &mut AppState,
    path: &Path,
    scene: Scene,
    bytes: &[u8],
    fits: impl FnOnce(&Scene) -> Result<(), String>,
) -> Result<(), String> {
    fits(&scene).map_err(|why| format!("cannot open {}: {why}", path.display()))?;
    state.home_camera = scene.camera.clone();
    state.scene = scene;
    state.selected_object = 0;
    state.selected_light = 0;
    make_current(state, path, DiskVersion::of(bytes));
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
    // Natively the file at `path`; in a browser, a download of that name.
    let backup =
        crate::platform::user_file::save_keeping_backup(path, text.as_bytes(), "text/plain")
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
    fn picked_bytes_get_a_files_checks_and_a_failure_leaves_the_scene() {
        let mut state = AppState::default();
        state.scene.objects[0].material.shininess = 3.0;
        let before = state.scene.clone();
        let name = Path::new("picked.ron");
        let fits = |_: &Scene| Ok(());
        let err = open_bytes(
            &mut state,
            name,
            b"(\n  version: 3,\n  objects: [ oops ],\n)",
            fits,
        )
        .expect_err("a syntax error");
        assert!(err.starts_with("picked.ron:3:"), "{err}");
        let err = open_bytes(&mut state, name, b"(version: 3, colour: 1)", fits)
            .expect_err("an unknown field");
        assert!(err.starts_with("picked.ron:1:"), "{err}");
        let missing = b"(version: 3, objects: [(mesh: obj(path: \"not-picked-anywhere.obj\"))])";
        let err = open_bytes(&mut state, name, missing, fits).expect_err("no such mesh");
        assert!(
            err.starts_with("picked.ron: objects[0].mesh: ")
                && err.contains("not-picked-anywhere.obj"),
            "{err}"
        );
        let err = open_bytes(&mut state, name, &[0xff, 0xfe], fits).expect_err("not UTF-8");
        assert!(
            err.starts_with("cannot read scene file picked.ron"),
            "{err}"
        );
        let err = open_bytes(&mut state, name, b"(version: 3)", |_: &Scene| {
            Err("over the budget".to_owned())
        })
        .expect_err("refused by the budget");
        assert_eq!(err, "cannot open picked.ron: over the budget");
        assert_eq!(state.scene, before, "no failure touched the scene");
        assert_eq!(state.current_file, None);

        let text = scene_to_ron(&Scene::default()).expect("ron");
        open_bytes(&mut state, name, text.as_bytes(), fits).expect("opens");
        assert_eq!(state.scene, Scene::default());
        assert_eq!(state.current_file.as_deref(), Some(name));
    }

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
