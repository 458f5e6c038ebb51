//! The frame-time plot: the last seconds of frame times with readouts and model-switch markers.
//! The GPU's spans are stacked in the order they were recorded (e.g. the shadow passes, then
//! SSAO, then the scene pass), each line adding one span to the line below, so the top line
//! is the GPU's whole frame. Whatever spans the frames recorded are shown, by name.

use egui::Ui;
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

use super::frame_history::{FrameHistory, HISTORY_SECONDS, Stats};

pub fn ui(ui: &mut Ui, history: &FrameHistory, gpu_note: &str, now: f64) {
    let names = history.span_names();
    // Wrapped: with a readout per span the line is wider than a small window.
    ui.horizontal_wrapped(|ui| {
        readout(ui, "frame", history.cpu_stats());
        let spans: Vec<(&str, Stats)> = names
            .iter()
            .filter_map(|&name| Some((name, history.span_stats(name)?)))
            .collect();
        if spans.is_empty() {
            ui.separator();
            ui.label(format!("GPU time: {gpu_note}"));
        }
        for (name, stats) in spans {
            ui.separator();
            readout(ui, &format!("GPU {name}"), Some(stats));
        }
    });
    let cpu: PlotPoints = history
        .samples()
        .filter(|s| s.cpu_ms.is_finite())
        .map(|s| [s.time - now, f64::from(s.cpu_ms)])
        .collect();
    let series = history.stacked_series(now);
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
            for (i, line) in series.into_iter().enumerate() {
                let plus = if i == 0 { "" } else { "+ " };
                let label = format!("{plus}{} (GPU)", line.name);
                plot.line(Line::new(label, PlotPoints::new(line.points)).allow_band(false));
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
