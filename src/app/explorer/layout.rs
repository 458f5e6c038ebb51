//! The panels around the view: the side panel's sections, the inspector and shader source
//! panes on the right, and the status bar with the latest message.

use super::ShadelabApp;
use crate::app::camera_control::CameraMode;
use crate::app::messages::{Message, Severity};
use crate::app::panels;
use crate::app::state::Focus;

/// Messages listed when hovering the status bar's.
const STATUS_HISTORY: usize = 8;

/// The pixel inspector window's width when it opens, in points.
const INSPECTOR_WIDTH: f32 = 420.0;
/// Passes in which a new inspection places the inspector window.
const PLACING_PASSES: u8 = 3;

impl ShadelabApp {
    pub(super) fn status_bar(&self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let s = &self.state.scene;
            ui.label(format!(
                "{} · {} · camera {}",
                s.settings.model.label(),
                self.selection_line(),
                match self.state.camera_mode {
                    CameraMode::Fly => "fly",
                    CameraMode::Orbit => "orbit",
                }
            ));
            if let Some(latest) = self.messages.latest() {
                ui.separator();
                let earlier: Vec<&Message> = self
                    .messages
                    .iter()
                    .rev()
                    .skip(1)
                    .take(STATUS_HISTORY)
                    .collect();
                let line = ui.colored_label(colour(ui, latest.severity), &latest.text);
                if !earlier.is_empty() {
                    line.on_hover_ui(|ui| {
                        ui.label("Earlier, latest first:");
                        for message in earlier {
                            ui.colored_label(colour(ui, message.severity), &message.text);
                        }
                    });
                }
            }
        });
    }

    /// What is selected, for the status bar: "pearl cube (cube 1×1)" or "light 2 (spot)".
    fn selection_line(&self) -> String {
        let s = &self.state.scene;
        match self.state.focus {
            Focus::Light => s.lights.get(self.state.selected_light).map_or_else(
                || "no light".to_owned(),
                |l| {
                    format!(
                        "light {} ({})",
                        self.state.selected_light + 1,
                        l.kind.label()
                    )
                },
            ),
            Focus::Object => s.objects.get(self.state.selected_object).map_or_else(
                || "no object".to_owned(),
                |o| format!("{} ({})", o.name, o.mesh.describe()),
            ),
        }
    }

    /// The pixel inspector: a window floating over the view, not a pane beside it, so turning
    /// "inspect" on leaves the view where it is and the first click lands on what it showed.
    /// Closing the window turns "inspect" off.
    fn inspector_window(&mut self, ctx: &egui::Context) {
        self.view.mark_stale_report(&self.state.scene);
        let report = self.view.report.as_ref();
        let view = self.view.rect;
        // Its top-left corner; the window is laid out from there (one pivot, so a move never
        // makes it jump).
        let right = if view.is_positive() {
            view.right_top() + egui::vec2(-8.0 - INSPECTOR_WIDTH, 8.0)
        } else {
            ctx.content_rect().right_top() - egui::vec2(INSPECTOR_WIDTH, 0.0)
        };
        // On a new click, the window moves to the top corner of the view away from the
        // inspected pixel, so it never hides what it explains; it stays where it is dragged.
        let clicked = report.map(|r| r.inspection.pixel);
        let mut window = egui::Window::new("Pixel inspector").pivot(egui::Align2::LEFT_TOP);
        if let Some(pixel) = clicked
            && self.view.inspector_placed_for.map(|(p, _)| p) != Some(pixel)
        {
            self.view.inspector_placed_for = Some((pixel, PLACING_PASSES));
        }
        match &mut self.view.inspector_placed_for {
            // Set for a few passes, not one: a pass egui discards (a new layout's sizing pass)
            // would otherwise lose the move.
            Some((pixel, passes)) if *passes > 0 && view.is_positive() => {
                *passes -= 1;
                let x = view.left() + pixel[0] as f32 / ctx.pixels_per_point();
                let at = if x > view.center().x {
                    view.left_top() + egui::vec2(8.0, 8.0)
                } else {
                    right
                };
                // egui 0.37 keeps a title-bar-dragged window's stored position over
                // `current_pos`; drag-from-anywhere, for these passes only, lets it through.
                window = window.drag_area(egui::WindowDrag::Anywhere).current_pos(at);
            }
            _ => window = window.default_pos(right),
        }
        window
            .open(&mut self.state.inspect_mode)
            .default_size([INSPECTOR_WIDTH, view.height().max(200.0) * 0.6])
            .resizable(true)
            .collapsible(true)
            .show(ctx, |ui| {
                // Both ways: long equations scroll instead of widening the window over the view.
                egui::ScrollArea::both().show(ui, |ui| {
                    panels::inspector::ui(ui, report);
                });
            });
    }

    /// The source pane (right) and the side panel (left), before the view takes the rest.
    pub(super) fn panes(&mut self, ui: &mut egui::Ui) {
        if self.state.inspect_mode {
            self.inspector_window(ui.ctx());
        }
        if self.state.show_source {
            let model = self.state.scene.settings.model;
            let constants = crate::render::DrawConstants::of(&self.state.scene);
            egui::Panel::right("shader_source")
                .resizable(true)
                .default_size(440.0)
                .show(ui, |ui| {
                    panels::source::ui(ui, &mut self.shaders, model, &constants);
                });
        }
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(360.0)
            .show(ui, |ui| self.side_panel(ui));
    }

    fn side_panel(&mut self, ui: &mut egui::Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            let wants_obj = egui::CollapsingHeader::new("Scene")
                .default_open(true)
                .show(ui, |ui| panels::outliner::ui(ui, &mut self.state))
                .body_returned
                .unwrap_or(false);
            if wants_obj {
                self.ask_file(crate::app::file_dialog::FilePurpose::OpenObj);
            }
            egui::CollapsingHeader::new("Shading model")
                .default_open(true)
                .show(ui, |ui| panels::shading::ui(ui, &mut self.state));
            // Beside the shading models: it is the other way of lighting the scene.
            let status = self.radiosity.status();
            let command = egui::CollapsingHeader::new("Radiosity")
                .default_open(false)
                .show(ui, |ui| {
                    panels::radiosity::ui(ui, &mut self.state, status, self.radiosity.latest())
                })
                .body_returned
                .flatten();
            if let Some(command) = command {
                self.radiosity.command(command, &self.state.scene);
            }
            egui::CollapsingHeader::new("Split view")
                .default_open(false)
                .show(ui, |ui| {
                    panels::split_view::ui(
                        ui,
                        &mut self.state,
                        self.view.difference,
                        self.view.traced.status(),
                    )
                });
            // While a lamp is selected, the object's sections would edit something other
            // than what the view shows selected.
            let lamp = self.state.focus == Focus::Light;
            if lamp {
                ui.label("Material and Object: select an object (in the list or the view).");
            } else {
                egui::CollapsingHeader::new("Material")
                    .default_open(true)
                    .show(ui, |ui| {
                        panels::material::ui(ui, &mut self.state, &self.library)
                    });
            }
            let title = match self.state.scene.lights.get(self.state.selected_light) {
                Some(l) => format!(
                    "Light {} · {}",
                    self.state.selected_light + 1,
                    l.kind.label()
                ),
                None => "Light".to_owned(),
            };
            // The id stays whatever the title says, so the section keeps open or shut.
            egui::CollapsingHeader::new(title)
                .id_salt("light_section")
                .default_open(true)
                .show(ui, |ui| panels::light::ui(ui, &mut self.state));
            if !lamp {
                egui::CollapsingHeader::new("Object")
                    .default_open(true)
                    .show(ui, |ui| panels::object::ui(ui, &mut self.state));
            }
            // Last, so that the sections above keep their places.
            egui::CollapsingHeader::new("Shadows")
                .default_open(false)
                .show(ui, |ui| {
                    panels::shadows::ui(ui, &mut self.state, self.view.max_texture_side())
                });
            egui::CollapsingHeader::new("Ambient occlusion")
                .default_open(false)
                .show(ui, |ui| panels::ambient_occlusion::ui(ui, &mut self.state));
        });
    }
}

fn colour(ui: &egui::Ui, severity: Severity) -> egui::Color32 {
    match severity {
        Severity::Info => ui.visuals().text_color(),
        Severity::Warning => ui.visuals().warn_fg_color,
        Severity::Error => ui.visuals().error_fg_color,
    }
}
