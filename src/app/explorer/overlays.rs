//! What is drawn over the 3D view, after the scene: the split view's divider, the
//! inspector's vectors at the inspected point, and the gizmo on the selection.

use super::ShadelabApp;
use crate::app::gizmo::{self, GizmoEdit, GizmoMode};
use crate::app::pixel_report;
use crate::app::split_view::view_label;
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
        let settings = &self.state.scene.settings;
        let first = view_label(settings.model, settings.radiosity.view);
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
            c.second_label(),
            font,
            egui::Color32::WHITE,
        );
    }

    /// Arrows for N, V, each light's L, and R and H of the inspected light, as in textbook
    /// diagrams, with labels that do not cover each other.
    pub(super) fn inspector_arrows(&self, ui: &egui::Ui, rect: egui::Rect, aspect: f32) {
        let Some(report) = &self.windows.inspector.report else {
            return;
        };
        let i = &report.inspection;
        let projector = gizmo::Projector {
            view_projection: self.state.scene.camera.view_projection(aspect),
            rect,
        };
        let Some(origin) = projector.to_screen(i.point) else {
            return;
        };
        let length = (self.state.scene.camera.position - i.point).length() * 0.12;
        let light = i.light + 1;
        let mut arrows = vec![
            ("N".to_owned(), i.n, egui::Color32::from_rgb(240, 240, 240)),
            ("V".to_owned(), i.v, egui::Color32::from_rgb(90, 200, 250)),
        ];
        for share in pixel_report::shares(report) {
            arrows.push((
                format!("L{}", share.index + 1),
                share.l,
                egui::Color32::from_rgb(250, 210, 60),
            ));
        }
        arrows.push((
            format!("R{light}"),
            i.r,
            egui::Color32::from_rgb(250, 120, 90),
        ));
        arrows.push((
            format!("H{light}"),
            i.h,
            egui::Color32::from_rgb(170, 120, 250),
        ));
        let painter = ui.painter_at(rect);
        // The arrows first, then their labels, so that every label can keep clear of every
        // arrow and no arrow is drawn over a label.
        let mut labels = LabelPlacer::default();
        let mut pending = Vec::new();
        for (name, direction, colour) in arrows {
            let tip = projector.to_screen(i.point + direction * length);
            let stroke = egui::Stroke::new(2.0, colour);
            match tip.map(|t| arrow_on_screen(t - origin)) {
                Some(Some(screen)) => {
                    painter.arrow(origin, screen, stroke);
                    labels.avoid_segment(origin, origin + screen);
                    pending.push((origin + screen, screen, name, colour));
                }
                // Along the line of sight: a ring round the point says "towards you".
                _ => {
                    painter.circle_stroke(origin, 9.0, stroke);
                    let offset = egui::vec2(12.0, -12.0);
                    pending.push((
                        origin + offset,
                        offset,
                        format!("{name} (towards you)"),
                        colour,
                    ));
                }
            }
        }
        labels.avoid_rect(egui::Rect::from_center_size(origin, egui::vec2(20.0, 20.0)));
        for (tip, direction, name, colour) in pending {
            labels.place(&painter, tip, direction, &name, colour);
        }
        painter.circle_stroke(origin, 4.0, egui::Stroke::new(1.5, egui::Color32::WHITE));
    }

    /// The selected object's box: its bounds' twelve edges, so the selection stands out from
    /// objects of the same material.
    pub(super) fn selection_outline(&mut self, ui: &egui::Ui, rect: egui::Rect, aspect: f32) {
        if self.state.focus != Focus::Object {
            return;
        }
        let Some(object) = self.state.scene.objects.get(self.state.selected_object) else {
            return;
        };
        let stale = self
            .view
            .selection_bounds
            .as_ref()
            .is_none_or(|(mesh, _, _)| *mesh != object.mesh);
        if stale {
            let (min, max) = match object.mesh.try_generate() {
                Ok(mesh) => mesh.vertices.iter().fold(
                    (glam::Vec3::splat(f32::MAX), glam::Vec3::splat(f32::MIN)),
                    |(lo, hi), v| (lo.min(v.position), hi.max(v.position)),
                ),
                Err(_) => (glam::Vec3::splat(-0.5), glam::Vec3::splat(0.5)),
            };
            self.view.selection_bounds = Some((object.mesh.clone(), min, max));
        }
        let Some((_, min, max)) = &self.view.selection_bounds else {
            return;
        };
        let projector = gizmo::Projector {
            view_projection: self.state.scene.camera.view_projection(aspect),
            rect,
        };
        let model = object.transform.matrix();
        let corner = |i: usize| {
            let pick = |bit: usize, axis: usize| if i & bit != 0 { max[axis] } else { min[axis] };
            projector.to_screen(model.transform_point3(glam::Vec3::new(
                pick(1, 0),
                pick(2, 1),
                pick(4, 2),
            )))
        };
        let painter = ui.painter_at(rect);
        let stroke = egui::Stroke::new(1.5, egui::Color32::from_rgb(255, 190, 60));
        // Corners i and j share an edge when their indices differ in one bit.
        for i in 0..8 {
            for bit in [1, 2, 4] {
                let j = i | bit;
                if j != i
                    && let (Some(a), Some(b)) = (corner(i), corner(j))
                {
                    painter.line_segment([a, b], stroke);
                }
            }
        }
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

/// The shortest an arrow is drawn, in points: a vector foreshortened towards the camera keeps
/// its direction on screen but stays long enough to read.
const MIN_ARROW: f32 = 36.0;

/// The arrow to draw for a vector whose projection is `screen`; `None` when it points along the
/// line of sight, where its direction on screen means nothing.
fn arrow_on_screen(screen: egui::Vec2) -> Option<egui::Vec2> {
    let length = screen.length();
    if length < 3.0 {
        None
    } else {
        Some(screen * (length.max(MIN_ARROW) / length))
    }
}

/// Puts labels beside arrow tips: beyond the tip along the arrow, else moved sideways (either
/// way) or further out, to the first place that covers no label placed before it and no
/// arrow; where none is free, the one that covers the fewest.
#[derive(Default)]
struct LabelPlacer {
    placed: Vec<egui::Rect>,
    /// Points along the arrows, which labels keep clear of.
    arrow_points: Vec<egui::Pos2>,
}

/// The clear space kept round a label, in points.
const LABEL_GAP: f32 = 3.0;

impl LabelPlacer {
    fn avoid_segment(&mut self, from: egui::Pos2, to: egui::Pos2) {
        const SAMPLES: usize = 16;
        self.arrow_points
            .extend((0..=SAMPLES).map(|k| from + (to - from) * (k as f32 / SAMPLES as f32)));
    }

    fn avoid_rect(&mut self, rect: egui::Rect) {
        self.placed.push(rect);
    }

    /// How many placed labels and arrow points `rect` (with its gap) covers.
    fn overlaps(&self, rect: egui::Rect) -> usize {
        let padded = rect.expand(LABEL_GAP);
        self.placed.iter().filter(|r| r.intersects(padded)).count()
            + self
                .arrow_points
                .iter()
                .filter(|p| padded.contains(**p))
                .count()
    }

    fn place(
        &mut self,
        painter: &egui::Painter,
        tip: egui::Pos2,
        direction: egui::Vec2,
        text: &str,
        colour: egui::Color32,
    ) {
        let font = egui::FontId::proportional(15.0);
        let galley = painter.layout_no_wrap(text.to_owned(), font, colour);
        let size = galley.size() + egui::vec2(6.0, 2.0);
        let out = direction.normalized();
        let across = egui::vec2(-out.y, out.x);
        // Beyond the tip, on the side the arrow points to; then the nearest other places.
        let first = tip + out * (size.length() * 0.5 + 2.0);
        let step = size.y + LABEL_GAP;
        let candidates = (0..4).flat_map(|outward| {
            [0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0]
                .map(move |side| first + out * (outward as f32 * step) + across * (side * step))
        });
        let mut best: Option<(usize, egui::Rect)> = None;
        for centre in candidates {
            let rect = egui::Rect::from_center_size(centre, size);
            let covered = self.overlaps(rect);
            if best.is_none_or(|(fewest, _)| covered < fewest) {
                best = Some((covered, rect));
            }
            if covered == 0 {
                break;
            }
        }
        let rect = best.map_or(egui::Rect::from_center_size(first, size), |(_, r)| r);
        // A dark backing keeps the label readable over a bright surface.
        painter.rect_filled(rect, 3.0, egui::Color32::from_black_alpha(150));
        painter.galley(rect.min + egui::vec2(3.0, 1.0), galley, colour);
        self.placed.push(rect);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_label_keeps_clear_of_the_labels_and_arrows_placed_before_it() {
        let mut placer = LabelPlacer::default();
        placer.avoid_segment(egui::pos2(0.0, 0.0), egui::pos2(0.0, -60.0));
        placer.avoid_segment(egui::pos2(0.0, 0.0), egui::pos2(8.0, -58.0));
        let label = egui::Rect::from_center_size(egui::pos2(4.0, -75.0), egui::vec2(24.0, 18.0));
        placer.placed.push(label);
        let free = egui::Rect::from_center_size(egui::pos2(40.0, -75.0), egui::vec2(24.0, 18.0));
        assert_eq!(placer.overlaps(free), 0);
        assert!(placer.overlaps(label) > 0);
        // Both arrows' points are in the way of a label on either shaft.
        let on_shafts =
            egui::Rect::from_center_size(egui::pos2(4.0, -30.0), egui::vec2(24.0, 18.0));
        assert!(placer.overlaps(on_shafts) >= 2);
    }
}
