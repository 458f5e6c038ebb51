//! What `shadelab bench` measured, and its three renderings: a table for people, CSV and JSON.

use std::fmt::Write as _;

use serde::Serialize;

/// One bench run: the device, the settings and a row per model (and unlit baseline) per case.
#[derive(Clone, Debug, Serialize)]
pub struct BenchReport {
    /// `describe_adapter`, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)".
    pub adapter: String,
    pub backend: String,
    /// "release" or "debug": the build that measured.
    pub build: String,
    /// Whether the GPU times are measured (timestamp queries), and if not, why.
    pub gpu_time: Support,
    /// Whether the invocation counts are measured (pipeline statistics), and if not, why.
    pub pipeline_statistics: Support,
    pub warmup_frames: u32,
    pub measured_frames: u32,
    /// The renderer's CPU time per frame (prepare + encode) for the default scene, median ms.
    pub default_scene_cpu_ms: f64,
    /// GPU objects the renderer created during measured frames; 0 unless something is wrong.
    pub objects_created_while_measuring: u64,
    pub rows: Vec<BenchRow>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Support {
    pub supported: bool,
    /// "timestamp queries" or "not supported by <adapter>".
    pub note: String,
}

/// One model (or the unlit baseline) in one case.
#[derive(Clone, Debug, Serialize)]
pub struct BenchRow {
    /// Cases are numbered from 0; the rows of one case share it.
    pub case: usize,
    /// The mesh (e.g. "sphere 128×128") or the scene file's name.
    pub scene: String,
    /// Vertices and triangles of the scene's objects (indexed meshes).
    pub vertices: u64,
    pub triangles: u64,
    pub width: u32,
    pub height: u32,
    pub lights: usize,
    /// A model's kebab-case name, or "unlit-baseline".
    pub model: String,
    /// Measured frames that produced a GPU measurement.
    pub frames: usize,
    pub gpu_ms_median: Option<f64>,
    pub gpu_ms_p95: Option<f64>,
    pub wall_ms_median: f64,
    pub wall_ms_p95: f64,
    pub cpu_ms_median: f64,
    pub cpu_ms_p95: f64,
    pub vertex_invocations: Option<u64>,
    pub clipper_invocations: Option<u64>,
    pub clipper_primitives_out: Option<u64>,
    pub fragment_invocations: Option<u64>,
    /// GPU median over the unlit baseline's GPU median in the same case.
    pub ratio_to_unlit: Option<f64>,
}

impl BenchReport {
    pub fn to_json(&self) -> String {
        // A struct of strings, numbers and options always serialises.
        serde_json::to_string_pretty(self).unwrap_or_default() + "\n"
    }

    pub fn to_csv(&self) -> String {
        const HEADER: [&str; 21] = [
            "case",
            "scene",
            "vertices",
            "triangles",
            "width",
            "height",
            "lights",
            "model",
            "frames",
            "gpu_ms_median",
            "gpu_ms_p95",
            "wall_ms_median",
            "wall_ms_p95",
            "cpu_ms_median",
            "cpu_ms_p95",
            "vertex_invocations",
            "clipper_invocations",
            "clipper_primitives_out",
            "fragment_invocations",
            "ratio_to_unlit",
            "adapter",
        ];
        let mut out = HEADER.join(",");
        out.push('\n');
        for r in &self.rows {
            let fields = [
                r.case.to_string(),
                csv_field(&r.scene),
                r.vertices.to_string(),
                r.triangles.to_string(),
                r.width.to_string(),
                r.height.to_string(),
                r.lights.to_string(),
                csv_field(&r.model),
                r.frames.to_string(),
                opt(r.gpu_ms_median.map(ms)),
                opt(r.gpu_ms_p95.map(ms)),
                ms(r.wall_ms_median),
                ms(r.wall_ms_p95),
                ms(r.cpu_ms_median),
                ms(r.cpu_ms_p95),
                opt(r.vertex_invocations),
                opt(r.clipper_invocations),
                opt(r.clipper_primitives_out),
                opt(r.fragment_invocations),
                opt(r.ratio_to_unlit.map(|x| format!("{x:.3}"))),
                csv_field(&self.adapter),
            ];
            out.push_str(&fields.join(","));
            out.push('\n');
        }
        out
    }

    /// The table for people: a header naming the adapter, then one line per model and case.
    pub fn to_table(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "shadelab bench on {} (backend {}), {} build",
            self.adapter, self.backend, self.build
        );
        let _ = writeln!(
            out,
            "{} warm-up + {} measured frames per model and case; times in ms, median (p95)",
            self.warmup_frames, self.measured_frames
        );
        let _ = writeln!(
            out,
            "GPU time: {}. Invocations: {}.",
            self.gpu_time.note, self.pipeline_statistics.note
        );
        let _ = writeln!(
            out,
            "Renderer CPU per frame, default scene: {:.3} ms. GPU objects created while \
             measuring: {}.",
            self.default_scene_cpu_ms, self.objects_created_while_measuring
        );
        out.push('\n');

        let header = [
            "scene", "verts", "tris", "size", "lights", "model", "GPU ms", "×unlit", "wall ms",
            "CPU ms", "VS inv", "clip out", "FS inv",
        ];
        let na = || "n/a".to_string();
        let mut rows: Vec<Vec<String>> = Vec::with_capacity(self.rows.len());
        let mut case = None;
        for r in &self.rows {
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
                r.model.clone(),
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
}

/// Milliseconds with three decimals below 10 ms, two below 100, else one.
fn ms(v: f64) -> String {
    if v < 10.0 {
        format!("{v:.3}")
    } else if v < 100.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.1}")
    }
}

fn opt<T: ToString>(v: Option<T>) -> String {
    v.map(|v| v.to_string()).unwrap_or_default()
}

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn report() -> BenchReport {
        let row = |model: &str, gpu: Option<f64>| BenchRow {
            case: 0,
            scene: "sphere 8×8".into(),
            vertices: 81,
            triangles: 112,
            width: 64,
            height: 32,
            lights: 1,
            model: model.into(),
            frames: 3,
            gpu_ms_median: gpu,
            gpu_ms_p95: gpu,
            wall_ms_median: 1.5,
            wall_ms_p95: 2.0,
            cpu_ms_median: 0.01,
            cpu_ms_p95: 0.02,
            vertex_invocations: Some(79),
            clipper_invocations: Some(112),
            clipper_primitives_out: Some(112),
            fragment_invocations: None,
            ratio_to_unlit: gpu.map(|g| g / 0.5),
        };
        BenchReport {
            adapter: "Test, \"quoted\" (Vulkan)".into(),
            backend: "Vulkan".into(),
            build: "debug".into(),
            gpu_time: Support {
                supported: true,
                note: "timestamp queries".into(),
            },
            pipeline_statistics: Support {
                supported: true,
                note: "pipeline statistics".into(),
            },
            warmup_frames: 1,
            measured_frames: 3,
            default_scene_cpu_ms: 0.1,
            objects_created_while_measuring: 0,
            rows: vec![row("unlit-baseline", Some(0.5)), row("phong", None)],
        }
    }

    #[test]
    fn csv_has_a_header_and_a_line_per_row_with_quoted_text() {
        let csv = report().to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3);
        assert!(lines[0].starts_with("case,scene,vertices,"));
        assert!(lines[1].starts_with("0,sphere 8×8,81,112,64,32,1,unlit-baseline,3,0.500,"));
        assert!(
            lines[1].ends_with(",\"Test, \"\"quoted\"\" (Vulkan)\""),
            "{}",
            lines[1]
        );
        // Unmeasured values are empty fields, not zeros.
        assert!(lines[2].contains(",phong,3,,,1.500,"), "{}", lines[2]);
    }

    #[test]
    fn table_names_the_adapter_and_says_n_a_for_what_is_missing() {
        let table = report().to_table();
        assert!(table.starts_with("shadelab bench on Test"));
        let phong = table
            .lines()
            .find(|l| l.contains("phong"))
            .unwrap_or_default();
        assert!(phong.contains("n/a"), "{phong}");
        assert!(!phong.contains(" 0.000 "), "{phong}");
    }

    #[test]
    fn json_round_trips_through_serde_json() {
        let value: serde_json::Value =
            serde_json::from_str(&report().to_json()).expect("valid JSON");
        assert_eq!(value["rows"].as_array().map(Vec::len), Some(2));
        assert!(value["rows"][1]["gpu_ms_median"].is_null());
    }
}
