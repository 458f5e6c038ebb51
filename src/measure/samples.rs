//! What one mode measured in one case, frame by frame.

use super::FrameTimes;
use crate::render::{PassMeasurement, PipelineCounts, SCENE_SPAN};

/// Every value one mode measured in one case. GPU times and counts hold only the frames the
/// device measured (none where it cannot), so a missing value is never recorded as zero.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Samples {
    pub wall_ms: Vec<f64>,
    pub cpu_ms: Vec<f64>,
    pub counts: Vec<PipelineCounts>,
    /// The GPU spans the frames recorded, by name, in the order each was first seen.
    pub spans: Vec<SpanSamples>,
}

/// One span's samples: its time in the frames where it was timed, and its passes in every
/// frame that recorded it (known even without timestamps).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SpanSamples {
    pub name: &'static str,
    pub ms: Vec<f64>,
    pub passes: Vec<u32>,
}

impl SpanSamples {
    /// `name`'s samples: `ms` and `passes` as measured.
    pub fn new(name: &'static str, ms: &[f64], passes: &[u32]) -> Self {
        Self {
            name,
            ms: ms.to_vec(),
            passes: passes.to_vec(),
        }
    }
}

impl Samples {
    /// Room for `frames` frames, so measuring does not allocate (beyond each span's first
    /// frame).
    pub fn with_capacity(frames: usize) -> Self {
        Self {
            wall_ms: Vec::with_capacity(frames),
            cpu_ms: Vec::with_capacity(frames),
            counts: Vec::with_capacity(frames),
            spans: Vec::with_capacity(8),
        }
    }

    /// A measured frame's CPU-clock times.
    pub fn frame(&mut self, times: &FrameTimes) {
        self.cpu_ms.push(times.cpu_ms);
        self.wall_ms.push(times.wall_ms);
    }

    /// A measured frame's read-back: each span's GPU time (where timed) and passes, and the
    /// scene pass's counts (where the device has them).
    pub fn take(&mut self, measurement: &PassMeasurement) {
        if let Some(counts) = measurement.stats.counts() {
            self.counts.push(counts);
        }
        for span in &measurement.spans {
            let index = match self.spans.iter().position(|s| s.name == span.name) {
                Some(index) => index,
                None => {
                    // As much room as the frames were given (see `with_capacity`).
                    let frames = self.cpu_ms.capacity();
                    self.spans.push(SpanSamples {
                        name: span.name,
                        ms: Vec::with_capacity(frames),
                        passes: Vec::with_capacity(frames),
                    });
                    self.spans.len() - 1
                }
            };
            let samples = &mut self.spans[index];
            if let Some(ms) = span.time.ms() {
                samples.ms.push(ms);
            }
            samples.passes.push(span.passes);
        }
    }

    /// The samples of span `name`, if any frame recorded it.
    pub fn span(&self, name: &str) -> Option<&SpanSamples> {
        self.spans.iter().find(|s| s.name == name)
    }

    /// The scene pass's GPU times (empty where none were timed).
    pub fn scene_ms(&self) -> &[f64] {
        self.span(SCENE_SPAN).map_or(&[], |s| &s.ms)
    }

    /// Frames whose GPU measurement came back with a value: the scene pass timed, or counts.
    pub fn measured_frames(&self) -> usize {
        self.scene_ms().len().max(self.counts.len())
    }
}
