//! Which tone-mapping operator turns the scene's linear radiance into a displayable value.
//! The identity is scene data (a scene file names it); the curves are `shading::tone`'s and
//! `shaders/tone/operators.wgsl`'s.

use serde::{Deserialize, Serialize};

/// A tone-mapping operator. Its index in [`ToneOperator::ALL`] is its id on the GPU
/// (`TONE_*` in the WGSL prelude). In files the snake_case name (RON names cannot have
/// hyphens, as `RadiosityView`'s): `operator: agx`, `operator: aces_hill`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ToneOperator {
    /// Values above 1 clip: the fixed-function look, and today's images.
    #[default]
    Clip,
    /// Reinhard et al. 2002's extended operator, per channel, with `white_point` mapping to 1.
    Reinhard,
    /// Narkowicz's 2015 one-curve fit of ACES (RRT + sRGB ODT), per channel.
    AcesNarkowicz,
    /// Stephen Hill's fit of ACES's RRT + ODT with its input and output matrices (BakingLab).
    AcesHill,
    /// AgX (Blender's default view since 4.0), the analytic approximation three.js uses.
    Agx,
    /// AgX with the punchy look (Filament's ASC CDL: power 1.35, saturation 1.4).
    AgxPunchy,
    /// Khronos PBR Neutral (KhronosGroup/ToneMapping): base colours stay as authored.
    PbrNeutral,
}

impl ToneOperator {
    pub const ALL: [ToneOperator; 7] = [
        ToneOperator::Clip,
        ToneOperator::Reinhard,
        ToneOperator::AcesNarkowicz,
        ToneOperator::AcesHill,
        ToneOperator::Agx,
        ToneOperator::AgxPunchy,
        ToneOperator::PbrNeutral,
    ];

    /// The id the shaders know the operator by.
    pub fn id(self) -> u32 {
        Self::ALL.iter().position(|&m| m == self).unwrap_or(0) as u32
    }

    /// Upper-case name, for the WGSL prelude's constants (`TONE_CLIP`).
    pub fn constant_name(self) -> &'static str {
        match self {
            ToneOperator::Clip => "CLIP",
            ToneOperator::Reinhard => "REINHARD",
            ToneOperator::AcesNarkowicz => "ACES_NARKOWICZ",
            ToneOperator::AcesHill => "ACES_HILL",
            ToneOperator::Agx => "AGX",
            ToneOperator::AgxPunchy => "AGX_PUNCHY",
            ToneOperator::PbrNeutral => "PBR_NEUTRAL",
        }
    }

    /// What the UI and the command line call it.
    pub fn label(self) -> &'static str {
        match self {
            ToneOperator::Clip => "clip",
            ToneOperator::Reinhard => "Reinhard (extended)",
            ToneOperator::AcesNarkowicz => "ACES (Narkowicz fit)",
            ToneOperator::AcesHill => "ACES (Hill fit)",
            ToneOperator::Agx => "AgX",
            ToneOperator::AgxPunchy => "AgX punchy",
            ToneOperator::PbrNeutral => "Khronos PBR Neutral",
        }
    }

    /// Whether the operator reads [`ToneSettings::white_point`].
    pub fn uses_white_point(self) -> bool {
        self == ToneOperator::Reinhard
    }

    /// The operator's equation and its reference, for the help and the hover text.
    pub fn formula(self) -> &'static str {
        match self {
            ToneOperator::Clip => "min(max(x, 0), 1) per channel: what the display does anyway.",
            ToneOperator::Reinhard => {
                "x (1 + x / W²) / (1 + x) per channel, W the white point (maps to 1), clamped. \
                 Reinhard, Stark, Shirley, Ferwerda 2002, eq. 4 (the paper maps luminance)."
            }
            ToneOperator::AcesNarkowicz => {
                "x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14) per channel, clamped. \
                 Narkowicz 2015, \"ACES Filmic Tone Mapping Curve\" (pre-exposed: 1 maps to 0.8)."
            }
            ToneOperator::AcesHill => {
                "M_out · f(M_in · x), f(v) = (v (v + 0.0245786) - 0.000090537) / \
                 (v (0.983729 v + 0.432951) + 0.238081), clamped; M_in: sRGB to AP1 with RRT \
                 saturation, M_out: ODT saturation to sRGB. Stephen Hill's fit, BakingLab ACES.hlsl."
            }
            ToneOperator::Agx => {
                "sRGB to Rec.2020, AgX inset, log2 between -12.47 and +4.03 EV (0.18 · 2^-10 .. \
                 0.18 · 2^6.5) to 0..1, 6th-order sigmoid fit, outset, ^2.2, Rec.2020 to sRGB, \
                 clamped. three.js's AgXToneMapping (Filament's matrices, bwrensch's fit)."
            }
            ToneOperator::AgxPunchy => {
                "AgX, with the punchy look after the sigmoid: y = max(s, 0)^1.35, then \
                 luma(s) + 1.4 (y - luma(s)). Filament's agxLook (PUNCHY)."
            }
            ToneOperator::PbrNeutral => {
                "x - offset (offset = m - 6.25 m² for the smallest channel m < 0.08, else 0.04); \
                 above a peak p of 0.76 the peak compresses to 1 - 0.24² / (p - 0.52) and the \
                 colour desaturates towards it. KhronosGroup/ToneMapping, pbrNeutral.glsl."
            }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scene_file_names_each_operator_in_snake_case() {
        let names = [
            "clip",
            "reinhard",
            "aces_narkowicz",
            "aces_hill",
            "agx",
            "agx_punchy",
            "pbr_neutral",
        ];
        for (operator, name) in ToneOperator::ALL.into_iter().zip(names) {
            let text = format!("(operator: {name}, exposure_ev: 1.5)");
            let read: ToneSettings = ron::from_str(&text).expect("a known operator");
            assert_eq!(read.operator, operator, "{name}");
            assert_eq!(read.white_point, 4.0, "the white point defaults");
            assert_eq!(ron::to_string(&operator).expect("serialises"), name);
        }
        assert!(ron::from_str::<ToneSettings>("(operator: filmic)").is_err());
    }

    #[test]
    fn ids_are_the_places_in_all() {
        for (i, operator) in ToneOperator::ALL.into_iter().enumerate() {
            assert_eq!(operator.id() as usize, i);
        }
        assert_eq!(
            ToneOperator::ALL
                .iter()
                .filter(|o| o.uses_white_point())
                .count(),
            1
        );
    }
}
