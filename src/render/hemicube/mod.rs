//! GPU hemicube form factors (Cohen & Greenberg 1985): for each shot the scene is drawn from
//! the shooter's centre into the five faces of a hemicube with patch ids, and each patch's
//! share is the sum of the delta form factors of the texels that see it.
//!
//! - [`delta_factors`]: the ΔF table and where the faces lie in the id texture;
//! - [`samples`]: where on the shooter the hemicubes stand (its centre, classically);
//! - [`views`]: the five cameras of a hemicube and their uniforms;
//! - [`pass`]: the GPU objects, made once, and the recording of a shot.
//!
//! Everything on the GPU is made in [`HemicubeFormFactors::new`]; per hemicube a shot writes
//! uniforms, submits one render pass (a viewport per face) and a copy, waits for the
//! read-back and sums on the CPU.

mod delta_factors;
mod pass;
mod samples;
mod sliced;
mod views;

pub use samples::SHOOTER_SAMPLES;

use std::sync::Arc;
use std::sync::mpsc;
use std::time::Duration;

use glam::Vec3;

use delta_factors::{FaceLayout, delta_form_factors};
use pass::HemicubePass;

use super::core::{Creator, ResourceCounts};
use super::shaders::{Module, ShaderSource, embedded_source};
use crate::platform::runner::Budget;
use crate::radiosity::{FormFactors, PatchMesh, RadiosityError, RowPart};
use crate::render::error::RenderError;
use crate::scene::{FormFactorMethod, HEMICUBE_RESOLUTIONS};

/// Form factors from a GPU hemicube, for one [`PatchMesh`].
pub struct HemicubeFormFactors {
    device: wgpu::Device,
    queue: wgpu::Queue,
    mesh: Arc<PatchMesh>,
    pass: HemicubePass,
    /// ΔF per texel of the id texture, summing to 1.
    delta: Vec<f32>,
    /// Per-patch sums of a shot, in f64 (a patch may collect ~10⁶ tiny terms); reused.
    sums: Vec<f64>,
    counts: ResourceCounts,
    last_gpu_time: Option<Duration>,
    /// Hemicubes per side of a shooter: n² per shot, averaged.
    shooter_samples: u32,
    /// Where they stand this shot; reused.
    points: Vec<Vec3>,
    /// A shot done in parts (`sliced.rs`).
    partial: Option<sliced::PartialShot>,
}

impl HemicubeFormFactors {
    /// Uploads `mesh`'s triangles and makes every GPU object the shots need. `resolution` is
    /// the top face's side in texels: a power of two in [`HEMICUBE_RESOLUTIONS`] whose id
    /// texture (`resolution` × 3·`resolution`) fits the device.
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        mesh: Arc<PatchMesh>,
        resolution: u32,
    ) -> Result<Self, RenderError> {
        let source = embedded_source(Module::Hemicube);
        Self::with_source(device, queue, mesh, resolution, &source)
    }

    /// As [`HemicubeFormFactors::new`], with the hemicube module from `source` (live editing:
    /// the window's shader set, composed and checked by [`crate::render::shaders::ShaderSet::compose`]).
    pub fn with_source(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        mesh: Arc<PatchMesh>,
        resolution: u32,
        source: &ShaderSource,
    ) -> Result<Self, RenderError> {
        let max = max_resolution(device);
        if !(resolution.is_power_of_two() && HEMICUBE_RESOLUTIONS.contains(&resolution))
            || resolution > max
        {
            return Err(RenderError::HemicubeResolution { resolution, max });
        }
        let layout = FaceLayout { resolution };
        let mut counts = ResourceCounts::default();
        let mut creator = Creator::new(device, &mut counts);
        let pass = HemicubePass::new(&mut creator, queue, &mesh, layout, &source.source)?;
        Ok(Self {
            device: device.clone(),
            queue: queue.clone(),
            sums: vec![0.0; mesh.patches.len()],
            mesh,
            pass,
            delta: delta_form_factors(layout),
            counts,
            last_gpu_time: None,
            shooter_samples: 1,
            points: Vec::with_capacity(16),
            partial: None,
        })
    }

    /// Stands n × n hemicubes on each shooter and averages them (clamped to
    /// [`SHOOTER_SAMPLES`]): 1, the default, is Cohen & Greenberg's hemicube at the centre;
    /// more integrate over the shooter's area, which keeps reciprocity between close patches,
    /// at n² times the cost.
    pub fn set_shooter_samples(&mut self, per_side: u32) {
        self.shooter_samples = per_side.clamp(*SHOOTER_SAMPLES.start(), *SHOOTER_SAMPLES.end());
    }

    pub fn shooter_samples(&self) -> u32 {
        self.shooter_samples
    }

    /// The top face's side in texels.
    pub fn resolution(&self) -> u32 {
        self.pass.layout.resolution
    }

    /// The last shot's time on the GPU (its render passes, one per hemicube, from timestamp
    /// queries); `None` where the device has no timestamps, or before the first shot.
    pub fn last_gpu_time(&self) -> Option<Duration> {
        self.last_gpu_time
    }

    /// Every GPU object made so far: all of them in [`HemicubeFormFactors::new`], none per shot.
    pub fn resource_counts(&self) -> ResourceCounts {
        self.counts
    }

    fn shoot(&mut self, shooter: usize, out: &mut [f32]) -> Result<(), RenderError> {
        let patch = &self.mesh.patches[shooter];
        samples::sample_points(
            patch,
            &self.mesh.vertices,
            self.shooter_samples,
            &mut self.points,
        );
        let side = patch.area.max(0.0).sqrt() / self.shooter_samples as f32;
        let weight = 1.0 / self.points.len() as f64;
        self.sums.fill(0.0);
        let mut gpu_time = self.pass.has_timestamps().then_some(Duration::ZERO);
        for k in 0..self.points.len() {
            let patch = &self.mesh.patches[shooter];
            let faces = views::face_uniforms(patch, self.points[k], side, shooter as u32);
            let time = self.render_and_add(&faces, weight)?;
            gpu_time = gpu_time.zip(time).map(|(a, b)| a + b);
        }
        self.last_gpu_time = gpu_time;
        for (o, &s) in out.iter_mut().zip(&self.sums) {
            *o = s as f32;
        }
        if let Some(own) = out.get_mut(shooter) {
            *own = 0.0;
        }
        Ok(())
    }

    /// Draws one hemicube, waits for its ids and adds `weight` × each texel's ΔF to the patch
    /// it sees. Returns its GPU time where the device has timestamps.
    fn render_and_add(
        &mut self,
        faces: &[views::FaceUniforms; 5],
        weight: f64,
    ) -> Result<Option<Duration>, RenderError> {
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("HemicubeFormFactors::encoder"),
            });
        self.pass.encode(&self.queue, &mut encoder, faces);
        self.queue.submit([encoder.finish()]);

        let readback = self.pass.readback.clone();
        let slice = readback.slice(..);
        let (sender, receiver) = mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            let _ = sender.send(result);
        });
        let readback_error = |e: &dyn std::fmt::Display| RenderError::Readback(e.to_string());
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| readback_error(&e))?;
        receiver
            .recv()
            .map_err(|e| readback_error(&e))?
            .map_err(|e| readback_error(&e))?;
        let time = self.add(&slice, weight);
        readback.unmap();
        time
    }

    fn add(
        &mut self,
        slice: &wgpu::BufferSlice<'_>,
        weight: f64,
    ) -> Result<Option<Duration>, RenderError> {
        let data = slice
            .get_mapped_range()
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let width = self.pass.layout.width() as usize;
        let rows = data.chunks_exact(self.pass.bytes_per_row as usize);
        for (row, delta) in rows.zip(self.delta.chunks_exact(width)) {
            for (texel, &f) in row[..width * 4].chunks_exact(4).zip(delta) {
                let id = u32::from_le_bytes([texel[0], texel[1], texel[2], texel[3]]);
                // 0: nothing there, or a receiver's back.
                if let Some(sum) = (id as usize)
                    .checked_sub(1)
                    .and_then(|j| self.sums.get_mut(j))
                {
                    *sum += weight * f64::from(f);
                }
            }
        }
        if !self.pass.has_timestamps() {
            return Ok(None);
        }
        let at = self.pass.timestamp_offset as usize;
        let tick = |k: usize| {
            let mut bytes = [0u8; 8];
            bytes.copy_from_slice(&data[at + 8 * k..at + 8 * k + 8]);
            u64::from_le_bytes(bytes)
        };
        let ns = tick(1).saturating_sub(tick(0)) as f64 * f64::from(self.pass.period_ns());
        Ok(Some(Duration::from_nanos(ns as u64)))
    }
}

/// The largest resolution whose id texture (3 faces' worth of rows) this device can hold.
fn max_resolution(device: &wgpu::Device) -> u32 {
    let limit = device.limits().max_texture_dimension_2d / 3;
    let pow2 = if limit == 0 {
        0
    } else {
        1 << (31 - limit.leading_zeros())
    };
    pow2.min(*HEMICUBE_RESOLUTIONS.end())
}

impl FormFactors for HemicubeFormFactors {
    fn row(&mut self, shooter: usize, out: &mut [f32]) -> Result<(), RadiosityError> {
        if shooter >= self.mesh.patches.len() {
            return Err(RadiosityError::FormFactors(format!(
                "patch {shooter} is not in the mesh ({} patches)",
                self.mesh.patches.len()
            )));
        }
        self.partial = None;
        self.shoot(shooter, out)
            .map_err(|e| RadiosityError::FormFactors(e.to_string()))
    }

    /// A unit per hemicube, never waiting for the GPU (`sliced.rs`).
    fn row_part(
        &mut self,
        shooter: usize,
        out: &mut [f32],
        budget: &mut Budget,
    ) -> Result<RowPart, RadiosityError> {
        if shooter >= self.mesh.patches.len() {
            return Err(RadiosityError::FormFactors(format!(
                "patch {shooter} is not in the mesh ({} patches)",
                self.mesh.patches.len()
            )));
        }
        self.shoot_part(shooter, out, budget)
            .map_err(|e| RadiosityError::FormFactors(e.to_string()))
    }

    fn method(&self) -> FormFactorMethod {
        FormFactorMethod::Hemicube
    }
}
