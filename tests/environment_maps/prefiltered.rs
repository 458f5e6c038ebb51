//! The prefiltered cube: at α = 0 (mip 0) the source sample in each texel's direction; at
//! α = 0.04 (mip 1) and 0.36 (mip 3) the GGX-weighted mean radiance (N = V = R) by a
//! quadrature over every source texel written here.

use std::f64::consts::PI;

use glam::{DVec3, Vec3};
use shadelab::render::environment::EnvironmentMapSettings;
use shadelab::scene::EnvironmentImage;
use shadelab::scene::environment::ShippedEnvironment;
use shadelab::scene::environment::{ProceduralSky, texel_direction as equirect_direction};
use shadelab::shading::ibl::{sample, test_normals, texel_solid_angle};

use crate::cube::{mean_radiance, prepared, read_cube, relative, texel_direction};

#[test]
fn at_roughness_zero_the_prefiltered_map_is_the_source_sample() {
    for (name, image) in [
        (
            "studio",
            ShippedEnvironment::Studio.load().expect("studio").image,
        ),
        ("procedural sky", ProceduralSky::default().image(256)),
    ] {
        let maps = prepared(&image, &EnvironmentMapSettings::default());
        let sizes = maps.sizes().expect("prepared");
        assert_eq!(sizes.mip_alpha(0), 0.0);
        let cube = read_cube(maps.textures().expect("prepared").prefiltered, 0);
        let mut worst = (0.0f32, String::new());
        for (face, f) in cube.faces.iter().enumerate() {
            for y in 0..f.side {
                for x in 0..f.side {
                    let d = texel_direction(face, x, y, f.side);
                    let want = sample(&image, d, 0.0);
                    let got = f.texels[(y * f.side + x) as usize];
                    // Half-float rounding (2⁻¹¹ of the value), and where the image is steep
                    // (a sun's edge) f32's rounding of the texel position (~10⁻⁵ texel) times
                    // the step between the texels read: 10⁻⁴ of the brightest of them.
                    let allowed = 2e-3 * want + Vec3::splat(1e-4 * footprint_max(&image, d));
                    let error = ((got - want).abs() / allowed).max_element();
                    if error > worst.0 {
                        worst = (
                            error,
                            format!("face {face} ({x}, {y}): {got} against {want}"),
                        );
                    }
                }
            }
        }
        eprintln!(
            "prefiltered α 0, {name}: worst {:.3} of the bound, {}",
            worst.0, worst.1
        );
        assert!(
            worst.0 <= 1.0,
            "{name}: {:.3} of the bound, {}",
            worst.0,
            worst.1
        );
    }
}

/// The brightest channel of the four texels a bilinear sample at `d` reads (as
/// `shading::ibl::sample` finds them).
fn footprint_max(image: &EnvironmentImage, d: Vec3) -> f32 {
    let (u, v) = shadelab::scene::environment::equirect_uv(d);
    let (w, h) = (image.width as i64, image.height as i64);
    let x0 = (u * w as f32 - 0.5).floor() as i64;
    let y0 = (v * h as f32 - 0.5).floor() as i64;
    let mut brightest = 0.0f32;
    for (i, j) in [(x0, y0), (x0 + 1, y0), (x0, y0 + 1), (x0 + 1, y0 + 1)] {
        let texel = image.texel(i.rem_euclid(w) as u32, j.clamp(0, h - 1) as u32);
        brightest = brightest.max(texel.max_element());
    }
    brightest
}

/// `Σ L(l)·(n·l)·D(h) Ω / Σ (n·l)·D(h) Ω` over every texel, h = (n + l)/|n + l|: the lobe the
/// GPU importance-samples (pdf D/4 in l when V = N, each sample weighted by n·l).
fn prefiltered_quadrature(image: &EnvironmentImage, n: Vec3, alpha: f64) -> Vec3 {
    let n = n.as_dvec3();
    let a2 = alpha * alpha;
    let (mut sum, mut weight) = (DVec3::ZERO, 0.0);
    for y in 0..image.height {
        let omega = texel_solid_angle(image.width, image.height, y);
        for x in 0..image.width {
            let l = equirect_direction(x, y, image.width, image.height).as_dvec3();
            let n_dot_l = n.dot(l);
            if n_dot_l <= 0.0 {
                continue;
            }
            let n_dot_h = n.dot((n + l).normalize());
            let q = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
            let w = n_dot_l * a2 / (PI * q * q) * omega;
            sum += image.texel(x, y).as_dvec3() * w;
            weight += w;
        }
    }
    (sum / weight).as_vec3()
}

#[test]
fn at_a_middle_roughness_the_prefiltered_map_is_the_lobes_mean_radiance() {
    // 512 GGX samples a texel (the default) leave sampling error, per channel, relative to
    // the channel, largest where a small bright source (the sky's sun, the studio's lights)
    // falls in a lobe's tail and is hit or missed: the bounds are a little above what they
    // measured (docs/environments.md). Mip 1 (α 0.04, 64² a face) is the sharpest lobe the
    // chain filters; mip 3 (α 0.36) a middle one. On the studio, mip 1's relative error is
    // large where the lobe sees only the dark room (0.006 at +Z, the GPU 0.021): GGX's long
    // tail reaches the softboxes, and a tail sample's footprint (its pdf's solid angle) reads
    // a coarse source mip that holds a softbox's light spread over a whole face. That error,
    // 0.015, is under 1 % of the image's mean radiance (2.0–2.6); the largest absolute error
    // is at a softbox (radiance ~100), 3.5 % of it. Both readings are printed.
    let mut failures = Vec::new();
    for (name, image, bounds) in [
        (
            "lobby",
            ShippedEnvironment::Lobby.load().expect("lobby").image,
            [(1, 0.025, 0.12), (3, 0.025, 0.12)],
        ),
        (
            "procedural sky",
            ProceduralSky::default().image(256),
            [(1, 0.06, 0.35), (3, 0.06, 0.35)],
        ),
        (
            "studio",
            ShippedEnvironment::Studio.load().expect("studio").image,
            [(1, 0.45, 3.0), (3, 0.08, 0.40)],
        ),
    ] {
        let maps = prepared(&image, &EnvironmentMapSettings::default());
        let sizes = maps.sizes().expect("prepared");
        let image_mean = mean_radiance(&image);
        for (mip, mean_bound, worst_bound) in bounds {
            let alpha = sizes.mip_alpha(mip);
            let cube = read_cube(maps.textures().expect("prepared").prefiltered, mip);
            let (mut worst, mut mean) = ((0.0f32, String::new()), 0.0);
            let mut worst_of_mean = (0.0f32, String::new());
            for n in test_normals() {
                let want = prefiltered_quadrature(&image, n, f64::from(alpha));
                let got = cube.sample(n);
                let error = relative(got, want);
                let of_mean = ((got - want).abs() / image_mean).max_element();
                if of_mean > worst_of_mean.0 {
                    worst_of_mean = (of_mean, format!("at {n:.3}: {got:.4} against {want:.4}"));
                }
                mean += error / test_normals().len() as f32;
                if error > worst.0 {
                    worst = (error, format!("at {n:.3}: {got:.4} against {want:.4}"));
                }
            }
            eprintln!(
                "prefiltered mip {mip} (α {alpha:.2}), {name}: mean {:.2} %, worst {:.2} % {}; \
                 worst |error| {:.2} % of the image's mean radiance {} (mean {image_mean:.4})",
                mean * 100.0,
                worst.0 * 100.0,
                worst.1,
                worst_of_mean.0 * 100.0,
                worst_of_mean.1
            );
            if !(mean < mean_bound && worst.0 < worst_bound) {
                failures.push(format!(
                    "{name}, mip {mip} (α {alpha:.2}): mean {:.2} %, worst {:.2} % {}",
                    mean * 100.0,
                    worst.0 * 100.0,
                    worst.1
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
