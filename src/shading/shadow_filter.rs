//! The CPU reference of the shadow maps' percentage-closer filter (`shadow_visibility` in
//! shaders/shadow.wgsl): a lookup's visibility from the map's stored depths.
//!
//! Each kernel is a weighting F over the map, in texels, centred on the lookup; a texel's
//! comparison (lit ⇔ reference ≤ stored) counts with F's integral over that texel's square.
//! The GPU reaches the same weights through bilinear comparison taps (a linear comparison
//! sampler weighs a tap's four texels bilinearly) at the places and with the weights of
//! Castaño's formulas; this file integrates F over the texels instead and shares nothing with
//! it. The kernels, per axis (3×3 and 5×5 are separable, F(x, y) = f(x)·f(y)):
//!
//! - hard: the texel under the lookup alone (nearest);
//! - 3×3: f = (1 2 1)/4 over unit steps, 3 texels wide (Castaño's 3×3 in 4 taps);
//! - 5×5: f = (1 3 4 3 1)/12 over unit steps, 5 texels wide (Castaño's 5×5 in 9 taps);
//! - Poisson: the mean of 16 unit squares (one bilinear tap each) centred on a Poisson disc of
//!   radius 2.5 texels.
//!
//! The weighted comparisons are continuous and piecewise linear in the lookup's place (but
//! hard's), so an edge ramps smoothly where the old one-comparison-per-texel box stepped.

use std::collections::BTreeMap;

use crate::scene::PcfKernel;

/// 16 points of a Poisson disc of radius 1 (`POISSON_DISC` in shaders/shadow.wgsl).
// The WGSL's digits, so that the two lists read alike; each rounds to the same f32.
#[allow(clippy::excessive_precision)]
pub const POISSON_DISC: [[f32; 2]; 16] = [
    [-0.942_016_24, -0.399_062_16],
    [0.945_586_09, -0.768_907_25],
    [-0.094_184_1, -0.929_388_7],
    [0.344_959_38, 0.293_877_6],
    [-0.915_885_81, 0.457_714_32],
    [-0.815_442_32, -0.879_124_64],
    [-0.382_775_43, 0.276_768_45],
    [0.974_843_98, 0.756_483_79],
    [0.443_233_25, -0.975_115_54],
    [0.537_429_81, -0.473_734_2],
    [-0.264_969_11, -0.418_930_23],
    [0.791_975_14, 0.190_901_88],
    [-0.241_888_4, 0.997_065_07],
    [-0.814_099_55, 0.914_375_9],
    [0.199_841_26, 0.786_413_67],
    [0.143_831_61, -0.141_007_9],
];

/// The Poisson disc's radius in texels.
pub const POISSON_RADIUS: f32 = 2.5;

/// How far from its lookup's texel (`floor(at)`) any soft kernel reads, per axis, in texels:
/// 5×5 reaches floor(at ∓ 2.5), Poisson's taps at most 2.49 texels out, each over a unit
/// square. The PCF early-out's bounds cover this reach, so they hold every texel a kernel weighs.
pub const KERNEL_REACH: u32 = 3;

/// The side, in texels, of the tiles over which the PCF early-out keeps depth bounds (each
/// tile's bounds span it grown by [`KERNEL_REACH`] on every side; render/shadow/bounds.rs).
/// 2 rather than 4: on assets/scenes/shadows.ron a 4-texel tile's 10-texel span leaves 21 % of
/// 3×3's lookups undecided, a 2-texel one's 8-texel span 3 %, for bounds of half the map's
/// bytes instead of an eighth (docs/performance.md, "PCF early-out (issue 25)").
pub const BOUNDS_TILE: u32 = 2;

/// How much more slope bias a kernel needs than hard, so that a lit plane passes every
/// comparison the kernel weighs (`pcf_slope_scale` in shaders/shadow.wgsl; the bias rule in
/// [`reference_depth`]). A plane's stored depth differs from the lookup's by its slope times the
/// distance to the texel's centre, where the map was drawn. Hard compares the texel under the
/// lookup, whose centre is at most ½ texel away per axis, and the scene's slope bias is tuned
/// for that; a kernel of half-width h (its F is 0 beyond h per axis) weighs every texel its
/// support touches, whose centres lie up to h + ½ away: (h + ½)/½ = 1 + 2h times as far. So
/// 3×3 (h = 1.5) needs ×4, 5×5 (h = 2.5) ×6 and Poisson (h = 2.5 × 0.997 + ½, its farthest tap
/// per axis and the tap's unit square) ×6.985. Without it the soft kernels' far taps fail on
/// sloped lit surfaces: rings of V < 1 (acne) that hard does not show.
pub fn slope_scale(kernel: PcfKernel) -> f32 {
    let half_width = match kernel {
        PcfKernel::Hard => 0.0,
        PcfKernel::Box3 => TENT_3.len() as f32 / 2.0,
        PcfKernel::Box5 => TENT_5.len() as f32 / 2.0,
        PcfKernel::Poisson => {
            let farthest = POISSON_DISC
                .iter()
                .map(|[x, y]| x.abs().max(y.abs()))
                .fold(0.0, f32::max);
            POISSON_RADIUS * farthest + BOX_1.len() as f32 / 2.0
        }
    };
    1.0 + 2.0 * half_width
}

/// The biased reference depth a lookup compares (lit ⇔ reference ≤ stored): `depth` (the
/// receiver's, in the map's linear depth) less constant_bias + slope_bias · `slope_scale` ·
/// min(tan θ, 10), θ the angle between the surface normal and the direction to the light
/// (`cos_theta` > 0). ShadowSettings' rule (src/scene/shadows.rs) with the kernel's scale.
pub fn reference_depth(
    kernel: PcfKernel,
    constant_bias: f32,
    slope_bias: f32,
    depth: f32,
    cos_theta: f32,
) -> f32 {
    let tan_theta = ((1.0 - cos_theta * cos_theta).max(0.0).sqrt() / cos_theta).min(10.0);
    depth - (constant_bias + slope_bias * slope_scale(kernel) * tan_theta)
}

/// 3×3's f: its value on each unit step, the middle one centred on the lookup.
pub const TENT_3: [f32; 3] = [1.0 / 4.0, 2.0 / 4.0, 1.0 / 4.0];
/// 5×5's f.
pub const TENT_5: [f32; 5] = [1.0 / 12.0, 3.0 / 12.0, 4.0 / 12.0, 3.0 / 12.0, 1.0 / 12.0];
/// One bilinear tap's f: a unit box.
const BOX_1: [f32; 1] = [1.0];

/// ∫ over [lo, hi) of the step function with `steps[k]` on unit interval k, the steps centred
/// on 0 (interval k spans [k − n/2, k − n/2 + 1)).
fn step_integral(steps: &[f32], lo: f32, hi: f32) -> f32 {
    let left = -(steps.len() as f32) / 2.0;
    steps
        .iter()
        .enumerate()
        .map(|(k, &value)| {
            let (a, b) = (left + k as f32, left + k as f32 + 1.0);
            value * (hi.min(b) - lo.max(a)).max(0.0)
        })
        .sum()
}

/// Per texel column (or row) i, ∫ over [i, i + 1) of f centred at `centre`: the texels it
/// reaches and their weights.
fn axis_weights(steps: &[f32], centre: f32) -> Vec<(i32, f32)> {
    let half = steps.len() as f32 / 2.0;
    let (first, last) = (
        (centre - half).floor() as i32,
        (centre + half).floor() as i32,
    );
    (first..=last)
        .map(|i| {
            let lo = i as f32 - centre;
            (i, step_integral(steps, lo, lo + 1.0))
        })
        .filter(|&(_, w)| w > 0.0)
        .collect()
}

/// Adds `scale` × f(x − centre.x)·f(y − centre.y)'s integral over each texel to `weights`.
fn add_separable(
    weights: &mut BTreeMap<[i32; 2], f32>,
    steps: &[f32],
    centre: [f32; 2],
    scale: f32,
) {
    let (xs, ys) = (
        axis_weights(steps, centre[0]),
        axis_weights(steps, centre[1]),
    );
    for &(j, wy) in &ys {
        for &(i, wx) in &xs {
            *weights.entry([i, j]).or_insert(0.0) += scale * wx * wy;
        }
    }
}

/// Each texel's weight for a lookup at `at`, in texel coordinates (`uv × resolution`: texel
/// (i, j) spans [i, i + 1) × [j, j + 1)), texels of zero weight left out. The weights sum to 1.
pub fn texel_weights(kernel: PcfKernel, at: [f32; 2]) -> BTreeMap<[i32; 2], f32> {
    let mut weights = BTreeMap::new();
    match kernel {
        PcfKernel::Hard => {
            weights.insert([at[0].floor() as i32, at[1].floor() as i32], 1.0);
        }
        PcfKernel::Box3 => add_separable(&mut weights, &TENT_3, at, 1.0),
        PcfKernel::Box5 => add_separable(&mut weights, &TENT_5, at, 1.0),
        PcfKernel::Poisson => {
            let scale = 1.0 / POISSON_DISC.len() as f32;
            for [dx, dy] in POISSON_DISC {
                let centre = [at[0] + dx * POISSON_RADIUS, at[1] + dy * POISSON_RADIUS];
                add_separable(&mut weights, &BOX_1, centre, scale);
            }
        }
    }
    weights
}

/// The visibility of a lookup at `at` (texel coordinates) with `reference` (the receiver's
/// biased depth) in a `resolution`² map whose texel (x, y) stores `stored(x, y)`: the weighted
/// share of texels with reference ≤ stored. Texels beyond the map are its edge's (the
/// sampler's ClampToEdge).
pub fn visibility(
    kernel: PcfKernel,
    at: [f32; 2],
    reference: f32,
    resolution: u32,
    stored: impl Fn(u32, u32) -> f32,
) -> f32 {
    let last = resolution.saturating_sub(1) as i32;
    texel_weights(kernel, at)
        .into_iter()
        .filter(|&([i, j], _)| {
            let (x, y) = (i.clamp(0, last) as u32, j.clamp(0, last) as u32);
            reference <= stored(x, y)
        })
        .map(|(_, w)| w)
        .sum()
}

#[cfg(test)]
#[path = "shadow_filter_tests.rs"]
mod tests;
