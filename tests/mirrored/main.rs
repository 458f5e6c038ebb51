//! Mirrored objects (a transform with a negative determinant), as one test binary: the GPU
//! draws a mirrored cube and teapot as the CPU reference does, with shadows on; the reference
//! shows them as their mirror images (the same scene with unmirrored geometry that has the same
//! shape); a mirrored caster casts the shadow its mirror-image geometry casts, under every cull
//! setting of the depth pass; the normals, SSAO's pre-pass and the wireframe show the mirror
//! image too; the radiosity hemicube shoots from and sees a mirrored patch as its mirror image;
//! the reversed index buffers are made once. (Picking: `src/scene/pick.rs`'s tests.)
//!
//! Every scene is assets/scenes/shadows.ron (a teapot and a cube on a floor under a point, a
//! directional and a spot light, shadow maps with a hard kernel) with its objects mirrored.
//! Both meshes have a mirror symmetry, so a mirrored one is the same shape as an unmirrored
//! one turned: the cube is symmetric about each axis, and the teapot (spout along +X) about
//! its XY plane (z → −z), so `scale: (-s, s, s)` is the teapot turned 180° about Y, and
//! `(-s, -s, -s)` the teapot turned 180° about Z.

#[path = "../common/mod.rs"]
mod common;

mod counts;
mod passes;
mod radiosity;
mod reference;
mod shadows;

use glam::Vec3;
use shadelab::scene::{AoTechnique, PcfKernel, Scene, ShadowTechnique, parse_scene};

pub const WIDTH: u32 = 320;
pub const HEIGHT: u32 = 240;

/// assets/scenes/shadows.ron with shadow maps (hard kernel) on, AO off (SSAO is not what the
/// traced reference draws) and no light markers (the reference has none).
pub fn shadows_scene() -> Scene {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/shadows.ron");
    let text = std::fs::read_to_string(path).expect("assets/scenes/shadows.ron");
    let mut scene = parse_scene(&text, std::path::Path::new(path)).expect("shadows.ron parses");
    scene.settings.shadows.technique = ShadowTechnique::Map;
    scene.settings.shadows.kernel = PcfKernel::Hard;
    scene.settings.ambient_occlusion.technique = AoTechnique::Off;
    scene.settings.show_light_markers = false;
    scene
}

/// The index of the object called `name`.
pub fn index_of(scene: &Scene, name: &str) -> usize {
    scene
        .objects
        .iter()
        .position(|o| o.name == name)
        .unwrap_or_else(|| panic!("shadows.ron has no object {name:?}"))
}

/// How the teapot and the cube are mirrored: the signs their scales are multiplied by.
#[derive(Clone, Copy, Debug)]
pub struct Mirror {
    pub teapot: Vec3,
    pub cube: Vec3,
}

/// One axis and all three: the two kinds of mirror (a plane reflection, and a point reflection,
/// which is also odd).
pub const MIRRORS: [Mirror; 2] = [
    Mirror {
        teapot: Vec3::new(-1.0, 1.0, 1.0),
        cube: Vec3::new(1.0, 1.0, -1.0),
    },
    Mirror {
        teapot: Vec3::new(-1.0, -1.0, -1.0),
        cube: Vec3::new(-1.0, -1.0, -1.0),
    },
];

/// The scene with the teapot and the cube mirrored as `mirror` says.
pub fn mirrored(mirror: Mirror) -> Scene {
    let mut scene = shadows_scene();
    let teapot = index_of(&scene, "teapot");
    let cube = index_of(&scene, "cube");
    scene.objects[teapot].transform.scale *= mirror.teapot;
    scene.objects[cube].transform.scale *= mirror.cube;
    assert!(scene.objects[teapot].transform.mirrors());
    assert!(scene.objects[cube].transform.mirrors());
    scene
}

/// The same shapes as [`mirrored`] without a mirror: the cube as it is, the teapot turned
/// (see the top of this file). Its rotation in shadows.ron is about Y only.
pub fn mirror_image(mirror: Mirror) -> Scene {
    let mut scene = shadows_scene();
    let index = index_of(&scene, "teapot");
    let teapot = &mut scene.objects[index];
    assert_eq!(teapot.transform.rotation.x, 0.0);
    assert_eq!(teapot.transform.rotation.z, 0.0);
    // Euler XYZ: R = Rx·Ry·Rz, so a turn of the mesh about its own Z comes last.
    if mirror.teapot == Vec3::new(-1.0, 1.0, 1.0) {
        teapot.transform.rotation.y += 180.0;
    } else {
        assert_eq!(mirror.teapot, Vec3::NEG_ONE);
        teapot.transform.rotation.z += 180.0;
    }
    scene
}
