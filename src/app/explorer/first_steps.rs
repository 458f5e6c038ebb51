//! The first-run hint over the view: the three things to try first. Shown until the user
//! dismisses it; that choice persists (`AppState::show_first_steps`), so it is shown once.

use super::ShadelabApp;
use crate::app::input::MODEL_KEY_COUNT;
use crate::shading::ShadingModel;

/// How far the hint stands in from the view's corner, in points.
const INSET: f32 = 12.0;

impl ShadelabApp {
    /// The hint in the view's top-left corner, clear of the selection in its middle.
    pub(super) fn first_steps_hint(&mut self, ctx: &egui::Context) {
        let view = self.view.rect;
        if !self.state.show_first_steps || !view.is_positive() {
            return;
        }
        let keys = ShadingModel::ALL.len().min(MODEL_KEY_COUNT);
        let mut dismissed = false;
        egui::Area::new(egui::Id::unique("first_steps"))
            .order(egui::Order::Middle)
            .fixed_pos(view.left_top() + egui::vec2(INSET, INSET))
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.set_max_width((view.width() - 2.0 * INSET).clamp(200.0, 340.0));
                    ui.horizontal(|ui| {
                        ui.strong("First steps");
                        dismissed = ui
                            .small_button("Got it")
                            .on_hover_text("Hide this; it is not shown again.")
                            .clicked();
                    });
                    ui.label(format!("• Keys 1 … {keys}: switch the shading model."));
                    ui.label("• Press O, then drag in the view to orbit the cube.");
                    ui.label("• \"inspect\", then click a pixel: why it has its colour.");
                    ui.weak("Spheres: File › Examples › gouraud-vs-phong.ron.");
                });
            });
        if dismissed {
            self.state.show_first_steps = false;
        }
    }
}
