//! A timing run's result: one row per mode and case, what the device could measure, and the
//! run's settings; written as CSV or JSON. `shadelab bench` and the window's Measure window
//! both produce a [`TimingReport`], so their files have the same columns.

use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};

pub use super::case::{CaseInfo, CaseLighting, mesh_size};
use super::stats::{median, median_count, percentile};
use super::{Blocks, Robust, Samples};
use crate::render::{DrawMode, Msaa, PipelineCounts, Renderer, SCENE_SPAN, Specialisation};
use crate::scene::{AoTechnique, PcfKernel, ShadowTechnique};

/// One run: the device, the settings, and a row per mode (the unlit baseline and every model)
/// per case.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TimingReport {
    /// `describe_adapter`, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)".
    pub adapter: String,
    pub backend: String,
    /// "release" or "debug": the build that measured.
    pub build: String,
    /// "off" or "4x": the scene pass's samples per pixel.
    pub msaa: String,
    /// Whether the GPU times are measured (timestamp queries), and if not, why.
    pub gpu_time: Support,
    /// Whether the invocation counts are measured (pipeline statistics), and if not, why.
    pub pipeline_statistics: Support,
    pub warmup_frames: u32,
    /// Measured frames per mode and case (in each block, where `repeat` is given).
    pub measured_frames: u32,
    /// `shadelab bench --repeat`: the measured frames were taken this many times, in blocks
    /// (see [`super::Blocks`]); the window's Measure cuts its frames into blocks of its own.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub repeat: Option<u32>,
    /// The renderer's CPU time per frame (prepare + encode) for the default scene, median ms
    /// (the bench measures it; the window does not).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub default_scene_cpu_ms: Option<f64>,
    /// GPU objects the renderer created during measured frames; 0 unless something is wrong.
    pub objects_created_while_measuring: u64,
    pub rows: Vec<TimingRow>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Support {
    pub supported: bool,
    /// What measures it, or "not supported by <adapter>".
    pub note: String,
}

/// One mode in one case. `None` where the device cannot measure it, never zero.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TimingRow {
    /// The case's index; the rows of one case share it.
    pub case: usize,
    pub scene: String,
    pub vertices: u64,
    pub triangles: u64,
    pub width: u32,
    pub height: u32,
    pub lights: usize,
    /// Written as the mode's kebab-case name, or "unlit-baseline".
    #[serde(rename = "model", serialize_with = "mode_name")]
    pub mode: DrawMode,
    /// `generic`, `constants` or `overrides`: see [`Specialisation`].
    #[serde(serialize_with = "specialisation_name")]
    pub pipelines: Specialisation,
    /// Measured frames that produced a GPU measurement.
    pub frames: usize,
    /// Every GPU span the frames recorded, in recording order: the scene pass
    /// ([`SCENE_SPAN`]), the shadow maps' depth passes, SSAO's passes, whatever else is timed.
    /// Written by name in three groups: `gpu_ms` (median), `gpu_ms_p95` and `passes` (in CSV
    /// `gpu_ms.scene`, `gpu_ms_p95.scene`, `passes.scene`, …); a span that did not run is
    /// absent (an empty CSV field), never zero.
    #[serde(flatten, serialize_with = "span_groups")]
    pub spans: Vec<SpanSummary>,
    pub wall_ms_median: f64,
    pub wall_ms_p95: f64,
    pub cpu_ms_median: f64,
    pub cpu_ms_p95: f64,
    /// The whole frame on the CPU clock (prepare + encode, then submit to completion), median.
    pub frame_ms_median: f64,
    pub vertex_invocations: Option<u64>,
    pub clipper_invocations: Option<u64>,
    pub clipper_primitives_out: Option<u64>,
    pub fragment_invocations: Option<u64>,
    /// The scene span's GPU time over the unlit baseline's in the same case: measured in
    /// blocks, the median of the blocks' ratios (see [`super::Blocks`]), else the ratio of
    /// the medians.
    pub ratio_to_unlit: Option<f64>,
    /// Its interval, the block count and the process's CPU time per frame.
    #[serde(flatten)]
    pub robust: Robust,
    /// The case's shadows: "off" or "map".
    pub shadow_technique: ShadowTechnique,
    /// The maps' side in texels and the PCF kernel ("hard", "3x3", "5x5", "poisson"); `None`
    /// when shadows are off.
    pub shadow_resolution: Option<u32>,
    pub shadow_kernel: Option<PcfKernel>,
    /// The case's ambient occlusion: "off" or "ssao".
    pub ao_technique: AoTechnique,
}

/// One GPU span of a row: its passes' summed time over the row's frames.
#[derive(Clone, Debug, PartialEq)]
pub struct SpanSummary {
    pub name: &'static str,
    /// Median and p95 ms; `None` where the device has no timestamps (or the span's passes
    /// never fitted in a frame's timed passes).
    pub gpu_ms_median: Option<f64>,
    pub gpu_ms_p95: Option<f64>,
    /// Passes per frame (e.g. a shadow depth pass per map layer), the median over the frames.
    pub passes: u32,
}

/// A row's spans as `{"gpu_ms": {name: median, …}, "gpu_ms_p95": {…}, "passes": {…}}`, in the
/// spans' order; flattened into the row.
fn span_groups<S: Serializer>(spans: &[SpanSummary], serializer: S) -> Result<S::Ok, S::Error> {
    /// One value of every span, keyed by the span's name.
    struct ByName<'a, T>(&'a [SpanSummary], fn(&SpanSummary) -> T);
    impl<T: Serialize> Serialize for ByName<'_, T> {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            let mut map = serializer.serialize_map(Some(self.0.len()))?;
            for span in self.0 {
                map.serialize_entry(span.name, &(self.1)(span))?;
            }
            map.end()
        }
    }
    let mut map = serializer.serialize_map(Some(3))?;
    map.serialize_entry("gpu_ms", &ByName(spans, |s| s.gpu_ms_median))?;
    map.serialize_entry("gpu_ms_p95", &ByName(spans, |s| s.gpu_ms_p95))?;
    map.serialize_entry("passes", &ByName(spans, |s| s.passes))?;
    map.end()
}

impl SpanSummary {
    /// "shadow 1.250 ms (7 passes)": its median, or "n/a" where not timed.
    pub fn label(&self) -> String {
        let time = self
            .gpu_ms_median
            .map_or_else(|| "n/a".to_owned(), |ms| format!("{} ms", format_ms(ms)));
        let plural = if self.passes == 1 { "" } else { "es" };
        format!("{} {time} ({} pass{plural})", self.name, self.passes)
    }
}

fn mode_name<S: Serializer>(mode: &DrawMode, serializer: S) -> Result<S::Ok, S::Error> {
    serializer.serialize_str(mode.name())
}

fn specialisation_name<S: Serializer>(
    s: &Specialisation,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    serializer.serialize_str(s.name())
}

impl TimingRow {
    /// The row of `mode` in `case`, from its samples. The ratio to the baseline is filled in
    /// by [`TimingReport::new`], once the case's baseline row exists.
    pub fn new(case: &CaseInfo, mode: DrawMode, samples: &Samples) -> Self {
        let count = |f: fn(&PipelineCounts) -> u64| median_count(samples.counts.iter().map(f));
        let maps = case.lighting.shadows == ShadowTechnique::Map;
        let frame_ms: Vec<f64> = samples
            .cpu_ms
            .iter()
            .zip(&samples.wall_ms)
            .map(|(cpu, wall)| cpu + wall)
            .collect();
        Self {
            case: case.index,
            scene: case.scene.clone(),
            vertices: case.vertices,
            triangles: case.triangles,
            width: case.width,
            height: case.height,
            lights: case.lights,
            mode,
            pipelines: case.pipelines,
            frames: samples.measured_frames(),
            spans: samples
                .spans
                .iter()
                .map(|span| SpanSummary {
                    name: span.name,
                    gpu_ms_median: median(&span.ms),
                    gpu_ms_p95: percentile(&span.ms, 95.0),
                    passes: median_count(span.passes.iter().map(|&n| u64::from(n)))
                        .map_or(0, |n| n as u32),
                })
                .collect(),
            // The CPU clocks measure every frame: these exist whenever a frame ran.
            wall_ms_median: median(&samples.wall_ms).unwrap_or(0.0),
            wall_ms_p95: percentile(&samples.wall_ms, 95.0).unwrap_or(0.0),
            cpu_ms_median: median(&samples.cpu_ms).unwrap_or(0.0),
            cpu_ms_p95: percentile(&samples.cpu_ms, 95.0).unwrap_or(0.0),
            frame_ms_median: median(&frame_ms).unwrap_or(0.0),
            vertex_invocations: count(|c| c.vertex_invocations),
            clipper_invocations: count(|c| c.clipper_invocations),
            clipper_primitives_out: count(|c| c.clipper_primitives_out),
            fragment_invocations: count(|c| c.fragment_invocations),
            ratio_to_unlit: None,
            robust: Robust::default(),
            shadow_technique: case.lighting.shadows,
            shadow_resolution: maps.then_some(case.lighting.shadow_resolution),
            shadow_kernel: maps.then_some(case.lighting.shadow_kernel),
            ao_technique: case.lighting.ao,
        }
    }

    /// This row with its ratio and robust figures from `blocks` (it is mode `mode` there,
    /// the floor mode `floor`).
    pub fn with_blocks(mut self, blocks: &Blocks, mode: usize, floor: usize) -> Self {
        (self.ratio_to_unlit, self.robust) = blocks.robust(mode, floor);
        self
    }

    /// The span called `name`, if the row's frames recorded it.
    pub fn span(&self, name: &str) -> Option<&SpanSummary> {
        self.spans.iter().find(|s| s.name == name)
    }

    /// The scene pass's median GPU ms: what models are compared by.
    pub fn scene_ms_median(&self) -> Option<f64> {
        self.span(SCENE_SPAN).and_then(|s| s.gpu_ms_median)
    }

    /// The scene pass's p95 GPU ms.
    pub fn scene_ms_p95(&self) -> Option<f64> {
        self.span(SCENE_SPAN).and_then(|s| s.gpu_ms_p95)
    }
}

impl TimingReport {
    /// The report of a run on `renderer`'s device. Each row's ratio to the unlit baseline of
    /// its case is computed here, so every producer computes it the same way.
    pub fn new(
        renderer: &Renderer,
        msaa: Msaa,
        warmup_frames: u32,
        measured_frames: u32,
        mut rows: Vec<TimingRow>,
    ) -> Self {
        let support = renderer.measurement_support();
        let note = |supported: bool, what: &str| Support {
            supported,
            note: if supported {
                what.to_owned()
            } else {
                format!("not supported by {}", support.adapter)
            },
        };
        set_ratios_to_unlit(&mut rows);
        Self {
            adapter: support.adapter.clone(),
            backend: format!("{:?}", renderer.device().adapter_info().backend),
            build: if cfg!(debug_assertions) {
                "debug"
            } else {
                "release"
            }
            .into(),
            msaa: msaa_name(msaa).into(),
            gpu_time: note(
                support.timestamps,
                "timestamp queries: each pass by name (scene, and the shadow-map and AO passes \
                 on their own)",
            ),
            pipeline_statistics: note(
                support.pipeline_statistics,
                "scene-pass pipeline statistics",
            ),
            warmup_frames,
            measured_frames,
            repeat: None,
            default_scene_cpu_ms: None,
            objects_created_while_measuring: 0,
            rows,
        }
    }

    /// Every span any row recorded, in recording order (see [`super::merge_in_order`]).
    pub fn span_names(&self) -> Vec<&'static str> {
        let mut names = Vec::new();
        for row in &self.rows {
            super::merge_in_order(&mut names, row.spans.iter().map(|s| s.name));
        }
        names
    }

    pub fn to_json(&self) -> String {
        // A struct of strings, numbers and options always serialises.
        serde_json::to_string_pretty(self).unwrap_or_default() + "\n"
    }
}

/// Each row's scene-pass GPU median over its case's unlit baseline's; `None` where either is
/// missing or the baseline measured zero. A row measured in blocks keeps its block ratio.
fn set_ratios_to_unlit(rows: &mut [TimingRow]) {
    let baselines: Vec<(usize, f64)> = rows
        .iter()
        .filter(|r| r.mode == DrawMode::UnlitBaseline)
        .filter_map(|r| r.scene_ms_median().map(|ms| (r.case, ms)))
        .filter(|&(_, ms)| ms > 0.0)
        .collect();
    for row in rows.iter_mut().filter(|r| r.robust.blocks == 0) {
        let baseline = baselines
            .iter()
            .find(|(case, _)| *case == row.case)
            .map(|&(_, ms)| ms);
        row.ratio_to_unlit = baseline.and_then(|b| row.scene_ms_median().map(|ms| ms / b));
    }
}

/// "off" or "4x", as reports and the window write MSAA.
pub fn msaa_name(msaa: Msaa) -> &'static str {
    match msaa {
        Msaa::Off => "off",
        Msaa::X4 => "4x",
    }
}

/// Milliseconds with three decimals below 10 ms, two below 100, else one.
pub fn format_ms(v: f64) -> String {
    if v < 10.0 {
        format!("{v:.3}")
    } else if v < 100.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.1}")
    }
}

/// Rows and reports for the tests of the CSV, the bench table and the windows.
#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::measure::SpanSamples;
    use crate::shading::ShadingModel;

    pub(crate) fn case() -> CaseInfo {
        CaseInfo {
            index: 0,
            scene: "sphere 8×8".into(),
            vertices: 81,
            triangles: 112,
            width: 64,
            height: 32,
            lights: 1,
            pipelines: Specialisation::Constants,
            lighting: CaseLighting::default(),
        }
    }

    /// Three frames whose scene pass took `gpu` ms (none: not timed).
    pub(crate) fn samples(gpu: &[f64]) -> Samples {
        Samples {
            wall_ms: vec![2.0, 1.0, 1.5],
            cpu_ms: vec![0.01, 0.02, 0.01],
            spans: vec![SpanSamples::new(SCENE_SPAN, gpu, &[1, 1, 1])],
            ..Samples::default()
        }
    }

    pub(crate) fn report() -> TimingReport {
        let mut phong = TimingRow::new(&case(), ShadingModel::Phong.into(), &samples(&[]));
        phong.vertex_invocations = Some(79);
        TimingReport {
            adapter: "Test, \"quoted\" (Vulkan)".into(),
            backend: "Vulkan".into(),
            build: "debug".into(),
            msaa: "off".into(),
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
            repeat: None,
            default_scene_cpu_ms: Some(0.1),
            objects_created_while_measuring: 0,
            rows: vec![
                TimingRow::new(&case(), DrawMode::UnlitBaseline, &samples(&[0.5, 0.4, 0.6])),
                phong,
            ],
        }
    }

    #[test]
    fn a_row_holds_the_medians_and_p95_of_its_samples() {
        let row = TimingRow::new(&case(), DrawMode::UnlitBaseline, &samples(&[0.5, 0.4, 0.6]));
        assert_eq!(row.scene_ms_median(), Some(0.5));
        assert_eq!(row.scene_ms_p95(), Some(0.6));
        assert_eq!(row.wall_ms_median, 1.5);
        assert_eq!(row.wall_ms_p95, 2.0);
        assert_eq!(row.frames, 3);
        assert_eq!(row.vertex_invocations, None, "no counts: not measured");
    }

    #[test]
    fn ratios_are_to_the_baseline_of_the_same_case() {
        let other = CaseInfo { index: 1, ..case() };
        let mut rows = vec![
            TimingRow::new(&case(), DrawMode::UnlitBaseline, &samples(&[0.5])),
            TimingRow::new(&case(), ShadingModel::Phong.into(), &samples(&[2.0])),
            TimingRow::new(&other, DrawMode::UnlitBaseline, &samples(&[4.0])),
            TimingRow::new(&other, ShadingModel::Phong.into(), &samples(&[2.0])),
            TimingRow::new(&other, ShadingModel::Flat.into(), &samples(&[])),
        ];
        set_ratios_to_unlit(&mut rows);
        let ratios: Vec<Option<f64>> = rows.iter().map(|r| r.ratio_to_unlit).collect();
        assert_eq!(ratios, [Some(1.0), Some(4.0), Some(1.0), Some(0.5), None]);
    }

    #[test]
    fn json_names_the_model_and_writes_unmeasured_values_as_null() {
        let value: serde_json::Value =
            serde_json::from_str(&report().to_json()).expect("valid JSON");
        assert_eq!(value["adapter"], "Test, \"quoted\" (Vulkan)");
        assert_eq!(value["msaa"], "off");
        assert_eq!(value["default_scene_cpu_ms"], 0.1);
        let rows = value["rows"].as_array().expect("rows");
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0]["model"], "unlit-baseline");
        assert_eq!(rows[1]["model"], "phong");
        assert_eq!(rows[0]["gpu_ms"]["scene"], 0.5);
        assert_eq!(rows[0]["gpu_ms_p95"]["scene"], 0.6);
        assert_eq!(rows[0]["passes"]["scene"], 1);
        assert!(rows[1]["gpu_ms"]["scene"].is_null());
        assert!(rows[1]["fragment_invocations"].is_null());
        // No shadow or AO pass ran: no span, so no time, never 0.
        assert_eq!(rows[0]["shadow_technique"], "off");
        assert!(rows[0]["shadow_resolution"].is_null());
        assert!(rows[0]["gpu_ms"].get("shadow").is_none());
        assert!(rows[0]["gpu_ms"].get("ssao").is_none());
        assert_eq!(rows[1]["vertex_invocations"], 79);
        let mut without = report();
        without.default_scene_cpu_ms = None;
        let value: serde_json::Value =
            serde_json::from_str(&without.to_json()).expect("valid JSON");
        assert!(value.get("default_scene_cpu_ms").is_none(), "{value}");
    }

    pub(crate) fn shadowed_case() -> CaseInfo {
        CaseInfo {
            lighting: CaseLighting {
                shadows: ShadowTechnique::Map,
                shadow_resolution: 2048,
                shadow_kernel: PcfKernel::Box5,
                ao: AoTechnique::Ssao,
            },
            ..case()
        }
    }

    /// Frames that drew 8 shadow passes and SSAO's 3 before the scene pass.
    pub(crate) fn shadowed_samples() -> Samples {
        Samples {
            spans: vec![
                SpanSamples::new("shadow", &[1.2, 1.0, 1.1], &[8, 8, 8]),
                SpanSamples::new("ssao", &[0.5, 0.7, 0.6], &[3, 3, 3]),
                SpanSamples::new(SCENE_SPAN, &[2.0, 2.0, 2.0], &[1, 1, 1]),
            ],
            ..samples(&[])
        }
    }

    #[test]
    fn rows_hold_every_span_and_the_settings_of_their_case() {
        let row = TimingRow::new(
            &shadowed_case(),
            ShadingModel::Phong.into(),
            &shadowed_samples(),
        );
        let spans: Vec<(&str, Option<f64>, Option<f64>, u32)> = row
            .spans
            .iter()
            .map(|s| (s.name, s.gpu_ms_median, s.gpu_ms_p95, s.passes))
            .collect();
        assert_eq!(
            spans,
            [
                ("shadow", Some(1.1), Some(1.2), 8),
                ("ssao", Some(0.6), Some(0.7), 3),
                ("scene", Some(2.0), Some(2.0), 1)
            ]
        );
        assert_eq!(row.shadow_resolution, Some(2048));
        assert_eq!(row.shadow_kernel, Some(PcfKernel::Box5));
        // Passes counted, no timestamps (a device without them): a count, no times.
        let untimed = Samples {
            spans: vec![SpanSamples::new("shadow", &[], &[8, 8])],
            ..samples(&[])
        };
        let row = TimingRow::new(&shadowed_case(), ShadingModel::Phong.into(), &untimed);
        let shadow = row.span("shadow").expect("the shadow span");
        assert_eq!((shadow.passes, shadow.gpu_ms_median), (8, None));
        assert_eq!(shadow.label(), "shadow n/a (8 passes)");
        // Shadows off: no resolution or kernel to report, and no shadow span.
        let row = TimingRow::new(&case(), DrawMode::UnlitBaseline, &samples(&[0.5]));
        assert!(row.span("shadow").is_none());
        assert_eq!((row.shadow_resolution, row.shadow_kernel), (None, None));

        let mut report = report();
        report.rows = vec![TimingRow::new(
            &shadowed_case(),
            ShadingModel::Phong.into(),
            &shadowed_samples(),
        )];
        let value: serde_json::Value = serde_json::from_str(&report.to_json()).expect("valid JSON");
        let row = &value["rows"][0];
        assert_eq!(row["shadow_technique"], "map");
        assert_eq!(row["shadow_resolution"], 2048);
        assert_eq!(row["shadow_kernel"], "5x5");
        assert_eq!(row["ao_technique"], "ssao");
        assert_eq!(row["passes"]["shadow"], 8);
        assert_eq!(row["gpu_ms"]["shadow"], 1.1);
        assert_eq!(row["gpu_ms"]["ssao"], 0.6);
        assert_eq!(row["passes"]["ssao"], 3);
        assert_eq!(report.span_names(), ["shadow", "ssao", "scene"]);
    }

    #[test]
    fn milliseconds_keep_three_significant_places() {
        assert_eq!(format_ms(1.23456), "1.235");
        assert_eq!(format_ms(12.3456), "12.35");
        assert_eq!(format_ms(123.456), "123.5");
    }
}
