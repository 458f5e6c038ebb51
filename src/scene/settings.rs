use glam::Vec3;
use serde::{Deserialize, Serialize};

use crate::shading::cook_torrance::ROUGHNESS_RANGE;
use crate::shading::toon::TOON_BANDS;
use crate::shading::{ShadingModel, TermView};

/// The Blinn-Phong exponent is `shininess × k`.
///
/// The half vector's angle to N is about half the angle between R and V, so for small angles
/// `(N·H)^(4n) ≈ (R·V)^n`: k = 4 gives Phong's highlight size. k = 2 is what the thesis used;
/// k = 1 is OpenGL's fixed function, whose highlights are therefore wider than Phong's.
///
/// In files it is the number itself: `blinn_factor: 4`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(into = "u8", try_from = "u8")]
pub enum BlinnFactor {
    One,
    Two,
    #[default]
    Four,
}

impl From<BlinnFactor> for u8 {
    fn from(k: BlinnFactor) -> Self {
        k.value() as u8
    }
}

impl TryFrom<u8> for BlinnFactor {
    type Error = String;

    fn try_from(k: u8) -> Result<Self, Self::Error> {
        match k {
            1 => Ok(BlinnFactor::One),
            2 => Ok(BlinnFactor::Two),
            4 => Ok(BlinnFactor::Four),
            _ => Err(format!("blinn_factor is {k}, expected 1, 2 or 4")),
        }
    }
}

impl BlinnFactor {
    pub const ALL: [BlinnFactor; 3] = [BlinnFactor::One, BlinnFactor::Two, BlinnFactor::Four];

    pub fn value(self) -> f32 {
        match self {
            BlinnFactor::One => 1.0,
            BlinnFactor::Two => 2.0,
            BlinnFactor::Four => 4.0,
        }
    }
}

/// How a shaded colour becomes a pixel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum OutputMode {
    /// The result is written as the display value, as OpenGL's fixed function did; the teapots.c
    /// table was tuned for this.
    #[default]
    Display,
    /// Inputs are linear; the result is encoded to sRGB.
    Linear,
}

/// How the scene is drawn.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RenderSettings {
    pub model: ShadingModel,
    pub blinn_factor: BlinnFactor,
    pub output: OutputMode,
    /// Scale the Phong lobe by (n+2)/(2π) and the Blinn-Phong lobe by (e+8)/(8π), e = n·k, so
    /// a highlight keeps its energy as the exponent changes: Phong, Gouraud and Flat use the
    /// first, Blinn-Phong and Gouraud-Blinn the second. `energy_normalised: true`.
    pub energy_normalised: bool,
    /// Cook–Torrance's GGX α for every object, clamped to 0.02..=1; `None`: each material's
    /// own, `α = sqrt(2/(n+2))` from its shininess n. `roughness: Some(0.3)`.
    pub roughness: Option<f32>,
    /// Toon: the number of bands N·L is quantised into, 2..=16 (clamped where used).
    /// `toon_bands: 4`.
    pub toon_bands: u32,
    /// The full result or one term alone, or the normals. `term: specular`.
    pub term: TermView,
    /// Draw a small unlit cube in the light's colour at each light.
    pub show_light_markers: bool,
    /// Edge length of a light marker cube.
    pub light_marker_size: f32,
    /// Background colour, written as is.
    pub background: Vec3,
    /// Draw every triangle's edges over the shaded picture.
    pub wireframe: bool,
}

impl Default for RenderSettings {
    fn default() -> Self {
        Self {
            model: ShadingModel::Phong,
            blinn_factor: BlinnFactor::Four,
            output: OutputMode::Display,
            energy_normalised: false,
            roughness: None,
            toon_bands: 4,
            term: TermView::Full,
            show_light_markers: true,
            light_marker_size: 0.15,
            background: Vec3::new(0.1, 0.1, 0.1),
            wireframe: false,
        }
    }
}

impl RenderSettings {
    /// `toon_bands` clamped to 2..=16: the value both renderers use.
    pub fn toon_bands(&self) -> u32 {
        self.toon_bands
            .clamp(*TOON_BANDS.start(), *TOON_BANDS.end())
    }

    /// The GGX α override, clamped to its range; `None` where each material's shininess sets it.
    pub fn roughness(&self) -> Option<f32> {
        self.roughness
            .map(|r| r.clamp(*ROUGHNESS_RANGE.start(), *ROUGHNESS_RANGE.end()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_fields_default_when_missing_and_parse_when_present() {
        let old: RenderSettings =
            ron::from_str("(model: \"phong\", blinn_factor: 4)").expect("old");
        assert_eq!(old, RenderSettings::default());
        let new: RenderSettings = ron::from_str(
            "(model: \"cook-torrance\", energy_normalised: true, roughness: Some(0.3), \
             toon_bands: 40, term: specular)",
        )
        .expect("new");
        assert_eq!(new.model, ShadingModel::CookTorrance);
        assert!(new.energy_normalised);
        assert_eq!(new.roughness(), Some(0.3));
        assert_eq!(new.toon_bands(), 16, "clamped to 2..=16");
        assert_eq!(new.term, TermView::Specular);
        let text = ron::to_string(&new).expect("serialises");
        assert!(text.contains("term:specular"), "{text}");
    }
}
