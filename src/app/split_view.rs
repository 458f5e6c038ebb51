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
