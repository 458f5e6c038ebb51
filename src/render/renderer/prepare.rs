//! Preparing a frame: everything its views will need, made or written before any is recorded.

use super::{FrameState, Renderer};
use crate::render::core::{Creator, PassKind};
use crate::render::draw_constants::DrawConstants;
use crate::render::frame::{Feature, FramePlan, Prepare};
use crate::render::{DrawMode, RenderError};
use crate::scene::Scene;

impl Renderer {
    /// Writes this frame's uniforms, makes sure the scene's meshes are on the GPU, asks for
    /// the specialised pipelines its modes draw with, and lets every feature prepare for
    /// `plan` (its size, MSAA and modes). Call once per frame, before the views are recorded
    /// with [`Renderer::encode_mode`] / [`Renderer::encode_measured`]: any number of views of
    /// the plan's size, in the plan's modes, may follow.
    ///
    /// A feature that cannot draw this frame (a shadow-map resolution beyond the device) is
    /// off for it, and its error is returned after everything else is prepared.
    pub fn prepare(&mut self, scene: &Scene, plan: &FramePlan<'_>) -> Result<(), RenderError> {
        let mut creator = Creator::new(&self.device, &mut self.created);
        self.geometry
            .prepare(&mut creator, &self.queue, scene, plan.aspect())?;
        self.background = scene.settings.background;
        self.constants = DrawConstants::of(scene);
        self.frame = FrameState {
            size: plan.size,
            ..FrameState::default()
        };
        self.specialised.install(&mut self.created);
        for kind in passes_drawn(plan.modes) {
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
        let Self {
            device,
            queue,
            layouts,
            pipelines,
            created,
            shadows,
            ao,
            radiosity,
            wireframe,
            ..
        } = self;
        let features: [&mut dyn Feature; super::FEATURES] = [shadows, ao, radiosity, wireframe];
        let mut first_error = None;
        for feature in features {
            let mut frame = Prepare {
                creator: Creator::new(device, created),
                queue,
                scene,
                plan: *plan,
                layouts,
                scene_layout: pipelines.layout(),
            };
            if let Err(error) = feature.prepare(&mut frame) {
                log::warn!("{} is off for this frame: {error}", feature.name());
                first_error.get_or_insert(error);
            }
        }
        first_error.map_or(Ok(()), Err)
    }
}

/// The scene pipelines `modes` draw with: the unlit pass (the light markers, and every object
/// in the unlit baseline) and each lit mode's model.
fn passes_drawn(modes: &[DrawMode]) -> Vec<PassKind> {
    let mut kinds = vec![PassKind::Unlit];
    for model in modes.iter().filter_map(|m| m.lit_model()) {
        if !kinds.contains(&PassKind::Lit(model)) {
            kinds.push(PassKind::Lit(model));
        }
    }
    kinds
}
