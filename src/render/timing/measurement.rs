//! What a measured frame's result is made of: named spans of GPU time and the scene pass's
//! pipeline statistics.

use crate::render::context::describe_adapter;
use crate::render::draw_mode::DrawMode;

/// The span of the scene pass: the pass every measured mode draws, whose pipeline statistics
/// are [`PassMeasurement::stats`] and to which reports compare the models.
pub const SCENE_SPAN: &str = "scene";

/// Which measurements this device can make.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MeasurementSupport {
    /// `describe_adapter` of the device's adapter, for "not supported by …".
    pub adapter: String,
    pub timestamps: bool,
    pub pipeline_statistics: bool,
}

impl MeasurementSupport {
    pub fn of(device: &wgpu::Device) -> Self {
        let features = device.features();
        Self {
            adapter: describe_adapter(&device.adapter_info()),
            timestamps: features.contains(wgpu::Features::TIMESTAMP_QUERY),
            pipeline_statistics: features.contains(wgpu::Features::PIPELINE_STATISTICS_QUERY),
        }
    }

    pub fn any(&self) -> bool {
        self.timestamps || self.pipeline_statistics
    }
}

/// A span's start and end timestamps, in GPU ticks. For several passes summed (the shadow
/// passes of a frame), `begin` is the first one's and `end − begin` the sum of their durations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PassTimestamps {
    pub begin: u64,
    pub end: u64,
    /// Nanoseconds per tick (`Queue::get_timestamp_period`).
    pub period_ns: f32,
}

impl PassTimestamps {
    pub fn ticks(&self) -> u64 {
        self.end.saturating_sub(self.begin)
    }

    pub fn ms(&self) -> f64 {
        self.ticks() as f64 * f64::from(self.period_ns) / 1.0e6
    }
}

/// How long a span took on the GPU.
#[derive(Clone, Debug, PartialEq)]
pub enum GpuTime {
    Measured(PassTimestamps),
    /// The device has no timestamp queries.
    Unsupported {
        adapter: String,
    },
    /// Some of the span's passes came after the frame's `MAX_TIMED_PASSES` timed passes and
    /// were not timed, so no sum is given (a sum of the others would be too small).
    OverCapacity {
        untimed_passes: u32,
    },
}

impl GpuTime {
    pub fn ms(&self) -> Option<f64> {
        match self {
            GpuTime::Measured(t) => Some(t.ms()),
            GpuTime::Unsupported { .. } | GpuTime::OverCapacity { .. } => None,
        }
    }
}

/// One named span of a measured frame: every pass recorded under `name`, summed.
#[derive(Clone, Debug, PartialEq)]
pub struct GpuSpan {
    /// As given to `SpanRecorder::pass`, e.g. [`SCENE_SPAN`], "shadow", "ssao".
    pub name: &'static str,
    pub time: GpuTime,
    /// How many render passes the span sums (e.g. one per shadow-map layer drawn); known even
    /// where their time is not.
    pub passes: u32,
}

/// A pass a measured frame left out because its result from an earlier frame still holds (the
/// shadow maps of a still scene): shown as skipped, never as a pass that cost nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SkippedSpan {
    /// The span it would have been timed under, e.g. "shadow".
    pub name: &'static str,
    /// Why, for people: "nothing moved".
    pub reason: &'static str,
}

/// Pipeline statistics of the scene pass (all draws in it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PipelineCounts {
    pub vertex_invocations: u64,
    /// Primitives that reached the clipper (every assembled triangle, before culling).
    pub clipper_invocations: u64,
    /// Primitives the clipper passed on to the rasteriser.
    pub clipper_primitives_out: u64,
    pub fragment_invocations: u64,
}

#[derive(Clone, Debug, PartialEq)]
pub enum PipelineStats {
    Measured(PipelineCounts),
    /// The device has no pipeline-statistics queries.
    Unsupported {
        adapter: String,
    },
}

impl PipelineStats {
    pub fn counts(&self) -> Option<PipelineCounts> {
        match self {
            PipelineStats::Measured(c) => Some(*c),
            PipelineStats::Unsupported { .. } => None,
        }
    }
}

/// Names one measured frame: returned by `Renderer::encode_measured`, repeated in its result.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct MeasurementId(pub u64);

/// What one measured frame's passes cost on the GPU.
#[derive(Clone, Debug, PartialEq)]
pub struct PassMeasurement {
    pub id: MeasurementId,
    pub mode: DrawMode,
    /// Every span the frame recorded, in the order of each one's first pass. A pass that did
    /// not run has no span (never a zero time).
    pub spans: Vec<GpuSpan>,
    /// The spans whose passes the frame skipped, their earlier result still holding; none of
    /// them is in `spans`.
    pub skipped: Vec<SkippedSpan>,
    /// The scene pass alone.
    pub stats: PipelineStats,
}

impl PassMeasurement {
    /// The span called `name`, if any pass of that name ran.
    pub fn span(&self, name: &str) -> Option<&GpuSpan> {
        self.spans.iter().find(|s| s.name == name)
    }

    /// Why the frame skipped span `name`'s passes, if it did.
    pub fn skipped(&self, name: &str) -> Option<&'static str> {
        self.skipped
            .iter()
            .find(|s| s.name == name)
            .map(|s| s.reason)
    }

    /// The scene pass's time: `None` only where it did not run.
    pub fn scene_time(&self) -> Option<&GpuTime> {
        self.span(SCENE_SPAN).map(|s| &s.time)
    }
}
