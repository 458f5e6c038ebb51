//! How ambient occlusion is drawn: `settings.ambient_occlusion` in scene files.

use std::ops::RangeInclusive;

use serde::{Deserialize, Serialize};

/// Hemisphere samples per pixel that SSAO accepts.
pub const AO_SAMPLES: RangeInclusive<u32> = 4..=64;

/// Blur radius in pixels that SSAO accepts (0: no blur).
pub const AO_BLUR: RangeInclusive<u32> = 0..=8;

/// Which ambient-occlusion technique the scene is drawn with. In files: `technique: ssao`.
/// (Ray-traced AO is the reference to compare with: `render --ao traced` and the split view's
/// "traced reference" side draw it through the CPU reference.)
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AoTechnique {
    #[default]
    Off,
    /// Screen-space AO: hemisphere samples around each pixel's surface point, tested against
    /// the depth of what the camera sees.
    Ssao,
}

impl AoTechnique {
    pub const ALL: [AoTechnique; 2] = [AoTechnique::Off, AoTechnique::Ssao];

    pub fn name(self) -> &'static str {
        match self {
            AoTechnique::Off => "off",
            AoTechnique::Ssao => "ssao",
        }
    }
}

/// At which resolution SSAO estimates and blurs A. In files: `resolution: half` or `full`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AoResolution {
    /// Half width and half height (rounded up): the pre-pass, the estimate and the blur cost
    /// about a quarter, and the lit models' depth-aware upsample brings A back to every pixel
    /// without carrying it across an object's outline. The default, so files written before the setting existed draw it.
    #[default]
    Half,
    /// Every pixel: the estimate and the blur at the target's size, for comparison.
    Full,
}

impl AoResolution {
    pub const ALL: [AoResolution; 2] = [AoResolution::Half, AoResolution::Full];

    pub fn name(self) -> &'static str {
        match self {
            AoResolution::Half => "half",
            AoResolution::Full => "full",
        }
    }

    /// Target pixels per SSAO pixel along each axis.
    pub fn step(self) -> u32 {
        match self {
            AoResolution::Half => 2,
            AoResolution::Full => 1,
        }
    }

    /// The size SSAO estimates at for a target of `size` (half rounds up, so every target
    /// pixel has an SSAO pixel at or before it).
    pub fn working_size(self, size: [u32; 2]) -> [u32; 2] {
        let step = self.step();
        size.map(|s| s.div_ceil(step))
    }
}

/// What the AO factor darkens. In files: `applies_to: ambient` or `all`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AoTarget {
    /// Only the ambient term: AO estimates how much of the light from everywhere reaches a
    /// point, which is what the ambient term stands for.
    #[default]
    Ambient,
    /// Every term: not physically meant (direct light is shadowed by shadows, not AO), but
    /// what many games do for a stronger look.
    All,
}

/// `settings.ambient_occlusion` in a scene file:
///
/// ```text
/// ambient_occlusion: (technique: ssao, radius: 0.5, intensity: 1.0, samples: 16, blur: 2,
///                     applies_to: ambient, resolution: half),
/// ```
///
/// The AO factor at a point is the cosine-weighted share of its hemisphere (around N) from
/// which a ray travels `radius` without hitting anything: 1 in the open, 0.5 at the foot of
/// a tall wall. What is drawn is `1 − intensity · (1 − factor)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AoSettings {
    pub technique: AoTechnique,
    /// How far occluders count, in scene units; > 0.
    pub radius: f32,
    /// 0..=1: 1 is the factor itself, 0 no darkening.
    pub intensity: f32,
    /// SSAO's hemisphere samples per pixel, 4..=64.
    pub samples: u32,
    /// SSAO's blur radius in SSAO's pixels (at half resolution, two target pixels each),
    /// 0..=8 (depth-aware, so edges stay sharp).
    pub blur: u32,
    pub applies_to: AoTarget,
    /// SSAO's working resolution: half (the default) or full.
    pub resolution: AoResolution,
}

impl Default for AoSettings {
    fn default() -> Self {
        Self {
            technique: AoTechnique::Off,
            radius: 0.5,
            intensity: 1.0,
            samples: 16,
            blur: 2,
            applies_to: AoTarget::Ambient,
            resolution: AoResolution::Half,
        }
    }
}

impl AoSettings {
    /// Why these values cannot be drawn, as (field under `ambient_occlusion`, why).
    pub fn check(&self) -> Result<(), (String, String)> {
        if !(self.radius.is_finite() && self.radius > 0.0) {
            return Err((
                "radius".into(),
                format!("is {}, expected a distance > 0", self.radius),
            ));
        }
        if !(0.0..=1.0).contains(&self.intensity) {
            return Err((
                "intensity".into(),
                format!("is {}, expected 0..=1", self.intensity),
            ));
        }
        for (field, value, range) in [
            ("samples", self.samples, AO_SAMPLES),
            ("blur", self.blur, AO_BLUR),
        ] {
            if !range.contains(&value) {
                return Err((
                    field.into(),
                    format!("is {value}, expected {}..={}", range.start(), range.end()),
                ));
            }
        }
        Ok(())
    }

    /// What is drawn for an AO factor: `1 − intensity · (1 − factor)`.
    pub fn darkening(&self, factor: f32) -> f32 {
        1.0 - self.intensity * (1.0 - factor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_values_name_their_field() {
        let bad = [
            (
                AoSettings {
                    radius: 0.0,
                    ..AoSettings::default()
                },
                "radius",
            ),
            (
                AoSettings {
                    intensity: 1.5,
                    ..AoSettings::default()
                },
                "intensity",
            ),
            (
                AoSettings {
                    samples: 2,
                    ..AoSettings::default()
                },
                "samples",
            ),
            (
                AoSettings {
                    blur: 9,
                    ..AoSettings::default()
                },
                "blur",
            ),
        ];
        for (settings, field) in bad {
            assert_eq!(settings.check().map_err(|(f, _)| f), Err(field.into()));
        }
        assert_eq!(AoSettings::default().check(), Ok(()));
    }

    #[test]
    fn half_resolution_rounds_up_and_full_keeps_the_size() {
        assert_eq!(AoResolution::Half.working_size([1400, 880]), [700, 440]);
        assert_eq!(AoResolution::Half.working_size([1401, 1]), [701, 1]);
        assert_eq!(AoResolution::Full.working_size([1401, 881]), [1401, 881]);
    }

    #[test]
    fn a_file_without_a_resolution_draws_at_half_and_either_value_reads_back() {
        let old: AoSettings = ron::from_str("(technique: ssao, blur: 3)").expect("old fields");
        assert_eq!(old.resolution, AoResolution::Half);
        for resolution in AoResolution::ALL {
            let text = format!("(resolution: {})", resolution.name());
            let read: AoSettings = ron::from_str(&text).expect("resolution");
            assert_eq!(read.resolution, resolution);
        }
        assert!(ron::from_str::<AoSettings>("(resolution: quarter)").is_err());
    }
}
