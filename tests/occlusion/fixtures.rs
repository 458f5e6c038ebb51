//! What several of this binary's files build their scenes and read their images with.

use glam::{Vec3, Vec4Swizzles};
use shadelab::scene::{Material, MeshKind, Object, Scene, Transform};

/// A plain grey, mostly diffuse material.
pub fn grey_material() -> Material {
    Material {
        name: "grey".into(),
        ambient: Vec3::splat(0.1),
        diffuse: Vec3::splat(0.6),
        specular: Vec3::splat(0.3),
        shininess: 20.0,
        emission: Vec3::ZERO,
    }
}

/// An object named `name`: `mesh` moved to `translation` and scaled by `scale`.
pub fn object(name: &str, mesh: MeshKind, translation: Vec3, scale: Vec3) -> Object {
    Object {
        name: name.into(),
        mesh,
        transform: Transform {
            translation,
            scale,
            ..Transform::default()
        },
        ..Object::default()
    }
}

/// The camera ray through the centre of pixel (`x`, `y`) of a `width`×`height` view of
/// `scene`: its point on the near plane and a direction whose length reaches depth 0.5.
pub fn pixel_ray(scene: &Scene, x: u32, y: u32, width: u32, height: u32) -> (Vec3, Vec3) {
    let inverse = scene
        .camera
        .view_projection(width as f32 / height as f32)
        .inverse();
    let ndc_x = (x as f32 + 0.5) / width as f32 * 2.0 - 1.0;
    let ndc_y = 1.0 - (y as f32 + 0.5) / height as f32 * 2.0;
    let unproject = |z: f32| {
        let p = inverse * glam::Vec4::new(ndc_x, ndc_y, z, 1.0);
        p.xyz() / p.w
    };
    let near = unproject(0.0);
    (near, unproject(0.5) - near)
}

/// A grey view's level (0..1) at (`x`, `y`): its red channel.
pub fn grey_level(image: &image::RgbaImage, x: u32, y: u32) -> f32 {
    f32::from(image.get_pixel(x, y)[0]) / 255.0
}

/// The largest difference of any channel of any pixel, in 8-bit steps.
pub fn largest_difference(a: &image::RgbaImage, b: &image::RgbaImage) -> u8 {
    a.pixels()
        .zip(b.pixels())
        .flat_map(|(p, q)| p.0.iter().zip(q.0).map(|(x, y)| x.abs_diff(y)))
        .max()
        .unwrap_or(0)
}

/// assets/scenes/shadows.ron as it ships: the occlusion tests' common scene.
pub fn shadows_ron() -> Scene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/shadows.ron");
    shadelab::scene::load_scene_file(&path).expect("assets/scenes/shadows.ron loads")
}

/// The shadow term view with shadow maps of `resolution` texels and the hard kernel, light
/// markers hidden: what the shadow-map tests look at.
pub fn show_shadow_maps(scene: &mut Scene, resolution: u32) {
    scene.settings.show_light_markers = false;
    scene.settings.term = shadelab::scene::TermView::Shadow;
    let shadows = &mut scene.settings.shadows;
    shadows.technique = shadelab::scene::ShadowTechnique::Map;
    shadows.resolution = resolution;
    shadows.kernel = shadelab::scene::PcfKernel::Hard;
}
