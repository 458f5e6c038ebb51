//! HDR: the scene pass draws linear radiance into a float target and the tone pass exposes,
//! maps and encodes it (src/render/tone/).
//!
//! - Today's images stay: every shipped scene, rendered by `shadelab render` with its own
//!   settings (clip, 0 EV), is within 1/255 of the image the renderer drew before the float
//!   target existed (`tests/hdr_before/*.png`, made by the previous commit's binary on llvmpipe;
//!   on another adapter this part is skipped, as its pictures differ by more than rounding).
//! - Exposure: +1 EV on the GPU is, pixel by pixel, the CPU reference's value at twice the
//!   radiance (a scene whose light colours are doubled: no exposure code in the expectation).
//! - Intensity: a light of intensity 4 is four times the linear radiance of intensity 1 on
//!   the CPU, and on the GPU equals the reference with colours ×4; at −2 EV its image is the
//!   intensity-1 image.
//! - The 8-bit fallback (for devices without float targets) draws the same within its bound.

mod common;

use glam::Vec3;
use shadelab::render::{Msaa, RenderTarget, Renderer, SceneFormat, Specialisation};
use shadelab::scene::{MeshKind, OutputMode, Scene, TermView, ToneOperator};
use shadelab::shading::ShadingModel;
use shadelab::shading::reference::ReferenceRenderer;

const SIZE: u32 = 128;
/// As tests/gpu_reference.rs: the GPU against the CPU reference, per channel.
const TOLERANCE: i32 = 2;

/// The largest channel difference between two images of one size, and where.
fn worst_difference(a: &image::RgbaImage, b: &image::RgbaImage) -> (i32, (u32, u32), u32) {
    let (mut worst, mut at, mut differing) = (0, (0, 0), 0);
    for (x, y, p) in a.enumerate_pixels() {
        let q = b.get_pixel(x, y);
        let d = (0..3)
            .map(|c| (i32::from(p[c]) - i32::from(q[c])).abs())
            .max()
            .unwrap_or(0);
        differing += u32::from(d > 0);
        if d > worst {
            (worst, at) = (d, (x, y));
        }
    }
    (worst, at, differing)
}

fn on_llvmpipe() -> bool {
    common::gpu().adapter.get_info().name.contains("llvmpipe")
}

/// (file stem, extra `render` arguments) of each image in tests/hdr_before/.
fn before_cases() -> Vec<(String, Vec<String>)> {
    let mut cases = Vec::new();
    // The scenes that existed before the HDR target, each with its before-image. The
    // environment examples (environment-spheres, environment-lobby) are left out: they came
    // later, and an environment draws what no before-image could show.
    for scene in [
        "cornell-box",
        "gallery",
        "gouraud-vs-phong",
        "shadows",
        "thesis",
        "three-lights",
    ] {
        cases.push((scene.to_owned(), scene_args(scene, &[])));
        cases.push((format!("{scene}-msaa"), scene_args(scene, &["--msaa"])));
    }
    for model in ShadingModel::ALL {
        let name = model.name();
        cases.push((
            format!("gallery-{name}"),
            scene_args("gallery", &["--model", name]),
        ));
    }
    for term in ["normals", "specular", "shadow"] {
        cases.push((
            format!("shadows-term-{term}"),
            scene_args("shadows", &["--term", term]),
        ));
    }
    cases
}

fn scene_args(scene: &str, extra: &[&str]) -> Vec<String> {
    let path = format!("{}/assets/scenes/{scene}.ron", env!("CARGO_MANIFEST_DIR"));
    let mut args: Vec<String> = ["render", "--scene", &path, "--size", "160x120"]
        .map(String::from)
        .to_vec();
    args.extend(extra.iter().map(|s| (*s).to_owned()));
    args
}

#[test]
fn every_shipped_scene_renders_as_before_within_one_level() {
    if !on_llvmpipe() {
        eprintln!(
            "skipped: tests/hdr_before/ was drawn on llvmpipe, this is {}",
            common::gpu().driver_line()
        );
        return;
    }
    let dir = common::fresh_output_dir("hdr_before_after");
    let mut failures = Vec::new();
    for (name, mut args) in before_cases() {
        let out = dir.join(format!("{name}.png"));
        args.extend(["--out".to_owned(), out.display().to_string()]);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let result = common::run_shadelab(&args);
        assert!(
            result.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&result.stderr)
        );
        let after = image::open(&out).expect("new PNG").to_rgba8();
        let before_path = format!("{}/tests/hdr_before/{name}.png", env!("CARGO_MANIFEST_DIR"));
        let before = image::open(&before_path).expect("before PNG").to_rgba8();
        let (worst, at, differing) = worst_difference(&before, &after);
        eprintln!("{name}: worst {worst}/255 at {at:?}, {differing} pixels differ");
        if worst > 1 {
            failures.push(format!("{name}: {worst}/255 at {at:?}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A sphere and a cube, lit by the default light and a dim second one, no emission, no
/// markers, black background.
fn scene(output: OutputMode) -> Scene {
    let mut scene = Scene::default();
    let mut sphere = scene.objects[0].clone();
    sphere.mesh = MeshKind::Sphere {
        segments: 48,
        rings: 24,
    };
    sphere.transform.translation = Vec3::new(-0.9, 0.2, 0.0);
    scene.objects.push(sphere);
    for object in &mut scene.objects {
        object.material.emission = Vec3::ZERO;
    }
    let mut second = scene.lights[0].clone();
    second.position = Vec3::new(-2.0, 1.5, 1.0);
    second.diffuse = Vec3::new(0.2, 0.3, 0.5);
    second.specular = Vec3::splat(0.4);
    second.ambient = Vec3::splat(0.05);
    scene.lights.push(second);
    scene.settings.show_light_markers = false;
    scene.settings.background = Vec3::ZERO;
    scene.settings.output = output;
    scene
}

/// `scene` with every light's colours times `k`: more radiance by data alone.
fn colours_times(scene: &Scene, k: f32) -> Scene {
    let mut scene = scene.clone();
    for light in &mut scene.lights {
        light.ambient *= k;
        light.diffuse *= k;
        light.specular *= k;
    }
    scene
}

fn draw(renderer: &mut Renderer, scene: &Scene, model: ShadingModel) -> image::RgbaImage {
    common::render(renderer, scene, model, SIZE, SIZE)
}

/// Every covered pixel of `gpu` (away from triangle edges) against `reference`'s value.
fn against_reference(
    gpu: &image::RgbaImage,
    reference_scene: &Scene,
    model: ShadingModel,
    tolerance: i32,
    what: &str,
) {
    let reference = ReferenceRenderer::new(reference_scene, SIZE, SIZE);
    let (mut compared, mut worst, mut at) = (0u32, 0i32, (0, 0));
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(px) = reference.pixel(model, x, y) else {
                continue;
            };
            if px.edge_distance_px < 1.0 {
                continue;
            }
            let want = (px.colour * 255.0).round();
            let got = gpu.get_pixel(x, y);
            let d = (0..3)
                .map(|c| (i32::from(got[c]) - want[c] as i32).abs())
                .max()
                .unwrap_or(0);
            if d > worst {
                (worst, at) = (d, (x, y));
            }
            compared += 1;
        }
    }
    assert!(compared > 1000, "{what}: {compared} pixels");
    if worst > tolerance {
        common::save(gpu, &format!("hdr_{what}.png"));
    }
    assert!(
        worst <= tolerance,
        "{what}: {worst}/255 at {at:?} over {compared} pixels"
    );
}

const MODELS: [ShadingModel; 3] = [
    ShadingModel::Phong,
    ShadingModel::Gouraud,
    ShadingModel::CookTorrance,
];

#[test]
fn one_stop_up_is_the_reference_at_twice_the_radiance() {
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Generic);
    for output in OutputMode::ALL {
        for model in MODELS {
            let mut up = scene(output);
            up.settings.tone.exposure_ev = 1.0;
            let gpu = draw(&mut renderer, &up, model);
            let twice = colours_times(&scene(output), 2.0);
            let what = format!("plus_one_ev_{}_{output:?}", model.name());
            against_reference(&gpu, &twice, model, TOLERANCE, &what);
            // And the exposure did something: the image at 0 EV is darker somewhere.
            let plain = draw(&mut renderer, &scene(output), model);
            assert!(worst_difference(&plain, &gpu).0 > 10, "{what}: no change");
        }
    }
}

/// Each operator through the tone pass (its own pipeline, made for it) is the CPU's curve:
/// at +1 EV and intensity 3, where the operators differ most, in both outputs.
#[test]
fn every_operator_draws_its_own_curve() {
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Generic);
    for output in OutputMode::ALL {
        let clip = draw(&mut renderer, &scene(output), ShadingModel::Phong);
        for operator in ToneOperator::ALL {
            let mut mapped = scene(output);
            for light in &mut mapped.lights {
                light.intensity = 3.0;
            }
            mapped.settings.tone.operator = operator;
            mapped.settings.tone.exposure_ev = 1.0;
            let gpu = draw(&mut renderer, &mapped, ShadingModel::Phong);
            let what = format!("operator_{operator:?}_{output:?}");
            against_reference(&gpu, &mapped, ShadingModel::Phong, TOLERANCE, &what);
            assert!(worst_difference(&clip, &gpu).0 > 10, "{what}: no change");
        }
    }
}

#[test]
fn intensity_four_is_four_times_the_radiance() {
    let base = scene(OutputMode::Linear);
    let mut four = base.clone();
    for light in &mut four.lights {
        light.intensity = 4.0;
    }
    // The linear radiance the CPU reference computes: exactly four times.
    for model in MODELS {
        let ctx_scene = {
            let mut s = base.clone();
            s.settings.output = OutputMode::Display;
            s.settings.tone.exposure_ev = -8.0;
            s
        };
        let mut ctx_four = four.clone();
        ctx_four.settings.output = OutputMode::Display;
        ctx_four.settings.tone.exposure_ev = -8.0;
        let a = ReferenceRenderer::new(&ctx_scene, SIZE, SIZE);
        let b = ReferenceRenderer::new(&ctx_four, SIZE, SIZE);
        let mut checked = 0;
        for y in 0..SIZE {
            for x in 0..SIZE {
                let (Some(p), Some(q)) = (a.pixel(model, x, y), b.pixel(model, x, y)) else {
                    continue;
                };
                // Display output and clip below 1: the pixel is radiance × 2^-8 itself.
                let ratio = q.colour - p.colour * 4.0;
                assert!(
                    ratio.abs().max_element() <= 1e-6 * q.colour.max_element().max(1e-3),
                    "{} at ({x}, {y}): {} vs 4 × {}",
                    model.name(),
                    q.colour,
                    p.colour
                );
                checked += 1;
            }
        }
        assert!(checked > SIZE * SIZE / 8, "{checked}");
    }
    // GPU: intensity 4 is the reference with colours × 4, and at −2 EV the intensity-1 image.
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Generic);
    for output in OutputMode::ALL {
        let dim = colours_times(&scene(output), 0.2);
        let mut dim_four = dim.clone();
        for light in &mut dim_four.lights {
            light.intensity = 4.0;
        }
        for model in MODELS {
            let what = format!("intensity_four_{}_{output:?}", model.name());
            let gpu_four = draw(&mut renderer, &dim_four, model);
            against_reference(
                &gpu_four,
                &colours_times(&dim, 4.0),
                model,
                TOLERANCE,
                &what,
            );
            let mut down = dim_four.clone();
            down.settings.tone.exposure_ev = -2.0;
            let gpu_down = draw(&mut renderer, &down, model);
            let gpu_one = draw(&mut renderer, &dim, model);
            let (worst, at, _) = worst_difference(&gpu_down, &gpu_one);
            assert!(worst == 0, "{what} at −2 EV: {worst}/255 at {at:?}");
            assert!(
                worst_difference(&gpu_four, &gpu_one).0 > 10,
                "{what}: no change"
            );
        }
    }
}

#[test]
fn the_normals_view_is_not_exposed() {
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Generic);
    let mut plain = scene(OutputMode::Linear);
    plain.settings.term = TermView::Normals;
    let mut up = plain.clone();
    up.settings.tone.exposure_ev = 3.0;
    let a = draw(&mut renderer, &plain, ShadingModel::Phong);
    let b = draw(&mut renderer, &up, ShadingModel::Phong);
    assert_eq!(worst_difference(&a, &b).0, 0);
    against_reference(
        &b,
        &up,
        ShadingModel::Phong,
        TOLERANCE,
        "normals_plus_three_ev",
    );
}

/// Where a float target cannot be drawn into, the 8-bit sRGB one draws the same scenes
/// within one more level (its quantisation is sRGB's: finer than a level in the darks, up to
/// 2.3 linear levels near white, which display output shows).
#[test]
fn the_eight_bit_fallback_draws_within_its_bound() {
    let gpu = common::gpu();
    let mut renderer = Renderer::with_scene_format(&gpu.device, &gpu.queue, SceneFormat::Srgb8);
    renderer.set_specialisation(Specialisation::Generic);
    assert_eq!(renderer.scene_format(), SceneFormat::Srgb8);
    for output in OutputMode::ALL {
        for model in MODELS {
            let scene = scene(output);
            let image = draw(&mut renderer, &scene, model);
            let what = format!("fallback_{}_{output:?}", model.name());
            against_reference(&image, &scene, model, TOLERANCE + 1, &what);
        }
    }
    // With MSAA too: its targets are made and drawn.
    let target = RenderTarget::new(&gpu.device, SIZE, SIZE, Msaa::X4).expect("target");
    renderer
        .render(&scene(OutputMode::Linear), ShadingModel::Phong, &target)
        .expect("render with MSAA");
}

#[test]
fn the_adapter_here_draws_into_a_float_target() {
    let gpu = common::gpu();
    // llvmpipe (Vulkan) and every WebGPU device can: render, blend, MSAA 4× and resolve.
    if gpu.adapter.get_info().backend != wgpu::Backend::Gl {
        assert_eq!(SceneFormat::for_adapter(&gpu.adapter), SceneFormat::Float);
        assert_eq!(common::renderer().scene_format(), SceneFormat::Float);
    }
}

/// The scene target is made in prepare the first time a size (and MSAA) needs it: one
/// texture (two with MSAA on GL, which resolves) and its bind group; later frames of that size
/// make nothing, and going back to a kept size makes nothing either.
#[test]
fn the_scene_target_is_made_once_per_size() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Generic);
    let scene = scene(OutputMode::Display);
    let small = RenderTarget::new(&gpu.device, 64, 48, Msaa::Off).expect("target");
    let large = RenderTarget::new(&gpu.device, 96, 64, Msaa::X4).expect("target");
    let model = ShadingModel::Phong;
    renderer.render(&scene, model, &small).expect("render");
    let first = renderer.resources_created();
    renderer.render(&scene, model, &small).expect("render");
    assert_eq!(renderer.resources_created(), first, "a steady frame");
    renderer.render(&scene, model, &large).expect("render");
    let grown = renderer.resources_created();
    assert!(grown.textures > first.textures, "{first:?} → {grown:?}");
    assert_eq!(
        grown.bind_groups,
        first.bind_groups + 1,
        "its tone-pass group"
    );
    for target in [&small, &large, &small, &large] {
        renderer.render(&scene, model, target).expect("render");
    }
    assert_eq!(renderer.resources_created(), grown, "both sizes are kept");
}
