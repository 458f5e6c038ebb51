//! Two fits of ACES's reference rendering transform and sRGB output transform (RRT + ODT),
//! both giving linear values (their fits removed the display's gamma): the output encoding
//! comes after.
//!
//! - Narkowicz 2015, "ACES Filmic Tone Mapping Curve" (knarkowicz.wordpress.com): one rational
//!   curve per channel, fitted to pre-exposed data so that 1 maps to about 0.8 (the original
//!   ACES curve is this one with its input times 0.6). It over-saturates brights (its author
//!   says so).
//! - Stephen Hill's fit (BakingLab's ACES.hlsl, by MJP and David Neubelt): sRGB into ACES's
//!   AP1 with the RRT's saturation, a rational fit of RRT + ODT per channel, then back to sRGB
//!   with the ODT's saturation; closer to ACES's hue and saturation. BakingLab's own use of it
//!   multiplies the result by 1.8 for its scenes; three.js divides its input by 0.6; here it is
//!   the published function alone, and exposure is the user's.

// The constants keep the reference's digits, so they can be checked against it by eye.
#![allow(clippy::excessive_precision)]

use glam::{Mat3, Vec3};

/// Narkowicz's curve: x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped to 0..=1.
pub fn narkowicz(x: Vec3) -> Vec3 {
    let (a, b, c, d, e) = (2.51, 0.03, 2.43, 0.59, 0.14);
    let mapped = x * (a * x + Vec3::splat(b)) / (x * (c * x + Vec3::splat(d)) + Vec3::splat(e));
    mapped.clamp(Vec3::ZERO, Vec3::ONE)
}

/// sRGB → XYZ → D65 to D60 → AP1 → RRT saturation (ACES.hlsl's `ACESInputMat`; glam takes
/// columns, so the HLSL rows are transposed).
const INPUT: Mat3 = Mat3::from_cols_array(&[
    0.59719, 0.07600, 0.02840, //
    0.35458, 0.90834, 0.13383, //
    0.04823, 0.01566, 0.83777,
]);

/// ODT saturation → XYZ → D60 to D65 → sRGB (ACES.hlsl's `ACESOutputMat`, transposed).
const OUTPUT: Mat3 = Mat3::from_cols_array(&[
    1.60475, -0.10208, -0.00327, //
    -0.53108, 1.10813, -0.07276, //
    -0.07367, -0.00605, 1.07602,
]);

/// Hill's `RRTAndODTFit`: the rational fit of RRT + ODT in AP1.
fn rrt_and_odt_fit(v: Vec3) -> Vec3 {
    let a = v * (v + Vec3::splat(0.0245786)) - Vec3::splat(0.000090537);
    let b = v * (0.983729 * v + Vec3::splat(0.4329510)) + Vec3::splat(0.238081);
    a / b
}

/// Hill's `ACESFitted`: input matrix, the fit, output matrix, clamped to 0..=1.
pub fn hill(x: Vec3) -> Vec3 {
    (OUTPUT * rrt_and_odt_fit(INPUT * x)).clamp(Vec3::ZERO, Vec3::ONE)
}
