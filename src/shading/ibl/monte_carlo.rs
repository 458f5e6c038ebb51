//! The CPU reference for image-based lighting: the light an environment reflects at one
//! surface point through a model's own BRDF, integrated over the sphere by Monte Carlo.
//!
//! The integrand is the punctual light loop's equation with the light spread over the sphere,
//! each direction ω a light of radiance L(ω) (`EnvironmentDistribution::radiance`):
//!
//! - diffuse `∫ L · Kd · diffuse(N·ω) / π dω`: the model's diffuse form (`DiffuseSpec::eval`,
//!   N·ω for Lambert) read as π × BRDF × cos, so that Kd is the albedo: a white Lambertian in a
//!   furnace of radiance 1 reflects 1;
//! - specular `∫ L · lobe(ω) dω`: the lobe's value for one light (`LobeSpec::eval`, which
//!   holds N·L for Cook–Torrance and not for Phong's classic lobes), as the light loop scales
//!   it by Ls: under a uniform environment Cook–Torrance gives the split sum's F0·A + B;
//! - only where N·ω > 0 (as the light loop), and only where the visibility hook sees the sky.
//!
//! No ambient term: the environment is the light. Directions are drawn by three strategies
//! (cosine about N, the lobe's own shape (`lobe_sampling`), the environment's texels
//! (`distribution`)) and combined by Veach's multi-sample MIS (Veach 1997, §9.2): with n_k
//! samples from density p_k, a sample x from strategy i adds `w_i(x)·f(x)/(n_i·p_i(x))`,
//! `w_i = (n_i p_i)^β / Σ_k (n_k p_k)^β` (β = 1 balance, β = 2 power heuristic).

use std::f32::consts::PI;

use glam::{DVec3, Vec3};

use super::distribution::EnvironmentDistribution;
use super::lobe_sampling::{LobeSampler, cosine_pdf, cosine_sample};
use super::monte_carlo_error::{MAX_SAMPLES, MonteCarloError};
use crate::scene::Material;
use crate::shading::lobes::{LobeInput, NONE};
use crate::shading::model::ModelSpec;
use crate::shading::trace::SplitMix;
use crate::shading::{ShadingContext, SurfaceVertex};

/// Whether the environment is seen from a point in a direction: the traced reference's rays
/// against the scene, or [`AlwaysVisible`] (IBL without visibility). Any
/// `Fn(origin, direction) -> bool` is one.
pub trait Visibility: Sync {
    /// `origin`: the surface point moved [`MonteCarloOptions::ray_offset`] along its normal;
    /// `direction`: unit, towards the environment.
    fn visible(&self, origin: Vec3, direction: Vec3) -> bool;

    /// Whether anything is traced: `false` only for [`AlwaysVisible`], whose light AO still
    /// darkens as the GPU's does (a traced visibility is what AO approximates).
    fn traces(&self) -> bool {
        true
    }
}

/// Nothing is in the way: image-based lighting without visibility.
#[derive(Clone, Copy, Debug, Default)]
pub struct AlwaysVisible;

impl Visibility for AlwaysVisible {
    fn visible(&self, _origin: Vec3, _direction: Vec3) -> bool {
        true
    }

    fn traces(&self) -> bool {
        false
    }
}

impl<F: Fn(Vec3, Vec3) -> bool + Sync> Visibility for F {
    fn visible(&self, origin: Vec3, direction: Vec3) -> bool {
        self(origin, direction)
    }
}

/// How MIS weighs the strategies (Veach 1997, §9.2.2–9.2.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Heuristic {
    /// `w_i = n_i p_i / Σ n_k p_k`.
    Balance,
    /// `w_i = (n_i p_i)² / Σ (n_k p_k)²`: lower variance where one strategy is much better.
    Power,
}

/// Which densities the directions are drawn from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sampling {
    /// Half the samples from the environment, half from the BRDF, combined by MIS.
    Mis(Heuristic),
    /// Only the BRDF's densities (cosine and lobe, combined by the balance heuristic).
    Brdf,
    /// Only the environment's texels.
    Environment,
}

/// The estimator's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MonteCarloOptions {
    /// Samples per evaluation site, 1 ..= [`MAX_SAMPLES`], over all strategies together.
    pub samples: u32,
    /// The random sequence's seed; each site mixes in its point and normal, so a vertex shared
    /// by triangles gets one value and a render is the same every run.
    pub seed: u64,
    pub sampling: Sampling,
    /// How far visibility rays start off the surface along the normal (the tracer's
    /// `Tracer::offset`); 0 without a tracer.
    pub ray_offset: f32,
}

/// Samples per site by default: a white Lambertian's error at the 26 test normals is then
/// 0.2–0.5 % on average and at most 0.5–1.5 % on the five shipped environments
/// (docs/environments.md).
pub const DEFAULT_SAMPLES: u32 = 4096;

impl Default for MonteCarloOptions {
    fn default() -> Self {
        Self {
            samples: DEFAULT_SAMPLES,
            seed: 0x1b1_5eed,
            sampling: Sampling::Mis(Heuristic::Power),
            ray_offset: 0.0,
        }
    }
}

/// The environment's light at one site, with the estimate's standard error (one σ, per
/// channel, from the samples' own spread: Var = Σ_k s_k² / n_k).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnvironmentEstimate {
    pub diffuse: Vec3,
    pub specular: Vec3,
    pub diffuse_sigma: Vec3,
    pub specular_sigma: Vec3,
    /// σ of `diffuse + specular` (not the sum of the two σ: they share samples).
    pub total_sigma: Vec3,
    /// Samples drawn from the cosine, the lobe and the environment, in that order.
    pub counts: [u32; 3],
}

impl EnvironmentEstimate {
    pub fn total(&self) -> Vec3 {
        self.diffuse + self.specular
    }
}

/// The three strategies, in [`EnvironmentEstimate::counts`]'s order.
const COSINE: usize = 0;
const LOBE: usize = 1;
const ENVIRONMENT: usize = 2;

/// One strategy's sums of the per-sample values and of their squares (diffuse, specular,
/// total).
#[derive(Clone, Copy, Default)]
struct Sums {
    sum: [DVec3; 3],
    squares: [DVec3; 3],
}

impl Sums {
    fn add(&mut self, values: [DVec3; 3]) {
        for (k, v) in values.into_iter().enumerate() {
            self.sum[k] += v;
            self.squares[k] += v * v;
        }
    }

    /// (the strategy's share of the estimate, its variance) per term, from `n` samples.
    fn mean_and_variance(&self, n: u32) -> [(DVec3, DVec3); 3] {
        let n = f64::from(n);
        std::array::from_fn(|k| {
            let mean = self.sum[k] / n;
            let spread = if n > 1.0 {
                ((self.squares[k] - self.sum[k] * mean) / (n - 1.0)).max(DVec3::ZERO)
            } else {
                DVec3::ZERO
            };
            (mean, spread / n)
        })
    }
}

/// What the reference integrates with: the environment, what blocks it, and how to sample.
#[derive(Clone, Copy)]
pub struct EnvironmentReference<'a> {
    pub environment: &'a EnvironmentDistribution<'a>,
    pub visibility: &'a dyn Visibility,
    pub options: MonteCarloOptions,
}

impl EnvironmentReference<'_> {
    /// The environment's diffuse and specular light at `site` (unit normal) through `spec`'s
    /// diffuse form and lobe, the eye at `ctx.camera_position`. `ctx.term` is not looked at:
    /// the caller picks what to show.
    pub fn term(
        &self,
        spec: &ModelSpec,
        site: SurfaceVertex,
        material: &Material,
        ctx: &ShadingContext,
    ) -> Result<EnvironmentEstimate, MonteCarloError> {
        environment_term(self, spec, site, material, ctx)
    }
}

fn environment_term(
    reference: &EnvironmentReference,
    spec: &ModelSpec,
    site: SurfaceVertex,
    material: &Material,
    ctx: &ShadingContext,
) -> Result<EnvironmentEstimate, MonteCarloError> {
    let EnvironmentReference {
        environment,
        visibility,
        options,
    } = reference;
    let (p, n) = (site.position, site.normal);
    check(site, ctx.camera_position, options)?;
    let v = (ctx.camera_position - p).normalize();
    let sampler = LobeSampler::for_lobe(spec.lobe, n, v, material, ctx);
    let counts = allocate(
        spec,
        material,
        environment,
        options.sampling,
        options.samples,
    );
    // The BRDF times the radiance, and the environment's density, at `l`; `None` where it is 0.
    let integrand = |l: Vec3| -> Option<(Vec3, Vec3, f64)> {
        let n_dot_l = n.dot(l);
        if n_dot_l <= 0.0 {
            return None;
        }
        let (radiance, environment_pdf) = environment.radiance_and_pdf(l);
        let diffuse = (spec.diffuse.eval)(n_dot_l, ctx) / PI * material.diffuse * radiance;
        let input = LobeInput {
            n,
            l,
            v,
            material,
            ctx,
        };
        let specular = (spec.lobe.eval)(&input) * radiance;
        if (diffuse + specular).max_element() <= 0.0 {
            return None;
        }
        visibility
            .visible(p + n * options.ray_offset, l)
            .then_some((diffuse, specular, environment_pdf))
    };
    let beta = match options.sampling {
        Sampling::Mis(Heuristic::Power) => 2,
        _ => 1,
    };
    let mut rng = SplitMix(site_seed(options.seed, p, n));
    let mut sums = [Sums::default(); 3];
    for (strategy, &count) in counts.iter().enumerate() {
        let shift = [uniform(&mut rng), uniform(&mut rng)];
        for j in 0..count {
            let [u1, u2] = lattice(j, count, shift);
            let (f1, f2) = (below_one(u1), below_one(u2));
            let l = match strategy {
                COSINE => Some(cosine_sample(n, f1, f2)),
                LOBE => sampler.sample(n, v, f1, f2),
                _ => environment.sample([u1, u2, uniform(&mut rng), uniform(&mut rng)]),
            };
            let Some((diffuse, specular, environment_pdf)) = l.and_then(integrand) else {
                sums[strategy].add([DVec3::ZERO; 3]);
                continue;
            };
            let l = l.unwrap_or_default();
            let q = [
                f64::from(counts[COSINE]) * f64::from(cosine_pdf(n, l)),
                f64::from(counts[LOBE]) * f64::from(sampler.pdf(n, v, l)),
                f64::from(counts[ENVIRONMENT]) * environment_pdf,
            ];
            let denominator: f64 = q.iter().map(|q| q.powi(beta)).sum();
            if q[strategy] <= 0.0 || denominator <= 0.0 {
                sums[strategy].add([DVec3::ZERO; 3]);
                continue;
            }
            // w_i·f/p_i with w_i = q_i^β / Σ q_k^β and q_i = n_i·p_i.
            let scale = f64::from(count) * q[strategy].powi(beta - 1) / denominator;
            let (d, s) = (diffuse.as_dvec3() * scale, specular.as_dvec3() * scale);
            sums[strategy].add([d, s, d + s]);
        }
    }
    let mut terms = [(DVec3::ZERO, DVec3::ZERO); 3];
    for (strategy, sums) in sums.iter().enumerate() {
        if counts[strategy] > 0 {
            for (term, (mean, variance)) in terms
                .iter_mut()
                .zip(sums.mean_and_variance(counts[strategy]))
            {
                term.0 += mean;
                term.1 += variance;
            }
        }
    }
    let sigma = |k: usize| terms[k].1.map(f64::sqrt).as_vec3();
    Ok(EnvironmentEstimate {
        diffuse: terms[0].0.as_vec3(),
        specular: terms[1].0.as_vec3(),
        diffuse_sigma: sigma(0),
        specular_sigma: sigma(1),
        total_sigma: sigma(2),
        counts,
    })
}

/// The inputs' checks: a sample count within budget, a finite point, a unit normal, an eye
/// away from the point.
fn check(
    site: SurfaceVertex,
    eye: Vec3,
    options: &MonteCarloOptions,
) -> Result<(), MonteCarloError> {
    if options.samples == 0 {
        return Err(MonteCarloError::NoSamples);
    }
    if options.samples > MAX_SAMPLES {
        return Err(MonteCarloError::OverBudget {
            samples: options.samples,
        });
    }
    for (what, value) in [
        ("point", site.position),
        ("normal", site.normal),
        ("eye position", eye),
    ] {
        if !value.is_finite() {
            return Err(MonteCarloError::NotFinite { what, value });
        }
    }
    if !(options.ray_offset.is_finite() && options.ray_offset >= 0.0) {
        return Err(MonteCarloError::BadSetting {
            what: "ray offset",
            value: options.ray_offset,
            expected: " ≥ 0",
        });
    }
    let length = site.normal.length();
    if (length - 1.0).abs() > 1e-3 {
        return Err(MonteCarloError::NotUnitNormal {
            normal: site.normal,
            length,
        });
    }
    if (eye - site.position).length_squared() == 0.0 {
        return Err(MonteCarloError::EyeAtPoint {
            point: site.position,
        });
    }
    Ok(())
}

/// Rec. 709 luminance: how much a material's colour counts when samples are shared out.
const LUMINANCE: Vec3 = Vec3::new(0.2126, 0.7152, 0.0722);

/// Samples per strategy (cosine, lobe, environment). [`Sampling::Mis`]: half to the
/// environment (none if it is black), half to the BRDF; the BRDF's share is split between
/// the cosine and the lobe in proportion to the luminance of Kd and of Ks (at least 0.1 for a
/// model with a lobe: a Fresnel lobe reflects at grazing angles even with Ks = 0).
pub fn allocate(
    spec: &ModelSpec,
    material: &Material,
    environment: &EnvironmentDistribution,
    sampling: Sampling,
    total: u32,
) -> [u32; 3] {
    let diffuse = f64::from(material.diffuse.max(Vec3::ZERO).dot(LUMINANCE));
    let lobe = if spec.lobe.name == NONE.name {
        0.0
    } else {
        f64::from(material.specular.max(Vec3::ZERO).dot(LUMINANCE)).max(0.1)
    };
    let environment_share = match sampling {
        Sampling::Environment => 1.0,
        Sampling::Brdf => 0.0,
        Sampling::Mis(_) => 0.5,
    };
    let environment_share = if environment.can_sample() {
        environment_share
    } else {
        0.0
    };
    if environment_share == 1.0 || diffuse + lobe == 0.0 {
        // All to the environment, or a BRDF that reflects nothing: the environment's samples
        // (or none at all, whose estimate is the right 0).
        return [0, 0, if environment_share > 0.0 { total } else { 0 }];
    }
    let brdf = f64::from(total) * (1.0 - environment_share);
    let cosine = (brdf * diffuse / (diffuse + lobe)).round() as u32;
    let lobe = (brdf.round() as u32).saturating_sub(cosine);
    [cosine, lobe, total - cosine - lobe]
}

/// Point `j` of `n` of the Fibonacci lattice `((j + ½)/n, j/φ)` mod 1, shifted by `shift`
/// mod 1 (Cranley–Patterson rotation): evenly spread over the unit square for any n, so a
/// strategy's samples stratify the directions (the spread of a textured environment averages
/// out), and uniformly distributed for a random shift, so the estimate stays unbiased.
fn lattice(j: u32, n: u32, shift: [f64; 2]) -> [f64; 2] {
    const INVERSE_GOLDEN: f64 = 0.618_033_988_749_894_9;
    let first = (f64::from(j) + 0.5) / f64::from(n) + shift[0];
    let second = f64::from(j) * INVERSE_GOLDEN + shift[1];
    [first.fract(), second.fract()]
}

/// `u` in [0, 1) as an f32 that is still below 1 (rounding could reach it).
fn below_one(u: f64) -> f32 {
    (u as f32).min(1.0 - f32::EPSILON / 2.0)
}

/// A uniform number in [0, 1) with 48 random bits (two of SplitMix's 24-bit draws): the
/// environment's CDFs have texels of probability far below 2⁻²⁴.
fn uniform(rng: &mut SplitMix) -> f64 {
    f64::from(rng.next()) + f64::from(rng.next()) / 16_777_216.0
}

/// `seed` mixed with the bits of the site's point and normal (FNV-1a).
fn site_seed(seed: u64, point: Vec3, normal: Vec3) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64 ^ seed;
    for v in point.to_array().into_iter().chain(normal.to_array()) {
        h = (h ^ u64::from(v.to_bits())).wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

#[cfg(test)]
#[path = "monte_carlo_tests.rs"]
mod tests;
