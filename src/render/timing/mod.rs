//! Timing passes on the GPU by name, like bevy's `time_span(encoder, "ssao")`.
//!
//! Whatever records a render pass of a measured frame asks a [`SpanRecorder`] for that pass's
//! timestamp writes by name: `spans.pass("shadow")`. A frame's result is a [`PassMeasurement`]
//! holding a list of [`GpuSpan`]s in the order they were first recorded; passes of the same
//! name in one frame are summed and counted. So a new timed pass is one call where it is
//! recorded, and no measurement, plot or bench code changes. A pass left out because its
//! earlier result still holds (the shadow maps of a still scene) is reported as skipped
//! (`spans.skip("shadow", "nothing moved")`, [`SkippedSpan`]), not as a span of no cost.
//!
//! - `measurement`: the result's types ([`PassMeasurement`], [`GpuSpan`], [`GpuTime`], …);
//! - `spans`: the recorder and the per-frame log of which pass wrote which timestamps;
//! - `ring`: the query sets and read-back buffers, made once, that carry results back
//!   without stalling a frame.
//!
//! This module knows no feature (shadows, AO, …): it only sees names. A missing device
//! feature is reported as [`GpuTime::Unsupported`] / [`PipelineStats::Unsupported`], a pass
//! beyond [`MAX_TIMED_PASSES`] as [`GpuTime::OverCapacity`], never as zeros.

mod measurement;
mod ring;
mod spans;

pub use measurement::{
    GpuSpan, GpuTime, MeasurementId, MeasurementSupport, PassMeasurement, PassTimestamps,
    PipelineCounts, PipelineStats, SCENE_SPAN, SkippedSpan,
};
pub(crate) use ring::GpuMeasurements;
pub use ring::MEASUREMENT_RING;
pub use spans::MAX_TIMED_PASSES;
pub(crate) use spans::SpanRecorder;
