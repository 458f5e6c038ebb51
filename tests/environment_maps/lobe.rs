//! The lobe cube (Phong and Blinn-Phong's environment): under a uniform environment every mip
//! is 1; on shipped environments, at mips n = 512 … 2 (and n = 2048, printed), the texel nearest each of the 26 test
//! directions holds the normalised cos^n average around its centre that
//! `lobe_average_brute_force` sums over every equirect texel.

use glam::Vec3;
use shadelab::render::environment::{EnvironmentMapSettings, LOBE_MIPS, lobe_exponent};
use shadelab::scene::EnvironmentImage;
use shadelab::scene::environment::ShippedEnvironment;
use shadelab::shading::ibl::{lobe_average_brute_force, test_normals};

use crate::cube::{Cube, mean_radiance, prepared, read_cube, texel_direction};

fn uniform(width: u32) -> EnvironmentImage {
    let texels = vec![Vec3::ONE; (width * width / 2) as usize];
    EnvironmentImage::new(width, width / 2, texels).expect("a uniform image")
}

#[test]
fn under_a_uniform_environment_every_lobe_mip_is_one() {
    let maps = prepared(&uniform(512), &EnvironmentMapSettings::default());
    let lobe = maps.textures().expect("prepared").lobe;
    assert_eq!((lobe.mip_level_count(), lobe.width()), (LOBE_MIPS, 128));
    let mut worst = 0.0f32;
    for mip in 0..LOBE_MIPS {
        let cube = read_cube(lobe, mip);
        let off = cube
            .faces
            .iter()
            .flat_map(|f| &f.texels)
            .map(|t| (*t - Vec3::ONE).abs().max_element())
            .fold(0.0, f32::max);
        assert!(
            off < 5e-3,
            "lobe mip {mip} (n {}): {off} off 1",
            lobe_exponent(mip)
        );
        worst = worst.max(off);
    }
    eprintln!("lobe furnace: every mip within {:.3} % of 1", worst * 100.0);
}

/// The texel of `cube` nearest `d`: its face (the major axis), its (x, y), its centre's
/// direction.
fn nearest_texel(cube: &Cube, d: Vec3) -> (usize, u32, u32, Vec3) {
    let side = cube.faces[0].side;
    let mut best = (0, 0, 0, Vec3::ZERO, -2.0f32);
    for face in 0..6 {
        for y in 0..side {
            for x in 0..side {
                let centre = texel_direction(face, x, y, side);
                let cos = centre.dot(d);
                if cos > best.4 {
                    best = (face, x, y, centre, cos);
                }
            }
        }
    }
    (best.0, best.1, best.2, best.3)
}

#[test]
fn on_shipped_environments_each_lobe_mip_is_the_brute_force_average() {
    let mut failures = Vec::new();
    for shipped in [
        ShippedEnvironment::Lobby,
        ShippedEnvironment::Studio,
        ShippedEnvironment::Sunset,
    ] {
        let image = shipped.load().expect("a shipped environment").image;
        let maps = prepared(&image, &EnvironmentMapSettings::default());
        let lobe = maps.textures().expect("prepared").lobe;
        let mean = mean_radiance(&image);
        // Mip 0 (n = 2048, a grid over the source cube) is measured, not bounded: the lobe is
        // two source texels across.
        for mip in 0..=5 {
            let n = lobe_exponent(mip);
            let cube = read_cube(lobe, mip);
            let (mut worst, mut sum) = ((0.0f32, String::new()), 0.0f32);
            for d in test_normals() {
                let (face, x, y, centre) = nearest_texel(&cube, d);
                let f = &cube.faces[face];
                let got = f.texels[(y * f.side + x) as usize];
                let want = lobe_average_brute_force(&image, 0.0, centre, n);
                // 2 % of the value, or 1 % of the mean radiance where the value is small.
                let allowed = (0.02 * want).max(0.01 * mean);
                let error = ((got - want).abs() / allowed).max_element();
                let relative = ((got - want).abs() / want.max(Vec3::splat(1e-12))).max_element();
                sum += relative / test_normals().len() as f32;
                if error > worst.0 {
                    worst = (
                        error,
                        format!(
                            "at {centre:.3} (face {face}, {x}, {y}): {got:.4} against {want:.4}, \
                             {:.2} %",
                            relative * 100.0
                        ),
                    );
                }
            }
            let line = format!(
                "{shipped:?} lobe mip {mip} (n {n}): mean {:.2} %, worst {:.2} of the bound {}",
                sum * 100.0,
                worst.0,
                worst.1
            );
            eprintln!("{line}");
            if mip > 0 && worst.0 > 1.0 {
                failures.push(line);
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
