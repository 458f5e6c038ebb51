//! The split-sum DFG table (Karis 2013, "Real Shading in Unreal Engine 4"): for the app's
//! Cook–Torrance (GGX D, Smith–Schlick G with k = α/2, Schlick's F), the directional albedo
//! `∫ D·G·F / (4·N·V) dω_l` (the BRDF times N·L, over the hemisphere) splits into
//! `F0 · A + B` with
//!
//! - A = ∫ D·G/(4·N·V) · (1 − (1 − V·H)⁵) dω_l, the scale;
//! - B = ∫ D·G/(4·N·V) · (1 − V·H)⁵ dω_l, the bias,
//!
//! tabulated over (N·V, α). Each entry is estimated by importance sampling GGX's D·(N·H) on a
//! Hammersley set: with `l = reflect(−v, h)` and pdf `D·(N·H)/(4·V·H)`, a sample weighs
//! `G·(V·H)/((N·H)·(N·V))`.

use std::f32::consts::PI;

use glam::Vec3;

use crate::shading::lobes::smith_g1;

/// The table's size along each axis.
pub const DFG_SIZE: usize = 32;
/// Samples per entry at N·V ≥ ¼; more towards grazing ([`samples_at`]). The estimates are
/// within 0.5 % of the integral (dfg_tests.rs).
pub const DFG_SAMPLES: u32 = 4096;

/// Samples for an entry at `n_dot_v`: `base · (¼ / N·V)²`, at most 256 times `base`. Towards
/// grazing the weight G·(V·H)/((N·H)·(N·V)) varies steeply where l nears the horizon, and the
/// estimate converges slowly: at N·V = 1/64, α = 0.047 it is 4 % off with 1024 samples, 2 %
/// with 4096, 0.6 % with 65 536 and 0.05 % with 2²⁰ (measured against the quadrature).
pub fn samples_at(n_dot_v: f32, base: u32) -> u32 {
    let factor = (0.25 / n_dot_v.max(1e-4)).powi(2).clamp(1.0, 256.0);
    (base as f32 * factor) as u32
}

/// (A, B) at `DFG_SIZE × DFG_SIZE` points: column i at N·V = (i + ½)/size, row j at
/// α = (j + ½)/size (cell centres, as a GPU texture's texels are sampled).
#[derive(Clone, Debug, PartialEq)]
pub struct DfgTable {
    pub size: usize,
    /// Row-major: `entries[j·size + i]` = (A, B) at (N·V of column i, α of row j).
    pub entries: Vec<[f32; 2]>,
}

impl DfgTable {
    /// The table of `size × size` entries, from [`samples_at`]`(N·V, samples)` samples each.
    pub fn compute(size: usize, samples: u32) -> Self {
        let mut entries = Vec::with_capacity(size * size);
        for j in 0..size {
            for i in 0..size {
                let (n_dot_v, alpha) = Self::coordinates(size, i, j);
                entries.push(dfg_importance_sampled(
                    n_dot_v,
                    alpha,
                    samples_at(n_dot_v, samples),
                ));
            }
        }
        Self { size, entries }
    }

    /// The (N·V, α) of column `i`, row `j`.
    pub fn coordinates(size: usize, i: usize, j: usize) -> (f32, f32) {
        let at = |k: usize| (k as f32 + 0.5) / size as f32;
        (at(i), at(j))
    }

    /// (A, B) at column `i`, row `j`.
    pub fn entry(&self, i: usize, j: usize) -> [f32; 2] {
        self.entries[j * self.size + i]
    }
}

/// The `i`-th of `n` points of the Hammersley set in [0, 1)², its first coordinate centred:
/// ((i + ½)/n, the radical inverse of i in base 2). The sampled lobes use it too.
pub fn hammersley(i: u32, n: u32) -> (f32, f32) {
    (
        (i as f32 + 0.5) / n as f32,
        i.reverse_bits() as f32 / 4_294_967_296.0,
    )
}

/// (A, B) at one (N·V, α), from `samples` GGX-importance samples. N = +Z, V in the XZ plane.
pub fn dfg_importance_sampled(n_dot_v: f32, alpha: f32, samples: u32) -> [f32; 2] {
    let n_dot_v = n_dot_v.clamp(1e-4, 1.0);
    let v = Vec3::new((1.0 - n_dot_v * n_dot_v).sqrt(), 0.0, n_dot_v);
    let a2 = alpha * alpha;
    let k = alpha / 2.0;
    let (mut scale, mut bias) = (0f64, 0f64);
    for s in 0..samples {
        let (u1, u2) = hammersley(s, samples);
        // GGX's inverse CDF in cos²θ_h.
        let cos2 = (1.0 - u1) / (1.0 + (a2 - 1.0) * u1);
        let (cos_h, sin_h) = (cos2.sqrt(), (1.0 - cos2).max(0.0).sqrt());
        let phi = 2.0 * PI * u2;
        let h = Vec3::new(sin_h * phi.cos(), sin_h * phi.sin(), cos_h);
        let v_dot_h = v.dot(h);
        let l = 2.0 * v_dot_h * h - v;
        let n_dot_l = l.z;
        if n_dot_l <= 0.0 || v_dot_h <= 0.0 {
            continue;
        }
        let g = smith_g1(n_dot_l, k) * smith_g1(n_dot_v, k);
        let weight = f64::from(g * v_dot_h / (cos_h * n_dot_v));
        let fc = f64::from((1.0 - v_dot_h).powi(5));
        scale += (1.0 - fc) * weight;
        bias += fc * weight;
    }
    let n = f64::from(samples);
    [(scale / n) as f32, (bias / n) as f32]
}

#[cfg(test)]
#[path = "dfg_tests.rs"]
mod tests;
