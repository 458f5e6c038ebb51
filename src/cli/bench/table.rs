//! The bench's table for people: a header naming the adapter, then one line per model and
//! case, a blank line between cases. (CSV and JSON are the shared core's.)

use std::fmt::Write as _;

use crate::measure::{TimingReport, TimingRow, format_ms as ms};
use crate::render::DrawMode;
use crate::scene::AoTechnique;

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
        "scene",
        "verts",
        "tris",
        "size",
        "lights",
        "model",
        "GPU ms",
        "×unlit",
        "wall ms",
        "CPU ms",
        "VS inv",
        "clip out",
        "FS inv",
        "shadow / AO passes",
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
            extra_passes(r),
        ]);
    }
    // Text columns left-aligned, numbers right-aligned.
    let left = [
        true, false, false, false, false, true, false, false, false, false, false, false, false,
        true,
    ];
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

/// "shadow 1.2 ms (8 passes) · ao 0.8 ms" for the passes a row's frames drew besides the
/// scene pass; empty when there were none.
fn extra_passes(r: &TimingRow) -> String {
    let time = |t: Option<f64>| t.map_or_else(|| "n/a".to_string(), |t| format!("{} ms", ms(t)));
    let mut parts = Vec::new();
    if let Some(n) = r.shadow_passes.filter(|&n| n > 0) {
        let plural = if n == 1 { "" } else { "es" };
        parts.push(format!(
            "shadow {} ({n} pass{plural})",
            time(r.shadow_gpu_ms_median)
        ));
    }
    if r.ao_technique != AoTechnique::Off && r.mode != DrawMode::UnlitBaseline {
        parts.push(format!("ao {}", time(r.ao_gpu_ms_median)));
    }
    parts.join(" · ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{CaseInfo, Samples, Support};
    use crate::shading::ShadingModel;

    fn report_case() -> CaseInfo {
        CaseInfo {
            index: 0,
            scene: "sphere 8×8".into(),
            vertices: 81,
            triangles: 112,
            width: 64,
            height: 32,
            lights: 1,
            pipelines: crate::render::Specialisation::Constants,
            lighting: crate::measure::CaseLighting::default(),
        }
    }

    fn report() -> TimingReport {
        let case = |index| CaseInfo {
            index,
            ..report_case()
        };
        let samples = |gpu: &[f64]| Samples {
            gpu_ms: gpu.to_vec(),
            wall_ms: vec![1.5],
            cpu_ms: vec![0.01],
            ..Samples::default()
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
    fn shadow_and_ao_passes_are_named_where_they_ran() {
        let lit = CaseInfo {
            lighting: crate::measure::CaseLighting {
                shadows: crate::scene::ShadowTechnique::Map,
                shadow_resolution: 1024,
                shadow_kernel: crate::scene::PcfKernel::Hard,
                ao: AoTechnique::Ssao,
            },
            ..report_case()
        };
        let measured = Samples {
            shadow_ms: vec![1.25],
            shadow_passes: vec![8],
            ao_ms: vec![0.75],
            ..Samples::default()
        };
        let phong = TimingRow::new(&lit, ShadingModel::Phong.into(), &measured);
        assert_eq!(
            extra_passes(&phong),
            "shadow 1.250 ms (8 passes) · ao 0.750 ms"
        );
        let untimed = Samples {
            shadow_passes: vec![1],
            ..Samples::default()
        };
        let phong = TimingRow::new(&lit, ShadingModel::Phong.into(), &untimed);
        assert_eq!(extra_passes(&phong), "shadow n/a (1 pass) · ao n/a");
        // The baseline never runs AO; shadows off: nothing to say.
        let baseline = TimingRow::new(&lit, DrawMode::UnlitBaseline, &measured);
        assert_eq!(extra_passes(&baseline), "shadow 1.250 ms (8 passes)");
        let off = TimingRow::new(
            &report_case(),
            ShadingModel::Phong.into(),
            &Samples::default(),
        );
        assert_eq!(extra_passes(&off), "");
        let mut report = report();
        report.rows.push(phong);
        assert!(to_table(&report).contains("shadow n/a (1 pass) · ao n/a"));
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
