//! The scene renderer: reads a [`Scene`] and draws it with one shading model into a
//! [`RenderTarget`]. It knows nothing of windows or egui, so the command line, the tests and
//! the app's viewport all draw through this same code.
//!
//! A frame is prepared once ([`Renderer::prepare`], with a [`FramePlan`]: its size, MSAA and
//! the modes it will draw) and then recorded for one or more views of that size
//! ([`Renderer::encode_mode`], [`Renderer::encode_measured`]). Recording walks the stages
//! (`record.rs`): each feature's pre-passes (once per prepared frame), the scene pass with the
//! features' groups and scene-stage draws, then the features' post-passes. Everything a frame
//! needs is made in prepare; recording creates nothing.
//!
//! - `prepare.rs`: the frame's geometry, the specialised pipelines it asks for, the features;
//! - `record.rs`: the stages, and the scene pass itself;
//! - `measuring.rs`: measured frames and their read-back;
//! - `live_editing.rs`: rebuilding modules from edited shader files;
//! - `warm_up.rs`: the effects' first draws, at the window's start-up.

mod features;
mod live_editing;
mod measuring;
mod prepare;
mod record;
mod warm_up;

use glam::Vec3;

use super::core::bind_groups::SceneLayouts;
use super::core::scene_target::SceneFormat;
use super::core::target::Msaa;
use super::core::{Creator, PassKind, ResourceCounts};
use super::draw_constants::{DrawConstants, Specialisation};
use super::frame::SceneGeometry;
use super::pipelines::{Pipelines, scene_layout};
use super::shadow::{ShadowDepthPass, ShadowMapView};
use super::specialised::{SpecialisedPipelines, SpecialisedStats};
use super::timing::GpuMeasurements;
use super::wireframe::WireframeKind;
use crate::radiosity::RadiosityFrame;
use crate::render::core::target::RenderTarget;
use crate::render::draw_mode::DrawMode;
use crate::render::error::RenderError;
use crate::render::frame::FramePlan;
use crate::render::memory_budget::GpuMemoryBudget;
use crate::scene::Scene;
use features::Features;

pub use super::frame::geometry::MAX_OBJECTS;

/// What the prepared frame has recorded so far.
#[derive(Clone, Copy, Debug, Default)]
struct FrameState {
    /// The plan's size: what every view of this frame must have.
    size: [u32; 2],
    /// Features whose pre-passes this frame has recorded (by [`Features::all`] index).
    pre_recorded: [bool; features::COUNT],
}

pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    layouts: SceneLayouts,
    pipelines: Pipelines,
    /// Pipelines built for this scene's draw constants; the generic ones draw until they are.
    specialised: SpecialisedPipelines,
    specialisation: Specialisation,
    /// Whether each frame also asks for every other model's specialised pipeline (the window
    /// does: see [`Renderer::prefetch_every_model`]).
    prefetch_models: bool,
    /// What the prepared frame holds constant across its draws.
    constants: DrawConstants,
    /// The prepared frame's objects: uniforms, draws, meshes.
    geometry: SceneGeometry,
    background: Vec3,
    frame: FrameState,
    /// A validation error while the pipelines were built at start-up.
    startup_error: Option<String>,
    /// Every GPU object created so far, mesh buffers and measurement slots included.
    created: ResourceCounts,
    measurements: GpuMeasurements,
    /// Shadow maps, SSAO, the radiosity views, the wireframe: walked stage by stage.
    features: Features,
    /// The most GPU memory a prepared frame may take.
    budget: GpuMemoryBudget,
    /// What the scene pass draws into (the tone pass reads it).
    format: SceneFormat,
    /// The environment maps' generation the frame group was last made with.
    environment_generation: u64,
}

impl Renderer {
    /// Builds every pipeline and buffer the renderer will use, drawing the scene into the
    /// target [`SceneFormat::for_device`] picks (float, except on GL).
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Self {
        Self::with_scene_format(device, queue, SceneFormat::for_device(device))
    }

    /// As [`Renderer::new`], with the scene target the adapter can draw into
    /// ([`SceneFormat::for_adapter`]): what the window and the command line use.
    pub fn for_adapter(
        adapter: &wgpu::Adapter,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Self {
        Self::with_scene_format(device, queue, SceneFormat::for_adapter(adapter))
    }

    /// As [`Renderer::new`], drawing the scene into `format` (a test of the 8-bit fallback
    /// asks for [`SceneFormat::Srgb8`] on any device).
    pub fn with_scene_format(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        format: SceneFormat,
    ) -> Self {
        let mut created = ResourceCounts::default();
        let mut creator = Creator::new(device, &mut created);
        // Caught, so a broken built-in shader is reported with what was being built instead of
        // reaching the uncaught-error handler.
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let layouts = SceneLayouts::new(&mut creator);
        // The features the lit pass reads hand their groups' layouts up; nothing reaches back.
        let (features, layout) =
            Features::new(&mut creator, queue, &layouts, format, |creator, groups| {
                scene_layout(creator, &layouts, groups)
            });
        let pipelines = Pipelines::new(&mut creator, &layout, format);
        let startup_error = crate::platform::gpu::scope_error(scope)
            .map(|e| format!("creating the render pipelines failed: {e}"));
        if let Some(message) = &startup_error {
            log::error!("{message}");
        }
        let geometry = SceneGeometry::new(&mut creator, &layouts);
        let measurements = GpuMeasurements::new(&mut creator, queue);
        let neutral = features.neutral_groups();
        let specialised =
            SpecialisedPipelines::new(&mut creator, queue, (&layouts, &layout), neutral, format);
        Self {
            device: device.clone(),
            queue: queue.clone(),
            layouts,
            pipelines,
            specialised,
            specialisation: Specialisation::default(),
            prefetch_models: false,
            constants: DrawConstants::of(&Scene::default()),
            geometry,
            background: Vec3::ZERO,
            frame: FrameState::default(),
            startup_error,
            created,
            measurements,
            features,
            budget: GpuMemoryBudget::for_adapter(&device.adapter_info()),
            format,
            environment_generation: 0,
        }
    }

    /// The GPU memory budget a frame is checked against (the adapter's default until set).
    pub fn memory_budget(&self) -> GpuMemoryBudget {
        self.budget
    }

    pub fn set_memory_budget(&mut self, budget: GpuMemoryBudget) {
        self.budget = budget;
    }

    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    /// Pipelines built at start-up: the generic scene pipelines, the wireframe's and the tone
    /// pass's (specialised ones are in [`Renderer::specialised_stats`]).
    pub fn pipeline_count(&self) -> usize {
        self.pipelines.count()
            + self.features.wireframe.pipeline_count()
            + self.features.tone.pipeline_count()
            + self.features.environment.pipeline_count()
    }

    /// Whether draws use pipelines specialised for the scene's constants, and how they are
    /// built. [`Specialisation::Generic`] draws with the start-up pipelines alone.
    pub fn set_specialisation(&mut self, specialisation: Specialisation) {
        self.specialisation = specialisation;
    }

    /// With `on`, every prepared frame also asks for every model's specialised pipeline for
    /// the scene's constants, after the ones it draws with: they are built and drawn once on
    /// the builder thread in the first seconds (and after each change of lights), so the
    /// first switch to a model does not compile its generic pipeline in a frame (on llvmpipe
    /// 400–630 ms at its first draw). Off by default: the bench and the tests ask for what
    /// they draw.
    pub fn prefetch_every_model(&mut self, on: bool) {
        self.prefetch_models = on;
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
        self.geometry.mesh_buffers_created()
    }

    /// Every GPU object this renderer has created since start-up. Steady-state frames add
    /// nothing; only a mesh the cache has not seen adds its buffers.
    pub fn resources_created(&self) -> ResourceCounts {
        self.created + self.features.environment.map_resource_counts()
    }

    /// The solution the radiosity draw modes show. Its mesh's buffers are made only when
    /// `frame.mesh.revision` is not the one uploaded; otherwise only the values are rewritten
    /// (nothing is created). A solution that does not fit its mesh is logged and not shown.
    pub fn set_radiosity(&mut self, frame: &RadiosityFrame) {
        let mut creator = Creator::new(&self.device, &mut self.created);
        self.features
            .radiosity
            .set(&mut creator, &self.queue, frame);
    }

    /// Forgets the solution: the radiosity modes draw the objects black again, and
    /// [`DrawMode::LitPlusIndirect`] just the lit pass. The buffers are kept for the next one.
    pub fn clear_radiosity(&mut self) {
        self.features.radiosity.clear();
    }

    /// Whether a solution is set for the radiosity draw modes.
    pub fn has_radiosity(&self) -> bool {
        self.features.radiosity.has_solution()
    }

    /// A (1 = open; before intensity) for the prepared frame's size, as SSAO draws it, at
    /// SSAO's resolution (R16Float at full; A and depth, RG32Float, at half, where the lit
    /// pass upsamples it): for a panel that shows it. `None` until a lit frame has been prepared with SSAO on.
    /// A shared handle (creates no GPU object), redrawn by each later SSAO frame of that size.
    pub fn ao_texture_view(&self) -> Option<wgpu::TextureView> {
        self.features.ao.texture_view()
    }

    /// This frame's shadow maps and the views each casting light drew them with (the
    /// shadow-map panel shows a layer; the window draws the frusta). `None` with shadows off.
    pub fn shadow_map(&self) -> Option<ShadowMapView<'_>> {
        self.features.shadows.map_view()
    }

    /// The shadow-map depth passes of the prepared frame (drawn when it is recorded): the
    /// layers whose contents change — a moved light's, the ones a moved caster was or is in,
    /// all after a shadow setting changes — each with the casters that meet its frustum.
    /// Empty for a still scene, whose maps are kept from the frame that drew them.
    pub fn shadow_passes(&self) -> &[ShadowDepthPass] {
        self.features.shadows.depth_passes()
    }

    /// Shadow-map depth passes recorded since start-up.
    pub fn shadow_passes_drawn(&self) -> u64 {
        self.features.shadows.passes_drawn()
    }

    /// Has the next prepared frame draw every shadow-map layer, though nothing changed: to
    /// measure what the maps cost to draw.
    pub fn redraw_shadow_maps(&self) {
        self.features.shadows.redraw_all();
    }

    /// Has the next prepared frame run SSAO, though nothing it reads (camera, objects, AO
    /// settings, size) changed: to measure what it costs. A still view otherwise keeps the
    /// occlusion it last computed.
    pub fn redraw_ambient_occlusion(&self) {
        self.features.ao.redraw();
    }

    /// The environment's maps on the GPU, once a frame with an environment is prepared (to
    /// read them back: the tests' and the inspector's same-approximation figures).
    pub fn environment_maps(&self) -> Option<&crate::render::environment::EnvironmentMaps> {
        self.features.environment.maps()
    }

    /// Has each frame record at most `budget` samples of an environment's preparation
    /// ([`crate::render::environment::slices`]; the window: [`crate::render::environment::WINDOW_SLICE_SAMPLES`]),
    /// lighting as with no environment until the maps are whole. `None`, the default: the
    /// whole preparation in the first frame (the command line, the bench's still frames, the
    /// tests that render one frame).
    pub fn set_environment_slice_budget(&mut self, budget: Option<u64>) {
        self.features.environment.set_slice_budget(budget);
    }

    /// How far the scene's environment is prepared, while it is (`None` once whole, or with
    /// none): the window repaints and shows it until then.
    pub fn environment_progress(&self) -> Option<crate::render::environment::PreparationProgress> {
        self.features.environment.progress()
    }

    /// Depth pipelines the shadow maps have built so far (one per cull mode used).
    pub fn shadow_pipeline_count(&self) -> usize {
        self.features.shadows.depth_pipeline_count()
    }

    /// What went wrong building the pipelines at start-up, if anything.
    pub fn startup_error(&self) -> Option<&str> {
        self.startup_error.as_deref()
    }

    /// What the scene pass draws into.
    pub fn scene_format(&self) -> SceneFormat {
        self.format
    }

    /// How this adapter draws the wireframe overlay.
    pub fn wireframe_kind(&self) -> WireframeKind {
        self.features.wireframe.kind
    }

    /// The specialised pipeline for this frame's constants if it is built, else the generic one.
    fn pipeline(&self, kind: PassKind, msaa: Msaa) -> &wgpu::RenderPipeline {
        self.specialised
            .get(self.specialisation, kind, msaa, &self.constants)
            .unwrap_or_else(|| self.pipelines.get(kind, msaa))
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
        let mode = mode.into();
        self.prepare(scene, &FramePlan::of(target, &[mode]))?;
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("Renderer::render"),
            });
        self.encode_mode(&mut encoder, mode, target);
        self.queue.submit([encoder.finish()]);
        Ok(())
    }
}
