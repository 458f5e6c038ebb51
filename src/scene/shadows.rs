//! How shadows are drawn: the shadow-map settings of a scene (`settings.shadows` in files).

use std::ops::RangeInclusive;

use serde::{Deserialize, Serialize};

/// Shadow-map sides the renderer accepts: powers of two in this range (the device's
/// `max_texture_dimension_2d` may refuse the top of it; the renderer says so).
pub const SHADOW_RESOLUTIONS: RangeInclusive<u32> = 256..=4096;

/// How many lights may cast shadows at once (every light the shaders have room for).
pub const MAX_SHADOW_CASTERS: usize = super::MAX_LIGHTS;

/// Which shadow technique the scene is drawn with. In files: `technique: map`. (Ray-traced
/// shadows are the reference to compare with, not a way to draw the window: `render --shadows
/// traced` and the split view's "traced reference" side draw them through the CPU reference.)
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShadowTechnique {
    /// No shadows: every light reaches every surface that faces it.
    #[default]
    Off,
    /// Shadow maps: depth rendered from each casting light, compared per pixel (per vertex
    /// for the per-vertex models, at the centroid for Flat).
    Map,
}

impl ShadowTechnique {
    pub const ALL: [ShadowTechnique; 2] = [ShadowTechnique::Off, ShadowTechnique::Map];

    /// As on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            ShadowTechnique::Off => "off",
            ShadowTechnique::Map => "map",
        }
    }
}

/// Percentage-closer filtering: which weighting of the map's depth comparisons around a
/// lookup gives its visibility. In files: `kernel: "hard"`, `"3x3"`, `"5x5"` or `"poisson"`.
/// All but hard are sampled through a linear comparison sampler, each tap the bilinear
/// weighting of 2×2 texels' comparisons, so their edges ramp smoothly (continuous, piecewise
/// linear in the lookup's place); `shading::shadow_filter` is their CPU reference.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub enum PcfKernel {
    /// One comparison, of the texel under the lookup: a hard, aliased edge; what the ray-traced
    /// reference shows.
    Hard,
    /// A 3-texel-wide tent, (1 2 1)/4 per axis over unit steps, in 4 bilinear taps (Castaño
    /// 2013): the edge ramps over about 3 texels.
    #[default]
    Box3,
    /// A 5-texel-wide kernel, (1 3 4 3 1)/12 per axis over unit steps, in 9 bilinear taps
    /// (Castaño 2013, The Witness's filter): the edge ramps over about 5 texels.
    Box5,
    /// 16 bilinear taps on a Poisson disc of radius 2.5 texels: a round footprint, its edge
    /// as soft as 5×5's.
    Poisson,
}

impl PcfKernel {
    pub const ALL: [PcfKernel; 4] = [
        PcfKernel::Hard,
        PcfKernel::Box3,
        PcfKernel::Box5,
        PcfKernel::Poisson,
    ];

    /// As in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            PcfKernel::Hard => "hard",
            PcfKernel::Box3 => "3x3",
            PcfKernel::Box5 => "5x5",
            PcfKernel::Poisson => "poisson",
        }
    }

    /// Comparison-sampler taps per lookup (each but hard's a bilinear 2×2 comparison).
    pub fn taps(self) -> u32 {
        match self {
            PcfKernel::Hard => 1,
            PcfKernel::Box3 => 4,
            PcfKernel::Box5 => 9,
            PcfKernel::Poisson => 16,
        }
    }

    /// The id the shaders know the kernel by: its place in [`PcfKernel::ALL`].
    pub fn id(self) -> u32 {
        Self::ALL.iter().position(|&k| k == self).unwrap_or(0) as u32
    }

    /// Upper-case name, for the WGSL prelude's `PCF_*` constants.
    pub fn constant_name(self) -> &'static str {
        match self {
            PcfKernel::Hard => "HARD",
            PcfKernel::Box3 => "BOX3",
            PcfKernel::Box5 => "BOX5",
            PcfKernel::Poisson => "POISSON",
        }
    }
}

impl From<PcfKernel> for String {
    fn from(kernel: PcfKernel) -> Self {
        kernel.name().to_owned()
    }
}

impl TryFrom<String> for PcfKernel {
    type Error = String;

    fn try_from(name: String) -> Result<Self, Self::Error> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| {
                let valid: Vec<_> = Self::ALL.iter().map(|k| k.name()).collect();
                format!(
                    "shadows.kernel: unknown kernel '{name}' (valid: {})",
                    valid.join(", ")
                )
            })
    }
}

impl std::str::FromStr for PcfKernel {
    type Err = String;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Self::try_from(name.to_owned())
    }
}

/// Which faces the depth pass draws. Culling front faces moves the stored depth to the back of
/// closed objects, so a lit surface never compares against itself (no acne on it), at the cost
/// of light leaking where objects touch. In files: `cull: back`, `front` or `none`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShadowCull {
    #[default]
    Back,
    Front,
    None,
}

impl ShadowCull {
    pub const ALL: [ShadowCull; 3] = [ShadowCull::Back, ShadowCull::Front, ShadowCull::None];

    pub fn label(self) -> &'static str {
        match self {
            ShadowCull::Back => "back faces",
            ShadowCull::Front => "front faces",
            ShadowCull::None => "none",
        }
    }
}

/// `settings.shadows` in a scene file:
///
/// ```text
/// shadows: (technique: map, resolution: 2048, constant_bias: 0.002, slope_bias: 0.01,
///           kernel: "3x3", cull: back),
/// ```
///
/// The comparison is `lit = depth_from_light − bias ≤ stored depth`, with `bias =
/// constant_bias + slope_bias · k · tan θ` (θ the angle between N and L, tan θ clamped to 10; k
/// the kernel's reach, 1 for hard, 4 to 7 for the soft kernels, `shading::shadow_filter::
/// slope_scale`, whose far taps would otherwise fail on a lit slope), in
/// the map's linear depth: the distance from the light over its far distance for spot and point
/// lights, the depth across the fitted box for a directional one (`scene::LightView`), so one
/// bias means the same everywhere in a map. Too little bias
/// shows acne (a surface shadowing itself in stripes); too much detaches shadows from their
/// casters (peter-panning).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ShadowSettings {
    pub technique: ShadowTechnique,
    /// Side of each map in texels: a power of two in 256..=4096.
    pub resolution: u32,
    /// Bias added everywhere, in light-depth units; ≥ 0.
    pub constant_bias: f32,
    /// Bias per unit of tan θ, so grazing surfaces get more; ≥ 0.
    pub slope_bias: f32,
    pub kernel: PcfKernel,
    /// Faces the depth pass culls.
    pub cull: ShadowCull,
}

impl Default for ShadowSettings {
    fn default() -> Self {
        Self {
            technique: ShadowTechnique::Off,
            resolution: 2048,
            constant_bias: 0.002,
            slope_bias: 0.01,
            kernel: PcfKernel::Box3,
            cull: ShadowCull::Back,
        }
    }
}

impl ShadowSettings {
    /// Why these values cannot be drawn, as (field under `shadows`, why).
    pub fn check(&self) -> Result<(), (String, String)> {
        let r = self.resolution;
        if !r.is_power_of_two() || !SHADOW_RESOLUTIONS.contains(&r) {
            return Err((
                "resolution".into(),
                format!(
                    "is {r}, expected a power of two in {}..={}",
                    SHADOW_RESOLUTIONS.start(),
                    SHADOW_RESOLUTIONS.end()
                ),
            ));
        }
        for (field, bias) in [
            ("constant_bias", self.constant_bias),
            ("slope_bias", self.slope_bias),
        ] {
            if !(bias.is_finite() && bias >= 0.0) {
                return Err((field.into(), format!("is {bias}, expected a number ≥ 0")));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernels_round_trip_by_name_and_unknown_ones_are_named() {
        for kernel in PcfKernel::ALL {
            let text = ron::to_string(&kernel).expect("serialises");
            let back: PcfKernel = ron::from_str(&text).expect("parses");
            assert_eq!(back, kernel, "{text}");
        }
        let err = ron::from_str::<PcfKernel>("\"7x7\"").expect_err("unknown");
        assert!(err.to_string().contains("unknown kernel '7x7'"), "{err}");
    }

    #[test]
    fn bad_values_name_their_field() {
        let bad = [
            (
                ShadowSettings {
                    resolution: 1000,
                    ..ShadowSettings::default()
                },
                "resolution",
            ),
            (
                ShadowSettings {
                    resolution: 8192,
                    ..ShadowSettings::default()
                },
                "resolution",
            ),
            (
                ShadowSettings {
                    constant_bias: -0.1,
                    ..ShadowSettings::default()
                },
                "constant_bias",
            ),
            (
                ShadowSettings {
                    slope_bias: f32::NAN,
                    ..ShadowSettings::default()
                },
                "slope_bias",
            ),
        ];
        for (settings, field) in bad {
            assert_eq!(settings.check().map_err(|(f, _)| f), Err(field.into()));
        }
        assert_eq!(ShadowSettings::default().check(), Ok(()));
    }
}
