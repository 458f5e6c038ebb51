//! A shot in parts, for work in slices of a frame (a browser, where no GPU answer comes within
//! the call and nothing may wait for one): each hemicube is drawn and its read-back mapped in
//! one slice, and summed in a later one once the map has come back. The sums are the ones
//! [`HemicubeFormFactors::shoot`] makes, hemicube by hemicube in the same order.

use std::sync::mpsc::{self, Receiver};
use std::time::Duration;

use super::{HemicubeFormFactors, views};
use crate::platform::runner::Budget;
use crate::radiosity::RowPart;
use crate::render::error::RenderError;

/// Where a read-back's `map_async` answers (a channel, as the blocking shot's: no lock).
type MapAnswer = Receiver<Result<(), wgpu::BufferAsyncError>>;

/// A shot under way.
pub(super) struct PartialShot {
    shooter: usize,
    /// The next hemicube to draw (or the one being read back).
    next: usize,
    /// The read-back being waited for.
    mapping: Option<MapAnswer>,
    gpu_time: Option<Duration>,
}

impl HemicubeFormFactors {
    /// One unit a hemicube; `Waiting` while its read-back is on its way.
    pub(super) fn shoot_part(
        &mut self,
        shooter: usize,
        out: &mut [f32],
        budget: &mut Budget,
    ) -> Result<RowPart, RenderError> {
        let mut shot = match self.partial.take() {
            Some(shot) if shot.shooter == shooter => shot,
            _ => {
                let patch = &self.mesh.patches[shooter];
                super::samples::sample_points(
                    patch,
                    &self.mesh.vertices,
                    self.shooter_samples,
                    &mut self.points,
                );
                self.sums.fill(0.0);
                PartialShot {
                    shooter,
                    next: 0,
                    mapping: None,
                    gpu_time: self.pass.has_timestamps().then_some(Duration::ZERO),
                }
            }
        };
        let weight = 1.0 / self.points.len() as f64;
        let readback_error = |e: &dyn std::fmt::Display| RenderError::Readback(e.to_string());
        loop {
            if let Some(mapping) = &shot.mapping {
                self.device
                    .poll(wgpu::PollType::Poll)
                    .map_err(|e| readback_error(&e))?;
                // Empty until the map has come; a dropped sender (no answer ever) is an error.
                let answer = match mapping.try_recv() {
                    Ok(answer) => Some(answer),
                    Err(mpsc::TryRecvError::Empty) => None,
                    Err(e @ mpsc::TryRecvError::Disconnected) => return Err(readback_error(&e)),
                };
                let Some(answer) = answer else {
                    self.partial = Some(shot);
                    return Ok(RowPart::Waiting);
                };
                answer.map_err(|e| readback_error(&e))?;
                let readback = self.pass.readback.clone();
                let time = self.add(&readback.slice(..), weight);
                readback.unmap();
                shot.gpu_time = shot.gpu_time.zip(time?).map(|(a, b)| a + b);
                shot.mapping = None;
                shot.next += 1;
                budget.spend(1);
            }
            if shot.next == self.points.len() {
                self.last_gpu_time = shot.gpu_time;
                for (o, &s) in out.iter_mut().zip(&self.sums) {
                    *o = s as f32;
                }
                if let Some(own) = out.get_mut(shooter) {
                    *own = 0.0;
                }
                return Ok(RowPart::Complete);
            }
            if !budget.left() {
                self.partial = Some(shot);
                return Ok(RowPart::Partial);
            }
            let patch = &self.mesh.patches[shooter];
            let side = patch.area.max(0.0).sqrt() / self.shooter_samples as f32;
            let faces = views::face_uniforms(patch, self.points[shot.next], side, shooter as u32);
            let mut encoder = self
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("HemicubeFormFactors::encoder"),
                });
            self.pass.encode(&self.queue, &mut encoder, &faces);
            self.queue.submit([encoder.finish()]);
            let (sender, answer) = mpsc::channel();
            self.pass
                .readback
                .slice(..)
                .map_async(wgpu::MapMode::Read, move |result| {
                    let _ = sender.send(result);
                });
            shot.mapping = Some(answer);
        }
    }
}
