//! One model timing in progress: the current scene rendered offscreen with every mode,
//! round-robin in blocks (a few frames of the floor, then of each model, then the floor
//! again, …) so that a shared machine's drift hits every mode alike (see
//! [`crate::measure::ranking`]). A mode's first visit starts with warm-up frames, each later
//! one with a settling frame after the switch. A few frames go per UI frame, into a target
//! of the run's own that is dropped when it ends. Every frame waits for the GPU, so its
//! read-back is collected at once — natively; a browser cannot wait, so there the results
//! come with later UI frames, and the run waits for them while the ring is full and at its end.

use std::time::Duration;

use crate::platform::time::Instant;

use crate::app::viewport::WindowGpu;
use crate::measure::ranking::Estimate;
use crate::measure::{Blocks, CaseInfo, Samples, TimingReport, TimingRow, timed_modes};
use crate::render::{DrawMode, MEASUREMENT_RING, MeasurementId, Msaa, RenderTarget};
use crate::scene::Scene;

/// Unmeasured frames before a mode's first measured ones, so caches and clocks settle.
pub const WARMUP_FRAMES: u32 = 2;
/// Unmeasured frames at each later visit of a mode, after the switch from the last one.
const SETTLE_FRAMES: u32 = 1;
/// The most measured frames per mode the window offers.
pub const MAX_FRAMES: u32 = 500;
/// Frames a block gives each mode at least, so its median is a median of several.
const MIN_BLOCK_FRAMES: u32 = 3;
/// The most blocks a run is cut into: more add settling frames and little steadiness.
const MAX_BLOCKS: u32 = 20;
/// Warm-up frames a mode may add while its specialised pipeline is built, so the measured
/// frames do not time the generic one (bounded, in case a build never comes back).
const MAX_EXTRA_WARMUP: u32 = 600;
/// UI frames a run waits after its last frame for results still on their way (a browser's
/// come a frame or more later), bounded in case one never comes.
const MAX_FINISH_WAITS: u32 = 120;
/// Frames in a row a run redraws while every measurement slot is in flight, before it takes
/// one unmeasured (bounded, in case a read-back never comes).
const MAX_SLOT_WAITS: u32 = 120;

/// `frames` measured frames per mode cut into blocks: as many as give each at least
/// [`MIN_BLOCK_FRAMES`] (one block for fewer frames, at most [`MAX_BLOCKS`]), the frames
/// shared out as evenly as they go, the larger blocks first.
pub fn block_sizes(frames: u32) -> Vec<u32> {
    let blocks = (frames / MIN_BLOCK_FRAMES).clamp(1, MAX_BLOCKS);
    (0..blocks)
        .map(|b| frames / blocks + u32::from(b < frames % blocks))
        .collect()
}

/// A finished run: the report (as `shadelab bench` writes it) and each lit model's cost
/// over the floor from the blocks, `None` where too few blocks were timed.
pub struct Finished {
    pub report: TimingReport,
    pub estimates: Vec<(DrawMode, Option<Estimate>)>,
}

pub struct ModelTiming {
    scene: Scene,
    case: CaseInfo,
    msaa: Msaa,
    modes: Vec<DrawMode>,
    /// Measured frames of each mode, block by block.
    blocks: Vec<u32>,
    /// The block being rendered.
    block: usize,
    /// The mode being rendered.
    mode_index: usize,
    /// Frames of this visit (this mode in this block) rendered so far, warm-up included.
    frame: u32,
    /// Frames rendered so far and in all, warm-up included, extra warm-up not.
    frames_done: u32,
    frames_total: u32,
    /// Warm-up frames this mode added while waiting for its pipeline.
    extra_warmup: u32,
    /// Measured frames per mode.
    frames: u32,
    samples: Vec<Samples>,
    /// Each mode's measured frames in each block: the estimates' samples.
    by_block: Blocks,
    /// Our passes whose results have not come back yet (at most the ring's size), with the
    /// mode and block they measure (`None`: a warm-up frame).
    pending: Vec<(MeasurementId, Option<Visit>)>,
    target: RenderTarget,
    /// GPU objects the renderer created during measured frames.
    created_while_measuring: u64,
    /// UI frames the run has waited, after its last frame, for results on their way.
    finish_waits: u32,
    /// Frames in a row redrawn because every measurement slot was in flight.
    slot_waits: u32,
}

/// A mode's index and a block's.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Visit {
    mode: usize,
    block: usize,
}

impl ModelTiming {
    /// A run of `frames` measured frames per mode of `scene` (called `name` in the report) at
    /// `size`.
    pub fn start(
        gpu: &WindowGpu,
        scene: &Scene,
        name: &str,
        size: [u32; 2],
        msaa: Msaa,
        frames: u32,
    ) -> Result<Self, String> {
        let target = gpu.new_target(size, msaa)?;
        let modes = timed_modes();
        let frames = frames.clamp(1, MAX_FRAMES);
        let blocks = block_sizes(frames);
        let unmeasured = WARMUP_FRAMES + SETTLE_FRAMES * (blocks.len() as u32 - 1);
        let frames_total = (frames + unmeasured) * modes.len() as u32;
        Ok(Self {
            scene: scene.clone(),
            case: CaseInfo::of(0, name, scene, (size[0], size[1]), gpu.specialisation()),
            msaa,
            samples: modes
                .iter()
                .map(|_| Samples::with_capacity(frames as usize))
                .collect(),
            by_block: Blocks::new(modes.len(), blocks.len()),
            modes,
            blocks,
            block: 0,
            mode_index: 0,
            frame: 0,
            frames_done: 0,
            frames_total,
            extra_warmup: 0,
            frames,
            pending: Vec::with_capacity(MEASUREMENT_RING),
            target,
            created_while_measuring: 0,
            finish_waits: 0,
            slot_waits: 0,
        })
    }

    /// Unmeasured frames at the start of this visit.
    fn unmeasured_frames(&self) -> u32 {
        if self.block == 0 {
            WARMUP_FRAMES
        } else {
            SETTLE_FRAMES
        }
    }

    /// How far the run is, 0 to 1.
    pub fn progress(&self) -> f32 {
        (self.frames_done as f32 / self.frames_total.max(1) as f32).clamp(0.0, 1.0)
    }

    /// The mode being rendered, its position (from 0) and how many modes there are.
    pub fn current(&self) -> (Option<DrawMode>, usize, usize) {
        (
            self.modes.get(self.mode_index).copied(),
            self.mode_index,
            self.modes.len(),
        )
    }

    /// The block being rendered (from 0) and how many there are.
    pub fn current_block(&self) -> (usize, usize) {
        (self.block.min(self.blocks.len() - 1), self.blocks.len())
    }

    fn done(&self) -> bool {
        self.block >= self.blocks.len()
    }

    /// Renders frames until `budget` is spent (at least one). `Ok(true)`: every mode is done.
    pub fn advance(&mut self, gpu: &WindowGpu, budget: Duration) -> Result<bool, String> {
        let deadline = Instant::now() + budget;
        if !self.pending.is_empty() {
            // Earlier frames' results that came since: a browser's arrive between its frames
            // (natively every frame waits for its own, and none is pending).
            let pending = &self.pending;
            let arrived = gpu.arrived_measurements(|id| pending.iter().any(|(p, _)| *p == id))?;
            for m in &arrived {
                self.take_late(m);
            }
        }
        // With every slot of the ring in flight a frame would go unmeasured: wait for them.
        while !self.done() && self.pending.len() < MEASUREMENT_RING {
            if !self.frame_once(gpu)? || Instant::now() >= deadline {
                break;
            }
        }
        if self.done() && !self.pending.is_empty() && self.finish_waits < MAX_FINISH_WAITS {
            // The last frames' results are on their way.
            self.finish_waits += 1;
            return Ok(false);
        }
        Ok(self.done())
    }

    /// A result of an earlier frame of ours, into its mode's samples.
    fn take_late(&mut self, m: &crate::render::PassMeasurement) {
        let visit = self
            .pending
            .iter()
            .position(|(p, _)| *p == m.id)
            .and_then(|at| self.pending.swap_remove(at).1);
        if let Some(Visit { mode, block }) = visit {
            self.samples[mode].take(m);
            self.by_block.take(mode, block, m);
        }
    }

    /// One frame of the current mode.
    /// `Ok(false)`: every slot of the measurement ring was in flight, so the frame went
    /// unmeasured and is not counted (a browser's answers come between frames: the next UI
    /// frame draws it again; natively each frame waits for its own, so this does not happen).
    fn frame_once(&mut self, gpu: &WindowGpu) -> Result<bool, String> {
        let index = self.mode_index;
        let measured = self.frame >= self.unmeasured_frames();
        let objects_before = gpu.objects_created().unwrap_or(0);
        let pending = &self.pending;
        let (times, arrived) =
            gpu.timed_frame(&self.scene, self.modes[index], &self.target, |id| {
                pending.iter().any(|(p, _)| *p == id)
            })?;
        for m in &arrived {
            if Some(m.id) != times.id {
                self.take_late(m);
            }
        }
        if times.id.is_none() && self.slot_waits < MAX_SLOT_WAITS {
            self.slot_waits += 1;
            return Ok(false);
        }
        self.slot_waits = 0;
        if measured {
            self.samples[index].frame(&times);
            self.by_block.frame(index, self.block, &times);
            let now = gpu.objects_created().unwrap_or(objects_before);
            self.created_while_measuring += now.saturating_sub(objects_before);
        }
        let this_frame = measured.then_some(Visit {
            mode: index,
            block: self.block,
        });
        let mut late = times.id;
        for m in arrived.iter().filter(|m| Some(m.id) == times.id) {
            late = None;
            if let Some(Visit { mode, block }) = this_frame {
                self.samples[mode].take(m);
                self.by_block.take(mode, block, m);
            }
        }
        // A read-back that was slow to map comes with a later frame.
        if let Some(id) = late
            && self.pending.len() < MEASUREMENT_RING
        {
            self.pending.push((id, this_frame));
        }
        let waiting = !measured && gpu.pipelines_building() > 0;
        if waiting && self.extra_warmup < MAX_EXTRA_WARMUP {
            // Its specialised pipeline is on its way: warm up until it draws.
            self.extra_warmup += 1;
        } else {
            self.frame += 1;
            self.frames_done += 1;
        }
        if self.frame >= self.unmeasured_frames() + self.blocks[self.block] {
            // The next mode; after the last, the next block from the floor again.
            self.frame = 0;
            self.extra_warmup = 0;
            self.mode_index += 1;
            if self.mode_index == self.modes.len() {
                self.mode_index = 0;
                self.block += 1;
            }
        }
        Ok(true)
    }

    /// The report and the models' estimates; the target is dropped with the run.
    pub fn finish(self, gpu: &WindowGpu) -> Option<Finished> {
        let rows = self
            .modes
            .iter()
            .zip(&self.samples)
            .enumerate()
            .map(|(i, (&mode, s))| {
                TimingRow::new(&self.case, mode, s).with_blocks(&self.by_block, i, 0)
            })
            .collect();
        let mut report = gpu.timing_report(self.msaa, WARMUP_FRAMES, self.frames, rows)?;
        report.objects_created_while_measuring = self.created_while_measuring;
        Some(Finished {
            report,
            estimates: estimates(&self.modes, &self.by_block),
        })
    }
}

/// Each lit mode's estimate from its blocks' medians over the floor's (the unlit baseline,
/// `modes[0]`) in the same blocks.
fn estimates(modes: &[DrawMode], blocks: &Blocks) -> Vec<(DrawMode, Option<Estimate>)> {
    modes
        .iter()
        .enumerate()
        .filter(|(_, mode)| **mode != DrawMode::UnlitBaseline)
        .map(|(i, &mode)| (mode, blocks.gpu_estimate(i, 0)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_cut_into_blocks_of_at_least_three() {
        assert_eq!(block_sizes(4), [4]);
        assert_eq!(block_sizes(1), [1]);
        assert_eq!(block_sizes(15), [3; 5]);
        assert_eq!(block_sizes(30), [3; 10]);
        assert_eq!(block_sizes(32), [4, 4, 3, 3, 3, 3, 3, 3, 3, 3]);
        // 150 frames: the most blocks, 7 or 8 frames each.
        let sizes = block_sizes(150);
        assert_eq!(sizes.len(), MAX_BLOCKS as usize);
        assert_eq!(sizes.iter().sum::<u32>(), 150);
        assert!(sizes.iter().all(|&n| n == 7 || n == 8), "{sizes:?}");
    }
}
