//! The split view's settings: two models of the same frame side by side with a divider, or
//! their difference as a heat map; what B shows, and how the viewport composites it. Plain
//! data that the user's choices persist in (`state.rs`); the section that edits it is
//! `panels/split_view.rs`.

use serde::{Deserialize, Serialize};

use crate::render::CompositeMode;
use crate::scene::RadiosityView;
use crate::shading::ShadingModel;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ViewMode {
    /// One model, the scene's.
    #[default]
    Single,
    /// The scene's model left of the divider, the second model right of it.
    Split,
    /// |A − B| per pixel as a heat map.
    Difference,
}

/// What the split view's B side shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum SecondSide {
    /// `second_model`, drawn on the GPU like A.
    #[default]
    Model,
    /// A's model through the CPU ray tracer: shadows and AO traced where the scene has them
    /// on, so the view shows where shadow maps and SSAO differ from what they approximate.
    TracedReference,
}

/// What B is, as the viewport draws it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Second {
    /// A model in a radiosity view (`Direct`: the model alone).
    Model(ShadingModel, RadiosityView),
    TracedReference,
}

/// The split view's settings (UI state, not part of the scene).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SplitView {
    pub mode: ViewMode,
    pub second_model: ShadingModel,
    pub second_side: SecondSide,
    /// What B shows of the radiosity solution: direct lighting (the second model alone),
    /// radiosity, direct + indirect or the patches.
    pub second_view: RadiosityView,
    /// 0..1 across the view.
    pub divider: f32,
    pub gain: f32,
}

impl Default for SplitView {
    fn default() -> Self {
        Self {
            mode: ViewMode::Single,
            second_model: ShadingModel::Gouraud,
            second_side: SecondSide::Model,
            second_view: RadiosityView::Direct,
            divider: 0.5,
            gain: 4.0,
        }
    }
}

impl SplitView {
    /// What B is and how to composite, when the view compares two.
    pub fn composite(&self) -> Option<(Second, CompositeMode)> {
        let second = self.second();
        match self.mode {
            ViewMode::Single => None,
            ViewMode::Split => Some((
                second,
                CompositeMode::Split {
                    divider: self.divider,
                },
            )),
            ViewMode::Difference => Some((second, CompositeMode::Difference { gain: self.gain })),
        }
    }

    pub fn second(&self) -> Second {
        match self.second_side {
            SecondSide::Model => Second::Model(self.second_model, self.second_view),
            SecondSide::TracedReference => Second::TracedReference,
        }
    }

    /// Whether the view shows the traced reference (and so wants it traced).
    pub fn shows_traced(&self) -> bool {
        self.mode != ViewMode::Single && self.second_side == SecondSide::TracedReference
    }

    /// B's name, for the divider and the panel.
    pub fn second_label(&self) -> String {
        match self.second() {
            Second::Model(model, view) => view_label(model, view),
            Second::TracedReference => "traced reference (CPU)".to_owned(),
        }
    }
}

/// What B starts as when the view first compares two and B is A's own model: the model that
/// evaluates the same equation elsewhere, so the halves differ in where it is evaluated.
/// Per vertex or per face goes to per fragment (Gouraud → Phong, Gouraud-Blinn → Blinn-Phong,
/// Flat → Phong), per fragment to per vertex (Phong → Gouraud, Blinn-Phong → Gouraud-Blinn);
/// the models with no per-vertex twin go to the classic they refine or depart from (Lambert,
/// Toon → Phong: the specular highlight; Cook-Torrance, Blinn-Phong + Fresnel → Blinn-Phong).
pub fn counterpart(model: ShadingModel) -> ShadingModel {
    use ShadingModel as M;
    match model {
        M::GouraudBlinn | M::CookTorrance | M::BlinnPhongFresnel => M::BlinnPhong,
        M::Phong => M::Gouraud,
        M::BlinnPhong => M::GouraudBlinn,
        // Gouraud, Flat, Lambert, Toon.
        _ => M::Phong,
    }
}

impl SplitView {
    /// Called when the view goes from one model to two: B, if it is A's own model `a`, becomes
    /// [`counterpart`]`(a)`, so the first comparison shows a difference.
    pub fn compare_with(&mut self, a: ShadingModel) {
        if self.second_side == SecondSide::Model
            && self.second_view == RadiosityView::Direct
            && self.second_model == a
        {
            self.second_model = counterpart(a);
        }
    }
}

/// The difference view's colour for `t` = |A − B| × gain (0..1 and beyond), as 8-bit sRGB:
/// black → red → yellow → white, the same ramp as `heat` in shaders/composite.wgsl.
pub fn heat(t: f32) -> [u8; 3] {
    let x = t.clamp(0.0, 1.0) * 3.0;
    [x, x - 1.0, x - 2.0].map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// A side's name: the model, the radiosity view, or both.
pub fn view_label(model: ShadingModel, view: RadiosityView) -> String {
    match view {
        RadiosityView::Direct => model.label().to_owned(),
        RadiosityView::DirectPlusIndirect => format!("{} + indirect", model.label()),
        RadiosityView::Radiosity | RadiosityView::Patches => view.label().to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_heat_ramp_runs_black_red_yellow_white() {
        assert_eq!(heat(0.0), [0, 0, 0]);
        assert_eq!(heat(1.0 / 3.0), [255, 0, 0]);
        assert_eq!(heat(2.0 / 3.0), [255, 255, 0]);
        assert_eq!(heat(1.0), [255, 255, 255]);
        assert_eq!(heat(7.0), [255, 255, 255], "beyond the scale: white");
    }

    #[test]
    fn b_starts_as_a_different_model_from_a() {
        for a in ShadingModel::ALL {
            let b = counterpart(a);
            assert_ne!(a, b, "{a:?}");
            let mut c = SplitView {
                second_model: a,
                ..SplitView::default()
            };
            c.compare_with(a);
            assert_eq!(c.second_model, b);
            // A B the user chose is kept.
            c.compare_with(a);
            assert_eq!(c.second_model, b);
        }
        // The per-vertex and per-fragment twins pair up both ways.
        for (v, f) in [
            (ShadingModel::Gouraud, ShadingModel::Phong),
            (ShadingModel::GouraudBlinn, ShadingModel::BlinnPhong),
        ] {
            assert_eq!((counterpart(v), counterpart(f)), (f, v));
        }
    }

    #[test]
    fn b_is_the_second_model_in_the_chosen_radiosity_view() {
        let mut c = SplitView {
            mode: ViewMode::Difference,
            second_model: ShadingModel::Phong,
            ..SplitView::default()
        };
        assert_eq!(c.second_view, RadiosityView::Direct, "the default");
        assert_eq!(c.second_label(), ShadingModel::Phong.label());
        c.second_view = RadiosityView::DirectPlusIndirect;
        assert!(matches!(
            c.composite(),
            Some((
                Second::Model(ShadingModel::Phong, RadiosityView::DirectPlusIndirect),
                CompositeMode::Difference { .. }
            ))
        ));
        assert_eq!(
            c.second_label(),
            format!("{} + indirect", ShadingModel::Phong.label())
        );
        c.second_view = RadiosityView::Patches;
        assert_eq!(c.second_label(), RadiosityView::Patches.label());
    }
}
