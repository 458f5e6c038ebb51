//! What a radiosity shot costs: one row per patch count and form-factor method, as CSV or
//! JSON (the CSV is in `csv.rs`). A shot is not a frame, so these rows have their own columns;
//! they follow the timing report's conventions (cases numbered from 0, a value that was not
//! measured an empty field or null, never zero, the adapter last).

use serde::Serialize;

use super::Support;
use super::stats::{median, percentile};
use crate::scene::FormFactorMethod;

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RadiosityReport {
    pub adapter: String,
    pub backend: String,
    /// "release" or "debug".
    pub build: String,
    /// Whether the hemicube's GPU time per shot is measured (timestamp queries), and if not, why.
    pub gpu_time: Support,
    /// Unmeasured shots before the measured ones, per case.
    pub warmup_shots: u32,
    pub measured_shots: u32,
    pub rows: Vec<RadiosityRow>,
}

/// One patch count, one method: the shots of one solution from its start.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RadiosityRow {
    pub case: usize,
    pub scene: String,
    /// What every object's `patch_subdivision` was multiplied by.
    pub patch_scale: f32,
    pub patches: usize,
    /// Vertices of the patch mesh: the rows `--save-solution` writes.
    pub vertices: usize,
    #[serde(serialize_with = "method_name")]
    pub method: FormFactorMethod,
    /// The hemicube's face side in pixels; `None` for the ray caster.
    pub hemicube_resolution: Option<u32>,
    /// Rays per receiving patch; `None` for the hemicube.
    pub raycast_samples: Option<u32>,
    /// Building the source (BVH, or GPU buffers and pipelines), ms.
    pub setup_ms: f64,
    /// Measured shots (fewer than asked for when nothing was left to shoot).
    pub shots: usize,
    /// Wall time of a whole step (form factors, then the O(n) update), ms.
    pub shot_ms_median: Option<f64>,
    pub shot_ms_p95: Option<f64>,
    /// The hemicube's GPU time per shot, ms; `None` for the ray caster or without timestamps.
    pub shot_gpu_ms_median: Option<f64>,
    pub shot_gpu_ms_p95: Option<f64>,
    /// The unshot power after the last shot, as a fraction of the power emitted.
    pub unshot_fraction: f32,
}

fn method_name<S: serde::Serializer>(m: &FormFactorMethod, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(m.name())
}

/// The samples of one case, in ms.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShotSamples {
    pub wall_ms: Vec<f64>,
    pub gpu_ms: Vec<f64>,
}

impl ShotSamples {
    /// Fills a row's statistics from the samples.
    pub fn fill(&self, row: &mut RadiosityRow) {
        row.shots = self.wall_ms.len();
        row.shot_ms_median = median(&self.wall_ms);
        row.shot_ms_p95 = percentile(&self.wall_ms, 95.0);
        row.shot_gpu_ms_median = median(&self.gpu_ms);
        row.shot_gpu_ms_p95 = percentile(&self.gpu_ms, 95.0);
    }
}

impl RadiosityReport {
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default() + "\n"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(method: FormFactorMethod) -> RadiosityRow {
        RadiosityRow {
            case: 0,
            scene: "cornell-box.ron".into(),
            patch_scale: 0.5,
            patches: 229,
            vertices: 300,
            method,
            hemicube_resolution: (method == FormFactorMethod::Hemicube).then_some(256),
            raycast_samples: (method == FormFactorMethod::Raycast).then_some(16),
            setup_ms: 12.0,
            shots: 0,
            shot_ms_median: None,
            shot_ms_p95: None,
            shot_gpu_ms_median: None,
            shot_gpu_ms_p95: None,
            unshot_fraction: 0.5,
        }
    }

    #[test]
    fn unmeasured_values_are_empty_fields_and_null_never_zero() {
        let mut hemicube = row(FormFactorMethod::Hemicube);
        ShotSamples {
            wall_ms: vec![3.0, 1.0, 2.0],
            gpu_ms: vec![0.5, 0.7, 0.6],
        }
        .fill(&mut hemicube);
        let mut raycast = row(FormFactorMethod::Raycast);
        ShotSamples {
            wall_ms: vec![4.0],
            gpu_ms: vec![],
        }
        .fill(&mut raycast);
        let report = RadiosityReport {
            adapter: "Test, GPU".into(),
            backend: "Vulkan".into(),
            build: "release".into(),
            gpu_time: Support {
                supported: true,
                note: "timestamps".into(),
            },
            warmup_shots: 1,
            measured_shots: 3,
            rows: vec![hemicube, raycast],
        };
        let csv = report.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3);
        assert_eq!(
            lines[0],
            "case,scene,patch_scale,patches,vertices,method,hemicube_resolution,raycast_samples,\
             setup_ms,shots,shot_ms_median,shot_ms_p95,shot_gpu_ms_median,shot_gpu_ms_p95,\
             unshot_fraction,adapter"
        );
        assert_eq!(
            lines[1],
            "0,cornell-box.ron,0.5,229,300,hemicube,256,,12,3,2,3,0.6,0.7,0.5,\"Test, GPU\""
        );
        assert_eq!(
            lines[2],
            "0,cornell-box.ron,0.5,229,300,raycast,,16,12,1,4,4,,,0.5,\"Test, GPU\""
        );
        let value: serde_json::Value = serde_json::from_str(&report.to_json()).expect("JSON");
        assert_eq!(value["rows"][0]["method"], "hemicube");
        assert_eq!(value["rows"][0]["shot_gpu_ms_median"], 0.6);
        assert!(value["rows"][1]["shot_gpu_ms_median"].is_null());
        assert!(value["rows"][1]["hemicube_resolution"].is_null());
    }
}
