//! Tone mapping in plain Rust: the CPU reference of `shaders/tone/operators.wgsl`, the same
//! curve for each [`ToneOperator`], applied after exposure to linear radiance. Every operator
//! takes and gives linear Rec.709 (sRGB primaries) values; the output is in 0..=1 and still
//! linear, so the output encoding (display or sRGB) comes after, once.
//!
//! One file per family: [`reinhard`], [`aces`] (both fits), [`agx`] (base and punchy),
//! [`neutral`] (Khronos PBR Neutral).

pub mod aces;
pub mod agx;
pub mod false_colour;
pub mod neutral;
pub mod reinhard;

#[cfg(test)]
mod reference_tests;

use glam::Vec3;

use crate::scene::{ToneOperator, ToneSettings};

/// `radiance` scaled by the exposure (×2 per stop), then mapped by the operator into 0..=1,
/// still linear (the output encoding comes after).
pub fn tone_map(settings: &ToneSettings, radiance: Vec3) -> Vec3 {
    apply(
        settings.operator,
        radiance * exposure_scale(settings.exposure_ev),
        settings.white_point,
    )
}

/// The factor an exposure of `ev` stops scales linear radiance by: 2^EV.
pub fn exposure_scale(ev: f32) -> f32 {
    ev.exp2()
}

/// `operator` on `x` (exposure already applied; `white` is extended Reinhard's white point):
/// the WGSL `tone_map(op, x, white)`. Negative input counts as 0 (no operator defines it).
pub fn apply(operator: ToneOperator, x: Vec3, white: f32) -> Vec3 {
    let x = x.max(Vec3::ZERO);
    match operator {
        ToneOperator::Clip => x.min(Vec3::ONE),
        ToneOperator::Reinhard => reinhard::extended(x, white),
        ToneOperator::AcesNarkowicz => aces::narkowicz(x),
        ToneOperator::AcesHill => aces::hill(x),
        ToneOperator::Agx => agx::agx(x, agx::Look::Base),
        ToneOperator::AgxPunchy => agx::agx(x, agx::Look::Punchy),
        ToneOperator::PbrNeutral => neutral::pbr_neutral(x),
    }
}

/// The curve an operator gives a grey of linear radiance `x` (exposure applied): the tone-curve
/// plot's y for an input. Every operator keeps a grey grey to within rounding, so the green
/// channel (the one luminance weighs most) stands for all three.
pub fn grey_curve(operator: ToneOperator, x: f32, white: f32) -> f32 {
    apply(operator, Vec3::splat(x), white).y
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clip_clamps_and_each_stop_doubles() {
        let mut settings = ToneSettings::default();
        let c = tone_map(&settings, Vec3::new(-1.0, 0.25, 2.0));
        assert_eq!(c, Vec3::new(0.0, 0.25, 1.0));
        settings.exposure_ev = 2.0;
        let up = tone_map(&settings, Vec3::splat(0.125));
        assert_eq!(up, Vec3::splat(0.5));
    }
}
