//! The model table: every shading model shadelab draws is one row, a choice of specular lobe,
//! diffuse form and evaluation. Everything else is derived from the rows: the names on the
//! command line and in files, the panel's buttons, keys and parameter widgets, the inspector's
//! equation, the source pane, each model's WGSL (composed from the parts the row names) and
//! the GPU-versus-CPU test cases.

use std::fmt;
use std::str::FromStr;

use glam::Vec3;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::diffuse::{self, DiffuseSpec};
use super::evaluation::{Evaluation, evaluate};
use super::lighting::light_terms;
use super::lobes::{self, LobeSpec};
use super::parameter::Parameter;
use super::{LightingTerms, ShadingContext, Triangle};
use crate::scene::{Material, ShadingModel};

/// One shading model.
#[derive(Debug)]
pub struct ModelSpec {
    /// Kebab-case name used on the command line and in files: `model: "blinn-phong"`.
    pub name: &'static str,
    /// Name for people.
    pub label: &'static str,
    /// One sentence on what the model does.
    pub summary: &'static str,
    pub lobe: &'static LobeSpec,
    pub diffuse: &'static DiffuseSpec,
    pub evaluation: Evaluation,
}

/// Declares the table: each row is `Ident: ModelSpec { … }`, and `ShadingModel::Ident` names it.
/// The rows' order is the order of `ShadingModel::ALL`, of the panel and of keys 1…9; the first
/// row is the default.
macro_rules! model_table {
    ($($ident:ident: $spec:expr;)*) => {
        #[allow(non_camel_case_types, clippy::upper_case_acronyms, dead_code)]
        #[repr(u8)]
        enum Row { $($ident),* }

        #[allow(non_upper_case_globals)]
        impl ShadingModel {
            $(pub const $ident: ShadingModel = ShadingModel(Row::$ident as u8);)*
            /// Every model, in the table's order.
            pub const ALL: [ShadingModel; [$(stringify!($ident)),*].len()] =
                [$(ShadingModel::$ident),*];
        }

        static TABLE: [ModelSpec; [$(stringify!($ident)),*].len()] = [$($spec),*];
        static IDENTS: [&str; [$(stringify!($ident)),*].len()] = [$(stringify!($ident)),*];
    };
}

model_table! {
    Phong: ModelSpec {
        name: "phong",
        label: "Phong",
        summary: "Per-pixel lighting; specular (V·R)^n with R the mirrored light.",
        lobe: &lobes::PHONG,
        diffuse: &diffuse::LAMBERT,
        evaluation: Evaluation::PerFragment,
    };
    BlinnPhong: ModelSpec {
        name: "blinn-phong",
        label: "Blinn-Phong",
        summary: "Per-pixel lighting; specular (N·H)^(n·k) with H halfway between L and V.",
        lobe: &lobes::BLINN,
        diffuse: &diffuse::LAMBERT,
        evaluation: Evaluation::PerFragment,
    };
    Gouraud: ModelSpec {
        name: "gouraud",
        label: "Gouraud",
        summary: "Phong's equation at the vertices only; colours blended across each triangle.",
        lobe: &lobes::PHONG,
        diffuse: &diffuse::LAMBERT,
        evaluation: Evaluation::PerVertex,
    };
    Flat: ModelSpec {
        name: "flat",
        label: "Flat",
        summary: "Phong's equation once per triangle: one colour per face.",
        lobe: &lobes::PHONG,
        diffuse: &diffuse::LAMBERT,
        evaluation: Evaluation::PerFace,
    };
    Lambert: ModelSpec {
        name: "lambert",
        label: "Lambert",
        summary: "Per-pixel ambient and diffuse N·L only: a perfectly matte surface.",
        lobe: &lobes::NONE,
        diffuse: &diffuse::LAMBERT,
        evaluation: Evaluation::PerFragment,
    };
    GouraudBlinn: ModelSpec {
        name: "gouraud-blinn",
        label: "Gouraud-Blinn",
        summary: "Blinn-Phong's equation at the vertices, colours blended: OpenGL's fixed \
                  function (there with k = 1).",
        lobe: &lobes::BLINN,
        diffuse: &diffuse::LAMBERT,
        evaluation: Evaluation::PerVertex,
    };
    CookTorrance: ModelSpec {
        name: "cook-torrance",
        label: "Cook–Torrance",
        summary: "Per-pixel microfacet highlight D·F·G/(4·N·V): GGX distribution, Smith \
                  geometry, Schlick Fresnel.",
        lobe: &lobes::MICROFACET,
        diffuse: &diffuse::LAMBERT,
        evaluation: Evaluation::PerFragment,
    };
    Toon: ModelSpec {
        name: "toon",
        label: "Toon",
        summary: "Per-pixel cel shading: N·L in a few flat bands and a hard-edged highlight spot.",
        lobe: &lobes::TOON_SPOT,
        diffuse: &diffuse::BANDED,
        evaluation: Evaluation::PerFragment,
    };
    BlinnPhongFresnel: ModelSpec {
        name: "blinn-phong-fresnel",
        label: "Blinn-Phong + Fresnel",
        summary: "Blinn-Phong's highlight coloured by Schlick's Fresnel term (F0 = Ks): brighter \
                  and whiter towards grazing angles, as Cook–Torrance's is.",
        lobe: &lobes::BLINN_FRESNEL,
        diffuse: &diffuse::LAMBERT,
        evaluation: Evaluation::PerFragment,
    };
}

impl ModelSpec {
    /// The settings that change this model: its lobe's, then its diffuse form's.
    pub fn parameters(&self) -> Vec<Parameter> {
        let mut all = self.lobe.parameters.to_vec();
        all.extend(self.diffuse.parameters);
        all
    }

    /// The model's three terms at one point with unit normal `n`, summed over the lights.
    pub fn terms_at(
        &self,
        point: Vec3,
        n: Vec3,
        material: &Material,
        ctx: &ShadingContext,
    ) -> LightingTerms {
        light_terms(point, n, material, ctx, self.lobe, self.diffuse)
    }

    /// "Phong's (V·R)^n lobe, Lambert's N·L diffuse, evaluated per vertex": what it is made of.
    pub fn composition(&self) -> String {
        format!(
            "{} lobe, {} diffuse, evaluated {}",
            self.lobe.label,
            self.diffuse.label,
            self.evaluation.label()
        )
    }

    /// Whether its output has hard edges (bands, a spot) where a last-bit difference flips
    /// a pixel to the other side.
    pub fn has_hard_edges(&self) -> bool {
        self.lobe.edge_margin.is_some() || self.diffuse.edge_margin.is_some()
    }

    /// How far the point is from the nearest hard edge of the model's output (see
    /// [`LobeSpec::edge_margin`]), over the lights; infinite for a model without edges.
    /// Exact GPU-vs-CPU tests skip points whose margin is tiny.
    pub fn edge_margin(
        &self,
        point: Vec3,
        n: Vec3,
        material: &Material,
        ctx: &ShadingContext,
    ) -> f32 {
        let v = (ctx.camera_position - point).normalize_or_zero();
        let mut margin = f32::INFINITY;
        for light in crate::scene::Light::active(ctx.lights) {
            let (l, _) = super::incidence(light, point);
            let n_dot_l = n.dot(l);
            if let Some(edge) = self.diffuse.edge_margin {
                margin = margin.min(edge(n_dot_l, ctx));
            }
            if let Some(edge) = self.lobe.edge_margin
                && n_dot_l > 0.0
            {
                let input = lobes::LobeInput {
                    n,
                    l,
                    v,
                    material,
                    ctx,
                };
                margin = margin.min(edge(&input));
            }
        }
        margin
    }

    /// The WGSL files the model's shader is made of, after the shared ones: its lobe, its
    /// diffuse form and its evaluation's entry points (paths under `shaders/`).
    pub fn wgsl_files(&self) -> [&'static str; 3] {
        [self.lobe.wgsl, self.diffuse.wgsl, self.evaluation.wgsl()]
    }
}

impl ShadingModel {
    /// The model's row.
    pub fn spec(self) -> &'static ModelSpec {
        &TABLE[usize::from(self.0)]
    }

    pub fn name(self) -> &'static str {
        self.spec().name
    }

    pub fn label(self) -> &'static str {
        self.spec().label
    }

    pub fn summary(self) -> &'static str {
        self.spec().summary
    }

    pub fn evaluation(self) -> Evaluation {
        self.spec().evaluation
    }

    /// Whether the model has a specular term at all (Lambert has none).
    pub fn has_specular(self) -> bool {
        self.spec().lobe.name != lobes::NONE.name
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
        evaluate(self.spec(), triangle, bary, material, ctx).colour
    }
}

impl fmt::Display for ShadingModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl fmt::Debug for ShadingModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(IDENTS[usize::from(self.0)])
    }
}

#[derive(Debug, thiserror::Error)]
#[error("unknown shading model '{given}' (valid: {})", valid_names())]
pub struct UnknownModel {
    pub given: String,
}

/// Every model's name, comma-separated: for error messages and help texts.
pub fn valid_names() -> String {
    ShadingModel::ALL.map(ShadingModel::name).join(", ")
}

impl FromStr for ShadingModel {
    type Err = UnknownModel;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let wanted = s.trim().to_lowercase();
        ShadingModel::ALL
            .into_iter()
            .find(|m| m.name() == wanted)
            .ok_or_else(|| UnknownModel { given: s.into() })
    }
}

impl Serialize for ShadingModel {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for ShadingModel {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        name.parse().map_err(serde::de::Error::custom)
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
        let err = "toon-ish"
            .parse::<ShadingModel>()
            .expect_err("unknown")
            .to_string();
        assert!(
            err.starts_with("unknown shading model 'toon-ish' (valid: phong, blinn-phong, "),
            "{err}"
        );
        for m in ShadingModel::ALL {
            assert!(
                err.contains(&format!(" {},", m.name()))
                    || err.ends_with(&format!(" {})", m.name())),
                "{err}"
            );
        }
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

    #[test]
    fn rows_have_distinct_names_and_the_first_is_the_default() {
        let mut names: Vec<_> = ShadingModel::ALL.map(ShadingModel::name).to_vec();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), ShadingModel::ALL.len());
        assert_eq!(ShadingModel::default(), ShadingModel::ALL[0]);
        assert_eq!(format!("{:?}", ShadingModel::CookTorrance), "CookTorrance");
    }

    #[test]
    fn the_thesis_models_are_the_combinations_it_describes() {
        // Gouraud is Phong's lobe evaluated per vertex; Flat the same once per face.
        let (phong, gouraud, flat) = (
            ShadingModel::Phong.spec(),
            ShadingModel::Gouraud.spec(),
            ShadingModel::Flat.spec(),
        );
        assert!(phong.lobe.name == gouraud.lobe.name && phong.lobe.name == flat.lobe.name);
        assert_eq!(gouraud.evaluation, Evaluation::PerVertex);
        assert_eq!(flat.evaluation, Evaluation::PerFace);
        assert_eq!(
            gouraud.composition(),
            "Phong's (V·R)^n lobe, Lambert's N·L diffuse, evaluated per vertex"
        );
        assert_eq!(
            ShadingModel::GouraudBlinn.spec().parameters(),
            vec![Parameter::BlinnFactor, Parameter::EnergyNormalised]
        );
        assert_eq!(
            ShadingModel::Toon.spec().parameters(),
            vec![Parameter::ToonBands]
        );
    }
}
