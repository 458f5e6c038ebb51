//! What a change of the scene's light set costs the frames around it: frames drawn back to
//! back, each waited for, on bench's sphere-fill scene (1920×1080), switching from 1 to 5 to 8
//! point lights. After a change the generic pipeline draws until the specialised one, built
//! and drawn once on the builder thread, is ready; no frame waits for a build.
//!
//! cargo run --release --example light_set_change [-- MODEL]

use std::time::Instant;

use glam::Vec3;
use shadelab::render::{DrawMode, FramePlan, GpuContext, Msaa, RenderTarget, Renderer};
use shadelab::scene::{Light, Scene};
use shadelab::shading::ShadingModel;

const FRAMES_PER_SET: usize = 20;

fn main() -> anyhow::Result<()> {
    let model: ShadingModel = match std::env::args().nth(1) {
        Some(name) => name.parse().map_err(anyhow::Error::msg)?,
        None => ShadingModel::Phong,
    };
    let gpu = GpuContext::headless()?;
    println!("{} on {}", model.label(), gpu.driver_line());
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue);
    let target = RenderTarget::new(&gpu.device, 1920, 1080, Msaa::Off)?;
    let mut scene = sphere_fill();
    for count in [1, 5, 8] {
        scene.lights = (0..count).map(point_light).collect();
        let mut times = Vec::with_capacity(FRAMES_PER_SET);
        for _ in 0..FRAMES_PER_SET {
            let start = Instant::now();
            let mode = DrawMode::Lit(model);
            renderer.prepare(&scene, &FramePlan::of(&target, &[mode]))?;
            let mut encoder = gpu.device.create_command_encoder(&Default::default());
            renderer.encode_mode(&mut encoder, mode, &target);
            let index = renderer.submit(encoder);
            gpu.device.poll(wgpu::PollType::Wait {
                submission_index: Some(index),
                timeout: None,
            })?;
            times.push(format!("{:.0}", start.elapsed().as_secs_f64() * 1000.0));
        }
        let stats = renderer.specialised_stats();
        println!(
            "{count} light(s), frame ms: {} (slowest build so far {:.0} ms)",
            times.join(" "),
            stats.slowest_build_ms
        );
    }
    Ok(())
}

fn sphere_fill() -> Scene {
    let mut scene = Scene::default();
    scene.objects.truncate(1);
    let object = &mut scene.objects[0];
    object.mesh = shadelab::scene::MeshKind::Sphere {
        segments: 64,
        rings: 64,
    };
    object.transform = shadelab::scene::Transform {
        scale: Vec3::splat(2.0),
        ..Default::default()
    };
    scene.camera.position = Vec3::new(0.0, 0.0, 3.0);
    scene.camera.look_at(Vec3::ZERO);
    scene.settings.show_light_markers = false;
    scene
}

fn point_light(i: usize) -> Light {
    let angle = std::f32::consts::TAU * i as f32 / 8.0;
    Light {
        position: Vec3::new(2.0 * angle.cos(), 2.0 * angle.sin() + 0.5, 2.5),
        ..Light::default()
    }
}
