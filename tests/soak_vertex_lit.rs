//! Every model, the per-vertex and per-face ones included, soaked on its own: 20,000 frames,
//! the model changing every frame. Resident memory after the first 1,000 frames may grow by
//! less than `RSS_BOUND_MIB`, and no GPU object is created after them.
//!
//! On Mesa's llvmpipe before 23 (Debian 12's 22.3) every frame drawn with a vertex shader that
//! runs the light loop grows the process by about 100–200 KiB inside the driver, with no GPU
//! object created by shadelab (docs/reliability.md): there this test fails, and its message
//! names the driver and the fix. Mesa 25 stays flat. A process of its own (a test binary of
//! its own), so tests/soak.rs's memory does not count here.

mod common;

use shadelab::render::{Msaa, RenderTarget};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;

const FRAMES: u32 = 20_000;
const WARM_UP: u32 = 1_000;
/// As in tests/soak.rs: allocator and driver caches move by a few MiB; a leak of 100 KiB a
/// frame would add about 1.9 GiB over 19,000 frames.
const RSS_BOUND_MIB: f64 = 16.0;

#[test]
fn every_model_keeps_memory_and_gpu_objects_flat_over_twenty_thousand_frames() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let target = RenderTarget::new(&gpu.device, 64, 48, Msaa::Off).expect("target");
    let mut scene = Scene::default();
    let models = ShadingModel::ALL;
    let mut counts = None;
    let mut rss_start = 0.0;
    for frame in 0..FRAMES {
        scene.settings.model = models[frame as usize % models.len()];
        scene.objects[0].material.shininess = 1.0 + (frame % 300) as f32;
        scene.lights[0].position.x = (frame as f32 * 0.02).cos() * 2.0;
        renderer
            .render(&scene, scene.settings.model, &target)
            .expect("render");
        let _ = gpu.device.poll(wgpu::PollType::Poll);
        if frame % 64 == 0 {
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        }
        if frame == WARM_UP {
            // The warm-up asked for every model's specialised pipeline; frames this small can
            // outrun their builds, so take them in before counting.
            assert!(
                renderer.wait_for_specialised(std::time::Duration::from_secs(120)),
                "specialised pipelines still building"
            );
            counts = Some(renderer.resources_created());
            rss_start = common::resident_mib();
        }
    }
    let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
    let grown = common::resident_mib() - rss_start;
    eprintln!(
        "soak (every model, {} frames after warm-up): resident grew {grown:.1} MiB on {}",
        FRAMES - WARM_UP,
        gpu.driver_line()
    );
    assert_eq!(
        Some(renderer.resources_created()),
        counts,
        "GPU objects were created after warm-up"
    );
    let known = gpu
        .driver_warning()
        .map_or(String::new(), |w| format!(" Known: {w}."));
    assert!(
        grown < RSS_BOUND_MIB,
        "resident memory grew {grown:.1} MiB over {} frames (bound {RSS_BOUND_MIB} MiB) on {}.{known}",
        FRAMES - WARM_UP,
        gpu.driver_line()
    );
}
