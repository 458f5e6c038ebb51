//! The wireframe overlay (shaders/wireframe.wgsl): the lit objects' triangle edges over the
//! shaded picture, in the scene pass after the objects. Line polygon mode where the adapter has
//! it, else a barycentric-edge shader on the per-face mesh. Pipelines built at start-up.

use super::core::Creator;
use super::core::pipeline_style::{PipelineStyle, descriptor, scene_targets};
use super::core::scene_target::SceneFormat;
use super::core::stage::Stage;
use super::core::target::Msaa;
use super::frame::{Feature, FeaturePass, Objects, Prepare, View, draw_mesh, draw_per_face};
use super::shaders::{Module, ShaderSource, embedded_source};
use crate::render::error::RenderError;

/// How the overlay is drawn on this adapter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WireframeKind {
    /// `PolygonMode::Line` on the indexed mesh.
    Lines,
    /// Edge-distance shader on the per-face mesh.
    Edges,
}

pub(crate) struct Wireframe {
    pub kind: WireframeKind,
    layout: wgpu::PipelineLayout,
    /// The scene target's format, which it draws into.
    format: SceneFormat,
    /// One per MSAA setting, in [`Msaa::ALL`]'s order.
    pipelines: Vec<(Msaa, wgpu::RenderPipeline)>,
    /// Whether the prepared frame draws it.
    on: bool,
}

impl Wireframe {
    /// `layout`: the scene pipelines' layout (it reads groups 0 and 1).
    pub fn new(
        creator: &mut Creator<'_>,
        layout: &wgpu::PipelineLayout,
        format: SceneFormat,
    ) -> Self {
        let kind = if creator
            .device
            .features()
            .contains(wgpu::Features::POLYGON_MODE_LINE)
        {
            WireframeKind::Lines
        } else {
            WireframeKind::Edges
        };
        let source = embedded_source(Module::Wireframe);
        let pipelines = build(creator, (layout, format), kind, &source);
        Self {
            kind,
            layout: layout.clone(),
            format,
            pipelines,
            on: false,
        }
    }

    fn pipeline(&self, msaa: Msaa) -> Option<&wgpu::RenderPipeline> {
        self.pipelines
            .iter()
            .find(|(m, _)| *m == msaa)
            .map(|(_, p)| p)
    }

    /// Pipelines built (one per MSAA setting).
    pub fn pipeline_count(&self) -> usize {
        self.pipelines.len()
    }
}

fn build(
    creator: &mut Creator<'_>,
    (layout, format): (&wgpu::PipelineLayout, SceneFormat),
    kind: WireframeKind,
    source: &ShaderSource,
) -> Vec<(Msaa, wgpu::RenderPipeline)> {
    let targets = scene_targets(format);
    let (vertex_entry, fragment_entry, polygon_mode) = match kind {
        WireframeKind::Lines => ("vs_main", "fs_main", wgpu::PolygonMode::Line),
        WireframeKind::Edges => ("vs_edges", "fs_edges", wgpu::PolygonMode::Fill),
    };
    // On top of the shaded surface it outlines: same depth passes. Its (biased) depth is
    // written because a line's pixels reach past the filled surface's at a silhouette, and the
    // tone pass maps only the pixels that hold a depth (the rest are background).
    let style = PipelineStyle {
        vertex_entry,
        fragment_entry,
        polygon_mode,
        depth_write: true,
        depth_compare: wgpu::CompareFunction::LessEqual,
        depth_bias: wgpu::DepthBiasState {
            constant: -2,
            slope_scale: -1.0,
            clamp: 0.0,
        },
    };
    let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("Wireframe::shader"),
        source: wgpu::ShaderSource::Wgsl(source.source.as_str().into()),
    });
    Msaa::ALL
        .into_iter()
        .map(|msaa| {
            let label = format!("Wireframe::{fragment_entry}::{msaa:?}");
            let desc = descriptor(layout, &module, &label, &style, msaa, &[], &targets);
            (msaa, creator.render_pipeline(&desc))
        })
        .collect()
}

const PASSES: &[FeaturePass] = &[FeaturePass {
    name: "wireframe",
    stage: Stage::Scene,
}];

impl Feature for Wireframe {
    fn name(&self) -> &'static str {
        "wireframe"
    }

    fn passes(&self) -> &'static [FeaturePass] {
        PASSES
    }

    fn modules(&self) -> &'static [Module] {
        &[Module::Wireframe]
    }

    fn prepare(&mut self, frame: &mut Prepare<'_>) -> Result<(), RenderError> {
        self.on = frame.scene.settings.wireframe;
        Ok(())
    }

    /// The lit objects' edges, over a lit model's picture.
    fn draw_in_scene(&self, pass: &mut wgpu::RenderPass<'_>, view: &View<'_>) {
        if !self.on || view.mode.lit_model().is_none() {
            return;
        }
        let Some(pipeline) = self.pipeline(view.target.msaa) else {
            return;
        };
        pass.set_pipeline(pipeline);
        view.geometry.bind_frame(pass);
        for (draw, mesh) in view.geometry.draws(Objects::Lit) {
            view.geometry.bind_object(pass, draw);
            match self.kind {
                WireframeKind::Lines => draw_mesh(pass, draw, mesh),
                WireframeKind::Edges => draw_per_face(pass, draw, mesh),
            }
        }
    }

    fn rebuild(
        &mut self,
        creator: &mut Creator<'_>,
        _module: Module,
        source: &ShaderSource,
    ) -> Result<(), String> {
        self.pipelines = build(creator, (&self.layout, self.format), self.kind, source);
        Ok(())
    }
}
