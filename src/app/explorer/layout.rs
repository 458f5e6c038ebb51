//! The panels around the view: the side panel, whose tabs each walk their part of the
//! sections' list (`panels::side_panel`), and the status bar with the latest message.

use super::ShadelabApp;
use crate::app::camera_control::CameraMode;
use crate::app::messages::{Message, Severity};
use crate::app::side_tab::SideTab;
use crate::app::state::Focus;
use crate::app::window::{AppContext, AppRequest, Presence, Section};

/// Messages listed when hovering the status bar's.
const STATUS_HISTORY: usize = 8;

impl ShadelabApp {
    pub(super) fn status_bar(&self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            if crate::platform::host::SHOWS_BACKEND
                && let Some(gpu) = &self.gpu
            {
                ui.label(gpu.backend())
                    .on_hover_text("The graphics API drawing the view.");
                ui.separator();
            }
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
            crate::app::frame_costs::status(ui, &self.timeline.history);
            if let Some(p) = self.gpu.as_ref().and_then(|g| g.environment_progress()) {
                ui.separator();
                ui.label(format!("preparing environment … {} %", p.percent()));
            }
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

    /// The side panel: a row of tabs, then the chosen tab's sections, walked in order from
    /// their one list.
    pub(super) fn side_panel(&mut self, ui: &mut egui::Ui) {
        let view = self.view_facts(ui.ctx());
        tab_bar(ui, &mut self.state.side_tab);
        ui.separator();
        let tab = self.state.side_tab;
        // Each tab scrolls on its own.
        let mut area = egui::ScrollArea::vertical().id_salt(("side_panel", tab));
        // A newly opened scene starts each tab at its top (its headers stay open or shut).
        let seen = ui.scope_id().with(("side_panel_scene", tab));
        let scene = self.state.scenes_opened.0;
        if ui.data(|d| d.get_temp::<u64>(seen)) != Some(scene) {
            ui.data_mut(|d| d.insert_temp(seen, scene));
            area = area.vertical_scroll_offset(0.0);
        }
        area.show(ui, |ui| {
            for i in 0..self.sections.len() {
                let (_, sections, mut cx) = self.parts(view);
                let (its_tab, its_section) = &mut sections[i];
                if *its_tab != tab {
                    continue;
                }
                if let Some(request) = section(ui, its_section.as_mut(), &mut cx) {
                    self.carry_out(request);
                }
            }
        });
    }
}

/// The tabs, wrapped onto a second row when the panel is narrow.
fn tab_bar(ui: &mut egui::Ui, chosen: &mut SideTab) {
    ui.horizontal_wrapped(|ui| {
        for tab in SideTab::ALL {
            ui.selectable_value(chosen, tab, tab.label())
                .on_hover_text(tab.hint());
        }
    });
}

/// One section: its header, open at first or not, and its body while open.
fn section(
    ui: &mut egui::Ui,
    section: &mut dyn Section,
    cx: &mut AppContext<'_>,
) -> Option<AppRequest> {
    match section.presence(cx.state) {
        Presence::Hidden => None,
        Presence::Note(line) => {
            ui.label(line);
            None
        }
        Presence::Shown => egui::CollapsingHeader::new(section.title(cx.state))
            .id_salt(section.key())
            .default_open(section.open_at_first())
            .show(ui, |ui| section.ui(ui, cx))
            .body_returned
            .flatten(),
    }
}

fn colour(ui: &egui::Ui, severity: Severity) -> egui::Color32 {
    match severity {
        Severity::Info => ui.visuals().text_color(),
        Severity::Warning => ui.visuals().warn_fg_color,
        Severity::Error => ui.visuals().error_fg_color,
    }
}
