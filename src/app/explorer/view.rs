//! The 3D view: the keys and drags that move the camera and switch models, a click that picks
//! an object or inspects a pixel, and the paint callback that draws the scene. What it draws
//! on top is in `overlays.rs`.

use glam::Vec3;

use super::ShadelabApp;
use crate::app::camera_control::{self, CameraMode};
use crate::app::input;
use crate::app::open_windows::WindowId;
use crate::app::pixel_report::PixelReport;
use crate::app::split_view::ViewMode;
use crate::app::state::{Edits, Focus};
use crate::app::traced_reference::{self, TraceKey, TraceStatus, TracedReference};
use crate::app::viewport::{self, ViewportCallback, WindowGpu};
use crate::shading::ShadingModel;

/// What the view remembers between frames. None of it persists.
pub(super) struct View {
    /// The view's size in pixels at the last frame (for "Save image" and the Measure window).
    pub pixels: [u32; 2],
    /// Where the view was last laid out, in points.
    pub rect: egui::Rect,
    /// The largest texture side the device allows; 0 without a GPU.
    max_texture_side: u32,
    /// A clicked pixel (in target pixels) waiting to be inspected after this frame's UI.
    pub pending_inspect: Option<[u32; 2]>,
    /// The selected object's mesh and its bounds in object space (min, max), for its outline;
    /// computed again only when the mesh changes.
    pub selection_bounds: Option<(crate::scene::MeshKind, glam::Vec3, glam::Vec3)>,
    /// The view was the last thing clicked: its camera keys act even with the pointer elsewhere.
    pub last_clicked: bool,
    /// The difference view's mean and max (0..255), and when they were last read (egui time).
    pub difference: Option<(f32, u8)>,
    difference_read_at: f64,
    /// The split view's traced side: the CPU reference's image of this view.
    pub traced: TracedReference,
    /// The selected object's extent across the view (fractions of its width), in split mode.
    pub selection_span: Option<(f32, f32)>,
}

impl View {
    pub fn new(gpu: Option<&WindowGpu>) -> Self {
        Self {
            pixels: [1280, 720],
            rect: egui::Rect::NOTHING,
            max_texture_side: gpu.map_or(0, WindowGpu::max_texture_side),
            pending_inspect: None,
            last_clicked: false,
            selection_bounds: None,
            difference: None,
            difference_read_at: f64::MIN,
            traced: TracedReference::new(traced_reference::trace_view),
            selection_span: None,
        }
    }

    /// The largest texture side the device allows; 0 without a GPU.
    pub fn max_texture_side(&self) -> u32 {
        self.max_texture_side
    }
}

impl ShadelabApp {
    /// Whether the inspector is open, and so a click inspects a pixel instead of selecting.
    fn inspecting(&self) -> bool {
        self.state.windows.is_open(WindowId::Inspector)
    }

    /// The view fills `ui`; returns whether the camera keys are held (keep repainting).
    pub(super) fn view_ui(&mut self, ui: &mut egui::Ui, dt: f32) -> bool {
        let (rect, response) =
            ui.allocate_exact_size(ui.available_size(), egui::Sense::click_and_drag());
        self.note_press(ui, rect);
        let frame_input = input::read(
            ui.ctx(),
            &response,
            self.view.last_clicked,
            self.state.camera_mode,
        );
        self.apply_input(&frame_input, dt);

        if self.gpu.is_none() {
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
        self.view.rect = rect;
        if response.clicked()
            && let Some(pointer) = response.interact_pointer_pos()
        {
            if self.inspecting() {
                let ppp = ui.ctx().pixels_per_point();
                let local = (pointer - rect.min) * ppp;
                self.view.pending_inspect =
                    Some([local.x.max(0.0) as u32, local.y.max(0.0) as u32]);
            } else {
                self.pick(rect, pointer, aspect);
            }
        }
        let pixels_per_point = ui.ctx().pixels_per_point();
        if let Some(size) = viewport::pixel_size(rect, pixels_per_point, self.view.max_texture_side)
        {
            self.view.pixels = size;
            let traced = if self.state.split_view.shows_traced() {
                let now = ui.input(|i| i.time);
                let key = TraceKey {
                    scene: self.state.scene.clone(),
                    size,
                };
                let image = self.view.traced.request(key, now);
                if self.view.traced.status() != TraceStatus::Done {
                    // Look again soon: the trace settles, then runs (off the UI thread, or a
                    // slice per frame where there are no threads) and finishes.
                    ui.ctx()
                        .request_repaint_after(self.view.traced.look_again_in());
                }
                image
            } else {
                self.view.traced.stop();
                None
            };
            let traced_note = self.state.split_view.shows_traced()
                && self.view.traced.status() != TraceStatus::Done;
            let stale = traced.is_some();
            ViewportCallback {
                scene: self.state.scene.clone(),
                model: self.state.scene.settings.model,
                size,
                msaa: self.state.msaa(),
                split: self.state.split_view.composite(),
                traced,
                radiosity: self.radiosity.frame().cloned(),
            }
            .add_to(ui.painter(), rect);
            if traced_note {
                self.traced_placeholder(ui, rect, stale);
            }
        }
        self.view.selection_span = None;
        if self.state.split_view.mode == ViewMode::Split {
            self.split_divider(ui, rect);
            self.view.selection_span = self.selection_span(rect, aspect);
        }
        // After the scene, so the frustum, handles and arrows are drawn on top of it.
        self.shadow_frustum(ui, rect, aspect);
        if self.inspecting() {
            self.inspector_arrows(ui, rect, aspect);
        } else {
            self.selection_outline(ui, rect, aspect);
            self.gizmo(ui, rect, aspect);
        }
        frame_input.moving
    }

    /// A press on the view (its gizmo and arrows included) gives it the keys; a press anywhere
    /// else (a panel, a window over the view) takes them away. The view never takes egui's
    /// keyboard focus, which would read as "typing" and turn its own keys off.
    fn note_press(&mut self, ui: &egui::Ui, rect: egui::Rect) {
        let pressed_at = ui.input(|i| {
            i.pointer
                .any_pressed()
                .then(|| i.pointer.interact_pos())
                .flatten()
        });
        if let Some(at) = pressed_at {
            self.view.last_clicked =
                rect.contains(at) && ui.ctx().layer_id_at(at) == Some(ui.layer_id());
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
            self.state.windows.toggle(WindowId::Help);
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

    /// Inspects pixel (x, y) of the viewport's image: the CPU reference there, and the value
    /// the GPU drew (read back from the viewport's target).
    pub fn inspect_pixel(&mut self, x: u32, y: u32) {
        let [w, h] = self.view.pixels;
        let scene = &self.state.scene;
        let model = scene.settings.model;
        let Some(inspection) =
            crate::shading::inspect::inspect(scene, model, w, h, x, y, self.state.selected_light)
        else {
            self.windows.inspector.report = None;
            self.messages.info(format!(
                "pixel {x}, {y} shows the background: nothing to inspect"
            ));
            return;
        };
        let inspector = &mut self.windows.inspector;
        let environment = crate::app::pixel_report::environment_numbers(
            scene,
            &inspection,
            &mut inspector.environment_cache,
        );
        inspector.report = Some(PixelReport {
            inspection,
            scene: scene.clone(),
            environment,
            gpu: None,
            gpu_waiting: false,
            stale: false,
        });
        // The GPU's value comes back when the GPU answers (`gpu_reads`).
        self.read_inspected_texel(x, y);
    }

    /// The difference view's numbers, read back twice a second while it is shown.
    pub(super) fn refresh_difference(&mut self, now: f64) {
        let view = &mut self.view;
        if self.state.split_view.mode != ViewMode::Difference {
            view.difference = None;
            return;
        }
        if now - view.difference_read_at < 0.5 {
            return;
        }
        if self.reads.difference_pending() {
            return;
        }
        view.difference_read_at = now;
        self.read_difference();
    }
}
