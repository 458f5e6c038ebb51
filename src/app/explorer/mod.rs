//! The explorer: panels that edit the [`AppState`], a viewport that draws it.
//!
//! [`ShadelabApp`] holds the parts and runs one frame ([`eframe::App::ui`]). The windows and
//! the side panel's sections are units that never see it (`app::window`): it shows them from
//! two lists and carries out what they ask. Each of its own concerns is a child module, with
//! the fields it owns grouped in its own struct:
//! - `startup`: the first state (options, saved choices, the autosaved scene);
//!   `recovery`: the start-up dialog that offers an autosave and reports unreadable files.
//! - `menus`: the top bar, the File menu and their shortcuts.
//! - `file_actions`: opening and saving scenes, rendering and saving images;
//!   `file_requests`: asking for the file (the desktop's dialog, else the in-app one).
//! - `windows`: the set of windows, shown while open, and the requests of windows and sections.
//! - `dialogs`: the error dialog, shown while the message log holds an unseen error;
//!   `close_guard`: closing asks first when the autosave could not keep the edits.
//! - `view`: the 3D view: input, picking, pixel inspection, the paint callback;
//!   `first_steps`: the first-run hint over it, shown until dismissed;
//!   `overlays`: the gizmo, the split divider and the inspector's arrows;
//!   `shadow_views`: the selected light's shadow-map frustum.
//! - `layout`: the side panel (walking the sections' list) and the status bar.
//! - `gpu_reads`: read-backs on their way from the GPU, polled each frame;
//!   `gpu_reports`: GPU problems, into the message log once each; `memory_guard`: no scene
//!   over the GPU memory budget stays (an edit is undone, a file refused).
//! - `timeline`: frame times and model switches for the plot; `screenshot`:
//!   `--screenshot-after`.

mod close_guard;
mod dialogs;
mod file_actions;
mod file_requests;
mod first_steps;
mod gpu_reads;
mod gpu_reports;
mod layout;
mod memory_guard;
mod menus;
mod overlays;
mod recovery;
mod screenshot;
mod shadow_views;
mod split_overlays;
mod startup;
mod timeline;
mod view;
mod windows;

pub use screenshot::failed as screenshot_failed;

use egui::util::undoer::Undoer;
use glam::{Quat, Vec3};

use super::frame_history::FrameHistory;
use super::frame_report::FrameReport;
use super::live_shaders::LiveShaders;
use super::messages::Messages;
use super::panels::TabbedSection;
use super::panels::measure::{Measure, TimingRequest};
use super::pixel_report::PixelReport;
use super::plot;
use super::radiosity::RadiosityJob;
use super::state::{AppState, Edits, STORAGE_KEY};
use super::viewport::WindowGpu;
use super::window::Place;
use crate::scene::MaterialLibrary;
use crate::shading::ShadingModel;

pub struct ShadelabApp {
    pub state: AppState,
    /// One of each window; which are open is `state.windows`.
    windows: windows::Windows,
    /// The side panel's sections, each with its tab, top to bottom.
    sections: Vec<TabbedSection>,
    library: MaterialLibrary,
    undoer: Undoer<Edits>,
    /// Everything the app tells the user: the status bar's line, and errors' dialog.
    messages: Messages,
    /// The window's GPU; `None` without a wgpu renderer, and the app runs without its view.
    gpu: Option<WindowGpu>,
    gpu_reports: gpu_reports::GpuReports,
    /// Read-backs on their way from the GPU (the inspector's value, Save image, the difference).
    reads: gpu_reads::GpuReads,
    session: startup::Session,
    timeline: timeline::Timeline,
    view: view::View,
    /// The scene's file and whether it has unsaved changes, for the window's title.
    document: file_actions::Document,
    /// Open and save: the desktop's file dialog or the in-app one.
    files: file_requests::FileRequests,
    screenshot: Option<screenshot::ScreenshotPlan>,
    /// Live shader editing and the source pane's texts.
    shaders: LiveShaders,
    /// `SHADELAB_FRAME_REPORT`: time the window's frames, print them, close.
    frame_report: Option<FrameReport>,
    /// The radiosity solution, solved on its own thread.
    radiosity: RadiosityJob,
    /// The last scene that fit the GPU memory budget, to go back to.
    memory: memory_guard::MemoryGuard,
    /// Asks before a close would lose edits the autosave could not keep.
    close: close_guard::CloseGuard,
}

impl ShadelabApp {
    /// Where the 3D view was last laid out, in points.
    pub fn viewport_rect(&self) -> egui::Rect {
        self.view.rect
    }

    /// The viewport's size in pixels at the last frame.
    pub fn viewport_pixels(&self) -> [u32; 2] {
        self.view.pixels
    }

    /// The difference view's latest mean and max, 0..255.
    pub fn difference(&self) -> Option<(f32, u8)> {
        self.view.difference
    }

    /// The inspector's report of the last clicked pixel.
    pub fn pixel_report(&self) -> Option<&PixelReport> {
        self.windows.inspector.report.as_ref()
    }

    /// The Measure window: "Time models", its running timing and its results.
    pub fn measure(&self) -> &Measure {
        &self.windows.measure
    }

    pub fn measure_mut(&mut self) -> &mut Measure {
        &mut self.windows.measure
    }

    /// The device the window renders with (tests provoke GPU errors on it).
    pub fn device(&self) -> Option<&wgpu::Device> {
        self.gpu.as_ref().map(WindowGpu::device)
    }

    /// The status bar's line: the latest message, if any.
    pub fn status(&self) -> Option<&str> {
        self.messages.latest().map(|m| m.text.as_str())
    }

    /// Everything the app has told the user lately, oldest first.
    pub fn messages(&self) -> &Messages {
        &self.messages
    }

    /// The radiosity solution's job: its status and latest frame.
    pub fn radiosity(&self) -> &RadiosityJob {
        &self.radiosity
    }

    /// Frames the window has run since start-up.
    pub fn frames_run(&self) -> u64 {
        self.timeline.frames
    }

    /// What went wrong in the viewport's last frame, if anything (a frame over the GPU memory
    /// budget, say).
    pub fn render_error(&self) -> Option<String> {
        self.gpu.as_ref().and_then(WindowGpu::render_error)
    }

    pub fn history(&self) -> &FrameHistory {
        &self.timeline.history
    }

    /// Times the window's frames and closes it once the report is printed (see
    /// [`FrameReport`]).
    pub fn report_frames(&mut self, report: Option<FrameReport>) {
        self.frame_report = report;
    }

    pub fn set_model(&mut self, model: ShadingModel) {
        self.state.scene.settings.model = model;
    }

    /// Where windows may go: the window's content below the top bar, so none covers the menus.
    fn below_top_bar(&self, ctx: &egui::Context) -> egui::Rect {
        let mut area = ctx.content_rect();
        if self.view.rect.is_positive() {
            area.min.y = self.view.rect.top();
        }
        area
    }

    /// Reloads edited shader files; what happened goes to the status bar.
    fn tick_shaders(&mut self, ctx: &egui::Context) {
        if let Some(line) = self.shaders.tick(ctx, self.gpu.as_ref()) {
            // The line is a module's error while any fails (the last good one keeps drawing),
            // else what was reloaded.
            if self.shaders.errors().next().is_some() {
                self.messages.warn(line);
            } else {
                self.messages.info(line);
            }
        }
    }

    /// Runs the Measure window's timing on, open or not.
    fn step_timing(&mut self, ctx: &egui::Context) {
        let name = self
            .current_file_name()
            .unwrap_or_else(|| "current scene".to_owned());
        let request = TimingRequest {
            scene: &self.state.scene,
            name: &name,
            size: self.view.pixels,
            msaa: self.state.msaa(),
        };
        self.windows
            .measure
            .step(ctx, self.gpu.as_ref(), &request, &mut self.messages);
    }

    /// Turns the selected light about the vertical axis through the selected object.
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
}

impl eframe::App for ShadelabApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if let Some(report) = &mut self.frame_report {
            report.frame(&ctx);
        }
        // egui's clock: the real one in the window, a fixed step in tests.
        let (now, frame_dt) = ctx.input(|i| (i.time, i.unstable_dt));
        // Motion after a long idle pause must not jump.
        let dt = frame_dt.min(0.25);
        // The viewport's latest measured spans (a frame or two old).
        let gpu_times = self.gpu.as_ref().and_then(WindowGpu::take_span_times);
        self.timeline.frame(now, frame_dt, gpu_times);
        if let Some(gpu) = &self.gpu {
            self.gpu_reports.poll(gpu, &mut self.messages);
        }
        self.tick_shaders(&ctx);
        self.shortcuts(&ctx);
        self.take_picked_file(&ctx);
        // Before the panels and the view, so both show the latest solution.
        self.radiosity.update(&self.state.scene, now);

        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui));
        egui::Panel::bottom("status_bar").show(ui, |ui| self.status_bar(ui));
        if self.state.show_plot {
            let note = self
                .gpu
                .as_ref()
                .map_or("no wgpu renderer", |g| g.timing_note());
            let history = &self.timeline.history;
            egui::Panel::bottom("frame_plot")
                .resizable(true)
                .default_size(170.0)
                .show(ui, |ui| plot::ui(ui, history, note, now));
        }
        // The panes, then the side panel, before the view takes the rest.
        self.show_windows(ui, Place::Pane);
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(360.0)
            .show(ui, |ui| self.side_panel(ui));
        // The panels' edits, checked before the view draws them (and again below, after the
        // view's and the floating windows' own).
        self.guard_memory();
        let moving = egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| self.view_ui(ui, dt))
            .inner;
        self.first_steps_hint(&ctx);
        self.show_windows(ui, Place::Floating);
        self.step_timing(&ctx);
        // The notices last, over the windows: they are shown while there is something to say.
        self.last_session_dialog(&ctx);
        self.error_dialog(&ctx);
        self.guard_close(&ctx);
        self.update_title(&ctx);
        self.poll_gpu_reads(&ctx);
        self.refresh_difference(now);
        if let Some([x, y]) = self.view.pending_inspect.take() {
            self.inspect_pixel(x, y);
        }

        self.orbit_light(dt);
        // After every edit of this frame, before undo history and the autosave see the scene.
        self.guard_memory();
        self.timeline
            .note_model(now, self.state.scene.settings.model);
        self.undoer
            .feed_state(ctx.input(|i| i.time), &Edits::of(&self.state.scene));
        if let Some(plan) = &mut self.screenshot {
            plan.tick(&ctx, self.timeline.frames);
        }
        if let Some(problem) = self.session.autosave(&self.state.scene, now) {
            self.messages.warn(problem);
        }
        // Idle windows use no CPU: repaint continuously only while something moves or is measured.
        let preparing = self.gpu.as_ref().and_then(|g| g.environment_progress());
        if self.state.show_plot || self.state.orbit_light || moving || preparing.is_some() {
            ctx.request_repaint();
        } else if let Some(wait) = self.session.autosave_due_in(now) {
            // One frame when the autosave is due, not a stream of them.
            ctx.request_repaint_after_secs(wait as f32);
        }
        // A solving worker wakes the window itself when it publishes; this is only the wait
        // for an edit to settle before the solution restarts.
        if let Some(wait) = self.radiosity.wake_in(now) {
            ctx.request_repaint_after_secs(wait as f32);
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, STORAGE_KEY, &self.state);
    }

    fn on_exit(&mut self) {
        self.session.finish(&self.state.scene);
        if let Some(gpu) = &self.gpu {
            gpu.release();
        }
    }
}
