use glam::Vec3;

use crate::scene::{OutputMode, RenderSettings, TermView};

/// The value written to the 8-bit target for a shaded colour.
pub fn encode_output(colour: Vec3, mode: OutputMode) -> Vec3 {
    let c = colour.clamp(Vec3::ZERO, Vec3::ONE);
    match mode {
        OutputMode::Display => c,
        OutputMode::Linear => Vec3::new(
            linear_to_srgb(c.x),
            linear_to_srgb(c.y),
            linear_to_srgb(c.z),
        ),
    }
}

/// The value a pixel shows for a surface's `colour` in term view `term`, as the renderer's
/// tone pass writes it: light is exposed and tone mapped (`settings.tone`), then encoded; the
/// normals, shadow and AO views are not light and are written as is (clamped).
pub fn shown_value(colour: Vec3, term: TermView, settings: &RenderSettings) -> Vec3 {
    if term == TermView::Luminance {
        // Bands of the exposed luminance, written as is: no operator, no encoding.
        let exposed = colour * super::tone::exposure_scale(settings.tone.exposure_ev);
        return super::tone::false_colour::false_colour(exposed);
    }
    let encoding = term.encoding(settings.output);
    if term.encoding(OutputMode::Linear) == OutputMode::Linear {
        encode_output(super::tone::tone_map(&settings.tone, colour), encoding)
    } else {
        encode_output(colour, encoding)
    }
}

/// The sRGB transfer function (IEC 61966-2-1).
pub fn linear_to_srgb(x: f32) -> f32 {
    if x <= 0.0031308 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_known_values() {
        // Reference points of the sRGB curve: 0 → 0, 1 → 1, linear 0.5 → 0.7354, 0.214 → ~0.5.
        assert_eq!(linear_to_srgb(0.0), 0.0);
        assert!((linear_to_srgb(1.0) - 1.0).abs() < 1e-6);
        assert!((linear_to_srgb(0.5) - 0.735_357).abs() < 1e-4);
        assert!((linear_to_srgb(0.214_041) - 0.5).abs() < 1e-3);
    }

    #[test]
    fn light_is_exposed_and_a_normal_is_not() {
        let mut settings = RenderSettings::default();
        settings.tone.exposure_ev = 1.0;
        let c = Vec3::new(0.125, 0.25, 0.75);
        assert_eq!(
            shown_value(c, TermView::Full, &settings),
            Vec3::new(0.25, 0.5, 1.0)
        );
        assert_eq!(shown_value(c, TermView::Normals, &settings), c);
        settings.output = OutputMode::Linear;
        assert_eq!(shown_value(c, TermView::Normals, &settings), c);
        let srgb = shown_value(Vec3::splat(0.25), TermView::Diffuse, &settings);
        assert!((srgb.x - linear_to_srgb(0.5)).abs() < 1e-6);
    }

    #[test]
    fn display_mode_clamps_only() {
        let c = encode_output(Vec3::new(-1.0, 0.25, 2.0), OutputMode::Display);
        assert_eq!(c, Vec3::new(0.0, 0.25, 1.0));
    }
}
