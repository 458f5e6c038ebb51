//! The furnace (issue 24): under a uniform environment of radiance 1, a white Lambertian
//! sphere reflects exactly 1 (clip operator, 0 EV, the radiance written as is: `display`
//! output, so a pixel is 255 × radiance), on the GPU (the split sum's irradiance cube) and on
//! the CPU (the Monte Carlo reference), within 1/255. Every model does too with Ks = 0 but the
//! two with Fresnel (Cook–Torrance, Blinn-Phong + Fresnel: Schlick's F is not 0 at grazing
//! even for F0 = 0); at intensity ½ it is ½, which a value clipped at 1 could not show.
//!
//! And the counter: a steady frame with an environment on makes no GPU object; switching the
//! environment makes its maps (and the groups over them) once.

mod common;

use std::path::Path;

use glam::Vec3;
use shadelab::render::{Msaa, RenderTarget, Renderer};
use shadelab::scene::environment::EnvironmentBackground;
use shadelab::scene::environment::{IrradianceMethod, ShippedEnvironment};
use shadelab::scene::{EnvironmentSource, MeshKind, Scene};
use shadelab::shading::ShadingModel;
use shadelab::shading::ibl::{
    AlwaysVisible, EnvironmentDistribution, EnvironmentReference, MonteCarloOptions,
};
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::{ShadingContext, SurfaceVertex};

const SIZE: u32 = 128;

/// A white sphere (Kd = 1, no ambient, specular or emission), no lights, under `path`'s
/// environment at `intensity`.
fn furnace_scene(path: &Path, intensity: f32) -> Scene {
    let mut scene = Scene::default();
    scene.objects.truncate(1);
    let sphere = &mut scene.objects[0];
    sphere.mesh = MeshKind::Sphere {
        segments: 24,
        rings: 12,
    };
    sphere.transform = Default::default();
    scene.camera.position = Vec3::new(0.0, 0.0, 1.8);
    scene.camera.look_at(Vec3::ZERO);
    common::environment::lit_by_environment(scene, path, intensity)
}

/// The worst |pixel − want| over the sphere's pixels away from triangle edges, in 1/255.
fn worst_on_sphere(image: &image::RgbaImage, scene: &Scene, model: ShadingModel, want: f32) -> f32 {
    let mut reference = ReferenceRenderer::new(scene, SIZE, SIZE);
    // Only its geometry is used: one environment sample per site keeps it quick.
    reference.set_untraced_samples(1);
    let (mut worst, mut compared) = (0.0f32, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(px) = reference.pixel(model, x, y) else {
                continue;
            };
            if px.edge_distance_px < 1.0 {
                continue;
            }
            let got = image.get_pixel(x, y);
            for c in 0..3 {
                worst = worst.max((f32::from(got[c]) - want * 255.0).abs());
            }
            compared += 1;
        }
    }
    assert!(compared > 2000, "{compared} pixels compared");
    worst
}

#[test]
fn a_white_lambertian_in_a_uniform_environment_reflects_exactly_its_radiance() {
    let dir = common::fresh_output_dir("environment_furnace");
    let path = common::environment::uniform_hdr(&dir);
    let mut renderer = common::renderer();
    let mut failures = Vec::new();
    for (intensity, models) in [
        (1.0, vec![ShadingModel::Lambert]),
        (
            0.5,
            ShadingModel::ALL
                .into_iter()
                .filter(|m| {
                    ![ShadingModel::CookTorrance, ShadingModel::BlinnPhongFresnel].contains(m)
                })
                .collect(),
        ),
    ] {
        let scene = furnace_scene(&path, intensity);
        for model in models {
            let image = common::render(&mut renderer, &scene, model, SIZE, SIZE);
            let worst = worst_on_sphere(&image, &scene, model, intensity);
            eprintln!(
                "{} at intensity {intensity}: worst {worst:.2}/255",
                model.name()
            );
            if worst > 1.0 {
                common::save(&image, &format!("furnace_{}_{intensity}.png", model.name()));
                failures.push(format!("{} at {intensity}: {worst:.2}/255", model.name()));
            }
        }
    }
    // SH9's irradiance is exact for a constant environment (band 0 alone): E = π too.
    let mut scene = furnace_scene(&path, 0.5);
    scene.settings.environment.irradiance = IrradianceMethod::Sh9;
    let image = common::render(&mut renderer, &scene, ShadingModel::Lambert, SIZE, SIZE);
    let worst = worst_on_sphere(&image, &scene, ShadingModel::Lambert, 0.5);
    eprintln!("lambert, SH9 irradiance, at intensity 0.5: worst {worst:.2}/255");
    if worst > 1.0 {
        failures.push(format!("lambert with SH9 at 0.5: {worst:.2}/255"));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_monte_carlo_reference_reflects_exactly_its_radiance_too() {
    let image = shadelab::scene::EnvironmentImage::new(64, 32, vec![Vec3::ONE; 64 * 32])
        .expect("a uniform image");
    let environment = EnvironmentDistribution::new(&image, 0.0, 1.0).expect("a distribution");
    let reference = EnvironmentReference {
        environment: &environment,
        visibility: &AlwaysVisible,
        options: MonteCarloOptions::default(),
    };
    let scene = furnace_scene(Path::new("unused.hdr"), 1.0);
    let cpu = ReferenceRenderer::new(&scene, SIZE, SIZE);
    let spec = ShadingModel::Lambert.spec();
    let ctx = ShadingContext {
        camera_position: scene.camera.position,
        ..ShadingContext::default()
    };
    let material = &scene.objects[0].material;
    let (mut worst, mut compared) = (0.0f32, 0);
    // Every fourth pixel each way: a few hundred points over the whole visible sphere.
    for y in (0..SIZE).step_by(4) {
        for x in (0..SIZE).step_by(4) {
            let Some(px) = cpu.pixel(ShadingModel::Lambert, x, y) else {
                continue;
            };
            let normal = px.triangle[0].normal * px.bary.x
                + px.triangle[1].normal * px.bary.y
                + px.triangle[2].normal * px.bary.z;
            let site = SurfaceVertex {
                position: px.point,
                normal: normal.normalize(),
            };
            let estimate = reference
                .term(spec, site, material, &ctx)
                .expect("a Monte Carlo estimate");
            let total = estimate.total();
            worst = worst.max((total - Vec3::ONE).abs().max_element() * 255.0);
            compared += 1;
        }
    }
    eprintln!("Monte Carlo furnace: worst {worst:.3}/255 over {compared} points");
    assert!(compared > 200, "{compared} points");
    assert!(worst <= 1.0, "{worst}/255");
}

/// Draws one frame of `scene` and waits for it.
fn frame(renderer: &mut Renderer, scene: &Scene, target: &RenderTarget) {
    renderer
        .render(scene, ShadingModel::CookTorrance, target)
        .expect("a frame");
    let _ = renderer.device().poll(wgpu::PollType::wait_indefinitely());
}

#[test]
fn steady_frames_with_an_environment_make_nothing_and_a_switch_makes_its_maps_once() {
    let gpu = common::gpu();
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue);
    let target = RenderTarget::new(&gpu.device, 64, 64, Msaa::Off).expect("a target");
    let mut scene = Scene::default();
    scene.settings.environment.source = EnvironmentSource::Shipped(ShippedEnvironment::Lobby);
    scene.settings.environment.background = EnvironmentBackground::Environment;
    frame(&mut renderer, &scene, &target);
    renderer.wait_for_specialised(std::time::Duration::from_secs(60));
    frame(&mut renderer, &scene, &target);
    let steady = renderer.resources_created();
    for turn in [10.0, 20.0, 30.0] {
        // Rotation and intensity are uniforms: nothing is made for them either.
        scene.settings.environment.rotation_deg = turn;
        scene.settings.environment.intensity = turn / 10.0;
        frame(&mut renderer, &scene, &target);
    }
    assert_eq!(
        renderer.resources_created(),
        steady,
        "steady frames made GPU objects"
    );
    assert!(
        renderer.environment_maps().is_some(),
        "lobby's maps are prepared"
    );

    scene.settings.environment.source = EnvironmentSource::Sky;
    frame(&mut renderer, &scene, &target);
    let switched = renderer.resources_created();
    assert!(
        switched.total() > steady.total(),
        "the switch made the groups over new maps"
    );
    // Same size as lobby's (512×256): the textures are reused, only groups are new.
    assert_eq!(
        switched.textures, steady.textures,
        "no new textures for the same size"
    );
    frame(&mut renderer, &scene, &target);
    frame(&mut renderer, &scene, &target);
    assert_eq!(
        renderer.resources_created(),
        switched,
        "frames after the switch made GPU objects"
    );
}

/// A scene whose environment file is gone (moved, or named by a scene from elsewhere): prepare
/// says which file and that the scene is drawn without it, the error leaves the frame drawable
/// (the window records it anyway), and the frame then draws the scene lit by its lights alone.
#[test]
fn a_missing_environment_file_is_an_error_that_leaves_the_scene_drawable() {
    let gpu = common::gpu();
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue);
    let target = RenderTarget::new(&gpu.device, 64, 64, Msaa::Off).expect("a target");
    let without = common::render(
        &mut renderer,
        &Scene::default(),
        ShadingModel::Phong,
        64,
        64,
    );
    let mut scene = Scene::default();
    scene.settings.environment.source =
        EnvironmentSource::File(Path::new("/nonexistent/gone-hall.exr").to_owned());
    let error = renderer
        .render(&scene, ShadingModel::Phong, &target)
        .expect_err("the file is missing");
    let message = error.to_string();
    assert!(message.contains("gone-hall.exr"), "{message}");
    assert!(message.contains("drawn without it"), "{message}");
    assert!(error.leaves_frame_drawable(), "{message}");
    // Recorded anyway, as the window does: the image is the scene without an environment.
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: None });
    renderer.encode_mode(&mut encoder, ShadingModel::Phong, &target);
    gpu.queue.submit([encoder.finish()]);
    let drawn = target
        .read_rgba(&gpu.device, &gpu.queue)
        .expect("read the frame back");
    // Within one level: this frame may draw with the generic pipeline (the one specialised for
    // "an environment may be on" is still being built), the other with its specialised one.
    let worst = drawn
        .pixels()
        .zip(without.pixels())
        .flat_map(|(p, q)| (0..3).map(move |c| (i32::from(p[c]) - i32::from(q[c])).abs()))
        .max()
        .unwrap_or(0);
    assert!(
        worst <= 1,
        "the frame is {worst}/255 off the scene without an environment"
    );
    assert!(
        drawn.pixels().any(|p| p[0] > 20),
        "the frame is dark: nothing was drawn"
    );
}
