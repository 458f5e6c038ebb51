//! The bench's table for people: a header naming the adapter, then one line per model and
//! case, a blank line between cases. (CSV and JSON are the shared core's.)

use std::fmt::Write as _;

use crate::measure::{TimingReport, format_ms as ms};

pub fn to_table(report: &TimingReport) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "shadelab bench on {} (backend {}), {} build",
        report.adapter, report.backend, report.build
    );
    let _ = writeln!(
        out,
        "{} warm-up + {} measured frames per model and case; times in ms, median (p95)",
        report.warmup_frames, report.measured_frames
    );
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
        "scene", "verts", "tris", "size", "lights", "model", "GPU ms", "×unlit", "wall ms",
        "CPU ms", "VS inv", "clip out", "FS inv",
    ];
    let na = || "n/a".to_string();
    let mut rows: Vec<Vec<String>> = Vec::with_capacity(report.rows.len());
    let mut case = None;
    for r in &report.rows {
        if case.is_some() && case != Some(r.case) {
            rows.push(Vec::new());
        }
        case = Some(r.case);
        rows.push(vec![
            r.scene.clone(),
            r.vertices.to_string(),
            r.triangles.to_string(),
            format!("{}×{}", r.width, r.height),
            r.lights.to_string(),
            r.mode.name().to_owned(),
            match (r.gpu_ms_median, r.gpu_ms_p95) {
                (Some(m), Some(p)) => format!("{} ({})", ms(m), ms(p)),
                _ => na(),
            },
            r.ratio_to_unlit.map_or_else(na, |x| format!("{x:.2}")),
            format!("{} ({})", ms(r.wall_ms_median), ms(r.wall_ms_p95)),
            ms(r.cpu_ms_median),
            r.vertex_invocations.map_or_else(na, |v| v.to_string()),
            r.clipper_primitives_out.map_or_else(na, |v| v.to_string()),
            r.fragment_invocations.map_or_else(na, |v| v.to_string()),
        ]);
    }
    // Text columns left-aligned, numbers right-aligned.
    let left = [true, false, false, false, false, true];
    let width = |c: usize| {
        rows.iter()
            .filter_map(|r| r.get(c))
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
        if !row.is_empty() {
            out.push_str(&line(row));
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{CaseInfo, Samples, Support, TimingRow};
    use crate::render::DrawMode;
    use crate::shading::ShadingModel;

    fn report() -> TimingReport {
        let case = |index| CaseInfo {
            index,
            scene: "sphere 8×8".into(),
            vertices: 81,
            triangles: 112,
            width: 64,
            height: 32,
            lights: 1,
            pipelines: crate::render::Specialisation::Constants,
        };
        let samples = |gpu: &[f64]| Samples {
            gpu_ms: gpu.to_vec(),
            wall_ms: vec![1.5],
            cpu_ms: vec![0.01],
            counts: Vec::new(),
        };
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
            default_scene_cpu_ms: Some(0.1),
            objects_created_while_measuring: 0,
            rows: vec![
                TimingRow::new(&case(0), DrawMode::UnlitBaseline, &samples(&[0.5])),
                TimingRow::new(&case(0), ShadingModel::Phong.into(), &samples(&[])),
                TimingRow::new(&case(1), DrawMode::UnlitBaseline, &samples(&[0.5])),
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
    fn cases_are_separated_by_a_blank_line() {
        let table = to_table(&report());
        let body: Vec<&str> = table.lines().skip(5).collect();
        // Header, case 0's two rows, a blank line, case 1's row.
        assert_eq!(body.len(), 5, "{table}");
        assert!(body[0].starts_with("scene"));
        assert!(body[3].is_empty());
        assert!(body[4].contains("unlit-baseline"));
    }
}
