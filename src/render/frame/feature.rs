//! A render feature — shadow maps, SSAO, the radiosity views, the wireframe, and next the
//! environment and tone mapping — is one unit behind [`Feature`]: it declares the passes it
//! contributes and the [`Stage`] each runs in, owns its bind-group layout and hands it up to
//! the scene pipelines' layout, prepares what it needs from the scene and the frame's size,
//! records its passes, and rebuilds its pipelines when one of its shader files changes. The
//! renderer walks its features stage by stage; it knows none of them beyond this trait, except
//! where it hands one's result to the window (the shadow maps, the SSAO texture).

use crate::render::core::Creator;
use crate::render::core::bind_groups::{SceneGroup, SceneLayouts};
use crate::render::core::scene_target::{SceneFormat, SceneTarget};
use crate::render::core::stage::Stage;
use crate::render::core::target::{Msaa, RenderTarget};
use crate::render::draw_mode::DrawMode;
use crate::render::error::RenderError;
use crate::render::shaders::{Module, ShaderSource};
use crate::render::timing::SpanRecorder;
use crate::scene::Scene;

use super::geometry::SceneGeometry;

/// One pass a feature records, by the name it is timed under, and its stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct FeaturePass {
    pub name: &'static str,
    pub stage: Stage,
}

/// What a prepared frame will draw: its views' size and MSAA (every view of one frame has
/// the same: the window's A and B, a split test's two halves) and the modes drawn into them.
/// What a feature makes for a size or a mode, and the specialised pipelines a mode needs, are
/// made or asked for in prepare, from this; never while recording.
#[derive(Clone, Copy, Debug)]
pub struct FramePlan<'a> {
    pub size: [u32; 2],
    pub msaa: Msaa,
    pub modes: &'a [DrawMode],
}

impl<'a> FramePlan<'a> {
    /// Views like `target`, drawn in `modes`.
    pub fn of(target: &RenderTarget, modes: &'a [DrawMode]) -> Self {
        Self {
            size: [target.width, target.height],
            msaa: target.msaa,
            modes,
        }
    }
}

impl FramePlan<'_> {
    /// Whether some view is lit by a shading model.
    pub fn draws_lit(&self) -> bool {
        self.modes.iter().any(|m| m.lit_model().is_some())
    }

    pub fn aspect(&self) -> f32 {
        self.size[0].max(1) as f32 / self.size[1].max(1) as f32
    }
}

/// What a feature's prepare is handed.
pub(crate) struct Prepare<'a> {
    /// Counts what the feature creates into the renderer's totals.
    pub creator: Creator<'a>,
    pub queue: &'a wgpu::Queue,
    pub scene: &'a Scene,
    pub plan: FramePlan<'a>,
    /// Groups 0 and 1, for a feature's own passes over the scene's objects.
    pub layouts: &'a SceneLayouts,
    /// The scene pipelines' layout: groups 0 and 1 and every feature's group.
    pub scene_layout: &'a wgpu::PipelineLayout,
    /// What the scene pass draws into: a feature's pipelines drawing in it use this format.
    pub scene_format: SceneFormat,
    /// The most GPU memory a feature's own textures may take (the environment's maps).
    pub budget: &'a crate::render::memory_budget::GpuMemoryBudget,
    /// Whether the previously prepared frame recorded this feature's pre-passes (so what it
    /// left to record then is done).
    pub last_pre_recorded: bool,
}

/// One view of the prepared frame, as a feature's passes see it.
pub(crate) struct View<'a> {
    /// The view's 8-bit target: its depth is the scene pass's, its colour the tone pass's
    /// output.
    pub target: &'a RenderTarget,
    /// The scene pass's linear colour, which the post passes before tone mapping add to.
    pub scene: &'a SceneTarget,
    pub mode: DrawMode,
    pub geometry: &'a SceneGeometry,
}

impl View<'_> {
    pub fn size(&self) -> [u32; 2] {
        [self.target.width, self.target.height]
    }
}

/// A render feature. Every method but [`Feature::name`], [`Feature::passes`] and
/// [`Feature::prepare`] has a default that does nothing, so a feature writes only what its
/// passes need.
pub(crate) trait Feature {
    /// For logs and labels.
    fn name(&self) -> &'static str;

    /// The passes it records and the stage of each: the renderer calls the stage's method
    /// below only for a feature that declares a pass in that stage.
    fn passes(&self) -> &'static [FeaturePass];

    /// The catalogue modules its pipelines are made from: live editing calls
    /// [`Feature::rebuild`] with them.
    fn modules(&self) -> &'static [Module] {
        &[]
    }

    /// Its scene-pass group and that group's layout, if the lit pass reads it: asked once, at
    /// start-up, for the scene pipelines' layout.
    fn scene_layout(&self) -> Option<(SceneGroup, &wgpu::BindGroupLayout)> {
        None
    }

    /// A group of that layout that changes nothing (shadows off, no occlusion): for a draw
    /// outside a frame, such as the pipeline warm-up.
    fn neutral_group(&self) -> Option<wgpu::BindGroup> {
        None
    }

    /// Writes this frame's uniforms and makes the GPU objects the scene's settings or the
    /// plan's size and modes first need. The only place a feature creates objects besides
    /// start-up and [`Feature::rebuild`]. An error leaves the feature off for the frame.
    fn prepare(&mut self, frame: &mut Prepare<'_>) -> Result<(), RenderError>;

    /// Its group for the scene pass of a view of `size` (the neutral one where it has nothing
    /// of that size).
    fn scene_group(&self, _size: [u32; 2]) -> Option<&wgpu::BindGroup> {
        None
    }

    /// [`Stage::Pre`]: records its pre-passes for `view`, each timed by name through `spans`
    /// (`timestamp_writes: spans.pass("NAME")`). Returns whether it did: a pre-pass that ran
    /// is not recorded again for a later view of the same prepared frame, one that did not
    /// (SSAO for an unlit view) is asked again.
    fn record_pre(
        &self,
        _encoder: &mut wgpu::CommandEncoder,
        _view: &View<'_>,
        _spans: &mut SpanRecorder<'_>,
    ) -> bool {
        false
    }

    /// [`Stage::Scene`]: whether, in `mode`, it draws the scene's lit objects itself (so the
    /// scene pass leaves them out).
    fn replaces_lit_objects(&self, _mode: DrawMode) -> bool {
        false
    }

    /// [`Stage::Scene`]: draws into the open scene pass, after the scene's objects (timed as
    /// part of the scene pass).
    fn draw_in_scene(&self, _pass: &mut wgpu::RenderPass<'_>, _view: &View<'_>) {}

    /// [`Stage::Post`]: whether its post-pass in `mode` reads the scene pass's depth (which is
    /// then kept).
    fn reads_scene_depth(&self, _mode: DrawMode) -> bool {
        false
    }

    /// [`Stage::Post`]: records its post-passes into `view`'s target, each timed by name
    /// through `spans`.
    fn record_post(
        &self,
        _encoder: &mut wgpu::CommandEncoder,
        _view: &View<'_>,
        _spans: &mut SpanRecorder<'_>,
    ) {
    }

    /// Rebuilds the pipelines made from `module` (one of [`Feature::modules`]) out of
    /// `source`, already checked by naga. Pipelines not built yet are built from it later. On
    /// an error the old pipelines stay.
    fn rebuild(
        &mut self,
        _creator: &mut Creator<'_>,
        _module: Module,
        _source: &ShaderSource,
    ) -> Result<(), String> {
        Ok(())
    }
}

/// Whether `feature` declares a pass in `stage`.
pub(crate) fn runs_in(feature: &dyn Feature, stage: Stage) -> bool {
    feature.passes().iter().any(|p| p.stage == stage)
}
