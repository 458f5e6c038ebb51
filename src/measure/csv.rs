//! A timing report as CSV: the same columns from the bench and the window's Measure window.

use super::report::{TimingReport, format_ms};
use crate::scene::PcfKernel;

impl TimingReport {
    /// A header, then one line per row. A value the device could not measure is an empty
    /// field, never zero.
    pub fn to_csv(&self) -> String {
        const HEADER: [&str; 29] = [
            "case",
            "scene",
            "vertices",
            "triangles",
            "width",
            "height",
            "lights",
            "model",
            "pipelines",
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
            "shadow_technique",
            "shadow_resolution",
            "shadow_kernel",
            "ao_technique",
            "shadow_passes",
            "shadow_gpu_ms_median",
            "ao_gpu_ms_median",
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
                csv_field(r.mode.name()),
                r.pipelines.name().to_owned(),
                r.frames.to_string(),
                opt(r.gpu_ms_median.map(format_ms)),
                opt(r.gpu_ms_p95.map(format_ms)),
                format_ms(r.wall_ms_median),
                format_ms(r.wall_ms_p95),
                format_ms(r.cpu_ms_median),
                format_ms(r.cpu_ms_p95),
                opt(r.vertex_invocations),
                opt(r.clipper_invocations),
                opt(r.clipper_primitives_out),
                opt(r.fragment_invocations),
                opt(r.ratio_to_unlit.map(|x| format!("{x:.3}"))),
                r.shadow_technique.name().to_owned(),
                opt(r.shadow_resolution),
                opt(r.shadow_kernel.map(PcfKernel::name)),
                r.ao_technique.name().to_owned(),
                opt(r.shadow_passes),
                opt(r.shadow_gpu_ms_median.map(format_ms)),
                opt(r.ao_gpu_ms_median.map(format_ms)),
                csv_field(&self.adapter),
            ];
            out.push_str(&fields.join(","));
            out.push('\n');
        }
        out
    }
}

fn opt<T: ToString>(v: Option<T>) -> String {
    v.map(|v| v.to_string()).unwrap_or_default()
}

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}
