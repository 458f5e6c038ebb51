//! Which environment lights the scene and how: `settings.environment` in a scene file.

use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::ShippedEnvironment;

/// The environment's radiance is multiplied by this.
pub const INTENSITY_RANGE: RangeInclusive<f32> = 0.0..=1000.0;
/// The turn about +Y, in degrees (counter-clockwise seen from above).
pub const ROTATION_RANGE: RangeInclusive<f32> = -360.0..=360.0;
/// The background's blur, as a GGX roughness: 0 sharp, 1 the widest lobe.
pub const BACKGROUND_BLUR_RANGE: RangeInclusive<f32> = 0.0..=1.0;

/// Where the environment's radiance comes from.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EnvironmentSource {
    /// No environment: only the scene's lights (today's images).
    #[default]
    None,
    /// The built-in procedural sky ([`super::ProceduralSky`]): needs no file.
    Sky,
    /// One of the shipped HDRIs: `shipped(studio)`.
    Shipped(ShippedEnvironment),
    /// An equirectangular `.hdr` or `.exr` file; a relative path is relative to the scene
    /// file's folder. `file("hdri/hall.exr")`.
    File(PathBuf),
}

/// What is drawn where no object covers the view.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EnvironmentBackground {
    /// `settings.background`, as without an environment.
    #[default]
    Colour,
    /// The environment itself, blurred by `background_blur`.
    Environment,
}

/// How the environment's diffuse (the irradiance E at a normal) is computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum IrradianceMethod {
    /// The irradiance cube, convolved over every texel: exact up to its resolution.
    #[default]
    Convolved,
    /// Nine spherical-harmonic coefficients (Ramamoorthi & Hanrahan 2001): smooth and cheap,
    /// but it rings under a sun or studio lights (up to 229 % off on the shipped studio).
    Sh9,
}

impl IrradianceMethod {
    pub const ALL: [IrradianceMethod; 2] = [IrradianceMethod::Convolved, IrradianceMethod::Sh9];

    pub fn label(self) -> &'static str {
        match self {
            IrradianceMethod::Convolved => "convolved cube",
            IrradianceMethod::Sh9 => "SH9 (9 coefficients)",
        }
    }
}

/// How a model's environment specular is found: the lobe's mean radiance, times its energy.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SpecularMethod {
    /// One lookup of a map prefiltered ahead (the split sum for Cook–Torrance, the lobe cube
    /// for Phong and Blinn): cheap, but its lobe is the round one of N = V = R, where the true
    /// lobe at N·V < 1 is narrower across the plane of incidence and cut by the horizon.
    #[default]
    Prefiltered,
    /// Filtered importance sampling (Colbert & Křivánek 2007): `SAMPLED_SPECULAR_SAMPLES`
    /// directions drawn from the model's own lobe at this N and V, each read from the source
    /// cube's mip that its share of the lobe covers. The lobe's true shape, at ~64 lookups.
    Sampled,
}

impl SpecularMethod {
    pub const ALL: [SpecularMethod; 2] = [SpecularMethod::Prefiltered, SpecularMethod::Sampled];

    pub fn label(self) -> &'static str {
        match self {
            SpecularMethod::Prefiltered => "prefiltered (1 lookup)",
            SpecularMethod::Sampled => "sampled lobe (64 lookups)",
        }
    }
}

/// `environment: (source: shipped(studio), intensity: 1.0, rotation_deg: 90.0,
/// background: environment, background_blur: 0.2)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnvironmentSettings {
    pub source: EnvironmentSource,
    /// Scales the environment's radiance (lighting and background alike).
    pub intensity: f32,
    /// Turns the environment about +Y by this many degrees, counter-clockwise seen from above.
    pub rotation_deg: f32,
    pub background: EnvironmentBackground,
    /// The background's blur, 0–1: the prefiltered level shown, as a perceptual roughness
    /// (GGX α = blur², so equal steps look like equal steps of blur; 0 sharp, 1 α = 1).
    pub background_blur: f32,
    /// How the diffuse's irradiance is computed: `convolved` (default) or `sh9`.
    pub irradiance: IrradianceMethod,
    /// How the specular is found: `prefiltered` (default) or `sampled`.
    pub specular: SpecularMethod,
}

impl Default for EnvironmentSettings {
    fn default() -> Self {
        Self {
            source: EnvironmentSource::None,
            intensity: 1.0,
            rotation_deg: 0.0,
            background: EnvironmentBackground::Colour,
            background_blur: 0.0,
            irradiance: IrradianceMethod::Convolved,
            specular: SpecularMethod::Prefiltered,
        }
    }
}

impl EnvironmentSettings {
    /// Whether an environment is chosen (it lights the scene once its image is read).
    pub fn is_on(&self) -> bool {
        self.source != EnvironmentSource::None
    }

    /// Whether the chosen environment is drawn behind the scene instead of the colour.
    pub fn shows_background(&self) -> bool {
        self.is_on() && self.background == EnvironmentBackground::Environment
    }

    /// Why these settings cannot be used, as (field under `environment`, why).
    pub fn check(&self) -> Result<(), (String, String)> {
        let range = |field: &str, value: f32, range: &RangeInclusive<f32>, what: &str| {
            if range.contains(&value) {
                Ok(())
            } else {
                Err((
                    field.to_owned(),
                    format!(
                        "is {value}, expected {what} in {}..={}",
                        range.start(),
                        range.end()
                    ),
                ))
            }
        };
        range("intensity", self.intensity, &INTENSITY_RANGE, "a factor")?;
        range(
            "rotation_deg",
            self.rotation_deg,
            &ROTATION_RANGE,
            "degrees",
        )?;
        range(
            "background_blur",
            self.background_blur,
            &BACKGROUND_BLUR_RANGE,
            "a roughness",
        )?;
        if let EnvironmentSource::File(path) = &self.source
            && path.as_os_str().is_empty()
        {
            return Err((
                "source".into(),
                "is file(\"\"), expected the path of an equirectangular .hdr or .exr file \
                 (or sky, none, or shipped(studio), shipped(sunset), …)"
                    .into(),
            ));
        }
        Ok(())
    }

    /// Makes a relative `file(…)` path relative to `folder` (the scene file's) instead of the
    /// working directory; returns what the file said where it changed.
    pub fn resolve_path(&mut self, folder: &Path) -> Option<PathBuf> {
        match &mut self.source {
            EnvironmentSource::File(path)
                if path.is_relative() && !folder.as_os_str().is_empty() =>
            {
                let written = std::mem::take(path);
                *path = folder.join(&written);
                Some(written)
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_field_defaults_and_parses() {
        let old: EnvironmentSettings = ron::from_str("()").expect("empty");
        assert_eq!(old, EnvironmentSettings::default());
        assert_eq!(old.source, EnvironmentSource::None);
        let new: EnvironmentSettings = ron::from_str(
            "(source: shipped(studio), intensity: 2.0, rotation_deg: 90.0, \
             background: environment, background_blur: 0.25)",
        )
        .expect("new");
        assert_eq!(
            new.source,
            EnvironmentSource::Shipped(ShippedEnvironment::Studio)
        );
        assert_eq!(new.intensity, 2.0);
        assert_eq!(new.background, EnvironmentBackground::Environment);
        assert!(new.check().is_ok());
        let file: EnvironmentSettings =
            ron::from_str("(source: file(\"hdri/hall.exr\"))").expect("file");
        assert_eq!(file.source, EnvironmentSource::File("hdri/hall.exr".into()));
        let sky: EnvironmentSettings = ron::from_str("(source: sky)").expect("sky");
        assert_eq!(sky.source, EnvironmentSource::Sky);
        let back: EnvironmentSettings =
            ron::from_str(&ron::to_string(&new).expect("writes")).expect("reads back");
        assert_eq!(back, new);
    }

    #[test]
    fn out_of_range_values_are_refused_by_field() {
        for (text, field) in [
            ("(intensity: -1.0)", "intensity"),
            ("(intensity: NaN)", "intensity"),
            ("(rotation_deg: 400.0)", "rotation_deg"),
            ("(rotation_deg: inf)", "rotation_deg"),
            ("(background_blur: 1.5)", "background_blur"),
            ("(source: file(\"\"))", "source"),
        ] {
            let s: EnvironmentSettings = ron::from_str(text).expect(text);
            let (got, message) = s.check().expect_err(text);
            assert_eq!(got, field, "{text}: {message}");
        }
    }

    #[test]
    fn a_relative_file_is_found_beside_the_scene() {
        let mut s = EnvironmentSettings {
            source: EnvironmentSource::File("hdri/a.exr".into()),
            ..Default::default()
        };
        assert_eq!(
            s.resolve_path(Path::new("scenes")),
            Some("hdri/a.exr".into())
        );
        assert_eq!(
            s.source,
            EnvironmentSource::File(Path::new("scenes").join("hdri/a.exr"))
        );
    }

    #[test]
    fn a_scene_file_names_the_environments_bad_field() {
        let parse = |text: &str| crate::scene::parse_scene(text, Path::new("env.ron"));
        let scene = parse("(settings: (environment: (source: shipped(park), rotation_deg: 45.0)))")
            .expect("loads");
        assert_eq!(
            scene.settings.environment.source,
            EnvironmentSource::Shipped(ShippedEnvironment::Park)
        );
        let bad = parse("(settings: (environment: (intensity: -2.0)))").expect_err("refused");
        assert!(
            bad.to_string().contains("settings.environment.intensity"),
            "{bad}"
        );
        let typo = parse("(settings: (environment: (source: shipped(studoi))))").expect_err("typo");
        assert!(typo.to_string().contains("studio"), "{typo}");
        let relative =
            parse("(settings: (environment: (source: file(\"hdri/a.hdr\"))))").expect("loads");
        assert_eq!(
            relative.settings.environment.source,
            EnvironmentSource::File("hdri/a.hdr".into()),
            "a scene file without a folder keeps the path as written"
        );
    }
}
