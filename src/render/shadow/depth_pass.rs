//! The depth passes that fill the maps: one pipeline per [`ShadowCull`], each built the first
//! time shadows need it. The fragment stage writes *linear* depth through `frag_depth` (see
//! [`LightView`](crate::scene::LightView)): ortho depth for directional lights, distance / far
//! for spot and point lights, so one bias means the same everywhere in a map.

use std::collections::HashMap;

use super::storage::MAP_FORMAT;
use crate::render::core::Creator;
use crate::render::core::bind_groups::uniform_entry;
use crate::render::core::vertex::GpuVertex;
use crate::render::shaders::{Module, ShaderSource, embedded_source};
use crate::scene::ShadowCull;

pub(crate) struct DepthPipelines {
    /// Group 2 of the depth pass: one layer's [`super::uniforms::LayerUniforms`], dynamic.
    pub layer_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
    /// The depth module's source: embedded, or the last good one live editing gave.
    source: ShaderSource,
    module: Option<wgpu::ShaderModule>,
    pipelines: HashMap<ShadowCull, wgpu::RenderPipeline>,
}

impl DepthPipelines {
    pub fn new(
        creator: &mut Creator<'_>,
        frame_layout: &wgpu::BindGroupLayout,
        object_layout: &wgpu::BindGroupLayout,
    ) -> Self {
        let layer_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("Shadows::layer_layout"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT, true)],
        });
        let layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("Shadows::depth_layout"),
            bind_group_layouts: &[Some(frame_layout), Some(object_layout), Some(&layer_layout)],
            immediate_size: 0,
        });
        Self {
            layer_layout,
            layout,
            source: embedded_source(Module::ShadowDepth),
            module: None,
            pipelines: HashMap::new(),
        }
    }

    /// Builds `cull`'s pipeline (and the module, the first time) unless it exists.
    pub fn ensure(&mut self, creator: &mut Creator<'_>, cull: ShadowCull) {
        if self.pipelines.contains_key(&cull) {
            return;
        }
        let source = &self.source.source;
        let module = self.module.get_or_insert_with(|| {
            creator.shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("Shadows::depth_module"),
                source: wgpu::ShaderSource::Wgsl(source.as_str().into()),
            })
        });
        let cull_mode = match cull {
            ShadowCull::Back => Some(wgpu::Face::Back),
            ShadowCull::Front => Some(wgpu::Face::Front),
            ShadowCull::None => None,
        };
        let label = format!("Shadows::depth_pipeline::{cull:?}");
        let pipeline = creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(&label),
            layout: Some(&self.layout),
            vertex: wgpu::VertexState {
                module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(GpuVertex::LAYOUT)],
            },
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[],
            }),
            primitive: wgpu::PrimitiveState {
                cull_mode,
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: MAP_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            multiview_mask: None,
            cache: None,
        });
        self.pipelines.insert(cull, pipeline);
    }

    /// Live editing: the depth pipelines built so far, again from `source`.
    pub fn rebuild(&mut self, creator: &mut Creator<'_>, source: &ShaderSource) {
        let built: Vec<ShadowCull> = self.pipelines.keys().copied().collect();
        self.source = source.clone();
        self.module = None;
        self.pipelines.clear();
        for cull in built {
            self.ensure(creator, cull);
        }
    }

    pub fn get(&self, cull: ShadowCull) -> Option<&wgpu::RenderPipeline> {
        self.pipelines.get(&cull)
    }

    /// Pipelines built so far (at most one per cull mode).
    pub fn count(&self) -> usize {
        self.pipelines.len()
    }
}
