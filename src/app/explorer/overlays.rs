//! What is drawn over the 3D view, after the scene: the split view's divider, the
//! inspector's vectors at the inspected point, and the gizmo on the selection.

use super::ShadelabApp;
use crate::app::gizmo::{self, GizmoEdit, GizmoMode};
use crate::app::state::Focus;

impl ShadelabApp {
    /// The split view's divider: a line to drag, with the two models' names beside it.
    pub(super) fn split_divider(&mut self, ui: &mut egui::Ui, rect: egui::Rect) {
        let c = &mut self.state.split_view;
        let x = rect.left() + c.divider * rect.width();
        let grip = egui::Rect::from_x_y_ranges(x - 6.0..=x + 6.0, rect.y_range());
        let response = ui
            .interact(
                grip,
                ui.scope_id().with("split_divider"),
                egui::Sense::drag(),
            )
            .on_hover_cursor(egui::CursorIcon::ResizeHorizontal)
            .on_hover_text("Drag to move the split between the two models.");
        if response.dragged() {
            c.divider =
                ((x + response.drag_delta().x - rect.left()) / rect.width()).clamp(0.0, 1.0);
        }
        let painter = ui.painter_at(rect);
        let x = rect.left() + c.divider * rect.width();
        let stroke = egui::Stroke::new(
            if response.hovered() || response.dragged() {
                3.0
            } else {
                1.5
            },
            egui::Color32::WHITE,
        );
        painter.line_segment(
            [egui::pos2(x, rect.top()), egui::pos2(x, rect.bottom())],
            stroke,
        );
        let font = egui::FontId::proportional(14.0);
        let first = self.state.scene.settings.model.label();
        painter.text(
            egui::pos2(x - 8.0, rect.top() + 8.0),
            egui::Align2::RIGHT_TOP,
            first,
            font.clone(),
            egui::Color32::WHITE,
        );
        painter.text(
            egui::pos2(x + 8.0, rect.top() + 8.0),
            egui::Align2::LEFT_TOP,
            c.second_model.label(),
            font,
            egui::Color32::WHITE,
        );
    }

    /// Arrows for N, L, V, R and H at the inspected point, as in textbook diagrams.
    pub(super) fn inspector_arrows(&self, ui: &egui::Ui, rect: egui::Rect, aspect: f32) {
        let Some(report) = &self.view.report else {
            return;
        };
        let i = &report.inspection;
        let projector = gizmo::Projector {
            view_projection: self.state.scene.camera.view_projection(aspect),
            rect,
        };
        let length = (self.state.scene.camera.position - i.point).length() * 0.12;
        let painter = ui.painter_at(rect);
        let arrows = [
            ("N", i.n, egui::Color32::from_rgb(240, 240, 240)),
            ("L", i.l, egui::Color32::from_rgb(250, 210, 60)),
            ("V", i.v, egui::Color32::from_rgb(90, 200, 250)),
            ("R", i.r, egui::Color32::from_rgb(250, 120, 90)),
            ("H", i.h, egui::Color32::from_rgb(170, 120, 250)),
        ];
        let Some(origin) = projector.to_screen(i.point) else {
            return;
        };
        for (name, direction, colour) in arrows {
            if let Some(tip) = projector.to_screen(i.point + direction * length) {
                painter.arrow(origin, tip - origin, egui::Stroke::new(2.0, colour));
                painter.text(
                    tip,
                    egui::Align2::LEFT_BOTTOM,
                    name,
                    egui::FontId::proportional(15.0),
                    colour,
                );
            }
        }
        painter.circle_stroke(origin, 4.0, egui::Stroke::new(1.5, egui::Color32::WHITE));
    }

    /// The gizmo's handles on the selection; a drag edits its transform (a light only moves).
    pub(super) fn gizmo(&mut self, ui: &mut egui::Ui, rect: egui::Rect, aspect: f32) {
        let projector = gizmo::Projector {
            view_projection: self.state.scene.camera.view_projection(aspect),
            rect,
        };
        let state = &mut self.state;
        match state.focus {
            Focus::Object => {
                let Some(object) = state.scene.objects.get_mut(state.selected_object) else {
                    return;
                };
                let t = &mut object.transform;
                match gizmo::show(
                    ui,
                    &projector,
                    t.translation,
                    state.gizmo_mode,
                    ui.scope_id().with("gizmo"),
                ) {
                    Some(GizmoEdit::Translate(offset)) => t.translation += offset,
                    Some(GizmoEdit::Rotate { axis, degrees }) => t.rotation[axis] += degrees,
                    Some(GizmoEdit::Scale { axis, factor }) => {
                        t.scale[axis] = (t.scale[axis] * factor).clamp(1e-3, 1e3)
                    }
                    None => {}
                }
            }
            Focus::Light => {
                let Some(light) = state.scene.lights.get_mut(state.selected_light) else {
                    return;
                };
                // A light is a point: it only moves.
                if let Some(GizmoEdit::Translate(offset)) = gizmo::show(
                    ui,
                    &projector,
                    light.position,
                    GizmoMode::Translate,
                    ui.scope_id().with("gizmo"),
                ) {
                    light.position += offset;
                }
            }
        }
    }
}
