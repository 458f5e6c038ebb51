//! The top bar (File menu, model, camera, gizmo, toggles) and the keyboard shortcuts that do
//! what its entries do.

use super::ShadelabApp;
use super::memory_guard;
use crate::app::camera_control::CameraMode;
use crate::app::examples;
use crate::app::gizmo::GizmoMode;
use crate::app::input::MODEL_KEY_COUNT;
use crate::app::open_windows::WindowId;
use crate::app::state::Edits;
use crate::app::widgets::window_toggle;
use crate::shading::ShadingModel;

impl ShadelabApp {
    /// Ctrl+O and Ctrl+S, wherever the pointer is.
    pub(super) fn shortcuts(&mut self, ctx: &egui::Context) {
        let (open, save) = ctx.input_mut(|i| {
            (
                i.consume_key(egui::Modifiers::COMMAND, egui::Key::O),
                i.consume_key(egui::Modifiers::COMMAND, egui::Key::S),
            )
        });
        if open {
            self.open_dialog();
        }
        if save {
            self.save(false);
        }
    }

    /// The top bar; in a narrow window it wraps onto a second row, so every entry stays in reach.
    pub(super) fn top_bar(&mut self, ui: &mut egui::Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.horizontal_wrapped(|ui| self.top_bar_entries(ui))
        });
    }

    fn top_bar_entries(&mut self, ui: &mut egui::Ui) {
        self.file_menu(ui);
        ui.separator();
        let settings = &mut self.state.scene.settings;
        let label = ui.label("Model").on_hover_text(model_keys_hint());
        egui::ComboBox::from_id_salt("top_model")
            .selected_text(settings.model.label())
            .show_ui(ui, |ui| {
                for model in ShadingModel::ALL {
                    ui.selectable_value(&mut settings.model, model, model.label())
                        .on_hover_text(model.summary());
                }
            })
            .response
            .labelled_by(label.id);
        ui.separator();
        ui.label("Camera");
        ui.selectable_value(&mut self.state.camera_mode, CameraMode::Fly, "fly")
            .on_hover_text("WASD to move, right-drag to look, scroll to zoom (O switches).");
        ui.selectable_value(&mut self.state.camera_mode, CameraMode::Orbit, "orbit")
            .on_hover_text("Left-drag to orbit the selected object, scroll to dolly (O switches).");
        if ui
            .button("reset camera")
            .on_hover_text("Back to the scene's camera (R).")
            .clicked()
        {
            self.state.scene.camera = self.state.home_camera.clone();
        }
        ui.separator();
        ui.label("Gizmo")
            .on_hover_text("What dragging the axis handles on the selection does.");
        for mode in GizmoMode::ALL {
            ui.selectable_value(&mut self.state.gizmo_mode, mode, mode.label())
                .on_hover_text(format!(
                    "Drag a handle to {} the selection along that axis.",
                    mode.label()
                ));
        }
        window_toggle(ui, &mut self.state.windows, WindowId::Inspector, "inspect").on_hover_text(
            "Click a pixel to see why it has its colour: vectors, dot products, terms, \
                 and the GPU's value.",
        );
        ui.separator();
        ui.toggle_value(&mut self.state.show_plot, "frame times")
            .on_hover_text("Show the frame-time plot (the window then repaints continuously).");
        let windows = &mut self.state.windows;
        window_toggle(ui, windows, WindowId::Measure, "measure")
            .on_hover_text("Time what each shading model costs on the GPU.");
        window_toggle(ui, windows, WindowId::ShaderSource, "shader source")
            .on_hover_text("Show the WGSL that draws the active model (read-only).");
        if ui
            .button("help")
            .on_hover_text("Keys and mouse (F1).")
            .clicked()
        {
            windows.toggle(WindowId::Help);
        }
    }

    fn file_menu(&mut self, ui: &mut egui::Ui) {
        ui.menu_button("File", |ui| {
            if ui.button("Open…  (Ctrl+O)").clicked() {
                ui.close();
                self.open_dialog();
            }
            // In a browser a save is a download: the entries say so.
            let note = crate::platform::user_file::save_note();
            if with_note(ui.button("Save  (Ctrl+S)"), note).clicked() {
                ui.close();
                self.save(false);
            }
            if with_note(ui.button("Save As…"), note).clicked() {
                ui.close();
                self.save(true);
            }
            ui.menu_button("Recent", |ui| {
                if let Some(why) = crate::platform::user_file::no_reopening() {
                    // Nothing listed can open here: the menu says why instead.
                    ui.label(why);
                    return;
                }
                if self.state.recent_files.is_empty() {
                    ui.label("No recent files.");
                }
                for path in self.state.recent_files.clone() {
                    if ui.button(path.display().to_string()).clicked() {
                        ui.close();
                        self.open(&path);
                    }
                }
            });
            ui.menu_button("Examples", |ui| {
                for (name, about, _) in examples::EXAMPLES {
                    if ui.button(*name).on_hover_text(*about).clicked() {
                        ui.close();
                        self.open_example(name);
                    }
                }
            });
            if ui
                .button("New (the thesis scene)")
                .on_hover_text("Start again from the thesis scene: pearl cube, white lamp. Ctrl+Z brings this scene back.")
                .clicked()
            {
                ui.close();
                self.new_scene();
            }
            ui.separator();
            if ui.button("Save image…").clicked() {
                ui.close();
                self.windows.save_image.size = self.view.pixels;
                self.state.windows.open(WindowId::SaveImage);
            }
        });
    }
}

impl ShadelabApp {
    /// Back to the thesis scene, untitled; the status bar says how to get the old one back.
    pub fn new_scene(&mut self) {
        self.undoer.add_undo(&Edits::of(&self.state.scene));
        self.state.reset_scene();
        self.mark_saved();
        self.messages
            .info("New scene: the thesis scene. Ctrl+Z brings back the one you had.");
    }

    /// Opens a built-in example as an untitled scene (Save asks where).
    pub fn open_example(&mut self, name: &str) {
        let (gpu, size, msaa) = (self.gpu.as_ref(), self.view.pixels, self.state.msaa());
        let loaded = examples::load(name).and_then(|scene| {
            memory_guard::fits(gpu, &scene, size, msaa)
                .map(|()| scene)
                .map_err(|why| format!("cannot open the example {name}: {why}"))
        });
        match loaded {
            Ok(scene) => {
                self.undoer.add_undo(&Edits::of(&self.state.scene));
                self.state.reset_scene();
                self.state.set_scene(scene);
                // Nothing to lose: the example is built in.
                self.mark_saved();
                self.messages.info(format!(
                    "Opened the example {name} (untitled: Save asks where). Ctrl+Z brings back \
                     the scene you had."
                ));
            }
            Err(message) => self.messages.error(message),
        }
    }
}

/// `response` with `note` as its hover text, where there is one.
fn with_note(response: egui::Response, note: Option<&str>) -> egui::Response {
    match note {
        Some(note) => response.on_hover_text(note),
        None => response,
    }
}

/// "Keys 1 … 8 switch too.", from the models there are and the keys that pick them.
fn model_keys_hint() -> String {
    let keys = ShadingModel::ALL.len().min(MODEL_KEY_COUNT);
    format!("Keys 1 … {keys} switch too.")
}
