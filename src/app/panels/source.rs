//! The shader source pane: the active model's WGSL, read-only, with line numbers, so a student
//! can read the code that draws what they see (and, while editing it live, the error of the
//! last save). `common.wgsl`, which every model's file is appended to, is in a collapsed
//! section below.

use crate::app::live_shaders::LiveShaders;
use crate::render::PassKind;
use crate::render::shader_source::{COMMON_FILE, pass_file};
use crate::shading::ShadingModel;

pub fn ui(ui: &mut egui::Ui, shaders: &mut LiveShaders, model: ShadingModel) {
    let file = pass_file(PassKind::Lit(model));
    let name = shaders.set().display_name(file);
    ui.heading(&name);
    if shaders.watching() {
        ui.label("Live: saving a change to this file reloads it.")
            .on_hover_text(
                "The shaders are read from a directory and watched. A module that fails to \
                 compile keeps drawing with its last good version.",
            );
    } else if let Some(problem) = shaders.watch_problem() {
        ui.colored_label(ui.visuals().warn_fg_color, problem);
    } else {
        ui.label("Built into this binary (run with --shader-dir DIR to edit them live).");
    }
    if let Some(error) = shaders.error_of(file) {
        ui.colored_label(ui.visuals().error_fg_color, error);
    }
    let others: Vec<String> = shaders
        .errors()
        .filter(|e| !e.starts_with(&name))
        .map(str::to_owned)
        .collect();
    for error in others {
        ui.colored_label(ui.visuals().warn_fg_color, error);
    }
    ui.separator();
    egui::ScrollArea::both()
        .id_salt("shader_source_scroll")
        .auto_shrink([false, false])
        .show(ui, |ui| {
            source_text(ui, shaders.text(file), file);
            ui.add_space(8.0);
            egui::CollapsingHeader::new(COMMON_FILE)
                .id_salt("shader_source_common")
                .default_open(false)
                .show(ui, |ui| {
                    ui.label("Every model's file is appended to this one before it is compiled.");
                    source_text(ui, shaders.text(COMMON_FILE), COMMON_FILE);
                });
        });
}

/// A file's text in a monospace, selectable, read-only view with line numbers beside it.
fn source_text(ui: &mut egui::Ui, text: &Result<String, String>, id: &str) {
    let text = match text {
        Ok(text) => text.as_str(),
        Err(problem) => {
            ui.colored_label(ui.visuals().error_fg_color, problem);
            return;
        }
    };
    let lines = text.lines().count().max(1);
    let width = lines.to_string().len();
    let numbers: String = (1..=lines)
        .map(|n| format!("{n:>width$}"))
        .collect::<Vec<_>>()
        .join("\n");
    ui.horizontal_top(|ui| {
        ui.add(
            egui::Label::new(
                egui::RichText::new(numbers)
                    .monospace()
                    .color(ui.visuals().weak_text_color()),
            )
            .selectable(false),
        );
        // Laid out without wrapping, in the numbers' font, so each line stays beside its number.
        let mut layouter = |ui: &egui::Ui, buffer: &dyn egui::TextBuffer, _wrap: f32| {
            let font = egui::TextStyle::Monospace.resolve(ui.style());
            let job = egui::text::LayoutJob::simple(
                buffer.as_str().to_owned(),
                font,
                ui.visuals().text_color(),
                f32::INFINITY,
            );
            ui.fonts_mut(|f| f.layout_job(job))
        };
        // A `&str` buffer: selectable and copyable, never editable.
        let mut view = text;
        ui.add(
            egui::TextEdit::multiline(&mut view)
                .id_salt(("shader_source", id))
                .code_editor()
                .frame(egui::Frame::NONE)
                .margin(egui::Margin::ZERO)
                .desired_rows(lines)
                .layouter(&mut layouter),
        );
    });
}
