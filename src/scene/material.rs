use glam::Vec3;
use serde::{Deserialize, Serialize};

/// A Phong-style material. Colours are RGB in 0..1; whether they are display values or linear
/// depends on [`crate::scene::OutputMode`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Material {
    pub name: String,
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
    /// The specular exponent itself (teapots.c's `shine × 128`), not the 0..1 fraction.
    pub shininess: f32,
    /// Light the surface gives off itself (radiosity's E, per unit area), not bounded by 1. Only
    /// the radiosity solution uses it: the local models light with the scene's lights.
    pub emission: Vec3,
}

impl Default for Material {
    /// A plain grey plastic; what a field missing from a file falls back to. (Not taken from the
    /// library: parsing the library uses this default, so that would recurse.)
    fn default() -> Self {
        Self {
            name: "custom".into(),
            ambient: Vec3::splat(0.1),
            diffuse: Vec3::splat(0.6),
            specular: Vec3::splat(0.5),
            shininess: 32.0,
            emission: Vec3::ZERO,
        }
    }
}

impl Material {
    /// Why the material cannot be drawn, as (field under `material`, why).
    pub fn check(&self) -> Result<(), (String, String)> {
        for (field, colour) in [
            ("ambient", self.ambient),
            ("diffuse", self.diffuse),
            ("specular", self.specular),
            ("emission", self.emission),
        ] {
            if !colour.is_finite() || colour.min_element() < 0.0 {
                return Err((
                    field.into(),
                    format!("is {colour}, expected finite numbers ≥ 0"),
                ));
            }
        }
        if !(self.shininess.is_finite() && self.shininess >= 0.0) {
            return Err((
                "shininess".into(),
                format!("is {}, expected a number ≥ 0", self.shininess),
            ));
        }
        Ok(())
    }
}

/// `"black rubber"` → `"black-rubber"`: the form used on the command line and in files.
pub fn kebab_case(name: &str) -> String {
    name.trim()
        .split(|c: char| c.is_whitespace() || c == '_' || c == '-')
        .filter(|part| !part.is_empty())
        .map(str::to_lowercase)
        .collect::<Vec<_>>()
        .join("-")
}

#[derive(Debug, thiserror::Error)]
pub enum MaterialLibraryError {
    #[error("{file}:{line}:{column}: {message}")]
    Parse {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
}

/// The 24 materials of the OpenGL teapots demo (teapots.c), from `assets/materials.ron`.
#[derive(Clone, Debug)]
pub struct MaterialLibrary {
    materials: Vec<Material>,
}

const BUILTIN_MATERIALS: &str = include_str!("../../assets/materials.ron");

impl MaterialLibrary {
    /// The library embedded in the binary. The file is checked by a test, so this cannot fail at run time.
    pub fn builtin() -> Self {
        #[allow(clippy::expect_used)]
        Self::parse(BUILTIN_MATERIALS, "assets/materials.ron")
            .expect("assets/materials.ron is embedded and tested")
    }

    pub fn parse(text: &str, file: &str) -> Result<Self, MaterialLibraryError> {
        let materials: Vec<Material> =
            ron::from_str(text).map_err(|e| MaterialLibraryError::Parse {
                file: file.to_owned(),
                line: e.span.start.line,
                column: e.span.start.col,
                message: e.code.to_string(),
            })?;
        Ok(Self { materials })
    }

    pub fn all(&self) -> &[Material] {
        &self.materials
    }

    /// Looks a material up by its kebab-case name (`"black-rubber"`); any spelling that
    /// kebab-cases to the same name is accepted (`"Black Rubber"`).
    pub fn get(&self, name: &str) -> Option<&Material> {
        let wanted = kebab_case(name);
        self.materials
            .iter()
            .find(|m| kebab_case(&m.name) == wanted)
    }

    /// The kebab-case names, for error messages and completions.
    pub fn names(&self) -> Vec<String> {
        self.materials.iter().map(|m| kebab_case(&m.name)).collect()
    }
}
