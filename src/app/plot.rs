//! The frame-time plot: the last seconds of frame times with readouts and model-switch markers.
//! The GPU's passes are stacked: the scene pass, then the shadow passes on top of it, then the
//! SSAO pass on top of both, so the top line is the GPU's whole frame.

use egui::Ui;
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

use super::frame_history::{FrameHistory, HISTORY_SECONDS, Stats, stacked};

pub fn ui(ui: &mut Ui, history: &FrameHistory, gpu_note: &str, now: f64) {
    // Wrapped: with shadow and SSAO readouts the line is wider than a small window.
    ui.horizontal_wrapped(|ui| {
        readout(ui, "frame", history.cpu_stats());
        ui.separator();
        match history.gpu_stats() {
            Some(stats) => readout(ui, "GPU scene pass", Some(stats)),
            None => {
                ui.label(format!("GPU time: {gpu_note}"));
            }
        }
        if let Some(stats) = history.shadow_stats() {
            ui.separator();
            readout(ui, "shadow passes", Some(stats));
        }
        if let Some(stats) = history.ao_stats() {
            ui.separator();
            readout(ui, "SSAO", Some(stats));
        }
    });
    let cpu: PlotPoints = history
        .samples()
        .filter(|s| s.cpu_ms.is_finite())
        .map(|s| [s.time - now, f64::from(s.cpu_ms)])
        .collect();
    let stacks: Vec<(f64, [f64; 3])> = history
        .samples()
        .filter_map(|s| stacked(s).map(|stack| (s.time - now, stack)))
        .collect();
    let line = |level: usize| -> PlotPoints {
        stacks.iter().map(|(t, stack)| [*t, stack[level]]).collect()
    };
    let has_shadows = history.samples().any(|s| s.shadow_ms.is_some());
    let has_ao = history.samples().any(|s| s.ao_ms.is_some());
    Plot::new("frame_times")
        .height(ui.available_height().max(60.0))
        .legend(Legend::default())
        .include_x(-HISTORY_SECONDS)
        .include_x(0.0)
        .include_y(0.0)
        .x_axis_label("seconds ago")
        .y_axis_label("ms")
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            // As polylines: egui_plot's "band" shortcut for dense lines (more than one sample
            // per pixel, as with --no-vsync) fills a polygon of the samples' extremes, which
            // twice drew a filled red wedge across the plot.
            plot.line(Line::new("frame time (CPU)", cpu).allow_band(false));
            plot.line(Line::new("scene pass (GPU)", line(0)).allow_band(false));
            // Each further line adds one pass to the one below; shown once a pass is measured.
            if has_shadows {
                plot.line(Line::new("+ shadow passes (GPU)", line(1)).allow_band(false));
            }
            if has_ao {
                plot.line(Line::new("+ SSAO (GPU)", line(2)).allow_band(false));
            }
            for marker in history.markers() {
                plot.vline(VLine::new(marker.label.clone(), marker.time - now));
            }
        });
}

fn readout(ui: &mut Ui, what: &str, stats: Option<Stats>) {
    match stats {
        Some(s) => ui.label(format!(
            "{what}: {:.2} ms now · {:.2} mean · {:.2} 1% worst",
            s.current, s.mean, s.worst_1_percent
        )),
        None => ui.label(format!("{what}: no samples yet")),
    }
    .on_hover_text("Over the last 10 seconds. '1% worst' is the mean of the slowest 1% of frames.");
}
