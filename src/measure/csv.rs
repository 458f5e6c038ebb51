//! The reports as CSV: the same serde rows as their JSON, through [`super::columns`], with the
//! report's adapter as the last column of every row. The bench and the window's Measure
//! window write the same columns.

use serde::Serialize;

use super::RadiosityReport;
use super::columns::to_csv;
use super::report::TimingReport;

/// A report's row as a CSV record: its fields, then the adapter that measured it.
#[derive(Serialize)]
struct WithAdapter<'a, R> {
    #[serde(flatten)]
    row: &'a R,
    adapter: &'a str,
}

fn rows_csv<R: Serialize>(rows: &[R], adapter: &str) -> String {
    // The rows are strings, numbers, options and maps keyed by text: they always make columns.
    to_csv(rows.iter().map(|row| WithAdapter { row, adapter })).unwrap_or_default()
}

impl TimingReport {
    /// A header, then one line per row. A value the device could not measure, or a span the
    /// row's frames did not record, is an empty field, never zero.
    pub fn to_csv(&self) -> String {
        rows_csv(&self.rows, &self.adapter)
    }
}

impl RadiosityReport {
    /// A header, then one line per row; unmeasured values are empty fields.
    pub fn to_csv(&self) -> String {
        rows_csv(&self.rows, &self.adapter)
    }
}

#[cfg(test)]
mod tests {
    use crate::measure::report::tests::{report, shadowed_case, shadowed_samples};
    use crate::measure::{SpanSamples, TimingRow};
    use crate::render::DrawMode;
    use crate::shading::ShadingModel;

    #[test]
    fn csv_has_a_header_and_a_line_per_row_with_quoted_text() {
        let csv = report().to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3);
        assert_eq!(
            lines[0],
            "case,scene,vertices,triangles,width,height,lights,model,pipelines,frames,\
             gpu_ms.scene,gpu_ms_p95.scene,passes.scene,wall_ms_median,wall_ms_p95,\
             cpu_ms_median,cpu_ms_p95,frame_ms_median,vertex_invocations,clipper_invocations,\
             clipper_primitives_out,fragment_invocations,ratio_to_unlit,blocks,\
             ratio_to_unlit_low,ratio_to_unlit_high,process_cpu_ms,process_cpu_ratio_to_unlit,\
             process_cpu_ratio_to_unlit_low,process_cpu_ratio_to_unlit_high,shadow_technique,\
             shadow_resolution,shadow_kernel,ao_technique,adapter"
        );
        assert_eq!(
            lines[1],
            "0,sphere 8×8,81,112,64,32,1,unlit-baseline,constants,3,0.5,0.6,1,1.5,2,0.01,0.02,\
             1.51,,,,,,0,,,,,,,off,,,off,\"Test, \"\"quoted\"\" (Vulkan)\""
        );
        // Unmeasured values are empty fields, not zeros.
        assert_eq!(
            lines[2],
            "0,sphere 8×8,81,112,64,32,1,phong,constants,0,,,1,1.5,2,0.01,0.02,1.51,79,,,,,0,\
             ,,,,,,off,,,off,\"Test, \"\"quoted\"\" (Vulkan)\""
        );
    }

    #[test]
    fn every_span_has_its_columns_and_a_row_without_one_leaves_them_empty() {
        let mut report = report();
        let lit = TimingRow::new(
            &shadowed_case(),
            ShadingModel::Phong.into(),
            &shadowed_samples(),
        );
        // The baseline runs no SSAO: its row has the shadow and scene spans only.
        let mut baseline_samples = shadowed_samples();
        baseline_samples.spans.retain(|s| s.name != "ssao");
        let baseline = TimingRow::new(&shadowed_case(), DrawMode::UnlitBaseline, &baseline_samples);
        report.rows = vec![baseline, lit];
        let csv = report.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        let header: Vec<&str> = lines[0].split(',').collect();
        let spans = &header[10..19];
        assert_eq!(
            spans,
            [
                "gpu_ms.shadow",
                "gpu_ms.ssao",
                "gpu_ms.scene",
                "gpu_ms_p95.shadow",
                "gpu_ms_p95.ssao",
                "gpu_ms_p95.scene",
                "passes.shadow",
                "passes.ssao",
                "passes.scene"
            ],
            "{}",
            lines[0]
        );
        let field = |line: &str, column: &str| -> String {
            let at = header.iter().position(|h| *h == column).expect(column);
            line.split(',').nth(at).unwrap_or_default().to_owned()
        };
        assert_eq!(field(lines[1], "gpu_ms.shadow"), "1.1");
        assert_eq!(
            field(lines[1], "gpu_ms.ssao"),
            "",
            "the baseline ran no SSAO"
        );
        assert_eq!(field(lines[1], "passes.ssao"), "");
        assert_eq!(field(lines[2], "gpu_ms.ssao"), "0.6");
        assert_eq!(field(lines[2], "passes.shadow"), "8");
        assert_eq!(field(lines[2], "shadow_resolution"), "2048");
        assert_eq!(field(lines[2], "shadow_kernel"), "5x5");
        assert_eq!(field(lines[2], "ao_technique"), "ssao");

        // Without timestamps the passes are still counted; the times are empty.
        report.rows = vec![TimingRow::new(
            &shadowed_case(),
            ShadingModel::Phong.into(),
            &crate::measure::Samples {
                spans: vec![SpanSamples::new("shadow", &[], &[8])],
                ..shadowed_samples()
            },
        )];
        let csv = report.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert!(lines[0].contains(",gpu_ms.shadow,gpu_ms_p95.shadow,passes.shadow,"));
        assert!(lines[1].contains(",constants,0,,,8,1.5,"), "{}", lines[1]);
    }
}
