//! The environment's light in a lit model, on the CPU, computed from the very maps the GPU
//! reads (read back into [`CubeImage`]s and a [`Dfg`]): the same approximation as
//! `shaders/environment_light.wgsl` and each lobe's `environment_specular`
//! (`shaders/lobes/*.wgsl`), written again here so that a test can hold the GPU's image to it
//! pixel by pixel. That checks the implementation (directions, mips, filtering, factors), not
//! the approximation: [`super::monte_carlo`] is the reference for that.
//!
//! - diffuse, every model: Kd · E(n') / π, E from the irradiance cube;
//! - Cook–Torrance: the prefiltered radiance at (D', α) · (F0·A + B), D the lobe's dominant
//!   direction between R and N ([`super::dominant_direction`]), (A, B) from the DFG table at
//!   (N·V, α); zero for N·V ≤ 0;
//! - Phong, Blinn-Phong (with Fresnel) and the toon spot: the lobe cube's normalised cos^n
//!   average M_n(R') times each lobe's factor;
//! - with [`SpecularMethod::Sampled`], Cook–Torrance's prefiltered radiance and Phong's and
//!   Blinn's lobe cube give way to the lobe sampled over the source cube
//!   ([`super::sampled_lobe`]; the toon spot keeps its lobe cube).
//!
//! n', D' and R' are turned by −rotation about +Y, and every lookup is scaled by the intensity, as
//! the shader does (the maps hold the unturned, unscaled environment).

use std::f32::consts::PI;

use glam::{Vec2, Vec3};

use super::cube_image::{CubeImage, Dfg};
use super::dominant_direction::specular_dominant_direction;
use super::equirect::rotate_y;
use super::sampled_lobe::{SampledLobe, SampledSource, sampled_specular, source_texel_solid_angle};
use crate::scene::environment::SpecularMethod;
use crate::scene::{EnvironmentSettings, Material};
use crate::shading::ShadingContext;
use crate::shading::lighting::reflect;
use crate::shading::lobes::{self, LobeSpec, TOON_SPOT_THRESHOLD, ggx_alpha};

/// The maps a lit model reads, as the GPU holds them.
#[derive(Clone, Debug)]
pub struct SplitSumMaps {
    /// E(n), one mip.
    pub irradiance: CubeImage,
    /// GGX-prefiltered radiance, mip m at α = (m / (mips − 1))² ([`super::prefiltered_mips`]).
    pub prefiltered: CubeImage,
    /// The cos^n averages M_n, mip m at n = `lobe_top_exponent` / 4^m.
    pub lobe: CubeImage,
    /// (A, B) over (N·V, α).
    pub dfg: Dfg,
    /// The lobe cube's mip-0 exponent (2048).
    pub lobe_top_exponent: f32,
    /// The image resampled (mip 0), then box-filtered: what the sampled lobes read.
    pub source: CubeImage,
}

/// How a scene's environment settings turn and scale every lookup.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lookup {
    pub intensity: f32,
    pub rotation_deg: f32,
    /// Whether the specular is prefiltered or the lobe sampled.
    pub specular: SpecularMethod,
}

impl From<&EnvironmentSettings> for Lookup {
    fn from(settings: &EnvironmentSettings) -> Self {
        Self {
            intensity: settings.intensity,
            rotation_deg: settings.rotation_deg,
            specular: settings.specular,
        }
    }
}

impl Lookup {
    /// A world direction in the maps' frame: turned by −rotation about +Y.
    pub fn direction(&self, d: Vec3) -> Vec3 {
        rotate_y(d, -self.rotation_deg)
    }
}

/// Which environment term a lobe has (`environment_specular` of its WGSL file).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvironmentLobe {
    None,
    Phong,
    Blinn,
    BlinnFresnel,
    Microfacet,
    ToonSpot,
}

impl EnvironmentLobe {
    /// The term of `lobe`, one of `shading::lobes`' statics; `None` for another.
    pub fn of(lobe: &LobeSpec) -> Option<Self> {
        let table: [(&LobeSpec, Self); 6] = [
            (&lobes::NONE, Self::None),
            (&lobes::PHONG, Self::Phong),
            (&lobes::BLINN, Self::Blinn),
            (&lobes::BLINN_FRESNEL, Self::BlinnFresnel),
            (&lobes::MICROFACET, Self::Microfacet),
            (&lobes::TOON_SPOT, Self::ToonSpot),
        ];
        table
            .into_iter()
            .find(|(spec, _)| std::ptr::eq(*spec, lobe))
            .map(|(_, term)| term)
    }
}

/// The environment's two terms at one site: what the env-diffuse and env-specular views show.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SplitSumTerms {
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl SplitSumMaps {
    /// E(n) times the intensity (`env_irradiance_at`).
    pub fn irradiance_at(&self, look: &Lookup, n: Vec3) -> Vec3 {
        self.irradiance.sample(look.direction(n), 0.0) * look.intensity
    }

    /// The prefiltered radiance around `r` at α, at mip √α·(mips − 1) (`env_prefiltered_at`).
    pub fn prefiltered_at(&self, look: &Lookup, r: Vec3, alpha: f32) -> Vec3 {
        let mip = super::prefiltered_alpha_mip(alpha, self.prefiltered.mip_count() - 1);
        self.prefiltered.sample(look.direction(r), mip) * look.intensity
    }

    /// (A, B) at (N·V, α), both clamped to [0, 1] (`env_dfg_at`).
    pub fn dfg_at(&self, n_dot_v: f32, alpha: f32) -> Vec2 {
        self.dfg
            .sample(Vec2::new(n_dot_v.clamp(0.0, 1.0), alpha.clamp(0.0, 1.0)))
    }

    /// M_n(r) times the intensity, at mip (log2 n_top − log2 n) / 2 within the lobe cube's
    /// mips (`env_lobe_at`; the shader clamps to its uniform's last mip, the sampler to the
    /// view's: the same where the cube has `LOBE_MIPS` mips).
    pub fn lobe_at(&self, look: &Lookup, r: Vec3, exponent: f32) -> Vec3 {
        let last = (self.lobe.mip_count() - 1) as f32;
        let mip =
            ((self.lobe_top_exponent.log2() - exponent.max(1e-3).log2()) * 0.5).clamp(0.0, last);
        self.lobe.sample(look.direction(r), mip) * look.intensity
    }

    /// The environment's terms for `lobe` at point `p` with unit normal `n`
    /// (`environment_terms`): V from `p` to the eye, the material's colours, the settings in
    /// `ctx` (roughness, Blinn's factor, energy normalisation).
    pub fn terms(
        &self,
        look: &Lookup,
        lobe: EnvironmentLobe,
        p: Vec3,
        n: Vec3,
        material: &Material,
        ctx: &ShadingContext,
    ) -> SplitSumTerms {
        let v = (ctx.camera_position - p).normalize();
        SplitSumTerms {
            diffuse: self.irradiance_at(look, n) * (material.diffuse / PI),
            specular: self.specular(look, lobe, n, v, material, ctx),
        }
    }

    /// `environment_specular(n, v)` of the lobe's WGSL file.
    pub fn specular(
        &self,
        look: &Lookup,
        lobe: EnvironmentLobe,
        n: Vec3,
        v: Vec3,
        material: &Material,
        ctx: &ShadingContext,
    ) -> Vec3 {
        if look.specular == SpecularMethod::Sampled
            && let Some(sampled) = sampled_lobe(lobe, material, ctx)
        {
            return self.sampled_term(look, lobe, sampled, n, v, material);
        }
        let r = reflect(-v, n);
        let ks = material.specular;
        match lobe {
            EnvironmentLobe::None => Vec3::ZERO,
            EnvironmentLobe::Microfacet => {
                let n_dot_v = n.dot(v);
                if n_dot_v <= 0.0 {
                    return Vec3::ZERO;
                }
                let alpha = ggx_alpha(ctx.roughness, material.shininess);
                let ab = self.dfg_at(n_dot_v, alpha);
                let d = specular_dominant_direction(n, r, alpha);
                self.prefiltered_at(look, d, alpha) * (ks * ab.x + Vec3::splat(ab.y))
            }
            EnvironmentLobe::Phong => {
                let exponent = material.shininess.max(0.0);
                let scale = if ctx.energy_normalised {
                    (exponent + 2.0) / (exponent + 1.0)
                } else {
                    2.0 * PI / (exponent + 1.0)
                };
                self.lobe_at(look, r, exponent) * (scale * ks)
            }
            EnvironmentLobe::Blinn => self.blinn(look, r, n.dot(v), material, ctx) * ks,
            EnvironmentLobe::BlinnFresnel => {
                self.blinn(look, r, n.dot(v), material, ctx) * mirror_fresnel(ks, n.dot(v))
            }
            EnvironmentLobe::ToonSpot => {
                let exponent = material.shininess.max(1e-3);
                let cone = 2.0 * PI * (1.0 - TOON_SPOT_THRESHOLD.powf(1.0 / exponent));
                self.lobe_at(look, r, exponent) * (cone * ks)
            }
        }
    }

    /// Blinn's lobe seen around R as a Phong lobe of exponent e/(4·N·V)
    /// ([`blinn_lookup_exponent`]), e = n·k, with Blinn's own energy (which falls with N·V:
    /// shaders/lobes/blinn.wgsl derives it): M_{e/(4·N·V)}(R) · 8π·N·V/(e+2), or
    /// · N·V·(e+8)/(e+2) energy-normalised (`blinn_environment`).
    fn blinn(
        &self,
        look: &Lookup,
        r: Vec3,
        n_dot_v: f32,
        material: &Material,
        ctx: &ShadingContext,
    ) -> Vec3 {
        let exponent = (material.shininess * ctx.blinn_factor).max(0.0);
        let scale = blinn_energy(exponent, n_dot_v, ctx.energy_normalised);
        self.lobe_at(look, r, blinn_lookup_exponent(exponent, n_dot_v)) * scale
    }

    /// The specular of the sampled method ([`SpecularMethod::Sampled`]): the estimate over the
    /// source cube ([`sampled_specular`], turned and scaled as every lookup) times
    /// [`sampled_scale`] with the DFG table's (A, B).
    fn sampled_term(
        &self,
        look: &Lookup,
        lobe: EnvironmentLobe,
        sampled: SampledLobe,
        n: Vec3,
        v: Vec3,
        material: &Material,
    ) -> Vec3 {
        let n_dot_v = n.dot(v);
        if sampled_is_zero(lobe, n_dot_v) {
            return Vec3::ZERO;
        }
        let ab = match sampled {
            SampledLobe::Ggx { alpha } => self.dfg_at(n_dot_v, alpha),
            _ => Vec2::ZERO,
        };
        let read = |l: Vec3, mip: f32| self.source.sample(look.direction(l), mip) * look.intensity;
        let source = SampledSource {
            read: &read,
            texel_solid_angle: source_texel_solid_angle(self.source.side()),
            last_mip: (self.source.mip_count() - 1) as f32,
        };
        sampled_specular(sampled, n, v, &source).radiance
            * sampled_scale(lobe, material.specular, n_dot_v, ab)
    }
}

/// The lobe the sampled method draws for `lobe` (`env_sampled_specular`'s callers); `None`
/// where it keeps its map (the toon spot) or has no specular (Lambert).
pub fn sampled_lobe(
    lobe: EnvironmentLobe,
    material: &Material,
    ctx: &ShadingContext,
) -> Option<SampledLobe> {
    let blinn = || {
        let exponent = (material.shininess * ctx.blinn_factor).max(0.0);
        SampledLobe::Blinn {
            exponent,
            normalisation: ctx.blinn_normalisation(exponent),
        }
    };
    match lobe {
        EnvironmentLobe::Microfacet => Some(SampledLobe::Ggx {
            alpha: ggx_alpha(ctx.roughness, material.shininess),
        }),
        EnvironmentLobe::Phong => {
            let exponent = material.shininess.max(0.0);
            Some(SampledLobe::Phong {
                exponent,
                normalisation: ctx.phong_normalisation(exponent),
            })
        }
        EnvironmentLobe::Blinn | EnvironmentLobe::BlinnFresnel => Some(blinn()),
        EnvironmentLobe::None | EnvironmentLobe::ToonSpot => None,
    }
}

/// Whether the sampled term is zero for the eye below the surface: for every lobe drawn about N
/// (GGX, Blinn); Phong's is about R and is drawn there too.
pub fn sampled_is_zero(lobe: EnvironmentLobe, n_dot_v: f32) -> bool {
    n_dot_v <= 0.0 && lobe != EnvironmentLobe::Phong
}

/// What the sampled estimate is multiplied by: GGX's F0·A + B (Ks = F0) from `ab`, Schlick's
/// F(N·V) for Blinn-Phong + Fresnel, Ks for the others.
pub fn sampled_scale(lobe: EnvironmentLobe, ks: Vec3, n_dot_v: f32, ab: Vec2) -> Vec3 {
    match lobe {
        EnvironmentLobe::Microfacet => ks * ab.x + Vec3::splat(ab.y),
        EnvironmentLobe::BlinnFresnel => mirror_fresnel(ks, n_dot_v),
        _ => ks,
    }
}

/// Schlick's F at the mirror direction, where H = N and so V·H = N·V: the Fresnel of
/// Blinn-Phong + Fresnel's environment term, prefiltered or sampled.
pub fn mirror_fresnel(ks: Vec3, n_dot_v: f32) -> Vec3 {
    let m = 1.0 - n_dot_v.max(0.0);
    ks + (Vec3::ONE - ks) * m.powi(5)
}

/// The Phong exponent Blinn's lobe of exponent e is looked up with around R: e/(4·N·V), the
/// round lobe of its solid angle. Over light directions Blinn's lobe is a Phong lobe of e/4 in
/// the plane of incidence (there L turns twice as far as H) and of e/(4·(N·V)²) across it
/// (tilting H by δ across the plane turns L by 2δ·N·V); the solid angle 8π·N·V/(e+2) is
/// Phong's 2π/(n+1) at n ≈ e/(4·N·V). At N·V = 1 it is the classic e/4.
pub fn blinn_lookup_exponent(exponent: f32, n_dot_v: f32) -> f32 {
    0.25 * exponent / n_dot_v.max(1e-3)
}

/// Blinn's lobe's energy over light directions, `∫(N·H)^e dω_L ≈ 8π·N·V/(e+2)`, times its
/// normalisation (e+8)/(8π) when `normalised`: the factor on its environment term.
pub fn blinn_energy(exponent: f32, n_dot_v: f32, normalised: bool) -> f32 {
    let n_dot_v = n_dot_v.max(0.0);
    if normalised {
        n_dot_v * (exponent + 8.0) / (exponent + 2.0)
    } else {
        8.0 * PI * n_dot_v / (exponent + 2.0)
    }
}

#[cfg(test)]
#[path = "split_sum_tests.rs"]
mod tests;
