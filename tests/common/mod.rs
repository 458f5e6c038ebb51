//! Shared by the GPU tests: one device per test binary, and image helpers that leave pictures
//! behind for a person to look at when a comparison fails.
#![allow(dead_code)]

pub mod environment;
pub mod explorer;
pub mod measuring;

use std::path::PathBuf;
use std::sync::OnceLock;

use shadelab::render::{GpuContext, Msaa, RenderTarget, Renderer, Specialisation};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;

/// The test device. Without an adapter this fails the test, saying how to get one.
pub fn gpu() -> &'static GpuContext {
    static GPU: OnceLock<GpuContext> = OnceLock::new();
    GPU.get_or_init(|| match GpuContext::headless() {
        Ok(gpu) => {
            eprintln!("GPU tests run on {}", gpu.driver_line());
            gpu
        }
        Err(e) => panic!(
            "GPU tests need a GPU adapter and found none: {e}. \
             Install a software one with `sudo apt-get install -y mesa-vulkan-drivers`."
        ),
    })
}

/// `scene` with only its light `only` on: a light's own shadow or contribution, alone.
pub fn lit_by_only(scene: &Scene, only: usize) -> Scene {
    let mut scene = scene.clone();
    for (i, light) in scene.lights.iter_mut().enumerate() {
        light.enabled = i == only;
    }
    scene
}

pub fn renderer() -> Renderer {
    let gpu = gpu();
    Renderer::new(&gpu.device, &gpu.queue)
}

/// Renders `scene` with `model` at `width`×`height` and reads the pixels back, drawn as a
/// steady frame draws it: with the pipeline specialised for the scene (asked for by a first
/// frame and waited for), unless the renderer is set to generic pipelines.
pub fn render(
    renderer: &mut Renderer,
    scene: &Scene,
    model: ShadingModel,
    width: u32,
    height: u32,
) -> image::RgbaImage {
    render_with_msaa(renderer, scene, model, width, height, Msaa::Off)
}

/// [`render`], with `msaa`.
pub fn render_with_msaa(
    renderer: &mut Renderer,
    scene: &Scene,
    model: ShadingModel,
    width: u32,
    height: u32,
    msaa: Msaa,
) -> image::RgbaImage {
    let gpu = gpu();
    let target = RenderTarget::new(&gpu.device, width, height, msaa).expect("render target");
    renderer.render(scene, model, &target).expect("render");
    if renderer.specialisation() != Specialisation::Generic {
        assert!(
            renderer.wait_for_specialised(std::time::Duration::from_secs(120)),
            "specialised pipelines still building after 120 s"
        );
        renderer.render(scene, model, &target).expect("render");
    }
    target
        .read_rgba(&gpu.device, &gpu.queue)
        .expect("read back")
}

/// `target/test-output/NAME`, created on demand.
pub fn output_path(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/test-output");
    std::fs::create_dir_all(&dir).expect("create target/test-output");
    dir.join(name)
}

pub fn save(image: &image::RgbaImage, name: &str) -> PathBuf {
    let path = output_path(name);
    image.save(&path).expect("save test image");
    path
}

/// Mean of a pixel's RGB in 0..1.
pub fn brightness(p: &image::Rgba<u8>) -> f32 {
    (u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2])) as f32 / (3.0 * 255.0)
}

/// This process's resident memory in MiB, from /proc/self/statm.
pub fn resident_mib() -> f64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: f64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .expect("resident pages");
    pages * 4096.0 / (1024.0 * 1024.0)
}

/// Runs the shadelab binary that cargo built with the tests.
pub fn run_shadelab(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_shadelab"))
        .args(args)
        .output()
        .expect("run shadelab")
}

/// `target/test-output/NAME/`, emptied first.
pub fn fresh_output_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/test-output")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create output dir");
    dir
}

/// Asserts that a command was refused as every bad input is: exit code 2, one line on stderr
/// holding each of `expected`, no panic. `what` names the case in a failure.
pub fn assert_refused(result: &std::process::Output, what: &str, expected: &[&str]) {
    let message = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(2), "{what}: {message}");
    assert_eq!(
        message.trim_end().lines().count(),
        1,
        "{what}: not one line: {message}"
    );
    for text in expected {
        assert!(
            message.contains(text),
            "{what}: '{text}' missing from: {message}"
        );
    }
    assert!(!message.contains("panicked"), "{what}: {message}");
}
