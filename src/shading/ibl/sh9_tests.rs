//! SH9 and the brute-force irradiance against values that neither computes: hand-integrated
//! SH coefficients of a polynomial environment, a texel-exact projection (each basis function
//! integrated analytically over each texel's rectangle in (cos θ, φ)), and closed-form
//! irradiance of a furnace, a bright upper hemisphere and a linear gradient.

use std::f64::consts::PI;

use glam::Vec3;

use super::*;
use crate::scene::EnvironmentImage;
use crate::scene::environment::{ShippedEnvironment, texel_direction};
use crate::shading::ibl::irradiance::{irradiance_brute_force, test_normals};

fn image_of(height: u32, radiance: impl Fn(Vec3) -> Vec3) -> EnvironmentImage {
    let width = 2 * height;
    let texels = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .map(|(x, y)| radiance(texel_direction(x, y, width, height)))
        .collect();
    EnvironmentImage::new(width, height, texels).expect("valid")
}

/// 3 + 0.5x − 0.3y + 0.8z + 0.4xy + 0.6yz + 0.7xz + 0.25(x² − y²) − 0.2z²: positive everywhere.
fn polynomial(d: Vec3) -> f32 {
    let (x, y, z) = (d.x, d.y, d.z);
    3.0 + 0.5 * x - 0.3 * y
        + 0.8 * z
        + 0.4 * x * y
        + 0.6 * y * z
        + 0.7 * x * z
        + 0.25 * (x * x - y * y)
        - 0.2 * z * z
}

/// Its coefficients, integrated by hand with ∫x² dω = 4π/3, ∫x²y² dω = 4π/15, ∫x⁴ dω = 4π/5.
fn polynomial_coefficients() -> [f64; 9] {
    let f = 4.0 * PI;
    let (c0, c1, c2, c3, c4) = (0.282_095, 0.488_603, 1.092_548, 0.315_392, 0.546_274);
    [
        c0 * (3.0 * f - 0.2 * f / 3.0),
        c1 * -0.3 * f / 3.0,
        c1 * 0.8 * f / 3.0,
        c1 * 0.5 * f / 3.0,
        c2 * 0.4 * f / 15.0,
        c2 * 0.6 * f / 15.0,
        // (3z² − 1)·(−0.2z²): −0.2·(3·4π/5 − 4π/3).
        c3 * -0.2 * f * (3.0 / 5.0 - 1.0 / 3.0),
        c2 * 0.7 * f / 15.0,
        // (x² − y²)·0.25(x² − y²): 0.25·(2·4π/5 − 2·4π/15).
        c4 * 0.25 * f * (2.0 / 5.0 - 2.0 / 15.0),
    ]
}

#[test]
fn a_polynomial_environments_coefficients_are_the_hand_integrated_ones() {
    let image = image_of(256, |d| Vec3::new(1.0, 0.5, 2.0) * polynomial(d));
    let sh = Sh9::project(&image, 0.0);
    let want = polynomial_coefficients();
    for (i, (got, want)) in sh.coefficients.iter().zip(want).enumerate() {
        for (channel, scale) in [(got.x, 1.0), (got.y, 0.5), (got.z, 2.0)] {
            let want = want * scale;
            let error = (f64::from(channel) - want).abs() / want.abs();
            assert!(
                error < 1e-3,
                "coefficient {i}: {channel} against {want} ({error:.2e})"
            );
        }
    }
}

/// ∫ over a texel's rectangle of each basis function, analytically, with μ = cos θ:
/// x = s·sin φ, y = μ, z = −s·cos φ, s = √(1 − μ²), dω = dμ dφ.
fn texel_exact_basis(x: u32, y: u32, width: u32, height: u32) -> [f64; 9] {
    let theta = |j: u32| PI * f64::from(j) / f64::from(height);
    let phi = |i: u32| 2.0 * PI * (f64::from(i) / f64::from(width) - 0.5);
    let (m0, m1) = (theta(y + 1).cos(), theta(y).cos()); // μ from m0 up to m1
    let (p0, p1) = (phi(x), phi(x + 1));
    let mu = |f: fn(f64) -> f64| f(m1) - f(m0);
    let ph = |f: fn(f64) -> f64| f(p1) - f(p0);
    let i0 = m1 - m0;
    let i_s = mu(|m| {
        let s = (1.0 - m * m).max(0.0).sqrt();
        0.5 * (m * s + m.clamp(-1.0, 1.0).asin())
    });
    let i_mu = mu(|m| m * m / 2.0);
    let i_mus = mu(|m| -(1.0 - m * m).max(0.0).powf(1.5) / 3.0);
    let i_s2 = mu(|m| m - m * m * m / 3.0);
    let i_mu2 = mu(|m| m * m * m / 3.0);
    let dphi = p1 - p0;
    let p_s = ph(|p| -p.cos());
    let p_c = ph(f64::sin);
    let p_ss = ph(|p| p / 2.0 - (2.0 * p).sin() / 4.0);
    let p_cc = ph(|p| p / 2.0 + (2.0 * p).sin() / 4.0);
    let p_sc = ph(|p| p.sin().powi(2) / 2.0);
    let (c0, c1, c2, c3, c4) = (0.282_095, 0.488_603, 1.092_548, 0.315_392, 0.546_274);
    [
        c0 * i0 * dphi,
        c1 * i_mu * dphi,
        c1 * -i_s * p_c,
        c1 * i_s * p_s,
        c2 * i_mus * p_s,
        c2 * -i_mus * p_c,
        c3 * (3.0 * i_s2 * p_cc - i0 * dphi),
        c2 * -i_s2 * p_sc,
        c4 * (i_s2 * p_ss - i_mu2 * dphi),
    ]
}

#[test]
fn the_coefficients_of_a_shipped_environment_equal_a_texel_exact_projection() {
    let image = ShippedEnvironment::Studio.load().expect("studio").image;
    let sh = Sh9::project(&image, 0.0);
    let mut exact = [[0f64; 3]; 9];
    for y in 0..image.height {
        for x in 0..image.width {
            let l = image.texel(x, y);
            for (e, b) in exact
                .iter_mut()
                .zip(texel_exact_basis(x, y, image.width, image.height))
            {
                e[0] += f64::from(l.x) * b;
                e[1] += f64::from(l.y) * b;
                e[2] += f64::from(l.z) * b;
            }
        }
    }
    let scale = exact[0].iter().cloned().fold(0.0, f64::max);
    for (i, (got, want)) in sh.coefficients.iter().zip(exact).enumerate() {
        for (g, w) in got.to_array().into_iter().zip(want) {
            let error = (f64::from(g) - w).abs() / w.abs().max(0.01 * scale);
            assert!(
                error < 1e-3,
                "coefficient {i}: {g} against {w} ({error:.2e})"
            );
        }
    }
}

#[test]
fn a_furnace_gives_pi_at_every_normal_by_both_methods() {
    let image = image_of(128, |_| Vec3::ONE);
    let sh = Sh9::project(&image, 0.0);
    for n in test_normals() {
        for (method, e) in [
            ("SH9", sh.irradiance(n)),
            ("brute force", irradiance_brute_force(&image, 0.0, n)),
        ] {
            let error = (f64::from(e.max_element()) - PI)
                .abs()
                .max((f64::from(e.min_element()) - PI).abs());
            assert!(error < 1e-3 * PI, "{method} at {n}: {e}");
        }
    }
}

#[test]
fn the_brute_force_irradiance_is_the_closed_form_at_26_normals() {
    // A bright upper hemisphere: E = π(1 + n_y)/2 (the sky's view factor).
    let sky = image_of(128, |d| if d.y > 0.0 { Vec3::ONE } else { Vec3::ZERO });
    // A linear gradient 1 + ½ a·ω: E = π + (π/3) a·n.
    let a = Vec3::new(1.0, 2.0, 3.0).normalize();
    let gradient = image_of(128, |d| Vec3::splat(1.0 + 0.5 * a.dot(d)));
    for n in test_normals() {
        let e = irradiance_brute_force(&sky, 0.0, n).x as f64;
        let want = PI * (1.0 + f64::from(n.y)) / 2.0;
        assert!(
            (e - want).abs() < 1e-3 * PI,
            "sky at {n}: {e} against {want}"
        );
        let e = irradiance_brute_force(&gradient, 0.0, n).x as f64;
        let want = PI + PI / 3.0 * f64::from(a.dot(n));
        assert!(
            (e - want).abs() < 1e-3 * want,
            "gradient at {n}: {e} against {want}"
        );
    }
}

#[test]
fn turning_the_environment_turns_its_irradiance() {
    let image = ShippedEnvironment::Sunset.load().expect("sunset").image;
    let (turned, plain) = (Sh9::project(&image, 90.0), Sh9::project(&image, 0.0));
    for n in [Vec3::X, Vec3::new(0.3, 0.5, -0.8).normalize()] {
        // What faced n before the turn faces rotate_y(n, 90°) after it.
        let m = super::rotate_y(n, 90.0);
        for (a, b) in [
            (turned.irradiance(m), plain.irradiance(n)),
            (
                irradiance_brute_force(&image, 90.0, m),
                irradiance_brute_force(&image, 0.0, n),
            ),
        ] {
            assert!(
                (a - b).abs().max_element() < 1e-3 * b.max_element(),
                "{a} {b}"
            );
        }
    }
}

#[test]
fn the_procedural_suns_irradiance_is_what_it_was_set_to() {
    use crate::scene::environment::ProceduralSky;
    let sky = ProceduralSky::default();
    let no_sun = ProceduralSky {
        sun_irradiance: Vec3::ZERO,
        ..sky
    };
    let n = sky.sun_direction();
    let sun = irradiance_brute_force(&sky.image(256), 0.0, n)
        - irradiance_brute_force(&no_sun.image(256), 0.0, n);
    // The disc is drawn by 4×4 subsamples per texel (about 25 texels): its area is right to
    // about 1 %; the cosine across it falls by only 1 − cos 2° = 0.06 %.
    assert!(
        (sun - sky.sun_irradiance).abs().max_element() < 0.02 * sky.sun_irradiance.max_element(),
        "{sun}"
    );
}
