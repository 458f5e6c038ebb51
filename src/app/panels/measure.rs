//! The "Measure" window. "Compare models" renders the current scene offscreen with every
//! shading model and the unlit baseline, K measured frames each, at the viewport's pixel size
//! and uncapped by the display, then shows what each cost: a table, a bar chart of the median
//! GPU time, and a CSV export.
//!
//! The comparison runs a few frames per UI frame (as many as fit in [`STEP_BUDGET`]), so the
//! window stays responsive and shows its progress. It draws with the viewport's own renderer
//! (from egui_wgpu's callback resources) into a target of its own, made when the comparison
//! starts and dropped when it ends. Every frame waits for the GPU before the next, so each
//! result is read back at once; results of the viewport's own passes that arrive meanwhile are
//! handed back to the viewport.

use std::time::{Duration, Instant};

use egui_plot::{AxisHints, Bar, BarChart, GridMark, Plot, uniform_grid_spacer};

use crate::app::documents;
use crate::app::viewport::ViewportResources;
use crate::cli::{median, percentile};
use crate::render::{
    DrawMode, MEASUREMENT_RING, MeasurementId, Msaa, PassMeasurement, PipelineCounts, RenderTarget,
};
use crate::scene::Scene;
use crate::shading::ShadingModel;

/// Measured frames per mode unless the user picks another number.
pub const DEFAULT_FRAMES: u32 = 30;
/// The most measured frames per mode the window offers.
pub const MAX_FRAMES: u32 = 500;
/// Unmeasured frames before each mode's measured ones, so caches and clocks settle.
pub const WARMUP_FRAMES: u32 = 2;
/// CPU time one UI frame gives the comparison before the UI is drawn again.
pub const STEP_BUDGET: Duration = Duration::from_millis(20);

/// What a comparison renders, in order: the unlit baseline first, then every shading model.
pub fn comparison_modes() -> Vec<DrawMode> {
    std::iter::once(DrawMode::UnlitBaseline)
        .chain(ShadingModel::ALL.map(DrawMode::Lit))
        .collect()
}

/// The "Measure" window's state: its settings, a running comparison, the last result.
pub struct Measure {
    /// Whether the window is shown.
    pub open: bool,
    /// Measured frames per mode (K).
    pub frames: u32,
    running: Option<Comparison>,
    result: Option<ComparisonResult>,
    start_requested: bool,
    /// The last export or error, for the window's status line.
    message: Option<String>,
}

impl Default for Measure {
    fn default() -> Self {
        Self {
            open: false,
            frames: DEFAULT_FRAMES,
            running: None,
            result: None,
            start_requested: false,
            message: None,
        }
    }
}

/// One comparison in progress.
struct Comparison {
    scene: Scene,
    modes: Vec<DrawMode>,
    /// The mode being rendered.
    mode_index: usize,
    /// Frames of that mode rendered so far, warm-up included.
    frame: u32,
    /// Measured frames per mode.
    frames: u32,
    samples: Vec<ModeSamples>,
    /// Our passes whose results have not been read back yet (at most the ring's size), with
    /// the mode they measure (`None`: a warm-up frame).
    pending: Vec<(MeasurementId, Option<usize>)>,
    target: RenderTarget,
    adapter: String,
    timestamps: bool,
    statistics: bool,
}

#[derive(Default)]
struct ModeSamples {
    gpu_ms: Vec<f64>,
    cpu_ms: Vec<f64>,
    counts: Vec<PipelineCounts>,
}

/// What one comparison measured.
#[derive(Clone, Debug, PartialEq)]
pub struct ComparisonResult {
    /// Target size in pixels (the viewport's when the comparison started).
    pub size: [u32; 2],
    pub msaa: Msaa,
    /// Measured frames per mode asked for.
    pub frames: u32,
    pub adapter: String,
    /// Whether the device has timestamp queries (else every GPU time is `None`).
    pub timestamps: bool,
    /// Whether the device has pipeline-statistics queries (else every count is `None`).
    pub statistics: bool,
    /// One per mode of [`comparison_modes`], the unlit baseline first.
    pub rows: Vec<ModelRow>,
}

/// One mode's line of the table. `None` where the device cannot measure it, never zero.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelRow {
    pub mode: DrawMode,
    /// GPU times read back (at most the frames asked for).
    pub samples: usize,
    pub gpu_ms_median: Option<f64>,
    pub gpu_ms_p95: Option<f64>,
    /// Median GPU time over the unlit baseline's.
    pub ratio_to_unlit: Option<f64>,
    /// Median CPU time of the renderer's prepare + encode.
    pub cpu_ms_median: Option<f64>,
    /// Median vertex shader invocations per frame.
    pub vertex_invocations: Option<u64>,
    /// Median fragment shader invocations per frame.
    pub fragment_invocations: Option<u64>,
}

impl Measure {
    pub fn is_running(&self) -> bool {
        self.running.is_some()
    }

    /// The last finished comparison.
    pub fn result(&self) -> Option<&ComparisonResult> {
        self.result.as_ref()
    }

    /// How far the running comparison is, 0 to 1.
    pub fn progress(&self) -> Option<f32> {
        self.running.as_ref().map(Comparison::progress)
    }

    /// Starts a comparison at the next [`Measure::step`], as "Compare models" does.
    pub fn request_comparison(&mut self) {
        self.start_requested = true;
    }

    /// Runs the comparison on for a few milliseconds: call once per UI frame. Starts one when
    /// asked to, with `scene` at `size`; asks for another frame while one runs.
    pub fn step(
        &mut self,
        ctx: &egui::Context,
        render_state: Option<&egui_wgpu::RenderState>,
        scene: &Scene,
        size: [u32; 2],
        msaa: Msaa,
    ) {
        let Some(render_state) = render_state else {
            if std::mem::take(&mut self.start_requested) {
                self.message = Some("No wgpu renderer: nothing can be measured.".into());
            }
            return;
        };
        if std::mem::take(&mut self.start_requested) && self.running.is_none() {
            match Comparison::start(render_state, scene, size, msaa, self.frames) {
                Ok(run) => {
                    self.running = Some(run);
                    self.message = None;
                }
                Err(message) => self.message = Some(message),
            }
        }
        let Some(run) = &mut self.running else {
            return;
        };
        let outcome = {
            let mut egui_renderer = render_state.renderer.write();
            match egui_renderer
                .callback_resources
                .get_mut::<ViewportResources>()
            {
                Some(res) => run.advance(res, &render_state.device, STEP_BUDGET),
                None => Err("the viewport's renderer is not set up".into()),
            }
        };
        match outcome {
            Ok(false) => {}
            Ok(true) => {
                // Dropping the run drops its target.
                if let Some(run) = self.running.take() {
                    self.result = Some(run.finish());
                }
            }
            Err(message) => {
                self.running = None;
                self.message = Some(format!("The comparison stopped: {message}"));
            }
        }
        ctx.request_repaint();
    }

    fn cancel(&mut self) {
        self.running = None;
        self.start_requested = false;
        self.message = Some("Comparison cancelled.".into());
    }

    fn export_csv(&mut self) {
        let Some(result) = &self.result else {
            return;
        };
        let Some(path) = documents::ask_save("Save measurements", "csv", "shadelab-models.csv")
        else {
            return;
        };
        self.message = Some(
            match crate::files::write_atomically(&path, comparison_csv(result).as_bytes()) {
                Ok(()) => format!("Saved {}", path.display()),
                Err(e) => format!("Could not save: {e:#}"),
            },
        );
    }
}

impl Comparison {
    fn start(
        render_state: &egui_wgpu::RenderState,
        scene: &Scene,
        size: [u32; 2],
        msaa: Msaa,
        frames: u32,
    ) -> Result<Self, String> {
        let (adapter, timestamps, statistics) = {
            let egui_renderer = render_state.renderer.read();
            let res = egui_renderer
                .callback_resources
                .get::<ViewportResources>()
                .ok_or("the viewport's renderer is not set up")?;
            let support = res.renderer.measurement_support();
            (
                support.adapter.clone(),
                support.timestamps,
                support.pipeline_statistics,
            )
        };
        let device = &render_state.device;
        let target = crate::render::gpu_errors::catch(device, "the comparison's target", || {
            RenderTarget::new(device, size[0], size[1], msaa).map_err(|e| e.to_string())
        })
        .and_then(|r| r)?;
        let modes = comparison_modes();
        let frames = frames.clamp(1, MAX_FRAMES);
        Ok(Self {
            scene: scene.clone(),
            samples: modes.iter().map(|_| ModeSamples::default()).collect(),
            modes,
            mode_index: 0,
            frame: 0,
            frames,
            pending: Vec::with_capacity(MEASUREMENT_RING),
            target,
            adapter,
            timestamps,
            statistics,
        })
    }

    fn frames_per_mode(&self) -> u32 {
        WARMUP_FRAMES + self.frames
    }

    fn progress(&self) -> f32 {
        let per_mode = self.frames_per_mode() as f32;
        let done = self.mode_index as f32 * per_mode + self.frame as f32;
        (done / (per_mode * self.modes.len() as f32)).clamp(0.0, 1.0)
    }

    fn done(&self) -> bool {
        self.mode_index >= self.modes.len()
    }

    /// Renders frames until `budget` is spent (at least one). `Ok(true)`: every mode is done.
    fn advance(
        &mut self,
        res: &mut ViewportResources,
        device: &wgpu::Device,
        budget: Duration,
    ) -> Result<bool, String> {
        let deadline = Instant::now() + budget;
        while !self.done() {
            self.frame_once(res, device)?;
            if Instant::now() >= deadline {
                break;
            }
        }
        Ok(self.done())
    }

    /// One frame of the current mode: prepare + encode (timed on the CPU), submit, wait.
    fn frame_once(
        &mut self,
        res: &mut ViewportResources,
        device: &wgpu::Device,
    ) -> Result<(), String> {
        let index = self.mode_index;
        let mode = self.modes[index];
        let measured = self.frame >= WARMUP_FRAMES;
        let start = Instant::now();
        res.renderer
            .prepare(&self.scene, self.target.aspect())
            .map_err(|e| e.to_string())?;
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("measure::compare_models"),
        });
        let id = res
            .renderer
            .encode_measured(&mut encoder, mode, &self.target);
        let cpu = start.elapsed();
        res.renderer.submit(encoder);
        if measured {
            self.samples[index].cpu_ms.push(cpu.as_secs_f64() * 1000.0);
        }
        if let Some(id) = id
            && self.pending.len() < MEASUREMENT_RING
        {
            self.pending.push((id, measured.then_some(index)));
        }
        let arrived: Vec<PassMeasurement> = res
            .renderer
            .wait_measurements()
            .map_err(|e| e.to_string())?
            .collect();
        for m in &arrived {
            match self.pending.iter().position(|(p, _)| *p == m.id) {
                Some(at) => {
                    if let (_, Some(mode_index)) = self.pending.swap_remove(at) {
                        self.samples[mode_index].take(m);
                    }
                }
                // One of the viewport's own passes: it is the viewport's latest result.
                None => res.record(m),
            }
        }
        self.frame += 1;
        if self.frame >= self.frames_per_mode() {
            self.mode_index += 1;
            self.frame = 0;
        }
        Ok(())
    }

    fn finish(self) -> ComparisonResult {
        let mut rows: Vec<ModelRow> = self
            .modes
            .iter()
            .zip(&self.samples)
            .map(|(&mode, s)| s.row(mode))
            .collect();
        let baseline = rows
            .iter()
            .find(|r| r.mode == DrawMode::UnlitBaseline)
            .and_then(|r| r.gpu_ms_median)
            .filter(|&ms| ms > 0.0);
        for row in &mut rows {
            row.ratio_to_unlit = baseline.and_then(|b| row.gpu_ms_median.map(|ms| ms / b));
        }
        ComparisonResult {
            size: [self.target.width, self.target.height],
            msaa: self.target.msaa,
            frames: self.frames,
            adapter: self.adapter,
            timestamps: self.timestamps,
            statistics: self.statistics,
            rows,
        }
    }
}

impl ModeSamples {
    fn take(&mut self, m: &PassMeasurement) {
        if let Some(ms) = m.gpu_time.ms() {
            self.gpu_ms.push(ms);
        }
        if let Some(c) = m.stats.counts() {
            self.counts.push(c);
        }
    }

    fn row(&self, mode: DrawMode) -> ModelRow {
        let count = |f: fn(&PipelineCounts) -> u64| {
            let mut v: Vec<u64> = self.counts.iter().map(f).collect();
            v.sort_unstable();
            v.get(v.len() / 2).copied()
        };
        ModelRow {
            mode,
            samples: self.gpu_ms.len().max(self.counts.len()),
            gpu_ms_median: median(&self.gpu_ms),
            gpu_ms_p95: percentile(&self.gpu_ms, 95.0),
            ratio_to_unlit: None,
            cpu_ms_median: median(&self.cpu_ms),
            vertex_invocations: count(|c| c.vertex_invocations),
            fragment_invocations: count(|c| c.fragment_invocations),
        }
    }
}

/// The table as CSV: a header, then one line per row. A value the device could not measure is
/// an empty field, never zero.
pub fn comparison_csv(result: &ComparisonResult) -> String {
    let mut out = String::from(
        "model,frames,gpu_ms_median,gpu_ms_p95,ratio_to_unlit,cpu_ms_median,\
         vertex_invocations,fragment_invocations,width,height,msaa,adapter\n",
    );
    let float = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.4}"));
    let int = |v: Option<u64>| v.map_or(String::new(), |v| v.to_string());
    for row in &result.rows {
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{}\n",
            row.mode.name(),
            row.samples,
            float(row.gpu_ms_median),
            float(row.gpu_ms_p95),
            float(row.ratio_to_unlit),
            float(row.cpu_ms_median),
            int(row.vertex_invocations),
            int(row.fragment_invocations),
            result.size[0],
            result.size[1],
            msaa_name(result.msaa),
            csv_field(&result.adapter),
        ));
    }
    out
}

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}

fn msaa_name(msaa: Msaa) -> &'static str {
    match msaa {
        Msaa::Off => "off",
        Msaa::X4 => "4x",
    }
}

/// The window, when open. `viewport` is the size the next comparison will render at.
pub fn window(ctx: &egui::Context, measure: &mut Measure, viewport: [u32; 2], msaa: Msaa) {
    let mut open = measure.open;
    egui::Window::new("Measure")
        .open(&mut open)
        .default_width(620.0)
        .default_pos(ctx.content_rect().right_top() + egui::vec2(-660.0, 60.0))
        .show(ctx, |ui| contents(ui, measure, viewport, msaa));
    measure.open = open;
}

fn contents(ui: &mut egui::Ui, measure: &mut Measure, viewport: [u32; 2], msaa: Msaa) {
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
                "K: measured frames per model (after {WARMUP_FRAMES} warm-up frames). More \
                 frames give steadier medians and take longer."
            ));
            if ui
                .button("Compare models")
                .on_hover_text(
                    "Render the scene K frames with each model and the unlit baseline, and \
                     compare their GPU time, CPU time and shader invocations.",
                )
                .clicked()
            {
                measure.request_comparison();
            }
        });
        if running
            && ui
                .button("Cancel")
                .on_hover_text("Stop the comparison; the last result stays.")
                .clicked()
        {
            measure.cancel();
        }
    });
    if let Some(run) = &measure.running {
        let mode = run.modes.get(run.mode_index).copied();
        let progress = run.progress();
        let text = match mode {
            Some(mode) => format!(
                "{:.0} % · {} ({} of {})",
                progress * 100.0,
                mode.label(),
                run.mode_index + 1,
                run.modes.len()
            ),
            None => "finishing".into(),
        };
        ui.add(egui::ProgressBar::new(progress).text(text))
            .on_hover_text("Each model renders its frames in turn; the window stays usable.");
    }
    if let Some(message) = &measure.message {
        ui.label(message);
    }
    let Some(result) = &measure.result else {
        return;
    };
    ui.separator();
    results(ui, result);
    if ui
        .button("Export CSV…")
        .on_hover_text("Save this table as a CSV file (one line per model).")
        .clicked()
    {
        measure.export_csv();
    }
}

fn results(ui: &mut egui::Ui, result: &ComparisonResult) {
    ui.label(format!(
        "{}×{} px · MSAA {} · {} frames per model · {}",
        result.size[0],
        result.size[1],
        msaa_name(result.msaa),
        result.frames,
        result.adapter
    ));
    if !result.timestamps {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            format!("GPU time: not supported by {}", result.adapter),
        );
    }
    if !result.statistics {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            format!("Shader invocations: not supported by {}", result.adapter),
        );
    }
    let dash = || "—".to_owned();
    let ms = |v: Option<f64>| v.map_or_else(dash, |v| format!("{v:.3}"));
    let count = |v: Option<u64>| v.map_or_else(dash, thousands);
    egui::Grid::new("measure_table")
        .striped(true)
        .num_columns(7)
        .show(ui, |ui| {
            let headers = [
                ("model", "The shading model, or the unlit baseline: the same geometry with depth and a constant colour."),
                ("GPU median ms", "Median time of the scene pass on the GPU (timestamp queries)."),
                ("GPU p95 ms", "95th percentile of the scene pass's GPU time."),
                ("× unlit", "Median GPU time over the unlit baseline's: the cost of lighting above the rasterisation floor."),
                ("CPU median ms", "Median CPU time of the renderer's prepare + encode for one frame."),
                ("vertex inv.", "Vertex shader invocations per frame (pipeline statistics)."),
                ("fragment inv.", "Fragment shader invocations per frame (pipeline statistics)."),
            ];
            for (header, tip) in headers {
                ui.strong(header).on_hover_text(tip);
            }
            ui.end_row();
            for row in &result.rows {
                ui.label(row.mode.label());
                ui.label(ms(row.gpu_ms_median));
                ui.label(ms(row.gpu_ms_p95));
                ui.label(row.ratio_to_unlit.map_or_else(dash, |r| format!("{r:.2}×")));
                ui.label(ms(row.cpu_ms_median));
                ui.label(count(row.vertex_invocations));
                ui.label(count(row.fragment_invocations));
                ui.end_row();
            }
        });
    if result.timestamps {
        bar_chart(ui, result);
    }
}

/// Median GPU ms per mode as horizontal bars, labelled with the mode's name, top to bottom in
/// the table's order; the baseline's bar is grey.
fn bar_chart(ui: &mut egui::Ui, result: &ComparisonResult) {
    let labels: Vec<&'static str> = result.rows.iter().map(|r| r.mode.label()).collect();
    let count = labels.len();
    // Row i is drawn at y = count - 1 - i, so the first row is on top.
    let y_of = move |i: usize| (count - 1 - i) as f64;
    let lit = ui.visuals().selection.bg_fill;
    let bars: Vec<Bar> = result
        .rows
        .iter()
        .enumerate()
        .filter_map(|(i, r)| {
            let fill = match r.mode {
                DrawMode::UnlitBaseline => egui::Color32::GRAY,
                DrawMode::Lit(_) => lit,
            };
            r.gpu_ms_median.map(|ms| {
                Bar::new(y_of(i), ms)
                    .name(r.mode.label())
                    .fill(fill)
                    .stroke(egui::Stroke::NONE)
            })
        })
        .collect();
    let names = AxisHints::new_y()
        .formatter(move |mark: GridMark, _| {
            let y = mark.value.round();
            if (mark.value - y).abs() < 1e-6 && y >= 0.0 && (y as usize) < count {
                labels[count - 1 - y as usize].to_owned()
            } else {
                String::new()
            }
        })
        .label_spacing(8.0..=10.0)
        .min_thickness(100.0);
    Plot::new("measure_bars")
        .height(28.0 + 22.0 * count as f64 as f32)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .include_x(0.0)
        .show_grid([true, false])
        .x_axis_label("median GPU ms")
        .y_grid_spacer(uniform_grid_spacer(|_| [1.0, 1.0, 1.0]))
        .custom_y_axes(vec![names])
        .show(ui, |plot| {
            plot.bar_chart(BarChart::new("median GPU ms", bars).horizontal().width(0.7));
        })
        .response
        .on_hover_text("Median GPU time of the scene pass per model; shorter is cheaper.");
}

/// 1234567 → "1,234,567".
fn thousands(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(mode: DrawMode, gpu: Option<f64>) -> ModelRow {
        ModelRow {
            mode,
            samples: 3,
            gpu_ms_median: gpu,
            gpu_ms_p95: gpu,
            ratio_to_unlit: None,
            cpu_ms_median: Some(0.1),
            vertex_invocations: Some(36),
            fragment_invocations: None,
        }
    }

    #[test]
    fn csv_has_a_header_and_a_line_per_row_and_leaves_unmeasured_values_empty() {
        let result = ComparisonResult {
            size: [640, 360],
            msaa: Msaa::Off,
            frames: 3,
            adapter: "llvmpipe (LLVM 19, 256 bits) (Vulkan)".into(),
            timestamps: true,
            statistics: true,
            rows: vec![
                row(DrawMode::UnlitBaseline, Some(1.0)),
                row(DrawMode::Lit(ShadingModel::Phong), None),
            ],
        };
        let csv = comparison_csv(&result);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3, "{csv}");
        assert!(lines[0].starts_with("model,frames,gpu_ms_median"));
        let header_fields = lines[0].split(',').count();
        assert_eq!(
            lines[1],
            "unlit-baseline,3,1.0000,1.0000,,0.1000,36,,640,360,off,\"llvmpipe (LLVM 19, 256 bits) (Vulkan)\""
        );
        assert!(lines[2].starts_with("phong,3,,,,"), "{}", lines[2]);
        // The quoted adapter holds one comma: one more split than the header's fields.
        assert_eq!(lines[2].split(',').count(), header_fields + 1);
    }

    #[test]
    fn modes_are_the_baseline_then_every_model() {
        let modes = comparison_modes();
        assert_eq!(modes.len(), ShadingModel::ALL.len() + 1);
        assert_eq!(modes[0], DrawMode::UnlitBaseline);
    }

    #[test]
    fn thousands_groups_digits() {
        assert_eq!(thousands(7), "7");
        assert_eq!(thousands(1234), "1,234");
        assert_eq!(thousands(1_234_567), "1,234,567");
    }
}
