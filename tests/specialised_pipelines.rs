//! Pipelines specialised for a scene's draw constants (src/render/specialised.rs): built once
//! per combination off the frame's thread, drawn by the generic pipeline until then, reused
//! after, bounded in number. (That they draw the reference's colours is tests/gpu_reference.rs.)

mod common;

use std::time::Duration;

use glam::Vec3;
use shadelab::render::{
    DrawMode, FramePlan, RenderTarget, Renderer, Specialisation, SpecialisedStats,
};
use shadelab::scene::{
    AoTechnique, Light, LightKind, MAX_LIGHTS, OutputMode, Scene, ShadowTechnique, TermView,
    load_scene_file,
};
use shadelab::shading::ShadingModel;

const WAIT: Duration = Duration::from_secs(120);

fn light(kind: LightKind, x: f32) -> Light {
    Light {
        kind,
        position: Vec3::new(x, 1.0, 2.0),
        direction: Vec3::new(-x, -1.0, -2.0),
        ..Light::default()
    }
}

fn frame(renderer: &mut Renderer, scene: &Scene, mode: DrawMode, target: &RenderTarget) {
    renderer
        .prepare(scene, &FramePlan::of(target, &[mode]))
        .expect("prepare");
    let mut encoder = common::gpu()
        .device
        .create_command_encoder(&Default::default());
    renderer.encode_mode(&mut encoder, mode, target);
    renderer.submit(encoder);
}

/// Light sets a person makes one after another, and one that repeats an earlier set with an
/// extra light switched off (which must cost nothing: it is the same set).
fn light_sets() -> Vec<Vec<Light>> {
    let mut off = light(LightKind::Spot, 0.5);
    off.enabled = false;
    vec![
        vec![light(LightKind::Point, 1.0)],
        vec![light(LightKind::Point, 1.0), light(LightKind::Spot, -1.0)],
        vec![
            light(LightKind::Directional, 1.0),
            light(LightKind::Point, 0.0),
            light(LightKind::Spot, -1.0),
        ],
        vec![light(LightKind::Point, 1.0), off],
    ]
}

#[test]
fn each_combination_is_built_once_and_then_reused() {
    let mut renderer = common::renderer();
    assert_eq!(renderer.specialisation(), Specialisation::Constants);
    let target = common::measuring::target(64, 48);
    let mut scene = Scene::default();
    scene.settings.show_light_markers = true;
    let models = ShadingModel::ALL;

    // First time round every frame asks for its pipelines and draws with the generic ones:
    // nothing here waits.
    for lights in light_sets() {
        scene.lights = lights;
        for model in models {
            frame(&mut renderer, &scene, DrawMode::Lit(model), &target);
        }
    }
    assert!(renderer.wait_for_specialised(WAIT), "builds did not finish");
    let SpecialisedStats {
        built,
        failed,
        ready,
        ..
    } = renderer.specialised_stats();
    // Three distinct light sets (the fourth repeats the first) × every model, and one unlit
    // pipeline for the light markers, which depends on the output mode alone.
    let expected = 3 * models.len() as u64 + 1;
    assert_eq!((built, failed), (expected, 0));
    assert_eq!(ready as u64, expected);

    // Second time round: every pipeline is there; steady frames create no GPU object.
    let created = renderer.resources_created();
    for lights in light_sets() {
        scene.lights = lights;
        for model in models {
            frame(&mut renderer, &scene, DrawMode::Lit(model), &target);
            assert_eq!(
                renderer.resources_created(),
                created,
                "{model:?} built again"
            );
        }
    }
    assert_eq!(renderer.specialised_stats().built, expected);
}

#[test]
fn the_cache_is_bounded_and_keeps_what_is_drawn() {
    let mut renderer = common::renderer();
    let target = common::measuring::target(32, 32);
    let mut scene = Scene::default();
    scene.settings.show_light_markers = false;
    let model = ShadingModel::BlinnPhong;
    // Every light count with every term view and output: 80 combinations.
    let mut combinations = 0;
    for count in 1..=MAX_LIGHTS {
        for term in TermView::ALL {
            for output in OutputMode::ALL {
                scene.lights = (0..count)
                    .map(|i| light(LightKind::Point, i as f32))
                    .collect();
                scene.settings.term = term;
                scene.settings.output = output;
                frame(&mut renderer, &scene, DrawMode::Lit(model), &target);
                combinations += 1;
            }
        }
        assert!(renderer.wait_for_specialised(WAIT), "builds did not finish");
    }
    let stats = renderer.specialised_stats();
    assert_eq!(stats.built, combinations);
    assert!(combinations as usize > shadelab::render::SPECIALISED_CAPACITY);
    assert_eq!(stats.ready, shadelab::render::SPECIALISED_CAPACITY);
    assert_eq!(
        stats.evicted as usize,
        combinations as usize - shadelab::render::SPECIALISED_CAPACITY
    );

    // The combination drawn last is still there: drawing it again builds nothing.
    let created = renderer.resources_created();
    frame(&mut renderer, &scene, DrawMode::Lit(model), &target);
    assert_eq!(renderer.resources_created(), created);
}

#[test]
fn generic_pipelines_alone_build_nothing() {
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Generic);
    let target = common::measuring::target(32, 32);
    let mut scene = Scene::default();
    // The first frame uploads the scene's meshes: a scene edit, not a pipeline.
    frame(&mut renderer, &scene, DrawMode::UnlitBaseline, &target);
    let created = renderer.resources_created();
    for lights in light_sets() {
        scene.lights = lights;
        for model in ShadingModel::ALL {
            frame(&mut renderer, &scene, DrawMode::Lit(model), &target);
        }
    }
    assert!(renderer.wait_for_specialised(WAIT));
    assert_eq!(renderer.specialised_stats(), SpecialisedStats::default());
    assert_eq!(renderer.resources_created(), created);
}

#[test]
fn a_live_shader_edit_rebuilds_the_specialised_pipelines_from_the_new_source() {
    // The source is the embedded one written to a directory, with Phong's lobe doubled.
    let dir = common::fresh_output_dir("specialised-reload");
    for file in shadelab::render::shaders::embedded_files() {
        let path = dir.join(file);
        std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
        let mut text = shadelab::render::shaders::embedded(file)
            .unwrap_or_default()
            .to_owned();
        if file == "lobes/phong.wgsl" {
            text = text.replace(
                "* scale * object.specular.rgb;",
                "* scale * object.specular.rgb * 2.0;",
            );
        }
        std::fs::write(&path, text).expect("write");
    }
    let set = shadelab::render::ShaderSet::Dir(dir);

    let mut renderer = common::renderer();
    // A sphere's highlight alone, on black.
    let mut scene = common::measuring::scene_of(vec![common::measuring::object(
        shadelab::scene::MeshKind::Sphere {
            segments: 32,
            rings: 32,
        },
        Vec3::ZERO,
        Vec3::ZERO,
        2.0,
    )]);
    scene.lights = vec![light(LightKind::Point, 1.0)];
    scene.settings.term = TermView::Specular;
    scene.settings.show_light_markers = false;
    scene.settings.background = Vec3::ZERO;
    let before = common::render(&mut renderer, &scene, ShadingModel::Phong, 64, 64);
    assert_eq!(renderer.specialised_stats().ready, 1);
    let report = renderer.reload_shader_files(&set, &["lobes/phong.wgsl".to_owned()]);
    assert!(report.errors.is_empty(), "{:?}", report.errors);
    assert_eq!(
        renderer.specialised_stats().ready,
        0,
        "old pipelines dropped"
    );
    let after = common::render(&mut renderer, &scene, ShadingModel::Phong, 64, 64);
    assert_eq!(
        renderer.specialised_stats().ready,
        1,
        "rebuilt from the edit"
    );
    // Where the highlight is dim (no channel clamped), the edit doubles it.
    let dim: Vec<(u8, u8)> = before
        .pixels()
        .zip(after.pixels())
        .map(|(b, a)| (b[0], a[0]))
        .filter(|&(b, _)| (20..100).contains(&b))
        .collect();
    assert!(dim.len() > 20, "too few highlight pixels: {}", dim.len());
    for (b, a) in dim {
        let want = 2 * i32::from(b);
        assert!(
            (i32::from(a) - want).abs() <= 2,
            "the specialised pipeline draws the edited lobe: {b} → {a}, want {want}"
        );
    }
}

/// `scene` with shadow maps and SSAO each on or off.
fn with_effects(scene: &Scene, shadows: bool, ao: bool) -> Scene {
    let mut scene = scene.clone();
    scene.settings.shadows.technique = if shadows {
        ShadowTechnique::Map
    } else {
        ShadowTechnique::Off
    };
    scene.settings.ambient_occlusion.technique = if ao {
        AoTechnique::Ssao
    } else {
        AoTechnique::Off
    };
    scene
}

/// Pixels whose channels differ by more than `tolerance`, and the largest difference.
fn differing(a: &image::RgbaImage, b: &image::RgbaImage, tolerance: u8) -> (usize, u8) {
    let mut count = 0;
    let mut largest = 0;
    for (p, q) in a.pixels().zip(b.pixels()) {
        let d = (0..3).map(|c| p[c].abs_diff(q[c])).max().unwrap_or(0);
        largest = largest.max(d);
        count += usize::from(d > tolerance);
    }
    (count, largest)
}

/// Whether shadow maps and SSAO may be on is written into a specialised pipeline, so that with
/// them off it reads neither (docs/performance.md, issue 25). Switching either on or off must
/// draw with a pipeline built for the new setting: each picture equals the generic pipeline's,
/// which reads the effects' own uniforms, and the effects visibly change the picture.
#[test]
fn switching_shadows_and_ao_draws_what_the_generic_pipelines_draw() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/shadows.ron");
    let scene = load_scene_file(&path).expect("assets/scenes/shadows.ron");
    let mut specialised = common::renderer();
    assert_eq!(specialised.specialisation(), Specialisation::Constants);
    let mut generic = common::renderer();
    generic.set_specialisation(Specialisation::Generic);
    let (w, h) = (160, 100);
    // Off to each on and back: a pipeline built for one setting must not draw another.
    let settings = [
        (false, false),
        (true, false),
        (true, true),
        (false, true),
        (false, false),
    ];
    for model in [
        ShadingModel::Phong,
        ShadingModel::Gouraud,
        ShadingModel::Flat,
    ] {
        let mut pictures = Vec::new();
        for (shadows, ao) in settings {
            let scene = with_effects(&scene, shadows, ao);
            let got = common::render(&mut specialised, &scene, model, w, h);
            let want = common::render(&mut generic, &scene, model, w, h);
            let (count, largest) = differing(&got, &want, 2);
            if count > 0 {
                common::save(
                    &got,
                    &format!("effects-{model:?}-{shadows}-{ao}-specialised.png"),
                );
                common::save(
                    &want,
                    &format!("effects-{model:?}-{shadows}-{ao}-generic.png"),
                );
            }
            assert_eq!(
                count, 0,
                "{model:?}, shadows {shadows}, AO {ao}: {count} pixels differ from the generic \
                 pipeline's, by up to {largest}/255"
            );
            pictures.push(want);
        }
        let min_changed = (w * h / 100) as usize;
        for (i, what) in [(1, "shadow maps"), (3, "SSAO")] {
            let (changed, _) = differing(&pictures[0], &pictures[i], 2);
            assert!(
                changed > min_changed,
                "{model:?}: {what} change only {changed} pixels: the comparison shows nothing"
            );
        }
    }
}
