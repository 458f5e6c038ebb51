//! One timed frame, the same for the bench and the window.

use crate::platform::time::Instant;

use super::cpu_time::process_cpu_time;
use crate::render::{DrawMode, FramePlan, MeasurementId, RenderError, RenderTarget, Renderer};
use crate::scene::Scene;

#[derive(Debug, thiserror::Error)]
pub enum MeasureError {
    #[error(transparent)]
    Render(#[from] RenderError),
    #[error("waiting for the GPU failed: {0}")]
    Wait(#[from] wgpu::PollError),
}

/// What one frame cost on the CPU clock.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameTimes {
    /// The renderer's prepare + encode, ms.
    pub cpu_ms: f64,
    /// From submit until the GPU finished that submission, ms.
    pub wall_ms: f64,
    /// The process's user + system CPU time over the whole frame, every thread (a software
    /// adapter's rasteriser included), ms; `None` where the platform cannot tell (see
    /// [`super::cpu_time`]).
    pub process_cpu_ms: Option<f64>,
    /// The pass's measurement, to match with its read-back; `None` when every measurement
    /// slot was in flight (the frame was drawn, not measured on the GPU).
    pub id: Option<MeasurementId>,
}

/// Draws one measured frame of `scene` with `mode` into `target` and waits for the GPU, so
/// the next frame starts on an idle GPU and this one's read-back can be collected at once.
/// (A browser cannot wait: there `wall_ms` is the submission's CPU side only, and the
/// read-back comes a frame or more later.)
pub fn timed_frame(
    renderer: &mut Renderer,
    scene: &Scene,
    mode: DrawMode,
    target: &RenderTarget,
) -> Result<FrameTimes, MeasureError> {
    let cpu_before = process_cpu_time();
    let start = Instant::now();
    renderer.prepare(scene, &FramePlan::of(target, &[mode]))?;
    let mut encoder = renderer
        .device()
        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("measure::timed_frame"),
        });
    let id = renderer.encode_measured(&mut encoder, mode, target);
    let cpu = start.elapsed();
    let submitted = Instant::now();
    let index = renderer.submit(encoder);
    crate::platform::gpu::wait_for_submission(renderer.device(), index)?;
    let wall = submitted.elapsed();
    let process_cpu = match (cpu_before, process_cpu_time()) {
        (Some(before), Some(after)) => Some(after.saturating_sub(before).as_secs_f64() * 1000.0),
        _ => None,
    };
    Ok(FrameTimes {
        cpu_ms: cpu.as_secs_f64() * 1000.0,
        wall_ms: wall.as_secs_f64() * 1000.0,
        process_cpu_ms: process_cpu,
        id,
    })
}
