//! `shadelab bench`: what each shading model costs, measured headlessly with no vsync.
//!
//! A case is one scene at one size. In each case the unlit baseline and every model get warm-up
//! frames, then take turns for the measured frames; a frame is prepare + encode (timed on the
//! CPU), then submit and wait for the GPU (the wall time). GPU times and invocation counts come from the
//! renderer's scene-pass queries.

use std::collections::HashMap;
use std::io::{IsTerminal, Write as _};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::Context;
use glam::Vec3;

use super::bench_report::{BenchReport, BenchRow, Support};
use super::{BenchArgs, UsageError, parse_size};
use crate::render::{
    DrawMode, GpuContext, GpuVertex, Msaa, PassMeasurement, PipelineCounts, RenderTarget, Renderer,
};
use crate::scene::{
    Camera, Light, MaterialLibrary, MeshKind, Object, RenderSettings, Scene, Transform,
    load_scene_file,
};
use crate::shading::ShadingModel;

/// The full sweep: sphere detail (segments = rings), resolutions and light counts.
pub const SWEEP_DETAIL: [u32; 5] = [8, 32, 128, 512, 1024];
pub const SWEEP_SIZES: [(u32, u32); 3] = [(640, 360), (1280, 720), (1920, 1080)];
pub const SWEEP_LIGHTS: [usize; 3] = [1, 4, 8];
const FRAMES: u32 = 20;
const WARMUP: u32 = 3;

/// `--quick`: small enough to finish in seconds on a software adapter, debug build included.
pub const QUICK_DETAIL: [u32; 3] = [8, 64, 256];
pub const QUICK_SIZES: [(u32, u32); 1] = [(640, 360)];
pub const QUICK_LIGHTS: [usize; 2] = [1, 8];
const QUICK_FRAMES: u32 = 6;
const QUICK_WARMUP: u32 = 2;

const MAX_FRAMES: u32 = 10_000;
const MAX_WARMUP: u32 = 1_000;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Table,
    Json,
    Csv,
}

/// One scene at one size.
struct Case {
    name: String,
    scene: Scene,
    width: u32,
    height: u32,
}

pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    // Every argument is checked before the GPU is touched.
    let (format, out) = output_choice(args)?;
    let frames = args
        .frames
        .unwrap_or(if args.quick { QUICK_FRAMES } else { FRAMES });
    if !(1..=MAX_FRAMES).contains(&frames) {
        return Err(UsageError(format!("bad --frames {frames}: expected 1..={MAX_FRAMES}")).into());
    }
    let warmup = args
        .warmup
        .unwrap_or(if args.quick { QUICK_WARMUP } else { WARMUP });
    if warmup > MAX_WARMUP {
        return Err(UsageError(format!("bad --warmup {warmup}: expected 0..={MAX_WARMUP}")).into());
    }
    let sizes: Vec<(u32, u32)> = match &args.size {
        Some(text) => vec![parse_size(text)?],
        None if args.quick => QUICK_SIZES.to_vec(),
        None => SWEEP_SIZES.to_vec(),
    };
    let cases = match &args.scene {
        Some(path) => scene_file_cases(path, &sizes)?,
        None => sweep_cases(args.quick, &sizes),
    };

    let gpu = GpuContext::headless()?;
    let report = measure(&gpu, &cases, warmup, frames)?;

    match (&out, format) {
        (Some(path), Format::Json) => write_file(path, &report.to_json())?,
        (Some(path), Format::Csv) => write_file(path, &report.to_csv())?,
        _ => {}
    }
    let stdout = match (&out, format) {
        (None, Format::Json) => report.to_json(),
        (None, Format::Csv) => report.to_csv(),
        _ => report.to_table(),
    };
    let mut lock = std::io::stdout().lock();
    lock.write_all(stdout.as_bytes())
        .and_then(|()| lock.flush())
        .context("cannot write to stdout")?;
    Ok(())
}

/// What goes where: the format of stdout or of `--out`, checked before anything runs.
fn output_choice(args: &BenchArgs) -> Result<(Format, Option<PathBuf>), UsageError> {
    let flagged = if args.json {
        Some(Format::Json)
    } else if args.csv {
        Some(Format::Csv)
    } else {
        None
    };
    let Some(out) = &args.out else {
        return Ok((flagged.unwrap_or(Format::Table), None));
    };
    let by_extension = match out.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("json") => Some(Format::Json),
        Some(e) if e.eq_ignore_ascii_case("csv") => Some(Format::Csv),
        _ => None,
    };
    let format = flagged.or(by_extension).ok_or_else(|| {
        UsageError(format!(
            "bad --out '{}': give --json or --csv, or a file name ending in .json or .csv",
            out.display()
        ))
    })?;
    let dir = out.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(dir) = dir
        && !dir.is_dir()
    {
        return Err(UsageError(format!(
            "bad --out '{}': folder {} does not exist",
            out.display(),
            dir.display()
        )));
    }
    Ok((format, Some(out.clone())))
}

fn write_file(path: &Path, text: &str) -> anyhow::Result<()> {
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "bench".into());
    let temp = path.with_file_name(format!(".{file_name}.{}.tmp", std::process::id()));
    let result = std::fs::write(&temp, text)
        .with_context(|| format!("cannot write {}", temp.display()))
        .and_then(|()| {
            std::fs::rename(&temp, path)
                .with_context(|| format!("cannot move the results to {}", path.display()))
        });
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    result
}

/// The sphere sweep: detail × size × light count.
fn sweep_cases(quick: bool, sizes: &[(u32, u32)]) -> Vec<Case> {
    let (detail, lights): (&[u32], &[usize]) = if quick {
        (&QUICK_DETAIL, &QUICK_LIGHTS)
    } else {
        (&SWEEP_DETAIL, &SWEEP_LIGHTS)
    };
    let mut cases = Vec::new();
    for &d in detail {
        let mesh = MeshKind::Sphere {
            segments: d,
            rings: d,
        };
        for &(width, height) in sizes {
            for &count in lights {
                cases.push(Case {
                    name: mesh.describe(),
                    scene: sweep_scene(mesh.clone(), count),
                    width,
                    height,
                });
            }
        }
    }
    cases
}

/// A white-plastic sphere filling most of the frame's height, lit by `lights` point lights
/// spread on a ring in front of it; no light markers.
pub fn sweep_scene(mesh: MeshKind, lights: usize) -> Scene {
    let material = MaterialLibrary::builtin()
        .get("white-plastic")
        .cloned()
        .unwrap_or_default();
    let mut camera = Camera {
        position: Vec3::new(0.0, 0.0, 2.4),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    let share = 1.0 / lights.max(1) as f32;
    let lights = (0..lights)
        .map(|i| {
            let angle = std::f32::consts::TAU * i as f32 / lights as f32;
            Light {
                position: Vec3::new(2.0 * angle.cos(), 2.0 * angle.sin() + 0.5, 2.5),
                ambient: Vec3::splat(0.1 * share),
                diffuse: Vec3::splat(share),
                specular: Vec3::splat(share),
                ..Light::default()
            }
        })
        .collect();
    Scene {
        objects: vec![Object {
            name: mesh.describe(),
            mesh,
            transform: Transform {
                scale: Vec3::splat(1.6),
                ..Transform::default()
            },
            material,
        }],
        lights,
        camera,
        settings: RenderSettings {
            show_light_markers: false,
            ..RenderSettings::default()
        },
        ..Scene::default()
    }
}

fn scene_file_cases(path: &Path, sizes: &[(u32, u32)]) -> Result<Vec<Case>, UsageError> {
    let scene = load_scene_file(path).map_err(|e| UsageError(e.to_string()))?;
    if let Some(bad) = scene.objects.iter().find_map(|o| o.mesh.check().err()) {
        return Err(UsageError(format!("bad mesh in {}: {bad}", path.display())));
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scene".into());
    Ok(sizes
        .iter()
        .map(|&(width, height)| Case {
            name: name.clone(),
            scene: scene.clone(),
            width,
            height,
        })
        .collect())
}

/// Everything one model measured in one case.
#[derive(Default)]
struct Samples {
    gpu_ms: Vec<f64>,
    wall_ms: Vec<f64>,
    cpu_ms: Vec<f64>,
    counts: Vec<PipelineCounts>,
    /// GPU objects the renderer created during the measured frames.
    created: u64,
}

fn measure(
    gpu: &GpuContext,
    cases: &[Case],
    warmup: u32,
    frames: u32,
) -> anyhow::Result<BenchReport> {
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue);
    let support = renderer.measurement_support().clone();
    let modes: Vec<DrawMode> = std::iter::once(DrawMode::UnlitBaseline)
        .chain(ShadingModel::ALL.map(DrawMode::Lit))
        .collect();
    let mut targets: HashMap<(u32, u32), RenderTarget> = HashMap::new();
    let mut geometry: HashMap<MeshKind, (u64, u64)> = HashMap::new();
    let max_buffer = gpu.device.limits().max_buffer_size;
    let mut progress = Progress::new(cases.len() + 1);
    let mut rows = Vec::with_capacity(cases.len() * modes.len());
    let mut created = 0;

    for (index, case) in cases.iter().enumerate() {
        let (mut vertices, mut triangles) = (0, 0);
        for object in &case.scene.objects {
            let (v, t) = *geometry.entry(object.mesh.clone()).or_insert_with(|| {
                let mesh = object.mesh.generate();
                (mesh.vertices.len() as u64, mesh.triangle_count() as u64)
            });
            // Flat draws three vertices of its own per triangle: the largest buffer.
            let flat_bytes = t * 3 * std::mem::size_of::<GpuVertex>() as u64;
            if flat_bytes > max_buffer {
                anyhow::bail!(
                    "{} needs a {flat_bytes}-byte vertex buffer; {} allows {max_buffer}",
                    object.mesh.describe(),
                    support.adapter
                );
            }
            vertices += v;
            triangles += t;
        }
        let target = match targets.entry((case.width, case.height)) {
            std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
            std::collections::hash_map::Entry::Vacant(e) => e.insert(RenderTarget::new(
                &gpu.device,
                case.width,
                case.height,
                Msaa::Off,
            )?),
        };
        // Uploading the case's meshes is a scene edit, not part of any frame.
        renderer.prepare(&case.scene, target.aspect())?;

        let label = format!(
            "{}, {}×{}, {} light{}",
            case.name,
            case.width,
            case.height,
            case.scene.lights.len(),
            if case.scene.lights.len() == 1 {
                ""
            } else {
                "s"
            }
        );
        progress.step(index, &label);
        let samples = measure_modes(
            gpu,
            &mut renderer,
            &case.scene,
            target,
            &modes,
            warmup,
            frames,
        )?;
        created += samples.iter().map(|s| s.created).sum::<u64>();
        let mut case_rows: Vec<BenchRow> = modes
            .iter()
            .zip(&samples)
            .map(|(&mode, s)| row(index, case, vertices, triangles, mode, s))
            .collect();
        let baseline = case_rows.first().and_then(|r: &BenchRow| r.gpu_ms_median);
        for r in &mut case_rows {
            r.ratio_to_unlit = match (r.gpu_ms_median, baseline) {
                (Some(m), Some(b)) if b > 0.0 => Some(m / b),
                _ => None,
            };
        }
        rows.extend(case_rows);
    }

    // The renderer's own CPU cost per frame on the default scene.
    let default_scene = Scene::default();
    let (w, h) = cases.first().map_or((640, 360), |c| (c.width, c.height));
    let target = RenderTarget::new(&gpu.device, w, h, Msaa::Off)?;
    renderer.prepare(&default_scene, target.aspect())?;
    progress.step(cases.len(), "default scene: renderer CPU time");
    let default_cpu = measure_modes(
        gpu,
        &mut renderer,
        &default_scene,
        &target,
        &[DrawMode::Lit(default_scene.settings.model)],
        warmup,
        frames,
    )?;
    progress.finish();

    let note = |supported: bool, what: &str| Support {
        supported,
        note: if supported {
            what.to_string()
        } else {
            format!("not supported by {}", support.adapter)
        },
    };
    let info = gpu.adapter.get_info();
    Ok(BenchReport {
        adapter: gpu.adapter_description(),
        backend: format!("{:?}", info.backend),
        build: if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        }
        .into(),
        gpu_time: note(support.timestamps, "scene-pass timestamp queries"),
        pipeline_statistics: note(
            support.pipeline_statistics,
            "scene-pass pipeline statistics",
        ),
        warmup_frames: warmup,
        measured_frames: frames,
        default_scene_cpu_ms: default_cpu
            .first()
            .and_then(|s| median(&s.cpu_ms))
            .unwrap_or(0.0),
        objects_created_while_measuring: created,
        rows,
    })
}

/// Warm-up frames for every mode, then `frames` rounds of one measured frame per mode: the
/// modes take turns, so a change in the machine's load hits each of them alike. Each frame waits
/// for the GPU before the next, so every measured frame's queries are read back.
fn measure_modes(
    gpu: &GpuContext,
    renderer: &mut Renderer,
    scene: &Scene,
    target: &RenderTarget,
    modes: &[DrawMode],
    warmup: u32,
    frames: u32,
) -> anyhow::Result<Vec<Samples>> {
    let mut samples: Vec<Samples> = modes
        .iter()
        .map(|_| Samples {
            gpu_ms: Vec::with_capacity(frames as usize),
            wall_ms: Vec::with_capacity(frames as usize),
            cpu_ms: Vec::with_capacity(frames as usize),
            counts: Vec::with_capacity(frames as usize),
            created: 0,
        })
        .collect();
    for &mode in modes {
        for _ in 0..warmup {
            frame(gpu, renderer, scene, target, mode)?;
        }
    }
    // Whatever is still in flight belongs to the warm-up.
    renderer.wait_measurements()?.for_each(drop);
    let created_before = renderer.resources_created().total();
    for _ in 0..frames {
        for (&mode, samples) in modes.iter().zip(&mut samples) {
            let (cpu, wall) = frame(gpu, renderer, scene, target, mode)?;
            samples.cpu_ms.push(millis(cpu));
            samples.wall_ms.push(millis(wall));
            for m in renderer.poll_measurements() {
                take(m, samples);
            }
        }
    }
    // Every frame waited for the GPU, so this only catches a read-back that was slow to map.
    for m in renderer.wait_measurements()? {
        if let Some(i) = modes.iter().position(|&mode| mode == m.mode) {
            take(m, &mut samples[i]);
        }
    }
    let created = renderer.resources_created().total() - created_before;
    if let Some(first) = samples.first_mut() {
        first.created = created;
    }
    Ok(samples)
}

fn take(m: PassMeasurement, samples: &mut Samples) {
    if let Some(ms) = m.gpu_time.ms() {
        samples.gpu_ms.push(ms);
    }
    if let Some(c) = m.stats.counts() {
        samples.counts.push(c);
    }
}

/// One frame: prepare + encode (the renderer's CPU time), then submit and wait for the GPU
/// (the wall time).
fn frame(
    gpu: &GpuContext,
    renderer: &mut Renderer,
    scene: &Scene,
    target: &RenderTarget,
    mode: DrawMode,
) -> anyhow::Result<(Duration, Duration)> {
    let start = Instant::now();
    renderer.prepare(scene, target.aspect())?;
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("bench"),
        });
    renderer.encode_measured(&mut encoder, mode, target);
    let cpu = start.elapsed();
    let submitted = Instant::now();
    let index = renderer.submit(encoder);
    gpu.device
        .poll(wgpu::PollType::Wait {
            submission_index: Some(index),
            timeout: None,
        })
        .context("waiting for the GPU failed")?;
    Ok((cpu, submitted.elapsed()))
}

fn row(
    case: usize,
    c: &Case,
    vertices: u64,
    triangles: u64,
    mode: DrawMode,
    s: &Samples,
) -> BenchRow {
    let count = |f: fn(&PipelineCounts) -> u64| {
        let mut v: Vec<u64> = s.counts.iter().map(f).collect();
        v.sort_unstable();
        v.get(v.len() / 2).copied()
    };
    BenchRow {
        case,
        scene: c.name.clone(),
        vertices,
        triangles,
        width: c.width,
        height: c.height,
        lights: c.scene.lights.len(),
        model: mode.name().to_string(),
        frames: s.gpu_ms.len().max(s.counts.len()),
        gpu_ms_median: median(&s.gpu_ms),
        gpu_ms_p95: percentile(&s.gpu_ms, 95.0),
        wall_ms_median: median(&s.wall_ms).unwrap_or(0.0),
        wall_ms_p95: percentile(&s.wall_ms, 95.0).unwrap_or(0.0),
        cpu_ms_median: median(&s.cpu_ms).unwrap_or(0.0),
        cpu_ms_p95: percentile(&s.cpu_ms, 95.0).unwrap_or(0.0),
        vertex_invocations: count(|c| c.vertex_invocations),
        clipper_invocations: count(|c| c.clipper_invocations),
        clipper_primitives_out: count(|c| c.clipper_primitives_out),
        fragment_invocations: count(|c| c.fragment_invocations),
        ratio_to_unlit: None,
    }
}

fn millis(d: Duration) -> f64 {
    d.as_secs_f64() * 1000.0
}

/// The middle value (the mean of the two middle ones for an even count).
pub fn median(values: &[f64]) -> Option<f64> {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(v[n / 2]),
        _ => Some((v[n / 2 - 1] + v[n / 2]) / 2.0),
    }
}

/// Nearest-rank percentile: the smallest value with at least `p` % of the values at or below.
pub fn percentile(values: &[f64], p: f64) -> Option<f64> {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return None;
    }
    let rank = ((p / 100.0) * v.len() as f64).ceil() as usize;
    Some(v[rank.clamp(1, v.len()) - 1])
}

/// Progress on stderr: a bar redrawn in place on a terminal, a line per case otherwise.
struct Progress {
    total: usize,
    tty: bool,
    start: Instant,
}

impl Progress {
    fn new(total: usize) -> Self {
        Self {
            total,
            tty: std::io::stderr().is_terminal(),
            start: Instant::now(),
        }
    }

    /// Step `done` (0-based) of the total begins.
    fn step(&mut self, done: usize, label: &str) {
        let elapsed = self.start.elapsed().as_secs_f64();
        if self.tty {
            const BAR: usize = 24;
            let filled = BAR * done / self.total.max(1);
            eprint!(
                "\r\x1b[K[{}{}] {}/{} {elapsed:.0} s  {label}",
                "#".repeat(filled),
                "-".repeat(BAR - filled),
                done + 1,
                self.total,
            );
            let _ = std::io::stderr().flush();
        } else {
            eprintln!(
                "bench: {}/{} ({elapsed:.0} s): {label}",
                done + 1,
                self.total
            );
        }
    }

    fn finish(&self) {
        let elapsed = self.start.elapsed().as_secs_f64();
        if self.tty {
            eprintln!("\r\x1b[Kbench: done in {elapsed:.1} s");
        } else {
            eprintln!("bench: done in {elapsed:.1} s");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_and_nearest_rank_percentile() {
        assert_eq!(median(&[]), None);
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
        let v: Vec<f64> = (1..=20).map(f64::from).collect();
        assert_eq!(percentile(&v, 95.0), Some(19.0));
        assert_eq!(percentile(&v, 100.0), Some(20.0));
        assert_eq!(percentile(&[7.0], 95.0), Some(7.0));
        assert_eq!(percentile(&[], 95.0), None);
    }

    #[test]
    fn quick_sweep_is_small_and_full_sweep_covers_the_issue() {
        assert_eq!(sweep_cases(true, &QUICK_SIZES).len(), 3 * 2);
        let full = sweep_cases(false, &SWEEP_SIZES);
        assert_eq!(full.len(), 5 * 3 * 3);
        assert!(full.iter().all(|c| !c.scene.settings.show_light_markers));
        assert!(
            full.iter()
                .any(|c| c.scene.lights.len() == crate::scene::MAX_LIGHTS)
        );
    }
}
