//! What a term view shows of a model's result ([`TermView`] itself is scene data: the choice).

use glam::Vec3;

use super::LightingTerms;
pub use crate::scene::TermView;

impl TermView {
    /// The value this view shows for `terms`, computed with unit normal `n`, where nothing is
    /// occluded.
    pub fn pick(self, terms: &LightingTerms, n: Vec3) -> Vec3 {
        self.pick_occluded(terms, n, 1.0, 1.0)
    }

    /// The value this view shows for `terms`, computed with unit normal `n`, with the shadow
    /// factor `shadow` (mean visibility of the casting lights) and the AO factor `ao`.
    pub fn pick_occluded(self, terms: &LightingTerms, n: Vec3, shadow: f32, ao: f32) -> Vec3 {
        match self {
            // The false-colour view bands the full sum (after exposure, in the tone pass).
            TermView::Full | TermView::Luminance => terms.total(),
            TermView::Ambient => terms.ambient,
            TermView::Diffuse => terms.diffuse,
            TermView::Specular => terms.specular,
            TermView::Normals => n * 0.5 + Vec3::splat(0.5),
            TermView::Shadow => Vec3::splat(shadow),
            TermView::Ao => Vec3::splat(ao),
            TermView::EnvDiffuse => terms.env_diffuse,
            TermView::EnvSpecular => terms.env_specular,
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
            ..LightingTerms::default()
        };
        let n = Vec3::Z;
        let sum = TermView::Ambient.pick(&terms, n)
            + TermView::Diffuse.pick(&terms, n)
            + TermView::Specular.pick(&terms, n);
        assert_eq!(sum, TermView::Full.pick(&terms, n));
        assert_eq!(TermView::Normals.pick(&terms, n), Vec3::new(0.5, 0.5, 1.0));
    }
}
