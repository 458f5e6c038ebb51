//! The start-up dialog: what could not be read (kept aside, and where), and the autosave on
//! offer, with when it was written and how it differs from the scene that opened, so the user
//! can choose knowing what each answer keeps.

use super::startup::Recovery;
use super::{Edits, ShadelabApp};
use crate::app::autosave::Ending;
use crate::app::timestamp;
use crate::scene::Scene;

/// One line of the offer's table: a value in the autosave and in the scene that opened.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Row {
    pub what: &'static str,
    pub autosave: String,
    pub opened: String,
}

impl Row {
    pub fn differs(&self) -> bool {
        self.autosave != self.opened
    }
}

/// How an autosave differs from the scene that opened: the counts and the model side by side,
/// and which other parts differ.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Comparison {
    pub rows: Vec<Row>,
    /// Parts that differ beyond the rows ("object properties", "camera", …).
    pub also: Vec<&'static str>,
}

pub fn compare(autosave: &Scene, opened: &Scene) -> Comparison {
    let row = |what, a: String, b: String| Row {
        what,
        autosave: a,
        opened: b,
    };
    let rows = vec![
        row(
            "objects",
            autosave.objects.len().to_string(),
            opened.objects.len().to_string(),
        ),
        row(
            "lights",
            autosave.lights.len().to_string(),
            opened.lights.len().to_string(),
        ),
        row(
            "model",
            autosave.settings.model.label().to_owned(),
            opened.settings.model.label().to_owned(),
        ),
    ];
    let mut also = Vec::new();
    // Counts already shown: name a part only when its count is the same and it still differs.
    if autosave.objects.len() == opened.objects.len() && autosave.objects != opened.objects {
        also.push("object properties");
    }
    if autosave.lights.len() == opened.lights.len() && autosave.lights != opened.lights {
        also.push("light properties");
    }
    let mut settings = autosave.settings.clone();
    settings.model = opened.settings.model;
    if settings != opened.settings {
        also.push("shading settings");
    }
    if autosave.camera != opened.camera {
        also.push("camera");
    }
    Comparison { rows, also }
}

/// Why the autosave is offered rather than opened.
fn reason(recovery: &Recovery) -> Vec<&'static str> {
    let mut lines = Vec::new();
    match recovery.ending {
        Ending::Crashed => lines.push(crate::platform::host::UNCLEAN_ENDING),
        Ending::Unanswered => {
            lines.push("shadelab was closed last time before this question was answered.");
        }
        Ending::Clean => {}
    }
    if !recovery.autosaved.newest {
        lines.push("This is an older autosave: the newest one was missing or could not be read.");
    }
    lines
}

/// "Autosaved 2026-12-13 16:30:12 CET (4 minutes ago).", in the user's time zone.
fn written(recovery: &Recovery) -> String {
    match recovery.autosaved.written {
        Some(t) => format!(
            "Autosaved {} ({}).",
            timestamp::local(t),
            timestamp::ago(t, crate::platform::time::now())
        ),
        None => "Autosaved at a time the file system does not say.".into(),
    }
}

impl ShadelabApp {
    /// "Restore your scene?" while an autosave is on offer; "Last session" while only notes
    /// of unreadable files wait to be read.
    pub(super) fn last_session_dialog(&mut self, ctx: &egui::Context) {
        if self.session.recovery.is_none() && self.session.notes.is_empty() {
            return;
        }
        let title = match self.session.recovery {
            Some(_) => "Restore your scene?",
            None => "Last session",
        };
        let mut choice = None;
        let notes = &self.session.notes;
        let recovery = self.session.recovery.as_ref();
        let opened = &self.state.scene;
        // In the middle of the window, where it is seen first; movable, to see the scene.
        egui::Window::new(title)
            .collapsible(false)
            .resizable(false)
            .default_width(520.0)
            .pivot(egui::Align2::CENTER_CENTER)
            .default_pos(ctx.content_rect().center())
            .show(ctx, |ui| {
                for note in notes {
                    ui.colored_label(ui.visuals().warn_fg_color, note);
                }
                match recovery {
                    Some(recovery) => offer_ui(ui, recovery, opened, &mut choice),
                    None => {
                        if ui.button("OK").clicked() {
                            choice = Some(Choice::Dismiss);
                        }
                    }
                }
            });
        let Some(choice) = choice else {
            return;
        };
        self.session.notes.clear();
        let Some(recovery) = self.session.recovery.take() else {
            return;
        };
        match choice {
            Choice::Restore => {
                self.undoer.add_undo(&Edits::of(&self.state.scene));
                self.state.set_scene(recovery.autosaved.scene);
                self.messages.info("restored the autosaved scene");
            }
            Choice::Discard => match self.session.decline(&recovery) {
                Ok(kept) => self.messages.info(format!(
                    "not restored: the autosave is kept as {} {}",
                    kept.display(),
                    crate::platform::host::DECLINED_KEPT
                )),
                Err(e) => self.messages.warn(e),
            },
            Choice::Dismiss => {}
        }
    }
}

#[derive(Clone, Copy)]
enum Choice {
    Restore,
    Discard,
    /// OK on the notes alone.
    Dismiss,
}

fn offer_ui(ui: &mut egui::Ui, recovery: &Recovery, opened: &Scene, choice: &mut Option<Choice>) {
    for line in reason(recovery) {
        ui.label(line);
    }
    ui.label(written(recovery));
    let comparison = compare(&recovery.autosaved.scene, opened);
    egui::Grid::new("recovery_comparison")
        .num_columns(3)
        .spacing([24.0, 4.0])
        .show(ui, |ui| {
            ui.label("");
            ui.strong("autosave");
            ui.strong("opened now");
            ui.end_row();
            for row in &comparison.rows {
                ui.label(row.what);
                if row.differs() {
                    ui.strong(&row.autosave);
                    ui.strong(&row.opened);
                } else {
                    ui.label(&row.autosave);
                    ui.label(&row.opened);
                }
                ui.end_row();
            }
        });
    if !comparison.also.is_empty() {
        ui.label(format!("Also different: {}.", comparison.also.join(", ")));
    }
    ui.horizontal(|ui| {
        if ui
            .button("Restore")
            .on_hover_text("Open the autosaved scene instead (Ctrl+Z undoes it).")
            .clicked()
        {
            *choice = Some(Choice::Restore);
        }
        if ui
            .button("Discard")
            .on_hover_text("Keep the scene that opened; the autosave file is kept aside.")
            .clicked()
        {
            *choice = Some(Choice::Discard);
        }
    });
    let weak = ui.visuals().weak_text_color();
    ui.colored_label(
        weak,
        format!(
            "Discard keeps the autosave ({}) {}.",
            recovery.autosaved.path.display(),
            crate::platform::host::DECLINED_KEPT
        ),
    );
    ui.colored_label(weak, "Until you choose, changes are not autosaved.");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Light;
    use crate::shading::ShadingModel;

    #[test]
    fn the_comparison_shows_counts_and_model_and_names_what_else_differs() {
        let opened = Scene::default();
        let mut autosave = Scene::default();
        autosave.objects.push(autosave.objects[0].clone());
        autosave.lights.push(Light::default());
        autosave.settings.model = ShadingModel::Toon;
        let c = compare(&autosave, &opened);
        let cells: Vec<(&str, &str, &str)> = c
            .rows
            .iter()
            .map(|r| (r.what, r.autosave.as_str(), r.opened.as_str()))
            .collect();
        assert_eq!(
            cells,
            [
                ("objects", "2", "1"),
                ("lights", "2", "1"),
                ("model", "Toon", "Phong")
            ]
        );
        assert!(c.rows.iter().all(Row::differs));
        assert!(c.also.is_empty(), "{:?}", c.also);

        // Same counts and model: the parts that differ are named.
        let mut autosave = Scene::default();
        autosave.objects[0].material.shininess = 99.0;
        autosave.camera.position.x += 1.0;
        let c = compare(&autosave, &opened);
        assert!(!c.rows.iter().any(Row::differs));
        assert_eq!(c.also, ["object properties", "camera"]);
    }
}
