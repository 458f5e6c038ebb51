//! A timing run's result: one row per mode and case, what the device could measure, and the
//! run's settings; written as CSV or JSON. `shadelab bench` and the window's Measure window
//! both produce a [`TimingReport`], so their files have the same columns.

use serde::{Serialize, Serializer};

use super::Samples;
use super::stats::{median, median_count, percentile};
use crate::render::{DrawMode, Msaa, PipelineCounts, Renderer, Specialisation};
use crate::scene::{AoTechnique, MeshKind, PcfKernel, RenderSettings, Scene, ShadowTechnique};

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
    pub measured_frames: u32,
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

/// What was measured: one scene at one size.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseInfo {
    /// Cases are numbered from 0 in the order they were measured.
    pub index: usize,
    /// The mesh (e.g. "sphere 128×128") or the scene's name.
    pub scene: String,
    /// Vertices and triangles of the scene's objects (indexed meshes).
    pub vertices: u64,
    pub triangles: u64,
    pub width: u32,
    pub height: u32,
    pub lights: usize,
    /// Which pipelines drew: generic, or specialised for the scene's constants (and how).
    pub pipelines: Specialisation,
    /// How the scene's shadows and ambient occlusion were drawn.
    pub lighting: CaseLighting,
}

/// A case's shadow and AO settings, as its rows report them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CaseLighting {
    pub shadows: ShadowTechnique,
    /// The maps' side in texels.
    pub shadow_resolution: u32,
    pub shadow_kernel: PcfKernel,
    pub ao: AoTechnique,
}

impl CaseLighting {
    pub fn of(settings: &RenderSettings) -> Self {
        Self {
            shadows: settings.shadows.technique,
            shadow_resolution: settings.shadows.resolution,
            shadow_kernel: settings.shadows.kernel,
            ao: settings.ambient_occlusion.technique,
        }
    }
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
    /// The case's shadows: "off" or "map".
    pub shadow_technique: ShadowTechnique,
    /// The maps' side in texels and the PCF kernel ("hard", "3x3", "5x5", "poisson"); `None`
    /// when shadows are off.
    pub shadow_resolution: Option<u32>,
    pub shadow_kernel: Option<PcfKernel>,
    /// The case's ambient occlusion: "off" or "ssao".
    pub ao_technique: AoTechnique,
    /// Shadow-map depth passes per frame (one per directional or spot light, six per point
    /// light; 0 with shadows off); `None` when no frame's read-back came back.
    pub shadow_passes: Option<u32>,
    /// All of a frame's shadow-map depth passes together, median ms; `None` where there were
    /// none or the device has no timestamps.
    pub shadow_gpu_ms_median: Option<f64>,
    /// The AO passes (pre-pass to blur), median ms; `None` where AO did not run (AO is off, or
    /// the unlit baseline, which never runs it) or the device has no timestamps.
    pub ao_gpu_ms_median: Option<f64>,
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

impl CaseInfo {
    /// `scene` at `width`×`height`, its geometry counted from its meshes, drawn with
    /// `pipelines`.
    pub fn of(
        index: usize,
        name: &str,
        scene: &Scene,
        (width, height): (u32, u32),
        pipelines: Specialisation,
    ) -> Self {
        let (vertices, triangles) = scene
            .objects
            .iter()
            .map(|o| mesh_size(&o.mesh))
            .fold((0, 0), |(v, t), (ov, ot)| (v + ov, t + ot));
        Self {
            index,
            scene: name.to_owned(),
            vertices,
            triangles,
            width,
            height,
            lights: scene.lights.len(),
            pipelines,
            lighting: CaseLighting::of(&scene.settings),
        }
    }
}

/// A mesh's vertices and triangles as the renderer draws it (indexed).
pub fn mesh_size(mesh: &MeshKind) -> (u64, u64) {
    let generated = mesh.generate();
    (
        generated.vertices.len() as u64,
        generated.triangle_count() as u64,
    )
}

impl TimingRow {
    /// The row of `mode` in `case`, from its samples. The ratio to the baseline is filled in
    /// by [`TimingReport::new`], once the case's baseline row exists.
    pub fn new(case: &CaseInfo, mode: DrawMode, samples: &Samples) -> Self {
        let count = |f: fn(&PipelineCounts) -> u64| median_count(samples.counts.iter().map(f));
        let maps = case.lighting.shadows == ShadowTechnique::Map;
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
            gpu_ms_median: median(&samples.gpu_ms),
            gpu_ms_p95: percentile(&samples.gpu_ms, 95.0),
            // The CPU clocks measure every frame: these exist whenever a frame ran.
            wall_ms_median: median(&samples.wall_ms).unwrap_or(0.0),
            wall_ms_p95: percentile(&samples.wall_ms, 95.0).unwrap_or(0.0),
            cpu_ms_median: median(&samples.cpu_ms).unwrap_or(0.0),
            cpu_ms_p95: percentile(&samples.cpu_ms, 95.0).unwrap_or(0.0),
            vertex_invocations: count(|c| c.vertex_invocations),
            clipper_invocations: count(|c| c.clipper_invocations),
            clipper_primitives_out: count(|c| c.clipper_primitives_out),
            fragment_invocations: count(|c| c.fragment_invocations),
            ratio_to_unlit: None,
            shadow_technique: case.lighting.shadows,
            shadow_resolution: maps.then_some(case.lighting.shadow_resolution),
            shadow_kernel: maps.then_some(case.lighting.shadow_kernel),
            ao_technique: case.lighting.ao,
            shadow_passes: median_count(samples.shadow_passes.iter().map(|&n| u64::from(n)))
                .map(|n| n as u32),
            shadow_gpu_ms_median: median(&samples.shadow_ms),
            ao_gpu_ms_median: median(&samples.ao_ms),
        }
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
                "timestamp queries: scene pass; shadow-map and AO passes on their own",
            ),
            pipeline_statistics: note(
                support.pipeline_statistics,
                "scene-pass pipeline statistics",
            ),
            warmup_frames,
            measured_frames,
            default_scene_cpu_ms: None,
            objects_created_while_measuring: 0,
            rows,
        }
    }

    pub fn to_json(&self) -> String {
        // A struct of strings, numbers and options always serialises.
        serde_json::to_string_pretty(self).unwrap_or_default() + "\n"
    }
}

/// Each row's GPU median over its case's unlit baseline's; `None` where either is missing or
/// the baseline measured zero.
fn set_ratios_to_unlit(rows: &mut [TimingRow]) {
    let baselines: Vec<(usize, f64)> = rows
        .iter()
        .filter(|r| r.mode == DrawMode::UnlitBaseline)
        .filter_map(|r| r.gpu_ms_median.map(|ms| (r.case, ms)))
        .filter(|&(_, ms)| ms > 0.0)
        .collect();
    for row in rows {
        let baseline = baselines
            .iter()
            .find(|(case, _)| *case == row.case)
            .map(|&(_, ms)| ms);
        row.ratio_to_unlit = baseline.and_then(|b| row.gpu_ms_median.map(|ms| ms / b));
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::ShadingModel;

    fn case() -> CaseInfo {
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

    fn samples(gpu: &[f64]) -> Samples {
        Samples {
            gpu_ms: gpu.to_vec(),
            wall_ms: vec![2.0, 1.0, 1.5],
            cpu_ms: vec![0.01, 0.02, 0.01],
            ..Samples::default()
        }
    }

    fn report() -> TimingReport {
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
        assert_eq!(row.gpu_ms_median, Some(0.5));
        assert_eq!(row.gpu_ms_p95, Some(0.6));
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
    fn csv_has_a_header_and_a_line_per_row_with_quoted_text() {
        let csv = report().to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3);
        assert!(
            lines[0]
                .starts_with("case,scene,vertices,triangles,width,height,lights,model,pipelines,")
        );
        let header_fields = lines[0].split(',').count();
        assert_eq!(header_fields, 29);
        assert!(lines[0].ends_with(
            ",ratio_to_unlit,shadow_technique,shadow_resolution,shadow_kernel,ao_technique,\
             shadow_passes,shadow_gpu_ms_median,ao_gpu_ms_median,adapter"
        ));
        assert_eq!(
            lines[1],
            "0,sphere 8×8,81,112,64,32,1,unlit-baseline,constants,3,0.500,0.600,1.500,2.000,0.010,0.020,,,,,,off,,,off,,,,\"Test, \"\"quoted\"\" (Vulkan)\""
        );
        // Unmeasured values are empty fields, not zeros.
        assert!(lines[2].starts_with("0,sphere 8×8,81,112,64,32,1,phong,constants,0,,,1.500,"));
        assert!(lines[2].contains(",0.020,79,,,,,"), "{}", lines[2]);
        // The quoted adapter holds one comma: one more split than the header's fields.
        assert_eq!(lines[2].split(',').count(), header_fields + 1);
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
        assert_eq!(rows[0]["gpu_ms_median"], 0.5);
        assert!(rows[1]["gpu_ms_median"].is_null());
        assert!(rows[1]["fragment_invocations"].is_null());
        // No shadow or AO pass ran: no time, never 0.
        assert_eq!(rows[0]["shadow_technique"], "off");
        assert!(rows[0]["shadow_resolution"].is_null());
        assert!(rows[0]["shadow_gpu_ms_median"].is_null());
        assert!(rows[0]["ao_gpu_ms_median"].is_null());
        assert_eq!(rows[1]["vertex_invocations"], 79);
        let mut without = report();
        without.default_scene_cpu_ms = None;
        let value: serde_json::Value =
            serde_json::from_str(&without.to_json()).expect("valid JSON");
        assert!(value.get("default_scene_cpu_ms").is_none(), "{value}");
    }

    fn shadowed_case() -> CaseInfo {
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

    #[test]
    fn rows_hold_the_shadow_and_ao_passes_and_the_settings_of_their_case() {
        let measured = Samples {
            shadow_ms: vec![1.2, 1.0, 1.1],
            shadow_passes: vec![8, 8, 8],
            ao_ms: vec![0.5, 0.7, 0.6],
            ..samples(&[2.0, 2.0, 2.0])
        };
        let row = TimingRow::new(&shadowed_case(), ShadingModel::Phong.into(), &measured);
        assert_eq!(row.shadow_gpu_ms_median, Some(1.1));
        assert_eq!(row.shadow_passes, Some(8));
        assert_eq!(row.ao_gpu_ms_median, Some(0.6));
        assert_eq!(row.shadow_resolution, Some(2048));
        assert_eq!(row.shadow_kernel, Some(PcfKernel::Box5));
        // Passes counted, no timestamps (a device without them): a count, no times.
        let untimed = Samples {
            shadow_passes: vec![8, 8],
            ..samples(&[])
        };
        let row = TimingRow::new(&shadowed_case(), ShadingModel::Phong.into(), &untimed);
        assert_eq!(row.shadow_passes, Some(8));
        assert_eq!(row.shadow_gpu_ms_median, None);
        assert_eq!(row.ao_gpu_ms_median, None);
        // Shadows off: no resolution or kernel to report, and 0 passes where frames came back.
        let off = Samples {
            shadow_passes: vec![0, 0, 0],
            ..samples(&[0.5])
        };
        let row = TimingRow::new(&case(), DrawMode::UnlitBaseline, &off);
        assert_eq!(row.shadow_passes, Some(0));
        assert_eq!((row.shadow_resolution, row.shadow_kernel), (None, None));

        let mut report = report();
        report.rows = vec![TimingRow::new(
            &shadowed_case(),
            ShadingModel::Phong.into(),
            &measured,
        )];
        let csv = report.to_csv();
        let line = csv.lines().nth(1).unwrap_or_default();
        assert!(line.contains(",map,2048,5x5,ssao,8,1.100,0.600,"), "{line}");
        let value: serde_json::Value = serde_json::from_str(&report.to_json()).expect("valid JSON");
        let row = &value["rows"][0];
        assert_eq!(row["shadow_technique"], "map");
        assert_eq!(row["shadow_resolution"], 2048);
        assert_eq!(row["shadow_kernel"], "5x5");
        assert_eq!(row["ao_technique"], "ssao");
        assert_eq!(row["shadow_passes"], 8);
        assert_eq!(row["shadow_gpu_ms_median"], 1.1);
        assert_eq!(row["ao_gpu_ms_median"], 0.6);
    }

    #[test]
    fn milliseconds_keep_three_significant_places() {
        assert_eq!(format_ms(1.23456), "1.235");
        assert_eq!(format_ms(12.3456), "12.35");
        assert_eq!(format_ms(123.456), "123.5");
    }
}
