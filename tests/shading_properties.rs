//! What the thesis claimed about the models, checked on real GPU renders.

mod common;

use glam::Vec3;
use shadelab::scene::{
    BlinnFactor, Camera, Light, Material, MaterialLibrary, MeshKind, Object, RenderSettings, Scene,
    Transform,
};
use shadelab::shading::ShadingModel;
use shadelab::shading::reference::ReferenceRenderer;

const SIZE: u32 = 256;

/// Only a specular term, so a pixel's brightness is the highlight alone.
fn specular_only(shininess: f32) -> Material {
    Material {
        name: "specular only".into(),
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ONE,
        shininess,
        emission: glam::Vec3::ZERO,
    }
}

fn scene_with(object: Object, light: Vec3, camera_at: Vec3) -> Scene {
    let mut camera = Camera {
        position: camera_at,
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    Scene {
        objects: vec![object],
        lights: vec![Light {
            position: light,
            ..Light::default()
        }],
        camera,
        settings: RenderSettings {
            show_light_markers: false,
            background: Vec3::ZERO,
            ..RenderSettings::default()
        },
        ..Scene::default()
    }
}

fn facing_plane(material: Material) -> Object {
    Object {
        name: "plane".into(),
        mesh: MeshKind::Plane { subdivisions: 1 },
        transform: Transform {
            rotation: Vec3::new(90.0, 0.0, 0.0),
            ..Transform::default()
        },
        material,
        ..Object::default()
    }
}

fn bright_pixels(image: &image::RgbaImage, threshold: f32) -> usize {
    image
        .pixels()
        .filter(|p| common::brightness(p) > threshold)
        .count()
}

#[test]
fn blinn_phong_with_k1_has_a_wider_highlight_than_phong() {
    let mut scene = scene_with(
        facing_plane(specular_only(32.0)),
        Vec3::new(0.4, 0.3, 1.5),
        Vec3::new(0.0, 0.0, 2.5),
    );
    let mut renderer = common::renderer();
    let phong = common::render(&mut renderer, &scene, ShadingModel::Phong, SIZE, SIZE);
    scene.settings.blinn_factor = BlinnFactor::One;
    let blinn_1 = common::render(&mut renderer, &scene, ShadingModel::BlinnPhong, SIZE, SIZE);
    scene.settings.blinn_factor = BlinnFactor::Four;
    let blinn_4 = common::render(&mut renderer, &scene, ShadingModel::BlinnPhong, SIZE, SIZE);

    let (p, b1, b4) = (
        bright_pixels(&phong, 0.5),
        bright_pixels(&blinn_1, 0.5),
        bright_pixels(&blinn_4, 0.5),
    );
    assert!(p > 50, "Phong shows no highlight ({p} pixels above half)");
    assert!(
        b1 as f32 > 2.0 * p as f32,
        "Blinn k=1: {b1} pixels vs Phong {p}"
    );
    // k = 4 is chosen to match Phong's highlight size.
    let ratio = b4 as f32 / p as f32;
    assert!(
        (0.6..1.6).contains(&ratio),
        "Blinn k=4: {b4} pixels vs Phong {p}"
    );
}

/// The thesis cube, seen head-on with the light in front: the highlight falls mid-face,
/// far from every vertex.
fn head_on_cube(subdivisions: u32, material: Material) -> Scene {
    scene_with(
        Object {
            name: "cube".into(),
            mesh: MeshKind::Cube { subdivisions },
            transform: Transform::default(),
            material,
            ..Object::default()
        },
        Vec3::new(0.2, 0.2, 2.0),
        Vec3::new(0.0, 0.0, 2.2),
    )
}

#[test]
fn gouraud_misses_the_highlight_on_the_24_vertex_cube() {
    let scene = head_on_cube(1, specular_only(32.0));
    let mut renderer = common::renderer();
    let phong = common::render(&mut renderer, &scene, ShadingModel::Phong, SIZE, SIZE);
    let gouraud = common::render(&mut renderer, &scene, ShadingModel::Gouraud, SIZE, SIZE);
    let (at, peak) = phong
        .enumerate_pixels()
        .map(|(x, y, p)| ((x, y), common::brightness(p)))
        .fold(
            ((0, 0), 0.0),
            |best, cur| if cur.1 > best.1 { cur } else { best },
        );
    let gouraud_there = common::brightness(gouraud.get_pixel(at.0, at.1));
    let gouraud_peak = gouraud.pixels().map(common::brightness).fold(0.0, f32::max);
    if !(peak > 0.9 && gouraud_there < 0.1 && gouraud_peak < 0.2) {
        common::save(&phong, "cube24-phong.png");
        common::save(&gouraud, "cube24-gouraud.png");
    }
    assert!(peak > 0.9, "Phong's highlight peaks at only {peak}");
    assert!(
        gouraud_there < 0.1,
        "Gouraud shows {gouraud_there} where Phong peaks"
    );
    assert!(
        gouraud_peak < 0.2,
        "Gouraud's brightest pixel is {gouraud_peak}"
    );
}

#[test]
fn gouraud_converges_to_phong_as_the_cube_is_subdivided() {
    let plastic = MaterialLibrary::builtin()
        .get("white-plastic")
        .cloned()
        .expect("white plastic");
    let mut renderer = common::renderer();
    let mut means = Vec::new();
    for n in [1, 4, 16, 64] {
        let scene = head_on_cube(n, plastic.clone());
        let phong = common::render(&mut renderer, &scene, ShadingModel::Phong, SIZE, SIZE);
        let gouraud = common::render(&mut renderer, &scene, ShadingModel::Gouraud, SIZE, SIZE);
        let (mut sum, mut count) = (0.0f64, 0u32);
        for (p, g) in phong.pixels().zip(gouraud.pixels()) {
            if p.0[..3] == [0, 0, 0] && g.0[..3] == [0, 0, 0] {
                continue; // background
            }
            let d: i32 = (0..3)
                .map(|c| (i32::from(p[c]) - i32::from(g[c])).abs())
                .sum();
            sum += f64::from(d) / (3.0 * 255.0);
            count += 1;
        }
        assert!(count > 1000, "the cube covers only {count} pixels");
        means.push(sum / f64::from(count));
    }
    for pair in means.windows(2) {
        assert!(
            pair[1] < pair[0],
            "mean |Gouraud − Phong| did not fall: {means:?}"
        );
    }
    assert!(
        means[3] < means[0] / 4.0,
        "too little convergence: {means:?}"
    );
}

#[test]
fn the_face_turned_away_from_the_light_is_darker() {
    let pearl = MaterialLibrary::builtin()
        .get("pearl")
        .cloned()
        .expect("pearl");
    // The light is to the front-left: +Z faces it, +X faces away (N·L < 0 there).
    let scene = scene_with(
        Object {
            name: "cube".into(),
            mesh: MeshKind::Cube { subdivisions: 1 },
            transform: Transform::default(),
            material: pearl,
            ..Object::default()
        },
        Vec3::new(-2.0, 0.5, 2.0),
        Vec3::new(1.6, 1.2, 3.2),
    );
    let reference = ReferenceRenderer::new(&scene, SIZE, SIZE);
    let mut renderer = common::renderer();
    for model in ShadingModel::ALL {
        let image = common::render(&mut renderer, &scene, model, SIZE, SIZE);
        let mean_around = |centre: Vec3| {
            let at = reference.to_pixel(centre).expect("face centre in view");
            let mut sum = 0.0;
            for dy in -3..=3 {
                for dx in -3..=3 {
                    let p = image.get_pixel((at.x as i32 + dx) as u32, (at.y as i32 + dy) as u32);
                    sum += common::brightness(p);
                }
            }
            sum / 49.0
        };
        let lit = mean_around(Vec3::new(0.0, 0.0, 0.5));
        let away = mean_around(Vec3::new(0.5, 0.0, 0.0));
        assert!(
            away < lit * 0.6,
            "{model}: the face away from the light ({away}) is not darker than the lit one ({lit})"
        );
        assert!(
            away > 0.05,
            "{model}: ambient light should still show ({away})"
        );
    }
}

/// The sum of a specular-only render's pixel values in 0..1: the highlight's total brightness.
fn total_brightness(image: &image::RgbaImage) -> f64 {
    image
        .pixels()
        .map(|p| f64::from(common::brightness(p)))
        .sum()
}

#[test]
fn energy_normalisation_keeps_the_highlight_energy_as_the_exponent_grows() {
    // A dim Ks keeps even the sharpest normalised highlight (× (n+2)/(2π) ≈ 10) below 1.
    let dim = |n: f32| Material {
        specular: Vec3::splat(0.06),
        ..specular_only(n)
    };
    let mut renderer = common::renderer();
    for model in [ShadingModel::Phong, ShadingModel::BlinnPhong] {
        let mut plain = Vec::new();
        let mut normalised = Vec::new();
        for n in [16.0, 64.0] {
            let mut scene = scene_with(
                facing_plane(dim(n)),
                Vec3::new(0.0, 0.0, 3.0),
                Vec3::new(0.0, 0.0, 3.0),
            );
            plain.push(total_brightness(&common::render(
                &mut renderer,
                &scene,
                model,
                SIZE,
                SIZE,
            )));
            scene.settings.energy_normalised = true;
            let image = common::render(&mut renderer, &scene, model, SIZE, SIZE);
            assert!(
                image.pixels().all(|p| p.0[..3].iter().all(|&c| c < 255)),
                "{model}: the normalised highlight clips at n = {n}"
            );
            normalised.push(total_brightness(&image));
        }
        // Unnormalised, the lobe's integral falls like 1/(n+1): about 3.8× from 16 to 64.
        let plain_drop = plain[0] / plain[1];
        let normalised_drop = normalised[0] / normalised[1];
        assert!(
            plain_drop > 2.5,
            "{model}: unnormalised totals {plain:?} should fall with n"
        );
        assert!(
            (0.7..1.4).contains(&normalised_drop),
            "{model}: normalised totals {normalised:?} should stay about equal"
        );
    }
}

#[test]
fn toon_diffuse_takes_as_many_values_as_it_has_bands() {
    // Diffuse only, one light close in front: N·L runs from 1 at the centre to about 0.3 in
    // the corners, so most bands show; the plane has one normal, so each band is one colour.
    let matte = Material {
        name: "matte".into(),
        ambient: Vec3::ZERO,
        diffuse: Vec3::splat(0.8),
        specular: Vec3::ZERO,
        shininess: 10.0,
        emission: glam::Vec3::ZERO,
    };
    let mut scene = scene_with(
        facing_plane(matte),
        Vec3::new(0.0, 0.0, 0.4),
        Vec3::new(0.0, 0.0, 2.5),
    );
    let mut renderer = common::renderer();
    for bands in [3, 5] {
        scene.settings.toon_bands = bands;
        let image = common::render(&mut renderer, &scene, ShadingModel::Toon, SIZE, SIZE);
        let mut values: Vec<u8> = image.pixels().map(|p| p[0]).collect();
        values.sort_unstable();
        values.dedup();
        // The background (0) coincides with the darkest band's value (0).
        assert!(
            values.len() <= bands as usize && values.len() >= bands as usize - 1,
            "{bands} bands: values {values:?}"
        );
        let phong = common::render(&mut renderer, &scene, ShadingModel::Lambert, SIZE, SIZE);
        let mut smooth: Vec<u8> = phong.pixels().map(|p| p[0]).collect();
        smooth.sort_unstable();
        smooth.dedup();
        assert!(smooth.len() > 50, "Lambert shows {} values", smooth.len());
    }
}

#[test]
fn cook_torrance_highlight_widens_and_dims_with_roughness() {
    let metal = Material {
        name: "metal".into(),
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::splat(0.9),
        shininess: 32.0,
        emission: glam::Vec3::ZERO,
    };
    let mut scene = scene_with(
        facing_plane(metal),
        Vec3::new(0.4, 0.3, 1.5),
        Vec3::new(0.0, 0.0, 2.5),
    );
    let mut renderer = common::renderer();
    let mut measures = Vec::new();
    for alpha in [0.1, 0.3, 0.6] {
        scene.settings.roughness = Some(alpha);
        let image = common::render(
            &mut renderer,
            &scene,
            ShadingModel::CookTorrance,
            SIZE,
            SIZE,
        );
        let peak = image.pixels().map(common::brightness).fold(0.0, f32::max);
        measures.push((alpha, peak, bright_pixels(&image, peak / 2.0)));
    }
    for pair in measures.windows(2) {
        let ((_, p0, w0), (_, p1, w1)) = (pair[0], pair[1]);
        assert!(
            p1 < p0 && w1 > w0,
            "rougher must be dimmer and wider: {measures:?}"
        );
    }
}
