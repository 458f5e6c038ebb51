//! The GPU draws exactly the reference equations: a plane facing the camera under lights of
//! every kind, each pixel compared with the CPU reference evaluated at the surface point under
//! the pixel centre (ray–plane intersection). Bound: 2/255 per channel.
//!
//! The cases come from the model table: every model is checked in every lighting case, and
//! in a case for each value of each parameter its row has, so no model can ship unchecked.
//!
//! Each case is drawn three ways, every one held to the same bound: with the generic pipeline
//! (what draws while a specialised one is built), and with pipelines specialised for the
//! scene by generated constants and by overridable constants.
//!
//! Models with hard edges (Toon's bands and spot) flip a pixel to the neighbouring band where a
//! last-bit difference between the GPU's and the CPU's N·L or V·R crosses an edge; their check
//! skips the pixels whose reference lies within `EDGE_EPSILON` of an edge (a thin line along
//! each edge) and compares every other pixel exactly.

mod common;

use glam::Vec3;
use shadelab::render::Specialisation;
use shadelab::scene::{
    Attenuation, BlinnFactor, Camera, Light, LightKind, Material, MeshKind, Object, OutputMode,
    RenderSettings, Scene, Transform,
};
use shadelab::shading::evaluation::interpolate;
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::{Evaluation, Parameter, ShadingModel, incidence};

const SIZE: u32 = 256;
const TOLERANCE: i32 = 2;
/// Pixels whose N·L or V·R is this close to a hard edge (a band, a spot) are not compared.
const EDGE_EPSILON: f32 = 5e-4;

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
                emission: glam::Vec3::ZERO,
            },
            ..Object::default()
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

/// Compares the GPU with the reference for `model`, drawn with each kind of pipeline; the
/// error says which, where and how much.
fn check(model: ShadingModel, scene: &Scene, name: &str) -> Result<(), String> {
    let reference = ReferenceRenderer::new(scene, SIZE, SIZE);
    let mut renderer = common::renderer();
    for pipelines in Specialisation::ALL {
        renderer.set_specialisation(pipelines);
        let gpu = common::render(&mut renderer, scene, model, SIZE, SIZE);
        let name = format!("{name}_{}", pipelines.name());
        compare(model, scene, &reference, &gpu, &name)?;
    }
    if renderer.specialised_stats().built == 0 {
        return Err(format!("{name}: no specialised pipeline was built"));
    }
    Ok(())
}

/// One image against the reference.
fn compare(
    model: ShadingModel,
    scene: &Scene,
    reference: &ReferenceRenderer,
    gpu: &image::RgbaImage,
    name: &str,
) -> Result<(), String> {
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
    let mut on_edge = 0u32;
    let spec = model.spec();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(px) = reference.pixel(model, x, y) else {
                continue;
            };
            // Within a pixel of a triangle edge the rasteriser may pick the neighbour.
            if px.edge_distance_px < 1.0 {
                continue;
            }
            if spec.has_hard_edges() {
                let (_, n) = interpolate(&px.triangle, px.bary);
                let material = &scene.objects[px.object].material;
                if spec.edge_margin(px.point, n, material, &ctx) < EDGE_EPSILON {
                    on_edge += 1;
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
    if compared <= SIZE * SIZE / 3 {
        return Err(format!("{name}: only {compared} pixels compared"));
    }
    // The edges are thin lines: skipping them leaves nearly all of the image.
    if on_edge >= compared / 20 {
        return Err(format!(
            "{name}: {on_edge} pixels on hard edges of {compared} compared"
        ));
    }
    // Per-fragment models must show the highlight (Lambert: its falloff); the two flat faces
    // must differ.
    let min_range = match model.evaluation() {
        Evaluation::PerFragment if model.has_specular() => 0.5,
        Evaluation::PerFragment => 0.2,
        _ => 0.02,
    };
    if hi - lo <= min_range {
        return Err(format!("{name}: too little variation ({lo}..{hi})"));
    }
    // A spot's cone edge must lie inside the compared area, with light on both sides.
    for i in 0..spots.len() {
        if spot_full[i] <= compared / 20 || spot_dark[i] <= compared / 20 {
            return Err(format!(
                "{name}: spot {i} lights {} pixels fully and leaves {} dark of {compared}",
                spot_full[i], spot_dark[i]
            ));
        }
    }
    if worst > TOLERANCE {
        common::save(gpu, &format!("{name}-actual.png"));
        common::save(&expected, &format!("{name}-expected.png"));
        let path = common::save(&diff, &format!("{name}-difference.png"));
        return Err(format!(
            "{name}: GPU differs from the reference by {worst}/255 at {worst_at:?} \
             (GPU {:?}); images beside {}",
            gpu.get_pixel(worst_at.0, worst_at.1),
            path.display()
        ));
    }
    Ok(())
}

/// Checks every model that `applies` to in one lighting case, and fails with all the models
/// that differ. `tweak` changes the settings (a parameter's value) before the check.
fn check_models(
    case: &str,
    applies: impl Fn(ShadingModel) -> bool,
    output: OutputMode,
    blinn_factor: BlinnFactor,
    lights: fn() -> Vec<Light>,
    tweak: impl Fn(&mut RenderSettings),
) {
    let models: Vec<ShadingModel> = ShadingModel::ALL
        .into_iter()
        .filter(|&m| applies(m))
        .collect();
    assert!(
        !models.is_empty(),
        "{case}: no model in the table has this case"
    );
    let failures: Vec<String> = models
        .into_iter()
        .filter_map(|model| {
            let mut scene = plane_scene(model, output, blinn_factor, lights());
            tweak(&mut scene.settings);
            check(model, &scene, &format!("{}_{case}", model.name())).err()
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Whether the model's row has the parameter.
fn has(parameter: Parameter) -> impl Fn(ShadingModel) -> bool {
    move |m| m.spec().parameters().contains(&parameter)
}

fn every(_: ShadingModel) -> bool {
    true
}

fn unchanged(_: &mut RenderSettings) {}

use BlinnFactor::{Four, One, Two};
use OutputMode::{Display, Linear};

fn one_point_light() -> Vec<Light> {
    point_lights(false)
}

fn two_point_lights() -> Vec<Light> {
    point_lights(true)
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

/// `test: which models, output, Blinn factor, lights, settings change;`
macro_rules! cases {
    ($($test:ident: $applies:expr, $output:expr, $factor:expr, $lights:expr, $tweak:expr;)*) => {$(
        #[test]
        fn $test() {
            check_models(stringify!($test), $applies, $output, $factor, $lights, $tweak);
        }
    )*};
}

cases! {
    // Every model, in every lighting case.
    every_model_one_light_display: every, Display, Four, one_point_light, unchanged;
    every_model_one_light_linear: every, Linear, Four, one_point_light, unchanged;
    every_model_two_lights: every, Display, Four, two_point_lights, unchanged;
    every_model_point_and_spot: every, Linear, Four, point_and_spot, unchanged;
    every_model_directional_and_point: every, Display, Four, directional_and_point, unchanged;
    every_model_three_kinds: every, Display, Four, three_kinds, unchanged;
    every_model_three_kinds_linear: every, Linear, Four, three_kinds, unchanged;

    // Every model with a parameter, at other values of it.
    blinn_factor_one: has(Parameter::BlinnFactor), Display, One, two_point_lights, unchanged;
    blinn_factor_two_three_kinds: has(Parameter::BlinnFactor), Linear, Two, three_kinds, unchanged;
    energy_normalised: has(Parameter::EnergyNormalised), Display, Four, two_point_lights,
        |s: &mut RenderSettings| s.energy_normalised = true;
    energy_normalised_three_kinds_linear: has(Parameter::EnergyNormalised), Linear, Two,
        three_kinds, |s: &mut RenderSettings| s.energy_normalised = true;
    roughness_set: has(Parameter::Roughness), Linear, Four, point_and_spot,
        |s: &mut RenderSettings| s.roughness = Some(0.55);
    seven_bands: has(Parameter::ToonBands), Display, Four, three_kinds,
        |s: &mut RenderSettings| s.toon_bands = 7;
}

/// The GPU raises a whole exponent below 256 by squaring and any other by `pow`
/// (lighting.wgsl, `specular_power`; Blinn's lobes always by `pow`): every model with a
/// highlight matches the reference on both sides of that line. 5 and 63 (every bit up to 32)
/// and 255 (every bit) are squared; 12.3, 256 and 300 take `pow`.
#[test]
fn whole_and_fractional_exponents_match_the_reference() {
    let failures: Vec<String> = ShadingModel::ALL
        .into_iter()
        .filter(|m| m.has_specular())
        .flat_map(|model| {
            [5.0, 12.3, 63.0, 255.0, 256.0, 300.0].map(|shininess| (model, shininess))
        })
        .filter_map(|(model, shininess)| {
            let mut scene = plane_scene(model, Display, One, two_point_lights());
            scene.objects[0].material.shininess = shininess;
            check(
                model,
                &scene,
                &format!("{}_shininess_{shininess}", model.name()),
            )
            .err()
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
