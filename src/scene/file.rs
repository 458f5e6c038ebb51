//! Reading scene files (RON). Every failure names the file, the line and the field.

use std::path::{Path, PathBuf};

use super::{MeshKind, SCENE_FILE_VERSION, Scene};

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
    read_scene_file(path).map(|(scene, _)| scene)
}

/// Reads and checks a scene file, and returns the bytes it held too, so that the app can tell
/// later whether another program changed the file.
pub fn read_scene_file(path: &Path) -> Result<(Scene, Vec<u8>), SceneFileError> {
    let read_error = |source| SceneFileError::Read {
        path: path.to_owned(),
        source,
    };
    // A FIFO, a device or a directory is refused at once, and a file over the cap unread.
    let bytes =
        crate::files::read_regular(path, crate::files::MAX_READ_BYTES).map_err(read_error)?;
    let scene = scene_from_bytes(&bytes, path)?;
    Ok((scene, bytes))
}

/// Checks a scene file's bytes as [`read_scene_file`] checks a file's (the size cap, UTF-8,
/// strict parsing): a file picked in a browser hands over bytes, not a path. `path` names it.
pub fn scene_from_bytes(bytes: &[u8], path: &Path) -> Result<Scene, SceneFileError> {
    let read_error = |source| SceneFileError::Read {
        path: path.to_owned(),
        source,
    };
    let cap = crate::files::MAX_READ_BYTES;
    if bytes.len() as u64 > cap {
        return Err(read_error(crate::files::too_large(bytes.len() as u64, cap)));
    }
    let text = std::str::from_utf8(bytes)
        .map_err(|e| read_error(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))?;
    parse_scene(text, path)
}

/// Parses and checks scene text. `path` names the file in messages, and its folder is where
/// relative OBJ paths are found. A UTF-8 byte-order mark at the start is skipped.
pub fn parse_scene(text: &str, path: &Path) -> Result<Scene, SceneFileError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut scene: Scene = ron::from_str(text).map_err(|e| SceneFileError::Syntax {
        path: path.to_owned(),
        line: e.span.start.line,
        column: e.span.start.col,
        message: super::strict::explain(text, &e),
    })?;
    let relative = resolve_obj_paths(&mut scene, path);
    let folder = path.parent().unwrap_or(Path::new(""));
    scene.settings.environment.resolve_path(folder);
    super::file_check::check(&scene).map_err(|(field, mut message)| {
        if let Some((_, written)) = relative
            .iter()
            .find(|(i, _)| field == format!("objects[{i}].mesh"))
        {
            message.push_str(&format!(
                " (the file says {}, relative to the scene file's folder)",
                written.display()
            ));
        }
        SceneFileError::Invalid {
            path: path.to_owned(),
            field,
            message,
        }
    })?;
    migrate(&mut scene);
    Ok(scene)
}

/// Makes each relative OBJ path relative to the scene file's folder instead of the working
/// directory, as other tools read them; returns the objects changed, with what the file said.
fn resolve_obj_paths(scene: &mut Scene, file: &Path) -> Vec<(usize, PathBuf)> {
    let folder = file.parent().unwrap_or(Path::new(""));
    let mut changed = Vec::new();
    for (i, object) in scene.objects.iter_mut().enumerate() {
        if let MeshKind::Obj { path, .. } = &mut object.mesh
            && path.is_relative()
            && !path.as_os_str().is_empty()
            && !folder.as_os_str().is_empty()
        {
            let written = std::mem::take(path);
            *path = folder.join(&written);
            changed.push((i, written));
        }
    }
    changed
}

/// Brings an older file's scene up to [`SCENE_FILE_VERSION`]. Version 1 had no shadows, no
/// ambient occlusion and no per-light or per-object shadow switches: every field version 2
/// added has a default (shadows and AO off, every light and object casting and receiving), so
/// what the file said is kept and only its version changes.
///
/// Version 2 had no radiosity: version 3's material `emission`, object `patch_subdivision`
/// and `settings.radiosity` default to no emission, one patch per triangle or quad, and the
/// direct view.
///
/// Version 3 had no environment: version 4's `settings.environment` defaults to none (with
/// intensity 1, no turn and the solid background), which draws what version 3 drew.
fn migrate(scene: &mut Scene) {
    if scene.version < SCENE_FILE_VERSION {
        scene.version = SCENE_FILE_VERSION;
    }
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
    fn old_light_loads_as_point_without_attenuation() {
        let text = "(version: 1, lights: [(position: (1.0, 2.0, 3.0), ambient: (0.1, 0.1, 0.1), \
                    diffuse: (1.0, 1.0, 1.0), specular: (1.0, 1.0, 1.0))])";
        let scene = parse_scene(text, Path::new("old.ron")).expect("parses");
        let light = &scene.lights[0];
        assert_eq!(light.kind, crate::scene::LightKind::Point);
        assert!(light.enabled);
        assert_eq!(light.attenuation, crate::scene::Attenuation::default());
        assert_eq!(light.position, glam::Vec3::new(1.0, 2.0, 3.0));
    }

    #[test]
    fn light_kinds_parse() {
        let text = "(version: 1, lights: [(kind: directional, direction: (0.0, -1.0, 0.0)), \
                    (kind: spot, enabled: false, inner_cone: 10.0, outer_cone: 20.0, falloff: 2.0, \
                    attenuation: (constant: 1.0, linear: 0.1, quadratic: 0.01))])";
        let scene = parse_scene(text, Path::new("k.ron")).expect("parses");
        assert_eq!(scene.lights[0].kind, crate::scene::LightKind::Directional);
        assert_eq!(scene.lights[1].kind, crate::scene::LightKind::Spot);
        assert!(!scene.lights[1].enabled);
        assert_eq!(scene.lights[1].attenuation.linear, 0.1);
    }

    #[test]
    fn bad_light_values_name_the_field() {
        let cases = [
            (
                "(position: (1.0, 2.0, 3.0)), (outer_cone: 95.0)",
                "lights[1].outer_cone",
            ),
            (
                "(inner_cone: 40.0, outer_cone: 30.0)",
                "lights[0].inner_cone",
            ),
            ("(inner_cone: -1.0)", "lights[0].inner_cone"),
            ("(direction: (0.0, 0.0, 0.0))", "lights[0].direction"),
            ("(diffuse: (1.0, -0.5, 1.0))", "lights[0].diffuse"),
            ("(ambient: (1.0, NaN, 1.0))", "lights[0].ambient"),
            ("(position: (inf, 0.0, 0.0))", "lights[0].position"),
            (
                "(attenuation: (linear: -0.1))",
                "lights[0].attenuation.linear",
            ),
            (
                "(attenuation: (constant: 0.0, linear: 0.0, quadratic: 0.0))",
                "lights[0].attenuation",
            ),
            (
                "(attenuation: (quadratic: NaN))",
                "lights[0].attenuation.quadratic",
            ),
            ("(falloff: -1.0)", "lights[0].falloff"),
            ("(falloff: inf)", "lights[0].falloff"),
        ];
        for (lights, field) in cases {
            let text = format!("(version: 1, lights: [{lights}])");
            let err = parse_scene(&text, Path::new("l.ron")).expect_err(&text);
            assert!(
                err.to_string().contains(&format!(" {field}: ")),
                "{text}: {err}"
            );
        }
    }

    #[test]
    fn bad_value_names_field() {
        let text = "(version: 1, camera: (fov_y: 0.0))";
        let err = parse_scene(text, Path::new("s.ron")).expect_err("must fail");
        assert!(err.to_string().contains("camera.fov_y"), "{err}");
        let text = "(version: 5)";
        let err = parse_scene(text, Path::new("s.ron")).expect_err("must fail");
        assert!(err.to_string().contains("version"), "{err}");
    }

    /// A version-1 file (written before shadows existed) opens with shadows and AO off, every
    /// light and object casting and receiving, everything it said kept, as version 4; saved
    /// again it is a version-4 file that reads back the same.
    #[test]
    fn version_1_files_migrate_to_version_4() {
        let v1 = "(version: 1, objects: [(name: \"pot\", mesh: teapot(level: 4))], \
                  lights: [(kind: spot, position: (0.0, 3.0, 0.0), direction: (0.0, -1.0, 0.0))], \
                  settings: (model: \"blinn-phong\", term: diffuse))";
        let scene = parse_scene(v1, Path::new("v1.ron")).expect("a version-1 file opens");
        assert_eq!(scene.version, 4);
        assert_eq!(
            scene.settings.shadows.technique,
            crate::scene::ShadowTechnique::Off
        );
        assert_eq!(
            scene.settings.ambient_occlusion.technique,
            crate::scene::AoTechnique::Off
        );
        assert!(scene.lights[0].casts_shadows);
        assert!(scene.objects[0].casts_shadows && scene.objects[0].receives_shadows);
        assert_eq!(scene.objects[0].name, "pot");
        assert_eq!(scene.lights[0].kind, crate::scene::LightKind::Spot);
        assert_eq!(scene.settings.model.name(), "blinn-phong");
        assert_eq!(scene.settings.term, crate::scene::TermView::Diffuse);
        let saved = crate::scene::scene_to_ron(&scene).expect("serialises");
        assert!(saved.contains("version: 4"), "{saved}");
        assert_eq!(parse_scene(&saved, Path::new("v4.ron")).expect("v4"), scene);
    }

    /// A version-2 file (before radiosity) opens with no emission, one patch per mesh face and
    /// the direct view, its shadows kept, as version 4.
    #[test]
    fn version_2_files_migrate_to_version_4() {
        let v2 = "(version: 2, objects: [(name: \"box\", material: (diffuse: (0.5, 0.5, 0.5)))], \
                  settings: (shadows: (technique: map)))";
        let scene = parse_scene(v2, Path::new("v2.ron")).expect("a version-2 file opens");
        assert_eq!(scene.version, 4);
        assert_eq!(scene.objects[0].material.emission, glam::Vec3::ZERO);
        assert_eq!(scene.objects[0].patch_subdivision, 1);
        assert_eq!(
            scene.settings.radiosity,
            crate::scene::RadiositySettings::default()
        );
        assert_eq!(
            scene.settings.shadows.technique,
            crate::scene::ShadowTechnique::Map
        );
    }

    /// A version-3 file (before environments) opens with no environment, everything it said
    /// kept, as version 4; saved, it says version 4 and reads back the same. A version-4 file's
    /// environment is kept.
    #[test]
    fn version_3_files_migrate_to_version_4() {
        use crate::scene::environment::{
            EnvironmentBackground, EnvironmentSource, ShippedEnvironment,
        };
        let v3 = "(version: 3, objects: [(name: \"lamp\", material: (emission: (2.0, 2.0, 2.0)))], \
                  settings: (tone: (operator: agx)))";
        let scene = parse_scene(v3, Path::new("v3.ron")).expect("a version-3 file opens");
        assert_eq!(scene.version, 4);
        assert_eq!(
            scene.settings.environment,
            crate::scene::EnvironmentSettings::default()
        );
        assert_eq!(scene.settings.environment.source, EnvironmentSource::None);
        assert_eq!(scene.objects[0].material.emission, glam::Vec3::splat(2.0));
        assert_eq!(
            scene.settings.tone.operator,
            crate::scene::ToneOperator::Agx
        );
        let saved = crate::scene::scene_to_ron(&scene).expect("serialises");
        assert!(saved.contains("version: 4"), "{saved}");
        assert!(!saved.contains("version: 3"), "{saved}");
        assert_eq!(parse_scene(&saved, Path::new("v4.ron")).expect("v4"), scene);

        let v4 = "(version: 4, settings: (environment: (source: shipped(lobby), \
                  intensity: 2.0, rotation_deg: -30.0, background: environment)))";
        let scene = parse_scene(v4, Path::new("v4.ron")).expect("a version-4 file opens");
        let env = &scene.settings.environment;
        assert_eq!(
            env.source,
            EnvironmentSource::Shipped(ShippedEnvironment::Lobby)
        );
        assert_eq!((env.intensity, env.rotation_deg), (2.0, -30.0));
        assert_eq!(env.background, EnvironmentBackground::Environment);
    }

    #[test]
    fn bad_radiosity_values_name_the_field() {
        let cases = [
            (
                "objects: [(material: (emission: (-1.0, 0.0, 0.0)))]",
                "objects[0].material.emission",
            ),
            (
                "objects: [(patch_subdivision: 0)]",
                "objects[0].patch_subdivision",
            ),
            (
                "settings: (radiosity: (hemicube_resolution: 300))",
                "settings.radiosity.hemicube_resolution",
            ),
            (
                "settings: (radiosity: (stop: unshot(0.0)))",
                "settings.radiosity.stop",
            ),
        ];
        for (body, field) in cases {
            let text = format!("(version: 3, {body})");
            let err = parse_scene(&text, Path::new("r.ron")).expect_err(&text);
            assert!(
                err.to_string().contains(&format!(" {field}: ")),
                "{text}: {err}"
            );
        }
    }

    #[test]
    fn bad_shadow_and_ao_values_name_the_field() {
        let cases = [
            (
                "settings: (shadows: (constant_bias: -0.001))",
                "settings.shadows.constant_bias",
            ),
            (
                "settings: (shadows: (slope_bias: -1.0))",
                "settings.shadows.slope_bias",
            ),
            (
                "settings: (shadows: (resolution: 1000))",
                "settings.shadows.resolution",
            ),
            (
                "settings: (shadows: (resolution: 8192))",
                "settings.shadows.resolution",
            ),
            (
                "settings: (ambient_occlusion: (radius: -1.0))",
                "settings.ambient_occlusion.radius",
            ),
            (
                "settings: (ambient_occlusion: (samples: 1000))",
                "settings.ambient_occlusion.samples",
            ),
            (
                "settings: (shadows: (technique: map)), \
                 lights: [(), (), (), (), (), (), (), (), ()]",
                "lights",
            ),
        ];
        for (body, field) in cases {
            let text = format!("(version: 2, {body})");
            let err = parse_scene(&text, Path::new("s.ron")).expect_err(&text);
            assert!(
                err.to_string().contains(&format!(" {field}: ")),
                "{text}: {err}"
            );
        }
        let text = "(version: 2, settings: (shadows: (kernel: \"7x7\")))";
        let err = parse_scene(text, Path::new("k.ron")).expect_err("unknown kernel");
        let message = err.to_string();
        assert!(
            message.starts_with("k.ron:1:")
                && message.contains("shadows.kernel: unknown kernel '7x7'"),
            "{message}"
        );
    }
}
