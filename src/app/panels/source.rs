//! The shader source pane: the WGSL of the active model, read-only, with line numbers, so a
//! student can read the code that draws what they see (and, while editing it live, the error
//! of the last save). A model's module is made of parts: its own three (lobe, diffuse form,
//! evaluation), open, and the shared ones every model starts with, collapsed. So the pane
//! shows that Gouraud is Phong's lobe, evaluated per vertex.

use crate::app::live_shaders::LiveShaders;
use crate::app::open_windows::WindowId;
use crate::app::window::{AppContext, AppRequest, AppWindow, Place};
use crate::render::draw_constants::{DRAW_PART_NAME, DrawPart, draw_part};
use crate::render::shaders::{Module, PRELUDE_NAME, prelude};
use crate::render::{DrawConstants, PassKind};
use crate::shading::ShadingModel;

/// The pane, right of the view ("shader source" in the top bar).
#[derive(Default)]
pub struct SourcePane;

impl AppWindow for SourcePane {
    fn id(&self) -> WindowId {
        WindowId::ShaderSource
    }

    fn place(&self) -> Place {
        Place::Pane
    }

    fn show(
        &mut self,
        ui: &mut egui::Ui,
        _open: &mut bool,
        cx: &mut AppContext<'_>,
    ) -> Option<AppRequest> {
        let model = cx.state.scene.settings.model;
        let constants = DrawConstants::of(&cx.state.scene);
        egui::Panel::right("shader_source")
            .resizable(true)
            .default_size(440.0)
            .show(ui, |ui| contents(ui, cx.shaders, model, &constants));
        None
    }
}

fn contents(
    ui: &mut egui::Ui,
    shaders: &mut LiveShaders,
    model: ShadingModel,
    constants: &DrawConstants,
) {
    let spec = model.spec();
    let kind = PassKind::Lit(model);
    let own: Vec<&'static str> = spec.wgsl_files().to_vec();
    ui.heading(format!("{} = {}", spec.label, own.join(" + ")));
    ui.label(spec.composition());
    if shaders.watching() {
        ui.label("Live: saving a change to one of these files reloads every model using it.")
            .on_hover_text(
                "The shaders are read from a directory and watched. A module that fails to \
                 compile keeps drawing with its last good version.",
            );
    } else if let Some(problem) = shaders.watch_problem() {
        ui.colored_label(ui.visuals().warn_fg_color, problem);
    } else if let Some(why) = crate::platform::host::no_shader_watcher() {
        ui.label(why);
    } else {
        ui.label("Built into this binary (run with --shader-dir DIR to edit them live).");
    }
    let this = kind.name();
    let own_error = shaders.error_of(this).map(str::to_owned);
    if let Some(error) = &own_error {
        ui.colored_label(ui.visuals().error_fg_color, error);
    }
    // Other models' errors, once each: a broken shared part fails every model using it.
    let mut others: Vec<String> = shaders
        .failing()
        .filter(|(pass, e)| *pass != this && own_error.as_deref() != Some(*e))
        .map(|(_, e)| e.to_owned())
        .collect();
    others.dedup();
    for error in others {
        ui.colored_label(ui.visuals().warn_fg_color, error);
    }
    ui.separator();
    let shared: Vec<&'static str> = Module::Scene(kind)
        .parts()
        .into_iter()
        .filter(|f| !own.contains(f))
        .collect();
    egui::ScrollArea::both()
        .id_salt("shader_source_scroll")
        .auto_shrink([false, false])
        .show(ui, |ui| {
            for file in &own {
                let name = shaders.set().display_name(file);
                egui::CollapsingHeader::new(egui::RichText::new(name).strong())
                    .id_salt(("shader_source_part", *file))
                    .default_open(true)
                    .show(ui, |ui| source_text(ui, as_text(shaders.text(file)), file));
            }
            ui.add_space(8.0);
            ui.label("Shared by every model, in front of the parts above:");
            egui::CollapsingHeader::new(PRELUDE_NAME)
                .id_salt("shader_source_prelude")
                .default_open(false)
                .show(ui, |ui| source_text(ui, Ok(&prelude()), "prelude"));
            for file in shared {
                let name = shaders.set().display_name(file);
                egui::CollapsingHeader::new(name)
                    .id_salt(("shader_source_shared", file))
                    .default_open(false)
                    .show(ui, |ui| source_text(ui, as_text(shaders.text(file)), file));
            }
            ui.add_space(8.0);
            ui.label("After them, generated per pipeline:");
            egui::CollapsingHeader::new(format!("{DRAW_PART_NAME}, for this scene"))
                .id_salt("shader_source_draw_part")
                .default_open(false)
                .show(ui, |ui| {
                    // Short lines: the pane scrolls sideways, so labels do not wrap.
                    ui.label("The scene's constants, written in:");
                    ui.label("one add_light per light, with its kind.");
                    ui.label("Until this is built, the generic one draws.");
                    let text = draw_part(kind, DrawPart::Constants(constants));
                    source_text(ui, Ok(&text), "draw_part");
                });
            egui::CollapsingHeader::new(format!("{DRAW_PART_NAME}, generic"))
                .id_salt("shader_source_draw_part_generic")
                .default_open(false)
                .show(ui, |ui| {
                    let text = draw_part(kind, DrawPart::Generic);
                    source_text(ui, Ok(&text), "draw_part_generic");
                });
        });
}

/// A file read for the pane, as the text or the reason it could not be read.
fn as_text(read: &Result<String, String>) -> Result<&str, &str> {
    read.as_deref().map_err(String::as_str)
}

/// A file's text in a monospace, selectable, read-only view with line numbers beside it.
fn source_text(ui: &mut egui::Ui, text: Result<&str, &str>, id: &str) {
    let text = match text {
        Ok(text) => text,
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
