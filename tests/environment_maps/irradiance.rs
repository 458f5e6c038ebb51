//! The irradiance cube against the brute-force sum over every texel, at the 26 normals.

use glam::Vec3;
use shadelab::render::environment::EnvironmentMapSettings;
use shadelab::scene::EnvironmentImage;
use shadelab::scene::environment::ProceduralSky;
use shadelab::scene::environment::ShippedEnvironment;
use shadelab::shading::ibl::{irradiance_brute_force, test_normals};

use crate::cube::{prepared, read_cube, relative};

/// The worst relative error (per channel) over the 26 normals, and where.
fn worst_error(image: &EnvironmentImage) -> (f32, Vec3, Vec3, Vec3) {
    let maps = prepared(image, &EnvironmentMapSettings::default());
    let cube = read_cube(maps.textures().expect("prepared").irradiance, 0);
    let mut worst = (0.0, Vec3::ZERO, Vec3::ZERO, Vec3::ZERO);
    for n in test_normals() {
        let want = irradiance_brute_force(image, 0.0, n);
        let got = cube.sample(n);
        let error = relative(got, want);
        if error > worst.0 {
            worst = (error, n, got, want);
        }
    }
    worst
}

fn check(name: &str, image: &EnvironmentImage) {
    let (error, n, got, want) = worst_error(image);
    eprintln!(
        "irradiance {name}: worst {:.3} % at {n:.3}: {got:.4} against {want:.4}",
        error * 100.0
    );
    assert!(
        error < 0.01,
        "{name}: {:.3} % at {n}: {got} against {want}",
        error * 100.0
    );
}

#[test]
fn the_irradiance_cube_equals_the_sum_over_every_texel_within_one_percent() {
    for shipped in [ShippedEnvironment::Studio, ShippedEnvironment::Park] {
        let image = shipped.load().expect("shipped environment").image;
        check(shipped.name(), &image);
    }
    check("procedural sky", &ProceduralSky::default().image(256));
}
