//! The GPU memory budget (issue 22): a scene whose values are each legal but which as a whole
//! needs more GPU memory than the budget is refused with a sentence naming the setting that
//! costs most — by `render` and `bench` with exit 2 and no panic, and in the window by undoing
//! the edit, so the UI keeps drawing and the autosave never holds the undrawable scene.

mod common;

use std::path::{Path, PathBuf};
use std::process::Output;

use common::explorer::explorer_with;
use common::{fresh_output_dir, run_shadelab as shadelab};
use glam::Vec3;
use shadelab::app::AppOptions;
use shadelab::scene::{Light, LightKind, Scene, ShadowTechnique, load_scene_file, save_scene_file};

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Six point lights casting 4096² shadow maps: 36 layers of 64 MiB, each with 32 MiB of PCF
/// bounds (2048² 2×2 tiles × 8 bytes): 36 × 96 MiB = 3.375 GiB.
fn six_casting_point_lights() -> Scene {
    let mut scene = Scene {
        lights: (0..6)
            .map(|i| Light {
                kind: LightKind::Point,
                position: Vec3::new(i as f32 - 2.5, 3.0, 2.0),
                casts_shadows: true,
                ..Light::default()
            })
            .collect(),
        ..Scene::default()
    };
    scene.settings.shadows.technique = ShadowTechnique::Map;
    scene.settings.shadows.resolution = 4096;
    scene
}

fn scene_file(dir: &Path) -> PathBuf {
    let path = dir.join("six-lights.ron");
    save_scene_file(&path, &six_casting_point_lights()).expect("write the scene");
    path
}

/// Exit 2, one sentence naming the shadow maps and the setting to lower, no panic.
fn assert_refused_for_shadows(output: &Output) {
    let err = stderr(output);
    assert_eq!(output.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        err.contains("6 casting point lights × 6 faces × (4096² texels × 4 bytes"),
        "{err}"
    );
    assert!(err.contains("2048² tiles × 8 bytes"), "{err}");
    assert!(err.contains("3.38 GiB"), "{err}");
    assert!(err.contains("settings.shadows.resolution"), "{err}");
    assert!(err.contains("--gpu-memory"), "{err}");
}

#[test]
fn render_refuses_six_casting_point_lights_at_4096() {
    let dir = fresh_output_dir("gpu_memory/render");
    let scene = scene_file(&dir);
    let out = dir.join("never.png");
    let output = shadelab(&[
        "render",
        "--scene",
        scene.to_str().expect("utf-8"),
        "--size",
        "64x64",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_refused_for_shadows(&output);
    assert!(!out.exists(), "a refused render wrote {}", out.display());

    // A larger budget, chosen, lets the same scene render.
    let output = shadelab(&[
        "render",
        "--scene",
        scene.to_str().expect("utf-8"),
        "--size",
        "64x64",
        "--gpu-memory",
        "3GiB",
        "--shadows",
        "off",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
}

#[test]
fn bench_refuses_the_scene_before_measuring_anything() {
    let dir = fresh_output_dir("gpu_memory/bench");
    let scene = scene_file(&dir);
    let output = shadelab(&[
        "bench",
        "--scene",
        scene.to_str().expect("utf-8"),
        "--size",
        "64x64",
        "--frames",
        "1",
    ]);
    assert_refused_for_shadows(&output);
}

#[test]
fn an_oversized_msaa_render_names_msaa() {
    let dir = fresh_output_dir("gpu_memory/msaa");
    let out = dir.join("never.png");
    let output = shadelab(&[
        "render",
        "--msaa",
        "--size",
        "11585x11585",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    let err = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains("11585×11585 with 4× MSAA"), "{err}");
    assert!(err.contains("leave MSAA off"), "{err}");
    assert!(!out.exists());
}

#[test]
fn a_bad_gpu_memory_value_is_a_usage_error() {
    let output = shadelab(&["render", "--gpu-memory", "lots", "--out", "x.png"]);
    let err = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{err}");
    assert!(err.contains("'lots' is not a size"), "{err}");
}

/// In the window: an edit that takes the scene over the budget is undone with the sentence,
/// the UI keeps drawing, and the autosave holds the scene before that edit.
#[test]
fn the_window_undoes_an_edit_over_the_budget_and_never_autosaves_it() {
    let data_dir = fresh_output_dir("gpu_memory/window");
    let mut harness = explorer_with(AppOptions {
        reset: true,
        data_dir: Some(data_dir.clone()),
        // 64 MiB: the view's targets fit, one point light's 4096² cube map (6 × 96 MiB with its bounds) does not.
        gpu_memory: Some(64 << 20),
        ..AppOptions::default()
    });
    // A legal edit first, so the autosave has something to hold.
    harness.state_mut().state.scene.objects[0]
        .material
        .shininess = 77.0;
    harness.run_steps(5);
    {
        let scene = &mut harness.state_mut().state.scene;
        scene.settings.shadows.technique = ShadowTechnique::Map;
        scene.settings.shadows.resolution = 4096;
        scene.lights[0].casts_shadows = true;
    }
    harness.run_steps(3);
    let app = harness.state();
    let settings = &app.state.scene.settings.shadows;
    assert_eq!(settings.technique, ShadowTechnique::Off, "the edit stayed");
    assert_eq!(app.state.scene.objects[0].material.shininess, 77.0);
    let status = app.status().unwrap_or_default().to_owned();
    assert!(status.contains("That change was undone"), "{status}");
    assert!(status.contains("settings.shadows.resolution"), "{status}");

    // The UI keeps drawing: frames go on, and the viewport reports no render error.
    let frames_before = harness.state().frames_run();
    harness.run_steps(240);
    assert_eq!(harness.state().frames_run(), frames_before + 240);
    assert_eq!(harness.state().render_error(), None);

    // Past the autosave's delay: it holds the legal edit, not the undrawable one.
    let saved = load_scene_file(&data_dir.join("autosave.ron")).expect("autosaved");
    assert_eq!(saved.objects[0].material.shininess, 77.0);
    assert_eq!(saved.settings.shadows.technique, ShadowTechnique::Off);
}

/// A scene file over the budget is refused like a bad file: the current scene stays.
#[test]
fn opening_a_file_over_the_budget_keeps_the_current_scene() {
    let dir = fresh_output_dir("gpu_memory/open");
    let scene = scene_file(&dir);
    let mut harness = explorer_with(AppOptions {
        reset: true,
        gpu_memory: Some(64 << 20),
        ..AppOptions::default()
    });
    let before = harness.state().state.scene.clone();
    harness.state_mut().open(&scene);
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(app.state.scene, before);
    let status = app.status().unwrap_or_default();
    assert!(status.contains("cannot open"), "{status}");
    assert!(status.contains("six-lights.ron"), "{status}");
    assert!(status.contains("settings.shadows.resolution"), "{status}");
}

/// A scene that starts over the budget (given on the command line, or autosaved under a
/// larger one) opens with its costliest effects off, and says so.
#[test]
fn a_scene_that_starts_over_the_budget_opens_with_shadow_maps_off() {
    let mut harness = explorer_with(AppOptions {
        reset: true,
        scene: Some(six_casting_point_lights()),
        gpu_memory: Some(64 << 20),
        ..AppOptions::default()
    });
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(
        app.state.scene.settings.shadows.technique,
        ShadowTechnique::Off
    );
    assert_eq!(
        app.state.scene.lights.len(),
        6,
        "the rest of the scene stays"
    );
    let status = app.status().unwrap_or_default();
    assert!(
        status.contains("It is open with shadow maps off"),
        "{status}"
    );
    assert!(status.contains("settings.shadows.resolution"), "{status}");
}

/// An edit in the window that takes the meshes over the scene's CPU budget (which a file
/// could not hold) is undone like one over the GPU budget.
#[test]
fn the_window_undoes_an_edit_over_the_scenes_mesh_budget() {
    let mut harness = explorer_with(AppOptions {
        reset: true,
        // Far above what the meshes would need: the CPU budget is the one that refuses.
        gpu_memory: Some(1 << 20 << 20),
        ..AppOptions::default()
    });
    let objects_before = harness.state().state.scene.objects.len();
    {
        let scene = &mut harness.state_mut().state.scene;
        let mut sphere = scene.objects[0].clone();
        sphere.mesh = shadelab::scene::MeshKind::Sphere {
            segments: 2048,
            rings: 2048,
        };
        for _ in 0..4 {
            scene.objects.push(sphere.clone());
        }
    }
    harness.run_steps(3);
    let app = harness.state();
    assert_eq!(
        app.state.scene.objects.len(),
        objects_before,
        "the edit stayed"
    );
    let status = app.status().unwrap_or_default();
    assert!(status.contains("That change was undone"), "{status}");
    assert!(
        status.contains("the scene budget is 6.0 M vertices"),
        "{status}"
    );
}
