//! The GPU draws exactly the reference equations: a plane facing the camera under lights of
//! every kind, each pixel compared with the CPU reference evaluated at the surface point under
//! the pixel centre (ray–plane intersection). Bound: 2/255 per channel.
//!
//! Toon's bands and spot have hard edges, where a last-bit difference between the GPU's and
//! the CPU's N·L or V·R flips a pixel to the neighbouring band; its test skips the pixels whose
//! reference N·L or V·R lies within `TOON_EDGE_EPSILON` of an edge (a thin line along each
//! edge) and compares every other pixel exactly.

mod common;

use glam::Vec3;
use shadelab::scene::{
    Attenuation, BlinnFactor, Camera, Light, LightKind, Material, MeshKind, Object, OutputMode,
    RenderSettings, Scene, Transform,
};
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::toon::toon_edge_margin;
use shadelab::shading::{Evaluation, ShadingModel, incidence};

const SIZE: u32 = 256;
const TOLERANCE: i32 = 2;
/// Toon: pixels whose N·L or V·R is this close to a band or spot edge are not compared.
const TOON_EDGE_EPSILON: f32 = 5e-4;

/// The lights of the original tests: one white-ish point light, or two.
fn point_lights(two_lights: bool) -> Vec<Light> {
    let mut lights = vec![Light {
        position: Vec3::new(0.3, 0.4, 1.2),
        ambient: Vec3::splat(0.3),
        diffuse: Vec3::new(1.0, 0.95, 0.9),
        specular: Vec3::ONE,
        ..Light::default()
    }];
    if two_lights {
        lights.push(Light {
            position: Vec3::new(-0.8, -0.5, 0.9),
            ambient: Vec3::splat(0.1),
            diffuse: Vec3::new(0.2, 0.3, 0.6),
            specular: Vec3::new(0.5, 0.5, 0.8),
            ..Light::default()
        });
    }
    lights
}

/// A warm point light in front of the upper right of the plane, dimmed with distance.
fn attenuated_point() -> Light {
    Light {
        kind: LightKind::Point,
        position: Vec3::new(0.4, 0.45, 1.1),
        ambient: Vec3::splat(0.25),
        diffuse: Vec3::new(1.0, 0.9, 0.8),
        specular: Vec3::ONE,
        attenuation: Attenuation {
            constant: 1.0,
            linear: 0.2,
            quadratic: 0.3,
        },
        ..Light::default()
    }
}

/// A blue spot 1.4 units in front of the plane: its outer cone (24°) meets the plane in a
/// circle of radius ≈ 0.62 around (−0.06, 0.03), inside the image and inside the plane.
fn spot() -> Light {
    Light {
        kind: LightKind::Spot,
        position: Vec3::new(-0.2, 0.1, 1.4),
        direction: Vec3::new(0.1, -0.05, -1.0),
        ambient: Vec3::splat(0.05),
        diffuse: Vec3::new(0.3, 0.5, 1.0),
        specular: Vec3::new(0.6, 0.7, 1.0),
        attenuation: Attenuation {
            constant: 1.0,
            linear: 0.1,
            quadratic: 0.0,
        },
        inner_cone: 12.0,
        outer_cone: 24.0,
        falloff: 1.5,
        ..Light::default()
    }
}

/// Dim sunlight from the upper left, slightly from the front.
fn directional() -> Light {
    Light {
        kind: LightKind::Directional,
        direction: Vec3::new(0.4, -0.6, -1.0),
        ambient: Vec3::splat(0.1),
        diffuse: Vec3::new(0.45, 0.4, 0.3),
        specular: Vec3::splat(0.5),
        ..Light::default()
    }
}

/// A glaring red light that is switched off: it must add nothing on either side.
fn switched_off() -> Light {
    Light {
        enabled: false,
        position: Vec3::new(0.0, 0.0, 0.5),
        ambient: Vec3::new(1.0, 0.0, 0.0),
        diffuse: Vec3::new(1.0, 0.0, 0.0),
        specular: Vec3::new(1.0, 0.0, 0.0),
        ..Light::default()
    }
}

/// A plane turned to face +Z, seen slightly from the side (so perspective-correct
/// interpolation matters), under `lights`. Per-vertex and per-face models get an 8×8 grid, so
/// that the spot's cone shows in their vertex colours too; per-fragment models one square.
fn plane_scene(
    model: ShadingModel,
    output: OutputMode,
    blinn_factor: BlinnFactor,
    lights: Vec<Light>,
) -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.6, 0.35, 2.8),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    let subdivisions = if model.evaluation() == Evaluation::PerFragment {
        1
    } else {
        8
    };
    Scene {
        objects: vec![Object {
            name: "plane".into(),
            mesh: MeshKind::Plane { subdivisions },
            transform: Transform {
                rotation: Vec3::new(90.0, 0.0, 0.0),
                ..Transform::default()
            },
            material: Material {
                name: "test".into(),
                ambient: Vec3::new(0.2, 0.15, 0.1),
                diffuse: Vec3::new(0.6, 0.5, 0.4),
                specular: Vec3::new(0.8, 0.8, 0.8),
                shininess: 24.0,
            },
        }],
        lights,
        camera,
        settings: RenderSettings {
            output,
            blinn_factor,
            show_light_markers: false,
            background: Vec3::ZERO,
            ..RenderSettings::default()
        },
        ..Scene::default()
    }
}

fn check(model: ShadingModel, scene: &Scene, name: &str) {
    let mut renderer = common::renderer();
    let gpu = common::render(&mut renderer, scene, model, SIZE, SIZE);
    let reference = ReferenceRenderer::new(scene, SIZE, SIZE);

    let mut expected = image::RgbaImage::new(SIZE, SIZE);
    let mut diff = image::RgbaImage::new(SIZE, SIZE);
    let (mut compared, mut worst, mut worst_at) = (0u32, 0i32, (0, 0));
    let (mut lo, mut hi) = (f32::MAX, f32::MIN);
    // Pixels that each spot light lights fully, and pixels outside its outer cone.
    let spots: Vec<&Light> = scene
        .lights
        .iter()
        .filter(|l| l.enabled && l.kind == LightKind::Spot)
        .collect();
    let (mut spot_full, mut spot_dark) = (vec![0u32; spots.len()], vec![0u32; spots.len()]);
    let ctx = reference.context();
    let mut on_toon_edge = 0u32;
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(px) = reference.pixel(model, x, y) else {
                continue;
            };
            // Within a pixel of a triangle edge the rasteriser may pick the neighbour.
            if px.edge_distance_px < 1.0 {
                continue;
            }
            if model == ShadingModel::Toon {
                let [a, b, c] = px.triangle;
                let n = (a.normal * px.bary.x + b.normal * px.bary.y + c.normal * px.bary.z)
                    .normalize_or_zero();
                let material = &scene.objects[px.object].material;
                if toon_edge_margin(px.point, n, material, &ctx) < TOON_EDGE_EPSILON {
                    on_toon_edge += 1;
                    continue;
                }
            }
            let want = (px.colour * 255.0).round();
            expected.put_pixel(
                x,
                y,
                image::Rgba([want.x as u8, want.y as u8, want.z as u8, 255]),
            );
            let got = gpu.get_pixel(x, y);
            let d = (0..3)
                .map(|c| (i32::from(got[c]) - want[c] as i32).abs())
                .max()
                .unwrap_or(0);
            let shade = (d * 60).min(255) as u8;
            diff.put_pixel(x, y, image::Rgba([shade, shade, shade, 255]));
            if d > worst {
                (worst, worst_at) = (d, (x, y));
            }
            compared += 1;
            for (i, light) in spots.iter().enumerate() {
                let cos_theta = (-incidence(light, px.point).0).dot(light.unit_direction());
                match light.spot_factor(cos_theta) {
                    f if f >= 1.0 => spot_full[i] += 1,
                    f if f <= 0.0 => spot_dark[i] += 1,
                    _ => {}
                }
            }
            lo = lo.min(px.colour.element_sum());
            hi = hi.max(px.colour.element_sum());
        }
    }
    // The comparison must cover most of the image and a real range of shades (a highlight).
    assert!(
        compared > SIZE * SIZE / 3,
        "{name}: only {compared} pixels compared"
    );
    // The edges are thin lines: skipping them leaves nearly all of the image.
    assert!(
        on_toon_edge < compared / 20,
        "{name}: {on_toon_edge} pixels on toon edges of {compared} compared"
    );
    // Per-fragment models must show the highlight (Lambert: its falloff); the two flat faces
    // must differ.
    let min_range = match model.evaluation() {
        Evaluation::PerFragment if model.has_specular() => 0.5,
        Evaluation::PerFragment => 0.2,
        _ => 0.02,
    };
    assert!(
        hi - lo > min_range,
        "{name}: too little variation ({lo}..{hi})"
    );
    // A spot's cone edge must lie inside the compared area, with light on both sides.
    for i in 0..spots.len() {
        assert!(
            spot_full[i] > compared / 20 && spot_dark[i] > compared / 20,
            "{name}: spot {i} lights {} pixels fully and leaves {} dark of {compared}",
            spot_full[i],
            spot_dark[i]
        );
    }
    if worst > TOLERANCE {
        common::save(&gpu, &format!("{name}-actual.png"));
        common::save(&expected, &format!("{name}-expected.png"));
        let path = common::save(&diff, &format!("{name}-difference.png"));
        panic!(
            "{name}: GPU differs from the reference by {worst}/255 at {worst_at:?} \
             (GPU {:?}); images beside {}",
            gpu.get_pixel(worst_at.0, worst_at.1),
            path.display()
        );
    }
}

/// `name: model, output, Blinn factor, lights[, settings change];`
macro_rules! reference_tests {
    ($($test:ident: $model:expr, $output:expr, $factor:expr, $lights:expr $(, $tweak:expr)?;)*) => {$(
        #[test]
        fn $test() {
            #[allow(unused_mut)]
            let mut scene = plane_scene($model, $output, $factor, $lights);
            $(($tweak)(&mut scene.settings);)?
            check($model, &scene, stringify!($test));
        }
    )*};
}

use BlinnFactor::{Four, One, Two};
use OutputMode::{Display, Linear};
use ShadingModel::{BlinnPhong, CookTorrance, Flat, Gouraud, GouraudBlinn, Lambert, Phong, Toon};

fn energy_normalised(settings: &mut RenderSettings) {
    settings.energy_normalised = true;
}

fn point_and_spot() -> Vec<Light> {
    vec![attenuated_point(), spot()]
}

fn directional_and_point() -> Vec<Light> {
    vec![directional(), attenuated_point()]
}

/// One light of each kind, plus one switched off.
fn three_kinds() -> Vec<Light> {
    vec![attenuated_point(), switched_off(), directional(), spot()]
}

reference_tests! {
    phong_display: Phong, Display, Four, point_lights(false);
    phong_linear: Phong, Linear, Four, point_lights(false);
    phong_two_lights: Phong, Display, Four, point_lights(true);
    blinn_phong_display: BlinnPhong, Display, Four, point_lights(false);
    blinn_phong_linear: BlinnPhong, Linear, Four, point_lights(false);
    blinn_phong_factor_one: BlinnPhong, Display, One, point_lights(true);
    gouraud_display: Gouraud, Display, Four, point_lights(false);
    gouraud_linear: Gouraud, Linear, Four, point_lights(true);
    flat_display: Flat, Display, Four, point_lights(false);
    flat_linear: Flat, Linear, Four, point_lights(true);

    phong_point_and_spot: Phong, Display, Four, point_and_spot();
    phong_directional_and_point: Phong, Linear, Four, directional_and_point();
    phong_three_kinds: Phong, Display, Four, three_kinds();
    phong_three_kinds_linear: Phong, Linear, Four, three_kinds();
    blinn_phong_point_and_spot: BlinnPhong, Linear, Four, point_and_spot();
    blinn_phong_directional_and_point: BlinnPhong, Display, One, directional_and_point();
    blinn_phong_three_kinds: BlinnPhong, Display, Four, three_kinds();
    blinn_phong_three_kinds_linear: BlinnPhong, Linear, Four, three_kinds();
    gouraud_point_and_spot: Gouraud, Display, Four, point_and_spot();
    gouraud_directional_and_point: Gouraud, Linear, Four, directional_and_point();
    gouraud_three_kinds: Gouraud, Display, Four, three_kinds();
    gouraud_three_kinds_linear: Gouraud, Linear, Four, three_kinds();
    flat_point_and_spot: Flat, Linear, Four, point_and_spot();
    flat_directional_and_point: Flat, Display, Four, directional_and_point();
    flat_three_kinds: Flat, Display, Four, three_kinds();
    flat_three_kinds_linear: Flat, Linear, Four, three_kinds();

    lambert_display: Lambert, Display, Four, point_lights(false);
    lambert_three_kinds_linear: Lambert, Linear, Four, three_kinds();
    gouraud_blinn_display: GouraudBlinn, Display, Four, point_lights(false);
    gouraud_blinn_three_kinds_linear: GouraudBlinn, Linear, One, three_kinds();
    cook_torrance_display: CookTorrance, Display, Four, point_lights(true);
    cook_torrance_linear: CookTorrance, Linear, Four, point_lights(false);
    cook_torrance_three_kinds: CookTorrance, Display, Four, three_kinds();
    cook_torrance_roughness_linear: CookTorrance, Linear, Four, point_and_spot(),
        |s: &mut RenderSettings| s.roughness = Some(0.55);
    toon_display: Toon, Display, Four, point_lights(true);
    toon_linear: Toon, Linear, Four, point_lights(false);
    toon_seven_bands_three_kinds: Toon, Display, Four, three_kinds(),
        |s: &mut RenderSettings| s.toon_bands = 7;

    phong_energy_normalised: Phong, Display, Four, point_lights(true), energy_normalised;
    blinn_phong_energy_normalised_linear: BlinnPhong, Linear, Two, three_kinds(), energy_normalised;
    gouraud_energy_normalised: Gouraud, Display, Four, point_lights(false), energy_normalised;
    gouraud_blinn_energy_normalised_linear: GouraudBlinn, Linear, One, directional_and_point(),
        energy_normalised;
    flat_energy_normalised: Flat, Linear, Four, point_and_spot(), energy_normalised;
}
