//! The bench's table for people: a header naming the adapter, then one line per model and
//! case, a blank line between cases. (CSV and JSON are the shared core's.)

use std::fmt::Write as _;

use crate::measure::ranking::{Estimate, rank, ratio_label};
use crate::measure::{TimingReport, TimingRow, format_ms as ms};
use crate::render::{DrawMode, SCENE_SPAN};

pub fn to_table(report: &TimingReport) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "shadelab bench on {} (backend {}), {} build",
        report.adapter, report.backend, report.build
    );
    let _ = match report.repeat {
        Some(blocks) if blocks > 1 => writeln!(
            out,
            "{} warm-up + {blocks} blocks of {} measured frames per model and case, the models' \
             order rotated per block; times in ms, median (p95); ×unlit: the median of the \
             blocks' ratios [95 % interval]",
            report.warmup_frames, report.measured_frames
        ),
        _ => writeln!(
            out,
            "{} warm-up + {} measured frames per model and case; times in ms, median (p95)",
            report.warmup_frames, report.measured_frames
        ),
    };
    let _ = writeln!(
        out,
        "GPU time: {}. Invocations: {}.",
        report.gpu_time.note, report.pipeline_statistics.note
    );
    let _ = writeln!(
        out,
        "Renderer CPU per frame, default scene: {:.3} ms. GPU objects created while \
         measuring: {}.",
        report.default_scene_cpu_ms.unwrap_or(0.0),
        report.objects_created_while_measuring
    );
    out.push('\n');

    let header = [
        "scene",
        "verts",
        "tris",
        "size",
        "lights",
        "model",
        "GPU ms",
        "×unlit",
        "proc CPU ms",
        "CPU ×unlit",
        "frame ms",
        "wall ms",
        "prep ms",
        "VS inv",
        "clip out",
        "FS inv",
        "other GPU passes",
    ];
    let na = || "n/a".to_string();
    let mut rows: Vec<Row> = Vec::with_capacity(report.rows.len());
    let mut case = None;
    for (i, r) in report.rows.iter().enumerate() {
        if case.is_some() && case != Some(r.case) {
            rows.push(Row::Gap);
        }
        case = Some(r.case);
        rows.push(Row::Cells(vec![
            r.scene.clone(),
            r.vertices.to_string(),
            r.triangles.to_string(),
            format!("{}×{}", r.width, r.height),
            r.lights.to_string(),
            r.mode.name().to_owned(),
            match (r.scene_ms_median(), r.scene_ms_p95()) {
                (Some(m), Some(p)) => format!("{} ({})", ms(m), ms(p)),
                _ => na(),
            },
            r.ratio_to_unlit.map_or_else(na, |x| {
                let interval = r.robust.gpu_estimate(Some(x)).map(|e| (e.low, e.high));
                ratio_label(x, interval)
            }),
            r.robust.process_cpu_ms.map_or_else(na, ms),
            r.robust.process_cpu_ratio_to_unlit.map_or_else(na, |x| {
                ratio_label(x, r.robust.cpu_estimate().map(|e| (e.low, e.high)))
            }),
            ms(r.frame_ms_median),
            format!("{} ({})", ms(r.wall_ms_median), ms(r.wall_ms_p95)),
            ms(r.cpu_ms_median),
            r.vertex_invocations.map_or_else(na, |v| v.to_string()),
            r.clipper_primitives_out.map_or_else(na, |v| v.to_string()),
            r.fragment_invocations.map_or_else(na, |v| v.to_string()),
            extra_passes(r),
        ]));
        // After a case's last row, its ranking.
        if report
            .rows
            .get(i + 1)
            .is_none_or(|next| next.case != r.case)
        {
            let of_case: Vec<&TimingRow> =
                report.rows.iter().filter(|o| o.case == r.case).collect();
            rows.extend(ranking_lines(&of_case).into_iter().map(Row::Note));
        }
    }
    // Text columns left-aligned, numbers right-aligned.
    let left = [
        true, false, false, false, false, true, false, false, false, false, false, false, false,
        false, false, false, true,
    ];
    let width = |c: usize| {
        rows.iter()
            .filter_map(|r| match r {
                Row::Cells(cells) => cells.get(c),
                _ => None,
            })
            .chain(std::iter::once(&header[c].to_string()))
            .map(|s| s.chars().count())
            .max()
            .unwrap_or(0)
    };
    let widths: Vec<usize> = (0..header.len()).map(width).collect();
    let line = |cells: &[String]| {
        let mut s = String::new();
        for (c, cell) in cells.iter().enumerate() {
            let pad = widths[c].saturating_sub(cell.chars().count());
            if c > 0 {
                s.push_str("  ");
            }
            if left.get(c).copied().unwrap_or(false) {
                s.push_str(cell);
                s.extend(std::iter::repeat_n(' ', pad));
            } else {
                s.extend(std::iter::repeat_n(' ', pad));
                s.push_str(cell);
            }
        }
        s.trim_end().to_string()
    };
    let header: Vec<String> = header.iter().map(|h| h.to_string()).collect();
    out.push_str(&line(&header));
    out.push('\n');
    for row in &rows {
        match row {
            Row::Cells(cells) => out.push_str(&line(cells)),
            Row::Note(text) => out.push_str(text),
            Row::Gap => {}
        }
        out.push('\n');
    }
    out
}

/// A line of the table: a row's cells, a case's ranking, or the gap between cases.
enum Row {
    Cells(Vec<String>),
    Note(String),
    Gap,
}

/// A case's rows as the window's Measure ranks them, by their scene-pass intervals: "  Cheapest
/// first: …" and a line for each run not ranked; nothing where no row has an interval.
fn ranking_lines(rows: &[&TimingRow]) -> Vec<String> {
    let named: Vec<(&str, Option<Estimate>)> = rows
        .iter()
        .filter(|r| r.mode != DrawMode::UnlitBaseline)
        .map(|r| (r.mode.name(), r.robust.gpu_estimate(r.ratio_to_unlit)))
        .collect();
    if named.iter().all(|(_, e)| e.is_none()) {
        return Vec::new();
    }
    let ranking = rank(&named);
    std::iter::once(ranking.order)
        .chain(ranking.unranked)
        .map(|line| format!("  {line}"))
        .collect()
}

/// "shadow 1.250 ms (8 passes) · ssao 0.750 ms (3 passes)": every span a row's frames drew
/// besides the scene pass, in order; empty when there were none.
fn extra_passes(r: &TimingRow) -> String {
    let parts: Vec<String> = r
        .spans
        .iter()
        .filter(|s| s.name != SCENE_SPAN)
        .map(|s| s.label())
        .collect();
    parts.join(" · ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::fixtures::{case, samples, shadowed_case, shadowed_samples};
    use crate::measure::{CaseInfo, Samples, SpanSamples, Support};
    use crate::render::DrawMode;
    use crate::shading::ShadingModel;

    fn report() -> TimingReport {
        let numbered = |index| CaseInfo { index, ..case() };
        TimingReport {
            adapter: "Test (Vulkan)".into(),
            backend: "Vulkan".into(),
            build: "debug".into(),
            msaa: "off".into(),
            gpu_time: Support {
                supported: true,
                note: "timestamp queries".into(),
            },
            pipeline_statistics: Support {
                supported: false,
                note: "not supported by Test (Vulkan)".into(),
            },
            warmup_frames: 1,
            measured_frames: 1,
            repeat: None,
            default_scene_cpu_ms: Some(0.1),
            objects_created_while_measuring: 0,
            rows: vec![
                TimingRow::new(&numbered(0), DrawMode::UnlitBaseline, &samples(&[0.5])),
                TimingRow::new(&numbered(0), ShadingModel::Phong.into(), &samples(&[])),
                TimingRow::new(&numbered(1), DrawMode::UnlitBaseline, &samples(&[0.5])),
            ],
        }
    }

    #[test]
    fn table_names_the_adapter_and_says_n_a_for_what_is_missing() {
        let table = to_table(&report());
        assert!(table.starts_with("shadelab bench on Test (Vulkan) (backend Vulkan), debug build"));
        assert!(table.contains("Invocations: not supported by Test (Vulkan)."));
        let phong = table
            .lines()
            .find(|l| l.contains("phong"))
            .unwrap_or_default();
        assert!(phong.starts_with("sphere 8×8"), "{phong}");
        assert!(phong.contains("n/a"), "{phong}");
        assert!(!phong.contains(" 0.000 "), "{phong}");
    }

    #[test]
    fn every_pass_besides_the_scene_is_named_where_it_ran() {
        let phong = TimingRow::new(
            &shadowed_case(),
            ShadingModel::Phong.into(),
            &shadowed_samples(),
        );
        assert_eq!(
            extra_passes(&phong),
            "shadow 1.100 ms (8 passes) · ssao 0.600 ms (3 passes)"
        );
        let untimed = Samples {
            spans: vec![
                SpanSamples::new("shadow", &[], &[1]),
                SpanSamples::new("ssao", &[], &[3]),
            ],
            ..Samples::default()
        };
        let phong = TimingRow::new(&shadowed_case(), ShadingModel::Phong.into(), &untimed);
        assert_eq!(
            extra_passes(&phong),
            "shadow n/a (1 pass) · ssao n/a (3 passes)"
        );
        // The baseline runs no SSAO; shadows off: nothing to say.
        let mut baseline_samples = shadowed_samples();
        baseline_samples.spans.retain(|s| s.name != "ssao");
        let baseline = TimingRow::new(&shadowed_case(), DrawMode::UnlitBaseline, &baseline_samples);
        assert_eq!(extra_passes(&baseline), "shadow 1.100 ms (8 passes)");
        let off = TimingRow::new(&case(), ShadingModel::Phong.into(), &samples(&[1.0]));
        assert_eq!(extra_passes(&off), "");
        let mut report = report();
        report.rows.push(phong);
        assert!(to_table(&report).contains("shadow n/a (1 pass) · ssao n/a (3 passes)"));
    }

    #[test]
    fn intervals_read_as_the_window_writes_them_and_each_case_is_ranked() {
        use crate::measure::Robust;
        let mut report = report();
        let with = |mode, ratio, (low, high): (f64, f64)| {
            let mut row = TimingRow::new(&case(), mode, &samples(&[1.0]));
            row.ratio_to_unlit = Some(ratio);
            row.robust = Robust {
                blocks: 5,
                ratio_to_unlit_low: Some(low),
                ratio_to_unlit_high: Some(high),
                process_cpu_ms: Some(12.5),
                ..Robust::default()
            };
            row
        };
        report.rows = vec![
            with(DrawMode::UnlitBaseline, 1.0, (1.0, 1.0)),
            with(ShadingModel::Phong.into(), 2.134, (2.051, 2.2149)),
            with(ShadingModel::Flat.into(), 1.2, (1.1, 1.3)),
        ];
        let table = to_table(&report);
        let phong = table
            .lines()
            .find(|l| l.contains("phong"))
            .unwrap_or_default();
        assert!(phong.contains("2.13× [2.05, 2.21]"), "{table}");
        assert!(phong.contains("12.50"), "the process CPU time: {table}");
        assert!(
            table.contains("\n  Cheapest first: flat < phong\n"),
            "{table}"
        );
    }

    #[test]
    fn cases_are_separated_by_a_blank_line() {
        let table = to_table(&report());
        let body: Vec<&str> = table.lines().skip(5).collect();
        // Header, case 0's two rows, a blank line, case 1's row.
        assert_eq!(body.len(), 5, "{table}");
        assert!(body[0].starts_with("scene"));
        assert!(body[3].is_empty());
        assert!(body[4].contains("unlit-baseline"));
    }

    /// The point of named spans: a pass that no measurement, report, table or plot code knows
    /// ("tonemap") reaches the CSV, the JSON, the bench table and the plot's lines by its name
    /// alone.
    #[test]
    fn a_span_no_code_knows_shows_in_the_csv_json_table_and_plot() {
        use crate::app::frame_history::{FrameHistory, FrameSample, SpanTimes};
        use crate::render::{
            GpuSpan, GpuTime, MeasurementId, PassMeasurement, PassTimestamps, PipelineStats,
        };

        let span = |name, ticks: u64, passes| GpuSpan {
            name,
            time: GpuTime::Measured(PassTimestamps {
                begin: 1000,
                end: 1000 + ticks,
                period_ns: 1.0,
            }),
            passes,
        };
        // 0.25 ms of tone mapping after a 2 ms scene pass.
        let measurement = PassMeasurement {
            id: MeasurementId(0),
            mode: ShadingModel::Phong.into(),
            spans: vec![span(SCENE_SPAN, 2_000_000, 1), span("tonemap", 250_000, 1)],
            skipped: Vec::new(),
            stats: PipelineStats::Unsupported {
                adapter: "Test (Vulkan)".into(),
            },
        };
        let mut samples = Samples::with_capacity(3);
        for _ in 0..3 {
            samples.take(&measurement);
        }
        let mut report = report();
        report.rows = vec![TimingRow::new(
            &case(),
            ShadingModel::Phong.into(),
            &samples,
        )];

        let csv = report.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        let header: Vec<&str> = lines[0].split(',').collect();
        let at = header
            .iter()
            .position(|&c| c == "gpu_ms.tonemap")
            .expect("a gpu_ms.tonemap column");
        assert_eq!(lines[1].split(',').nth(at), Some("0.25"), "{csv}");
        assert!(header.contains(&"passes.tonemap"), "{csv}");

        let json: serde_json::Value = serde_json::from_str(&report.to_json()).expect("JSON");
        assert_eq!(json["rows"][0]["gpu_ms"]["tonemap"], 0.25);
        assert_eq!(json["rows"][0]["passes"]["tonemap"], 1);

        assert!(
            to_table(&report).contains("tonemap 0.250 ms (1 pass)"),
            "{}",
            to_table(&report)
        );

        let mut history = FrameHistory::default();
        history.push(FrameSample {
            time: 1.0,
            cpu_ms: 16.0,
            gpu: SpanTimes::of(&measurement.spans),
        });
        let series = history.stacked_series(1.0);
        let lines: Vec<(&str, Vec<[f64; 2]>)> =
            series.iter().map(|s| (s.name, s.points.clone())).collect();
        assert_eq!(
            lines,
            [
                (SCENE_SPAN, vec![[0.0, 2.0]]),
                ("tonemap", vec![[0.0, 2.25]])
            ]
        );
    }
}
