//! The split view: two models of the same frame side by side with a divider, or their
//! difference as a heat map. (Timing the models is the Measure window's job, `measure/`.)

use egui::Ui;
use serde::{Deserialize, Serialize};

use crate::app::state::AppState;
use crate::render::CompositeMode;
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

/// The split view's settings (UI state, not part of the scene).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SplitView {
    pub mode: ViewMode,
    pub second_model: ShadingModel,
    /// 0..1 across the view.
    pub divider: f32,
    pub gain: f32,
}

impl Default for SplitView {
    fn default() -> Self {
        Self {
            mode: ViewMode::Single,
            second_model: ShadingModel::Gouraud,
            divider: 0.5,
            gain: 4.0,
        }
    }
}

impl SplitView {
    /// The second model and how to composite, when the view compares two.
    pub fn composite(&self) -> Option<(ShadingModel, CompositeMode)> {
        match self.mode {
            ViewMode::Single => None,
            ViewMode::Split => Some((
                self.second_model,
                CompositeMode::Split {
                    divider: self.divider,
                },
            )),
            ViewMode::Difference => Some((
                self.second_model,
                CompositeMode::Difference { gain: self.gain },
            )),
        }
    }
}

/// `stats`: the last measured (mean, max) difference in 0..255, when there is one.
pub fn ui(ui: &mut Ui, state: &mut AppState, stats: Option<(f32, u8)>) {
    let first = state.scene.settings.model;
    let c = &mut state.split_view;
    ui.horizontal(|ui| {
        ui.radio_value(&mut c.mode, ViewMode::Single, "one model")
            .on_hover_text("Show the scene with its shading model only.");
        ui.radio_value(&mut c.mode, ViewMode::Split, "split")
            .on_hover_text("Left of the divider: the scene's model; right: the second model. Drag the divider in the view.");
        ui.radio_value(&mut c.mode, ViewMode::Difference, "difference")
            .on_hover_text("|A − B| per pixel as a heat map: black equal, then red, yellow, white.");
    });
    if c.mode == ViewMode::Single {
        return;
    }
    ui.horizontal(|ui| {
        ui.label(format!("A: {}", first.label()))
            .on_hover_text("The scene's model (choose it above or with keys 1 …).");
        let label = ui.label("B:");
        egui::ComboBox::from_id_salt("second_model")
            .selected_text(c.second_model.label())
            .show_ui(ui, |ui| {
                for model in ShadingModel::ALL {
                    ui.selectable_value(&mut c.second_model, model, model.label())
                        .on_hover_text(model.summary());
                }
            })
            .response
            .labelled_by(label.id)
            .on_hover_text("The model compared with the scene's.");
    });
    match c.mode {
        ViewMode::Split => {
            ui.add(
                egui::Slider::new(&mut c.divider, 0.0..=1.0)
                    .text("divider (fraction of the width)"),
            )
            .on_hover_text("Where A ends and B begins; or drag the line in the view.");
        }
        ViewMode::Difference => {
            ui.add(
                egui::Slider::new(&mut c.gain, 1.0..=64.0)
                    .logarithmic(true)
                    .text("gain ×"),
            )
            .on_hover_text(
                "Multiplies the difference before colouring, so small differences show.",
            );
            match stats {
                Some((mean, max)) => ui.label(format!("mean {mean:.2} / 255 · max {max} / 255")),
                None => ui.label("mean / max: measuring…"),
            }
            .on_hover_text("Per pixel the largest channel difference, averaged over the view, and the largest.");
        }
        ViewMode::Single => {}
    }
}
