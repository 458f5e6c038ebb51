//! Scenes and closed forms the radiosity tests share: planes cut into patches, the closed
//! furnace box, and the configuration factor of parallel rectangles.

use glam::Vec3;
use shadelab::scene::{Material, MeshKind, Object, Scene, Transform};

/// A 2×2 plane facing +Y, moved and turned, each face cut `n`×`n` into patches.
pub fn plane(
    name: &str,
    translation: Vec3,
    rotation: Vec3,
    scale: f32,
    n: u32,
    material: &Material,
) -> Object {
    Object {
        name: name.into(),
        mesh: MeshKind::Plane { subdivisions: 1 },
        transform: Transform {
            translation,
            rotation,
            scale: Vec3::new(scale, 1.0, scale),
        },
        material: material.clone(),
        patch_subdivision: n,
        ..Object::default()
    }
}

/// A closed cube of side 2 about the origin, six planes turned to face inwards (a negative
/// scale would not turn a cube inside out: the mesh's normals still face out).
pub fn closed_box(n: u32, material: &Material) -> Scene {
    let faces = [
        ("floor", Vec3::NEG_Y, Vec3::ZERO),
        ("ceiling", Vec3::Y, Vec3::new(180.0, 0.0, 0.0)),
        ("+x", Vec3::X, Vec3::new(0.0, 0.0, 90.0)),
        ("-x", Vec3::NEG_X, Vec3::new(0.0, 0.0, -90.0)),
        ("-z", Vec3::NEG_Z, Vec3::new(90.0, 0.0, 0.0)),
        ("+z", Vec3::Z, Vec3::new(-90.0, 0.0, 0.0)),
    ];
    Scene {
        objects: faces
            .iter()
            .map(|(name, at, turn)| plane(name, *at, *turn, 1.0, n, material))
            .collect(),
        lights: Vec::new(),
        ..Scene::default()
    }
}

pub fn grey(reflectance: f32, emission: f32) -> Material {
    Material {
        diffuse: Vec3::splat(reflectance),
        emission: Vec3::splat(emission),
        ..Material::default()
    }
}

pub fn names(scene: &Scene) -> Vec<String> {
    scene.objects.iter().map(|o| o.name.clone()).collect()
}

pub fn scene_of(objects: Vec<Object>) -> Scene {
    Scene {
        objects,
        ..Scene::default()
    }
}

/// The form factor between two directly opposed, parallel a × b rectangles a distance c
/// apart, X = a/c, Y = b/c (Howell, "A catalog of radiation heat transfer configuration
/// factors", C-11; also Siegel & Howell, "Thermal Radiation Heat Transfer", appendix C):
///
/// F = 2/(πXY) · { ln √[(1+X²)(1+Y²)/(1+X²+Y²)] + X√(1+Y²) atan(X/√(1+Y²))
///               + Y√(1+X²) atan(Y/√(1+X²)) − X atan X − Y atan Y }
pub fn parallel_rectangles(a: f64, b: f64, c: f64) -> f64 {
    let (x, y) = (a / c, b / c);
    let (x2, y2) = (x * x, y * y);
    2.0 / (std::f64::consts::PI * x * y)
        * (((1.0 + x2) * (1.0 + y2) / (1.0 + x2 + y2)).sqrt().ln()
            + x * (1.0 + y2).sqrt() * (x / (1.0 + y2).sqrt()).atan()
            + y * (1.0 + x2).sqrt() * (y / (1.0 + x2).sqrt()).atan()
            - x * x.atan()
            - y * y.atan())
}
