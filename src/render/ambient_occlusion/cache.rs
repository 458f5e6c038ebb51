//! Running SSAO only when what it reads changes. Its passes read the camera, the target's size,
//! AO's settings and the lit objects' meshes and transforms — nothing a material, a light or the
//! shading model changes — so while a student tweaks a material or a light under a still camera
//! the occlusion of the last frame is still right. Prepare computes a key from everything the
//! passes read; a size's textures remember the key they were last drawn with, and a frame whose
//! key matches records no SSAO pass (timed as skipped, "nothing moved").
//!
//! As with the shadow maps (src/render/shadow/cache.rs), a key is marked drawn when the passes
//! are recorded, not in prepare, through an atomic since recording has only `&self`.

use std::hash::{DefaultHasher, Hash, Hasher};
use std::sync::atomic::{AtomicU64, Ordering};

use super::uniforms::AoUniforms;
use crate::scene::{AoResolution, Scene};

/// No key: nothing drawn yet (new textures, a rebuilt shader, or `redraw`). A computed key is
/// never this.
const NOTHING: u64 = 0;

/// The key of a frame's SSAO: its uniforms (camera, size, radius, bias, samples, blur, kernel),
/// its resolution, and each object's mesh, transform and mirroring (the pre-pass draws them).
pub fn frame_key(uniforms: &AoUniforms, resolution: AoResolution, scene: &Scene) -> u64 {
    let mut hasher = DefaultHasher::new();
    bytemuck::bytes_of(uniforms).hash(&mut hasher);
    resolution.hash(&mut hasher);
    scene.objects.len().hash(&mut hasher);
    for object in &scene.objects {
        object.mesh.hash(&mut hasher);
        for value in object.transform.matrix().to_cols_array() {
            value.to_bits().hash(&mut hasher);
        }
        object.transform.mirrors().hash(&mut hasher);
    }
    match hasher.finish() {
        NOTHING => 1,
        key => key,
    }
}

/// The key a size's AO textures were last drawn with.
#[derive(Debug, Default)]
pub struct DrawnKey(AtomicU64);

impl DrawnKey {
    pub fn holds(&self, key: u64) -> bool {
        self.0.load(Ordering::Relaxed) == key
    }

    pub fn mark_drawn(&self, key: u64) {
        self.0.store(key, Ordering::Relaxed);
    }

    pub fn forget(&self) {
        self.0.store(NOTHING, Ordering::Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Vec3, Vec4};

    fn key(scene: &Scene) -> u64 {
        let kernel = [Vec4::ZERO; super::super::uniforms::KERNEL_SIZE];
        let uniforms = AoUniforms::new(scene, [64, 40], &kernel);
        frame_key(&uniforms, AoResolution::Half, scene)
    }

    #[test]
    fn a_material_or_a_light_keeps_the_key_and_the_camera_or_an_object_changes_it() {
        let scene = Scene::default();
        let base = key(&scene);
        assert_eq!(base, key(&scene.clone()), "the same scene, the same key");

        let mut material = scene.clone();
        material.objects[0].material.shininess += 10.0;
        material.lights[0].position += Vec3::X;
        assert_eq!(
            key(&material),
            base,
            "materials and lights are not read by SSAO"
        );

        let mut camera = scene.clone();
        camera.camera.position += Vec3::Y * 0.1;
        assert_ne!(key(&camera), base, "the camera moved");

        let mut moved = scene.clone();
        moved.objects[0].transform.translation += Vec3::X * 0.01;
        assert_ne!(key(&moved), base, "an object moved");

        let mut radius = scene.clone();
        radius.settings.ambient_occlusion.radius *= 2.0;
        assert_ne!(key(&radius), base, "a setting SSAO reads changed");
    }

    #[test]
    fn a_key_is_held_once_marked_until_forgotten() {
        let drawn = DrawnKey::default();
        assert!(!drawn.holds(7));
        drawn.mark_drawn(7);
        assert!(drawn.holds(7) && !drawn.holds(8));
        drawn.forget();
        assert!(!drawn.holds(7));
    }
}
