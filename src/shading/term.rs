use glam::Vec3;
use serde::{Deserialize, Serialize};

use super::LightingTerms;
use crate::scene::OutputMode;

/// What a lit model writes: the full sum or one of its terms alone, or the normal it lights
/// with. `view_term` in `shaders/common.wgsl` is the same switch.
/// In files it is the kebab-case name: `term: specular`.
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
}

impl TermView {
    pub const ALL: [TermView; 5] = [
        TermView::Full,
        TermView::Ambient,
        TermView::Diffuse,
        TermView::Specular,
        TermView::Normals,
    ];

    pub fn label(self) -> &'static str {
        match self {
            TermView::Full => "full",
            TermView::Ambient => "ambient",
            TermView::Diffuse => "diffuse",
            TermView::Specular => "specular",
            TermView::Normals => "normals",
        }
    }

    /// One sentence on what the view shows, in terms of the equation.
    pub fn summary(self) -> &'static str {
        match self {
            TermView::Full => "The whole equation: Σ f·(Ka·La + diffuse + specular).",
            TermView::Ambient => "Only Σ f·Ka·La: the light that arrives from everywhere.",
            TermView::Diffuse => {
                "Only Σ f·N·L·Kd·Ld (Toon: N·L in bands): light scattered equally in all directions."
            }
            TermView::Specular => "Only Σ f·lobe·Ks·Ls: the highlight.",
            TermView::Normals => {
                "The normal N the model lights with, as colour N·0.5 + 0.5 (x red, y green, z blue), written without sRGB encoding."
            }
        }
    }

    /// The value this view shows for `terms`, computed with unit normal `n`.
    pub fn pick(self, terms: &LightingTerms, n: Vec3) -> Vec3 {
        match self {
            TermView::Full => terms.total(),
            TermView::Ambient => terms.ambient,
            TermView::Diffuse => terms.diffuse,
            TermView::Specular => terms.specular,
            TermView::Normals => n * 0.5 + Vec3::splat(0.5),
        }
    }

    /// How the view's value is encoded: normals are always written as they are.
    pub fn encoding(self, output: OutputMode) -> OutputMode {
        match self {
            TermView::Normals => OutputMode::Display,
            _ => output,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ron_spelling_is_kebab_case() {
        assert_eq!(
            ron::to_string(&TermView::Specular).expect("serialises"),
            "specular"
        );
        let back: TermView = ron::from_str("normals").expect("parses");
        assert_eq!(back, TermView::Normals);
    }

    #[test]
    fn terms_sum_to_the_full_view() {
        let terms = LightingTerms {
            ambient: Vec3::new(0.1, 0.2, 0.3),
            diffuse: Vec3::new(0.2, 0.1, 0.0),
            specular: Vec3::splat(0.25),
        };
        let n = Vec3::Z;
        let sum = TermView::Ambient.pick(&terms, n)
            + TermView::Diffuse.pick(&terms, n)
            + TermView::Specular.pick(&terms, n);
        assert_eq!(sum, TermView::Full.pick(&terms, n));
        assert_eq!(TermView::Normals.pick(&terms, n), Vec3::new(0.5, 0.5, 1.0));
    }
}
