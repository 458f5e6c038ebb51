//! Shared by the environment tests: the row of spheres they light, and a uniform environment
//! written as a file (the furnace).

use std::path::{Path, PathBuf};

use glam::Vec3;
use shadelab::scene::{
    EnvironmentSource, Material, MeshKind, Object, OutputMode, Scene, Transform,
};

/// Three smooth spheres side by side: a grey dielectric (F0 0.04), gold (F0 from its colour,
/// little diffuse) and a blue plastic with a strong white specular.
pub fn spheres() -> Vec<Object> {
    let materials = [
        (Vec3::splat(0.5), Vec3::splat(0.04)),
        (Vec3::new(0.05, 0.04, 0.02), Vec3::new(1.0, 0.71, 0.29)),
        (Vec3::new(0.1, 0.25, 0.6), Vec3::splat(0.5)),
    ];
    materials
        .into_iter()
        .enumerate()
        .map(|(i, (diffuse, specular))| Object {
            name: format!("sphere {i}"),
            mesh: MeshKind::Sphere {
                segments: 64,
                rings: 32,
            },
            transform: Transform {
                translation: Vec3::new(1.15 * (i as f32 - 1.0), 0.0, 0.0),
                ..Transform::default()
            },
            material: Material {
                name: format!("sphere {i}"),
                ambient: Vec3::ZERO,
                diffuse,
                specular,
                shininess: 64.0,
                emission: Vec3::ZERO,
            },
            ..Object::default()
        })
        .collect()
}

/// A Radiance file `furnace.hdr` in `dir` of 64×32 texels of radiance 1 (RGBE stores 1.0
/// exactly).
pub fn uniform_hdr(dir: &Path) -> PathBuf {
    let path = dir.join("furnace.hdr");
    let (width, height) = (64usize, 32usize);
    let texels = vec![image::Rgb([1.0f32, 1.0, 1.0]); width * height];
    let file = std::fs::File::create(&path).expect("create the furnace file");
    image::codecs::hdr::HdrEncoder::new(std::io::BufWriter::new(file))
        .encode(&texels, width, height)
        .expect("write the furnace file");
    path
}

/// White and matte (Kd = 1, nothing else), lit only by `path`'s environment at `intensity`,
/// written as is (`display`, clip at 0 EV): a pixel is 255 × radiance.
pub fn lit_by_environment(mut scene: Scene, path: &Path, intensity: f32) -> Scene {
    for object in &mut scene.objects {
        object.material.ambient = Vec3::ZERO;
        object.material.diffuse = Vec3::ONE;
        object.material.specular = Vec3::ZERO;
        object.material.emission = Vec3::ZERO;
    }
    for light in &mut scene.lights {
        light.enabled = false;
    }
    scene.settings.show_light_markers = false;
    scene.settings.background = Vec3::ZERO;
    scene.settings.output = OutputMode::Display;
    scene.settings.environment.source = EnvironmentSource::File(path.to_owned());
    scene.settings.environment.intensity = intensity;
    scene
}
