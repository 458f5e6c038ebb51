//! Recording views, measured or not, and reading the measurements back.

use super::Renderer;
use crate::render::core::target::RenderTarget;
use crate::render::draw_mode::DrawMode;
use crate::render::error::RenderError;
use crate::render::frame::FramePlan;
use crate::render::timing::{MeasurementId, MeasurementSupport, PassMeasurement, SpanRecorder};
use crate::scene::Scene;

impl Renderer {
    /// Records one view of the prepared frame in `mode` (a model, the unlit baseline, a
    /// radiosity view) into `target`, unmeasured. The frame's pre-passes (shadow maps, SSAO)
    /// are recorded with the first view that needs them, so a later view of the same frame in
    /// the same encoder reads them.
    pub fn encode_mode(
        &mut self,
        encoder: &mut wgpu::CommandEncoder,
        mode: impl Into<DrawMode>,
        target: &RenderTarget,
    ) {
        let recorded = self.record(encoder, mode.into(), target, &mut SpanRecorder::off());
        self.note_recorded(recorded);
    }

    fn note_recorded(&mut self, recorded: super::record::PreRecorded) {
        for (done, now) in self.frame.pre_recorded.iter_mut().zip(recorded) {
            *done |= now;
        }
    }

    /// Which measurements [`Renderer::encode_measured`] makes on this device.
    pub fn measurement_support(&self) -> &MeasurementSupport {
        self.measurements.support()
    }

    /// Passes that went unmeasured because every slot of the ring was still in flight, or whose
    /// result was dropped unread.
    pub fn measurements_skipped(&self) -> u64 {
        self.measurements.skipped()
    }

    /// Records a view like [`Renderer::encode_mode`], measured: GPU timestamps and pipeline
    /// statistics where the device has them (see [`Renderer::measurement_support`]).
    ///
    /// After submitting `encoder`, call [`Renderer::mark_submitted`] (or submit with
    /// [`Renderer::submit`]); the result then comes out of [`Renderer::poll_measurements`] a
    /// frame or two later. `None`: all [`crate::render::MEASUREMENT_RING`] slots are still in
    /// flight, so this view is drawn but not measured. Nothing here waits for the GPU or
    /// creates objects.
    pub fn encode_measured(
        &mut self,
        encoder: &mut wgpu::CommandEncoder,
        mode: impl Into<DrawMode>,
        target: &RenderTarget,
    ) -> Option<MeasurementId> {
        let mode = mode.into();
        let Some(measuring) = self.measurements.begin(mode) else {
            self.encode_mode(encoder, mode, target);
            return None;
        };
        let id = measuring.id;
        let mut spans = self.measurements.recorder(&measuring);
        let recorded = self.record(encoder, mode, target, &mut spans);
        if let Some(log) = spans.into_log() {
            self.measurements.finish(encoder, measuring, log);
        }
        self.note_recorded(recorded);
        Some(id)
    }

    /// Submits `encoder` and marks its measurements submitted.
    pub fn submit(&mut self, encoder: wgpu::CommandEncoder) -> wgpu::SubmissionIndex {
        let index = self.queue.submit([encoder.finish()]);
        self.mark_submitted();
        index
    }

    /// Tells the renderer that every encoder given to [`Renderer::encode_measured`] so far has
    /// been submitted, so their results can be read back. (Mapping a read-back buffer before
    /// its copy is submitted would make that submission invalid, hence this explicit step.)
    pub fn mark_submitted(&mut self) {
        self.measurements.mark_submitted();
    }

    /// The measurements that have arrived, oldest first, without waiting: a non-blocking
    /// device poll, then whatever read-backs have finished. For the frame path.
    pub fn poll_measurements(&mut self) -> std::collections::vec_deque::Drain<'_, PassMeasurement> {
        // A failed non-blocking poll only means nothing new has arrived.
        let _ = self.device.poll(wgpu::PollType::Poll);
        self.measurements.collect();
        self.measurements.drain()
    }

    /// Waits for the GPU to finish everything submitted, then returns every measurement of a
    /// submitted pass. For benchmarks and tests, not the frame path.
    pub fn wait_measurements(
        &mut self,
    ) -> Result<std::collections::vec_deque::Drain<'_, PassMeasurement>, RenderError> {
        // A mapping callback can come one poll after its submission finished: poll until no
        // read-back is in flight (bounded, so a lost device cannot hang the caller).
        for _ in 0..1000 {
            self.device
                .poll(wgpu::PollType::wait_indefinitely())
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            self.measurements.collect();
            if !self.measurements.mapping_in_flight() {
                break;
            }
            crate::platform::tasks::pause(std::time::Duration::from_millis(1));
        }
        Ok(self.measurements.drain())
    }

    /// The measurements that have arrived after the platform let those in flight arrive:
    /// natively it waits for them, as [`Renderer::wait_measurements`] does; a browser cannot
    /// wait, and those still on their way come with a later call. For the window's timing run.
    pub fn settle_measurements(
        &mut self,
    ) -> Result<std::collections::vec_deque::Drain<'_, PassMeasurement>, RenderError> {
        let measurements = &self.measurements;
        crate::platform::gpu::settle(&self.device, &|| measurements.all_answered())
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        self.measurements.collect();
        Ok(self.measurements.drain())
    }

    /// Prepares, draws (measured) and submits one frame; the result comes out of
    /// [`Renderer::poll_measurements`] or [`Renderer::wait_measurements`].
    pub fn render_measured(
        &mut self,
        scene: &Scene,
        mode: impl Into<DrawMode>,
        target: &RenderTarget,
    ) -> Result<Option<MeasurementId>, RenderError> {
        let mode = mode.into();
        self.prepare(scene, &FramePlan::of(target, &[mode]))?;
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("Renderer::render_measured"),
            });
        let id = self.encode_measured(&mut encoder, mode, target);
        self.submit(encoder);
        Ok(id)
    }
}
