//! The environment's numbers at an inspected pixel (the pixel inspector, issue 24 §6): at each
//! of the model's evaluation sites ([`super::environment_sites`]) N, V, R and N·V; SH9's
//! irradiance beside the exact one; the specular term's parts as the GPU computes them
//! (`shaders/environment_light.wgsl`, each lobe's `environment_specular`; [`super::split_sum`]
//! is the same approximation from read-back maps); and beside them the Monte Carlo reference
//! at that pixel, so the split sum's error there is a number.
//!
//! Everything is computed on the CPU from the environment image, never read back from the GPU:
//! where the GPU reads a map, each map's filter is evaluated at that one direction by its own
//! definition, summed over every texel (the prefiltered chain's GGX lobe, the lobe cube's
//! cos^n average, the DFG integral), and blended between the two mips around the lookup as the
//! GPU's trilinear filter blends them. What only depends on the environment (the image and its
//! SH9 coefficients) is kept in an [`EnvironmentCache`] between clicks.

use std::f64::consts::PI as PI64;
use std::sync::Arc;

use glam::{DVec3, Vec3};

use super::cube_image::CubeImage;
use super::dfg::{DFG_SAMPLES, dfg_importance_sampled, samples_at};
use super::distribution::EnvironmentDistribution;
use super::dominant_direction::specular_dominant_direction;
use super::equirect::{rotate_y, sample, texel_solid_angle};
use super::inspect_sampled::{TurnedSource, sampled_parts};
use super::irradiance::irradiance_brute_force;
use super::lobe_average::lobe_average_brute_force;
use super::monte_carlo::MonteCarloOptions;
use super::monte_carlo::{AlwaysVisible, EnvironmentEstimate, EnvironmentReference};
use super::prefiltered_mips::{prefiltered_alpha_mip, prefiltered_mip_alpha};
use super::sampled_lobe::SampledLobe;
use super::sh9::Sh9;
use super::split_sum::{EnvironmentLobe, mirror_fresnel};
use crate::scene::environment::{
    IrradianceMethod, ProceduralSky, SpecularMethod, load_environment, texel_direction,
};
use crate::scene::{EnvironmentImage, EnvironmentSettings, EnvironmentSource, Material};
use crate::shading::lighting::reflect;
use crate::shading::lobes::{TOON_SPOT_THRESHOLD, ggx_alpha};
use crate::shading::model::ModelSpec;
use crate::shading::{ShadingContext, Triangle};

/// The procedural sky's height, as the renderer draws it (`render::environment_light::source`'s
/// `SKY_HEIGHT`; this module may not name the renderer).
const SKY_HEIGHT: u32 = 256;

/// The GPU maps' mip chains, which decide where a lookup blends (from the renderer's
/// `MapSizes` for the image, filled in by the caller: the shading core does not know them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainShape {
    /// Mips of the prefiltered GGX chain: mip m at α = (m / (mips − 1))².
    pub prefiltered_mips: u32,
    /// The lobe cube's mip-0 exponent (2048) and its mips: mip m at exponent top / 4^m.
    pub lobe_top_exponent: f32,
    pub lobe_mips: u32,
    /// The source cube's mip-0 side (its mips go down to 1²): what the sampled lobes read.
    pub source_side: u32,
}

/// An environment resolved and projected once: what every inspection of it shares.
#[derive(Debug)]
pub struct PreparedEnvironment {
    pub image: Arc<EnvironmentImage>,
    pub rotation_deg: f32,
    /// SH9 of the turned image, unscaled (the intensity multiplies the irradiance).
    pub sh9: Sh9,
}

/// The last environment prepared, by source and rotation (the intensity only scales).
#[derive(Debug, Default)]
pub struct EnvironmentCache {
    last: Option<(
        EnvironmentSource,
        f32,
        Result<Arc<PreparedEnvironment>, String>,
    )>,
}

impl EnvironmentCache {
    /// `settings`' environment, read and projected only when its source or rotation differ
    /// from the last one's; `None` with no environment; `Err` with the sentence to show when
    /// its file cannot be read.
    pub fn prepare(
        &mut self,
        settings: &EnvironmentSettings,
    ) -> Option<Result<Arc<PreparedEnvironment>, String>> {
        if !settings.is_on() {
            return None;
        }
        if let Some((source, rotation, result)) = &self.last
            && *source == settings.source
            && *rotation == settings.rotation_deg
        {
            return Some(result.clone());
        }
        let result = resolve(&settings.source).map(|image| {
            Arc::new(PreparedEnvironment {
                sh9: Sh9::project(&image, settings.rotation_deg),
                image,
                rotation_deg: settings.rotation_deg,
            })
        });
        self.last = Some((
            settings.source.clone(),
            settings.rotation_deg,
            result.clone(),
        ));
        Some(result)
    }
}

/// The image a source names, as the renderer resolves it (the same match as
/// `render::environment_light::source::SourceCache`; to be one function on merge).
fn resolve(source: &EnvironmentSource) -> Result<Arc<EnvironmentImage>, String> {
    let read = match source {
        EnvironmentSource::None => return Err("no environment is set".to_owned()),
        EnvironmentSource::Sky => Ok(ProceduralSky::default().image(SKY_HEIGHT)),
        EnvironmentSource::Shipped(shipped) => shipped.load().map(|loaded| loaded.image),
        EnvironmentSource::File(path) => load_environment(path).map(|loaded| loaded.image),
    };
    read.map(Arc::new).map_err(|e| {
        format!("The environment's numbers cannot be shown: its image could not be read ({e}).")
    })
}

/// The model's specular environment term at a site, in its parts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpecularParts {
    /// Lambert: no environment specular.
    None,
    /// Cook–Torrance's split sum, `prefiltered(D, α) · (F0·A + B)`, D the GGX lobe's dominant
    /// direction; all zero where N·V ≤ 0.
    Microfacet {
        alpha: f32,
        /// Where the chain is read: from N towards R by s·(√s + α), s = 1 − α
        /// ([`super::dominant_direction`]).
        direction: Vec3,
        /// The prefiltered chain's mip at α, `√α · (mips − 1)` (fractional: two mips blended).
        mip: f32,
        /// The chain's radiance around D there (intensity in).
        prefiltered: Vec3,
        /// The DFG integral's scale and bias at (N·V, α).
        a: f32,
        b: f32,
        /// F0·A + B per channel, F0 = Ks.
        scale: Vec3,
        back_facing: bool,
    },
    /// Phong, Blinn-Phong (+ Fresnel) and the toon spot: `M_n(R) · factor · Ks` (or · F).
    Lobe {
        /// The lobe's exponent as the model's (n, or n·k for Blinn), and the Phong exponent
        /// looked up around R (n; Blinn's e/(4·N·V)).
        exponent: f32,
        looked_up: f32,
        /// The lobe cube's level for `looked_up`: (log2 top − log2 n) / 2, clamped.
        level: f32,
        /// M_n(R), the normalised lobe average around R (intensity in).
        average: Vec3,
        /// The lobe's normalisation (2π/(n+1), (n+2)/(n+1), 8π·N·V/(e+2), the spot's cone …).
        factor: f32,
        /// Schlick's F at N·V (Blinn-Phong + Fresnel), which replaces Ks.
        fresnel: Option<Vec3>,
    },
    /// The lobe sampled ([`SpecularMethod::Sampled`], [`super::sampled_lobe`]): `estimate ·
    /// scale`, over the source cube rebuilt on the CPU as the renderer builds it.
    Sampled {
        /// The lobe and its parameter (α, e or n) as sampled.
        lobe: SampledLobe,
        samples: u32,
        /// How many of them were above the surface (the rest add nothing).
        above: u32,
        /// GGX: the lobe's mean radiance; Blinn and Phong: the lobe's integral (intensity in).
        estimate: Vec3,
        /// GGX: F0·A + B from the DFG integral (`a`, `b`); Blinn: Ks or Schlick's F(N·V);
        /// Phong: Ks.
        scale: Vec3,
        a: f32,
        b: f32,
    },
}

/// The environment at one evaluation site.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SiteNumbers {
    pub point: Vec3,
    pub weight: f32,
    pub n: Vec3,
    pub v: Vec3,
    /// reflect(−V, N).
    pub r: Vec3,
    pub n_dot_v: f32,
    /// E(N) from SH9 (clamped at 0, as the shader) and summed over every texel (what the
    /// convolved cube approximates within 1 %), intensity in.
    pub sh9_irradiance: Vec3,
    pub exact_irradiance: Vec3,
    /// (SH9 − exact) / exact per channel.
    pub sh9_error: Vec3,
    /// The one the scene uses, and Kd·E/π.
    pub irradiance: Vec3,
    pub diffuse: Vec3,
    pub specular_parts: SpecularParts,
    pub specular: Vec3,
    /// The Monte Carlo estimate at this site (no visibility).
    pub monte_carlo: EnvironmentEstimate,
}

/// The environment's numbers at a pixel: one site, or the triangle's three vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvironmentInspection {
    pub irradiance_method: IrradianceMethod,
    pub intensity: f32,
    pub lobe: EnvironmentLobe,
    pub sites: Vec<SiteNumbers>,
    /// Monte Carlo samples per site.
    pub samples: u32,
}

impl EnvironmentInspection {
    fn blend(&self, part: impl Fn(&SiteNumbers) -> Vec3) -> Vec3 {
        self.sites.iter().map(|s| s.weight * part(s)).sum()
    }

    /// The split sum's diffuse and specular at the pixel (the vertices blended, unclamped).
    pub fn split_sum(&self) -> (Vec3, Vec3) {
        (self.blend(|s| s.diffuse), self.blend(|s| s.specular))
    }

    /// The Monte Carlo diffuse and specular at the pixel, and σ of their sum.
    pub fn monte_carlo(&self) -> (Vec3, Vec3, Vec3) {
        // The sites' samples are independent: the variances add with the weights squared.
        let variance: Vec3 = self
            .sites
            .iter()
            .map(|s| (s.weight * s.monte_carlo.total_sigma).powf(2.0))
            .sum();
        (
            self.blend(|s| s.monte_carlo.diffuse),
            self.blend(|s| s.monte_carlo.specular),
            variance.powf(0.5),
        )
    }

    /// Split sum minus Monte Carlo, diffuse + specular.
    pub fn difference(&self) -> Vec3 {
        let (d, s) = self.split_sum();
        let (md, ms, _) = self.monte_carlo();
        d + s - md - ms
    }
}

/// What one inspection reads.
pub struct InspectInput<'a> {
    pub spec: &'a ModelSpec,
    pub triangle: &'a Triangle,
    pub bary: Vec3,
    pub material: &'a Material,
    pub ctx: &'a ShadingContext<'a>,
    pub settings: &'a EnvironmentSettings,
    pub chains: ChainShape,
}

/// The environment's numbers for `input`'s pixel under `environment`; `Err` with a sentence
/// where the Monte Carlo reference refuses the site (a degenerate normal, the eye on it).
pub fn inspect_environment(
    environment: &PreparedEnvironment,
    input: &InspectInput,
) -> Result<EnvironmentInspection, String> {
    let settings = input.settings;
    let image = &environment.image;
    let distribution =
        EnvironmentDistribution::new(image, environment.rotation_deg, settings.intensity)
            .map_err(|e| e.to_string())?;
    let options = MonteCarloOptions::default();
    let reference = EnvironmentReference {
        environment: &distribution,
        visibility: &AlwaysVisible,
        options,
    };
    let at_pixel = reference
        .at_pixel(
            input.spec,
            input.triangle,
            input.bary,
            input.material,
            input.ctx,
        )
        .map_err(|e| format!("The Monte Carlo reference refused this pixel: {e}."))?;
    let lobe = EnvironmentLobe::of(input.spec.lobe).unwrap_or(EnvironmentLobe::None);
    let look = Look {
        image,
        rotation_deg: environment.rotation_deg,
        intensity: settings.intensity,
        chains: input.chains,
        source: (settings.specular == SpecularMethod::Sampled)
            .then(|| CubeImage::source_of(image, input.chains.source_side)),
    };
    let sites = at_pixel
        .sites
        .iter()
        .map(|site| {
            let n = site.normal;
            let v = (input.ctx.camera_position - site.point).normalize();
            let r = reflect(-v, n);
            let sh9_irradiance =
                (environment.sh9.irradiance(n) * settings.intensity).max(Vec3::ZERO);
            let exact_irradiance =
                irradiance_brute_force(image, environment.rotation_deg, n) * settings.intensity;
            let irradiance = match settings.irradiance {
                IrradianceMethod::Sh9 => sh9_irradiance,
                IrradianceMethod::Convolved => exact_irradiance,
            };
            let specular_parts = look.specular_parts(lobe, n, v, r, input.material, input.ctx);
            SiteNumbers {
                point: site.point,
                weight: site.weight,
                n,
                v,
                r,
                n_dot_v: n.dot(v),
                sh9_irradiance,
                exact_irradiance,
                sh9_error: (sh9_irradiance - exact_irradiance)
                    / exact_irradiance.max(Vec3::splat(f32::MIN_POSITIVE)),
                irradiance,
                diffuse: irradiance * input.material.diffuse / std::f32::consts::PI,
                specular: specular_parts.value(input.material.specular),
                specular_parts,
                monte_carlo: site.estimate,
            }
        })
        .collect();
    Ok(EnvironmentInspection {
        irradiance_method: settings.irradiance,
        intensity: settings.intensity,
        lobe,
        sites,
        samples: options.samples,
    })
}

/// Where the maps' lookups come from.
struct Look<'a> {
    image: &'a EnvironmentImage,
    rotation_deg: f32,
    intensity: f32,
    chains: ChainShape,
    /// The renderer's source cube, made where the specular is sampled.
    source: Option<CubeImage>,
}

impl Look<'_> {
    /// `environment_specular` of the lobe's WGSL file, in its parts.
    fn specular_parts(
        &self,
        lobe: EnvironmentLobe,
        n: Vec3,
        v: Vec3,
        r: Vec3,
        material: &Material,
        ctx: &ShadingContext,
    ) -> SpecularParts {
        use std::f32::consts::PI;
        let ks = material.specular;
        let lobe_of = |exponent: f32, looked_up: f32, factor: f32, fresnel: Option<Vec3>| {
            let (level, average) = self.lobe_average(r, looked_up);
            SpecularParts::Lobe {
                exponent,
                looked_up,
                level,
                average,
                factor,
                fresnel,
            }
        };
        let blinn = |fresnel: Option<Vec3>| {
            let e = (material.shininess * ctx.blinn_factor).max(0.0);
            let factor = super::split_sum::blinn_energy(e, n.dot(v), ctx.energy_normalised);
            let looked_up = super::split_sum::blinn_lookup_exponent(e, n.dot(v));
            lobe_of(e, looked_up, factor, fresnel)
        };
        if let Some(cube) = &self.source {
            let source = TurnedSource {
                cube,
                rotation_deg: self.rotation_deg,
                intensity: self.intensity,
            };
            if let Some(parts) = sampled_parts(&source, lobe, n, v, material, ctx) {
                return parts;
            }
        }
        match lobe {
            EnvironmentLobe::None => SpecularParts::None,
            EnvironmentLobe::Microfacet => {
                let alpha = ggx_alpha(ctx.roughness, material.shininess);
                let n_dot_v = n.dot(v);
                let direction = specular_dominant_direction(n, r, alpha);
                let (mip, prefiltered) = self.prefiltered(direction, alpha);
                // The DFG integral itself at this (N·V, α), with the table's sample counts.
                let [a, b] = if n_dot_v > 0.0 {
                    let x = n_dot_v.min(1.0);
                    dfg_importance_sampled(x, alpha, samples_at(x, DFG_SAMPLES))
                } else {
                    [0.0, 0.0]
                };
                SpecularParts::Microfacet {
                    alpha,
                    direction,
                    mip,
                    prefiltered,
                    a,
                    b,
                    scale: ks * a + Vec3::splat(b),
                    back_facing: n_dot_v <= 0.0,
                }
            }
            EnvironmentLobe::Phong => {
                let e = material.shininess.max(0.0);
                let factor = if ctx.energy_normalised {
                    (e + 2.0) / (e + 1.0)
                } else {
                    2.0 * PI / (e + 1.0)
                };
                lobe_of(e, e, factor, None)
            }
            EnvironmentLobe::Blinn => blinn(None),
            EnvironmentLobe::BlinnFresnel => blinn(Some(mirror_fresnel(ks, n.dot(v)))),
            EnvironmentLobe::ToonSpot => {
                let e = material.shininess.max(1e-3);
                let cone = 2.0 * PI * (1.0 - TOON_SPOT_THRESHOLD.powf(1.0 / e));
                lobe_of(e, e, cone, None)
            }
        }
    }

    /// The prefiltered chain at α around `r`: (its mip, the radiance there), mip m being the
    /// GGX lobe of α = (m/(mips − 1))² (mip 0 the source itself), blended between the two
    /// mips around √α · (mips − 1) as the GPU's trilinear lookup.
    fn prefiltered(&self, r: Vec3, alpha: f32) -> (f32, Vec3) {
        let last = self.chains.prefiltered_mips.max(2) - 1;
        let mip = prefiltered_alpha_mip(alpha, last);
        let at = |m: u32| -> Vec3 {
            if m == 0 {
                sample(self.image, r, self.rotation_deg)
            } else {
                let alpha = prefiltered_mip_alpha(m, last);
                ggx_prefiltered(self.image, self.rotation_deg, r, alpha)
            }
        };
        (mip, blend_mips(mip, last, at) * self.intensity)
    }

    /// The lobe cube around `r` for exponent `n`: (its level, M_n(R)), level m being the
    /// cos^(top/4^m) average, blended between the two levels around it as the GPU.
    fn lobe_average(&self, r: Vec3, n: f32) -> (f32, Vec3) {
        let last = self.chains.lobe_mips.max(1) - 1;
        let top = self.chains.lobe_top_exponent;
        let level = ((top.log2() - n.max(1e-3).log2()) * 0.5).clamp(0.0, last as f32);
        let at = |m: u32| {
            let exponent = top / 4f32.powi(m as i32);
            lobe_average_brute_force(self.image, self.rotation_deg, r, exponent)
        };
        (level, blend_mips(level, last, at) * self.intensity)
    }
}

impl SpecularParts {
    /// The term's value with Ks = `ks`.
    pub fn value(&self, ks: Vec3) -> Vec3 {
        match *self {
            SpecularParts::None => Vec3::ZERO,
            SpecularParts::Microfacet {
                prefiltered,
                scale,
                back_facing,
                ..
            } => {
                if back_facing {
                    Vec3::ZERO
                } else {
                    prefiltered * scale
                }
            }
            SpecularParts::Lobe {
                average,
                factor,
                fresnel,
                ..
            } => average * factor * fresnel.unwrap_or(ks),
            SpecularParts::Sampled {
                estimate, scale, ..
            } => estimate * scale,
        }
    }
}

/// `at(floor)` and `at(ceil)` of a fractional mip within 0..=last, blended linearly (one read
/// where it falls on a mip).
fn blend_mips(mip: f32, last: u32, at: impl Fn(u32) -> Vec3) -> Vec3 {
    let low = (mip.floor() as u32).min(last);
    let t = mip - low as f32;
    if t <= 1e-6 || low == last {
        at(low)
    } else {
        at(low).lerp(at(low + 1), t)
    }
}

/// The prefiltered map's definition at direction `r` (unit, world) and roughness `alpha`:
/// `Σ L(l)·(r·l)·D(h) Ω / Σ (r·l)·D(h) Ω` over every texel, h = (r + l)/|r + l|, N = V = R
/// (Karis 2013): the lobe `fs_prefilter` importance-samples (pdf D/4 in l, each sample
/// weighted by N·L), summed exactly.
pub fn ggx_prefiltered(image: &EnvironmentImage, rotation_deg: f32, r: Vec3, alpha: f32) -> Vec3 {
    // Turning the environment by θ is turning the direction by −θ in the image's frame.
    let n = rotate_y(r, -rotation_deg).as_dvec3();
    let a2 = f64::from(alpha.max(1e-3)).powi(2);
    let (mut sum, mut weight) = (DVec3::ZERO, 0.0);
    for y in 0..image.height {
        let omega = texel_solid_angle(image.width, image.height, y);
        let (mut row, mut row_weight) = (DVec3::ZERO, 0.0);
        for x in 0..image.width {
            let l = texel_direction(x, y, image.width, image.height).as_dvec3();
            let n_dot_l = n.dot(l);
            if n_dot_l <= 0.0 {
                continue;
            }
            // N·H with h = (n + l)/|n + l|: |n + l|² = 2 + 2·N·L, so N·H = √((1 + N·L)/2).
            let n_dot_h2 = (1.0 + n_dot_l) * 0.5;
            let q = n_dot_h2 * (a2 - 1.0) + 1.0;
            let w = n_dot_l * a2 / (PI64 * q * q);
            row += image.texel(x, y).as_dvec3() * w;
            row_weight += w;
        }
        sum += row * omega;
        weight += row_weight * omega;
    }
    (sum / weight.max(f64::MIN_POSITIVE)).as_vec3()
}

#[cfg(test)]
#[path = "inspect_environment_tests.rs"]
mod tests;
