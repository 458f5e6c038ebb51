//! The environment specular by filtered importance sampling (Colbert & Křivánek, "GPU-Based
//! Importance Sampling", GPU Gems 3, ch. 20, 2007): [`SAMPLED_SPECULAR_SAMPLES`] directions
//! drawn from the model's own lobe at this N and V, each read from the source cube at the mip
//! whose texels are as large as the solid angle its sample stands for, 1/(K·pdf).
//!
//! Why: a prefiltered map holds the round lobe of N = V = R. The true lobe at N·V < 1 is
//! narrower across the plane of incidence than along it, leans to N and is cut by the horizon;
//! under small bright lights (the lobby's) that shape is most of the split sum's error against
//! the Monte Carlo integral, where the DFG factor is nearly exact (docs/environments.md). The
//! samples have the true shape, at ~64 lookups a pixel instead of one.
//!
//! The sample set is fixed (Hammersley), so the image is deterministic and smooth: no noise,
//! and what error is left is the set's, not a seed's. `shaders/environment_sampled.wgsl` is the
//! same code in WGSL; [`super::split_sum::SplitSumMaps::specular`] calls this one.

use std::f32::consts::PI;

use glam::{Vec2, Vec3};

use super::dfg::hammersley;
use crate::shading::lobes::smith_g1;

/// Directions per pixel (the shaders' prelude has it). 64 brings every Cook–Torrance and Blinn
/// case of the lobby under 3/255 of the Monte Carlo integral (32 left α 0.1–0.3 at 3.2–3.5;
/// docs/environments.md).
pub const SAMPLED_SPECULAR_SAMPLES: u32 = 64;

/// A lobe to sample, with its parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SampledLobe {
    /// GGX: H ∝ D(H)·(N·H) about N; the weights make the ratio estimate of the lobe's mean
    /// radiance, which the DFG table's F0·A + B then scales (the split sum's energy, exact).
    Ggx { alpha: f32 },
    /// Blinn: H ∝ (N·H)^e about N; `normalisation` is the lobe's factor ((e+8)/(8π) or 1).
    /// The estimate is the integral ∫ (N·H)^e·norm·L dω itself.
    Blinn { exponent: f32, normalisation: f32 },
    /// Phong: L ∝ (R·L)^n about R; `normalisation` as Blinn's ((n+2)/(2π) or 1).
    Phong { exponent: f32, normalisation: f32 },
}

/// The source cube as the samples read it: a lookup (world direction, mip) and the cube's
/// mip-0 texel solid angle and last mip, for the footprint's mip.
pub struct SampledSource<'a> {
    pub read: &'a dyn Fn(Vec3, f32) -> Vec3,
    pub texel_solid_angle: f32,
    pub last_mip: f32,
}

/// The mean solid angle of a texel of a cube of side `side`: 4π / (6·side²).
pub fn source_texel_solid_angle(side: u32) -> f32 {
    4.0 * PI / (6.0 * (side as f32) * (side as f32))
}

/// Point `i` of `k`: the DFG table's Hammersley set ([`hammersley`]), as a vector.
pub fn sample_point(i: u32, k: u32) -> Vec2 {
    hammersley(i, k).into()
}

/// Two unit vectors that make a right-handed frame with unit `n` (Duff et al. 2017, "Building
/// an Orthonormal Basis, Revisited": continuous but at n.z = −1's sign flip, and branch-free).
pub fn tangent_frame(n: Vec3) -> (Vec3, Vec3) {
    // glam's `any_orthonormal_pair`, but for −0's sign: as the WGSL's `select`, −0 counts as +.
    let sign = if n.z >= 0.0 { 1.0 } else { -1.0 };
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        Vec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        Vec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

/// The direction at polar cos θ and azimuth φ about `axis`.
fn around(axis: Vec3, cos_theta: f32, phi: f32) -> Vec3 {
    let (t, b) = tangent_frame(axis);
    let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
    t * (sin_theta * phi.cos()) + b * (sin_theta * phi.sin()) + axis * cos_theta
}

/// One sample: its light direction, its pdf over light directions and its weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LobeSample {
    pub l: Vec3,
    pub pdf: f32,
    pub weight: f32,
}

/// The sample at point `u` for unit `n` and `v` (N·V > 0), or `None` where it points below the
/// surface (or V·H ≤ 0): it then adds nothing and its weight is not counted.
pub fn lobe_sample(lobe: SampledLobe, n: Vec3, v: Vec3, u: Vec2) -> Option<LobeSample> {
    let n_dot_v = n.dot(v).max(1e-4);
    let phi = 2.0 * PI * u.y;
    let reflected = |h: Vec3| {
        let v_dot_h = v.dot(h);
        let l = h * (2.0 * v_dot_h) - v;
        (v_dot_h > 0.0 && n.dot(l) > 0.0).then_some((l, v_dot_h))
    };
    match lobe {
        SampledLobe::Ggx { alpha } => {
            let a2 = alpha * alpha;
            let cos_h = ((1.0 - u.x) / (1.0 + (a2 - 1.0) * u.x)).sqrt();
            let (l, v_dot_h) = reflected(around(n, cos_h, phi))?;
            let n_dot_l = n.dot(l);
            let t = cos_h * cos_h * (a2 - 1.0) + 1.0;
            let d = a2 / (PI * t * t);
            // G as `MICROFACET`'s: Schlick-GGX factors, k = α/2.
            let k = alpha * 0.5;
            let g = smith_g1(n_dot_l, k) * smith_g1(n_dot_v, k);
            Some(LobeSample {
                l,
                pdf: d * cos_h / (4.0 * v_dot_h),
                // f·(N·L) / pdf without F: D·G/(4·N·V) over D·(N·H)/(4·V·H).
                weight: g * v_dot_h / (n_dot_v * cos_h),
            })
        }
        SampledLobe::Blinn {
            exponent,
            normalisation,
        } => {
            let cos_h = u.x.powf(1.0 / (exponent + 1.0));
            let (l, v_dot_h) = reflected(around(n, cos_h, phi))?;
            Some(LobeSample {
                l,
                pdf: (exponent + 1.0) / (2.0 * PI) * cos_h.powf(exponent) / (4.0 * v_dot_h),
                // (N·H)^e·norm over the pdf: the power cancels.
                weight: normalisation * 8.0 * PI * v_dot_h / (exponent + 1.0),
            })
        }
        SampledLobe::Phong {
            exponent,
            normalisation,
        } => {
            let r = (n * (2.0 * n.dot(v)) - v).normalize();
            let cos_r = u.x.powf(1.0 / (exponent + 1.0));
            let l = around(r, cos_r, phi);
            (n.dot(l) > 0.0).then(|| LobeSample {
                l,
                pdf: (exponent + 1.0) / (2.0 * PI) * cos_r.powf(exponent),
                weight: normalisation * 2.0 * PI / (exponent + 1.0),
            })
        }
    }
}

/// The mip a sample reads: where a texel is as large as its share of the lobe, 1/(K·pdf).
pub fn footprint_mip(pdf: f32, samples: u32, texel_solid_angle: f32, last_mip: f32) -> f32 {
    let share = 1.0 / (samples as f32 * pdf.max(1e-30));
    (0.5 * (share.log2() - texel_solid_angle.log2())).clamp(0.0, last_mip)
}

/// The lobe's estimate over the sample set, and how many of the samples were above the surface
/// (the rest add nothing).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampledEstimate {
    /// GGX: its mean radiance (Σ L·w / Σ w); Blinn and Phong: the integral itself (Σ L·w / K).
    pub radiance: Vec3,
    pub above: u32,
}

/// The lobe's [`SampledEstimate`] over the [`SAMPLED_SPECULAR_SAMPLES`] points.
pub fn sampled_specular(
    lobe: SampledLobe,
    n: Vec3,
    v: Vec3,
    source: &SampledSource,
) -> SampledEstimate {
    let k = SAMPLED_SPECULAR_SAMPLES;
    let (mut sum, mut weights, mut above) = (Vec3::ZERO, 0.0f32, 0);
    for i in 0..k {
        let Some(s) = lobe_sample(lobe, n, v, sample_point(i, k)) else {
            continue;
        };
        let mip = footprint_mip(s.pdf, k, source.texel_solid_angle, source.last_mip);
        sum += (source.read)(s.l, mip) * s.weight;
        weights += s.weight;
        above += 1;
    }
    let radiance = match lobe {
        SampledLobe::Ggx { .. } if weights > 0.0 => sum / weights,
        SampledLobe::Ggx { .. } => Vec3::ZERO,
        _ => sum / k as f32,
    };
    SampledEstimate { radiance, above }
}

#[cfg(test)]
#[path = "sampled_lobe_tests.rs"]
mod tests;
