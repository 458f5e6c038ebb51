use std::f32::consts::PI;

use glam::{Vec2, Vec3};

use super::*;
use crate::shading::ShadingModel;

/// Uniform maps: radiance 1 everywhere (E = π, prefiltered and lobe averages 1) and a DFG
/// table of (A, B) = (0.5, 0.25) at every entry.
fn uniform() -> SplitSumMaps {
    SplitSumMaps {
        irradiance: CubeImage::from_fn(4, 1, |_, _, _, _| Vec3::splat(PI)),
        prefiltered: CubeImage::from_fn(16, 5, |_, _, _, _| Vec3::ONE),
        lobe: CubeImage::from_fn(16, 7, |_, _, _, _| Vec3::ONE),
        dfg: Dfg::new(4, vec![Vec2::new(0.5, 0.25); 16]).expect("a table"),
        lobe_top_exponent: 2048.0,
        source: CubeImage::from_fn(16, 5, |_, _, _, _| Vec3::ONE),
    }
}

fn material() -> Material {
    Material {
        diffuse: Vec3::new(0.8, 0.5, 0.2),
        specular: Vec3::new(0.9, 0.6, 0.04),
        shininess: 64.0,
        ..Material::default()
    }
}

const LOOK: Lookup = Lookup {
    intensity: 2.0,
    rotation_deg: 30.0,
    specular: SpecularMethod::Prefiltered,
};

/// The terms at the point (0, 0, 1) with normal +Z, the eye at `eye`.
fn terms_at(
    maps: &SplitSumMaps,
    lobe: EnvironmentLobe,
    eye: Vec3,
    ctx: ShadingContext,
) -> SplitSumTerms {
    let ctx = ShadingContext {
        camera_position: eye,
        ..ctx
    };
    maps.terms(&LOOK, lobe, Vec3::Z, Vec3::Z, &material(), &ctx)
}

#[test]
fn under_a_uniform_environment_each_term_is_its_lobes_closed_form() {
    let maps = uniform();
    let (kd, ks) = (material().diffuse, material().specular);
    let eye = Vec3::new(0.3, 0.2, 3.0);
    let plain = ShadingContext::default();
    let normalised = ShadingContext {
        energy_normalised: true,
        ..plain
    };
    let close = |got: Vec3, want: Vec3, what: &str| {
        assert!(
            (got - want).abs().max_element() < 1e-5,
            "{what}: {got} against {want}"
        );
    };
    // Kd · (intensity · π) / π.
    let lambert = terms_at(&maps, EnvironmentLobe::None, eye, plain);
    close(lambert.diffuse, 2.0 * kd, "diffuse");
    close(lambert.specular, Vec3::ZERO, "no lobe");
    // intensity · (Ks·A + B).
    let ct = terms_at(&maps, EnvironmentLobe::Microfacet, eye, plain);
    close(
        ct.specular,
        2.0 * (ks * 0.5 + Vec3::splat(0.25)),
        "the split sum",
    );
    // Phong: intensity · Ks · 2π/(n+1), normalised (n+2)/(n+1).
    let n = 64.0;
    let phong = terms_at(&maps, EnvironmentLobe::Phong, eye, plain);
    close(phong.specular, 2.0 * ks * 2.0 * PI / (n + 1.0), "Phong");
    let phong = terms_at(&maps, EnvironmentLobe::Phong, eye, normalised);
    close(
        phong.specular,
        2.0 * ks * (n + 2.0) / (n + 1.0),
        "Phong, normalised",
    );
    // Blinn with k = 4 (the default): e = 256, Blinn's energy 8π·N·V/(e+2), normalised
    // N·V·(e+8)/(e+2).
    let e = n * plain.blinn_factor;
    assert_eq!(e, 256.0);
    let n_dot_v = (eye - Vec3::Z).normalize().z;
    let blinn = terms_at(&maps, EnvironmentLobe::Blinn, eye, plain);
    close(
        blinn.specular,
        2.0 * ks * 8.0 * PI * n_dot_v / (e + 2.0),
        "Blinn",
    );
    let blinn = terms_at(&maps, EnvironmentLobe::Blinn, eye, normalised);
    close(
        blinn.specular,
        2.0 * ks * n_dot_v * (e + 8.0) / (e + 2.0),
        "Blinn, normalised",
    );
    // With Fresnel: Schlick at N·V instead of Ks.
    let f = ks + (Vec3::ONE - ks) * (1.0 - n_dot_v).powi(5);
    let fresnel = terms_at(&maps, EnvironmentLobe::BlinnFresnel, eye, normalised);
    close(
        fresnel.specular,
        2.0 * f * n_dot_v * (e + 8.0) / (e + 2.0),
        "Blinn + Fresnel",
    );
    // The toon spot: its cone's solid angle 2π(1 − ½^(1/n)).
    let toon = terms_at(&maps, EnvironmentLobe::ToonSpot, eye, plain);
    let cone = 2.0 * PI * (1.0 - 0.5f32.powf(1.0 / n));
    close(toon.specular, 2.0 * ks * cone, "toon");
}

#[test]
fn the_split_sum_is_zero_with_the_eye_below_the_surface() {
    let maps = uniform();
    let below = terms_at(
        &maps,
        EnvironmentLobe::Microfacet,
        Vec3::new(0.0, 0.0, -2.0),
        ShadingContext::default(),
    );
    assert_eq!(below.specular, Vec3::ZERO);
}

/// A cube whose every texel of face f holds (f, m, 0) at mip m: which face and mip was read.
fn labelled(side: u32, mips: u32) -> CubeImage {
    CubeImage::from_fn(side, mips, |m, f, _, _| Vec3::new(f as f32, m as f32, 0.0))
}

#[test]
fn lookups_turn_by_minus_the_rotation_and_pick_the_mip_the_shader_does() {
    let maps = SplitSumMaps {
        irradiance: labelled(4, 1),
        prefiltered: labelled(32, 6),
        lobe: labelled(128, 7),
        ..uniform()
    };
    let turn = |deg: f32| Lookup {
        intensity: 1.0,
        rotation_deg: deg,
        specular: SpecularMethod::Prefiltered,
    };
    // Turned by 90° the image's +Z shows at world +X (rotate_y: +X goes to −Z), and its −X at
    // world +Z: the lookup at +X reads face 4, at +Z face 1.
    assert_eq!(maps.irradiance_at(&turn(90.0), Vec3::X).x, 4.0);
    assert_eq!(maps.irradiance_at(&turn(90.0), Vec3::Z).x, 1.0);
    assert_eq!(maps.irradiance_at(&turn(0.0), Vec3::X).x, 0.0);
    // By −90° world +X reads −Z (face 5).
    assert_eq!(maps.irradiance_at(&turn(-90.0), Vec3::X).x, 5.0);
    // Prefiltered mip √α·5: α = 0.36 is mip 3, α = 0.6 mip 3.873; α above 1 is the last.
    let d = Vec3::new(0.1, 0.2, 1.0);
    assert!((maps.prefiltered_at(&turn(0.0), d, 0.36).y - 3.0).abs() < 1e-5);
    let between = maps.prefiltered_at(&turn(0.0), d, 0.6).y;
    assert!((between - 5.0 * 0.6f32.sqrt()).abs() < 1e-4, "{between}");
    assert_eq!(maps.prefiltered_at(&turn(0.0), d, 3.0).y, 5.0);
    // Lobe mip (11 − log2 n)/2: n = 2048 → 0, 128 → 2, 8 → 4, 1 → 5.5, 0.01 → clamped to 6.
    for (n, mip) in [
        (2048.0, 0.0),
        (128.0, 2.0),
        (8.0, 4.0),
        (1.0, 5.5),
        (0.01, 6.0),
        (1e5, 0.0),
    ] {
        let got = maps.lobe_at(&turn(0.0), d, n).y;
        assert!(
            (got - mip).abs() < 1e-4,
            "n = {n}: mip {got}, expected {mip}"
        );
    }
}

#[test]
fn every_models_lobe_has_an_environment_term() {
    for model in ShadingModel::ALL {
        assert!(
            EnvironmentLobe::of(model.spec().lobe).is_some(),
            "{}: its lobe {} has no environment term here",
            model.name(),
            model.spec().lobe.name
        );
    }
    assert_eq!(
        EnvironmentLobe::of(ShadingModel::CookTorrance.spec().lobe),
        Some(EnvironmentLobe::Microfacet)
    );
}

/// A midpoint quadrature of Blinn's lobe `(N·H)^e` over the light directions above the
/// surface, in polar coordinates about R (the lobe's peak), N = +Z and V in the XZ plane at
/// `n_dot_v`: calls `visit(w, along, across)` with each cell's weight (lobe × solid angle) and
/// its angular offsets from R in the plane of incidence and across it.
fn blinn_lobe_quadrature(e: f32, n_dot_v: f32, mut visit: impl FnMut(f64, f64, f64)) {
    let n = Vec3::Z;
    let v = Vec3::new((1.0 - n_dot_v * n_dot_v).sqrt(), 0.0, n_dot_v);
    let r = 2.0 * n_dot_v * n - v;
    // t in the plane of incidence (that of N, V and R), b across it.
    let t = r.cross(Vec3::Y).normalize();
    let b = r.cross(t);
    let theta_max = (14.0 / e.sqrt()).min(PI);
    let (rings, spokes) = (600, 600);
    let (d_theta, d_phi) = (theta_max / rings as f32, 2.0 * PI / spokes as f32);
    for i in 0..rings {
        let theta = (i as f32 + 0.5) * d_theta;
        for j in 0..spokes {
            let phi = (j as f32 + 0.5) * d_phi;
            let l = theta.cos() * r + theta.sin() * (phi.cos() * t + phi.sin() * b);
            if l.z <= 0.0 {
                continue;
            }
            let h = (l + v).normalize();
            let w = f64::from(h.z.max(0.0)).powf(f64::from(e))
                * f64::from(theta.sin() * d_theta * d_phi);
            visit(
                w,
                f64::from(theta * phi.cos()),
                f64::from(theta * phi.sin()),
            );
        }
    }
}

/// Blinn's lobe integrated over the light directions above the surface, `∫(N·H)^e dω_L`, by
/// [`blinn_lobe_quadrature`], against
/// [`blinn_energy`]'s `8π·N·V/(e+2)`: the formula is exact at V = N and, for a narrow lobe,
/// close elsewhere until the horizon cuts it (grazing, low exponents).
#[test]
fn blinns_environment_energy_is_its_lobes_integral_over_light_directions() {
    let integral = |e: f32, n_dot_v: f32| -> f64 {
        let mut sum = 0.0f64;
        blinn_lobe_quadrature(e, n_dot_v, |w, _, _| sum += w);
        sum
    };
    for (e, n_dot_v, tolerance) in [
        (32.0, 1.0, 0.01),
        (32.0, 0.7, 0.03),
        (256.0, 1.0, 0.01),
        (256.0, 0.7, 0.02),
        (256.0, 0.4, 0.03),
        (2048.0, 1.0, 0.01),
        (2048.0, 0.4, 0.02),
        (2048.0, 0.2, 0.03),
    ] {
        let exact = integral(e, n_dot_v);
        let formula = f64::from(blinn_energy(e, n_dot_v, false));
        let before = 8.0 * std::f64::consts::PI / (f64::from(e) + 4.0);
        eprintln!(
            "e {e}, N·V {n_dot_v}: ∫ {exact:.5}, 8π·N·V/(e+2) {formula:.5} \
             ({:+.2} %), the N·V-free 8π/(e+4) {before:.5}",
            100.0 * (formula / exact - 1.0)
        );
        assert!(
            (formula / exact - 1.0).abs() <= tolerance,
            "e {e}, N·V {n_dot_v}: {formula} against the integral {exact}"
        );
    }
}

/// Blinn's lobe over light directions, measured by [`blinn_lobe_quadrature`]: its angular
/// variance in the plane of incidence and across it, each read as the Phong exponent of that
/// width (cos^n ≈ exp(−n·θ²/2): variance 1/n per axis). The in-plane one is the classic e/4,
/// the one across e/(4·(N·V)²), and [`blinn_lookup_exponent`] is their geometric mean, the
/// round lobe of the same solid angle.
#[test]
fn blinns_lookup_exponent_is_the_round_lobe_of_its_widths() {
    let widths = |e: f32, n_dot_v: f32| -> (f64, f64) {
        let (mut sum, mut along, mut across) = (0.0f64, 0.0f64, 0.0f64);
        blinn_lobe_quadrature(e, n_dot_v, |w, x, y| {
            sum += w;
            along += w * x * x;
            across += w * y * y;
        });
        (sum / along, sum / across)
    };
    for (e, n_dot_v) in [(256.0, 1.0), (256.0, 0.7), (2048.0, 0.7), (2048.0, 0.4)] {
        let (along, across) = widths(e, n_dot_v);
        let round = (along * across).sqrt();
        let lookup = f64::from(blinn_lookup_exponent(e, n_dot_v));
        let expected_across = f64::from(e) / (4.0 * f64::from(n_dot_v).powi(2));
        eprintln!(
            "e {e}, N·V {n_dot_v}: in plane n {along:.1} (e/4 {}), across {across:.1} \
             (e/(4·(N·V)²) {expected_across:.1}), round {round:.1}, looked up {lookup:.1}",
            e / 4.0
        );
        assert!(
            (along / f64::from(e / 4.0) - 1.0).abs() < 0.04,
            "e {e}, N·V {n_dot_v}: in plane {along}"
        );
        assert!(
            (across / expected_across - 1.0).abs() < 0.04,
            "e {e}, N·V {n_dot_v}: across {across}"
        );
        assert!(
            (lookup / round - 1.0).abs() < 0.04,
            "e {e}, N·V {n_dot_v}: looked up at {lookup}, the round lobe {round}"
        );
    }
}
