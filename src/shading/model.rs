use std::fmt;
use std::str::FromStr;

use glam::Vec3;
use serde::{Deserialize, Serialize};

use super::{
    ShadingContext, Triangle, blinn_phong, cook_torrance, flat, gouraud, gouraud_blinn, lambert,
    phong, toon,
};
use crate::scene::Material;

/// The shading models shadelab draws. Each has a WGSL file in `shaders/` and a CPU reference
/// function in this module of the same name. The first four are the thesis's; keys 1…8 in the
/// app select them in [`ShadingModel::ALL`]'s order.
/// In files a model is its kebab-case name as a string: `model: "blinn-phong"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(into = "&'static str", try_from = "String")]
pub enum ShadingModel {
    #[default]
    Phong,
    BlinnPhong,
    Gouraud,
    Flat,
    Lambert,
    GouraudBlinn,
    CookTorrance,
    Toon,
}

/// Where a model evaluates its lighting; this decides which vertex data it is drawn from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Evaluation {
    PerFragment,
    PerVertex,
    /// One colour per triangle: drawn from a vertex buffer where every triangle has its own
    /// three vertices carrying the face's normal and centroid.
    PerFace,
}

impl ShadingModel {
    pub const ALL: [ShadingModel; 8] = [
        ShadingModel::Phong,
        ShadingModel::BlinnPhong,
        ShadingModel::Gouraud,
        ShadingModel::Flat,
        ShadingModel::Lambert,
        ShadingModel::GouraudBlinn,
        ShadingModel::CookTorrance,
        ShadingModel::Toon,
    ];

    /// Kebab-case name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            ShadingModel::Phong => "phong",
            ShadingModel::BlinnPhong => "blinn-phong",
            ShadingModel::Gouraud => "gouraud",
            ShadingModel::Flat => "flat",
            ShadingModel::Lambert => "lambert",
            ShadingModel::GouraudBlinn => "gouraud-blinn",
            ShadingModel::CookTorrance => "cook-torrance",
            ShadingModel::Toon => "toon",
        }
    }

    /// Name for people.
    pub fn label(self) -> &'static str {
        match self {
            ShadingModel::Phong => "Phong",
            ShadingModel::BlinnPhong => "Blinn-Phong",
            ShadingModel::Gouraud => "Gouraud",
            ShadingModel::Flat => "Flat",
            ShadingModel::Lambert => "Lambert",
            ShadingModel::GouraudBlinn => "Gouraud-Blinn",
            ShadingModel::CookTorrance => "Cook–Torrance",
            ShadingModel::Toon => "Toon",
        }
    }

    /// One sentence on what the model does.
    pub fn summary(self) -> &'static str {
        match self {
            ShadingModel::Phong => {
                "Per-pixel lighting; specular (V·R)^n with R the mirrored light."
            }
            ShadingModel::BlinnPhong => {
                "Per-pixel lighting; specular (N·H)^(n·k) with H halfway between L and V."
            }
            ShadingModel::Gouraud => {
                "Phong's equation at the vertices only; colours blended across each triangle."
            }
            ShadingModel::Flat => "Phong's equation once per triangle: one colour per face.",
            ShadingModel::Lambert => {
                "Per-pixel ambient and diffuse N·L only: a perfectly matte surface."
            }
            ShadingModel::GouraudBlinn => {
                "Blinn-Phong's equation at the vertices, colours blended: OpenGL's fixed function."
            }
            ShadingModel::CookTorrance => {
                "Per-pixel microfacet highlight D·F·G/(4·N·V): GGX distribution, Smith geometry, Schlick Fresnel."
            }
            ShadingModel::Toon => {
                "Per-pixel cel shading: N·L in a few flat bands and a hard-edged highlight spot."
            }
        }
    }

    pub fn evaluation(self) -> Evaluation {
        match self {
            ShadingModel::Phong
            | ShadingModel::BlinnPhong
            | ShadingModel::Lambert
            | ShadingModel::CookTorrance
            | ShadingModel::Toon => Evaluation::PerFragment,
            ShadingModel::Gouraud | ShadingModel::GouraudBlinn => Evaluation::PerVertex,
            ShadingModel::Flat => Evaluation::PerFace,
        }
    }

    /// Whether the model has a specular term at all (Lambert has none).
    pub fn has_specular(self) -> bool {
        self != ShadingModel::Lambert
    }

    /// The CPU reference: the colour (before output encoding) at the point with barycentric
    /// weights `bary` in `triangle`, exactly as the model's shader computes it, for the term
    /// view `ctx.term`.
    pub fn shade(
        self,
        triangle: &Triangle,
        bary: Vec3,
        material: &Material,
        ctx: &ShadingContext,
    ) -> Vec3 {
        let point = || {
            triangle[0].position * bary.x
                + triangle[1].position * bary.y
                + triangle[2].position * bary.z
        };
        let normal = || {
            (triangle[0].normal * bary.x
                + triangle[1].normal * bary.y
                + triangle[2].normal * bary.z)
                .normalize_or_zero()
        };
        let per_fragment = |model: fn(Vec3, Vec3, &Material, &ShadingContext) -> _| {
            let n = normal();
            ctx.term.pick(&model(point(), n, material, ctx), n)
        };
        match self {
            ShadingModel::Phong => per_fragment(phong),
            ShadingModel::BlinnPhong => per_fragment(blinn_phong),
            ShadingModel::Lambert => per_fragment(lambert),
            ShadingModel::CookTorrance => per_fragment(cook_torrance),
            ShadingModel::Toon => per_fragment(toon),
            ShadingModel::Gouraud => gouraud(triangle, bary, material, ctx),
            ShadingModel::GouraudBlinn => gouraud_blinn(triangle, bary, material, ctx),
            ShadingModel::Flat => flat(triangle, material, ctx),
        }
    }
}

impl fmt::Display for ShadingModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[derive(Debug, thiserror::Error)]
#[error("unknown shading model '{given}' (valid: {})", ShadingModel::ALL.map(ShadingModel::name).join(", "))]
pub struct UnknownModel {
    pub given: String,
}

impl From<ShadingModel> for &'static str {
    fn from(model: ShadingModel) -> Self {
        model.name()
    }
}

impl TryFrom<String> for ShadingModel {
    type Error = UnknownModel;

    fn try_from(name: String) -> Result<Self, Self::Error> {
        name.parse()
    }
}

impl FromStr for ShadingModel {
    type Err = UnknownModel;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        ShadingModel::ALL
            .into_iter()
            .find(|m| m.name() == s.trim().to_lowercase())
            .ok_or_else(|| UnknownModel { given: s.into() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for m in ShadingModel::ALL {
            assert_eq!(m.name().parse::<ShadingModel>().ok(), Some(m));
        }
        let err = "toon-ish".parse::<ShadingModel>().expect_err("unknown");
        assert_eq!(
            err.to_string(),
            "unknown shading model 'toon-ish' (valid: phong, blinn-phong, gouraud, flat, \
             lambert, gouraud-blinn, cook-torrance, toon)"
        );
    }

    #[test]
    fn serde_names_are_kebab_case() {
        let text = ron::to_string(&ShadingModel::BlinnPhong).expect("serialises");
        let back: ShadingModel = ron::from_str(&text).expect("parses");
        assert_eq!(back, ShadingModel::BlinnPhong);
        assert_eq!(text, "\"blinn-phong\"");
        let err = ron::from_str::<ShadingModel>("\"toon-ish\"").expect_err("unknown");
        assert!(err.to_string().contains("valid: phong"), "{err}");
    }
}
