//! The explorer: panels that edit the [`AppState`], a viewport that draws it.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use egui::util::undoer::Undoer;
use glam::{Quat, Vec3};

use super::autosave::Autosave;
use super::camera_control::{self, CameraMode};
use super::frame_history::{FrameHistory, FrameSample};
use super::gizmo::{self, GizmoEdit, GizmoMode};
use super::panels::compare::ViewMode;
use super::panels::inspector::PixelReport;
use super::state::Focus;
use super::state::{AppState, Edits, STORAGE_KEY};
use super::viewport::{self, ViewportCallback, ViewportResources};
use super::{documents, help, input, panels, plot};
use crate::render::Msaa;
use crate::render::gpu_errors::GpuErrorLog;
use crate::scene::{MaterialLibrary, Scene};
use crate::shading::ShadingModel;

/// How the app starts.
#[derive(Clone, Debug, Default)]
pub struct AppOptions {
    /// Ignore saved state.
    pub reset: bool,
    /// Start with this scene (already loaded and checked).
    pub scene: Option<Scene>,
    /// Save a screenshot after this many frames, then close.
    pub screenshot_after: Option<(u64, PathBuf)>,
    /// Where to autosave; `None` turns autosave and crash recovery off (tests).
    pub data_dir: Option<PathBuf>,
    /// Where the WGSL comes from; a directory is watched and reloaded live.
    pub shaders: crate::render::ShaderSet,
}

struct ScreenshotPlan {
    after_frames: u64,
    path: PathBuf,
    requested: bool,
    done: Arc<AtomicBool>,
}

pub struct ShadelabApp {
    pub state: AppState,
    library: MaterialLibrary,
    undoer: Undoer<Edits>,
    history: FrameHistory,
    /// Whether the window has a wgpu renderer; without one the app runs without its viewport.
    has_gpu: bool,
    gpu_note: String,
    max_texture_side: u32,
    show_help: bool,
    last_model: ShadingModel,
    frames: u64,
    screenshot: Option<ScreenshotPlan>,
    status: Option<String>,
    /// A message shown in a dialog until dismissed (a file that failed to load, say).
    error_dialog: Option<String>,
    save_image: Option<SaveImageDialog>,
    gizmo_mode: GizmoMode,
    /// Last drawn viewport rect, for "Save image" at the viewport's size.
    viewport_pixels: [u32; 2],
    autosave: Option<Autosave>,
    /// A scene left by a session that crashed, until the user restores or discards it.
    recovery: Option<Scene>,
    gpu_errors: Option<GpuErrorLog>,
    device: Option<wgpu::Device>,
    /// Clicks in the view inspect pixels instead of selecting objects.
    pub inspect_mode: bool,
    /// A clicked pixel (in target pixels) waiting to be inspected after this frame's UI.
    pending_inspect: Option<[u32; 2]>,
    pixel_report: Option<PixelReport>,
    /// The scene the report was made from, to tell when it is out of date.
    inspected_scene: Option<Scene>,
    /// The difference view's mean and max (0..255), and when they were last read (egui time).
    difference: Option<(f32, u8)>,
    difference_read_at: f64,
    /// Where the 3D view was last laid out, in points.
    viewport_rect: egui::Rect,
    /// Live shader editing and the source pane's texts.
    shaders: super::live_shaders::LiveShaders,
    show_source: bool,
    /// The "Measure" window: "Compare models" and its results.
    pub measure: panels::measure::Measure,
}

/// The "Save image" window's choices.
struct SaveImageDialog {
    size: [u32; 2],
}

impl ShadelabApp {
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Self {
        let saved = if options.reset {
            None
        } else {
            cc.storage
                .and_then(|s| eframe::get_value::<AppState>(s, STORAGE_KEY))
        };
        let mut state = match (options.scene, saved) {
            (Some(scene), Some(saved)) => AppState {
                home_camera: scene.camera.clone(),
                scene,
                ..saved
            },
            (Some(scene), None) => AppState::with_scene(scene),
            (None, Some(saved)) => saved,
            (None, None) => AppState::default(),
        };
        state.clamp_selection();

        let gpu_errors = cc
            .wgpu_render_state
            .as_ref()
            .map(|rs| GpuErrorLog::install(&rs.device));
        let device = cc.wgpu_render_state.as_ref().map(|rs| rs.device.clone());
        let (autosave, recovery) = match options.data_dir {
            Some(dir) => {
                let (autosave, recovered) = Autosave::start(dir);
                (Some(autosave), recovered)
            }
            None => (None, None),
        };
        // Offer a crashed session's scene only when it differs from what we start with.
        let recovery = recovery.filter(|scene| *scene != state.scene);
        let (has_gpu, gpu_note, max_texture_side) = match &cc.wgpu_render_state {
            Some(render_state) => {
                ViewportResources::install(render_state);
                let info = render_state.adapter.get_info();
                let timestamps = render_state
                    .device
                    .features()
                    .contains(wgpu::Features::TIMESTAMP_QUERY);
                let adapter = crate::render::describe_adapter(&info);
                (
                    true,
                    if timestamps {
                        format!("not measured yet on {adapter}")
                    } else {
                        format!("not supported by {adapter}")
                    },
                    render_state.device.limits().max_texture_dimension_2d,
                )
            }
            None => (false, "no wgpu renderer".into(), 0),
        };
        Self {
            last_model: state.scene.settings.model,
            state,
            library: MaterialLibrary::builtin(),
            undoer: Undoer::default(),
            history: FrameHistory::default(),
            has_gpu,
            gpu_note,
            max_texture_side,
            show_help: false,
            frames: 0,
            screenshot: options
                .screenshot_after
                .map(|(after_frames, path)| ScreenshotPlan {
                    after_frames,
                    path,
                    requested: false,
                    done: Arc::new(AtomicBool::new(false)),
                }),
            status: None,
            error_dialog: None,
            save_image: None,
            gizmo_mode: GizmoMode::Translate,
            viewport_pixels: [1280, 720],
            autosave,
            recovery,
            gpu_errors,
            device,
            inspect_mode: false,
            difference: None,
            difference_read_at: f64::MIN,
            viewport_rect: egui::Rect::NOTHING,
            pending_inspect: None,
            pixel_report: None,
            inspected_scene: None,
            shaders: super::live_shaders::LiveShaders::start(
                options.shaders,
                &cc.egui_ctx,
                cc.wgpu_render_state.as_ref(),
            ),
            show_source: false,
            measure: Default::default(),
        }
    }

    /// The difference view's numbers, read back twice a second while it is shown.
    fn refresh_difference(&mut self, frame: &eframe::Frame, now: f64) {
        if self.state.comparison.mode != ViewMode::Difference {
            self.difference = None;
            return;
        }
        if now - self.difference_read_at < 0.5 {
            return;
        }
        self.difference_read_at = now;
        if let Some(rs) = frame.wgpu_render_state() {
            self.difference = viewport::viewport_difference(rs);
        }
    }

    /// Where the 3D view was last laid out, in points.
    pub fn viewport_rect(&self) -> egui::Rect {
        self.viewport_rect
    }

    /// The difference view's latest mean and max, 0..255.
    pub fn difference(&self) -> Option<(f32, u8)> {
        self.difference
    }

    /// The inspector's report of the last clicked pixel.
    pub fn pixel_report(&self) -> Option<&PixelReport> {
        self.pixel_report.as_ref()
    }

    /// Inspects pixel (x, y) of the viewport's image: the CPU reference there, and the value
    /// the GPU drew (read back from the viewport's target).
    pub fn inspect_pixel(&mut self, frame: &eframe::Frame, x: u32, y: u32) {
        let [w, h] = self.viewport_pixels;
        let scene = &self.state.scene;
        let model = scene.settings.model;
        let Some(inspection) =
            crate::shading::inspect::inspect(scene, model, w, h, x, y, self.state.selected_light)
        else {
            self.pixel_report = None;
            self.status = Some(format!(
                "pixel {x}, {y} shows the background: nothing to inspect"
            ));
            return;
        };
        let gpu = frame
            .wgpu_render_state()
            .and_then(|rs| viewport::read_viewport_texel(rs, x, y));
        self.pixel_report = Some(PixelReport {
            inspection,
            gpu,
            stale: false,
        });
        self.inspected_scene = Some(scene.clone());
    }

    /// The device the window renders with (tests provoke GPU errors on it).
    pub fn device(&self) -> Option<&wgpu::Device> {
        self.device.as_ref()
    }

    /// The status bar's line: the latest problem, if any.
    pub fn status(&self) -> Option<&str> {
        self.status.as_deref()
    }

    pub fn history(&self) -> &FrameHistory {
        &self.history
    }

    /// The viewport's size in pixels at the last frame.
    pub fn viewport_pixels(&self) -> [u32; 2] {
        self.viewport_pixels
    }

    pub fn set_model(&mut self, model: ShadingModel) {
        self.state.scene.settings.model = model;
    }

    fn reset_scene(&mut self) {
        let keep = (self.state.show_plot, self.state.msaa);
        self.state = AppState::default();
        (self.state.show_plot, self.state.msaa) = keep;
    }

    fn top_bar(&mut self, ui: &mut egui::Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            self.file_menu(ui);
            ui.separator();
            let settings = &mut self.state.scene.settings;
            let label = ui.label("Model").on_hover_text("Keys 1 … 4 switch too.");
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
                .on_hover_text(
                    "Left-drag to orbit the selected object, scroll to dolly (O switches).",
                );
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
                ui.selectable_value(&mut self.gizmo_mode, mode, mode.label())
                    .on_hover_text(format!(
                        "Drag a handle to {} the selection along that axis.",
                        mode.label()
                    ));
            }
            ui.toggle_value(&mut self.inspect_mode, "inspect")
                .on_hover_text("Click a pixel to see why it has its colour: vectors, dot products, terms, and the GPU's value.");
            ui.separator();
            if ui
                .button("reset scene")
                .on_hover_text("Back to the thesis scene: pearl cube, white lamp.")
                .clicked()
            {
                self.undoer.add_undo(&Edits::of(&self.state.scene));
                self.reset_scene();
            }
            ui.toggle_value(&mut self.state.show_plot, "frame times")
                .on_hover_text("Show the frame-time plot (the window then repaints continuously).");
            ui.toggle_value(&mut self.measure.open, "measure")
                .on_hover_text("Compare what each shading model costs on the GPU.");
            ui.toggle_value(&mut self.show_source, "shader source")
                .on_hover_text("Show the WGSL that draws the active model (read-only).");
            if ui
                .button("help")
                .on_hover_text("Keys and mouse (F1).")
                .clicked()
            {
                self.show_help = !self.show_help;
            }
        });
    }

    fn file_menu(&mut self, ui: &mut egui::Ui) {
        ui.menu_button("File", |ui| {
            if ui.button("Open…  (Ctrl+O)").clicked() {
                ui.close();
                self.open_dialog();
            }
            if ui.button("Save  (Ctrl+S)").clicked() {
                ui.close();
                self.save(false);
            }
            if ui.button("Save As…").clicked() {
                ui.close();
                self.save(true);
            }
            ui.menu_button("Recent", |ui| {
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
            ui.separator();
            if ui.button("Save image…").clicked() {
                ui.close();
                self.save_image = Some(SaveImageDialog {
                    size: self.viewport_pixels,
                });
            }
        });
    }

    /// Opens a scene file; on failure the current scene stays and a dialog says why.
    pub fn open(&mut self, path: &std::path::Path) {
        let before = Edits::of(&self.state.scene);
        match documents::open(&mut self.state, path) {
            Ok(()) => self.undoer.add_undo(&before),
            Err(message) => self.error_dialog = Some(message),
        }
    }

    fn open_dialog(&mut self) {
        if let Some(path) = documents::ask_open() {
            self.open(&path);
        }
    }

    /// Saves to the current file, or asks where when there is none or `ask` is set.
    pub fn save(&mut self, ask: bool) {
        let path = match (&self.state.current_file, ask) {
            (Some(path), false) => Some(path.clone()),
            _ => documents::ask_save("Save scene", "ron", "scene.ron"),
        };
        if let Some(path) = path {
            self.save_to(&path);
        }
    }

    pub fn save_to(&mut self, path: &std::path::Path) {
        match documents::save(&mut self.state, path) {
            Ok(()) => self.status = Some(format!("saved {}", path.display())),
            Err(message) => self.error_dialog = Some(message),
        }
    }

    fn recovery_dialog(&mut self, ctx: &egui::Context) {
        let Some(scene) = &self.recovery else {
            return;
        };
        let mut choice = None;
        egui::Window::new("Restore your scene?")
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label("shadelab did not close cleanly last time.");
                ui.label(format!(
                    "An autosaved scene with {} objects and {} lights can be restored.",
                    scene.objects.len(),
                    scene.lights.len()
                ));
                ui.horizontal(|ui| {
                    if ui.button("Restore").clicked() {
                        choice = Some(true);
                    }
                    if ui.button("Discard").clicked() {
                        choice = Some(false);
                    }
                });
            });
        match choice {
            Some(true) => {
                if let Some(scene) = self.recovery.take() {
                    self.undoer.add_undo(&Edits::of(&self.state.scene));
                    self.state.home_camera = scene.camera.clone();
                    self.state.scene = scene;
                    self.state.clamp_selection();
                }
            }
            Some(false) => self.recovery = None,
            None => {}
        }
    }

    fn dialogs(&mut self, ctx: &egui::Context, frame: &eframe::Frame) {
        self.recovery_dialog(ctx);
        if let Some(message) = self.error_dialog.clone() {
            let mut open = true;
            egui::Window::new("Something went wrong")
                .collapsible(false)
                .resizable(false)
                .open(&mut open)
                .show(ctx, |ui| {
                    ui.label(message);
                    ui.label("The current scene was not changed.");
                    if ui.button("OK").clicked() {
                        self.error_dialog = None;
                    }
                });
            if !open {
                self.error_dialog = None;
            }
        }
        let Some(dialog) = &mut self.save_image else {
            return;
        };
        let mut open = true;
        let mut chosen = None;
        egui::Window::new("Save image")
            .collapsible(false)
            .resizable(false)
            .open(&mut open)
            .show(ctx, |ui| {
                let viewport = self.viewport_pixels;
                ui.radio_value(&mut dialog.size, viewport, format!("viewport size ({}×{})", viewport[0], viewport[1]));
                ui.radio_value(&mut dialog.size, [1920, 1080], "1920×1080");
                ui.radio_value(&mut dialog.size, [3840, 2160], "3840×2160 (4K)");
                ui.horizontal(|ui| {
                    ui.label("custom");
                    ui.add(egui::DragValue::new(&mut dialog.size[0]).range(1..=16384).suffix(" px wide"));
                    ui.add(egui::DragValue::new(&mut dialog.size[1]).range(1..=16384).suffix(" px high"));
                });
                ui.label("Rendered offscreen with the current model, so any size works up to the GPU's limit.");
                if ui.button("Save PNG…").clicked() {
                    chosen = Some(dialog.size);
                }
            });
        if !open {
            self.save_image = None;
        }
        if let Some([w, h]) = chosen
            && let Some(path) = documents::ask_save("Save image", "png", "shadelab.png")
        {
            self.save_image = None;
            self.save_image_to(frame, &path, w, h);
        }
    }

    /// Renders the scene offscreen at `w`×`h` and writes it to `path` as PNG.
    pub fn save_image_to(&mut self, frame: &eframe::Frame, path: &std::path::Path, w: u32, h: u32) {
        let Some(render_state) = frame.wgpu_render_state() else {
            self.error_dialog = Some("No wgpu renderer: images cannot be rendered.".into());
            return;
        };
        if w > self.max_texture_side || h > self.max_texture_side {
            self.error_dialog = Some(format!(
                "{w}×{h} is larger than this GPU allows ({} pixels per side).",
                self.max_texture_side
            ));
            return;
        }
        let msaa = if self.state.msaa { Msaa::X4 } else { Msaa::Off };
        let result =
            viewport::render_image(render_state, &self.state.scene, msaa, w, h).and_then(|image| {
                crate::files::save_png_atomically(&image, path).map_err(|e| format!("{e:#}"))
            });
        match result {
            Ok(()) => self.status = Some(format!("saved {w}×{h} image to {}", path.display())),
            Err(message) => self.error_dialog = Some(message),
        }
    }

    fn side_panel(&mut self, ui: &mut egui::Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            egui::CollapsingHeader::new("Scene")
                .default_open(true)
                .show(ui, |ui| panels::outliner::ui(ui, &mut self.state));
            egui::CollapsingHeader::new("Shading model")
                .default_open(true)
                .show(ui, |ui| panels::shading::ui(ui, &mut self.state));
            egui::CollapsingHeader::new("Compare two models")
                .default_open(false)
                .show(ui, |ui| {
                    panels::compare::ui(ui, &mut self.state, self.difference)
                });
            egui::CollapsingHeader::new("Material")
                .default_open(true)
                .show(ui, |ui| {
                    panels::material::ui(ui, &mut self.state, &self.library)
                });
            egui::CollapsingHeader::new("Light")
                .default_open(true)
                .show(ui, |ui| panels::light::ui(ui, &mut self.state));
            egui::CollapsingHeader::new("Object")
                .default_open(true)
                .show(ui, |ui| panels::object::ui(ui, &mut self.state));
        });
    }

    fn viewport(&mut self, ui: &mut egui::Ui, dt: f32) -> bool {
        let (rect, response) =
            ui.allocate_exact_size(ui.available_size(), egui::Sense::click_and_drag());
        if response.clicked() || response.drag_started() {
            response.request_focus();
        }
        let frame_input = input::read(ui.ctx(), &response, self.state.camera_mode);
        self.apply_input(&frame_input, dt);

        if !self.has_gpu {
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "No wgpu renderer: the 3D view is unavailable.",
                egui::FontId::proportional(16.0),
                ui.visuals().warn_fg_color,
            );
            return frame_input.moving;
        }
        let aspect = rect.width() / rect.height().max(1.0);
        self.viewport_rect = rect;
        if response.clicked()
            && let Some(pointer) = response.interact_pointer_pos()
        {
            if self.inspect_mode {
                let ppp = ui.ctx().pixels_per_point();
                let local = (pointer - rect.min) * ppp;
                self.pending_inspect = Some([local.x.max(0.0) as u32, local.y.max(0.0) as u32]);
            } else {
                self.pick(rect, pointer, aspect);
            }
        }
        if let Some(size) =
            viewport::pixel_size(rect, ui.ctx().pixels_per_point(), self.max_texture_side)
        {
            self.viewport_pixels = size;
            let msaa = if self.state.msaa { Msaa::X4 } else { Msaa::Off };
            ui.painter().add(egui_wgpu::Callback::new_paint_callback(
                rect,
                ViewportCallback {
                    scene: self.state.scene.clone(),
                    model: self.state.scene.settings.model,
                    size,
                    msaa,
                    compare: self.state.comparison.composite(),
                },
            ));
        }
        if self.state.comparison.mode == ViewMode::Split {
            self.split_divider(ui, rect);
        }
        // After the scene, so the handles and arrows are drawn on top of it.
        if self.inspect_mode {
            self.inspector_arrows(ui, rect, aspect);
        } else {
            self.gizmo(ui, rect, aspect);
        }
        frame_input.moving
    }

    /// The split view's divider: a line to drag, with the two models' names beside it.
    fn split_divider(&mut self, ui: &mut egui::Ui, rect: egui::Rect) {
        let c = &mut self.state.comparison;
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
        let first = self.state.scene.settings.model.label();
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
            c.second_model.label(),
            font,
            egui::Color32::WHITE,
        );
    }

    /// Arrows for N, L, V, R and H at the inspected point, as in textbook diagrams.
    fn inspector_arrows(&self, ui: &egui::Ui, rect: egui::Rect, aspect: f32) {
        let Some(report) = &self.pixel_report else {
            return;
        };
        let i = &report.inspection;
        let projector = gizmo::Projector {
            view_projection: self.state.scene.camera.view_projection(aspect),
            rect,
        };
        let length = (self.state.scene.camera.position - i.point).length() * 0.12;
        let painter = ui.painter_at(rect);
        let arrows = [
            ("N", i.n, egui::Color32::from_rgb(240, 240, 240)),
            ("L", i.l, egui::Color32::from_rgb(250, 210, 60)),
            ("V", i.v, egui::Color32::from_rgb(90, 200, 250)),
            ("R", i.r, egui::Color32::from_rgb(250, 120, 90)),
            ("H", i.h, egui::Color32::from_rgb(170, 120, 250)),
        ];
        let Some(origin) = projector.to_screen(i.point) else {
            return;
        };
        for (name, direction, colour) in arrows {
            if let Some(tip) = projector.to_screen(i.point + direction * length) {
                painter.arrow(origin, tip - origin, egui::Stroke::new(2.0, colour));
                painter.text(
                    tip,
                    egui::Align2::LEFT_BOTTOM,
                    name,
                    egui::FontId::proportional(15.0),
                    colour,
                );
            }
        }
        painter.circle_stroke(origin, 4.0, egui::Stroke::new(1.5, egui::Color32::WHITE));
    }

    /// Selects what is under the pointer: a lamp marker or an object.
    fn pick(&mut self, rect: egui::Rect, pointer: egui::Pos2, aspect: f32) {
        let ndc = glam::Vec2::new(
            (pointer.x - rect.left()) / rect.width() * 2.0 - 1.0,
            1.0 - (pointer.y - rect.top()) / rect.height() * 2.0,
        );
        let scene = &self.state.scene;
        let ray =
            crate::scene::Ray::through_ndc(scene.camera.view_projection(aspect).inverse(), ndc);
        let lamp = scene
            .lights
            .iter()
            .enumerate()
            .filter(|_| scene.settings.show_light_markers)
            .filter_map(|(i, l)| {
                ray.hit_sphere(l.position, scene.settings.light_marker_size)
                    .map(|t| (t, i))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, i)) = lamp {
            self.state.selected_light = i;
            self.state.focus = Focus::Light;
        } else if let Some(i) = crate::scene::pick_object(scene, aspect, ndc) {
            self.state.selected_object = i;
            self.state.focus = Focus::Object;
        }
    }

    fn gizmo(&mut self, ui: &mut egui::Ui, rect: egui::Rect, aspect: f32) {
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
                    self.gizmo_mode,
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

    fn apply_input(&mut self, frame_input: &input::FrameInput, dt: f32) {
        let state = &mut self.state;
        if frame_input.toggle_camera_mode {
            state.camera_mode = match state.camera_mode {
                CameraMode::Fly => CameraMode::Orbit,
                CameraMode::Orbit => CameraMode::Fly,
            };
        }
        if frame_input.reset_camera {
            state.scene.camera = state.home_camera.clone();
        }
        match state.camera_mode {
            CameraMode::Fly => camera_control::fly(
                &mut state.scene.camera,
                &frame_input.fly,
                dt,
                state.fly_speed,
            ),
            CameraMode::Orbit => {
                let target = state
                    .scene
                    .objects
                    .get(state.selected_object)
                    .map_or(Vec3::ZERO, |o| o.transform.translation);
                if frame_input.orbit_drag != glam::Vec2::ZERO || frame_input.fly.zoom != 0.0 {
                    camera_control::orbit(
                        &mut state.scene.camera,
                        target,
                        frame_input.orbit_drag,
                        frame_input.fly.zoom,
                    );
                }
            }
        }
        if let Some(i) = frame_input.model_key
            && let Some(model) = ShadingModel::ALL.get(i)
        {
            state.scene.settings.model = *model;
        }
        if frame_input.toggle_help {
            self.show_help = !self.show_help;
        }
        let current = Edits::of(&self.state.scene);
        let restored = if frame_input.undo {
            self.undoer.undo(&current).cloned()
        } else if frame_input.redo {
            self.undoer.redo(&current).cloned()
        } else {
            None
        };
        if let Some(edits) = restored {
            edits.apply(&mut self.state.scene);
            self.state.clamp_selection();
        }
    }

    fn orbit_light(&mut self, dt: f32) {
        let state = &mut self.state;
        if !state.orbit_light {
            return;
        }
        let centre = state
            .scene
            .objects
            .get(state.selected_object)
            .map_or(Vec3::ZERO, |o| o.transform.translation);
        if let Some(light) = state.scene.lights.get_mut(state.selected_light) {
            let turn = Quat::from_rotation_y((state.orbit_speed * dt).to_radians());
            light.position = centre + turn * (light.position - centre);
            // Spot and directional lights turn with it, so they keep pointing the same way.
            light.direction = turn * light.direction;
        }
    }

    fn screenshot(&mut self, ctx: &egui::Context) {
        let Some(plan) = &mut self.screenshot else {
            return;
        };
        if plan.done.load(Ordering::SeqCst) {
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            return;
        }
        if self.frames >= plan.after_frames && !plan.requested {
            plan.requested = true;
            let (path, done, repaint) = (plan.path.clone(), plan.done.clone(), ctx.clone());
            ctx.request_screenshot(move |image| {
                let pixels: Vec<u8> = image.pixels.iter().flat_map(|c| c.to_array()).collect();
                let saved =
                    image::RgbaImage::from_raw(image.size[0] as u32, image.size[1] as u32, pixels)
                        .map(|img| crate::files::save_png_atomically(&img, &path));
                match saved {
                    Some(Ok(())) => eprintln!("shadelab: saved screenshot to {}", path.display()),
                    Some(Err(e)) => eprintln!("shadelab: error: {e:#}"),
                    None => eprintln!("shadelab: error: screenshot has an unexpected size"),
                }
                done.store(true, Ordering::SeqCst);
                repaint.request_repaint();
            });
        }
        ctx.request_repaint();
    }

    fn read_viewport_status(&mut self, frame: &eframe::Frame) {
        let Some(render_state) = frame.wgpu_render_state() else {
            return;
        };
        let renderer = render_state.renderer.read();
        if let Some(res) = renderer.callback_resources.get::<ViewportResources>()
            && res.last_error.is_some()
        {
            self.status.clone_from(&res.last_error);
        }
        drop(renderer);
        if let Some(latest) = self.gpu_errors.as_ref().and_then(GpuErrorLog::latest) {
            self.status = Some(if latest.count > 1 {
                format!("GPU error (×{}): {}", latest.count, latest.message)
            } else {
                format!("GPU error: {}", latest.message)
            });
        }
    }
}

impl eframe::App for ShadelabApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        // egui's clock: the real one in the window, a fixed step in tests.
        let (history_now, frame_dt) = ctx.input(|i| (i.time, i.unstable_dt));
        // Motion after a long idle pause must not jump.
        let dt = frame_dt.min(0.25);
        // The viewport's latest measured scene pass (a frame or two old).
        let gpu_ms = frame.wgpu_render_state().and_then(viewport::take_gpu_ms);
        if self.frames > 0 {
            self.history.push(FrameSample {
                time: history_now,
                cpu_ms: frame_dt * 1000.0,
                gpu_ms: gpu_ms.map(|ms| ms as f32),
            });
        }
        self.frames += 1;
        self.read_viewport_status(frame);
        if let Some(line) = self.shaders.tick(&ctx, frame) {
            self.status = Some(line);
        }
        let (open_key, save_key) = ctx.input_mut(|i| {
            (
                i.consume_key(egui::Modifiers::COMMAND, egui::Key::O),
                i.consume_key(egui::Modifiers::COMMAND, egui::Key::S),
            )
        });
        if open_key {
            self.open_dialog();
        }
        if save_key {
            self.save(false);
        }

        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui));
        egui::Panel::bottom("status_bar").show(ui, |ui| {
            ui.horizontal(|ui| {
                let s = &self.state.scene;
                ui.label(format!(
                    "{} · {} · camera {}",
                    s.settings.model.label(),
                    s.objects
                        .first()
                        .map_or("no object".into(), |o| o.mesh.describe()),
                    match self.state.camera_mode {
                        CameraMode::Fly => "fly",
                        CameraMode::Orbit => "orbit",
                    }
                ));
                if let Some(status) = &self.status {
                    ui.separator();
                    ui.colored_label(ui.visuals().error_fg_color, status);
                }
            });
        });
        if self.state.show_plot {
            egui::Panel::bottom("frame_plot")
                .resizable(true)
                .default_size(170.0)
                .show(ui, |ui| {
                    plot::ui(ui, &self.history, &self.gpu_note, history_now)
                });
        }
        if self.inspect_mode {
            if let (Some(report), Some(seen)) = (&mut self.pixel_report, &self.inspected_scene) {
                report.stale = *seen != self.state.scene;
            }
            egui::Panel::right("inspector")
                .resizable(true)
                .default_size(380.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        ui.heading("Pixel inspector");
                        panels::inspector::ui(ui, self.pixel_report.as_ref());
                    });
                });
        }
        if self.show_source {
            let model = self.state.scene.settings.model;
            egui::Panel::right("shader_source")
                .resizable(true)
                .default_size(440.0)
                .show(ui, |ui| panels::source::ui(ui, &mut self.shaders, model));
        }
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(360.0)
            .show(ui, |ui| self.side_panel(ui));
        let moving = egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| self.viewport(ui, dt))
            .inner;
        help::window(&ctx, &mut self.show_help);
        let msaa = if self.state.msaa { Msaa::X4 } else { Msaa::Off };
        panels::measure::window(&ctx, &mut self.measure, self.viewport_pixels, msaa);
        let (scene, size) = (&self.state.scene, self.viewport_pixels);
        let render_state = frame.wgpu_render_state();
        self.measure.step(&ctx, render_state, scene, size, msaa);
        self.dialogs(&ctx, frame);
        if let Some(problem) = self.state.problem.take() {
            self.error_dialog = Some(problem);
        }
        self.refresh_difference(frame, history_now);
        if let Some([x, y]) = self.pending_inspect.take() {
            self.inspect_pixel(frame, x, y);
        }

        self.orbit_light(dt);
        let model = self.state.scene.settings.model;
        if model != self.last_model {
            self.history
                .mark(history_now, format!("→ {}", model.label()));
            self.last_model = model;
        }
        self.undoer
            .feed_state(ctx.input(|i| i.time), &Edits::of(&self.state.scene));
        self.screenshot(&ctx);
        if let Some(autosave) = &mut self.autosave
            && self.recovery.is_none()
            && let Some(problem) = autosave.tick(&self.state.scene, history_now)
        {
            self.status = Some(problem);
        }
        // Idle windows use no CPU: repaint continuously only while something moves or is measured.
        if self.state.show_plot || self.state.orbit_light || moving {
            ctx.request_repaint();
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, STORAGE_KEY, &self.state);
    }

    fn on_exit(&mut self) {
        if let Some(autosave) = &mut self.autosave {
            autosave.finish(&self.state.scene);
        }
    }
}
