//! Tone mapping in plain Rust: the CPU reference of `shaders/tone/operators.wgsl`, the same
//! curve for each [`ToneOperator`], applied after exposure to linear radiance.

use glam::Vec3;

use crate::scene::{ToneOperator, ToneSettings};

/// `radiance` scaled by the exposure (×2 per stop), then mapped by the operator into 0..=1,
/// still linear (the output encoding comes after).
pub fn tone_map(settings: &ToneSettings, radiance: Vec3) -> Vec3 {
    let x = radiance * settings.exposure_ev.exp2();
    match settings.operator {
        ToneOperator::Clip => x.clamp(Vec3::ZERO, Vec3::ONE),
    }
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
