//! AgX (Troy Sobotka's, Blender's default view transform since 4.0), as the widely used
//! analytic approximation: three.js's `AgXToneMapping` (r162+), which follows Filament's (its
//! inset and outset matrices, derived from Blender's, EaryChow/AgX_LUT_Gen), with Benjamin
//! Wrensch's 6th-order polynomial fit of AgX's default-contrast sigmoid ("Minimal AgX",
//! iolite-engine.com, mean squared error 3.7e-6). The punchy look is Filament's `agxLook`
//! (PUNCHY, from the same blog): an ASC CDL with power 1.35 and saturation 1.4 after the
//! sigmoid.
//!
//! How it differs from Blender: Blender 4's AgX is an OCIO config that bakes the transform
//! (inset, log2 encoding, sigmoid, outset) into a LUT sampled by OCIO, and its looks (Punchy
//! among them) are OCIO grading transforms of its own. The matrices here come from the same
//! source as Blender's (EaryChow/AgX_LUT_Gen, Rec.2020 working space), so what differs is the
//! sigmoid (a polynomial fit of AgX's default-contrast curve instead of the LUT's curve and
//! its interpolation) and the punchy look's parameters (Filament's CDL, not Blender's): the
//! grey curve is close, saturated highlights differ a little.
//!
//! The encoding: the sigmoid is a display-encoded curve for a 2.2-power display, and the
//! reference linearises it (`pow(·, 2.2)`) before leaving, as three.js and Filament do. So the
//! output here is linear, and the renderer's output step encodes it once (with the sRGB
//! curve, not a pure 2.2 power: near black the two differ by under 1/255).
//!
//! One departure: the punchy look's power applies to max(s, 0) (the sigmoid dips to −0.0023
//! at the bottom, where `pow` of a negative is undefined in GLSL and NaN in Filament). A grey
//! of 0 then comes out as 2.1e-7, not 0: under a 16-bit level.

// The constants keep the reference's digits, so they can be checked against it by eye.
#![allow(clippy::excessive_precision)]

use glam::{Mat3, Vec3};

/// Which AgX look.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Look {
    Base,
    Punchy,
}

/// Linear sRGB → linear Rec.2020 (ITU-R BT.2407, as three.js writes it: columns).
const SRGB_TO_REC2020: Mat3 = Mat3::from_cols_array(&[
    0.6274, 0.0691, 0.0164, //
    0.3293, 0.9195, 0.0880, //
    0.0433, 0.0113, 0.8956,
]);

/// Linear Rec.2020 → linear sRGB (columns).
const REC2020_TO_SRGB: Mat3 = Mat3::from_cols_array(&[
    1.6605, -0.1246, -0.0182, //
    -0.5876, 1.1329, -0.1006, //
    -0.0728, -0.0083, 1.1187,
]);

/// AgX's inset (columns, as three.js writes them).
const INSET: Mat3 = Mat3::from_cols_array(&[
    0.856627153315983,
    0.137318972929847,
    0.11189821299995,
    0.0951212405381588,
    0.761241990602591,
    0.0767994186031903,
    0.0482516061458583,
    0.101439036467562,
    0.811302368396859,
]);

/// AgX's outset: the inverse of Filament's `AgXOutsetMatrixInv` (columns, as three.js).
const OUTSET: Mat3 = Mat3::from_cols_array(&[
    1.1271005818144368,
    -0.1413297634984383,
    -0.14132976349843826,
    -0.11060664309660323,
    1.157823702216272,
    -0.11060664309660294,
    -0.016493938717834573,
    -0.016493938717834257,
    1.2519364065950405,
]);

/// log2 of the encoding's ends: 0.18 · 2^−10 and 0.18 · 2^6.5.
const MIN_EV: f32 = -12.47393;
const MAX_EV: f32 = 4.026069;

/// Wrensch's polynomial fit of the default-contrast sigmoid, on the log encoding in 0..=1.
fn default_contrast_approx(x: Vec3) -> Vec3 {
    let x2 = x * x;
    let x4 = x2 * x2;
    15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x
        - Vec3::splat(0.00232)
}

/// Filament's punchy look: ASC CDL (slope 1, offset 0, power 1.35), then saturation 1.4
/// about the luma of the look's input (Rec.709 weights, as the reference has them).
fn punchy(s: Vec3) -> Vec3 {
    let luma = s.dot(Vec3::new(0.2126, 0.7152, 0.0722));
    let graded = s.max(Vec3::ZERO).powf(1.35);
    Vec3::splat(luma) + 1.4 * (graded - Vec3::splat(luma))
}

/// AgX of linear sRGB `x` (exposure applied), with `look`: linear sRGB in 0..=1.
pub fn agx(x: Vec3, look: Look) -> Vec3 {
    let v = INSET * (SRGB_TO_REC2020 * x);
    let encoded = (v.max(Vec3::splat(1e-10)).log2() - Vec3::splat(MIN_EV)) / (MAX_EV - MIN_EV);
    let mut s = default_contrast_approx(encoded.clamp(Vec3::ZERO, Vec3::ONE));
    if look == Look::Punchy {
        s = punchy(s);
    }
    let display = OUTSET * s;
    let linear = display.max(Vec3::ZERO).powf(2.2);
    (REC2020_TO_SRGB * linear).clamp(Vec3::ZERO, Vec3::ONE)
}
