//! Which tone-mapping operator turns the scene's linear radiance into a displayable value.
//! The identity is scene data (a scene file names it); the curves are `shading::tone`'s and
//! `shaders/tone/operators.wgsl`'s.

use serde::{Deserialize, Serialize};

/// A tone-mapping operator. Its index in [`ToneOperator::ALL`] is its id on the GPU
/// (`TONE_*` in the WGSL prelude).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ToneOperator {
    /// Values above 1 clip: the fixed-function look, and today's images.
    #[default]
    Clip,
}

impl ToneOperator {
    pub const ALL: [ToneOperator; 1] = [ToneOperator::Clip];

    /// The id the shaders know the operator by.
    pub fn id(self) -> u32 {
        Self::ALL.iter().position(|&m| m == self).unwrap_or(0) as u32
    }

    /// Upper-case name, for the WGSL prelude's constants (`TONE_CLIP`).
    pub fn constant_name(self) -> &'static str {
        match self {
            ToneOperator::Clip => "CLIP",
        }
    }

    /// What the UI and the command line call it.
    pub fn label(self) -> &'static str {
        match self {
            ToneOperator::Clip => "clip",
        }
    }
}

/// Exposure in EV stops: ±this many.
pub const EXPOSURE_RANGE: std::ops::RangeInclusive<f32> = -16.0..=16.0;
/// Extended Reinhard's white point (the input that maps to 1), in linear radiance.
pub const WHITE_POINT_RANGE: std::ops::RangeInclusive<f32> = 1.0..=64.0;

/// How linear radiance becomes a displayable value: exposure, then an operator.
/// `tone: (operator: clip, exposure_ev: 0.0, white_point: 4.0)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ToneSettings {
    pub operator: ToneOperator,
    /// Scales radiance by 2^EV before the operator.
    pub exposure_ev: f32,
    /// Extended Reinhard's white point: the radiance (after exposure) that maps to 1.
    pub white_point: f32,
}

impl Default for ToneSettings {
    fn default() -> Self {
        Self {
            operator: ToneOperator::Clip,
            exposure_ev: 0.0,
            white_point: 4.0,
        }
    }
}

impl ToneSettings {
    /// Why these settings cannot be used, as (field under `tone`, why).
    pub fn check(&self) -> Result<(), (String, String)> {
        if !EXPOSURE_RANGE.contains(&self.exposure_ev) {
            return Err((
                "exposure_ev".into(),
                format!(
                    "is {}, expected stops in {}..={}",
                    self.exposure_ev,
                    EXPOSURE_RANGE.start(),
                    EXPOSURE_RANGE.end()
                ),
            ));
        }
        if !WHITE_POINT_RANGE.contains(&self.white_point) {
            return Err((
                "white_point".into(),
                format!(
                    "is {}, expected a radiance in {}..={}",
                    self.white_point,
                    WHITE_POINT_RANGE.start(),
                    WHITE_POINT_RANGE.end()
                ),
            ));
        }
        Ok(())
    }
}
