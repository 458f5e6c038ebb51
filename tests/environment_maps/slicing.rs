//! Maps prepared in slices (a budget of samples a frame, as the window does) are the maps
//! prepared at once, texel for texel; no frame records more than its budget, the number of
//! frames is the one counted when the preparation starts, and no GPU object is made while
//! slicing.

use shadelab::render::GpuMemoryBudget;
use shadelab::render::environment::readback::read_half_texels;
use shadelab::render::environment::{EnvironmentMapSettings, EnvironmentMaps};
use shadelab::scene::EnvironmentImage;
use shadelab::scene::environment::ProceduralSky;

use crate::common::gpu;

/// Every texel of every layer and mip of every map, as f32 (half floats decoded exactly).
fn every_texel(maps: &EnvironmentMaps) -> Vec<(String, Vec<f32>)> {
    let g = gpu();
    let t = maps.textures().expect("prepared");
    let sizes = maps.sizes().expect("prepared");
    let mut out = Vec::new();
    for (name, texture, mips) in [
        ("irradiance", t.irradiance, 1),
        ("source", t.source, sizes.source_mips),
        ("prefiltered", t.prefiltered, sizes.specular_mips),
        ("lobe", t.lobe, sizes.lobe_mips),
    ] {
        for mip in 0..mips {
            for layer in 0..6 {
                let texels = read_half_texels(&g.device, &g.queue, texture, layer, mip, 4)
                    .expect("read back");
                out.push((format!("{name} mip {mip} face {layer}"), texels));
            }
        }
    }
    let dfg = read_half_texels(&g.device, &g.queue, t.dfg, 0, 0, 2).expect("read back");
    out.push(("dfg".into(), dfg));
    out
}

fn sky(azimuth: f32, height: u32) -> EnvironmentImage {
    ProceduralSky {
        sun_azimuth_deg: azimuth,
        ..ProceduralSky::default()
    }
    .image(height)
}

fn assert_same(sliced: &EnvironmentMaps, whole: &EnvironmentMaps) {
    let (a, b) = (every_texel(sliced), every_texel(whole));
    assert_eq!(a.len(), b.len());
    for ((what, x), (_, y)) in a.iter().zip(&b) {
        let differ = x
            .iter()
            .zip(y)
            .filter(|(p, q)| p.to_bits() != q.to_bits())
            .count();
        assert_eq!(differ, 0, "{what}: {differ} of {} values differ", x.len());
    }
}

#[test]
fn maps_prepared_in_slices_are_the_maps_prepared_at_once_texel_for_texel() {
    let g = gpu();
    let budget = GpuMemoryBudget::for_adapter(&g.adapter.get_info());
    let settings = EnvironmentMapSettings::default();
    let image = sky(0.0, 64);
    let mut whole = EnvironmentMaps::new(&g.device, &g.queue).expect("pipelines");
    assert!(
        whole
            .prepare_now(&image, &settings, &budget)
            .expect("whole")
    );

    let mut sliced = EnvironmentMaps::new(&g.device, &g.queue).expect("pipelines");
    assert!(sliced.prepare(&image, &settings, &budget).expect("sliced"));
    let total = sliced.progress(None).expect("under way").total;
    // Small enough that the DFG table, the irradiance and the lobes each take several frames.
    let samples = sliced.largest_row().expect("under way").max(total / 40);
    let frames = sliced.frames_left(Some(samples));
    assert!(frames >= 40, "{frames} frames");
    let made = sliced.resource_counts();
    let mut recorded = 0;
    let mut done = 0;
    while let Some(cost) = sliced.record_frame_now(Some(samples)).expect("a slice") {
        assert!(
            cost > 0 && cost <= samples,
            "frame {recorded}: {cost} > {samples}"
        );
        done += cost;
        recorded += 1;
        match sliced.progress(Some(samples)) {
            Some(p) => {
                assert_eq!((p.done, p.total), (done, total));
                assert_eq!(p.frames_left, frames - recorded);
            }
            None => assert_eq!(done, total, "whole after frame {recorded}"),
        }
    }
    assert_eq!(recorded, frames, "the frames counted at the start");
    assert_eq!(sliced.resource_counts(), made, "slicing made GPU objects");
    assert_same(&sliced, &whole);
}

#[test]
fn another_environment_mid_preparation_starts_again_and_ends_as_if_alone() {
    let g = gpu();
    let budget = GpuMemoryBudget::for_adapter(&g.adapter.get_info());
    let settings = EnvironmentMapSettings::default();
    let (first, second) = (sky(0.0, 32), sky(150.0, 32));
    let mut whole = EnvironmentMaps::new(&g.device, &g.queue).expect("pipelines");
    assert!(
        whole
            .prepare_now(&second, &settings, &budget)
            .expect("whole")
    );

    let mut maps = EnvironmentMaps::new(&g.device, &g.queue).expect("pipelines");
    assert!(maps.prepare(&first, &settings, &budget).expect("first"));
    let samples = maps.largest_row().expect("under way");
    for _ in 0..5 {
        maps.record_frame_now(Some(samples)).expect("a slice");
    }
    let made = maps.resource_counts();
    assert!(maps.prepare(&second, &settings, &budget).expect("second"));
    let p = maps.progress(Some(samples)).expect("under way");
    assert_eq!(p.done, 0, "the second starts from its first row");
    let frames = p.frames_left;
    let mut recorded = 0;
    while maps
        .record_frame_now(Some(samples))
        .expect("a slice")
        .is_some()
    {
        recorded += 1;
    }
    assert_eq!(recorded, frames);
    assert_eq!(maps.resource_counts(), made, "same size: nothing made");
    assert_same(&maps, &whole);
}
