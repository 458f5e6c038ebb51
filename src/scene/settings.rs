use glam::Vec3;
use serde::{Deserialize, Serialize};

use std::ops::RangeInclusive;

use super::limits::LIGHT_MARKER_SIZES;
use super::{AoSettings, EnvironmentSettings, RadiositySettings, ShadowSettings, ToneSettings};

/// Which shading model draws the scene: a row of the model table in `shading::model`, which
/// gives each model its name (as written in files), its equations and its shaders. Scene data
/// only carries the choice, so this is a bare index; its names, parsing and serde live with
/// the table, and `ShadingModel::ALL` lists them. The default is the table's first row.
#[derive(Clone, Copy, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ShadingModel(pub(crate) u8);

/// What a lit model writes: the full sum or one of its terms alone, or the normal it lights
/// with. In files it is the kebab-case name: `term: specular`. `TermView::pick` (in
/// `shading`) computes it; `view_term` in `shaders/common.wgsl` is the same switch.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TermView {
    /// ambient + diffuse + specular.
    #[default]
    Full,
    Ambient,
    Diffuse,
    Specular,
    /// The unit normal the model lights with (interpolated per fragment, per vertex for
    /// Gouraud, the face normal for Flat) as the colour `n·0.5 + 0.5`, written as is: no
    /// sRGB encoding in linear mode.
    Normals,
    /// The shadow factor alone, as grey: the mean over the enabled lights that cast shadows of
    /// each one's visibility (1 lit, 0 in shadow; 0 also where the surface faces away from the
    /// light, its attached shadow). White where no light casts shadows. Written as is.
    Shadow,
    /// The ambient-occlusion factor alone, as grey (1 open, 0 enclosed), before `intensity`.
    /// White where AO is off. Written as is.
    Ao,
    /// Only the environment's diffuse: Kd · E(N) / π (black without an environment).
    EnvDiffuse,
    /// Only the environment's specular: the model's own lobe over the environment (the split
    /// sum for Cook–Torrance; black without an environment).
    EnvSpecular,
    /// The full sum's luminance after exposure as false colour, in bands of stops below the
    /// display's white (red where it clips): `shading::tone::false_colour`.
    Luminance,
}

impl TermView {
    /// In this order; a view's index is its id on the GPU (`TERM_*` in the WGSL prelude).
    pub const ALL: [TermView; 10] = [
        TermView::Full,
        TermView::Ambient,
        TermView::Diffuse,
        TermView::Specular,
        TermView::Normals,
        TermView::Shadow,
        TermView::Ao,
        TermView::EnvDiffuse,
        TermView::EnvSpecular,
        TermView::Luminance,
    ];

    pub fn label(self) -> &'static str {
        match self {
            TermView::Full => "full",
            TermView::Ambient => "ambient",
            TermView::Diffuse => "diffuse",
            TermView::Specular => "specular",
            TermView::Normals => "normals",
            TermView::Shadow => "shadow",
            TermView::Ao => "ao",
            TermView::EnvDiffuse => "env-diffuse",
            TermView::EnvSpecular => "env-specular",
            TermView::Luminance => "luminance",
        }
    }

    /// The id the shaders know the view by: its place in [`TermView::ALL`].
    pub fn id(self) -> u32 {
        Self::ALL.iter().position(|&t| t == self).unwrap_or(0) as u32
    }

    /// One sentence on what the view shows, in terms of the equation.
    pub fn summary(self) -> &'static str {
        match self {
            TermView::Full => "The whole equation: Σ f·(Ka·La + diffuse + specular).",
            TermView::Ambient => "Only Σ f·Ka·La: the light that arrives from everywhere.",
            TermView::Diffuse => {
                "Only Σ f·N·L·Kd·Ld (Toon: N·L in bands): light scattered equally in all directions."
            }
            TermView::Specular => "Only Σ f·lobe·Ls: the highlight.",
            TermView::Normals => {
                "The normal N the model lights with, as colour N·0.5 + 0.5 (x red, y green, z blue), written without sRGB encoding."
            }
            TermView::Shadow => {
                "The shadow factor alone: white where every shadow-casting light reaches the point, black where none does (or the surface faces away from it)."
            }
            TermView::Ao => {
                "The ambient-occlusion factor alone: white in the open, darker where nearby geometry hides the sky."
            }
            TermView::EnvDiffuse => {
                "Only the environment's diffuse, Kd·E(N)/π: the irradiance from every direction above the surface (black without an environment)."
            }
            TermView::EnvSpecular => {
                "Only the environment's specular: the model's own lobe over the environment (Cook–Torrance: the split sum), black without an environment."
            }
            TermView::Luminance => {
                "The full sum's luminance after exposure, in false colour by stops below white: black < −8, blue −8…−5, cyan −5…−3, grey −3…−2 (middle grey), green −2…−1, yellow −1…0, red at white and above (what the clip operator clips)."
            }
        }
    }

    /// How the view's value is encoded: normals are always written as they are.
    pub fn encoding(self, output: OutputMode) -> OutputMode {
        match self {
            TermView::Normals | TermView::Shadow | TermView::Ao => OutputMode::Display,
            _ => output,
        }
    }
}

/// The GGX α the renderer uses: a `roughness` setting is clamped to this range.
pub const ROUGHNESS_RANGE: RangeInclusive<f32> = 0.02..=1.0;

/// The band counts the toon model accepts; a setting outside is clamped.
pub const TOON_BANDS: RangeInclusive<u32> = 2..=16;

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

/// How a shaded colour becomes a pixel. Its index in [`OutputMode::ALL`] is its id on the GPU.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum OutputMode {
    /// The result is written as the display value, as OpenGL's fixed function did; the teapots.c
    /// table was tuned for this.
    #[default]
    Display,
    /// Inputs are linear; the result is encoded to sRGB.
    Linear,
}

impl OutputMode {
    pub const ALL: [OutputMode; 2] = [OutputMode::Display, OutputMode::Linear];

    /// The id the shaders know the mode by (`OUTPUT_*` in the WGSL prelude).
    pub fn id(self) -> u32 {
        Self::ALL.iter().position(|&m| m == self).unwrap_or(0) as u32
    }

    /// Upper-case name, for the WGSL prelude's constants.
    pub fn constant_name(self) -> &'static str {
        match self {
            OutputMode::Display => "DISPLAY",
            OutputMode::Linear => "LINEAR",
        }
    }
}

/// How the scene is drawn.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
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
    /// Shadow maps, or none. `shadows: (technique: map, resolution: 2048)`.
    pub shadows: ShadowSettings,
    /// Ambient occlusion, or none. `ambient_occlusion: (technique: ssao, radius: 0.5)`.
    pub ambient_occlusion: AoSettings,
    /// Global illumination by progressive radiosity: its method, stop criterion and what the
    /// viewport shows. `radiosity: (view: radiosity, method: raycast)`.
    pub radiosity: RadiositySettings,
    /// Exposure and tone mapping of the linear radiance. `tone: (operator: clip)`.
    pub tone: ToneSettings,
    /// The environment that lights the scene and can be its background (none by default).
    /// `environment: (source: shipped(studio), intensity: 1.0, rotation_deg: 0.0)`.
    pub environment: EnvironmentSettings,
}

impl Default for RenderSettings {
    fn default() -> Self {
        Self {
            model: ShadingModel::default(),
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
            shadows: ShadowSettings::default(),
            ambient_occlusion: AoSettings::default(),
            radiosity: RadiositySettings::default(),
            tone: ToneSettings::default(),
            environment: EnvironmentSettings::default(),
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
    /// Why these settings cannot be drawn, as (field under `settings`, why); the effects'
    /// own checks included.
    pub fn check(&self) -> Result<(), (String, String)> {
        if let Some(r) = self.roughness
            && !ROUGHNESS_RANGE.contains(&r)
        {
            return Err((
                "roughness".into(),
                format!(
                    "is Some({r}), expected Some(α) with α in {}..={} (or None: from each \
                     material's shininess)",
                    ROUGHNESS_RANGE.start(),
                    ROUGHNESS_RANGE.end()
                ),
            ));
        }
        let b = self.background;
        if !(b.is_finite() && b.min_element() >= 0.0 && b.max_element() <= 1.0) {
            return Err((
                "background".into(),
                format!("is {b}, expected a colour with each channel in 0..=1"),
            ));
        }
        let size = self.light_marker_size;
        if !LIGHT_MARKER_SIZES.contains(&size) {
            return Err((
                "light_marker_size".into(),
                format!(
                    "is {size}, expected a size in scene units in {}..={}",
                    LIGHT_MARKER_SIZES.start(),
                    LIGHT_MARKER_SIZES.end()
                ),
            ));
        }
        let within = |name: &str, r: Result<(), (String, String)>| {
            r.map_err(|(field, m)| (format!("{name}.{field}"), m))
        };
        within("shadows", self.shadows.check())?;
        within("ambient_occlusion", self.ambient_occlusion.check())?;
        within("radiosity", self.radiosity.check())?;
        within("tone", self.tone.check())?;
        within("environment", self.environment.check())
    }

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
        assert_eq!(new.model.name(), "cook-torrance");
        assert!(new.energy_normalised);
        assert_eq!(new.roughness(), Some(0.3));
        assert_eq!(new.toon_bands(), 16, "clamped to 2..=16");
        assert_eq!(new.term, TermView::Specular);
        let text = ron::to_string(&new).expect("serialises");
        assert!(text.contains("term:specular"), "{text}");
    }
}
