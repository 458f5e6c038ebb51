//! The floor the explorer's window is measured against (issue 11, item 5): a bare eframe wgpu
//! window of the app's size and present mode, with what every frame of the app holds around
//! its 3D view — a top bar, a side panel of sliders, a status bar and a repainting egui_plot
//! of the last 10 s of frame times — and no 3D view. What the app takes per frame beyond this
//! is its own work.
//!
//!     cargo run --release --example window_floor
//!     SHADELAB_FRAME_REPORT=10 cargo run --release --example window_floor   # prints, exits
//!
//! `examples/window_floor.sh` runs it and the app under one Xvfb and prints the ratio.

use std::collections::VecDeque;
use std::time::Instant;

use egui_plot::{Legend, Line, Plot, PlotPoints};
use shadelab::app::frame_report::FrameReport;

/// The app's window size (`shadelab::app::run`).
const SIZE: [f32; 2] = [1400.0, 880.0];
const HISTORY_SECONDS: f64 = 10.0;

struct Floor {
    values: Vec<f32>,
    checks: [bool; 4],
    started: Instant,
    /// (seconds since start, frame interval ms), as the app's frame-time plot keeps them.
    history: VecDeque<(f64, f64)>,
    last: Option<Instant>,
    report: Option<FrameReport>,
}

impl eframe::App for Floor {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if let Some(report) = &mut self.report {
            report.frame(&ctx);
        }
        let now = Instant::now();
        let t = (now - self.started).as_secs_f64();
        if let Some(last) = self.last {
            self.history
                .push_back((t, (now - last).as_secs_f64() * 1000.0));
        }
        self.last = Some(now);
        while self
            .history
            .front()
            .is_some_and(|&(s, _)| t - s > HISTORY_SECONDS)
        {
            self.history.pop_front();
        }

        egui::Panel::top("top_bar").show(ui, |ui| {
            ui.horizontal(|ui| {
                for label in ["File", "inspect", "shader source", "frame times", "Measure"] {
                    let _ = ui.button(label);
                }
            });
        });
        egui::Panel::bottom("status_bar").show(ui, |ui| {
            ui.label("window floor · no 3D view");
        });
        egui::Panel::bottom("frame_plot")
            .resizable(true)
            .default_size(170.0)
            .show(ui, |ui| self.plot(ui, t));
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(360.0)
            .show(ui, |ui| self.sliders(ui));
        egui::CentralPanel::default().show(ui, |_| {});
        // As the app with its plot shown: a frame follows every frame.
        ctx.request_repaint();
    }

    /// Every run starts from the same layout: nothing of egui's (panel sizes, open sections)
    /// is kept from an earlier run.
    fn persist_egui_memory(&self) -> bool {
        false
    }
}

impl Floor {
    fn sliders(&mut self, ui: &mut egui::Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            for (section, chunk) in ["Shading model", "Material", "Light", "Object"]
                .iter()
                .zip(self.values.chunks_mut(6))
            {
                egui::CollapsingHeader::new(*section)
                    .default_open(true)
                    .show(ui, |ui| {
                        for (i, value) in chunk.iter_mut().enumerate() {
                            ui.add(egui::Slider::new(value, 0.0..=1.0).text(format!("value {i}")));
                        }
                    });
            }
            for (i, check) in self.checks.iter_mut().enumerate() {
                ui.checkbox(check, format!("option {i}"));
            }
        });
    }

    fn plot(&self, ui: &mut egui::Ui, t: f64) {
        let mean = self.history.iter().map(|s| s.1).sum::<f64>() / self.history.len().max(1) as f64;
        ui.label(format!("frame: {mean:.2} ms mean"));
        let points: PlotPoints = self.history.iter().map(|&(s, ms)| [s - t, ms]).collect();
        Plot::new("frame_times")
            .height(ui.available_height().max(60.0))
            .legend(Legend::default())
            .include_x(-HISTORY_SECONDS)
            .include_x(0.0)
            .include_y(0.0)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .show(ui, |plot| plot.line(Line::new("frame time", points)));
    }
}

fn main() -> eframe::Result {
    let mut native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("shadelab window floor")
            .with_inner_size(SIZE),
        renderer: eframe::Renderer::Wgpu,
        // No eframe state: every run starts at the same size and layout.
        persist_window: false,
        ..Default::default()
    };
    // The app's present mode (shadelab without --no-vsync).
    native.wgpu_options.surface.present_mode = wgpu::PresentMode::AutoVsync;
    let report = FrameReport::from_env();
    eframe::run_native(
        "shadelab-window-floor",
        native,
        Box::new(move |_cc| {
            Ok(Box::new(Floor {
                values: (0..24).map(|i| i as f32 / 24.0).collect(),
                checks: [true, false, true, false],
                started: Instant::now(),
                history: VecDeque::new(),
                last: None,
                report,
            }))
        }),
    )
}
