//! What the bench measures: the sphere sweep, or a scene file at each size.

use std::path::Path;

use glam::Vec3;

use super::{QUICK_DETAIL, QUICK_LIGHTS, SWEEP_DETAIL, SWEEP_LIGHTS, UsageError};
use crate::scene::{
    Camera, Light, MaterialLibrary, MeshKind, Object, RenderSettings, Scene, Transform,
    load_scene_file,
};

/// One scene at one size.
pub struct Case {
    pub name: String,
    pub scene: Scene,
    pub width: u32,
    pub height: u32,
}

/// The sphere sweep: detail × size × light count.
pub fn sweep_cases(quick: bool, sizes: &[(u32, u32)]) -> Vec<Case> {
    let (detail, lights): (&[u32], &[usize]) = if quick {
        (&QUICK_DETAIL, &QUICK_LIGHTS)
    } else {
        (&SWEEP_DETAIL, &SWEEP_LIGHTS)
    };
    let mut cases = Vec::new();
    for &d in detail {
        let mesh = MeshKind::Sphere {
            segments: d,
            rings: d,
        };
        for &(width, height) in sizes {
            for &count in lights {
                cases.push(Case {
                    name: mesh.describe(),
                    scene: sweep_scene(mesh.clone(), count),
                    width,
                    height,
                });
            }
        }
    }
    cases
}

/// A white-plastic sphere filling most of the frame's height, lit by `lights` point lights
/// spread on a ring in front of it; no light markers.
pub fn sweep_scene(mesh: MeshKind, lights: usize) -> Scene {
    let material = MaterialLibrary::builtin()
        .get("white-plastic")
        .cloned()
        .unwrap_or_default();
    let mut camera = Camera {
        position: Vec3::new(0.0, 0.0, 2.4),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    // The lights share the brightness of one, so a case with more lights is not brighter.
    let share = 1.0 / lights.max(1) as f32;
    let lights = (0..lights)
        .map(|i| {
            let angle = std::f32::consts::TAU * i as f32 / lights as f32;
            Light {
                position: Vec3::new(2.0 * angle.cos(), 2.0 * angle.sin() + 0.5, 2.5),
                ambient: Vec3::splat(0.1 * share),
                diffuse: Vec3::splat(share),
                specular: Vec3::splat(share),
                ..Light::default()
            }
        })
        .collect();
    Scene {
        objects: vec![Object {
            name: mesh.describe(),
            mesh,
            transform: Transform {
                scale: Vec3::splat(1.6),
                ..Transform::default()
            },
            material,
        }],
        lights,
        camera,
        settings: RenderSettings {
            show_light_markers: false,
            ..RenderSettings::default()
        },
        ..Scene::default()
    }
}

/// `--scene FILE`: that scene at each size, checked before the GPU is touched.
pub fn scene_file_cases(path: &Path, sizes: &[(u32, u32)]) -> Result<Vec<Case>, UsageError> {
    let scene = load_scene_file(path).map_err(|e| UsageError(e.to_string()))?;
    if let Some(bad) = scene.objects.iter().find_map(|o| o.mesh.check().err()) {
        return Err(UsageError(format!("bad mesh in {}: {bad}", path.display())));
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scene".into());
    Ok(sizes
        .iter()
        .map(|&(width, height)| Case {
            name: name.clone(),
            scene: scene.clone(),
            width,
            height,
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::super::{QUICK_SIZES, SWEEP_SIZES};
    use super::*;

    #[test]
    fn quick_sweep_is_small_and_full_sweep_covers_the_issue() {
        assert_eq!(sweep_cases(true, &QUICK_SIZES).len(), 3 * 2);
        let full = sweep_cases(false, &SWEEP_SIZES);
        assert_eq!(full.len(), 5 * 3 * 3);
        assert!(full.iter().all(|c| !c.scene.settings.show_light_markers));
        assert!(
            full.iter()
                .any(|c| c.scene.lights.len() == crate::scene::MAX_LIGHTS)
        );
    }
}
