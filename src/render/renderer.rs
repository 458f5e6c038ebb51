//! The scene renderer: reads a [`Scene`] and draws it with one shading model into a
//! [`RenderTarget`]. It knows nothing of windows or egui, so the command line, the tests and
//! the app's viewport all draw through this same code.

mod live_editing;
mod record;

use std::sync::atomic::Ordering;

use glam::Vec3;

use super::ambient_occlusion::AmbientOcclusion;
use super::draw_constants::{DrawConstants, Specialisation};
use super::markers::{BOXES_PER_MARKER, marker_boxes};
use super::mesh_cache::MeshCache;
use super::pipelines::{PassKind, Pipelines};
use super::radiosity_view::RadiosityDraw;
use super::resources::{Creator, ResourceCounts};
use super::shadow::{ShadowMapView, Shadows};
use super::specialised::{SpecialisedPipelines, SpecialisedStats};
use super::timing::{
    GpuMeasurements, MeasurementId, MeasurementSupport, PassMeasurement, SpanRecorder,
};
use super::uniforms::{FrameUniforms, ObjectUniforms};
use super::wireframe::WireframeKind;
use super::{DrawMode, RenderError, RenderTarget};
use crate::radiosity::RadiosityFrame;
use crate::scene::{Light, MAX_LIGHTS, MeshKind, Scene};
use crate::shading::ShadingModel;

/// Objects one frame can draw (light markers come on top of these).
pub const MAX_OBJECTS: usize = 256;
const OBJECT_SLOTS: usize = MAX_OBJECTS + MAX_LIGHTS * BOXES_PER_MARKER;
/// Dynamic uniform offsets must be multiples of 256 bytes on every adapter.
const OBJECT_SLOT_SIZE: u64 = 256;
const MARKER_MESH: MeshKind = MeshKind::Cube { subdivisions: 1 };

/// One draw of the prepared frame.
#[derive(Clone)]
struct Draw {
    mesh: MeshKind,
    slot: u32,
    lit: bool,
    /// Drawn into the shadow maps (never a light marker).
    casts: bool,
}

pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    pipelines: Pipelines,
    /// Pipelines built for this scene's draw constants; the generic ones draw until they are.
    specialised: SpecialisedPipelines,
    specialisation: Specialisation,
    /// What the prepared frame holds constant across its draws.
    constants: DrawConstants,
    frame_buffer: wgpu::Buffer,
    frame_bind_group: wgpu::BindGroup,
    object_buffer: wgpu::Buffer,
    object_bind_group: wgpu::BindGroup,
    meshes: MeshCache,
    /// Reused every frame: the object slots' bytes and the draw list.
    object_bytes: Vec<u8>,
    draws: Vec<Draw>,
    background: Vec3,
    wireframe: bool,
    /// A validation error while the pipelines were built at start-up.
    startup_error: Option<String>,
    /// Every GPU object created so far, mesh buffers and measurement slots included.
    created: ResourceCounts,
    measurements: GpuMeasurements,
    shadows: Shadows,
    /// The prepared frame's shadow maps are recorded: a second encode of the same frame (the
    /// split view's B) reads them instead of drawing them again.
    maps_recorded: std::sync::atomic::AtomicBool,
    /// Screen-space ambient occlusion: its passes run before the scene pass, which reads the
    /// result in group 3.
    ao: AmbientOcclusion,
    /// The radiosity solution the radiosity draw modes show.
    radiosity: RadiosityDraw,
}

impl Renderer {
    /// Builds every pipeline and buffer the renderer will use.
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Self {
        let mut created = ResourceCounts::default();
        let mut creator = Creator::new(device, &mut created);
        // Caught, so a broken built-in shader is reported with what was being built instead of
        // reaching the uncaught-error handler.
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let ao = AmbientOcclusion::new(&mut creator, queue);
        let pipelines = Pipelines::new(&mut creator, &ao.apply_layout, ao.off_group());
        let startup_error = pollster::block_on(scope.pop())
            .map(|e| format!("creating the render pipelines failed: {e}"));
        if let Some(message) = &startup_error {
            log::error!("{message}");
        }
        let frame_buffer = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("Renderer::frame_uniforms"),
            size: std::mem::size_of::<FrameUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let object_buffer = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("Renderer::object_uniforms"),
            size: OBJECT_SLOT_SIZE * OBJECT_SLOTS as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let frame_bind_group = creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("Renderer::frame_bind_group"),
            layout: &pipelines.frame_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: frame_buffer.as_entire_binding(),
            }],
        });
        let object_bind_group = creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("Renderer::object_bind_group"),
            layout: &pipelines.object_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &object_buffer,
                    offset: 0,
                    size: wgpu::BufferSize::new(std::mem::size_of::<ObjectUniforms>() as u64),
                }),
            }],
        });
        let measurements = GpuMeasurements::new(&mut creator, queue);
        let shadows = Shadows::new(&mut creator, &pipelines);
        let specialised =
            SpecialisedPipelines::new(&mut creator, queue, &pipelines, shadows.bind_group());
        Self {
            device: device.clone(),
            queue: queue.clone(),
            pipelines,
            specialised,
            specialisation: Specialisation::default(),
            constants: DrawConstants::of(&Scene::default()),
            frame_buffer,
            frame_bind_group,
            object_buffer,
            object_bind_group,
            meshes: MeshCache::default(),
            object_bytes: Vec::with_capacity(OBJECT_SLOT_SIZE as usize * OBJECT_SLOTS),
            draws: Vec::with_capacity(OBJECT_SLOTS),
            background: Vec3::ZERO,
            wireframe: false,
            startup_error,
            created,
            measurements,
            shadows,
            maps_recorded: std::sync::atomic::AtomicBool::new(false),
            ao,
            radiosity: RadiosityDraw::default(),
        }
    }

    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    /// Generic render pipelines, built at start-up (specialised ones are in
    /// [`Renderer::specialised_stats`]).
    pub fn pipeline_count(&self) -> usize {
        self.pipelines.count()
    }

    /// Whether draws use pipelines specialised for the scene's constants, and how they are
    /// built. [`Specialisation::Generic`] draws with the start-up pipelines alone.
    pub fn set_specialisation(&mut self, specialisation: Specialisation) {
        self.specialisation = specialisation;
    }

    pub fn specialisation(&self) -> Specialisation {
        self.specialisation
    }

    /// Waits (at most `timeout`) until every specialised pipeline asked for so far is built,
    /// and puts them in use: false if some were still building. For benchmarks and tests;
    /// the frame path never waits.
    pub fn wait_for_specialised(&mut self, timeout: std::time::Duration) -> bool {
        self.specialised.wait(&mut self.created, timeout)
    }

    pub fn specialised_stats(&self) -> SpecialisedStats {
        self.specialised.stats()
    }

    /// GPU buffers created for meshes since start-up (also counted in
    /// [`Renderer::resources_created`]).
    pub fn mesh_buffers_created(&self) -> u64 {
        self.meshes.buffers_created
    }

    /// Every GPU object this renderer has created since start-up. Steady-state frames add
    /// nothing; only a mesh the cache has not seen adds its buffers.
    pub fn resources_created(&self) -> ResourceCounts {
        self.created + self.ao.created_while_recording() + self.radiosity.created_while_recording()
    }

    /// The solution the radiosity draw modes show. Its mesh's buffers are made only when
    /// `frame.mesh.revision` is not the one uploaded; otherwise only the values are rewritten
    /// (nothing is created). A solution that does not fit its mesh is logged and not shown.
    pub fn set_radiosity(&mut self, frame: &RadiosityFrame) {
        let mut creator = Creator::new(&self.device, &mut self.created);
        self.radiosity.set(&mut creator, &self.queue, frame);
    }

    /// Forgets the solution: the radiosity modes draw the objects black again, and
    /// [`DrawMode::LitPlusIndirect`] just the lit pass. The buffers are kept for the next one.
    pub fn clear_radiosity(&mut self) {
        self.radiosity.clear();
    }

    /// Whether a solution is set for the radiosity draw modes.
    pub fn has_radiosity(&self) -> bool {
        self.radiosity.has_solution()
    }

    /// A (R16Float, 1 = open; before intensity) as the last SSAO frame drew it, at its target's
    /// size: for a panel that shows it. `None` until a frame has drawn with SSAO on. A shared
    /// handle (creates no GPU object), redrawn by each later SSAO frame of that size.
    pub fn ao_texture_view(&self) -> Option<wgpu::TextureView> {
        self.ao.texture_view()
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

    /// Writes this frame's uniforms and makes sure the scene's meshes are on the GPU. Call once
    /// per frame before [`Renderer::encode`]; any number of encodes (models) may follow.
    pub fn prepare(&mut self, scene: &Scene, aspect: f32) -> Result<(), RenderError> {
        if scene.objects.len() > MAX_OBJECTS {
            return Err(RenderError::TooManyObjects {
                count: scene.objects.len(),
                max: MAX_OBJECTS,
            });
        }
        self.draws.clear();
        self.object_bytes.clear();
        let mut push = |uniforms: ObjectUniforms, mesh, lit, casts, draws: &mut Vec<Draw>| {
            let slot = draws.len() as u32;
            let bytes = bytemuck::bytes_of(&uniforms);
            self.object_bytes.extend_from_slice(bytes);
            self.object_bytes
                .resize((slot as usize + 1) * OBJECT_SLOT_SIZE as usize, 0);
            draws.push(Draw {
                mesh,
                slot,
                lit,
                casts,
            });
        };
        let mut draws = std::mem::take(&mut self.draws);
        for object in &scene.objects {
            let mut uniforms = ObjectUniforms::new(&object.transform, &object.material);
            uniforms.receives_shadows = u32::from(object.receives_shadows);
            let mesh = object.mesh.clone();
            push(uniforms, mesh, true, object.casts_shadows, &mut draws);
        }
        if scene.settings.show_light_markers {
            for light in Light::active(&scene.lights) {
                for transform in marker_boxes(light, scene.settings.light_marker_size) {
                    push(
                        ObjectUniforms::unlit(&transform, light.diffuse),
                        MARKER_MESH,
                        false,
                        false,
                        &mut draws,
                    );
                }
            }
        }
        self.draws = draws;

        let kinds: Vec<MeshKind> = self.draws.iter().map(|d| d.mesh.clone()).collect();
        let mut creator = Creator::new(&self.device, &mut self.created);
        self.meshes.ensure(&mut creator, &kinds)?;
        self.queue.write_buffer(
            &self.frame_buffer,
            0,
            bytemuck::bytes_of(&FrameUniforms::new(scene, aspect)),
        );
        let layouts = (&self.pipelines.frame_layout, &self.pipelines.object_layout);
        self.ao
            .prepare(&mut creator, &self.queue, scene, aspect, layouts);
        if !self.object_bytes.is_empty() {
            self.queue
                .write_buffer(&self.object_buffer, 0, &self.object_bytes);
        }
        self.background = scene.settings.background;
        self.wireframe = scene.settings.wireframe;
        self.constants = DrawConstants::of(scene);
        self.specialised.install(&mut self.created);
        self.maps_recorded.store(false, Ordering::Relaxed);
        let mut creator = Creator::new(&self.device, &mut self.created);
        self.shadows.prepare(&mut creator, &self.queue, scene)
    }

    /// This frame's shadow maps and the views each casting light drew them with (the
    /// shadow-map panel shows a layer; the window draws the frusta). `None` with shadows off.
    pub fn shadow_map(&self) -> Option<ShadowMapView<'_>> {
        self.shadows.map_view()
    }

    /// Depth pipelines the shadow maps have built so far (one per cull mode used).
    pub fn shadow_pipeline_count(&self) -> usize {
        self.shadows.depth_pipeline_count()
    }

    /// Records the scene pass for `model` into `target`, with what [`Renderer::prepare`] wrote.
    /// With shadow maps on, every encode first records the frame's depth passes into the same
    /// encoder (so each encoder is complete on its own, whatever order they are submitted in).
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        model: ShadingModel,
        target: &RenderTarget,
    ) {
        self.record(
            encoder,
            DrawMode::Lit(model),
            target,
            &mut SpanRecorder::off(),
        );
    }

    /// Records the scene pass in any [`DrawMode`] (a model, or the unlit baseline), unmeasured.
    pub fn encode_mode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        mode: DrawMode,
        target: &RenderTarget,
    ) {
        self.record(encoder, mode, target, &mut SpanRecorder::off());
    }

    /// Records the scene pass like [`Renderer::encode_mode`], measured: each pass recorded
    /// with it (the shadow maps, SSAO, the scene pass) is a named span of GPU time, and the
    /// scene pass has pipeline statistics, where the device has the features (see
    /// [`Renderer::measurement_support`]).
    ///
    /// After submitting `encoder`, call [`Renderer::mark_submitted`] (or submit with
    /// [`Renderer::submit`]); the result then comes out of [`Renderer::poll_measurements`] a
    /// frame or two later. `None`: all [`super::MEASUREMENT_RING`] slots are still in flight, so
    /// this pass is drawn but not measured. Nothing here waits for the GPU or creates objects.
    pub fn encode_measured(
        &mut self,
        encoder: &mut wgpu::CommandEncoder,
        mode: impl Into<DrawMode>,
        target: &RenderTarget,
    ) -> Option<MeasurementId> {
        let mode = mode.into();
        let Some(measuring) = self.measurements.begin(mode) else {
            self.record(encoder, mode, target, &mut SpanRecorder::off());
            return None;
        };
        let mut spans = self.measurements.recorder(&measuring);
        self.record(encoder, mode, target, &mut spans);
        if let Some(log) = spans.into_log() {
            self.measurements.finish(encoder, measuring, log);
        }
        Some(measuring.id)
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
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        Ok(self.measurements.drain())
    }

    /// The specialised pipeline for this frame's constants if it is built, else the generic one.
    fn pipeline(&self, kind: PassKind, msaa: super::Msaa) -> &wgpu::RenderPipeline {
        let body = self.pipelines.body(kind);
        self.specialised
            .get(self.specialisation, kind, msaa, &self.constants, body)
            .unwrap_or_else(|| self.pipelines.get(kind, msaa))
    }

    /// The lit objects' triangle edges, over what the pass has drawn.
    fn encode_wireframe(&self, pass: &mut wgpu::RenderPass<'_>, target: &RenderTarget) {
        pass.set_pipeline(self.pipelines.get(PassKind::Wireframe, target.msaa));
        for draw in self.draws.iter().filter(|d| d.lit) {
            let Some(mesh) = self.meshes.get(&draw.mesh) else {
                continue;
            };
            let offset = draw.slot * OBJECT_SLOT_SIZE as u32;
            pass.set_bind_group(1, &self.object_bind_group, &[offset]);
            match self.pipelines.wireframe {
                WireframeKind::Lines => {
                    pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                    pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..mesh.index_count, 0, 0..1);
                }
                WireframeKind::Edges => {
                    pass.set_vertex_buffer(0, mesh.per_face.slice(..));
                    pass.draw(0..mesh.per_face_count, 0..1);
                }
            }
        }
    }

    /// What went wrong building the pipelines at start-up, if anything.
    pub fn startup_error(&self) -> Option<&str> {
        self.startup_error.as_deref()
    }

    /// How this adapter draws the wireframe overlay.
    pub fn wireframe_kind(&self) -> WireframeKind {
        self.pipelines.wireframe
    }

    /// Prepares, draws and submits one frame of `scene` with `mode` (a model, or any
    /// [`DrawMode`]: a radiosity view draws the solution [`Renderer::set_radiosity`] was given)
    /// into `target`.
    pub fn render(
        &mut self,
        scene: &Scene,
        mode: impl Into<DrawMode>,
        target: &RenderTarget,
    ) -> Result<(), RenderError> {
        self.prepare(scene, target.aspect())?;
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("Renderer::render"),
            });
        self.record(&mut encoder, mode.into(), target, &mut SpanRecorder::off());
        self.queue.submit([encoder.finish()]);
        Ok(())
    }

    /// Prepares, draws (measured) and submits one frame; the result comes out of
    /// [`Renderer::poll_measurements`] or [`Renderer::wait_measurements`].
    pub fn render_measured(
        &mut self,
        scene: &Scene,
        mode: impl Into<DrawMode>,
        target: &RenderTarget,
    ) -> Result<Option<MeasurementId>, RenderError> {
        self.prepare(scene, target.aspect())?;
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
