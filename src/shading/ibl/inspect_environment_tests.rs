//! The inspector's environment numbers against values they do not compute: the furnace's
//! closed forms (E = π, every filter's average 1), the DFG integral by a midpoint quadrature
//! written here, and docs/environments.md's measured SH9 error on the studio.

use std::f64::consts::PI;

use glam::Vec3;

use super::*;
use crate::scene::environment::{ShippedEnvironment, SpecularMethod};
use crate::scene::{RenderSettings, ShadingModel};
use crate::shading::SurfaceVertex;
use crate::shading::ibl::sampled_lobe::SAMPLED_SPECULAR_SAMPLES;

fn uniform(height: u32) -> EnvironmentImage {
    let width = 2 * height;
    EnvironmentImage::new(width, height, vec![Vec3::ONE; (width * height) as usize]).expect("valid")
}

/// The renderer's chains for a 512-wide image (`MapSizes::of` with the default settings: 6
/// prefiltered mips; the lobe cube's 2048 / 4^m over 7 mips), written out.
const CHAINS: ChainShape = ChainShape {
    prefiltered_mips: 6,
    lobe_top_exponent: 2048.0,
    lobe_mips: 7,
    source_side: 128,
};

fn prepared(image: EnvironmentImage, rotation_deg: f32) -> PreparedEnvironment {
    PreparedEnvironment {
        sh9: Sh9::project(&image, rotation_deg),
        image: Arc::new(image),
        rotation_deg,
    }
}

/// A flat triangle around the origin with normal `n`, seen from `eye`.
fn triangle(n: Vec3) -> Triangle {
    let n = n.normalize();
    let t = n.any_orthonormal_vector();
    let b = n.cross(t);
    [t, b, -t - b].map(|p| SurfaceVertex {
        position: 0.1 * p,
        normal: n,
    })
}

struct Case {
    model: ShadingModel,
    material: Material,
    roughness: Option<f32>,
    n: Vec3,
    eye: Vec3,
    settings: EnvironmentSettings,
}

fn inspect(environment: &PreparedEnvironment, case: &Case) -> EnvironmentInspection {
    let render = RenderSettings {
        model: case.model,
        ..RenderSettings::default()
    };
    let ctx = ShadingContext {
        roughness: case.roughness,
        ..ShadingContext::new(&[], case.eye, &render)
    };
    let triangle = triangle(case.n);
    let input = InspectInput {
        spec: case.model.spec(),
        triangle: &triangle,
        bary: Vec3::splat(1.0 / 3.0),
        material: &case.material,
        ctx: &ctx,
        settings: &case.settings,
        chains: CHAINS,
    };
    inspect_environment(environment, &input).expect("valid inputs")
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

fn on(source: EnvironmentSource) -> EnvironmentSettings {
    EnvironmentSettings {
        source,
        ..EnvironmentSettings::default()
    }
}

/// The largest of the channels' relative errors against `want`.
fn relative(got: Vec3, want: f64) -> f64 {
    got.to_array()
        .into_iter()
        .map(|c| (f64::from(c) - want).abs() / want)
        .fold(0.0, f64::max)
}

/// (A, B) at (N·V, α) for the app's GGX (D, Smith–Schlick G with k = α/2, Schlick's F) by a
/// midpoint rule over l's hemisphere in (cos θ, φ): ∫ D·G/(4·N·V) · (1 − Fc, Fc) dω.
fn dfg_quadrature(n_dot_v: f64, alpha: f64) -> (f64, f64) {
    let v = glam::DVec3::new((1.0 - n_dot_v * n_dot_v).sqrt(), 0.0, n_dot_v);
    let (a2, k) = (alpha * alpha, alpha / 2.0);
    let g1 = |x: f64| x / (x * (1.0 - k) + k);
    let (steps_mu, steps_phi) = (2000, 720);
    let (mut a, mut b) = (0.0, 0.0);
    for i in 0..steps_mu {
        let mu = (i as f64 + 0.5) / steps_mu as f64;
        let s = (1.0 - mu * mu).sqrt();
        for j in 0..steps_phi {
            let phi = 2.0 * PI * (j as f64 + 0.5) / steps_phi as f64;
            let l = glam::DVec3::new(s * phi.cos(), s * phi.sin(), mu);
            let h = (l + v).normalize();
            let q = h.z * h.z * (a2 - 1.0) + 1.0;
            let d = a2 / (PI * q * q);
            let f = d * g1(mu) * g1(n_dot_v) / (4.0 * n_dot_v);
            let fc = (1.0 - v.dot(h)).powi(5);
            let dw = 2.0 * PI / (steps_mu * steps_phi) as f64;
            a += f * (1.0 - fc) * dw;
            b += f * fc * dw;
        }
    }
    (a, b)
}

#[test]
fn in_a_furnace_every_number_has_its_closed_form() {
    let furnace = prepared(uniform(64), 30.0);
    let file = EnvironmentSource::File("furnace.hdr".into());
    let f0 = 0.3;
    for alpha in [0.1f32, 0.45, 1.0] {
        for n in [Vec3::Y, Vec3::new(0.3, -0.5, 0.81), Vec3::NEG_Z] {
            let n = n.normalize();
            // The eye at 60° from the normal: N·V = ½.
            let eye = 3.0 * (0.5 * n + 0.866_025_4 * n.any_orthonormal_vector());
            let case = Case {
                model: ShadingModel::CookTorrance,
                material: material(0.5, f0, 1.0),
                roughness: Some(alpha),
                n,
                eye,
                settings: on(file.clone()),
            };
            let got = inspect(&furnace, &case);
            let site = &got.sites[0];
            assert!((site.n_dot_v - 0.5).abs() < 1e-4, "{}", site.n_dot_v);
            // E = π from SH9 and from every texel.
            assert!(relative(site.sh9_irradiance, PI) < 1e-3, "{site:?}");
            assert!(relative(site.exact_irradiance, PI) < 1e-3, "{site:?}");
            assert!(
                relative(site.diffuse, 0.5) < 1e-3,
                "Kd·E/π {}",
                site.diffuse
            );
            let SpecularParts::Microfacet {
                prefiltered,
                a,
                b,
                scale,
                mip,
                ..
            } = site.specular_parts
            else {
                panic!("Cook–Torrance has the split sum: {:?}", site.specular_parts);
            };
            // Mip √α·5: the chain holds α = (m/5)².
            assert!((mip - alpha.sqrt() * 5.0).abs() < 1e-5, "mip {mip}");
            assert!(relative(prefiltered, 1.0) < 1e-4, "{prefiltered}");
            let (qa, qb) = dfg_quadrature(0.5, f64::from(alpha));
            assert!(
                (f64::from(a) - qa).abs() < 5e-3 * qa && (f64::from(b) - qb).abs() < 5e-3 * qa,
                "α {alpha}: A, B = {a}, {b}; the quadrature {qa}, {qb}"
            );
            assert!(relative(site.specular, f64::from(f0) * qa + qb) < 5e-3);
            assert_eq!(site.specular, scale * prefiltered);
            // The Monte Carlo total within 3σ of the split sum (here the exact value).
            let (md, ms, sigma) = got.monte_carlo();
            let (d, s) = got.split_sum();
            let gap = (md + ms - d - s).abs();
            assert!(
                gap.cmple(3.0 * sigma + Vec3::splat(2e-3)).all(),
                "α {alpha}, n {n}: MC {} ± {sigma}, split sum {}",
                md + ms,
                d + s
            );
        }
    }
    // Every prefiltered mip, and the lobe average at every lobe level, average to 1.
    for m in 1..6 {
        let alpha = crate::shading::ibl::prefiltered_mip_alpha(m, 5);
        let got = ggx_prefiltered(&furnace.image, 30.0, Vec3::X, alpha);
        assert!(relative(got, 1.0) < 1e-6, "mip {m}: {got}");
    }
    for shininess in [4000.0, 512.0, 100.0, 10.0, 1.0, 0.1] {
        let case = Case {
            model: ShadingModel::Phong,
            material: material(0.5, 0.4, shininess),
            roughness: None,
            n: Vec3::Y,
            eye: Vec3::new(1.0, 2.0, 0.5),
            settings: on(file.clone()),
        };
        let site = inspect(&furnace, &case).sites[0];
        let SpecularParts::Lobe {
            average,
            level,
            factor,
            ..
        } = site.specular_parts
        else {
            panic!("Phong has a lobe: {:?}", site.specular_parts);
        };
        let want_level = ((2048f32.log2() - shininess.log2()) / 2.0).clamp(0.0, 6.0);
        assert!((level - want_level).abs() < 1e-5, "n {shininess}: {level}");
        assert!(relative(average, 1.0) < 1e-6, "n {shininess}: {average}");
        let want = 0.4 * 2.0 * std::f32::consts::PI / (shininess + 1.0);
        assert!((factor * 0.4 - want).abs() < 1e-6 * want.max(1.0));
    }
}

#[test]
fn on_the_studio_sh9_overshoots_the_exact_irradiance_away_from_the_lights() {
    // docs/environments.md: at (−1, −1, −1)/√3 the exact E's luminance is 0.698 and SH9's is
    // 229 % off it.
    let studio = ShippedEnvironment::Studio.load().expect("studio").image;
    let studio = prepared(studio, 0.0);
    let n = Vec3::splat(-1.0).normalize();
    let case = Case {
        model: ShadingModel::Lambert,
        material: material(0.8, 0.0, 1.0),
        roughness: None,
        n,
        eye: 3.0 * n,
        settings: EnvironmentSettings {
            irradiance: IrradianceMethod::Sh9,
            ..on(EnvironmentSource::Shipped(ShippedEnvironment::Studio))
        },
    };
    let got = inspect(&studio, &case);
    let site = &got.sites[0];
    let luminance = Vec3::new(0.2126, 0.7152, 0.0722);
    let (exact, sh9) = (
        site.exact_irradiance.dot(luminance),
        site.sh9_irradiance.dot(luminance),
    );
    assert!((exact - 0.698).abs() < 0.01, "exact E {exact}");
    let error = (sh9 - exact) / exact;
    assert!(
        (error - 2.294).abs() < 0.05,
        "SH9 {sh9} is {error} off {exact}"
    );
    // The scene asks for SH9: the diffuse is SH9's.
    assert_eq!(site.irradiance, site.sh9_irradiance);
    assert_eq!(got.lobe, EnvironmentLobe::None);
    assert_eq!(site.specular, Vec3::ZERO);
}

#[test]
fn per_vertex_models_are_inspected_at_the_three_vertices() {
    let furnace = prepared(uniform(64), 0.0);
    let case = Case {
        model: ShadingModel::Gouraud,
        material: material(1.0, 0.0, 8.0),
        roughness: None,
        n: Vec3::Y,
        eye: Vec3::new(0.0, 3.0, 1.0),
        settings: on(EnvironmentSource::Sky),
    };
    let got = inspect(&furnace, &case);
    assert_eq!(got.sites.len(), 3);
    let weights: f32 = got.sites.iter().map(|s| s.weight).sum();
    assert!((weights - 1.0).abs() < 1e-6);
    let (d, _) = got.split_sum();
    assert!(relative(d, 1.0) < 1e-3, "{d}");
}

#[test]
fn the_cache_reads_once_and_an_unreadable_file_is_a_sentence() {
    let mut cache = EnvironmentCache::default();
    assert!(cache.prepare(&EnvironmentSettings::default()).is_none());
    let missing = on(EnvironmentSource::File("/nonexistent/hall.exr".into()));
    let message = cache
        .prepare(&missing)
        .expect("an environment")
        .expect_err("no such file");
    assert!(message.contains("/nonexistent/hall.exr"), "{message}");
    let sky = on(EnvironmentSource::Sky);
    let first = cache
        .prepare(&sky)
        .expect("on")
        .expect("the sky needs no file");
    let again = cache.prepare(&sky).expect("on").expect("the sky");
    assert!(Arc::ptr_eq(&first, &again), "the sky was made twice");
    let turned = EnvironmentSettings {
        rotation_deg: 45.0,
        ..sky
    };
    let other = cache.prepare(&turned).expect("on").expect("the sky");
    assert!(!Arc::ptr_eq(&first, &other));
    assert_eq!(other.sh9, Sh9::project(&other.image, 45.0));
}

#[test]
fn the_prefiltered_lobe_averages_a_linear_environment_and_turns_with_it() {
    // L(ω) = 1 + a·ω: the lobe about R (symmetric about it) averages 1 + c·a·R, c = E[R·l]
    // under the lobe, which a 1D quadrature over l's angle θ from R gives: N·L = cos θ,
    // N·H = cos(θ/2), weight (N·L)·D(h)·sin θ. (GGX's long tail puts c well below 1: 0.98 at
    // α = 0.05, not the cos 6° its core would.)
    let a = Vec3::new(0.5, -0.3, 0.2);
    let (width, height) = (512, 256);
    let texels = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .map(|(x, y)| Vec3::splat(1.0 + a.dot(texel_direction(x, y, width, height))))
        .collect();
    let linear = EnvironmentImage::new(width, height, texels).expect("valid");
    for alpha in [0.05f32, 0.4, 1.0] {
        let a2 = f64::from(alpha).powi(2);
        let steps = 200_000;
        let (mut first, mut zeroth) = (0.0, 0.0);
        for i in 0..steps {
            let theta = (i as f64 + 0.5) / steps as f64 * PI / 2.0;
            let half = (theta / 2.0).cos();
            let q = half * half * (a2 - 1.0) + 1.0;
            let w = theta.cos() * a2 / (PI * q * q) * theta.sin();
            first += theta.cos() * w;
            zeroth += w;
        }
        let c = (first / zeroth) as f32;
        for r in crate::shading::ibl::test_normals() {
            let got = ggx_prefiltered(&linear, 0.0, r, alpha).x;
            let want = 1.0 + c * a.dot(r);
            assert!(
                (got - want).abs() < 2e-3,
                "α {alpha} at {r}: {got} against {want} (c {c})"
            );
        }
    }
    let lobby = ShippedEnvironment::Lobby.load().expect("lobby").image;
    // Turning the environment by 90° turns the filtered value with it.
    let r = Vec3::new(0.4, 0.3, -0.866).normalize();
    let turned = ggx_prefiltered(&lobby, 90.0, rotate_y(r, 90.0), 0.4);
    let unturned = ggx_prefiltered(&lobby, 0.0, r, 0.4);
    assert!(
        ((turned - unturned).abs() / unturned).max_element() < 1e-4,
        "{turned} {unturned}"
    );
}

/// What one click costs on the studio (512×256): the environment's preparation (decode and
/// SH9, cached between clicks) and one inspection per model (brute-force E, the filters where
/// the model reads them, Monte Carlo with 4096 samples a site). Prints, asserts nothing about time: run with
/// `cargo test --release --lib inspect_environment -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement: prints the cost of one inspection"]
fn cost_of_one_inspection() {
    use std::time::Instant;
    let settings = on(EnvironmentSource::Shipped(ShippedEnvironment::Studio));
    let start = Instant::now();
    let mut cache = EnvironmentCache::default();
    let studio = cache.prepare(&settings).expect("on").expect("studio");
    let prepare = start.elapsed();
    let start = Instant::now();
    let _ = Sh9::project(&studio.image, 0.0);
    let sh9 = start.elapsed();
    let start = Instant::now();
    let _ = EnvironmentDistribution::new(&studio.image, 0.0, 1.0).expect("valid");
    let distribution = start.elapsed();
    eprintln!(
        "studio {}×{}: prepare (decode + SH9) {:.1} ms, of which SH9 {:.1} ms; distribution {:.1} ms",
        studio.image.width,
        studio.image.height,
        prepare.as_secs_f64() * 1e3,
        sh9.as_secs_f64() * 1e3,
        distribution.as_secs_f64() * 1e3
    );
    for (model, roughness) in [
        (ShadingModel::CookTorrance, Some(0.3)),
        (ShadingModel::CookTorrance, Some(0.9)),
        (ShadingModel::Phong, None),
        (ShadingModel::BlinnPhong, None),
        (ShadingModel::Gouraud, None),
        (ShadingModel::Lambert, None),
    ] {
        let case = Case {
            model,
            material: material(0.5, 0.3, 32.0),
            roughness,
            n: Vec3::new(0.2, 0.6, 0.7),
            eye: Vec3::new(0.0, 1.0, 4.0),
            settings: settings.clone(),
        };
        let mut times = Vec::new();
        for _ in 0..5 {
            let start = Instant::now();
            let got = inspect(&studio, &case);
            times.push(start.elapsed().as_secs_f64() * 1e3);
            assert!(!got.sites.is_empty());
        }
        times.sort_by(f64::total_cmp);
        eprintln!(
            "{:?} (α {roughness:?}): one inspection median {:.1} ms (min {:.1}, max {:.1})",
            model, times[2], times[0], times[4]
        );
    }
}

#[test]
fn sampled_lobes_in_a_furnace_are_the_radiance_times_their_energy() {
    let furnace = prepared(uniform(64), 30.0);
    let settings = EnvironmentSettings {
        specular: SpecularMethod::Sampled,
        ..on(EnvironmentSource::File("furnace.hdr".into()))
    };
    let eye = Vec3::new(0.0, 0.0, 3.0);
    // GGX: the lobe's mean radiance is the radiance, 1, whatever the samples; the scale is the
    // DFG integral's F0·A + B, written out by quadrature.
    for alpha in [0.1f32, 0.6] {
        let case = Case {
            model: ShadingModel::CookTorrance,
            material: material(0.5, 0.3, 64.0),
            roughness: Some(alpha),
            n: Vec3::new(0.6, 0.0, 0.8),
            eye,
            settings: settings.clone(),
        };
        let numbers = inspect(&furnace, &case);
        let site = &numbers.sites[0];
        let SpecularParts::Sampled {
            estimate,
            scale,
            samples,
            above,
            ..
        } = site.specular_parts
        else {
            panic!("α {alpha}: not sampled: {:?}", site.specular_parts);
        };
        assert_eq!(samples, SAMPLED_SPECULAR_SAMPLES);
        assert!(above > samples / 2 && above <= samples, "{above} above");
        assert!(relative(estimate, 1.0) < 1e-4, "α {alpha}: mean {estimate}");
        let (a, b) = dfg_quadrature(f64::from(site.n_dot_v), f64::from(alpha));
        assert!(relative(scale, 0.3 * a + b) < 0.01, "α {alpha}: {scale}");
        assert!(relative(site.specular, 0.3 * a + b) < 0.01);
    }
    // Phong seen along N: every sample is above the surface, so the integral is the lobe's
    // energy 2π/(n+1) (not normalised, the default), times Ks, 0.3.
    let case = Case {
        model: ShadingModel::Phong,
        material: material(0.5, 0.3, 32.0),
        roughness: None,
        n: Vec3::Z,
        eye,
        settings: settings.clone(),
    };
    let numbers = inspect(&furnace, &case);
    let site = &numbers.sites[0];
    let want = 0.3 * 2.0 * std::f32::consts::PI / 33.0;
    assert!(
        relative(site.specular, f64::from(want)) < 1e-4,
        "{:?}",
        site.specular_parts
    );
    // The toon spot has no sampled lobe: it keeps its lobe cube.
    let case = Case {
        model: ShadingModel::Toon,
        ..case
    };
    let numbers = inspect(&furnace, &case);
    assert!(matches!(
        numbers.sites[0].specular_parts,
        SpecularParts::Lobe { .. }
    ));
}
