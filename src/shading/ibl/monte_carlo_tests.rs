//! The Monte Carlo environment term against values it does not compute: closed forms (the
//! furnace, Phong's and Blinn's normalised lobes, the toon bands, a bright upper half), the
//! brute-force irradiance over every texel (`irradiance.rs`) and the split-sum DFG estimate
//! (`dfg.rs`, its own GGX sampling on a Hammersley set), neither of which shares code with the
//! integrator. Tolerances are stated from each estimate's variance.

use std::f64::consts::PI;

use glam::Vec3;

use super::*;
use crate::scene::environment::{ProceduralSky, ShippedEnvironment, texel_direction};
use crate::scene::{EnvironmentImage, Material, ShadingModel};
use crate::shading::ibl::dfg::dfg_importance_sampled;
use crate::shading::ibl::distribution::EnvironmentDistribution;
use crate::shading::ibl::irradiance::{irradiance_brute_force, test_normals};
use crate::shading::{ShadingContext, SurfaceVertex};

fn image_of(height: u32, radiance: impl Fn(Vec3) -> Vec3) -> EnvironmentImage {
    let width = 2 * height;
    let texels = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .map(|(x, y)| radiance(texel_direction(x, y, width, height)))
        .collect();
    EnvironmentImage::new(width, height, texels).expect("valid")
}

fn material(diffuse: f32, specular: f32, shininess: f32) -> Material {
    Material {
        ambient: Vec3::ZERO,
        diffuse: Vec3::splat(diffuse),
        specular: Vec3::splat(specular),
        shininess,
        ..Material::default()
    }
}

/// The site at the origin with normal `n`, the eye 3 units along `v`.
fn site(n: Vec3) -> SurfaceVertex {
    SurfaceVertex {
        position: Vec3::ZERO,
        normal: n.normalize(),
    }
}

/// The estimate at `site(n)` seen from `v`, with `samples`, `sampling` and `ctx`'s settings.
#[allow(clippy::too_many_arguments)]
fn estimate(
    environment: &EnvironmentDistribution,
    model: ShadingModel,
    n: Vec3,
    v: Vec3,
    m: &Material,
    ctx: ShadingContext,
    options: MonteCarloOptions,
    visibility: &dyn Visibility,
) -> EnvironmentEstimate {
    let ctx = ShadingContext {
        camera_position: 3.0 * v.normalize(),
        ..ctx
    };
    EnvironmentReference {
        environment,
        visibility,
        options,
    }
    .term(model.spec(), site(n), m, &ctx)
    .expect("valid inputs")
}

fn options(samples: u32, sampling: Sampling) -> MonteCarloOptions {
    MonteCarloOptions {
        samples,
        sampling,
        ..MonteCarloOptions::default()
    }
}

fn lambert(
    environment: &EnvironmentDistribution,
    n: Vec3,
    samples: u32,
    sampling: Sampling,
) -> EnvironmentEstimate {
    estimate(
        environment,
        ShadingModel::Lambert,
        n,
        n + Vec3::new(0.1, 0.2, 0.3),
        &material(1.0, 0.0, 1.0),
        ShadingContext::default(),
        options(samples, sampling),
        &AlwaysVisible,
    )
}

#[test]
fn a_white_lambertian_in_a_furnace_reflects_one() {
    let furnace = image_of(32, |_| Vec3::ONE);
    let environment = EnvironmentDistribution::new(&furnace, 0.0, 1.0).expect("valid");
    // Cosine sampling alone: every sample is f/p = (cos/π)/(cos/π) = 1, exactly.
    for n in test_normals() {
        let e = lambert(&environment, n, 64, Sampling::Brdf).total();
        assert!((e - Vec3::ONE).abs().max_element() < 1e-5, "{n}: {e}");
    }
    // MIS, half the N samples each from cos/π and 1/(4π): a sample's value is
    // cos/(cos + ¼) ∈ [0, 0.8] (balance) or, per strategy, in [0, 1] and [0, ½] (power), so
    // by Popoviciu's inequality the estimate's σ ≤ 0.8/√N for independent samples (the
    // lattice only lowers it for this smooth integrand): with N = 2²⁰, 7.8e-4, and 5σ is
    // 3.9e-3, the 1/255. The environment alone: 4·cos⁺, σ = √(5/3)/√N = 1.3e-3.
    let n_samples = 1 << 20;
    for (sampling, sigma) in [
        (Sampling::Mis(Heuristic::Balance), 0.8),
        (Sampling::Mis(Heuristic::Power), 0.8),
        (Sampling::Environment, (5.0f64 / 3.0).sqrt()),
    ] {
        let bound = 5.0 * sigma / f64::from(n_samples).sqrt();
        for n in [Vec3::Y, Vec3::new(0.3, -0.5, 0.8)] {
            let e = lambert(&environment, n, n_samples, sampling);
            let error = f64::from((e.total() - Vec3::ONE).abs().max_element());
            eprintln!("furnace, {sampling:?} at {n}: off by {error:.2e} (bound {bound:.2e})");
            assert!(
                error < bound,
                "{sampling:?} at {n}: {} (bound {bound})",
                e.total()
            );
        }
    }
}

#[test]
fn lambert_under_shipped_environments_is_the_brute_force_irradiance_over_pi() {
    // 2¹⁶ samples per normal (MIS, power heuristic); E(N)/π summed over every texel.
    let samples = 1 << 16;
    let mut worst = (0.0f64, String::new());
    for (which, rotation) in [
        (ShippedEnvironment::Studio, 0.0),
        (ShippedEnvironment::Park, 0.0),
        (ShippedEnvironment::Studio, 30.0),
    ] {
        let image = which.load().expect("shipped").image;
        let environment = EnvironmentDistribution::new(&image, rotation, 1.0).expect("valid");
        for n in test_normals() {
            let want = irradiance_brute_force(&image, rotation, n) / std::f32::consts::PI;
            let got = lambert(&environment, n, samples, Sampling::Mis(Heuristic::Power));
            for (g, w) in got.total().to_array().into_iter().zip(want.to_array()) {
                let error = f64::from((g - w).abs() / w);
                if error > worst.0 {
                    worst = (
                        error,
                        format!("{which:?} turned {rotation}° at {n}: {g} against {w}"),
                    );
                }
            }
        }
    }
    eprintln!(
        "Lambert vs brute force: worst {:.3} %: {}",
        worst.0 * 100.0,
        worst.1
    );
    assert!(
        worst.0 < 0.01,
        "worst {:.3} %: {}",
        worst.0 * 100.0,
        worst.1
    );
}

#[test]
fn cook_torrance_under_a_uniform_environment_is_f0_a_plus_b() {
    let furnace = image_of(32, |_| Vec3::ONE);
    let environment = EnvironmentDistribution::new(&furnace, 0.0, 1.0).expect("valid");
    let f0 = 0.3;
    let mut worst = (0.0f64, String::new());
    for alpha in [0.1, 0.3, 0.6, 1.0] {
        for n_dot_v in [0.2f32, 0.5, 0.8, 1.0] {
            let [a, b] = dfg_importance_sampled(n_dot_v, alpha, 1 << 18);
            let want = f64::from(f0 * a + b);
            let v = Vec3::new((1.0 - n_dot_v * n_dot_v).sqrt(), n_dot_v, 0.0);
            let ctx = ShadingContext {
                roughness: Some(alpha),
                ..ShadingContext::default()
            };
            let e = estimate(
                &environment,
                ShadingModel::CookTorrance,
                Vec3::Y,
                v,
                &material(0.0, f0, 1.0),
                ctx,
                options(1 << 17, Sampling::Mis(Heuristic::Power)),
                &AlwaysVisible,
            );
            assert_eq!(e.diffuse, Vec3::ZERO);
            let error = (f64::from(e.specular.x) - want).abs() / want;
            if error > worst.0 {
                worst = (
                    error,
                    format!("α {alpha}, N·V {n_dot_v}: {} against {want}", e.specular.x),
                );
            }
        }
    }
    eprintln!(
        "Cook–Torrance vs DFG: worst {:.3} %: {}",
        worst.0 * 100.0,
        worst.1
    );
    assert!(
        worst.0 < 5e-3,
        "worst {:.3} %: {}",
        worst.0 * 100.0,
        worst.1
    );
}

#[test]
fn phong_blinn_and_toon_under_a_uniform_environment_are_their_lobes_integrals() {
    // Seen head on (V = N, so R_v = N), radiance 1, Ks = 1:
    // - Phong: (n+2)/(2π) ∫_hemisphere cos^n dω = (n+2)/(n+1) (normalised), 2π/(n+1) (not);
    // - Blinn (H = half of L, θ_h = θ_l/2): ∫ cos^e(θ/2) 2π sin θ dθ over [0, π/2]
    //   = 8π(1 − 2^−(e+2)/2)/(e+2), times (e+8)/(8π) normalised, e = n·k;
    // - the toon spot: Ks over the cone V·R ≥ ½^(1/n): 2π(1 − ½^(1/n));
    // - the toon bands, Kd = 1: Σ_i i/(B−1) · 2π/B / π = 1 for any B.
    let furnace = image_of(32, |_| Vec3::ONE);
    let environment = EnvironmentDistribution::new(&furnace, 0.0, 1.0).expect("valid");
    let samples = 1 << 16;
    let n = Vec3::new(0.2, 1.0, -0.3).normalize();
    let mut worst = (0.0f64, String::new());
    for energy_normalised in [true, false] {
        for shininess in [8.0f32, 64.0, 512.0] {
            let ctx = ShadingContext {
                energy_normalised,
                ..ShadingContext::default()
            };
            let k = f64::from(ctx.blinn_factor);
            let s = f64::from(shininess);
            let e = s * k;
            let cases = [
                (
                    ShadingModel::Phong,
                    if energy_normalised {
                        (s + 2.0) / (s + 1.0)
                    } else {
                        2.0 * PI / (s + 1.0)
                    },
                ),
                (
                    ShadingModel::BlinnPhong,
                    8.0 * PI * (1.0 - 2f64.powf(-(e + 2.0) / 2.0)) / (e + 2.0)
                        * if energy_normalised {
                            (e + 8.0) / (8.0 * PI)
                        } else {
                            1.0
                        },
                ),
                (ShadingModel::Toon, 2.0 * PI * (1.0 - 0.5f64.powf(1.0 / s))),
            ];
            for (model, want) in cases {
                let got = estimate(
                    &environment,
                    model,
                    n,
                    n,
                    &material(0.0, 1.0, shininess),
                    ctx,
                    options(samples, Sampling::Mis(Heuristic::Power)),
                    &AlwaysVisible,
                );
                let g = f64::from(got.specular.x);
                if (g - want).abs() / want > worst.0 {
                    worst = ((g - want).abs() / want, format!("{model:?}, n {shininess}"));
                }
                // 5σ of the estimate, and 0.5 % for the lobes' f32 evaluation near the edge.
                let bound = 5.0 * f64::from(got.specular_sigma.x) + 5e-3 * want;
                assert!(
                    (g - want).abs() < bound,
                    "{model:?}, n {shininess}, normalised {energy_normalised}: {g} against \
                     {want} (σ {})",
                    got.specular_sigma.x
                );
            }
        }
    }
    eprintln!(
        "lobes' integrals: worst {:.3} %: {}",
        worst.0 * 100.0,
        worst.1
    );
    for bands in [2, 3, 4, 7] {
        let ctx = ShadingContext {
            toon_bands: bands,
            ..ShadingContext::default()
        };
        let got = estimate(
            &environment,
            ShadingModel::Toon,
            n,
            n,
            &material(1.0, 0.0, 8.0),
            ctx,
            options(samples, Sampling::Mis(Heuristic::Power)),
            &AlwaysVisible,
        );
        eprintln!("toon, {bands} bands: {}", got.diffuse.x);
        let bound = 5.0 * got.diffuse_sigma.x + 1e-3;
        assert!(
            (got.diffuse.x - 1.0).abs() < bound,
            "{bands} bands: {}",
            got.diffuse.x
        );
    }
}

#[test]
fn mis_and_each_strategy_alone_agree_and_mis_has_the_least_variance_under_a_sun() {
    // The procedural sky (a 2° sun of irradiance ~3 over a dim sky) on a near-mirror
    // Cook–Torrance (α = 0.05) with a diffuse base: BRDF sampling rarely finds the sun, the
    // environment's samples rarely the narrow lobe. The spread is measured over 48 seeds (not
    // the estimator's own σ), the means compared within 5σ.
    let image = ProceduralSky::default().image(256);
    let environment = EnvironmentDistribution::new(&image, 0.0, 1.0).expect("valid");
    let n = Vec3::new(0.3, 1.0, 0.2).normalize();
    let v = Vec3::new(-0.6, 0.5, 0.4).normalize();
    let m = material(0.5, 0.5, 1.0);
    let ctx = ShadingContext {
        roughness: Some(0.05),
        ..ShadingContext::default()
    };
    let runs = 48;
    let stats = |sampling| {
        let values: Vec<f64> = (0..runs)
            .map(|seed| {
                let opts = MonteCarloOptions {
                    seed,
                    ..options(2048, sampling)
                };
                let e = estimate(
                    &environment,
                    ShadingModel::CookTorrance,
                    n,
                    v,
                    &m,
                    ctx,
                    opts,
                    &AlwaysVisible,
                );
                f64::from(e.total().y)
            })
            .collect();
        let mean = values.iter().sum::<f64>() / f64::from(runs as u32);
        let variance =
            values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / f64::from(runs as u32 - 1);
        (mean, variance)
    };
    let (mis_mean, mis_var) = stats(Sampling::Mis(Heuristic::Power));
    let (balance_mean, balance_var) = stats(Sampling::Mis(Heuristic::Balance));
    let (brdf_mean, brdf_var) = stats(Sampling::Brdf);
    let (env_mean, env_var) = stats(Sampling::Environment);
    eprintln!(
        "per-run variance (2048 samples): power {mis_var:.3e}, balance {balance_var:.3e}, \
         BRDF {brdf_var:.3e}, environment {env_var:.3e}; means {mis_mean:.4} {balance_mean:.4} \
         {brdf_mean:.4} {env_mean:.4}"
    );
    let k = f64::from(runs as u32);
    for (name, mean, var) in [
        ("balance", balance_mean, balance_var),
        ("BRDF", brdf_mean, brdf_var),
        ("environment", env_mean, env_var),
    ] {
        let sigma = ((mis_var + var) / k).sqrt();
        assert!(
            (mean - mis_mean).abs() < 5.0 * sigma,
            "{name}: {mean} against MIS {mis_mean} (σ {sigma})"
        );
    }
    assert!(
        mis_var < brdf_var && mis_var < env_var,
        "{mis_var} {brdf_var} {env_var}"
    );
    assert!(balance_var < brdf_var && balance_var < env_var);
}

#[test]
fn a_hook_that_blocks_the_lower_half_gives_the_half_space_result() {
    // Radiance 1 above the horizon only: E = π(1 + n_y)/2, so a white Lambertian reflects
    // (1 + n_y)/2. σ ≤ 0.8/√N as in the furnace (visibility only zeroes samples).
    let furnace = image_of(32, |_| Vec3::ONE);
    let environment = EnvironmentDistribution::new(&furnace, 0.0, 1.0).expect("valid");
    let offset = 1e-3;
    let point_and_normal_origin = |origin: Vec3, direction: Vec3| {
        assert!(origin.length() <= 1.001 * offset, "{origin}");
        direction.y >= 0.0
    };
    let samples = 1 << 16;
    let bound = 5.0 * 0.8 / f64::from(samples).sqrt();
    let mut worst = 0.0f64;
    for n in test_normals() {
        let e = estimate(
            &environment,
            ShadingModel::Lambert,
            n,
            n + Vec3::new(0.1, 0.2, 0.3),
            &material(1.0, 0.0, 1.0),
            ShadingContext::default(),
            MonteCarloOptions {
                ray_offset: offset,
                ..options(samples, Sampling::Mis(Heuristic::Power))
            },
            &point_and_normal_origin,
        );
        let want = (1.0 + f64::from(n.y)) / 2.0;
        worst = worst.max((f64::from(e.total().x) - want).abs());
        assert!(
            (f64::from(e.total().x) - want).abs() < bound,
            "{n}: {} against {want}",
            e.total().x
        );
    }
    eprintln!("half space: worst {worst:.2e} (bound {bound:.2e})");
}

#[test]
fn per_vertex_and_per_face_models_evaluate_at_their_sites() {
    // A bright upper half: a white Lambertian with normal n reflects (1 + n_y)/2.
    let sky = image_of(64, |d| if d.y > 0.0 { Vec3::ONE } else { Vec3::ZERO });
    let environment = EnvironmentDistribution::new(&sky, 0.0, 1.0).expect("valid");
    let vertex = |p: Vec3, n: Vec3| SurfaceVertex {
        position: p,
        normal: n.normalize(),
    };
    let triangle = [
        vertex(Vec3::ZERO, Vec3::new(0.0, 1.0, 0.0)),
        vertex(Vec3::X, Vec3::new(1.0, 0.2, 0.0)),
        vertex(Vec3::Z, Vec3::new(0.0, -0.3, 1.0)),
    ];
    let bary = Vec3::new(0.5, 0.3, 0.2);
    let ctx = ShadingContext {
        camera_position: Vec3::new(0.3, 4.0, 0.2),
        ..ShadingContext::default()
    };
    let reference = EnvironmentReference {
        environment: &environment,
        visibility: &AlwaysVisible,
        options: options(1 << 15, Sampling::Mis(Heuristic::Power)),
    };
    let m = material(1.0, 0.0, 8.0);
    let half_space = |n: Vec3| (1.0 + n.normalize().y) / 2.0;
    let bound = 5.0 * 0.8 / f32::sqrt((1 << 15) as f32);
    // Gouraud: three sites, the vertices' values blended by the weights.
    let gouraud = reference
        .at_pixel(ShadingModel::Gouraud.spec(), &triangle, bary, &m, &ctx)
        .expect("valid");
    assert_eq!(gouraud.sites.len(), 3);
    let want: f32 = triangle
        .iter()
        .zip(bary.to_array())
        .map(|(v, w)| w * half_space(v.normal))
        .sum();
    let (diffuse, _) = gouraud.diffuse_and_specular();
    assert!((diffuse.x - want).abs() < bound, "{diffuse} against {want}");
    // Flat: one site at the centroid with the face normal (here (0, −1, 0) turned to the
    // vertex normals' side: +Y), whatever the weights.
    let flat = reference
        .at_pixel(ShadingModel::Flat.spec(), &triangle, bary, &m, &ctx)
        .expect("valid");
    assert_eq!(flat.sites.len(), 1);
    assert_eq!(flat.sites[0].normal, Vec3::Y);
    assert!((flat.sites[0].point - Vec3::new(1.0, 0.0, 1.0) / 3.0).length() < 1e-6);
    assert!((flat.diffuse_and_specular().0.x - 1.0).abs() < bound);
    // Per fragment: the renormalised interpolated normal.
    let phong = reference
        .at_pixel(ShadingModel::Lambert.spec(), &triangle, bary, &m, &ctx)
        .expect("valid");
    let n: Vec3 = triangle
        .iter()
        .zip(bary.to_array())
        .map(|(v, w)| v.normal * w)
        .sum();
    let got = phong.diffuse_and_specular().0.x;
    assert!((got - half_space(n)).abs() < bound, "{got}");
    eprintln!(
        "sites: Gouraud off by {:.1e}, flat {:.1e}, per fragment {:.1e} (bound {bound:.1e})",
        (diffuse.x - want).abs(),
        (flat.diffuse_and_specular().0.x - 1.0).abs(),
        (got - half_space(n)).abs()
    );
}

#[test]
fn the_same_seed_gives_the_same_estimate_and_another_seed_another() {
    let image = ProceduralSky::default().image(32);
    let environment = EnvironmentDistribution::new(&image, 10.0, 1.0).expect("valid");
    let run = |seed| {
        let opts = MonteCarloOptions {
            seed,
            ..options(256, Sampling::Mis(Heuristic::Power))
        };
        estimate(
            &environment,
            ShadingModel::CookTorrance,
            Vec3::Y,
            Vec3::new(0.2, 1.0, 0.1),
            &material(0.5, 0.5, 32.0),
            ShadingContext::default(),
            opts,
            &AlwaysVisible,
        )
    };
    assert_eq!(run(1), run(1));
    assert_ne!(run(1).total(), run(2).total());
}

#[test]
fn silly_inputs_are_refused_with_a_reason() {
    let image = image_of(8, |_| Vec3::ONE);
    let environment = EnvironmentDistribution::new(&image, 0.0, 1.0).expect("valid");
    let m = material(1.0, 0.0, 1.0);
    let try_with = |samples, n: Vec3, eye: Vec3| {
        let ctx = ShadingContext {
            camera_position: eye,
            ..ShadingContext::default()
        };
        EnvironmentReference {
            environment: &environment,
            visibility: &AlwaysVisible,
            options: options(samples, Sampling::Brdf),
        }
        .term(
            ShadingModel::Lambert.spec(),
            SurfaceVertex {
                position: Vec3::ZERO,
                normal: n,
            },
            &m,
            &ctx,
        )
        .map(|_| ())
    };
    assert_eq!(
        try_with(0, Vec3::Y, Vec3::Y),
        Err(MonteCarloError::NoSamples)
    );
    let over = try_with(MAX_SAMPLES + 1, Vec3::Y, Vec3::Y).expect_err("over");
    assert!(over.to_string().contains("over the budget"), "{over}");
    let long = try_with(4, Vec3::new(0.0, 2.0, 0.0), Vec3::Y).expect_err("not unit");
    assert!(long.to_string().contains("normalise it first"), "{long}");
    let eye = try_with(4, Vec3::Y, Vec3::ZERO).expect_err("eye");
    assert!(
        eye.to_string().contains("the eye is at the shaded point"),
        "{eye}"
    );
    let nan = try_with(4, Vec3::new(f32::NAN, 1.0, 0.0), Vec3::Y).expect_err("nan");
    assert!(nan.to_string().contains("not finite"), "{nan}");
    assert_eq!(try_with(4, Vec3::Y, Vec3::Y), Ok(()));
}
