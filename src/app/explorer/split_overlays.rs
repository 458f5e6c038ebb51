//! What the split view draws over the scene besides the divider (`overlays.rs`): the traced
//! side's placeholder while its image is being made.

use super::ShadelabApp;
use crate::app::split_view::ViewMode;
use crate::app::traced_reference::TraceStatus;

impl ShadelabApp {
    /// Over B while it has no trace of this scene (cleared to the background): how far the
    /// trace is, so an empty side reads as "coming", not as a broken view.
    pub(super) fn traced_placeholder(&self, ui: &egui::Ui, rect: egui::Rect) {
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
        let text = match self.view.traced.status() {
            TraceStatus::Tracing(f) => format!("tracing… {:.0} %", f * 100.0),
            _ => "tracing starts when the view holds still".to_owned(),
        };
        ui.painter_at(b).text(
            b.center(),
            egui::Align2::CENTER_CENTER,
            text,
            egui::FontId::proportional(16.0),
            egui::Color32::from_gray(210),
        );
    }
}
