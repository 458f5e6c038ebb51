//! Preparing a frame: everything its views will need, made or written before any is recorded.

use super::{FrameState, Renderer};
use crate::render::core::{Creator, PassKind};
use crate::render::draw_constants::DrawConstants;
use crate::render::draw_mode::DrawMode;
use crate::render::error::RenderError;
use crate::render::frame::{FramePlan, Objects, Prepare};
use crate::render::memory_budget::{GpuMemoryEstimate, ViewPlan};
use crate::scene::Scene;
use crate::shading::ShadingModel;

impl Renderer {
    /// Writes this frame's uniforms, makes sure the scene's meshes are on the GPU, asks for
    /// the specialised pipelines its modes draw with, and lets every feature prepare for
    /// `plan` (its size, MSAA and modes). Call once per frame, before the views are recorded
    /// with [`Renderer::encode_mode`] / [`Renderer::encode_measured`]: any number of views of
    /// the plan's size, in the plan's modes, may follow.
    ///
    /// A feature that cannot draw this frame (a shadow-map resolution beyond the device) is
    /// off for it, and its error is returned after everything else is prepared.
    ///
    /// A frame over the GPU memory budget ([`Renderer::check_memory`]) is refused before
    /// anything is made; an allocation the device still cannot make is caught in an
    /// out-of-memory scope and returned as [`RenderError::OutOfMemory`], never a panic.
    pub fn prepare(&mut self, scene: &Scene, plan: &FramePlan<'_>) -> Result<(), RenderError> {
        let view = ViewPlan {
            size: plan.size,
            msaa: plan.msaa,
            targets: 1,
        };
        self.check_memory(scene, view)?;
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let prepared = self.prepare_within_budget(scene, plan);
        if let Some(error) = crate::platform::gpu::scope_error(scope) {
            return Err(RenderError::OutOfMemory {
                what: "preparing the frame".into(),
                message: error.to_string(),
            });
        }
        prepared
    }

    /// Whether a frame of `scene` in `view` fits the GPU memory budget
    /// ([`Renderer::set_memory_budget`]), counting the meshes' buffers; nothing is made.
    pub fn check_memory(&self, scene: &Scene, view: ViewPlan) -> Result<(), RenderError> {
        Ok(GpuMemoryEstimate::check(scene, view, &self.budget)?)
    }

    fn prepare_within_budget(
        &mut self,
        scene: &Scene,
        plan: &FramePlan<'_>,
    ) -> Result<(), RenderError> {
        let mut creator = Creator::new(&self.device, &mut self.created);
        self.geometry
            .prepare(&mut creator, &self.queue, scene, plan.aspect())?;
        self.background = scene.settings.background;
        self.constants = DrawConstants::of(scene);
        let last_recorded = self.frame.pre_recorded;
        self.frame = FrameState {
            size: plan.size,
            ..FrameState::default()
        };
        self.specialised.install(&mut self.created);
        let unlit_objects = self.geometry.draws(Objects::All).any(|(d, _)| !d.lit);
        let mut kinds = passes_drawn(plan.modes, unlit_objects);
        if self.prefetch_models {
            // Asked for after the frame's own, so those are built first.
            for model in ShadingModel::ALL {
                if !kinds.contains(&PassKind::Lit(model)) {
                    kinds.push(PassKind::Lit(model));
                }
            }
        }
        for kind in kinds {
            if let Some(source) = self.pipelines.source(kind) {
                self.specialised.request(
                    self.specialisation,
                    kind,
                    plan.msaa,
                    &self.constants,
                    source,
                );
            }
        }
        let mut first_error = None;
        for (i, feature) in self.features.all_mut().into_iter().enumerate() {
            let mut frame = Prepare {
                creator: Creator::new(&self.device, &mut self.created),
                queue: &self.queue,
                scene,
                plan: *plan,
                layouts: &self.layouts,
                scene_layout: self.pipelines.layout(),
                scene_format: self.format,
                budget: &self.budget,
                last_pre_recorded: last_recorded[i],
            };
            if let Err(error) = feature.prepare(&mut frame) {
                log::warn!("{} is off for this frame: {error}", feature.name());
                first_error.get_or_insert(error);
            }
        }
        self.bind_environment();
        first_error.map_or(Ok(()), Err)
    }

    /// The environment's maps into the frame group when they changed, and its uniforms.
    fn bind_environment(&mut self) {
        let environment = &self.features.environment;
        if environment.generation() != self.environment_generation {
            let mut creator = Creator::new(&self.device, &mut self.created);
            let binding = environment
                .binding()
                .unwrap_or_else(|| self.layouts.neutral_environment.binding());
            self.geometry
                .bind_environment(&mut creator, &self.layouts, binding);
            self.environment_generation = environment.generation();
        }
        self.geometry
            .write_environment(&self.queue, environment.uniform());
    }
}

/// The scene pipelines `modes` draw with: the unlit pass where something is drawn unlit (the
/// light markers, or every object in the unlit baseline) and each lit mode's model.
fn passes_drawn(modes: &[DrawMode], unlit_objects: bool) -> Vec<PassKind> {
    let mut kinds = Vec::new();
    if unlit_objects || modes.contains(&DrawMode::UnlitBaseline) {
        kinds.push(PassKind::Unlit);
    }
    for model in modes.iter().filter_map(|m| m.lit_model()) {
        if !kinds.contains(&PassKind::Lit(model)) {
            kinds.push(PassKind::Lit(model));
        }
    }
    kinds
}
