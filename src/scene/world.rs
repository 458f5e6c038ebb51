use glam::Vec3;
use serde::{Deserialize, Serialize};

use super::{Camera, Light, MaterialLibrary, Object, RenderSettings, Transform};
use crate::scene::MeshKind;

/// The scene file format version this build writes. It reads this one and the older ones: 1
/// had no shadows and no ambient occlusion, 2 no radiosity, 3 no environment. An older file
/// loads with what it lacks at its defaults (shadows, AO off; no emission, the direct view; no
/// environment) and is written back as this version.
pub const SCENE_FILE_VERSION: u32 = 4;

/// Everything that is drawn, and how.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scene {
    pub version: u32,
    pub objects: Vec<Object>,
    pub lights: Vec<Light>,
    pub camera: Camera,
    pub settings: RenderSettings,
}

impl Default for Scene {
    /// The thesis's scene: a pearl cube lit by one white point light.
    fn default() -> Self {
        let pearl = MaterialLibrary::builtin()
            .get("pearl")
            .cloned()
            .unwrap_or_default();
        let mut camera = Camera {
            position: Vec3::new(-0.9, 1.3, 4.4),
            ..Camera::default()
        };
        camera.look_at(Vec3::new(0.45, 0.4, 0.75));
        Self {
            version: SCENE_FILE_VERSION,
            objects: vec![Object {
                name: "pearl cube".into(),
                mesh: MeshKind::Cube { subdivisions: 1 },
                transform: Transform::default(),
                material: pearl,
                ..Object::default()
            }],
            lights: vec![Light::default()],
            camera,
            settings: RenderSettings::default(),
        }
    }
}
