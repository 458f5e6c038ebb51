//! Running the bench's cases: each case's meshes are uploaded once, then every mode gets its
//! warm-up frames and the modes take turns for the measured frames.

use std::collections::HashMap;
use std::collections::hash_map::Entry;

use super::cases::Case;
use super::progress::{Progress, case_weight};
use crate::cli::UsageError;
use crate::measure::{
    CaseInfo, CaseLighting, Samples, TimingReport, TimingRow, mesh_size, stats::median, timed_frame,
};
use crate::render::{
    DrawMode, FramePlan, GpuContext, GpuMemoryBudget, GpuVertex, Msaa, RenderTarget, Renderer,
    ViewPlan,
};
use crate::scene::{MeshKind, Scene};

/// Measures every case and the renderer's CPU time on the default scene.
pub fn measure(
    gpu: &GpuContext,
    cases: &[Case],
    warmup: u32,
    frames: u32,
    budget: GpuMemoryBudget,
) -> anyhow::Result<TimingReport> {
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue);
    renderer.set_memory_budget(budget);
    // Every case is checked before the first is measured: a sweep never ends half way on a
    // case the GPU cannot hold.
    for case in cases {
        let view = ViewPlan {
            size: [case.width, case.height],
            msaa: Msaa::Off,
            targets: 1,
        };
        renderer
            .check_memory(&case.scene, view)
            .map_err(|e| UsageError(format!("{}: {e}", case.name)))?;
    }
    let adapter = renderer.measurement_support().adapter.clone();
    let mut targets: HashMap<(u32, u32), RenderTarget> = HashMap::new();
    // Generating a 1024×1024 sphere takes a while: count each mesh once, before the first case,
    // as the time-left estimate weighs the cases by their vertices.
    let mut geometry: HashMap<MeshKind, (u64, u64)> = HashMap::new();
    for object in cases.iter().flat_map(|c| &c.scene.objects) {
        if !geometry.contains_key(&object.mesh) {
            geometry.insert(object.mesh.clone(), mesh_size(&object.mesh));
        }
    }
    let size = |mesh: &MeshKind| geometry.get(mesh).copied().unwrap_or_default();
    let max_buffer = gpu.device.limits().max_buffer_size;
    let mut weights: Vec<f64> = cases
        .iter()
        .map(|c| {
            let vertices = c.scene.objects.iter().map(|o| size(&o.mesh).0).sum();
            case_weight(c.width, c.height, vertices, c.scene.lights.len())
        })
        .collect();
    // The default scene's CPU run: small.
    weights.push(weights.iter().copied().fold(f64::MAX, f64::min).min(1e6));
    let mut progress = Progress::new(weights);
    let mut rows = Vec::with_capacity(cases.iter().map(|c| c.modes.len()).sum());
    let mut created = 0;

    for (index, case) in cases.iter().enumerate() {
        let (mut vertices, mut triangles) = (0, 0);
        for object in &case.scene.objects {
            let (v, t) = size(&object.mesh);
            // Flat draws three vertices of its own per triangle: the largest buffer.
            let flat_bytes = t * 3 * std::mem::size_of::<GpuVertex>() as u64;
            if flat_bytes > max_buffer {
                anyhow::bail!(
                    "{} needs a {flat_bytes}-byte vertex buffer; {adapter} allows {max_buffer}",
                    object.mesh.describe(),
                );
            }
            vertices += v;
            triangles += t;
        }
        let target = match targets.entry((case.width, case.height)) {
            Entry::Occupied(e) => e.into_mut(),
            Entry::Vacant(e) => e.insert(RenderTarget::new(
                &gpu.device,
                case.width,
                case.height,
                Msaa::Off,
            )?),
        };
        // Uploading the case's meshes is a scene edit, not part of any frame.
        let modes = crate::measure::timed_modes();
        renderer.prepare(&case.scene, &FramePlan::of(target, &modes))?;
        renderer.set_specialisation(case.pipelines);

        let lights = case.scene.lights.len();
        let label = format!(
            "{}, {}×{}, {lights} light{}, {} pipelines",
            case.name,
            case.width,
            case.height,
            if lights == 1 { "" } else { "s" },
            case.pipelines.name()
        );
        progress.step(index, &label);
        let info = CaseInfo {
            index,
            scene: case.name.clone(),
            vertices,
            triangles,
            width: case.width,
            height: case.height,
            lights,
            pipelines: case.pipelines,
            lighting: CaseLighting::of(&case.scene.settings),
        };
        let modes = &case.modes;
        let run = measure_modes(&mut renderer, &case.scene, target, modes, warmup, frames)?;
        created += run.created;
        rows.extend(
            modes
                .iter()
                .zip(&run.samples)
                .map(|(&mode, s)| TimingRow::new(&info, mode, s)),
        );
    }

    // The renderer's own CPU cost per frame on the default scene.
    let default_scene = Scene::default();
    let (w, h) = cases.first().map_or((640, 360), |c| (c.width, c.height));
    let target = RenderTarget::new(&gpu.device, w, h, Msaa::Off)?;
    let modes = crate::measure::timed_modes();
    renderer.prepare(&default_scene, &FramePlan::of(&target, &modes))?;
    progress.step(cases.len(), "default scene: renderer CPU time");
    let default_run = measure_modes(
        &mut renderer,
        &default_scene,
        &target,
        &[DrawMode::Lit(default_scene.settings.model)],
        warmup,
        frames,
    )?;
    progress.finish();

    let mut report = TimingReport::new(&renderer, Msaa::Off, warmup, frames, rows);
    report.default_scene_cpu_ms = Some(
        default_run
            .samples
            .first()
            .and_then(|s| median(&s.cpu_ms))
            .unwrap_or(0.0),
    );
    report.objects_created_while_measuring = created;
    Ok(report)
}

const PIPELINE_BUILD_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(120);

/// What [`measure_modes`] measured: a [`Samples`] per mode, and the GPU objects the renderer
/// created meanwhile (0 unless the frame path allocates).
struct ModeRun {
    samples: Vec<Samples>,
    created: u64,
}

/// Warm-up frames for every mode, then `frames` rounds of one measured frame per mode: the
/// modes take turns, so a change in the machine's load hits each of them alike. Each frame waits
/// for the GPU before the next, so every measured frame's queries are read back.
fn measure_modes(
    renderer: &mut Renderer,
    scene: &Scene,
    target: &RenderTarget,
    modes: &[DrawMode],
    warmup: u32,
    frames: u32,
) -> anyhow::Result<ModeRun> {
    let mut samples: Vec<Samples> = modes
        .iter()
        .map(|_| Samples::with_capacity(frames as usize))
        .collect();
    for &mode in modes {
        for _ in 0..warmup {
            timed_frame(renderer, scene, mode, target)?;
        }
    }
    // Each mode's draw asks for its specialised pipelines: wait for them, then draw each once
    // more (a driver may finish compiling at the first draw), so no measured frame is drawn
    // with the generic pipeline or pays for a build.
    for &mode in modes {
        timed_frame(renderer, scene, mode, target)?;
    }
    if !renderer.wait_for_specialised(PIPELINE_BUILD_TIMEOUT) {
        anyhow::bail!(
            "specialised pipelines were still building after {} s",
            PIPELINE_BUILD_TIMEOUT.as_secs()
        );
    }
    for &mode in modes {
        timed_frame(renderer, scene, mode, target)?;
    }
    // Whatever is still in flight belongs to the warm-up.
    renderer.wait_measurements()?.for_each(drop);
    let created_before = renderer.resources_created().total();
    for _ in 0..frames {
        for (&mode, samples) in modes.iter().zip(&mut samples) {
            let times = timed_frame(renderer, scene, mode, target)?;
            samples.frame(&times);
            for m in renderer.poll_measurements() {
                samples.take(&m);
            }
        }
    }
    // Every frame waited for the GPU, so this only catches a read-back that was slow to map.
    for m in renderer.wait_measurements()? {
        if let Some(i) = modes.iter().position(|&mode| mode == m.mode) {
            samples[i].take(&m);
        }
    }
    Ok(ModeRun {
        samples,
        created: renderer.resources_created().total() - created_before,
    })
}
