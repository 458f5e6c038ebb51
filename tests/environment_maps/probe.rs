//! Preparation times per environment size, printed (asserts nothing, ignored by default; timing
//! here is noisy under load): `cargo test --release --test environment_maps preparation_times
//! -- --ignored --nocapture`. Wall time from submit to idle, which on llvmpipe is the GPU's.

use shadelab::render::GpuMemoryBudget;
use shadelab::render::environment::{EnvironmentMapSettings, EnvironmentMaps, MapSizes};
use shadelab::scene::environment::ProceduralSky;

use crate::common::gpu;

#[test]
#[ignore = "prints preparation times; run with --ignored --nocapture"]
fn preparation_times() {
    let g = gpu();
    let budget = GpuMemoryBudget::for_adapter(&g.adapter.get_info());
    let settings = EnvironmentMapSettings::default();
    let wait = || {
        g.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("wait for the GPU")
    };
    let mut maps = EnvironmentMaps::new(&g.device, &g.queue).expect("pipelines");
    let started = std::time::Instant::now();
    maps.prepare_now(&ProceduralSky::default().image(16), &settings, &budget)
        .expect("prepare");
    wait();
    eprintln!(
        "DFG table and 32×16 maps: {:.3} s",
        started.elapsed().as_secs_f64()
    );
    for height in [128u32, 256, 512, 1024] {
        // The first of each size makes its textures; the others only record.
        for turn in 0..3 {
            let image = ProceduralSky {
                sun_azimuth_deg: 40.0 + 30.0 * turn as f32,
                ..ProceduralSky::default()
            }
            .image(height);
            let started = std::time::Instant::now();
            maps.prepare_now(&image, &settings, &budget)
                .expect("prepare");
            wait();
            let sizes = MapSizes::of(2 * height, height, &settings);
            eprintln!(
                "{}×{} ({}): {:.3} s; {:.1} MiB, cubes {}², {} prefiltered mips",
                2 * height,
                height,
                if turn == 0 { "new size" } else { "same size" },
                started.elapsed().as_secs_f64(),
                sizes.bytes() as f64 / f64::from(1 << 20),
                sizes.specular,
                sizes.specular_mips
            );
        }
    }
}
