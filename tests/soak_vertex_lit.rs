//! The models lit per vertex or per face (Gouraud, Gouraud-Blinn, Flat), soaked on their own:
//! on llvmpipe (Mesa 22.3) every frame drawn with a vertex shader that runs the light loop
//! grows the process by about 100–200 KiB inside the driver, with no GPU object created by
//! shadelab (see docs/reliability.md). This run asserts the object count and reports the
//! growth rather than bounding it, so a driver leak is measured, not hidden.

mod common;

use shadelab::render::{Msaa, RenderTarget};
use shadelab::scene::Scene;
use shadelab::shading::{Evaluation, ShadingModel};

#[test]
fn vertex_lit_models_create_no_gpu_objects_over_a_thousand_frames() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let target = RenderTarget::new(&gpu.device, 64, 48, Msaa::Off).expect("target");
    let mut scene = Scene::default();
    let models: Vec<ShadingModel> = ShadingModel::ALL
        .into_iter()
        .filter(|m| m.evaluation() != Evaluation::PerFragment)
        .collect();
    let mut counts = None;
    let mut rss_start = 0.0;
    for frame in 0..1_200u32 {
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
        if frame == 200 {
            counts = Some(renderer.resources_created());
            rss_start = common::resident_mib();
        }
    }
    let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
    eprintln!(
        "soak (vertex-lit models {models:?}): resident grew {:.1} MiB over 1,000 frames",
        common::resident_mib() - rss_start
    );
    assert_eq!(
        Some(renderer.resources_created()),
        counts,
        "GPU objects were created"
    );
}
