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

/// What each frame of a preparation in slices costs at 512×256 (the window's budget), and the
/// CPU work before the first: `cargo test --release --test environment_maps slice_times --
/// --ignored --nocapture`.
#[test]
#[ignore = "prints slice times; run with --ignored --nocapture"]
fn slice_times() {
    use shadelab::render::environment::WINDOW_SLICE_SAMPLES;
    use shadelab::scene::environment::ShippedEnvironment;
    let g = gpu();
    let budget = GpuMemoryBudget::for_adapter(&g.adapter.get_info());
    let settings = EnvironmentMapSettings::default();
    let wait = || {
        g.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("wait for the GPU")
    };
    let clock = std::time::Instant::now;
    let t = clock();
    let lobby = ShippedEnvironment::Lobby.load().expect("lobby").image;
    eprintln!(
        "CPU: lobby decoded in {:.1} ms",
        t.elapsed().as_secs_f64() * 1e3
    );
    let t = clock();
    let sky = ProceduralSky::default().image(256);
    eprintln!(
        "CPU: sky 512×256 drawn in {:.1} ms",
        t.elapsed().as_secs_f64() * 1e3
    );
    let t = clock();
    let _ = shadelab::shading::ibl::Sh9::project(&lobby, 0.0);
    eprintln!(
        "CPU: SH9 projection in {:.1} ms",
        t.elapsed().as_secs_f64() * 1e3
    );
    let mut maps = EnvironmentMaps::new(&g.device, &g.queue).expect("pipelines");
    for (name, image) in [
        ("sky (new size, DFG)", &sky),
        ("lobby", &lobby),
        ("sky", &sky),
    ] {
        let t = clock();
        maps.prepare(image, &settings, &budget).expect("prepare");
        wait();
        eprintln!(
            "{name}: prepare (hash, textures, upload) {:.1} ms; largest row {:.2} M",
            t.elapsed().as_secs_f64() * 1e3,
            maps.largest_row().unwrap_or(0) as f64 / 1e6
        );
        let mut times = Vec::new();
        let whole = clock();
        loop {
            let t = clock();
            let Some(cost) = maps
                .record_frame_now(Some(WINDOW_SLICE_SAMPLES))
                .expect("slice")
            else {
                break;
            };
            wait();
            times.push((cost, t.elapsed().as_secs_f64() * 1e3));
        }
        let worst = times.iter().map(|t| t.1).fold(0.0, f64::max);
        eprintln!(
            "{name}: {} frames, {:.0} ms in all, worst {worst:.0} ms; per frame (Msamples, ms): {}",
            times.len(),
            whole.elapsed().as_secs_f64() * 1e3,
            times
                .iter()
                .map(|(c, ms)| format!("{:.1}:{ms:.0}", *c as f64 / 1e6))
                .collect::<Vec<_>>()
                .join(" ")
        );
    }
    let t = clock();
    maps.prepare_now(&lobby, &settings, &budget).expect("whole");
    wait();
    eprintln!("lobby at once: {:.0} ms", t.elapsed().as_secs_f64() * 1e3);
}
