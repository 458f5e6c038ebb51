//! `bench --case radiosity`: what one progressive-refinement shot costs against the patch
//! count, hemicube against ray cast, on the Cornell box with every object's
//! `patch_subdivision` scaled. A shot is O(n) in the patches (one form factor per patch, then
//! the update), so its time over n should stay flat; a full solution needs O(n) shots as well.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use super::progress::Progress;
use crate::measure::{RadiosityReport, RadiosityRow, ShotSamples, Support, format_ms as ms};
use crate::radiosity::{FormFactors, PatchMesh, RaycastFormFactors, Solver};
use crate::render::{GpuContext, HemicubeFormFactors};
use crate::scene::{FormFactorMethod, PATCH_SUBDIVISION, Scene, parse_scene};

/// assets/scenes/cornell-box.ron, built in so the bench runs anywhere.
const CORNELL: &str = include_str!("../../../assets/scenes/cornell-box.ron");
const SCENE_NAME: &str = "cornell-box.ron";

/// What every object's `patch_subdivision` is multiplied by: 229 to 14,656 patches.
pub const SCALES: [f32; 4] = [0.5, 1.0, 2.0, 4.0];
pub const QUICK_SCALES: [f32; 2] = [0.5, 1.0];
pub const SHOTS: u32 = 10;
pub const WARMUP: u32 = 2;
pub const QUICK_SHOTS: u32 = 3;
pub const QUICK_WARMUP: u32 = 1;

/// The Cornell box with every object's patch subdivision times `scale` (rounded, at least 1).
pub fn scaled_scene(scale: f32) -> Scene {
    #[allow(clippy::expect_used)]
    let mut scene = parse_scene(CORNELL, Path::new("assets/scenes/cornell-box.ron"))
        .expect("assets/scenes/cornell-box.ron is built in and tested");
    for object in &mut scene.objects {
        let scaled = (object.patch_subdivision as f32 * scale).round() as u32;
        object.patch_subdivision =
            scaled.clamp(*PATCH_SUBDIVISION.start(), *PATCH_SUBDIVISION.end());
    }
    scene
}

/// A form-factor source with what the bench reads from it besides the factors.
enum Source {
    // Boxed: the hemicube holds its GPU objects inline.
    Hemicube(Box<HemicubeFormFactors>),
    Raycast(RaycastFormFactors),
}

impl Source {
    fn factors(&mut self) -> &mut dyn FormFactors {
        match self {
            Source::Hemicube(s) => s.as_mut(),
            Source::Raycast(s) => s,
        }
    }

    fn gpu_ms(&self) -> Option<f64> {
        match self {
            Source::Hemicube(s) => s.last_gpu_time().map(|t| t.as_secs_f64() * 1e3),
            Source::Raycast(_) => None,
        }
    }
}

/// Every scale × both methods: `warmup` shots, then `shots` timed ones, from the solution's
/// start (the lamp's patches shoot first, as in every solution).
pub fn measure(
    gpu: &GpuContext,
    scales: &[f32],
    warmup: u32,
    shots: u32,
) -> anyhow::Result<RadiosityReport> {
    let scenes: Vec<(f32, Scene, Arc<PatchMesh>)> = scales
        .iter()
        .map(|&scale| {
            let scene = scaled_scene(scale);
            let mesh = PatchMesh::from_scene(&scene)?;
            Ok((scale, scene, Arc::new(mesh)))
        })
        .collect::<Result<_, crate::radiosity::RadiosityError>>()?;
    // The ray caster's shot costs about as much per patch as the hemicube's on a software
    // adapter; weigh each case by its patches.
    let weights = scenes
        .iter()
        .flat_map(|(_, _, m)| [m.patches.len() as f64; 2])
        .collect();
    let mut progress = Progress::new(weights);
    let mut rows = Vec::new();
    for (scale, scene, mesh) in &scenes {
        let names: Vec<String> = scene.objects.iter().map(|o| o.name.clone()).collect();
        let settings = &scene.settings.radiosity;
        for method in FormFactorMethod::ALL {
            let index = rows.len();
            let patches = mesh.patches.len();
            progress.step(
                index,
                &format!(
                    "{SCENE_NAME} ×{scale} ({patches} patches), {}",
                    method.label()
                ),
            );
            let mut solver = Solver::new(mesh.clone(), &names)?;
            let start = Instant::now();
            let mut source = match method {
                FormFactorMethod::Hemicube => Source::Hemicube(Box::new(HemicubeFormFactors::new(
                    &gpu.device,
                    &gpu.queue,
                    mesh.clone(),
                    settings.hemicube_resolution,
                )?)),
                FormFactorMethod::Raycast => Source::Raycast(RaycastFormFactors::new(
                    mesh.clone(),
                    settings.raycast_samples,
                )),
            };
            let setup_ms = start.elapsed().as_secs_f64() * 1e3;
            for _ in 0..warmup {
                solver.step(source.factors())?;
            }
            let mut samples = ShotSamples::default();
            for _ in 0..shots {
                let start = Instant::now();
                if solver.step(source.factors())?.is_none() {
                    break;
                }
                samples.wall_ms.push(start.elapsed().as_secs_f64() * 1e3);
                samples.gpu_ms.extend(source.gpu_ms());
            }
            let mut row = RadiosityRow {
                case: index,
                scene: SCENE_NAME.into(),
                patch_scale: *scale,
                patches,
                vertices: mesh.vertices.len(),
                method,
                hemicube_resolution: (method == FormFactorMethod::Hemicube)
                    .then_some(settings.hemicube_resolution),
                raycast_samples: (method == FormFactorMethod::Raycast)
                    .then_some(settings.raycast_samples),
                setup_ms,
                shots: 0,
                shot_ms_median: None,
                shot_ms_p95: None,
                shot_gpu_ms_median: None,
                shot_gpu_ms_p95: None,
                unshot_fraction: solver.unshot_fraction(),
            };
            samples.fill(&mut row);
            rows.push(row);
        }
    }
    progress.finish();
    let info = gpu.device.adapter_info();
    let adapter = crate::render::describe_adapter(&info);
    let timed = rows.iter().any(|r| r.shot_gpu_ms_median.is_some());
    Ok(RadiosityReport {
        gpu_time: Support {
            supported: timed,
            note: if timed {
                "timestamp queries around the hemicube's five faces".into()
            } else {
                format!("not supported by {adapter}")
            },
        },
        adapter,
        backend: format!("{:?}", info.backend),
        build: if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        }
        .into(),
        warmup_shots: warmup,
        measured_shots: shots,
        rows,
    })
}

/// The table for people: a line per case, with the wall time per shot over the patch count
/// (flat when a shot is O(n)).
pub fn to_table(report: &RadiosityReport) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "shadelab bench --case radiosity on {} (backend {}), {} build",
        report.adapter, report.backend, report.build
    );
    let _ = writeln!(
        out,
        "{} warm-up + {} measured shots per case from the start of a solution; times in ms, \
         median (p95)",
        report.warmup_shots, report.measured_shots
    );
    let _ = writeln!(out, "Hemicube GPU time: {}.", report.gpu_time.note);
    out.push('\n');
    let header = [
        "scene",
        "×subdiv",
        "patches",
        "method",
        "setup ms",
        "shot wall ms",
        "µs/patch",
        "shot GPU ms",
        "unshot",
    ];
    let na = || "n/a".to_string();
    let pair = |m: Option<f64>, p: Option<f64>| match (m, p) {
        (Some(m), Some(p)) => format!("{} ({})", ms(m), ms(p)),
        _ => na(),
    };
    let mut rows = vec![header.map(str::to_owned).to_vec()];
    for r in &report.rows {
        let setting = match (r.hemicube_resolution, r.raycast_samples) {
            (Some(res), _) => format!("hemicube {res}"),
            (_, Some(n)) => format!("raycast {n} rays"),
            _ => r.method.name().to_owned(),
        };
        rows.push(vec![
            r.scene.clone(),
            format!("{}", r.patch_scale),
            r.patches.to_string(),
            setting,
            ms(r.setup_ms),
            pair(r.shot_ms_median, r.shot_ms_p95),
            r.shot_ms_median
                .map_or_else(na, |m| format!("{:.2}", m * 1e3 / r.patches as f64)),
            pair(r.shot_gpu_ms_median, r.shot_gpu_ms_p95),
            format!("{:.1}%", r.unshot_fraction * 100.0),
        ]);
    }
    let widths: Vec<usize> = (0..header.len())
        .map(|c| rows.iter().map(|r| r[c].chars().count()).max().unwrap_or(0))
        .collect();
    for row in &rows {
        let mut line = String::new();
        for (c, cell) in row.iter().enumerate() {
            let pad = " ".repeat(widths[c] - cell.chars().count());
            // Text columns left-aligned, numbers right-aligned.
            if c == 0 || c == 3 {
                let _ = write!(line, "{cell}{pad}  ");
            } else {
                let _ = write!(line, "{pad}{cell}  ");
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scales_give_growing_patch_counts_within_the_limits() {
        let counts: Vec<usize> = SCALES
            .iter()
            .map(|&s| {
                PatchMesh::from_scene(&scaled_scene(s))
                    .map(|m| m.patches.len())
                    .unwrap_or(0)
            })
            .collect();
        assert!(counts.windows(2).all(|w| w[0] < w[1]), "{counts:?}");
        // ×1 is the scene as it ships; ×4 has 16 times its patches, give or take the rounding
        // of the lamp's and blocks' subdivisions.
        let shipped = PatchMesh::from_scene(&scaled_scene(1.0)).map(|m| m.patches.len());
        assert_eq!(Ok(counts[1]), shipped);
        assert!(counts[3] > 15 * counts[1], "{counts:?}");
        assert!(counts[3] <= crate::radiosity::MAX_PATCHES);
        assert!(QUICK_SCALES.iter().all(|s| SCALES.contains(s)));
    }
}
