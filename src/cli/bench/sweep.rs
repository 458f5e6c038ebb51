//! Running the bench's cases: each case's meshes are uploaded once, then every mode gets its
//! warm-up frames and the modes take turns for the measured frames: frame by frame, or with
//! `--repeat N` in N blocks of frames (see [`schedule`]).

use std::collections::HashMap;
use std::collections::hash_map::Entry;

use super::cases::Case;
use super::effects::Motion;
use super::progress::{Progress, case_weight};
use crate::cli::UsageError;
use crate::measure::{
    Blocks, CaseInfo, CaseLighting, FrameTimes, MeasureError, Samples, TimingReport, TimingRow,
    mesh_size, stats::median, timed_frame,
};
use crate::render::{
    DrawMode, FramePlan, GpuContext, GpuMemoryBudget, GpuVertex, MeasurementId, Msaa,
    PassMeasurement, RenderTarget, Renderer, Specialisation, ViewPlan,
};
use crate::scene::{MeshKind, Scene};

/// Measures every case and the renderer's CPU time on the default scene.
pub fn measure(
    gpu: &GpuContext,
    cases: &[Case],
    warmup: u32,
    frames: u32,
    repeat: u32,
    budget: GpuMemoryBudget,
) -> anyhow::Result<TimingReport> {
    let mut renderer = Renderer::for_adapter(&gpu.adapter, &gpu.device, &gpu.queue);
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
        let counts = Counts {
            warmup,
            frames,
            repeat,
        };
        let run = measure_modes(&mut renderer, case, target, counts)?;
        created += run.created;
        rows.extend(
            modes
                .iter()
                .zip(&run.samples)
                .enumerate()
                .map(|(i, (&mode, s))| {
                    TimingRow::new(&info, mode, s).with_blocks(&run.blocks, i, 0)
                }),
        );
    }

    // The renderer's own CPU cost per frame on the default scene.
    let default_scene = Scene::default();
    let (w, h) = cases.first().map_or((640, 360), |c| (c.width, c.height));
    let target = RenderTarget::new(&gpu.device, w, h, Msaa::Off)?;
    let modes = crate::measure::timed_modes();
    renderer.prepare(&default_scene, &FramePlan::of(&target, &modes))?;
    progress.step(cases.len(), "default scene: renderer CPU time");
    let default_case = Case {
        name: "default scene".into(),
        scene: default_scene.clone(),
        width: w,
        height: h,
        pipelines: Specialisation::default(),
        modes: vec![DrawMode::Lit(default_scene.settings.model)],
        motion: Motion::Still,
    };
    let counts = Counts {
        warmup,
        frames,
        repeat: 1,
    };
    let default_run = measure_modes(&mut renderer, &default_case, &target, counts)?;
    progress.finish();

    let mut report = TimingReport::new(&renderer, Msaa::Off, warmup, frames, rows);
    report.repeat = Some(repeat);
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

/// How many frames a case's modes get.
#[derive(Clone, Copy, Debug)]
struct Counts {
    warmup: u32,
    /// Measured frames per mode in each block.
    frames: u32,
    /// Blocks (`--repeat`).
    repeat: u32,
}

/// What [`measure_modes`] measured: a [`Samples`] per mode, the same frames by block, and the
/// GPU objects the renderer created meanwhile (0 unless the frame path allocates).
struct ModeRun {
    samples: Vec<Samples>,
    blocks: Blocks,
    created: u64,
}

/// One frame of the measured part of a run: which mode draws it, in which block, and whether
/// it is measured (a block's first frame of each mode settles after the switch).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Slot {
    mode: usize,
    block: usize,
    measured: bool,
}

/// The measured part of a run of `modes` modes. One block: the modes take turns frame by
/// frame, `frames` rounds, so a change in the machine's load hits each of them alike. More
/// blocks: in each, every mode draws a settling frame and then `frames` frames in a row, the
/// order of the modes rotated by one from block to block, so a drift in the machine's speed
/// hits every mode's blocks alike, early and late.
fn schedule(modes: usize, frames: u32, repeat: u32) -> Vec<Slot> {
    let mut slots = Vec::new();
    if repeat <= 1 {
        for _ in 0..frames {
            slots.extend((0..modes).map(|mode| Slot {
                mode,
                block: 0,
                measured: true,
            }));
        }
        return slots;
    }
    for block in 0..repeat as usize {
        for k in 0..modes {
            let mode = (k + block) % modes;
            let slot = |measured| Slot {
                mode,
                block,
                measured,
            };
            slots.push(slot(false));
            slots.extend((0..frames).map(|_| slot(true)));
        }
    }
    slots
}

/// A case's scene as its frames draw it: the motion applied frame by frame to a copy kept
/// for the run.
struct Frames<'a> {
    case: &'a Case,
    scene: Scene,
    drawn: u32,
}

impl<'a> Frames<'a> {
    fn new(case: &'a Case) -> Self {
        Self {
            case,
            scene: case.scene.clone(),
            drawn: 0,
        }
    }

    /// The next frame with `mode`: the scene moves on by one frame first (every frame, warm-up
    /// included, so that no two frames of a moving case show the same view).
    fn draw(
        &mut self,
        renderer: &mut Renderer,
        mode: DrawMode,
        target: &RenderTarget,
    ) -> Result<FrameTimes, MeasureError> {
        self.case
            .motion
            .apply(&self.case.scene, &mut self.scene, self.drawn);
        self.drawn = self.drawn.wrapping_add(1);
        if self.case.motion == Motion::Redraw {
            renderer.redraw_shadow_maps();
            renderer.redraw_ambient_occlusion();
        }
        timed_frame(renderer, &self.scene, mode, target)
    }
}

/// Warm-up frames for every mode, then the measured frames of [`schedule`]. Each frame waits
/// for the GPU before the next, so every measured frame's queries are read back.
fn measure_modes(
    renderer: &mut Renderer,
    case: &Case,
    target: &RenderTarget,
    counts: Counts,
) -> anyhow::Result<ModeRun> {
    let modes = &case.modes;
    let per_mode = (counts.frames * counts.repeat.max(1)) as usize;
    let mut samples: Vec<Samples> = modes
        .iter()
        .map(|_| Samples::with_capacity(per_mode))
        .collect();
    let mut blocks = Blocks::new(modes.len(), counts.repeat.max(1) as usize);
    let slots = schedule(modes.len(), counts.frames, counts.repeat);
    let mut frames = Frames::new(case);
    for &mode in modes {
        for _ in 0..counts.warmup {
            frames.draw(renderer, mode, target)?;
        }
    }
    // Each mode's draw asks for its specialised pipelines: wait for them, then draw each once
    // more (a driver may finish compiling at the first draw), so no measured frame is drawn
    // with the generic pipeline or pays for a build.
    for &mode in modes {
        frames.draw(renderer, mode, target)?;
    }
    if !renderer.wait_for_specialised(PIPELINE_BUILD_TIMEOUT) {
        anyhow::bail!(
            "specialised pipelines were still building after {} s",
            PIPELINE_BUILD_TIMEOUT.as_secs()
        );
    }
    for &mode in modes {
        frames.draw(renderer, mode, target)?;
    }
    // Whatever is still in flight belongs to the warm-up.
    renderer.wait_measurements()?.for_each(drop);
    let created_before = renderer.resources_created().total();
    let mut block = 0;
    for slot in slots {
        block = slot.block;
        let times = frames.draw(renderer, modes[slot.mode], target)?;
        let unmeasured = (!slot.measured).then_some(times.id).flatten();
        if slot.measured {
            samples[slot.mode].frame(&times);
            blocks.frame(slot.mode, block, &times);
        }
        for m in renderer.poll_measurements() {
            keep(&m, modes, unmeasured, block, &mut samples, &mut blocks);
        }
    }
    // Every frame waited for the GPU, so this only catches a read-back that was slow to map.
    for m in renderer.wait_measurements()? {
        keep(&m, modes, None, block, &mut samples, &mut blocks);
    }
    Ok(ModeRun {
        samples,
        blocks,
        created: renderer.resources_created().total() - created_before,
    })
}

/// Files a read-back under its mode (in `block`, the one being drawn: each frame waited for
/// the GPU, so it is this block's), unless it is the settling frame `unmeasured`'s.
fn keep(
    m: &PassMeasurement,
    modes: &[DrawMode],
    unmeasured: Option<MeasurementId>,
    block: usize,
    samples: &mut [Samples],
    blocks: &mut Blocks,
) {
    if Some(m.id) == unmeasured {
        return;
    }
    if let Some(i) = modes.iter().position(|&mode| mode == m.mode) {
        samples[i].take(m);
        blocks.take(i, block, m);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_block_takes_turns_frame_by_frame() {
        let slots = schedule(3, 2, 1);
        let modes: Vec<usize> = slots.iter().map(|s| s.mode).collect();
        assert_eq!(modes, [0, 1, 2, 0, 1, 2]);
        assert!(slots.iter().all(|s| s.measured && s.block == 0));
    }

    #[test]
    fn blocks_rotate_the_order_and_give_every_mode_its_frames() {
        let slots = schedule(3, 2, 4);
        // Per block: each mode's settling frame, then its 2 measured frames in a row.
        let firsts: Vec<Vec<usize>> = (0..4)
            .map(|b| {
                slots
                    .iter()
                    .filter(|s| s.block == b && !s.measured)
                    .map(|s| s.mode)
                    .collect()
            })
            .collect();
        assert_eq!(firsts, [[0, 1, 2], [1, 2, 0], [2, 0, 1], [0, 1, 2]]);
        for mode in 0..3 {
            for block in 0..4 {
                let of = |measured| {
                    slots
                        .iter()
                        .filter(|s| s.mode == mode && s.block == block && s.measured == measured)
                        .count()
                };
                assert_eq!((of(true), of(false)), (2, 1), "mode {mode}, block {block}");
            }
        }
        // A mode's frames in a block are contiguous, its settling frame first.
        let block1: Vec<(usize, bool)> = slots
            .iter()
            .filter(|s| s.block == 1)
            .map(|s| (s.mode, s.measured))
            .collect();
        assert_eq!(
            block1,
            [
                (1, false),
                (1, true),
                (1, true),
                (2, false),
                (2, true),
                (2, true),
                (0, false),
                (0, true),
                (0, true)
            ]
        );
    }
}
