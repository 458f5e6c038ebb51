//! The AO passes' pipelines: the normal/depth pre-pass, SSAO and the blur, built once when AO
//! is first switched on (none depends on the target's size or MSAA), and again from a new
//! source when live editing changes one of their files.

use crate::render::core::Creator;
use crate::render::core::bind_groups::{SceneLayouts, texture_entry, uniform_entry};
use crate::render::core::target::DEPTH_FORMAT;
use crate::render::core::vertex::GpuVertex;
use crate::render::shaders::{Module, ShaderSource, embedded_source};

/// The pre-pass target: view-space normal (xyz) and linear view depth (w). One colour target
/// beside its own depth buffer, rather than an MRT on the scene pass, because the scene pass
/// runs after AO and reads it, and its MSAA target would make the normals multisampled. 32-bit
/// floats: half floats lose about 1/2000 of the depth, which at the far end of a floor is
/// already as much as the depth margin, and the samples would start occluding the floor.
pub const NORMAL_DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
/// A, 1 = open: 16-bit float so a smooth gradient survives the blur.
pub const AO_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R16Float;

/// The AO passes' modules, in the order their pipelines are built.
pub const MODULES: [Module; 3] = [Module::AoPrepass, Module::AoSsao, Module::AoBlur];

/// The sources the AO pipelines are (or will be) built from: embedded, or the last good ones
/// live editing gave.
pub struct AoSources([ShaderSource; 3]);

impl Default for AoSources {
    fn default() -> Self {
        Self(MODULES.map(embedded_source))
    }
}

impl AoSources {
    fn of(&self, module: Module) -> &ShaderSource {
        let index = MODULES.iter().position(|&m| m == module).unwrap_or(0);
        &self.0[index]
    }

    pub fn set(&mut self, source: &ShaderSource) {
        if let Some(index) = MODULES.iter().position(|&m| m == source.module) {
            self.0[index] = source.clone();
        }
    }
}

/// The AO passes' layouts and pipelines.
pub struct AoPipelines {
    pub params_layout: wgpu::BindGroupLayout,
    pub ssao_layout: wgpu::BindGroupLayout,
    pub blur_layout: wgpu::BindGroupLayout,
    prepass_layout: wgpu::PipelineLayout,
    ssao_pipeline_layout: wgpu::PipelineLayout,
    blur_pipeline_layout: wgpu::PipelineLayout,
    pub prepass: wgpu::RenderPipeline,
    pub ssao: wgpu::RenderPipeline,
    pub blur: wgpu::RenderPipeline,
}

impl AoPipelines {
    /// The pre-pass draws the objects with the scene's groups 0 and 1 (`layouts`).
    pub fn new(creator: &mut Creator<'_>, layouts: &SceneLayouts, sources: &AoSources) -> Self {
        let fragment = wgpu::ShaderStages::FRAGMENT;
        let params_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::params_layout"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT, false)],
        });
        let ssao_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::ssao_layout"),
            entries: &[
                uniform_entry(0, fragment, false),
                texture_entry(1, fragment, false),
            ],
        });
        let blur_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::blur_layout"),
            entries: &[
                uniform_entry(0, fragment, false),
                texture_entry(1, fragment, false),
                texture_entry(2, fragment, false),
            ],
        });
        let prepass_layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("AmbientOcclusion::prepass_pipeline_layout"),
            bind_group_layouts: &[
                Some(&layouts.frame),
                Some(&layouts.object),
                Some(&params_layout),
            ],
            immediate_size: 0,
        });
        let fullscreen = |creator: &mut Creator<'_>, layout: &wgpu::BindGroupLayout, label| {
            creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(label),
                bind_group_layouts: &[Some(layout)],
                immediate_size: 0,
            })
        };
        let ssao_pipeline_layout = fullscreen(
            creator,
            &ssao_layout,
            "AmbientOcclusion::ssao_pipeline_layout",
        );
        let blur_pipeline_layout = fullscreen(
            creator,
            &blur_layout,
            "AmbientOcclusion::blur_pipeline_layout",
        );
        let [prepass, ssao, blur] = MODULES.map(|module| {
            let layout = match module {
                Module::AoPrepass => &prepass_layout,
                Module::AoSsao => &ssao_pipeline_layout,
                _ => &blur_pipeline_layout,
            };
            build(creator, layout, sources.of(module))
        });
        Self {
            params_layout,
            ssao_layout,
            blur_layout,
            prepass_layout,
            ssao_pipeline_layout,
            blur_pipeline_layout,
            prepass,
            ssao,
            blur,
        }
    }

    /// Live editing: `source`'s pipeline again.
    pub fn rebuild(&mut self, creator: &mut Creator<'_>, source: &ShaderSource) {
        match source.module {
            Module::AoPrepass => self.prepass = build(creator, &self.prepass_layout, source),
            Module::AoSsao => self.ssao = build(creator, &self.ssao_pipeline_layout, source),
            Module::AoBlur => self.blur = build(creator, &self.blur_pipeline_layout, source),
            _ => {}
        }
    }
}

/// One pipeline: the pre-pass draws meshes with depth; the fullscreen passes draw one
/// triangle without vertex buffers or depth.
fn build(
    creator: &mut Creator<'_>,
    layout: &wgpu::PipelineLayout,
    source: &ShaderSource,
) -> wgpu::RenderPipeline {
    let meshes = source.module == Module::AoPrepass;
    let format = if meshes {
        NORMAL_DEPTH_FORMAT
    } else {
        AO_FORMAT
    };
    let label = format!("AmbientOcclusion::{}", source.module.name());
    let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(&label),
        source: wgpu::ShaderSource::Wgsl(source.source.as_str().into()),
    });
    let buffers: &[Option<wgpu::VertexBufferLayout<'_>>] = if meshes {
        &[Some(GpuVertex::LAYOUT)]
    } else {
        &[]
    };
    creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(&label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers,
        },
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        primitive: wgpu::PrimitiveState {
            cull_mode: meshes.then_some(wgpu::Face::Back),
            ..Default::default()
        },
        depth_stencil: meshes.then_some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        multiview_mask: None,
        cache: None,
    })
}
