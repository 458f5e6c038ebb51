//! A finished model timing on screen: a line naming what was measured, the ranking in words
//! (from the blocks' estimates, see [`crate::measure::ranking`]), a table with a row per mode,
//! and a bar chart of the median GPU times.

use egui_plot::{AxisHints, Bar, BarChart, GridMark, Plot, uniform_grid_spacer};

use crate::measure::TimingReport;
use crate::measure::ranking::{Estimate, MIN_BLOCKS, rank, ratio_label};
use crate::render::{DrawMode, SCENE_SPAN};

pub fn ui(ui: &mut egui::Ui, report: &TimingReport, estimates: &[(DrawMode, Option<Estimate>)]) {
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
    if !report.gpu_time.supported {
        ui.label(
            "What this device lets the run measure: the CPU's time per frame (preparing and \
             recording each model's frame, the \"CPU median ms\" column). The GPU columns, the \
             ranking and the bar chart need timestamp queries.",
        );
    }
    let clock_step_ms = crate::platform::time::resolution().as_secs_f64() * 1000.0;
    if clock_step_ms >= COARSE_CLOCK_MS {
        ui.label(format!(
            "The CPU times come from a clock that ticks in {clock_step_ms:.3} ms steps here (a \
             browser coarsens its timer), so each is known to a step: one below a step reads \
             \"< {clock_step_ms:.3}\"."
        ));
    }
    if let Some(passes) = passes_besides_the_scene(report) {
        ui.label(passes);
    }
    let dash = || "—".to_owned();
    let ms = |v: Option<f64>| v.map_or_else(dash, |v| format!("{v:.3}"));
    let count = |v: Option<u64>| v.map_or_else(dash, thousands);
    if report.gpu_time.supported {
        ranking(ui, estimates);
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
                ui.label(spread.map_or_else(dash, |s| format!("{s:.2}")));
                let estimate = estimates
                    .iter()
                    .find(|(m, _)| *m == row.mode)
                    .and_then(|(_, e)| *e);
                ui.label(cost_over_floor(row.mode, estimate, row.ratio_to_unlit));
                ui.label(cpu_ms(row.cpu_ms_median, clock_step_ms));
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

/// A clock step (ms) from which the window says CPU times are coarse: a browser's.
const COARSE_CLOCK_MS: f64 = 0.01;

/// A CPU time in ms, "< step" where it is below the clock's step (a browser's coarse clock
/// reads it as 0).
fn cpu_ms(ms: f64, clock_step_ms: f64) -> String {
    if ms < clock_step_ms {
        format!("< {clock_step_ms:.3}")
    } else {
        format!("{ms:.3}")
    }
}

/// p95 over median: 1 for perfectly steady times.
pub fn spread(median: Option<f64>, p95: Option<f64>) -> Option<f64> {
    match (median, p95) {
        (Some(m), Some(p)) if m > 0.0 => Some(p / m),
        _ => None,
    }
}

/// The ranking in words: the order, each pair not ranked, and the models with too few
/// blocks.
fn ranking(ui: &mut egui::Ui, estimates: &[(DrawMode, Option<Estimate>)]) {
    let named: Vec<(&str, Option<Estimate>)> =
        estimates.iter().map(|(m, e)| (m.label(), *e)).collect();
    let ranking = rank(&named);
    if !ranking.order.is_empty() {
        ui.label(&ranking.order).on_hover_text(
            "By each model's GPU time over the unlit floor's in the same block. \"<\": the two \
             models' 95 % intervals do not overlap; \"≈\": they do, so the run cannot tell \
             which is cheaper.",
        );
    }
    for line in &ranking.unranked {
        ui.label(line);
    }
    if !ranking.without_estimate.is_empty() {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            format!(
                "Too few timed blocks to rank {}: a rank needs {MIN_BLOCKS} blocks of 3 frames, \
                 so {} frames per model or more.",
                ranking.without_estimate.join(", "),
                MIN_BLOCKS * 3
            ),
        );
    }
}

/// The "× unlit" cell: "the floor" for the baseline; a model's median block ratio and its
/// 95 % interval, "1.84× [1.71, 1.97]" (as the bench's table writes it); with too few blocks
/// the median ratio, saying there is no interval.
pub fn cost_over_floor(mode: DrawMode, estimate: Option<Estimate>, ratio: Option<f64>) -> String {
    match (mode, estimate, ratio) {
        (DrawMode::UnlitBaseline, ..) => "1× (the floor)".to_owned(),
        (_, Some(e), _) => e.label(),
        (_, None, Some(r)) => format!("{}, no interval (too few blocks)", ratio_label(r, None)),
        (_, None, None) => "not timed".to_owned(),
    }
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
        "p95 / median of the GPU time: 1 is perfectly steady. The ranking does not rest on it: \
         the models take turns in blocks, so drift that spoils a block spoils every model's.",
    ),
    (
        "× unlit (95 %)",
        "The cost of lighting above the rasterisation floor: the median over blocks of the \
         model's GPU time over the unlit baseline's in the same block, and its bootstrap 95 % \
         interval.",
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
    fn the_spread_is_p95_over_the_median() {
        assert!((spread(Some(2.0), Some(2.1)).unwrap_or(0.0) - 1.05).abs() < 1e-9);
        assert_eq!(spread(None, Some(3.0)), None);
        assert_eq!(spread(Some(0.0), Some(3.0)), None);
    }

    #[test]
    fn the_cost_over_the_floor_is_said_in_words() {
        use crate::shading::ShadingModel;
        let phong = DrawMode::from(ShadingModel::Phong);
        let e = Estimate {
            ratio: 1.844,
            low: 1.713,
            high: 1.971,
            blocks: 10,
        };
        assert_eq!(
            cost_over_floor(phong, Some(e), Some(1.9)),
            "1.84× [1.71, 1.97]"
        );
        assert_eq!(
            cost_over_floor(phong, None, Some(1.0)),
            "1.00×, no interval (too few blocks)"
        );
        assert_eq!(cost_over_floor(phong, None, None), "not timed");
        assert_eq!(
            cost_over_floor(DrawMode::UnlitBaseline, None, Some(1.0)),
            "1× (the floor)"
        );
    }
}
