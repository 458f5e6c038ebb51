//! Writing scene files: pretty RON, written to a temporary file and renamed over the
//! destination, so a crash while saving leaves the old file or the new one, never half of one.

use std::path::{Path, PathBuf};

use super::Scene;

#[derive(Debug, thiserror::Error)]
pub enum SaveSceneError {
    #[error("cannot encode the scene: {0}")]
    Encode(String),
    #[error("cannot save {path}: {message}")]
    Write { path: PathBuf, message: String },
}

/// The scene as the text of a scene file.
pub fn scene_to_ron(scene: &Scene) -> Result<String, SaveSceneError> {
    let config = ron::ser::PrettyConfig::default()
        .struct_names(false)
        .depth_limit(6);
    let body = ron::ser::to_string_pretty(scene, config)
        .map_err(|e| SaveSceneError::Encode(e.to_string()))?;
    Ok(format!(
        "// shadelab scene file (RON); see README.md\n{body}\n"
    ))
}

pub fn save_scene_file(path: &Path, scene: &Scene) -> Result<(), SaveSceneError> {
    let text = scene_to_ron(scene)?;
    crate::files::write_atomically(path, text.as_bytes()).map_err(|e| SaveSceneError::Write {
        path: path.to_owned(),
        message: format!("{e:#}"),
    })
}
