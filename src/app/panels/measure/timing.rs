//! One model timing in progress: the current scene rendered offscreen with every mode in turn
//! (warm-up frames, then the measured ones), a few frames per UI frame, into a target of its
//! own that is dropped when the run ends. Every frame waits for the GPU, so its read-back is
//! collected at once.

use std::time::{Duration, Instant};

use crate::app::viewport::WindowGpu;
use crate::measure::{CaseInfo, Samples, TimingReport, TimingRow, timed_modes};
use crate::render::{DrawMode, MEASUREMENT_RING, MeasurementId, Msaa, RenderTarget};
use crate::scene::Scene;

/// Unmeasured frames before each mode's measured ones, so caches and clocks settle.
pub const WARMUP_FRAMES: u32 = 2;
/// The most measured frames per mode the window offers.
pub const MAX_FRAMES: u32 = 500;
/// Warm-up frames a mode may add while its specialised pipeline is built, so the measured
/// frames do not time the generic one (bounded, in case a build never comes back).
const MAX_EXTRA_WARMUP: u32 = 600;

pub struct ModelTiming {
    scene: Scene,
    case: CaseInfo,
    msaa: Msaa,
    modes: Vec<DrawMode>,
    /// The mode being rendered.
    mode_index: usize,
    /// Frames of that mode rendered so far, warm-up included.
    frame: u32,
    /// Warm-up frames this mode added while waiting for its pipeline.
    extra_warmup: u32,
    /// Measured frames per mode.
    frames: u32,
    samples: Vec<Samples>,
    /// Our passes whose results have not come back yet (at most the ring's size), with the
    /// mode they measure (`None`: a warm-up frame).
    pending: Vec<(MeasurementId, Option<usize>)>,
    target: RenderTarget,
    /// GPU objects the renderer created during measured frames.
    created_while_measuring: u64,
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
        Ok(Self {
            scene: scene.clone(),
            case: CaseInfo::of(0, name, scene, (size[0], size[1]), gpu.specialisation()),
            msaa,
            samples: modes
                .iter()
                .map(|_| Samples::with_capacity(frames as usize))
                .collect(),
            modes,
            mode_index: 0,
            frame: 0,
            extra_warmup: 0,
            frames,
            pending: Vec::with_capacity(MEASUREMENT_RING),
            target,
            created_while_measuring: 0,
        })
    }

    fn frames_per_mode(&self) -> u32 {
        WARMUP_FRAMES + self.frames
    }

    /// How far the run is, 0 to 1.
    pub fn progress(&self) -> f32 {
        let per_mode = self.frames_per_mode() as f32;
        let done = self.mode_index as f32 * per_mode + self.frame as f32;
        (done / (per_mode * self.modes.len() as f32)).clamp(0.0, 1.0)
    }

    /// The mode being rendered, its position (from 0) and how many modes there are.
    pub fn current(&self) -> (Option<DrawMode>, usize, usize) {
        (
            self.modes.get(self.mode_index).copied(),
            self.mode_index,
            self.modes.len(),
        )
    }

    fn done(&self) -> bool {
        self.mode_index >= self.modes.len()
    }

    /// Renders frames until `budget` is spent (at least one). `Ok(true)`: every mode is done.
    pub fn advance(&mut self, gpu: &WindowGpu, budget: Duration) -> Result<bool, String> {
        let deadline = Instant::now() + budget;
        while !self.done() {
            self.frame_once(gpu)?;
            if Instant::now() >= deadline {
                break;
            }
        }
        Ok(self.done())
    }

    /// One frame of the current mode.
    fn frame_once(&mut self, gpu: &WindowGpu) -> Result<(), String> {
        let index = self.mode_index;
        let measured = self.frame >= WARMUP_FRAMES;
        let objects_before = gpu.objects_created().unwrap_or(0);
        let pending = &self.pending;
        let (times, arrived) =
            gpu.timed_frame(&self.scene, self.modes[index], &self.target, |id| {
                pending.iter().any(|(p, _)| *p == id)
            })?;
        if measured {
            self.samples[index].frame(&times);
            let now = gpu.objects_created().unwrap_or(objects_before);
            self.created_while_measuring += now.saturating_sub(objects_before);
        }
        let this_frame = measured.then_some(index);
        let mut late = times.id;
        for m in &arrived {
            let mode_index = if Some(m.id) == times.id {
                late = None;
                this_frame
            } else {
                self.pending
                    .iter()
                    .position(|(p, _)| *p == m.id)
                    .and_then(|at| self.pending.swap_remove(at).1)
            };
            if let Some(i) = mode_index {
                self.samples[i].take(m);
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
        }
        if self.frame >= self.frames_per_mode() {
            self.mode_index += 1;
            self.frame = 0;
            self.extra_warmup = 0;
        }
        Ok(())
    }

    /// The report; the target is dropped with the run.
    pub fn finish(self, gpu: &WindowGpu) -> Option<TimingReport> {
        let rows = self
            .modes
            .iter()
            .zip(&self.samples)
            .map(|(&mode, s)| TimingRow::new(&self.case, mode, s))
            .collect();
        let mut report = gpu.timing_report(self.msaa, WARMUP_FRAMES, self.frames, rows)?;
        report.objects_created_while_measuring = self.created_while_measuring;
        Some(report)
    }
}
