//! Drawing light directions by a model's BRDF: a density shaped like its diffuse form or its
//! specular lobe, and the density of any direction under it (for multiple importance
//! sampling). Only densities live here; the BRDF's value is always the model's own
//! (`shading::lobes`, `shading::diffuse`).
//!
//! - diffuse: cosine-weighted about N, `cos θ / π` (Malley's method);
//! - Phong and the toon spot: Phong's lobe `(L·R_v)^n` is symmetric in L and V
//!   (`V·reflect(−L, N) = L·reflect(−V, N)`), so directions are drawn about R_v = reflect(−V, N):
//!   `(n+1)/(2π)·cos^n` for Phong, uniform in the spot's cone `cos ≥ ½^(1/n)` for the toon spot;
//! - Blinn(-Phong, + Fresnel): the half vector H from `(e+1)/(2π)·(N·H)^e` about N, e = n·k,
//!   L = reflect(−V, H), density `p(H) / (4·V·H)`;
//! - Cook–Torrance: H from GGX's `D(H)·(N·H)` (Walter et al. 2007), density `D·(N·H)/(4·V·H)`;
//! - a lobe not listed: uniform over the sphere, `1/(4π)` (slow, but right for any lobe).

use std::f32::consts::{PI, TAU};

use glam::Vec3;

use crate::scene::Material;
use crate::shading::ShadingContext;
use crate::shading::lobes::{LobeSpec, TOON_SPOT_THRESHOLD, ggx_alpha};
use crate::shading::reflect;

/// How a lobe's directions are drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LobeSampler {
    /// No lobe (Lambert): nothing to draw.
    None,
    /// `(n+1)/(2π)·max(L·axis, 0)^n`.
    CosinePower { axis: Vec3, exponent: f32 },
    /// Uniform in the cone `L·axis ≥ cos_max`.
    Cone { axis: Vec3, cos_max: f32 },
    /// H from `(e+1)/(2π)·(N·H)^e`, then L = reflect(−V, H).
    BlinnHalfVector { exponent: f32 },
    /// H from GGX's `D·(N·H)` with this α, then L = reflect(−V, H).
    GgxHalfVector { alpha: f32 },
    /// Uniform over the sphere.
    Uniform,
}

impl LobeSampler {
    /// The sampler for `lobe` at a point with unit normal `n`, unit eye vector `v`.
    pub fn for_lobe(
        lobe: &LobeSpec,
        n: Vec3,
        v: Vec3,
        material: &Material,
        ctx: &ShadingContext,
    ) -> Self {
        let r_v = reflect(-v, n);
        let shininess = material.shininess.max(0.0);
        match lobe.name {
            "none" => Self::None,
            "phong" => Self::CosinePower {
                axis: r_v,
                exponent: shininess,
            },
            "toon_spot" => Self::Cone {
                axis: r_v,
                // n = 0: the lobe is 1 over the whole hemisphere about R_v.
                cos_max: if shininess > 0.0 {
                    TOON_SPOT_THRESHOLD.powf(1.0 / shininess)
                } else {
                    0.0
                },
            },
            "blinn" | "blinn_fresnel" => Self::BlinnHalfVector {
                exponent: shininess * ctx.blinn_factor,
            },
            "microfacet" => Self::GgxHalfVector {
                alpha: ggx_alpha(ctx.roughness, material.shininess),
            },
            _ => Self::Uniform,
        }
    }

    /// A direction drawn from two uniform numbers in [0, 1); `None` where the draw gives no
    /// usable direction (a half vector facing away from V).
    pub fn sample(&self, n: Vec3, v: Vec3, u1: f32, u2: f32) -> Option<Vec3> {
        match *self {
            Self::None => None,
            Self::CosinePower { axis, exponent } => {
                let cos = u1.powf(1.0 / (exponent + 1.0));
                Some(about(axis, cos, TAU * u2))
            }
            Self::Cone { axis, cos_max } => {
                let cos = 1.0 - u1 * (1.0 - cos_max);
                Some(about(axis, cos, TAU * u2))
            }
            Self::BlinnHalfVector { exponent } => {
                let h = about(n, u1.powf(1.0 / (exponent + 1.0)), TAU * u2);
                mirror(v, h)
            }
            Self::GgxHalfVector { alpha } => {
                let a2 = alpha * alpha;
                let cos2 = (1.0 - u1) / (1.0 + (a2 - 1.0) * u1);
                mirror(v, about(n, cos2.sqrt(), TAU * u2))
            }
            Self::Uniform => {
                let cos = 1.0 - 2.0 * u1;
                Some(about(n, cos, TAU * u2))
            }
        }
    }

    /// The density (per steradian) of direction `l` (unit) under [`Self::sample`].
    pub fn pdf(&self, n: Vec3, v: Vec3, l: Vec3) -> f32 {
        match *self {
            Self::None => 0.0,
            Self::CosinePower { axis, exponent } => {
                let cos = l.dot(axis);
                if cos <= 0.0 {
                    0.0
                } else {
                    (exponent + 1.0) / TAU * cos.powf(exponent)
                }
            }
            Self::Cone { axis, cos_max } => {
                if l.dot(axis) >= cos_max {
                    1.0 / (TAU * (1.0 - cos_max))
                } else {
                    0.0
                }
            }
            Self::BlinnHalfVector { exponent } => half_vector_pdf(n, v, l, |n_dot_h| {
                (exponent + 1.0) / TAU * n_dot_h.powf(exponent)
            }),
            Self::GgxHalfVector { alpha } => half_vector_pdf(n, v, l, |n_dot_h| {
                let a2 = alpha * alpha;
                let t = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
                a2 / (PI * t * t) * n_dot_h
            }),
            Self::Uniform => 1.0 / (4.0 * PI),
        }
    }
}

/// A cosine-weighted direction about unit `n`: density `max(n·l, 0) / π`.
pub fn cosine_sample(n: Vec3, u1: f32, u2: f32) -> Vec3 {
    about(n, (1.0 - u1).max(0.0).sqrt(), TAU * u2)
}

/// The density of `l` under [`cosine_sample`].
pub fn cosine_pdf(n: Vec3, l: Vec3) -> f32 {
    n.dot(l).max(0.0) / PI
}

/// The unit direction at angle acos(`cos`) from unit `axis`, turned by `phi` about it.
fn about(axis: Vec3, cos: f32, phi: f32) -> Vec3 {
    let (t, b) = axis.any_orthonormal_pair();
    let sin = (1.0 - cos * cos).max(0.0).sqrt();
    (t * (sin * phi.cos()) + b * (sin * phi.sin()) + axis * cos).normalize()
}

/// V mirrored about the half vector `h`; `None` where `h` faces away from V (the mirror
/// would not have `h` as its half vector, so the density below would not describe it).
fn mirror(v: Vec3, h: Vec3) -> Option<Vec3> {
    let v_dot_h = v.dot(h);
    (v_dot_h > 0.0).then(|| (2.0 * v_dot_h * h - v).normalize())
}

/// The density of `l` drawn as the mirror of V about a half vector H whose density about the
/// unit normal `n` is `p_h(N·H)`: `p_h / (4·V·H)`, H = normalize(L + V); 0 where H is below
/// the normal or faces away from V (no draw gives such an L).
fn half_vector_pdf(n: Vec3, v: Vec3, l: Vec3, p_h: impl Fn(f32) -> f32) -> f32 {
    let h = (l + v).normalize_or_zero();
    let (n_dot_h, v_dot_h) = (n.dot(h), v.dot(h));
    if n_dot_h <= 0.0 || v_dot_h <= 0.0 {
        return 0.0;
    }
    p_h(n_dot_h) / (4.0 * v_dot_h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::trace::SplitMix;

    /// `∫ f dω` over the sphere by the midpoint rule in (cos θ, φ) about +Y (area-preserving).
    fn quadrature(f: impl Fn(Vec3) -> f64) -> f64 {
        let (rows, columns) = (1500, 3000);
        let mut sum = 0.0;
        for i in 0..rows {
            let cos = -1.0 + 2.0 * (i as f64 + 0.5) / rows as f64;
            let sin = (1.0 - cos * cos).sqrt();
            for j in 0..columns {
                let phi = std::f64::consts::TAU * (j as f64 + 0.5) / columns as f64;
                let d = Vec3::new(
                    (sin * phi.cos()) as f32,
                    cos as f32,
                    (sin * phi.sin()) as f32,
                );
                sum += f(d);
            }
        }
        sum * 4.0 * std::f64::consts::PI / (rows * columns) as f64
    }

    fn samplers() -> Vec<(&'static str, LobeSampler)> {
        let axis = Vec3::new(0.3, 0.9, -0.2).normalize();
        vec![
            (
                "Phong n = 8",
                LobeSampler::CosinePower {
                    axis,
                    exponent: 8.0,
                },
            ),
            ("toon cone", LobeSampler::Cone { axis, cos_max: 0.8 }),
            (
                "Blinn e = 32",
                LobeSampler::BlinnHalfVector { exponent: 32.0 },
            ),
            ("GGX α = 0.3", LobeSampler::GgxHalfVector { alpha: 0.3 }),
            ("uniform", LobeSampler::Uniform),
        ]
    }

    #[test]
    fn each_density_integrates_to_one_and_is_what_its_samples_follow() {
        // Seen head on (V = N): no half vector faces away from V, so no draw is lost.
        let n = Vec3::Y;
        let v = Vec3::Y;
        let g = |l: Vec3| f64::from((1.5 + l.x + 0.5 * l.y).powi(2));
        let mut all: Vec<(&str, LobeSampler)> = samplers();
        all.push(("cosine", LobeSampler::None));
        for (name, sampler) in all {
            let pdf = |l: Vec3| match sampler {
                LobeSampler::None => cosine_pdf(n, l),
                s => s.pdf(n, v, l),
            };
            let total = quadrature(|l| f64::from(pdf(l)));
            assert!((total - 1.0).abs() < 2e-3, "{name}: ∫ pdf = {total}");
            // The samples' mean of g is ∫ g·p (g/p would have no finite variance at p's tails).
            let want = quadrature(|l| g(l) * f64::from(pdf(l)));
            let mut rng = SplitMix(11);
            let count = 200_000;
            let mut sum = 0.0;
            for _ in 0..count {
                let (u1, u2) = (rng.next(), rng.next());
                let l = match sampler {
                    LobeSampler::None => Some(cosine_sample(n, u1, u2)),
                    s => s.sample(n, v, u1, u2),
                };
                let l = l.expect("head on, every draw is usable");
                sum += g(l);
            }
            let got = sum / f64::from(count);
            assert!(
                (got - want).abs() < 0.01 * want,
                "{name}: {got} against {want}"
            );
        }
    }
}
