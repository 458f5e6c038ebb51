//! A soak run: 20,000 frames rendered headlessly with the model, material, lights, camera and
//! mesh detail changing every frame. Resident memory after the first 1,000 frames may grow by
//! less than `RSS_BOUND_MIB`, and the renderer creates no GPU object once every mesh variant
//! has been seen. (The figures of a run are in docs/reliability.md.)
//!
//! The models lit per vertex or per face (Gouraud, Gouraud-Blinn, Flat) are soaked separately
//! in tests/soak_vertex_lit.rs, a process of its own so its memory does not count here.

mod common;

use glam::Vec3;
use shadelab::render::{Msaa, RenderTarget};
use shadelab::scene::{BlinnFactor, LightKind, MeshKind, OutputMode, Scene};
use shadelab::shading::{Evaluation, ShadingModel};

const FRAMES: u32 = 20_000;
const WARM_UP: u32 = 1_000;
/// Allowed growth of resident memory after warm-up. Allocator and driver caches move by a
/// few MiB; a leak of one small buffer per frame would add far more over 19,000 frames.
const RSS_BOUND_MIB: f64 = 16.0;

#[test]
fn twenty_thousand_frames_with_edits_keep_memory_and_gpu_objects_flat() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let target = RenderTarget::new(&gpu.device, 64, 48, Msaa::Off).expect("target");
    let mut scene = Scene::default();
    scene.lights.push(scene.lights[0].clone());
    scene.lights[1].kind = LightKind::Spot;
    let meshes = [
        MeshKind::Cube { subdivisions: 1 },
        MeshKind::Cube { subdivisions: 4 },
        MeshKind::Sphere {
            segments: 16,
            rings: 8,
        },
        MeshKind::Teapot { level: 4 },
    ];
    let models: Vec<ShadingModel> = ShadingModel::ALL
        .into_iter()
        .filter(|m| m.evaluation() == Evaluation::PerFragment)
        .collect();
    assert!(models.len() >= 4, "{models:?}");
    let mut after_warm_up = None;
    let mut rss_after_warm_up = 0.0;
    let mut peak_rss: f64 = 0.0;
    for frame in 0..FRAMES {
        let t = frame as f32;
        scene.settings.model = models[frame as usize % models.len()];
        scene.settings.blinn_factor = BlinnFactor::ALL[frame as usize % 3];
        scene.settings.output = if frame % 7 == 0 {
            OutputMode::Linear
        } else {
            OutputMode::Display
        };
        let object = &mut scene.objects[0];
        object.mesh = meshes[(frame as usize / 5) % meshes.len()].clone();
        object.material.shininess = 1.0 + (frame % 500) as f32;
        object.material.diffuse = Vec3::new((t * 0.01).sin().abs(), 0.5, 0.3);
        object.transform.rotation.y = t * 0.3;
        scene.lights[0].position = Vec3::new((t * 0.02).cos() * 2.0, 1.0, (t * 0.02).sin() * 2.0);
        scene.lights[1].enabled = frame % 3 != 0;
        scene.camera.yaw = -90.0 + (t * 0.05).sin() * 20.0;

        renderer
            .render(&scene, scene.settings.model, &target)
            .expect("render");
        // Keep the queue short, as a window's frame pacing would.
        let _ = gpu.device.poll(wgpu::PollType::Poll);
        if frame % 64 == 0 {
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        }
        if frame == WARM_UP {
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
            // Every combination of model, output and light set has occurred: take in the
            // specialised pipelines still building before counting.
            assert!(
                renderer.wait_for_specialised(std::time::Duration::from_secs(120)),
                "specialised pipelines still building"
            );
            after_warm_up = Some(renderer.resources_created());
            rss_after_warm_up = common::resident_mib();
        }
        if frame > WARM_UP && frame % 1000 == 0 {
            peak_rss = peak_rss.max(common::resident_mib());
        }
    }
    let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
    let end = common::resident_mib();
    peak_rss = peak_rss.max(end);
    let growth = peak_rss - rss_after_warm_up;
    eprintln!(
        "soak: {FRAMES} frames; resident {rss_after_warm_up:.1} MiB after {WARM_UP}, peak {peak_rss:.1} MiB, end {end:.1} MiB (growth {growth:.2} MiB)"
    );
    assert_eq!(
        Some(renderer.resources_created()),
        after_warm_up,
        "GPU objects were created after warm-up"
    );
    assert!(
        growth < RSS_BOUND_MIB,
        "resident memory grew by {growth:.1} MiB (bound {RSS_BOUND_MIB} MiB)"
    );
}
