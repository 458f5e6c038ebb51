//! What one mode measured in one case, frame by frame.

use super::FrameTimes;
use crate::render::{PassMeasurement, PipelineCounts};

/// Every value one mode measured in one case. GPU times and counts hold only the frames the
/// device measured (none where it cannot), so a missing value is never recorded as zero.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Samples {
    pub gpu_ms: Vec<f64>,
    pub wall_ms: Vec<f64>,
    pub cpu_ms: Vec<f64>,
    pub counts: Vec<PipelineCounts>,
    /// All shadow-map depth passes of a frame summed, for the frames that had some and whose
    /// timestamps came back.
    pub shadow_ms: Vec<f64>,
    /// Depth passes per frame (one per directional or spot light, six per point light), for
    /// every frame whose read-back came back, 0 included: known even without timestamps.
    pub shadow_passes: Vec<u32>,
    /// The ambient-occlusion passes (pre-pass to blur), for the frames that ran them and
    /// whose timestamps came back.
    pub ao_ms: Vec<f64>,
}

impl Samples {
    /// Room for `frames` frames, so measuring does not allocate.
    pub fn with_capacity(frames: usize) -> Self {
        Self {
            gpu_ms: Vec::with_capacity(frames),
            wall_ms: Vec::with_capacity(frames),
            cpu_ms: Vec::with_capacity(frames),
            counts: Vec::with_capacity(frames),
            shadow_ms: Vec::with_capacity(frames),
            shadow_passes: Vec::with_capacity(frames),
            ao_ms: Vec::with_capacity(frames),
        }
    }

    /// A measured frame's CPU-clock times.
    pub fn frame(&mut self, times: &FrameTimes) {
        self.cpu_ms.push(times.cpu_ms);
        self.wall_ms.push(times.wall_ms);
    }

    /// A measured frame's read-back: its GPU times (scene, shadow and AO passes) and counts,
    /// where the device has them and the passes ran.
    pub fn take(&mut self, measurement: &PassMeasurement) {
        if let Some(ms) = measurement.gpu_time.ms() {
            self.gpu_ms.push(ms);
        }
        if let Some(counts) = measurement.stats.counts() {
            self.counts.push(counts);
        }
        if let Some(ms) = measurement.shadow.as_ref().and_then(|t| t.ms()) {
            self.shadow_ms.push(ms);
        }
        self.shadow_passes.push(measurement.shadow_passes);
        if let Some(ms) = measurement.ao.as_ref().and_then(|t| t.ms()) {
            self.ao_ms.push(ms);
        }
    }

    /// Frames whose GPU measurement came back.
    pub fn measured_frames(&self) -> usize {
        self.gpu_ms.len().max(self.counts.len())
    }
}
