//! The frame-time plot: the last seconds of frame times with readouts and model-switch markers.
//! The GPU's spans are stacked in the order they were recorded (e.g. the shadow passes, then
//! SSAO, then the scene pass), each line adding one span to the line below, so the top line
//! is the GPU's whole frame. Whatever spans the frames recorded are shown, by name.
//!
//! The readouts sit in a table left of the plot, one row per line with its colour, so they
//! are the legend too and nothing covers the newest data; the y-axis is set from the visible
//! data ([`y_axis`]) so that a spike leaves labelled lines below it.

use egui::{Align2, Color32, Ui};
use egui_plot::{AxisHints, GridMark, Line, Plot, PlotBounds, PlotPoint, PlotPoints, Text, VLine};

use super::frame_history::{FrameHistory, HISTORY_SECONDS, Stats};
use crate::measure::format_ms;

/// Room above the highest visible value, as a fraction of it: the markers' labels go there.
const HEADROOM: f64 = 0.15;
/// Grid intervals the y-axis aims for when there is room for them.
const MOST_INTERVALS: usize = 4;
/// Points between labelled grid lines: egui_plot hides a label closer than the axis's label
/// spacing to the next, which left a short plot's axis with only "0".
const LABEL_SPACING: f32 = 26.0;
/// The readouts table's widest, in points: the plot keeps the rest.
const READOUTS_MAX_WIDTH: f32 = 420.0;
/// The x-axis and its label under the data, in points.
const X_AXIS_HEIGHT: f32 = 36.0;

pub fn ui(ui: &mut Ui, history: &FrameHistory, gpu_note: &str, now: f64) {
    let cpu: Vec<[f64; 2]> = history
        .samples()
        .filter(|s| s.cpu_ms.is_finite())
        .map(|s| [s.time - now, f64::from(s.cpu_ms)])
        .collect();
    let series = history.stacked_series(now);
    let highest = cpu
        .iter()
        .chain(series.iter().flat_map(|s| &s.points))
        .map(|p| p[1])
        .fold(0.0, f64::max);
    ui.horizontal(|ui| {
        ui.vertical(|ui| {
            // The note where GPU time is missing is a sentence (a browser's is long): wrapped
            // here, not widening the table until the plot has no room.
            ui.set_max_width(READOUTS_MAX_WIDTH);
            readouts(ui, history, &series, gpu_note)
        });
        let height = ui.available_height().max(60.0);
        let axis = y_axis(highest, intervals_for(height - X_AXIS_HEIGHT));
        let labels = AxisHints::new_y()
            .formatter(move |mark: GridMark, _| axis.label(mark.value))
            .label_spacing(LABEL_SPACING * 0.6..=LABEL_SPACING);
        Plot::new("frame_times")
            .height(height)
            .x_axis_label("seconds ago")
            .y_grid_spacer(move |_| axis.marks())
            .custom_y_axes(vec![labels])
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .show(ui, |plot| {
                // A little beyond the end marks, so that their labels are not cut in half.
                plot.set_plot_bounds(PlotBounds::from_min_max(
                    [-HISTORY_SECONDS, -0.1 * axis.step],
                    [0.0, axis.top + 0.25 * axis.step],
                ));
                // As polylines: egui_plot's "band" shortcut for dense lines (more than one
                // sample per pixel, as with --no-vsync) fills a polygon of the samples'
                // extremes, which twice drew a filled red wedge across the plot.
                plot.line(
                    Line::new(CPU_LINE, PlotPoints::new(cpu))
                        .color(colour(0))
                        .allow_band(false),
                );
                for (i, line) in series.into_iter().enumerate() {
                    plot.line(
                        Line::new(line.name, PlotPoints::new(line.points))
                            .color(colour(i + 1))
                            .allow_band(false),
                    );
                }
                for marker in history.markers() {
                    let x = marker.time - now;
                    plot.vline(VLine::new(marker.label.clone(), x).color(Color32::GRAY));
                    let at = PlotPoint::new(x, axis.top + 0.25 * axis.step);
                    plot.text(
                        Text::new(marker.label.clone(), at, marker.label.clone())
                            .color(Color32::GRAY)
                            .anchor(Align2::LEFT_TOP),
                    );
                }
            });
    });
}

const CPU_LINE: &str = "frame (CPU)";

/// Line `i`'s colour (0: the CPU's): egui_plot's own sequence of hues, fixed here so the
/// table's swatches match the lines.
fn colour(i: usize) -> Color32 {
    let hue = (i as f32 * (std::f32::consts::GOLDEN_RATIO - 1.0)).fract();
    egui::ecolor::Hsva::new(hue, 0.85, 0.75, 1.0).into()
}

/// What a line's "now" column says.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Now {
    /// It ran in the latest measured frame: its time.
    Ran,
    /// The latest frame skipped its passes, their earlier result holding: why.
    Skipped(&'static str),
    /// It did not run (turned off, another scene).
    Stopped,
}

/// One row per line: its colour, its name, and its time now, mean and 1% worst over the
/// history. A span that did not run in the latest measured frame reads "stopped" now, one it
/// skipped "skipped" (with why); a skipped span with no line in the history gets a row too.
fn readouts(
    ui: &mut Ui,
    history: &FrameHistory,
    series: &[super::frame_history::Series],
    gpu_note: &str,
) {
    egui::Grid::new("frame_readouts")
        .num_columns(4)
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            ui.label("ms");
            for (header, tip) in [
                ("now", "The latest frame."),
                ("mean", "Over the last 10 seconds."),
                (
                    "1% worst",
                    "The mean of the slowest 1% of the last 10 seconds' frames.",
                ),
            ] {
                ui.label(header).on_hover_text(tip);
            }
            ui.end_row();
            row(ui, 0, CPU_LINE, history.cpu_stats(), Now::Ran);
            for (i, line) in series.iter().enumerate() {
                let plus = if i == 0 { "" } else { "+ " };
                let name = format!("{plus}{} (GPU)", line.name);
                let now = now_of(history, line.name);
                row(ui, i + 1, &name, history.span_stats(line.name), now);
            }
            for &(name, reason) in history.skipped_now() {
                if !series.iter().any(|s| s.name == name) {
                    skipped_row(ui, name, reason);
                }
            }
        });
    if series.is_empty() {
        ui.label(format!("GPU time: {gpu_note}"));
    }
}

fn now_of(history: &FrameHistory, name: &str) -> Now {
    if history.span_is_current(name) {
        Now::Ran
    } else if let Some(reason) = history.span_skipped(name) {
        Now::Skipped(reason)
    } else {
        Now::Stopped
    }
}

/// "skipped (nothing moved)", with what it means on hover.
fn skipped_label(ui: &mut Ui, reason: &str) {
    ui.weak(format!("skipped ({reason})")).on_hover_text(
        "The latest frame did not draw this pass: what it drew before still holds, so it cost \
         nothing and has no point on the plot. Its line shows the frames that drew it.",
    );
}

/// A span skipped now that has no line (every frame of the history skipped it).
fn skipped_row(ui: &mut Ui, name: &str, reason: &str) {
    ui.label(format!("{name} (GPU)"));
    skipped_label(ui, reason);
    ui.label("");
    ui.label("");
    ui.end_row();
}

fn row(ui: &mut Ui, index: usize, name: &str, stats: Option<Stats>, now: Now) {
    ui.horizontal(|ui| {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(10.0, 10.0), egui::Sense::hover());
        ui.painter().rect_filled(rect, 2.0, colour(index));
        ui.label(name);
    });
    let Some(stats) = stats else {
        ui.label("no samples yet");
        ui.end_row();
        return;
    };
    match now {
        Now::Ran => {
            ui.label(format_ms(f64::from(stats.current)));
        }
        Now::Skipped(reason) => skipped_label(ui, reason),
        Now::Stopped => {
            ui.weak("stopped").on_hover_text(
                "This pass did not run in the latest frame; its line shows when it did.",
            );
        }
    }
    ui.label(format_ms(f64::from(stats.mean)));
    ui.label(format_ms(f64::from(stats.worst_1_percent)));
    ui.end_row();
}

/// The plot's y-axis: from 0 to `top` ms, a grid line every `step` ms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YAxis {
    pub top: f64,
    pub step: f64,
}

/// Grid intervals whose labels all show in `height` points of data area: 1 to 4.
pub fn intervals_for(height: f32) -> usize {
    ((height / LABEL_SPACING).floor() as usize).clamp(1, MOST_INTERVALS)
}

/// The axis for data whose highest visible value is `highest` ms: a round step (1, 2 or 5
/// times a power of ten) giving about `intervals` grid intervals, and a top that is a whole
/// number of steps with room above the data. With no data (or none above 0) the top is 1 ms.
pub fn y_axis(highest: f64, intervals: usize) -> YAxis {
    let highest = if highest.is_finite() && highest > 0.0 {
        highest
    } else {
        1.0 / (1.0 + HEADROOM)
    };
    let wanted = highest * (1.0 + HEADROOM);
    let step = round_step(wanted / intervals.max(1) as f64);
    YAxis {
        top: (wanted / step).ceil() * step,
        step,
    }
}

/// The smallest of 1, 2, 5 × 10^k that is at least `raw`.
fn round_step(raw: f64) -> f64 {
    let power = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|&step| step >= raw * (1.0 - 1e-9))
        .unwrap_or(10.0 * power)
}

impl YAxis {
    /// A mark at every step from 0 to the top.
    fn marks(self) -> Vec<GridMark> {
        let count = (self.top / self.step).round() as usize;
        (0..=count)
            .map(|i| GridMark {
                value: i as f64 * self.step,
                step_size: self.step,
            })
            .collect()
    }

    /// "250 ms", "0.5 ms": as many decimals as the step needs.
    pub fn label(self, value: f64) -> String {
        let decimals = (-self.step.log10().floor()).max(0.0) as usize;
        format!("{value:.decimals$} ms")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_axis_covers_the_data_with_room_and_round_steps() {
        // 16.7 ms frames: 16.7 × 1.15 = 19.2, a quarter of it 4.8 → steps of 5 up to 20.
        assert_eq!(
            y_axis(16.7, 4),
            YAxis {
                top: 20.0,
                step: 5.0
            }
        );
        // After a 1.4 s spike: 1610 / 4 = 402 → steps of 500 up to 2000, so the ordinary
        // frames lie under labelled lines at 500, 1000 and 1500 ms.
        assert_eq!(
            y_axis(1400.0, 4),
            YAxis {
                top: 2000.0,
                step: 500.0
            }
        );
        // 420 ms: 483 / 4 = 120.75 → 200, top 600.
        assert_eq!(
            y_axis(420.0, 4),
            YAxis {
                top: 600.0,
                step: 200.0
            }
        );
        // A fast GPU: 0.4 ms → 0.46 / 4 = 0.115 → 0.2, top 0.6.
        let fast = y_axis(0.4, 4);
        assert!(
            (fast.step - 0.2).abs() < 1e-12 && (fast.top - 0.6).abs() < 1e-12,
            "{fast:?}"
        );
        // Nothing yet: 0 to 1 ms.
        assert_eq!(
            y_axis(0.0, 4),
            YAxis {
                top: 1.0,
                step: 0.5
            }
        );
        assert_eq!(
            y_axis(f64::NAN, 4),
            YAxis {
                top: 1.0,
                step: 0.5
            }
        );
    }

    #[test]
    fn a_short_plot_gets_fewer_intervals_so_every_label_shows() {
        // 60 points of data area: two intervals of 30, each over the label spacing.
        assert_eq!(intervals_for(60.0), 2);
        assert_eq!(intervals_for(20.0), 1);
        assert_eq!(intervals_for(400.0), 4);
        // 420 ms in two intervals: 483 / 2 = 241.5 → steps of 500, top 500.
        assert_eq!(
            y_axis(420.0, 2),
            YAxis {
                top: 500.0,
                step: 500.0
            }
        );
    }

    #[test]
    fn every_axis_has_several_labelled_lines_above_the_data() {
        for highest in [
            0.03, 0.4, 1.0, 7.0, 16.7, 33.3, 99.0, 420.0, 601.0, 1400.0, 9000.0,
        ] {
            let axis = y_axis(highest, 4);
            let marks = axis.marks();
            assert!(axis.top > highest, "{highest}: {axis:?}");
            // 1-2-5 steps are at most 2.5 times the wanted one: 2 to 4 intervals.
            assert!((3..=5).contains(&marks.len()), "{highest}: {axis:?}");
            assert_eq!(marks[0].value, 0.0);
            assert!((marks[marks.len() - 1].value - axis.top).abs() < 1e-9);
        }
    }

    #[test]
    fn labels_are_milliseconds_with_the_step_s_decimals() {
        let axis = YAxis {
            top: 600.0,
            step: 200.0,
        };
        assert_eq!(axis.label(400.0), "400 ms");
        let fine = YAxis {
            top: 0.6,
            step: 0.2,
        };
        assert_eq!(fine.label(0.4), "0.4 ms");
        let finer = YAxis {
            top: 0.06,
            step: 0.02,
        };
        assert_eq!(finer.label(0.04), "0.04 ms");
    }
}
