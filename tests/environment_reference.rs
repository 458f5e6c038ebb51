//! The CPU reference lights every model by the scene's environment (issue 24, section 5): the
//! Monte Carlo estimator at each model's own sites, seen from everywhere by `pixel` (as the
//! GPU's image-based lighting) and traced against the scene on the traced paths.
//!
//! - the furnace through `ReferenceRenderer::pixel`: a white Lambertian under a uniform
//!   environment of radiance 1 is 255 at every covered pixel (within 1/255), ½ at ½;
//! - analytic visibility: under a sphere of radius r whose centre is d above a plane point P,
//!   the cap hides sin²θ of the cosine-weighted sky (sin θ = r/d), so the traced irradiance
//!   fraction at P is cos²θ; untraced it is 1;
//! - a missing environment file is an error naming it.

mod common;

use std::path::{Path, PathBuf};

use glam::Vec3;
use shadelab::scene::{MeshKind, Object, Scene, Transform};
use shadelab::shading::ShadingModel;
use shadelab::shading::ibl::Visibility;
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::trace::TraceOptions;

fn sphere_scene(path: &Path, intensity: f32) -> Scene {
    let mut scene = Scene::default();
    scene.objects.truncate(1);
    scene.objects[0].mesh = MeshKind::Sphere {
        segments: 24,
        rings: 12,
    };
    scene.objects[0].transform = Transform::default();
    scene.camera.position = Vec3::new(0.0, 0.0, 1.8);
    scene.camera.look_at(Vec3::ZERO);
    common::environment::lit_by_environment(scene, path, intensity)
}

#[test]
fn the_furnace_through_the_reference_pixel_is_white_and_half_at_half() {
    let dir = common::fresh_output_dir("environment_reference_furnace");
    let path = common::environment::uniform_hdr(&dir);
    const SIZE: u32 = 48;
    for intensity in [1.0f32, 0.5] {
        let scene = sphere_scene(&path, intensity);
        let reference = ReferenceRenderer::try_new(&scene, SIZE, SIZE).expect("the file reads");
        for model in [
            ShadingModel::Lambert,
            ShadingModel::Gouraud,
            ShadingModel::Flat,
        ] {
            let (mut worst, mut covered) = (0.0f32, 0);
            for y in 0..SIZE {
                for x in 0..SIZE {
                    let Some(px) = reference.pixel(model, x, y) else {
                        continue;
                    };
                    let got = (px.colour * 255.0).round();
                    worst = worst.max((got - Vec3::splat(255.0 * intensity)).abs().max_element());
                    covered += 1;
                }
            }
            eprintln!(
                "{} at {intensity}: worst {worst}/255 over {covered} pixels",
                model.name()
            );
            assert!(covered > 600, "{covered} pixels of the sphere");
            assert!(
                worst <= 1.0,
                "{} at {intensity}: off by {worst}/255",
                model.name()
            );
        }
    }
}

/// A 4×4 plane at y = 0 under a sphere of radius r = 0.5 centred at (0, d, 0), d = 1, lit by
/// the uniform environment; the camera looks at P = (0, 0, 0) from the side, past the sphere.
fn cap_scene(path: &Path) -> Scene {
    let mut scene = Scene::default();
    scene.objects.truncate(1);
    let template = scene.objects[0].clone();
    scene.objects = vec![
        Object {
            name: "plane".into(),
            mesh: MeshKind::Plane { subdivisions: 1 },
            transform: Transform {
                scale: Vec3::splat(2.0),
                ..Transform::default()
            },
            ..template.clone()
        },
        Object {
            name: "sphere".into(),
            // Fine: the polygon's silhouette is within 0.2 % of the sphere's.
            mesh: MeshKind::Sphere {
                segments: 128,
                rings: 64,
            },
            transform: Transform {
                translation: Vec3::new(0.0, 1.0, 0.0),
                ..Transform::default()
            },
            ..template
        },
    ];
    scene.camera.position = Vec3::new(3.0, 1.0, 0.0);
    scene.camera.look_at(Vec3::ZERO);
    common::environment::lit_by_environment(scene, path, 1.0)
}

#[test]
fn a_sphere_above_a_plane_hides_its_cap_from_the_traced_reference_only() {
    let dir = common::fresh_output_dir("environment_reference_cap");
    let path = common::environment::uniform_hdr(&dir);
    let scene = cap_scene(&path);
    const SIZE: u32 = 96;
    let reference = ReferenceRenderer::try_new(&scene, SIZE, SIZE).expect("the file reads");
    // sin θ = r/d = ½: the cap's cosine-weighted share sin²θ = ¼, the sky's cos²θ = ¾.
    let want = 0.75f32;
    let options = TraceOptions {
        shadows: false,
        ambient_occlusion: false,
        environment_samples: 16_384,
        ..TraceOptions::default()
    };
    let tracer = reference.tracer(options);
    // The tracer's own visibility at P: straight up is blocked, sideways is not.
    let up = Vec3::Y;
    assert!(!tracer.visible(Vec3::new(0.0, 1e-3, 0.0), up));
    assert!(tracer.visible(
        Vec3::new(0.0, 1e-3, 0.0),
        Vec3::new(1.0, 0.2, 0.0).normalize()
    ));
    // The pixel that sees P, through the traced path and the untraced one.
    let at = reference.to_pixel(Vec3::ZERO).expect("P is in view");
    let (x, y) = (at.x as u32, at.y as u32);
    let traced = reference
        .pixel_with(ShadingModel::Lambert, x, y, Some(&tracer))
        .expect("the plane is under P's pixel");
    assert_eq!(traced.object, 0, "the plane is hit, not the sphere");
    assert!(traced.point.length() < 0.05, "{} is near P", traced.point);
    // The hit point is up to a pixel from P: d and θ move by under 1 %, the fraction by less
    // than 0.01 (at (0.05, 0, 0): d² = 1.0025, cos²θ = 1 − 0.25/1.0025 = 0.7506).
    let sigma = traced.environment_sigma.max_element();
    let got = traced.colour.x;
    eprintln!("traced at P: {got} (σ {sigma}), want {want}");
    assert!(sigma > 0.0 && sigma < 0.01, "σ {sigma}");
    assert!(
        (got - want).abs() < 4.0 * sigma + 1.5 / 255.0 + 0.002,
        "traced irradiance fraction {got}, want cos²θ = {want} (σ {sigma})"
    );
    let untraced = reference
        .pixel(ShadingModel::Lambert, x, y)
        .expect("the plane");
    assert!(
        (untraced.colour.x - 1.0).abs() <= 1.0 / 255.0,
        "untraced: {}",
        untraced.colour.x
    );
}

#[test]
fn a_missing_environment_file_is_an_error_naming_it() {
    let path = Path::new("/nonexistent/dir/hall.exr");
    let scene = sphere_scene(path, 1.0);
    let error = match ReferenceRenderer::try_new(&scene, 16, 16) {
        Ok(_) => panic!("a missing file must be an error"),
        Err(e) => e.to_string(),
    };
    assert!(error.contains("/nonexistent/dir/hall.exr"), "{error}");
    // `new` keeps going, unlit by the environment, and says why.
    let reference = ReferenceRenderer::new(&scene, 16, 16);
    let kept = reference.environment_error().expect("the error is kept");
    assert!(kept.to_string().contains("hall.exr"), "{kept}");
}

#[test]
fn the_environment_is_the_background_where_a_ray_misses() {
    let dir = common::fresh_output_dir("environment_reference_background");
    let path = common::environment::uniform_hdr(&dir);
    let mut scene = sphere_scene(&path, 0.5);
    let reference = ReferenceRenderer::new(&scene, 16, 16);
    assert_eq!(reference.background(0, 0).0, [0, 0, 0, 255], "the colour");
    scene.settings.environment.background =
        shadelab::scene::environment::EnvironmentBackground::Environment;
    let reference = ReferenceRenderer::new(&scene, 16, 16);
    // Radiance ½, written as is: 128 (127.5 rounded).
    assert_eq!(reference.background(0, 0).0, [128, 128, 128, 255]);
}

/// Not a check: the window's traced view (its `TraceOptions`) of the two environment
/// examples at 640×400, timed, with its noise. `SAMPLES=n` overrides the window's count.
/// `cargo test --release --test environment_reference window_trace_times -- --ignored --nocapture`
#[test]
#[ignore]
fn window_trace_times() {
    use shadelab::app::traced_reference::{WINDOW_AO_SAMPLES, WINDOW_ENVIRONMENT_SAMPLES};
    use shadelab::scene::{AoTechnique, ShadowTechnique};
    let samples = std::env::var("SAMPLES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(WINDOW_ENVIRONMENT_SAMPLES);
    for name in ["environment-spheres", "environment-lobby"] {
        let path =
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("assets/scenes/{name}.ron"));
        let scene = shadelab::scene::load_scene_file(&path).expect("the example loads");
        let settings = &scene.settings;
        let options = TraceOptions {
            shadows: settings.shadows.technique != ShadowTechnique::Off,
            ambient_occlusion: settings.ambient_occlusion.technique != AoTechnique::Off,
            ao_samples: WINDOW_AO_SAMPLES,
            environment_samples: samples,
        };
        let start = std::time::Instant::now();
        let reference = ReferenceRenderer::new(&scene, 640, 400);
        let never = std::sync::atomic::AtomicBool::new(false);
        let (_, noise) = reference
            .render_traced_until(settings.model, options, &|_| {}, &never)
            .expect("not cancelled");
        eprintln!(
            "{name} ({}), {samples} samples: {:.1} s, median σ {:.1}/255",
            settings.model.name(),
            start.elapsed().as_secs_f64(),
            noise.unwrap_or(0.0) * 255.0
        );
    }
}
