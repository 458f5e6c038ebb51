//! Reading scene files (RON). Every failure names the file, the line and the field.

use std::path::{Path, PathBuf};

use super::{MAX_LIGHTS, SCENE_FILE_VERSION, Scene};

#[derive(Debug, thiserror::Error)]
pub enum SceneFileError {
    #[error("cannot read scene file {path}: {source}")]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}:{line}:{column}: {message}")]
    Syntax {
        path: PathBuf,
        line: usize,
        column: usize,
        message: String,
    },
    #[error("{path}: {field}: {message}")]
    Invalid {
        path: PathBuf,
        field: String,
        message: String,
    },
}

/// Reads and checks a scene file. The caller's current scene is untouched on error.
pub fn load_scene_file(path: &Path) -> Result<Scene, SceneFileError> {
    let text = std::fs::read_to_string(path).map_err(|source| SceneFileError::Read {
        path: path.to_owned(),
        source,
    })?;
    parse_scene(&text, path)
}

/// Parses scene text; `path` is only used in messages.
pub fn parse_scene(text: &str, path: &Path) -> Result<Scene, SceneFileError> {
    let scene: Scene = ron::from_str(text).map_err(|e| SceneFileError::Syntax {
        path: path.to_owned(),
        line: e.span.start.line,
        column: e.span.start.col,
        message: e.code.to_string(),
    })?;
    check(&scene).map_err(|(field, message)| SceneFileError::Invalid {
        path: path.to_owned(),
        field,
        message,
    })?;
    Ok(scene)
}

/// Values the parser accepts but the renderer cannot draw, as (field, why).
fn check(scene: &Scene) -> Result<(), (String, String)> {
    if scene.version != SCENE_FILE_VERSION {
        return Err((
            "version".into(),
            format!(
                "is {}, this build reads version {SCENE_FILE_VERSION}",
                scene.version
            ),
        ));
    }
    if scene.lights.len() > MAX_LIGHTS {
        return Err((
            "lights".into(),
            format!(
                "has {} lights, at most {MAX_LIGHTS} are drawn",
                scene.lights.len()
            ),
        ));
    }
    for (i, object) in scene.objects.iter().enumerate() {
        object
            .mesh
            .check()
            .map_err(|m| (format!("objects[{i}].mesh"), m))?;
        let m = &object.material;
        if !(m.shininess.is_finite() && m.shininess >= 0.0) {
            return Err((
                format!("objects[{i}].material.shininess"),
                format!("is {}, expected a number ≥ 0", m.shininess),
            ));
        }
        if !object.transform.matrix().is_finite() || object.transform.scale.min_element() == 0.0 {
            return Err((
                format!("objects[{i}].transform"),
                "must be finite with a non-zero scale".into(),
            ));
        }
    }
    let c = &scene.camera;
    if !(c.fov_y > 0.0 && c.fov_y < 180.0) {
        return Err((
            "camera.fov_y".into(),
            format!("is {}, expected degrees in 0..180", c.fov_y),
        ));
    }
    if !(c.near > 0.0 && c.far > c.near) {
        return Err((
            "camera.near/far".into(),
            format!("are {} and {}, expected 0 < near < far", c.near, c.far),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scene_round_trips() {
        let scene = Scene::default();
        let text = ron::ser::to_string_pretty(&scene, Default::default()).expect("serialises");
        let back = parse_scene(&text, Path::new("mem.ron")).expect("parses");
        assert_eq!(back, scene);
    }

    #[test]
    fn syntax_error_names_file_and_line() {
        let text = "(\n  version: 1,\n  objects: [ oops ],\n)";
        let err = parse_scene(text, Path::new("bad.ron")).expect_err("must fail");
        let msg = err.to_string();
        assert!(msg.starts_with("bad.ron:3:"), "{msg}");
    }

    #[test]
    fn bad_value_names_field() {
        let text = "(version: 1, camera: (fov_y: 0.0))";
        let err = parse_scene(text, Path::new("s.ron")).expect_err("must fail");
        assert!(err.to_string().contains("camera.fov_y"), "{err}");
        let text = "(version: 7)";
        let err = parse_scene(text, Path::new("s.ron")).expect_err("must fail");
        assert!(err.to_string().contains("version"), "{err}");
    }
}
