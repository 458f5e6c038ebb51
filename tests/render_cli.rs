//! `shadelab render` end to end, as a person runs it.

mod common;

use std::process::Output;

use common::{fresh_output_dir as out_dir, run_shadelab as shadelab};

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn writes_a_png_of_the_requested_size() {
    let dir = out_dir("render_png");
    let out = dir.join("pearl.png");
    let out_arg = out.to_str().expect("utf-8 path");
    let result = shadelab(&[
        "render",
        "--model",
        "phong",
        "--material",
        "pearl",
        "--size",
        "320x200",
        "--out",
        out_arg,
    ]);
    assert!(
        result.status.success(),
        "render failed: {}",
        stderr(&result)
    );
    let image = image::open(&out).expect("decodable PNG").to_rgba8();
    assert_eq!(image.dimensions(), (320, 200));
    // The lit cube: some pixels differ from the background.
    let background = *image.get_pixel(0, 0);
    let lit = image.pixels().filter(|p| **p != background).count();
    assert!(lit > 320 * 200 / 20, "only {lit} non-background pixels");
}

#[test]
fn renders_a_scene_file() {
    let dir = out_dir("render_scene");
    let out = dir.join("scene.png");
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenes/gouraud-vs-phong.ron"
    );
    let result = shadelab(&[
        "render",
        "--scene",
        scene,
        "--model",
        "flat",
        "--size",
        "64x48",
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    assert!(
        result.status.success(),
        "render failed: {}",
        stderr(&result)
    );
    assert_eq!(
        image::open(&out).expect("PNG").to_rgba8().dimensions(),
        (64, 48)
    );
}

/// Each bad argument: exit code 2, one line naming the bad value (and the valid ones), no file.
#[test]
fn bad_arguments_are_named_and_write_nothing() {
    let dir = out_dir("render_bad");
    let bad_scene = dir.join("broken.ron");
    std::fs::write(
        &bad_scene,
        "(version: 1, objects: [ (mesh: cube(subdivisions: 0)) ])",
    )
    .expect("write scene");
    let out = dir.join("never.png");
    let out_arg = out.to_str().expect("utf-8 path");
    let cases: [(&[&str], &[&str]); 5] = [
        (
            &["--model", "toon-ish"],
            &["toon-ish", "phong, blinn-phong, gouraud, flat"],
        ),
        (
            &["--material", "unobtainium"],
            &["unobtainium", "pearl", "black-rubber"],
        ),
        (&["--size", "800by600"], &["800by600", "WIDTHxHEIGHT"]),
        (&["--scene", "/no/such/scene.ron"], &["/no/such/scene.ron"]),
        (
            &["--scene", bad_scene.to_str().expect("utf-8 path")],
            &["broken.ron", "objects[0].mesh", "subdivisions is 0"],
        ),
    ];
    for (args, expected) in cases {
        let mut all = vec!["render", "--out", out_arg];
        all.extend_from_slice(args);
        let result = shadelab(&all);
        common::assert_refused(&result, &format!("{args:?}"), expected);
        assert!(!out.exists(), "{args:?} left a file behind");
    }
}

/// Issue 14, item 17: a headless render says nothing about window systems, even where the
/// environment names a Wayland display it cannot reach (Mesa's device-selection layer
/// connects to it; Mesa 22.3 does so whatever the environment says).
#[test]
fn render_without_a_runtime_dir_prints_nothing_on_stderr() {
    let dir = out_dir("render_quiet");
    let out = dir.join("quiet.png");
    let result = std::process::Command::new(env!("CARGO_BIN_EXE_shadelab"))
        .args(["render", "--size", "64x64", "--out"])
        .arg(&out)
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("NODEVICE_SELECT")
        .env("WAYLAND_DISPLAY", "wayland-0")
        .output()
        .expect("run shadelab");
    assert!(
        result.status.success(),
        "render failed: {}",
        stderr(&result)
    );
    assert_eq!(stderr(&result), "", "render printed on stderr");
    assert!(out.is_file());
}

const SHADOWS_SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/shadows.ron");

/// Issue 12: `--shadows traced --ao traced` renders through the CPU reference. In the shadow
/// view the floor is white where every light reaches it and black where none does (under
/// the teapot's belly all three are blocked); the progress goes to stderr.
#[test]
fn traced_shadows_and_ao_render_through_the_reference() {
    let dir = out_dir("render_traced");
    let out = dir.join("shadow.png");
    let (width, height) = (160, 120);
    let result = shadelab(&[
        "render",
        "--scene",
        SHADOWS_SCENE,
        "--shadows",
        "traced",
        "--ao",
        "traced",
        "--term",
        "shadow",
        "--ao-samples",
        "64",
        "--size",
        "160x120",
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    let message = stderr(&result);
    assert!(result.status.success(), "render failed: {message}");
    assert!(message.contains("100%"), "no progress on stderr: {message}");
    // stderr is a pipe here, not a terminal: plain lines at a modest rate (each tenth, or
    // every 2 s), no carriage returns.
    assert!(
        !message.contains('\r'),
        "a terminal's line in a pipe: {message:?}"
    );
    let lines = message
        .lines()
        .filter(|l| l.starts_with("tracing the reference"))
        .count();
    assert!(
        (1..=12).contains(&lines),
        "{lines} progress lines: {message}"
    );
    let image = image::open(&out).expect("PNG").to_rgba8();
    assert_eq!(image.dimensions(), (width, height));
    // Which pixels show the floor (object 0), from the reference's own camera rays.
    let scene = shadelab::scene::load_scene_file(std::path::Path::new(SHADOWS_SCENE))
        .expect("the example scene loads");
    let reference = shadelab::shading::reference::ReferenceRenderer::new(&scene, width, height);
    let (mut floor, mut black, mut white) = (0, 0, 0);
    for (x, y, pixel) in image.enumerate_pixels() {
        let on_floor = reference
            .pixel(scene.settings.model, x, y)
            .is_some_and(|p| p.object == 0);
        if on_floor {
            floor += 1;
            assert!(
                pixel[0] == pixel[1] && pixel[1] == pixel[2],
                "not grey: {pixel:?}"
            );
            black += usize::from(pixel[0] == 0);
            white += usize::from(pixel[0] == 255);
        }
    }
    assert!(floor > 5000, "only {floor} floor pixels");
    assert!(black > 10, "{black} black floor pixels of {floor}");
    assert!(white > floor / 2, "{white} white floor pixels of {floor}");
}

/// A traced render goes through the CPU reference as a whole: it cannot be mixed with shadow
/// maps or SSAO, nor antialiased; each refusal is one sentence, exit code 2, no file.
#[test]
fn traced_mixed_with_gpu_techniques_is_refused() {
    let dir = out_dir("render_traced_refused");
    let out = dir.join("never.png");
    let out_arg = out.to_str().expect("utf-8 path");
    let cases: [(&[&str], &[&str]); 4] = [
        (
            &["--shadows", "traced", "--ao", "ssao"],
            &["CPU reference", "--ao traced or --ao off", "not --ao ssao"],
        ),
        (
            &["--ao", "traced", "--shadows", "map"],
            &["CPU reference", "--shadows traced or --shadows off"],
        ),
        (
            &["--shadows", "traced", "--msaa"],
            &["--msaa", "CPU reference"],
        ),
        (
            &["--shadows", "traced", "--ao", "off", "--ao-samples", "64"],
            &["--ao-samples", "--ao traced"],
        ),
    ];
    for (args, expected) in cases {
        let mut all = vec!["render", "--scene", SHADOWS_SCENE, "--size", "16x16"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--out", out_arg]);
        let result = shadelab(&all);
        let message = stderr(&result);
        assert_eq!(result.status.code(), Some(2), "{args:?}: {message}");
        assert_eq!(message.trim_end().lines().count(), 1, "{args:?}: {message}");
        for text in expected {
            assert!(
                message.contains(text),
                "{args:?}: '{text}' missing: {message}"
            );
        }
        assert!(!out.exists(), "{args:?} left a file behind");
    }
}

/// `map` and `ssao` only choose the scene's technique for the GPU: nothing on stderr.
#[test]
fn gpu_technique_flags_render_quietly() {
    let dir = out_dir("render_gpu_flags");
    let out = dir.join("map.png");
    let result = shadelab(&[
        "render",
        "--scene",
        SHADOWS_SCENE,
        "--shadows",
        "map",
        "--ao",
        "ssao",
        "--term",
        "diffuse",
        "--size",
        "64x48",
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    assert!(
        result.status.success(),
        "render failed: {}",
        stderr(&result)
    );
    assert_eq!(stderr(&result), "", "a GPU render printed on stderr");
    assert!(out.is_file());
}
