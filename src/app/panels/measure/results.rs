//! A finished model timing on screen: a line naming what was measured, a table with a row per
//! mode, and a bar chart of the median GPU times.

use egui_plot::{AxisHints, Bar, BarChart, GridMark, Plot, uniform_grid_spacer};

use crate::measure::TimingReport;
use crate::render::{DrawMode, SCENE_SPAN};

pub fn ui(ui: &mut egui::Ui, report: &TimingReport) {
    let (width, height) = report.rows.first().map_or((0, 0), |r| (r.width, r.height));
    ui.label(format!(
        "{width}×{height} px · MSAA {} · {} frames per model · {}",
        report.msaa, report.measured_frames, report.adapter
    ));
    for (support, what) in [
        (&report.gpu_time, "GPU time"),
        (&report.pipeline_statistics, "Shader invocations"),
    ] {
        if !support.supported {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("{what}: {}", support.note),
            );
        }
    }
    if let Some(passes) = passes_besides_the_scene(report) {
        ui.label(passes);
    }
    let dash = || "—".to_owned();
    let ms = |v: Option<f64>| v.map_or_else(dash, |v| format!("{v:.3}"));
    let count = |v: Option<u64>| v.map_or_else(dash, thousands);
    let noisy: Vec<&str> = report
        .rows
        .iter()
        .filter(|r| too_noisy(spread(r.scene_ms_median(), r.scene_ms_p95())))
        .map(|r| r.mode.label())
        .collect();
    if !noisy.is_empty() {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            format!(
                "Too noisy to rank: {} (p95 over {MAX_SPREAD}× the median). Their times vary more \
                 than the models differ; measure again on an idle machine or with more frames.",
                noisy.join(", ")
            ),
        );
    }
    egui::Grid::new("measure_table")
        .striped(true)
        .num_columns(8)
        .show(ui, |ui| {
            for (header, tip) in HEADERS {
                ui.strong(header).on_hover_text(tip);
            }
            ui.end_row();
            for row in &report.rows {
                ui.label(row.mode.label());
                ui.label(ms(row.scene_ms_median()));
                ui.label(ms(row.scene_ms_p95()));
                let spread = spread(row.scene_ms_median(), row.scene_ms_p95());
                let ratio = row.ratio_to_unlit.map_or_else(dash, |r| format!("{r:.2}×"));
                if too_noisy(spread) {
                    let warn = ui.visuals().warn_fg_color;
                    ui.colored_label(warn, format!("{:.2} (noisy)", spread.unwrap_or(0.0)));
                    ui.colored_label(warn, format!("{ratio}?"));
                } else {
                    ui.label(spread.map_or_else(dash, |s| format!("{s:.2}")));
                    ui.label(ratio);
                }
                ui.label(format!("{:.3}", row.cpu_ms_median));
                ui.label(count(row.vertex_invocations));
                ui.label(count(row.fragment_invocations));
                ui.end_row();
            }
        });
    if report.gpu_time.supported {
        bar_chart(ui, report);
    }
}

/// "Also per frame, not in the times below: shadow 1.200 ms (8 passes) · ssao 0.800 ms (3
/// passes)": every span besides the scene pass, from the first row that timed it (or, with
/// none timed, the first that ran it); `None` when the frames drew nothing else.
fn passes_besides_the_scene(report: &TimingReport) -> Option<String> {
    let parts: Vec<String> = report
        .span_names()
        .into_iter()
        .filter(|&name| name != SCENE_SPAN)
        .filter_map(|name| {
            let mut ran = report.rows.iter().filter_map(|r| r.span(name));
            let first = ran.clone().next();
            ran.find(|s| s.gpu_ms_median.is_some()).or(first)
        })
        .map(|span| span.label())
        .collect();
    (!parts.is_empty()).then(|| {
        format!(
            "Also per frame, not in the times below: {}",
            parts.join(" · ")
        )
    })
}

/// A spread (p95 / median) above this means the times vary too much to rank the models by
/// their medians: on an idle machine llvmpipe's spread is about 1.05.
pub const MAX_SPREAD: f64 = 1.25;

/// p95 over median: 1 for perfectly steady times.
pub fn spread(median: Option<f64>, p95: Option<f64>) -> Option<f64> {
    match (median, p95) {
        (Some(m), Some(p)) if m > 0.0 => Some(p / m),
        _ => None,
    }
}

pub fn too_noisy(spread: Option<f64>) -> bool {
    spread.is_some_and(|s| s > MAX_SPREAD)
}

const HEADERS: [(&str, &str); 8] = [
    (
        "model",
        "The shading model, or the unlit baseline: the same geometry with depth and a constant colour.",
    ),
    (
        "GPU median ms",
        "Median time of the scene pass on the GPU (timestamp queries).",
    ),
    (
        "GPU p95 ms",
        "95th percentile of the scene pass's GPU time.",
    ),
    (
        "spread",
        "p95 / median of the GPU time: 1 is perfectly steady. Above 1.25 the model's time varies \
         more than models differ, so it is flagged: its rank is not to be trusted.",
    ),
    (
        "× unlit",
        "Median GPU time over the unlit baseline's: the cost of lighting above the rasterisation floor.",
    ),
    (
        "CPU median ms",
        "Median CPU time of the renderer's prepare + encode for one frame.",
    ),
    (
        "vertex inv.",
        "Vertex shader invocations per frame (pipeline statistics).",
    ),
    (
        "fragment inv.",
        "Fragment shader invocations per frame (pipeline statistics).",
    ),
];

/// Median GPU ms per mode as horizontal bars, labelled with the mode's name, top to bottom in
/// the table's order; the baseline's bar is grey.
fn bar_chart(ui: &mut egui::Ui, report: &TimingReport) {
    let labels: Vec<&'static str> = report.rows.iter().map(|r| r.mode.label()).collect();
    let count = labels.len();
    // Row i is drawn at y = count - 1 - i, so the first row is on top.
    let y_of = move |i: usize| (count - 1 - i) as f64;
    let lit = ui.visuals().selection.bg_fill;
    let bars: Vec<Bar> = report
        .rows
        .iter()
        .enumerate()
        .filter_map(|(i, r)| {
            let fill = match r.mode {
                DrawMode::UnlitBaseline => egui::Color32::GRAY,
                _ => lit,
            };
            r.scene_ms_median().map(|ms| {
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
        .height(28.0 + 22.0 * count as f32)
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

    #[test]
    fn thousands_groups_digits() {
        assert_eq!(thousands(7), "7");
        assert_eq!(thousands(1234), "1,234");
        assert_eq!(thousands(1_234_567), "1,234,567");
    }

    #[test]
    fn a_spread_over_the_limit_is_flagged_and_a_steady_one_is_not() {
        assert!((spread(Some(2.0), Some(2.1)).unwrap_or(0.0) - 1.05).abs() < 1e-9);
        assert!(!too_noisy(spread(Some(2.0), Some(2.1))));
        assert!(too_noisy(spread(Some(2.0), Some(3.0))));
        assert_eq!(spread(None, Some(3.0)), None);
        assert_eq!(spread(Some(0.0), Some(3.0)), None);
    }
}
