use std::f32::consts::PI;

use glam::{Vec2, Vec3};

use super::*;

const K: u32 = SAMPLED_SPECULAR_SAMPLES;

fn uniform_source(read: &dyn Fn(Vec3, f32) -> Vec3) -> SampledSource<'_> {
    SampledSource {
        read,
        texel_solid_angle: source_texel_solid_angle(64),
        last_mip: 6.0,
    }
}

fn unit(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::new(x, y, z).normalize()
}

#[test]
fn the_frame_is_orthonormal_and_right_handed_at_every_normal() {
    for n in [
        Vec3::Z,
        -Vec3::Z,
        Vec3::X,
        Vec3::Y,
        unit(0.3, -0.5, 0.8),
        unit(-0.2, 0.1, -0.97),
        unit(1e-4, 0.0, -1.0),
    ] {
        let (t, b) = tangent_frame(n);
        for (what, got) in [
            ("|t|", t.length() - 1.0),
            ("|b|", b.length() - 1.0),
            ("t·n", t.dot(n)),
            ("b·n", b.dot(n)),
            ("t·b", t.dot(b)),
            ("t×b − n", (t.cross(b) - n).length()),
        ] {
            assert!(got.abs() < 1e-5, "n = {n}: {what} = {got}");
        }
    }
}

#[test]
fn the_points_are_hammersleys() {
    assert_eq!(sample_point(0, 64), Vec2::new(0.5 / 64.0, 0.0));
    assert_eq!(sample_point(1, 64), Vec2::new(1.5 / 64.0, 0.5));
    assert_eq!(sample_point(2, 64).y, 0.25);
    assert_eq!(sample_point(3, 64).y, 0.75);
    assert_eq!(sample_point(5, 64).y, 0.625);
}

#[test]
fn a_sample_reads_the_mip_whose_texels_are_its_share_of_the_lobe() {
    let omega = source_texel_solid_angle(128);
    assert!((omega - 4.0 * PI / (6.0 * 128.0 * 128.0)).abs() < 1e-9);
    // A share of one texel reads mip 0; four texels (a mip-1 texel) mip 1; 64, mip 3.
    for (texels, mip) in [(1.0, 0.0), (4.0, 1.0), (64.0, 3.0)] {
        let pdf = 1.0 / (K as f32 * texels * omega);
        let got = footprint_mip(pdf, K, omega, 7.0);
        assert!((got - mip).abs() < 1e-4, "{texels} texels: mip {got}");
    }
    // Clamped to the chain.
    assert_eq!(footprint_mip(1e9, K, omega, 7.0), 0.0);
    assert_eq!(footprint_mip(1e-9, K, omega, 7.0), 7.0);
}

#[test]
fn under_a_uniform_environment_ggx_gives_its_mean_and_phong_and_blinn_their_energy() {
    let one = |_: Vec3, _: f32| Vec3::ONE;
    let source = uniform_source(&one);
    // GGX's estimate is a mean: exactly the radiance, at any N and V, even at grazing.
    for (n, v, alpha) in [
        (Vec3::Z, Vec3::Z, 0.1),
        (Vec3::Z, unit(0.8, 0.0, 0.6), 0.5),
        (unit(0.2, 0.3, 0.9), unit(-0.9, 0.1, 0.1), 1.0),
    ] {
        let got = sampled_specular(SampledLobe::Ggx { alpha }, n, v, &source).radiance;
        assert!((got - Vec3::ONE).abs().max_element() < 1e-5, "{got}");
    }
    // Phong at V = N: every sample is above the surface, so the estimate is the lobe's
    // energy 2π/(n+1) times its normalisation, (n+2)/(n+1) normalised.
    for exponent in [8.0, 64.0, 512.0] {
        let normalisation = (exponent + 2.0) / (2.0 * PI);
        let lobe = SampledLobe::Phong {
            exponent,
            normalisation,
        };
        let got = sampled_specular(lobe, Vec3::Z, Vec3::Z, &source).radiance.x;
        let want = (exponent + 2.0) / (exponent + 1.0);
        assert!(
            (got - want).abs() < 1e-5,
            "n = {exponent}: {got} against {want}"
        );
    }
    // Blinn at V = N: ∫ (N·H)^e dω_L over the hemisphere, with dω_L = 4·(V·H)·dω_H and L
    // above the surface while θ_H < 45°, is 8π·(1 − cos(45°)^(e+2)) / (e+2).
    for exponent in [8.0, 64.0, 512.0] {
        let lobe = SampledLobe::Blinn {
            exponent,
            normalisation: 1.0,
        };
        let got = sampled_specular(lobe, Vec3::Z, Vec3::Z, &source).radiance.x;
        let want = 8.0 * PI * (1.0 - 0.5f32.sqrt().powf(exponent + 2.0)) / (exponent + 2.0);
        assert!(
            (got / want - 1.0).abs() < 5e-3,
            "e = {exponent}: {got} against {want}"
        );
    }
}

/// ∫ D·G / (4·N·V) dω_L over the hemisphere (F = 1), by a midpoint quadrature in (θ_L, φ_L),
/// N = +Z: the DFG table's A + B.
fn ggx_energy_quadrature(v: Vec3, alpha: f32) -> f64 {
    let (steps_theta, steps_phi) = (600, 600);
    let a2 = f64::from(alpha * alpha);
    let k = f64::from(alpha) * 0.5;
    let n_dot_v = f64::from(v.z);
    let mut sum = 0.0;
    for i in 0..steps_theta {
        let theta = (i as f64 + 0.5) / steps_theta as f64 * std::f64::consts::FRAC_PI_2;
        for j in 0..steps_phi {
            let phi = (j as f64 + 0.5) / steps_phi as f64 * std::f64::consts::TAU;
            let l = glam::DVec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            );
            let h = (l + v.as_dvec3()).normalize();
            let t = h.z * h.z * (a2 - 1.0) + 1.0;
            let d = a2 / (std::f64::consts::PI * t * t);
            let g = l.z / (l.z * (1.0 - k) + k) * (n_dot_v / (n_dot_v * (1.0 - k) + k));
            sum += d * g / (4.0 * n_dot_v) * theta.sin();
        }
    }
    sum * std::f64::consts::FRAC_PI_2 / steps_theta as f64 * std::f64::consts::TAU
        / steps_phi as f64
}

#[test]
fn a_ggx_samples_weight_is_the_lobe_over_its_pdf() {
    // Σ w / K estimates ∫ f·(N·L)/F dω_L: the weights are f·cos/pdf only if this holds. With
    // 16 384 points the set's own error is well under the bound; the pixel's 64 are 1–6 % off.
    let many = 16_384;
    for (n_dot_v, alpha) in [(0.9f32, 0.3f32), (0.5, 0.6), (0.2, 1.0)] {
        let v = Vec3::new((1.0 - n_dot_v * n_dot_v).sqrt(), 0.0, n_dot_v);
        let lobe = SampledLobe::Ggx { alpha };
        let estimate: f32 = (0..many)
            .filter_map(|i| lobe_sample(lobe, Vec3::Z, v, sample_point(i, many)))
            .map(|s| s.weight)
            .sum::<f32>()
            / many as f32;
        let want = ggx_energy_quadrature(v, alpha) as f32;
        assert!(
            (estimate / want - 1.0).abs() < 5e-3,
            "N·V {n_dot_v}, α {alpha}: {estimate} against {want}"
        );
    }
}

#[test]
fn the_samples_lean_where_the_lobe_does() {
    // At grazing the GGX samples' mean direction lies between R and N, as the true lobe's.
    let v = unit(0.9, 0.0, 0.2);
    let r = Vec3::new(-v.x, -v.y, v.z);
    let lobe = SampledLobe::Ggx { alpha: 0.6 };
    let mean: Vec3 = (0..K)
        .filter_map(|i| lobe_sample(lobe, Vec3::Z, v, sample_point(i, K)))
        .map(|s| s.l * s.weight)
        .sum::<Vec3>()
        .normalize();
    assert!(
        mean.z > r.z + 0.1 && mean.x < 0.0,
        "mean {mean}, R {r}: not between R and N"
    );
    // No sample below the surface is returned.
    for i in 0..K {
        if let Some(s) = lobe_sample(lobe, Vec3::Z, v, sample_point(i, K)) {
            assert!(s.l.z > 0.0 && s.pdf > 0.0 && s.weight > 0.0, "{s:?}");
        }
    }
}
