use glam::Vec3;
use serde::{Deserialize, Serialize};

use crate::shading::ShadingModel;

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
    /// Draw a small unlit cube in the light's colour at each light.
    pub show_light_markers: bool,
    /// Edge length of a light marker cube.
    pub light_marker_size: f32,
    /// Background colour, written as is.
    pub background: Vec3,
}

impl Default for RenderSettings {
    fn default() -> Self {
        Self {
            model: ShadingModel::Phong,
            blinn_factor: BlinnFactor::Four,
            output: OutputMode::Display,
            show_light_markers: true,
            light_marker_size: 0.15,
            background: Vec3::new(0.1, 0.1, 0.1),
        }
    }
}
