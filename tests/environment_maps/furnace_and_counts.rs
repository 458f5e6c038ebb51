//! A furnace (a uniform environment), the budget's refusal, and a second preparation that
//! makes no GPU object.

use std::f32::consts::PI;

use glam::Vec3;
use shadelab::render::GpuMemoryBudget;
use shadelab::render::environment::{EnvironmentMapError, EnvironmentMapSettings, EnvironmentMaps};
use shadelab::scene::EnvironmentImage;
use shadelab::scene::environment::ProceduralSky;

use crate::common::gpu;
use crate::cube::{prepared, read_cube};

fn uniform(width: u32, radiance: f32) -> EnvironmentImage {
    let texels = vec![Vec3::splat(radiance); (width * width / 2) as usize];
    EnvironmentImage::new(width, width / 2, texels).expect("a uniform image")
}

#[test]
fn a_uniform_environment_gives_irradiance_pi_and_every_mip_one() {
    let maps = prepared(&uniform(256, 1.0), &EnvironmentMapSettings::default());
    let textures = maps.textures().expect("prepared");
    let sizes = maps.sizes().expect("prepared");
    let irradiance = read_cube(textures.irradiance, 0);
    let worst_e = irradiance
        .faces
        .iter()
        .flat_map(|f| &f.texels)
        .map(|e| (*e - Vec3::splat(PI)).abs().max_element() / PI)
        .fold(0.0, f32::max);
    eprintln!("furnace: irradiance within {:.4} % of π", worst_e * 100.0);
    assert!(
        worst_e < 1.0 / 255.0,
        "irradiance {:.4} % off π",
        worst_e * 100.0
    );
    for (what, texture, mips) in [
        ("source", textures.source, sizes.source_mips),
        ("prefiltered", textures.prefiltered, sizes.specular_mips),
    ] {
        for mip in 0..mips {
            let cube = read_cube(texture, mip);
            let worst = cube
                .faces
                .iter()
                .flat_map(|f| &f.texels)
                .map(|t| (*t - Vec3::ONE).abs().max_element())
                .fold(0.0, f32::max);
            assert!(worst <= 1.0 / 255.0, "{what} mip {mip}: {worst} off 1");
        }
    }
}

#[test]
fn a_second_preparation_makes_nothing_and_records_nothing() {
    let g = gpu();
    let budget = GpuMemoryBudget::for_adapter(&g.adapter.get_info());
    let settings = EnvironmentMapSettings::default();
    let mut maps = EnvironmentMaps::new(&g.device, &g.queue).expect("pipelines");
    let sky = ProceduralSky::default().image(64);
    assert!(maps.prepare_now(&sky, &settings, &budget).expect("first"));
    let made = maps.resource_counts();
    assert!(made.textures >= 8 && made.pipelines == 9, "{made:?}");
    assert!(!maps.prepare_now(&sky, &settings, &budget).expect("second"));
    assert_eq!(
        maps.resource_counts(),
        made,
        "a second preparation made objects"
    );
    // Another environment of the same size: its passes again, but no new object.
    let other = ProceduralSky {
        sun_azimuth_deg: 120.0,
        ..ProceduralSky::default()
    }
    .image(64);
    assert!(
        maps.prepare_now(&other, &settings, &budget)
            .expect("another")
    );
    assert_eq!(
        maps.resource_counts(),
        made,
        "the same size made objects again"
    );
    // A new size makes its textures once.
    assert!(
        maps.prepare_now(&uniform(256, 1.0), &settings, &budget)
            .expect("new size")
    );
    let resized = maps.resource_counts();
    assert!(resized.textures > made.textures && resized.pipelines == made.pipelines);
    assert!(
        !maps
            .prepare_now(&uniform(256, 1.0), &settings, &budget)
            .expect("again")
    );
    assert_eq!(maps.resource_counts(), resized);
}

#[test]
fn maps_over_the_budget_are_refused_with_a_sentence() {
    let g = gpu();
    let mut maps = EnvironmentMaps::new(&g.device, &g.queue).expect("pipelines");
    let made = maps.resource_counts();
    let error = maps
        .prepare_now(
            &uniform(512, 1.0),
            &EnvironmentMapSettings::default(),
            &GpuMemoryBudget::chosen(1 << 20),
        )
        .expect_err("over a 1 MiB budget");
    assert!(
        matches!(error, EnvironmentMapError::OverBudget(_)),
        "{error:?}"
    );
    let sentence = error.to_string();
    assert!(
        sentence.contains("over the budget") && sentence.contains("lower the specular size"),
        "{sentence}"
    );
    assert_eq!(
        maps.resource_counts(),
        made,
        "nothing is made for a refused environment"
    );
}
