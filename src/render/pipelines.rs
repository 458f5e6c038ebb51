//! The generic scene pipelines, built once at start-up: each shading model and the unlit pass,
//! for each MSAA setting. Switching model or MSAA only picks another pipeline. They draw any
//! scene; [`super::specialised`] builds faster ones for a scene's constants beside them, from
//! the module sources kept here.
//!
//! Their layout is the scene pass's: groups 0 and 1 ([`SceneLayouts`]) and each feature's
//! group, handed in by the feature that owns it.

use std::collections::HashMap;

use super::core::bind_groups::{SceneGroup, SceneLayouts};
use super::core::pipeline_style::{PipelineStyle, descriptor, scene_targets};
use super::core::scene_target::SceneFormat;
use super::core::target::Msaa;
use super::core::{Creator, PassKind};
use super::shaders::{Module, ShaderSource, embedded_source};

pub struct Pipelines {
    layout: wgpu::PipelineLayout,
    /// What they draw into.
    format: SceneFormat,
    pipelines: HashMap<(PassKind, Msaa), wgpu::RenderPipeline>,
    /// Each pass's module source, as last built: what specialised pipelines are made from.
    sources: HashMap<PassKind, ShaderSource>,
}

/// The scene pipelines' layout: groups 0 and 1, then the features' groups in number order. A
/// group no feature hands in would leave a gap the shaders cannot have: an empty layout stands
/// in for it (none does today; `SceneGroup::FEATURES` lists them).
pub(crate) fn scene_layout(
    creator: &mut Creator<'_>,
    layouts: &SceneLayouts,
    features: &[(SceneGroup, &wgpu::BindGroupLayout)],
) -> wgpu::PipelineLayout {
    let mut groups = vec![layouts.frame.clone(), layouts.object.clone()];
    for group in SceneGroup::FEATURES {
        match features.iter().find(|(g, _)| *g == group) {
            Some((_, layout)) => groups.push((*layout).clone()),
            None => {
                log::error!("no feature hands in scene group {group:?}");
                groups.push(creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("Pipelines::empty_group"),
                    entries: &[],
                }));
            }
        }
    }
    let groups: Vec<Option<&wgpu::BindGroupLayout>> = groups.iter().map(Some).collect();
    creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("Pipelines::scene_layout"),
        bind_group_layouts: &groups,
        immediate_size: 0,
    })
}

impl Pipelines {
    /// Every pass's pipelines from the embedded sources, with `layout` (see [`scene_layout`]).
    pub(crate) fn new(
        creator: &mut Creator<'_>,
        layout: &wgpu::PipelineLayout,
        format: SceneFormat,
    ) -> Self {
        let mut pipelines = HashMap::new();
        let mut sources = HashMap::new();
        for kind in PassKind::all() {
            let source = embedded_source(Module::Scene(kind));
            for (msaa, pipeline) in build_module(creator, (layout, format), kind, &source) {
                pipelines.insert((kind, msaa), pipeline);
            }
            sources.insert(kind, source);
        }
        Self {
            layout: layout.clone(),
            format,
            pipelines,
            sources,
        }
    }

    pub fn get(&self, kind: PassKind, msaa: Msaa) -> &wgpu::RenderPipeline {
        // Every (kind, msaa) pair is inserted in `new`.
        #[allow(clippy::expect_used)]
        self.pipelines
            .get(&(kind, msaa))
            .expect("all pipelines are built at start-up")
    }

    pub fn count(&self) -> usize {
        self.pipelines.len()
    }

    pub(crate) fn layout(&self) -> &wgpu::PipelineLayout {
        &self.layout
    }

    /// The module source `kind`'s pipelines were last built from.
    pub(crate) fn source(&self, kind: PassKind) -> Option<&ShaderSource> {
        self.sources.get(&kind)
    }

    /// Live editing: `kind`'s pipelines again, from `source` (its old ones are dropped).
    pub(crate) fn rebuild(
        &mut self,
        creator: &mut Creator<'_>,
        kind: PassKind,
        source: &ShaderSource,
    ) {
        for (msaa, pipeline) in build_module(creator, (&self.layout, self.format), kind, source) {
            self.pipelines.insert((kind, msaa), pipeline);
        }
        self.sources.insert(kind, source.clone());
    }
}

/// A pass's generic pipelines, one per MSAA setting, from its source.
fn build_module(
    creator: &mut Creator<'_>,
    (layout, format): (&wgpu::PipelineLayout, SceneFormat),
    kind: PassKind,
    source: &ShaderSource,
) -> Vec<(Msaa, wgpu::RenderPipeline)> {
    let targets = scene_targets(format);
    let name = kind.name();
    let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(name),
        source: wgpu::ShaderSource::Wgsl(source.source.as_str().into()),
    });
    let style = &PipelineStyle::SURFACE;
    Msaa::ALL
        .into_iter()
        .map(|msaa| {
            let label = format!("Pipelines::{name}::{}::{msaa:?}", style.fragment_entry);
            let desc = descriptor(layout, &module, &label, style, msaa, &[], &targets);
            (msaa, creator.render_pipeline(&desc))
        })
        .collect()
}
