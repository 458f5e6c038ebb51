//! What the split view draws over the scene besides the divider (`overlays.rs`), and what it
//! measures there: the traced side's placeholder while its image is being made, and where the
//! selected object lies across the view (the panel says when the divider misses it).

use glam::Vec3;

use super::ShadelabApp;
use crate::app::gizmo;
use crate::app::split_view::ViewMode;
use crate::app::state::Focus;
use crate::app::traced_reference::TraceStatus;

impl ShadelabApp {
    /// Over B while it has no trace of this view: how far the trace is, so an empty side
    /// reads as "coming", not as a broken view. With `stale`, B shows the image of the view
    /// before the latest edit or camera move: a line at its top says so, leaving the image
    /// visible, instead of the text in its middle.
    pub(super) fn traced_placeholder(&self, ui: &egui::Ui, rect: egui::Rect, stale: bool) {
        let c = &self.state.split_view;
        let b = match c.mode {
            ViewMode::Split => egui::Rect::from_x_y_ranges(
                rect.left() + c.divider * rect.width()..=rect.right(),
                rect.y_range(),
            ),
            _ => rect,
        };
        if b.width() < 40.0 {
            return;
        }
        let progress = match self.view.traced.status() {
            TraceStatus::Tracing(f) => format!("tracing… {:.0} %", f * 100.0),
            _ => "tracing starts when the view holds still".to_owned(),
        };
        let painter = ui.painter_at(b);
        if !stale {
            painter.text(
                b.center(),
                egui::Align2::CENTER_CENTER,
                progress,
                egui::FontId::proportional(16.0),
                egui::Color32::from_gray(210),
            );
            return;
        }
        let text = format!("{progress} · showing the view before the change");
        let galley = painter.layout_no_wrap(
            text,
            egui::FontId::proportional(13.0),
            egui::Color32::from_gray(230),
        );
        // Below the split's labels (drawn at the top, 14 points high), from B's left edge.
        let at = egui::pos2(b.left() + 8.0, b.top() + 34.0);
        let backing = egui::Rect::from_min_size(at, galley.size()).expand(4.0);
        painter.rect_filled(backing, 3.0, egui::Color32::from_black_alpha(170));
        painter.galley(at, galley, egui::Color32::from_gray(230));
    }
}

impl ShadelabApp {
    /// The selected object's extent across `rect` as fractions of its width, from its mesh's
    /// bounding box (its corners behind the camera left out); `None` without a selected object.
    pub(super) fn selection_span(&self, rect: egui::Rect, aspect: f32) -> Option<(f32, f32)> {
        if self.state.focus != Focus::Object {
            return None;
        }
        let object = self.state.scene.objects.get(self.state.selected_object)?;
        // The outline's bounds when they are of this mesh, so no mesh is made per frame.
        let (min, max) = match &self.view.selection_bounds {
            Some((mesh, min, max)) if *mesh == object.mesh => (*min, *max),
            _ => object.mesh.try_generate().ok()?.vertices.iter().fold(
                (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
                |(lo, hi), v| (lo.min(v.position), hi.max(v.position)),
            ),
        };
        let projector = gizmo::Projector {
            view_projection: self.state.scene.camera.view_projection(aspect),
            rect,
        };
        let model = object.transform.matrix();
        let xs: Vec<f32> = (0..8)
            .filter_map(|i: usize| {
                let pick =
                    |bit: usize, axis: usize| if i & bit != 0 { max[axis] } else { min[axis] };
                let corner = Vec3::new(pick(1, 0), pick(2, 1), pick(4, 2));
                projector.to_screen(model.transform_point3(corner))
            })
            .map(|p| (p.x - rect.left()) / rect.width().max(1.0))
            .collect();
        let lo = xs.iter().copied().fold(f32::MAX, f32::min);
        let hi = xs.iter().copied().fold(f32::MIN, f32::max);
        (!xs.is_empty()).then_some((lo.max(0.0), hi.min(1.0)))
    }
}
