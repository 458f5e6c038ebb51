//! The specular lobes: what a model's highlight is. Each lobe is one [`LobeSpec`] here and one
//! WGSL file in `shaders/lobes/` defining `specular_lobe(n, l, v)` with the same equation.
//! A model row in [`super::model`] names its lobe; nothing else needs to know which lobes exist.

use std::f32::consts::PI;

use glam::Vec3;

use super::ShadingContext;
use super::lighting::{reflect, schlick_fresnel, specular_power};
use super::parameter::Parameter;
use crate::scene::{Material, ROUGHNESS_RANGE};

/// Where one light's highlight is evaluated: unit normal, unit vector to the light, unit
/// vector to the eye, the surface's material and the settings.
#[derive(Clone, Copy, Debug)]
pub struct LobeInput<'a> {
    pub n: Vec3,
    pub l: Vec3,
    pub v: Vec3,
    pub material: &'a Material,
    pub ctx: &'a ShadingContext<'a>,
}

/// A specular lobe.
#[derive(Debug)]
pub struct LobeSpec {
    /// Its WGSL file is `shaders/lobes/{name}.wgsl`.
    pub name: &'static str,
    /// For people: "Phong's (V·R)^n".
    pub label: &'static str,
    /// The equation with symbols only.
    pub formula: &'static str,
    /// The settings that change it (shown in the panel when a model with this lobe is active).
    pub parameters: &'static [Parameter],
    /// The WGSL file: its path under `shaders/` (embedded with all of them, see
    /// `render/shaders/`).
    pub wgsl: &'static str,
    /// The specular reflectance for one light, per channel, before the light's Ls and its
    /// attenuation: `lobe · Ks` for most lobes, `D·G/(4·N·V) · F(Ks)` for the microfacet one.
    /// Only called where N·L > 0.
    pub eval: fn(&LobeInput) -> Vec3,
    /// `formula` with this point's numbers filled in, ending in the value `eval` gives.
    pub explain: fn(&LobeInput) -> String,
    /// Lobes with a hard edge: how far this point is from it (in the lobe's own cosine), so
    /// that exact GPU-vs-CPU tests can skip the thin line where rounding flips the side.
    pub edge_margin: Option<fn(&LobeInput) -> f32>,
}

/// No highlight at all: Lambert's matte surface.
pub static NONE: LobeSpec = LobeSpec {
    name: "none",
    label: "no specular",
    formula: "no highlight (0)",
    parameters: &[],
    wgsl: "lobes/none.wgsl",
    eval: |_| Vec3::ZERO,
    explain: |_| "0 (no highlight: a perfectly matte surface)".to_owned(),
    edge_margin: None,
};

/// Phong (1975): `max(V·R, 0)^n · Ks`, R = reflect(−L, N), times (n+2)/(2π) when
/// energy-normalised.
pub static PHONG: LobeSpec = LobeSpec {
    name: "phong",
    label: "Phong's (V·R)^n",
    formula: "max(V·R, 0)^n · Ks",
    parameters: &[Parameter::EnergyNormalised],
    wgsl: "lobes/phong.wgsl",
    eval: |i| phong_lobe(i) * i.material.specular,
    explain: |i| {
        let n = i.material.shininess;
        format!(
            "max(V·R, 0)^n{} · Ks = {:.4}^{n:.2}{} · Ks = {:.4} · Ks",
            if i.ctx.energy_normalised {
                " · (n+2)/(2π)"
            } else {
                ""
            },
            i.v.dot(reflect(-i.l, i.n)).max(0.0),
            normalisation_text(i.ctx.phong_normalisation(n)),
            phong_lobe(i)
        )
    },
    edge_margin: None,
};

/// Blinn (1977): `max(N·H, 0)^(n·k) · Ks`, H = normalize(L + V), times (e+8)/(8π), e = n·k,
/// when energy-normalised. See [`crate::scene::BlinnFactor`] for the choice of k.
pub static BLINN: LobeSpec = LobeSpec {
    name: "blinn",
    label: "Blinn's (N·H)^(n·k)",
    formula: "max(N·H, 0)^(n·k) · Ks",
    parameters: &[Parameter::BlinnFactor, Parameter::EnergyNormalised],
    wgsl: "lobes/blinn.wgsl",
    eval: |i| blinn_lobe(i) * i.material.specular,
    explain: |i| {
        let (n, k) = (i.material.shininess, i.ctx.blinn_factor);
        format!(
            "max(N·H, 0)^(n·k){} · Ks = {:.4}^({n:.2}·{k}){} · Ks = {:.4} · Ks",
            if i.ctx.energy_normalised {
                " · (e+8)/(8π)"
            } else {
                ""
            },
            i.n.dot(half_vector(i)).max(0.0),
            normalisation_text(i.ctx.blinn_normalisation(n * k)),
            blinn_lobe(i)
        )
    },
    edge_margin: None,
};

/// Blinn's lobe with Schlick's Fresnel term as its colour: `max(N·H, 0)^(n·k) · F`,
/// F = Schlick(Ks, V·H). The Fresnel half of Cook–Torrance on Blinn's highlight, so the two
/// parts of the microfacet look can be seen apart.
pub static BLINN_FRESNEL: LobeSpec = LobeSpec {
    name: "blinn_fresnel",
    label: "Blinn's (N·H)^(n·k) with Schlick's Fresnel",
    formula: "max(N·H, 0)^(n·k) · F,  F = Schlick(Ks, V·H)",
    parameters: &[Parameter::BlinnFactor, Parameter::EnergyNormalised],
    wgsl: "lobes/blinn_fresnel.wgsl",
    eval: |i| blinn_lobe(i) * schlick_fresnel(i.material.specular, i.l, i.v),
    explain: |i| {
        let f = schlick_fresnel(i.material.specular, i.l, i.v);
        format!(
            "max(N·H, 0)^(n·k) · F = {:.4}^({:.2}·{}) · ({:.3}, {:.3}, {:.3}) = {:.4} · F",
            i.n.dot(half_vector(i)).max(0.0),
            i.material.shininess,
            i.ctx.blinn_factor,
            f.x,
            f.y,
            f.z,
            blinn_lobe(i)
        )
    },
    edge_margin: None,
};

/// Cook–Torrance with GGX: `D·G / (4·N·V) · F`, so that with the light loop's N·L-free
/// specular `specular = D·F·G / (4·(N·L)·(N·V)) · (N·L) · Ls`.
///
/// - D: GGX / Trowbridge-Reitz, `α² / (π·((N·H)²·(α² − 1) + 1)²)`;
/// - G: Smith's, separable, with Schlick's GGX form of each factor:
///   `G1(x) = x / (x·(1 − k) + k)`, k = α/2, `G = G1(N·L)·G1(N·V)`;
/// - F: Schlick's, `F0 + (1 − F0)·(1 − V·H)^5` per channel, F0 = Ks;
/// - zero where N·V ≤ 0 (the eye below the surface) as well as where N·L ≤ 0.
///
/// α is [`ggx_alpha`].
pub static MICROFACET: LobeSpec = LobeSpec {
    name: "microfacet",
    label: "GGX microfacet D·F·G/(4·N·V)",
    formula: "D·G / (4·N·V) · F,  D = GGX(N·H, α), G = Smith(N·L, N·V, α), F = Schlick(Ks, V·H)",
    parameters: &[Parameter::Roughness],
    wgsl: "lobes/microfacet.wgsl",
    eval: |i| microfacet(i).value * schlick_fresnel(i.material.specular, i.l, i.v),
    explain: |i| {
        let m = microfacet(i);
        let f = schlick_fresnel(i.material.specular, i.l, i.v);
        format!(
            "D·G / (4·N·V) · F\nα = {:.3}, N·H = {:.4}, N·V = {:.4}\nD = {:.4}, G = {:.4}, \
             F = ({:.3}, {:.3}, {:.3})\n= {:.4} · F",
            m.alpha, m.n_dot_h, m.n_dot_v, m.d, m.g, f.x, f.y, f.z, m.value
        )
    },
    edge_margin: None,
};

/// The specular spot covers where Phong's lobe `max(V·R, 0)^n` is at least this (half its
/// peak), i.e. where `V·R ≥ 0.5^(1/n)`.
pub const TOON_SPOT_THRESHOLD: f32 = 0.5;

/// Toon / cel: a hard-edged spot, `Ks` where Phong's lobe is at least
/// [`TOON_SPOT_THRESHOLD`], nothing elsewhere.
pub static TOON_SPOT: LobeSpec = LobeSpec {
    name: "toon_spot",
    label: "a hard toon spot",
    formula: "Ks where max(V·R, 0)^n ≥ 0.5, else 0",
    parameters: &[],
    wgsl: "lobes/toon_spot.wgsl",
    eval: |i| toon_spot(i) * i.material.specular,
    explain: |i| {
        let n = i.material.shininess;
        let cos = i.v.dot(reflect(-i.l, i.n)).max(0.0);
        format!(
            "Ks where max(V·R, 0)^n ≥ {TOON_SPOT_THRESHOLD}: {cos:.4}^{n:.2} = {:.4} → {} · Ks",
            specular_power(cos, n),
            toon_spot(i)
        )
    },
    edge_margin: Some(|i| {
        let n = i.material.shininess;
        if n <= 0.0 {
            return f32::INFINITY;
        }
        (i.v.dot(reflect(-i.l, i.n)) - TOON_SPOT_THRESHOLD.powf(1.0 / n)).abs()
    }),
};

/// `max(V·R, 0)^n · (energy-normalised ? (n+2)/(2π) : 1)`.
fn phong_lobe(i: &LobeInput) -> f32 {
    let n = i.material.shininess;
    specular_power(i.v.dot(reflect(-i.l, i.n)), n) * i.ctx.phong_normalisation(n)
}

fn half_vector(i: &LobeInput) -> Vec3 {
    (i.l + i.v).normalize_or_zero()
}

/// `max(N·H, 0)^e · (energy-normalised ? (e+8)/(8π) : 1)` with e = n·k.
fn blinn_lobe(i: &LobeInput) -> f32 {
    let exponent = i.material.shininess * i.ctx.blinn_factor;
    specular_power(i.n.dot(half_vector(i)), exponent) * i.ctx.blinn_normalisation(exponent)
}

fn toon_spot(i: &LobeInput) -> f32 {
    let lobe = specular_power(i.v.dot(reflect(-i.l, i.n)), i.material.shininess);
    if lobe >= TOON_SPOT_THRESHOLD {
        1.0
    } else {
        0.0
    }
}

fn normalisation_text(factor: f32) -> String {
    if factor == 1.0 {
        String::new()
    } else {
        format!(" · {factor:.4}")
    }
}

/// GGX's α: the `roughness` setting if there is one, else derived from the Phong exponent n by
/// the Blinn-Phong ↔ Beckmann equivalence (Walter et al. 2007), `α = sqrt(2 / (n + 2))`;
/// clamped to [`ROUGHNESS_RANGE`]. Pearl (n = 11.26): 0.388; n = 128: 0.124.
pub fn ggx_alpha(roughness: Option<f32>, shininess: f32) -> f32 {
    let alpha = roughness.unwrap_or_else(|| (2.0 / (shininess.max(0.0) + 2.0)).sqrt());
    alpha.clamp(*ROUGHNESS_RANGE.start(), *ROUGHNESS_RANGE.end())
}

/// Smith's G1 in Schlick's GGX form, `x / (x·(1 − k) + k)`; the app's k is α/2. Shared by the
/// lobe, the DFG table and the sampled lobes' weights.
pub fn smith_g1(x: f32, k: f32) -> f32 {
    x / (x * (1.0 - k) + k)
}

/// The microfacet lobe's parts at one point, for the value and for the inspector.
struct Microfacet {
    alpha: f32,
    n_dot_h: f32,
    n_dot_v: f32,
    d: f32,
    g: f32,
    /// `D·G / (4·N·V)`, 0 where the eye or the light is below the surface.
    value: f32,
}

fn microfacet(i: &LobeInput) -> Microfacet {
    let alpha = ggx_alpha(i.ctx.roughness, i.material.shininess);
    let n_dot_v = i.n.dot(i.v);
    let n_dot_l = i.n.dot(i.l);
    let n_dot_h = i.n.dot(half_vector(i)).max(0.0);
    if n_dot_v <= 0.0 || n_dot_l <= 0.0 {
        return Microfacet {
            alpha,
            n_dot_h,
            n_dot_v,
            d: 0.0,
            g: 0.0,
            value: 0.0,
        };
    }
    let a2 = alpha * alpha;
    let t = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    let d = a2 / (PI * t * t);
    let k = alpha * 0.5;
    let g = smith_g1(n_dot_l, k) * smith_g1(n_dot_v, k);
    Microfacet {
        alpha,
        n_dot_h,
        n_dot_v,
        d,
        g,
        value: d * g / (4.0 * n_dot_v),
    }
}

#[cfg(test)]
#[path = "lobes_tests.rs"]
mod tests;
