//! The "Measure" window. "Time models" renders the current scene offscreen with every shading
//! model and the unlit baseline, K measured frames each, at the viewport's pixel size and
//! uncapped by the display, the modes taking turns in blocks of a few frames, then shows what
//! each cost: a table with each model's cost over the floor and its 95 % interval, a ranking
//! that orders two models only where their intervals separate
//! ([`crate::measure::ranking`]), a bar chart of the median GPU time, and CSV and JSON
//! exports in the same format as `shadelab bench`'s (the shared core in [`crate::measure`]
//! makes both).
//!
//! The run ([`timing::ModelTiming`]) goes a few frames per UI frame (as many as fit in
//! [`STEP_BUDGET`]), so the window stays responsive and shows its progress. It draws with the
//! viewport's own renderer, through [`WindowGpu`].

mod results;
mod timing;

use std::time::Duration;

use crate::app::file_dialog::FilePurpose;
use crate::app::messages::Messages;
use crate::app::open_windows::WindowId;
use crate::app::viewport::WindowGpu;
use crate::app::window::{AppContext, AppRequest, AppWindow};
use crate::measure::ranking::Estimate;
use crate::measure::{TimingReport, msaa_name};
use crate::render::{DrawMode, Msaa};
use crate::scene::Scene;

pub use timing::{MAX_FRAMES, ModelTiming, WARMUP_FRAMES};

/// Measured frames per mode unless the user picks another number.
pub const DEFAULT_FRAMES: u32 = 30;
/// CPU time one UI frame gives the timing before the UI is drawn again.
pub const STEP_BUDGET: Duration = Duration::from_millis(20);

/// The "Measure" window's state: its settings, a running timing, the last result. None of it
/// persists: a timing belongs to the session that ran it. The timing runs on while the window
/// is closed ([`Measure::step`]).
pub struct Measure {
    /// Measured frames per mode (K).
    pub frames: u32,
    running: Option<ModelTiming>,
    result: Option<TimingReport>,
    /// The last result's lit models' costs over the floor, from its blocks.
    estimates: Vec<(DrawMode, Option<Estimate>)>,
    start_requested: bool,
    /// "Export CSV…" (false) or "Export JSON…" (true) was clicked: the app is asked where.
    export_requested: Option<bool>,
}

impl Default for Measure {
    fn default() -> Self {
        Self {
            frames: DEFAULT_FRAMES,
            running: None,
            result: None,
            estimates: Vec::new(),
            start_requested: false,
            export_requested: None,
        }
    }
}

/// What the next timing measures.
pub struct TimingRequest<'a> {
    pub scene: &'a Scene,
    /// The scene's name in the report (its file's, or "current scene").
    pub name: &'a str,
    /// The viewport's size in pixels.
    pub size: [u32; 2],
    pub msaa: Msaa,
}

impl Measure {
    pub fn is_running(&self) -> bool {
        self.running.is_some()
    }

    /// The last finished timing.
    pub fn result(&self) -> Option<&TimingReport> {
        self.result.as_ref()
    }

    /// The last result's lit models' costs over the floor (`None`: too few blocks).
    pub fn estimates(&self) -> &[(DrawMode, Option<Estimate>)] {
        &self.estimates
    }

    /// How far the running timing is, 0 to 1.
    pub fn progress(&self) -> Option<f32> {
        self.running.as_ref().map(ModelTiming::progress)
    }

    /// Starts a timing at the next [`Measure::step`], as "Time models" does.
    pub fn request_timing(&mut self) {
        self.start_requested = true;
    }

    /// Runs the timing on for a few milliseconds: call once per UI frame. Starts one when
    /// asked to; asks for another frame while one runs. Problems go to `messages`.
    pub fn step(
        &mut self,
        ctx: &egui::Context,
        gpu: Option<&WindowGpu>,
        request: &TimingRequest<'_>,
        messages: &mut Messages,
    ) {
        let Some(gpu) = gpu else {
            if std::mem::take(&mut self.start_requested) {
                messages.error("No wgpu renderer: nothing can be measured.");
            }
            return;
        };
        if std::mem::take(&mut self.start_requested) && self.running.is_none() {
            let started = ModelTiming::start(
                gpu,
                request.scene,
                request.name,
                request.size,
                request.msaa,
                self.frames,
            );
            match started {
                Ok(run) => self.running = Some(run),
                Err(message) => messages.error(format!("The timing could not start: {message}")),
            }
        }
        let Some(run) = &mut self.running else {
            return;
        };
        match run.advance(gpu, STEP_BUDGET) {
            Ok(false) => {}
            Ok(true) => {
                // Dropping the run drops its target.
                if let Some(run) = self.running.take() {
                    let finished = run.finish(gpu);
                    // The browser test waits for this line.
                    if let Some(f) = &finished {
                        let timed = f.report.rows.iter();
                        let timed = timed.filter(|r| r.scene_ms_median().is_some()).count();
                        log::info!(
                            "shadelab: timing finished: {} modes, {timed} with GPU times; GPU \
                             time {}",
                            f.report.rows.len(),
                            f.report.gpu_time.note
                        );
                    }
                    self.estimates = finished
                        .as_ref()
                        .map_or_else(Vec::new, |f| f.estimates.clone());
                    self.result = finished.map(|f| f.report);
                }
            }
            Err(message) => {
                self.running = None;
                messages.error(format!("The timing stopped: {message}"));
            }
        }
        ctx.request_repaint();
    }

    fn cancel(&mut self, messages: &mut Messages) {
        self.running = None;
        self.start_requested = false;
        messages.info("Timing cancelled.");
    }

    /// Writes the last result to `path`, as JSON or as `shadelab bench --csv`'s CSV.
    pub fn export_to(&self, path: &std::path::Path, json: bool, messages: &mut Messages) {
        let Some(report) = &self.result else {
            return;
        };
        let text = if json {
            report.to_json()
        } else {
            report.to_csv()
        };
        let mime = if json { "application/json" } else { "text/csv" };
        match crate::platform::user_file::save(path, text.as_bytes(), mime) {
            Ok(()) => messages.info(format!(
                "saved {}",
                crate::platform::user_file::describe(path)
            )),
            Err(e) => messages.error(format!(
                "Could not save the measurements to {}: {e:#}",
                path.display()
            )),
        }
    }
}

/// The window renders the next timing at the viewport's size; an export asks the app where.
impl AppWindow for Measure {
    fn id(&self) -> WindowId {
        WindowId::Measure
    }

    fn show(
        &mut self,
        ui: &mut egui::Ui,
        open: &mut bool,
        cx: &mut AppContext<'_>,
    ) -> Option<AppRequest> {
        let ctx = ui.ctx();
        let (viewport, msaa) = (cx.view.pixels, cx.state.msaa());
        egui::Window::new(self.id().name())
            .open(open)
            .default_width(620.0)
            .default_pos(ctx.content_rect().right_top() + egui::vec2(-660.0, 60.0))
            .show(ctx, |ui| contents(ui, self, viewport, msaa, cx.messages));
        let json = self.export_requested.take()?;
        Some(AppRequest::AskFile(FilePurpose::SaveMeasurements { json }))
    }
}

fn contents(
    ui: &mut egui::Ui,
    measure: &mut Measure,
    viewport: [u32; 2],
    msaa: Msaa,
    messages: &mut Messages,
) {
    ui.label(format!(
        "Renders the current scene offscreen at the viewport's size ({}×{} px, MSAA {}) with \
         each shading model and the unlit baseline, uncapped by the display.",
        viewport[0],
        viewport[1],
        msaa_name(msaa)
    ));
    ui.horizontal(|ui| {
        let running = measure.is_running();
        ui.add_enabled_ui(!running, |ui| {
            let label = ui.label("frames per model");
            ui.add(
                egui::DragValue::new(&mut measure.frames)
                    .range(1..=MAX_FRAMES)
                    .speed(1),
            )
            .labelled_by(label.id)
            .on_hover_text(format!(
                "K: measured frames per model (after {WARMUP_FRAMES} warm-up frames). The \
                 models take turns in blocks of 3 or more frames; 15 frames (5 blocks) or more \
                 give each model an interval and a rank. More frames take longer."
            ));
            if ui
                .button("Time models")
                .on_hover_text(
                    "Render the scene K frames with each model and the unlit baseline, and \
                     compare their GPU time, CPU time and shader invocations.",
                )
                .clicked()
            {
                measure.request_timing();
            }
        });
        if running
            && ui
                .button("Cancel")
                .on_hover_text("Stop the timing; the last result stays.")
                .clicked()
        {
            measure.cancel(messages);
        }
    });
    if let Some(run) = &measure.running {
        let progress = run.progress();
        let (block, blocks) = run.current_block();
        let text = match run.current() {
            (Some(mode), index, count) => format!(
                "{:.0} % · block {} of {blocks} · {} ({} of {count})",
                progress * 100.0,
                block + 1,
                mode.label(),
                index + 1,
            ),
            (None, ..) => "finishing".into(),
        };
        ui.add(egui::ProgressBar::new(progress).text(text))
            .on_hover_text(
                "The models take turns, a few frames each, block after block, so that the \
             machine's drift hits every one alike; the window stays usable.",
            );
    }
    let Some(report) = &measure.result else {
        return;
    };
    ui.separator();
    results::ui(ui, report, &measure.estimates);
    ui.horizontal(|ui| {
        if ui
            .button("Export CSV…")
            .on_hover_text("Save this table as CSV, in the columns of `shadelab bench --csv`.")
            .clicked()
        {
            measure.export_requested = Some(false);
        }
        if ui
            .button("Export JSON…")
            .on_hover_text("Save this timing as JSON, as `shadelab bench --json` writes it.")
            .clicked()
        {
            measure.export_requested = Some(true);
        }
    });
}
