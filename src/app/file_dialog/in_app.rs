//! shadelab's own file dialog, for desktops where the native one cannot open: a path field
//! (Tab completes it), the listing of the folder it names, and the recent files. A path that
//! cannot be used is named under the field and the dialog stays open.

use std::path::PathBuf;

use super::listing::{self, Listing};
use super::{FilePurpose, with_extension};

/// What the user answered.
#[derive(Debug, PartialEq, Eq)]
pub enum Answer {
    Chosen(PathBuf),
    Cancelled,
}

pub struct InAppDialog {
    pub purpose: FilePurpose,
    /// The path field's text.
    typed: String,
    /// The folder `typed` names, filtered by its last part (what Tab completes from).
    listing: Listing,
    /// What the listing shows: the filtered one, or the whole folder when nothing in it
    /// starts with the typed name (a new file's name, say).
    shown: Listing,
    /// Why the desktop's dialog was not used, shown at the top.
    reason: Option<String>,
    /// Why the last try to take the path failed.
    problem: Option<String>,
    /// Focus the field on the first frame, so the user can type at once.
    focus_field: bool,
}

impl InAppDialog {
    pub fn new(purpose: FilePurpose, folder: PathBuf, reason: Option<String>) -> Self {
        let typed = listing::initial_text(&folder, purpose.suggested_name());
        let mut dialog = Self {
            listing: listing::list("", purpose.extensions()),
            shown: listing::list("", purpose.extensions()),
            purpose,
            typed: String::new(),
            reason,
            problem: None,
            focus_field: true,
        };
        dialog.set_typed(typed);
        dialog
    }

    /// The path field's text (tests type into it through the UI; this reads it back).
    pub fn typed(&self) -> &str {
        &self.typed
    }

    fn set_typed(&mut self, typed: String) {
        let extensions = self.purpose.extensions();
        self.listing = listing::list(&typed, extensions);
        self.shown = if self.listing.entries.is_empty() && !self.listing.prefix.is_empty() {
            let folder = &typed[..typed.len() - self.listing.prefix.len()];
            listing::list(folder, extensions)
        } else {
            self.listing.clone()
        };
        self.typed = typed;
        self.problem = None;
    }

    /// Draws the dialog; `Some` once the user chose a file or cancelled. `recent` is offered
    /// for scenes.
    pub fn show(&mut self, ctx: &egui::Context, recent: &[PathBuf]) -> Option<Answer> {
        let mut answer = None;
        let mut open = true;
        egui::Window::new(self.purpose.title())
            .id(egui::Id::unique("in_app_file_dialog"))
            .collapsible(false)
            .open(&mut open)
            .pivot(egui::Align2::CENTER_CENTER)
            .default_pos(ctx.content_rect().center())
            .default_width(540.0)
            .show(ctx, |ui| answer = self.contents(ui, recent));
        if !open {
            answer = Some(Answer::Cancelled);
        }
        answer
    }

    fn contents(&mut self, ui: &mut egui::Ui, recent: &[PathBuf]) -> Option<Answer> {
        if let Some(reason) = &self.reason {
            ui.label(
                egui::RichText::new(format!(
                    "The desktop's file dialog could not open ({reason}); this is shadelab's own."
                ))
                .weak(),
            );
        }
        let mut take = false;
        ui.horizontal(|ui| {
            let label = ui.label("path");
            let field = ui
                .add(
                    egui::TextEdit::singleline(&mut self.typed)
                        .desired_width(ui.available_width())
                        .lock_focus(true),
                )
                .labelled_by(label.id)
                .on_hover_text("Type a path; Tab completes it, Enter takes it.");
            if std::mem::take(&mut self.focus_field) {
                field.request_focus();
            }
            if field.changed() {
                let typed = self.typed.clone();
                self.set_typed(typed);
            }
            if field.has_focus()
                && ui.input_mut(|i| i.consume_key(egui::Modifiers::NONE, egui::Key::Tab))
                && let Some(completed) = listing::complete(&self.typed, &self.listing)
            {
                self.set_typed(completed);
            }
            take |= field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        });
        if let Some(problem) = &self.problem {
            ui.colored_label(ui.visuals().error_fg_color, problem);
        }
        ui.label(format!("In {}:", self.shown.folder.display()));
        let mut picked = None;
        egui::ScrollArea::vertical()
            .id_salt("in_app_file_listing")
            .max_height(220.0)
            .auto_shrink([false, true])
            .show(ui, |ui| {
                if let Some(problem) = &self.shown.problem {
                    ui.colored_label(ui.visuals().warn_fg_color, problem);
                } else if self.shown.entries.is_empty() {
                    ui.weak(format!(
                        "no folders or .{} files here",
                        self.purpose.extensions().join(" or .")
                    ));
                }
                for entry in &self.shown.entries {
                    let name = if entry.is_dir {
                        format!("{}/", entry.name)
                    } else {
                        entry.name.clone()
                    };
                    let response = ui.selectable_label(false, name);
                    if response.clicked() || response.double_clicked() {
                        let path = listing::entry_path(&self.typed, &self.listing, entry);
                        picked = Some((path, response.double_clicked() && !entry.is_dir));
                    }
                }
                if self.shown.truncated {
                    ui.weak(format!("(the first {} only)", listing::MAX_ENTRIES));
                }
            });
        if self.purpose.takes_scenes() && !recent.is_empty() {
            ui.label("Recent:");
            for path in recent {
                let response = ui.selectable_label(false, path.display().to_string());
                if response.clicked() || response.double_clicked() {
                    picked = Some((path.display().to_string(), response.double_clicked()));
                }
            }
        }
        if let Some((path, at_once)) = picked {
            self.set_typed(path);
            take |= at_once;
        }
        let mut answer = None;
        ui.horizontal(|ui| {
            take |= ui.button(self.purpose.verb()).clicked();
            if ui.button("Cancel").clicked() {
                answer = Some(Answer::Cancelled);
            }
        });
        if take {
            match self.check() {
                Ok(path) => answer = Some(Answer::Chosen(path)),
                Err(problem) => self.problem = Some(problem),
            }
        }
        answer
    }

    /// The typed path, if it can be used for the purpose; else what is wrong with it.
    fn check(&self) -> Result<PathBuf, String> {
        let typed = self.typed.trim();
        if typed.is_empty() || typed.ends_with('/') {
            return Err("type a file name after the folder".to_owned());
        }
        let path = with_extension(PathBuf::from(typed), self.purpose);
        if path.is_dir() {
            return Err(format!(
                "{} is a folder: type a file name in it",
                path.display()
            ));
        }
        if !self.purpose.saves() {
            return if path.is_file() {
                Ok(path)
            } else {
                Err(format!("{}: no such file", path.display()))
            };
        }
        let folder = path.parent().filter(|p| !p.as_os_str().is_empty());
        match folder {
            Some(folder) if !folder.is_dir() => {
                Err(format!("folder {} does not exist", folder.display()))
            }
            _ => Ok(path),
        }
    }
}
