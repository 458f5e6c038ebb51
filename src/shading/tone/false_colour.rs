//! The false-colour luminance view (`term: luminance`): what the exposure makes of each pixel's
//! light, as bands of stops below the display's white, so a student sees what clips before any
//! operator curves it. `false_colour` in `shaders/tone/pass.wgsl` is the same table.

use glam::Vec3;

/// The operator id the tone pass draws the view with (`TONE_FALSE_COLOUR` in the shaders'
/// prelude): after every [`crate::scene::ToneOperator`]'s.
pub const FALSE_COLOUR_OPERATOR: u32 = crate::scene::ToneOperator::ALL.len() as u32;

/// Rec.709 luminance of linear RGB.
pub fn luminance(c: Vec3) -> f32 {
    0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z
}

/// The bands, darkest first: (the lowest log2 luminance, after exposure, in the band; its
/// colour). White (1.0) is log2 = 0: at and above it the clip operator clips (red). Middle grey
/// (0.18, −2.47 stops) falls in the grey band.
pub const BANDS: [(f32, Vec3); 7] = [
    (f32::NEG_INFINITY, Vec3::new(0.0, 0.0, 0.0)),
    (-8.0, Vec3::new(0.1, 0.1, 0.8)),
    (-5.0, Vec3::new(0.0, 0.7, 0.8)),
    (-3.0, Vec3::new(0.5, 0.5, 0.5)),
    (-2.0, Vec3::new(0.1, 0.75, 0.1)),
    (-1.0, Vec3::new(0.95, 0.9, 0.1)),
    (0.0, Vec3::new(0.95, 0.1, 0.1)),
];

/// The band colour of exposed radiance `exposed` (radiance × 2^EV).
pub fn false_colour(exposed: Vec3) -> Vec3 {
    let y = luminance(exposed);
    let stops = if y > 0.0 { y.log2() } else { f32::NEG_INFINITY };
    BANDS
        .iter()
        .rev()
        .find(|(from, _)| stops >= *from)
        .map_or(BANDS[0].1, |(_, colour)| *colour)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn white_clips_middle_grey_is_grey_and_black_is_black() {
        assert_eq!(false_colour(Vec3::ONE), BANDS[6].1);
        assert_eq!(false_colour(Vec3::splat(4.0)), BANDS[6].1);
        assert_eq!(false_colour(Vec3::splat(0.99)), BANDS[5].1);
        assert_eq!(false_colour(Vec3::splat(0.18)), BANDS[3].1);
        assert_eq!(false_colour(Vec3::splat(0.3)), BANDS[4].1);
        assert_eq!(false_colour(Vec3::ZERO), BANDS[0].1);
        assert_eq!(false_colour(Vec3::splat(2f32.powi(-9))), BANDS[0].1);
        assert_eq!(false_colour(Vec3::splat(2f32.powi(-6))), BANDS[1].1);
        assert_eq!(false_colour(Vec3::splat(2f32.powi(-4))), BANDS[2].1);
        // By luminance: pure blue at 1 is dim (0.0722, −3.8 stops).
        assert_eq!(false_colour(Vec3::Z), BANDS[2].1);
    }
}
