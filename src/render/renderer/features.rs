//! The renderer's features, in the order every stage walks them. Adding a feature is a field
//! here, its construction in [`Features::new`], and its place in the two lists.

use crate::render::ambient_occlusion::AmbientOcclusion;
use crate::render::core::Creator;
use crate::render::core::bind_groups::{SceneGroup, SceneLayouts};
use crate::render::core::scene_target::SceneFormat;
use crate::render::environment_light::EnvironmentLight;
use crate::render::frame::Feature;
use crate::render::radiosity_view::RadiosityDraw;
use crate::render::shadow::Shadows;
use crate::render::tone::ToneMapping;
use crate::render::wireframe::Wireframe;

/// How many features there are: the length of [`Features::all`].
pub(super) const COUNT: usize = 6;

pub(super) struct Features {
    /// First: its pre-pass makes the maps the lit pass reads, and its background is drawn
    /// before anything else is drawn over the scene.
    pub environment: EnvironmentLight,
    pub shadows: Shadows,
    pub ao: AmbientOcclusion,
    pub radiosity: RadiosityDraw,
    pub wireframe: Wireframe,
    /// Last: its post pass reads what every other feature drew into the scene target.
    pub tone: ToneMapping,
}

impl Features {
    /// Makes every feature. The ones the lit pass reads are made first and hand their groups'
    /// layouts up: `scene_layout` turns them into the scene pipelines' layout, which the
    /// others may then draw with (the wireframe does).
    pub fn new(
        creator: &mut Creator<'_>,
        queue: &wgpu::Queue,
        layouts: &SceneLayouts,
        format: SceneFormat,
        scene_layout: impl FnOnce(
            &mut Creator<'_>,
            &[(SceneGroup, &wgpu::BindGroupLayout)],
        ) -> wgpu::PipelineLayout,
    ) -> (Self, wgpu::PipelineLayout) {
        let shadows = Shadows::new(creator, layouts);
        let ao = AmbientOcclusion::new(creator, queue);
        let readers: [&dyn Feature; 2] = [&shadows, &ao];
        let groups: Vec<_> = readers.iter().filter_map(|f| f.scene_layout()).collect();
        let layout = scene_layout(creator, &groups);
        let wireframe = Wireframe::new(creator, &layout, format);
        let features = Self {
            environment: EnvironmentLight::new(creator, format),
            shadows,
            ao,
            radiosity: RadiosityDraw::default(),
            wireframe,
            tone: ToneMapping::new(creator, format),
        };
        (features, layout)
    }

    pub fn all(&self) -> [&dyn Feature; COUNT] {
        [
            &self.environment,
            &self.shadows,
            &self.ao,
            &self.radiosity,
            &self.wireframe,
            &self.tone,
        ]
    }

    pub fn all_mut(&mut self) -> [&mut dyn Feature; COUNT] {
        [
            &mut self.environment,
            &mut self.shadows,
            &mut self.ao,
            &mut self.radiosity,
            &mut self.wireframe,
            &mut self.tone,
        ]
    }

    /// Each scene group's neutral bind group (shadows off, A = 1), by group number: for draws
    /// outside a frame.
    pub fn neutral_groups(&self) -> Vec<(u32, wgpu::BindGroup)> {
        self.all()
            .iter()
            .filter_map(|f| Some((f.scene_layout()?.0.index(), f.neutral_group()?)))
            .collect()
    }
}
