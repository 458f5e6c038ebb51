//! The AO passes' pipelines: the normal/depth pre-pass, SSAO and the blur (square at full
//! resolution, separable in two passes at half; the lit models upsample its result as they read
//! it), built once when AO is first switched on (none depends on the target's size, MSAA or the
//! resolution, which is a uniform), and again from a new source when live editing changes one
//! of their files.

use crate::render::core::Creator;
use crate::render::core::bind_groups::{SceneLayouts, texture_entry, uniform_entry};
use crate::render::core::target::DEPTH_FORMAT;
use crate::render::core::vertex::GpuVertex;
use crate::render::shaders::{Module, ShaderSource, embedded_source};

/// The pre-pass's first target: view-space normal (xyz) and linear view depth (w), at SSAO's
/// resolution. Colour targets beside its own depth buffer, rather than an MRT on the scene pass, because the scene pass
/// runs after AO and reads it, and its MSAA target would make the normals multisampled. 32-bit
/// floats: half floats lose about 1/2000 of the depth, which at the far end of a floor is
/// already as much as the depth margin, and the samples would start occluding the floor.
pub const NORMAL_DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
/// A, 1 = open: 16-bit float so a smooth gradient survives the blur; the full-resolution
/// blur's result, what the lit models read per pixel there.
pub const AO_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R16Float;

/// The pre-pass's second target: the depth alone, for SSAO's samples.
pub const SAMPLE_DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R32Float;
/// SSAO's result and the separable blur's: A and its pixel's depth, so a blur tap is one read
/// and the lit models' depth-aware upsample (shaders/ambient_occlusion.wgsl) loads both.
/// 32-bit depth, as [`NORMAL_DEPTH_FORMAT`]'s.
pub const AO_DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rg32Float;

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
    /// SSAO's and the blur's: uniforms and two textures (normal/depth and depth; normal/depth
    /// and A).
    pub pair_layout: wgpu::BindGroupLayout,

    prepass_layout: wgpu::PipelineLayout,
    pair_pipeline_layout: wgpu::PipelineLayout,
    pub prepass: wgpu::RenderPipeline,
    pub ssao: wgpu::RenderPipeline,
    /// The full-resolution path's square blur.
    pub blur: wgpu::RenderPipeline,
    /// The half-resolution path's separable blur: along rows, then along columns.
    pub blur_across: wgpu::RenderPipeline,
    pub blur_down: wgpu::RenderPipeline,
}

impl AoPipelines {
    /// The pre-pass draws the objects with the scene's groups 0 and 1 (`layouts`).
    pub fn new(creator: &mut Creator<'_>, layouts: &SceneLayouts, sources: &AoSources) -> Self {
        let fragment = wgpu::ShaderStages::FRAGMENT;
        let params_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::params_layout"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT, false)],
        });
        let pair_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::pair_layout"),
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
        let pair_pipeline_layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("AmbientOcclusion::pair_pipeline_layout"),
            bind_group_layouts: &[Some(&pair_layout)],
            immediate_size: 0,
        });
        let [blur, blur_across, blur_down] = BLUR_ENTRIES.map(|entry| {
            build(
                creator,
                &pair_pipeline_layout,
                sources.of(Module::AoBlur),
                entry,
            )
        });
        Self {
            prepass: build(
                creator,
                &prepass_layout,
                sources.of(Module::AoPrepass),
                "fs_main",
            ),
            ssao: build(
                creator,
                &pair_pipeline_layout,
                sources.of(Module::AoSsao),
                "fs_main",
            ),
            blur,
            blur_across,
            blur_down,
            params_layout,
            pair_layout,
            prepass_layout,
            pair_pipeline_layout,
        }
    }

    /// Live editing: `source`'s pipelines again.
    pub fn rebuild(&mut self, creator: &mut Creator<'_>, source: &ShaderSource) {
        let entry = "fs_main";
        match source.module {
            Module::AoPrepass => self.prepass = build(creator, &self.prepass_layout, source, entry),
            Module::AoSsao => self.ssao = build(creator, &self.pair_pipeline_layout, source, entry),
            Module::AoBlur => {
                [self.blur, self.blur_across, self.blur_down] = BLUR_ENTRIES
                    .map(|entry| build(creator, &self.pair_pipeline_layout, source, entry));
            }
            _ => {}
        }
    }
}

/// The blur's fragment entry points: square, across, down.
const BLUR_ENTRIES: [&str; 3] = ["fs_main", "fs_across", "fs_down"];

/// One pipeline, with the fragment entry point `fragment`: the pre-pass draws meshes with
/// depth; the fullscreen passes draw one triangle without vertex buffers or depth.
fn build(
    creator: &mut Creator<'_>,
    layout: &wgpu::PipelineLayout,
    source: &ShaderSource,
    fragment: &str,
) -> wgpu::RenderPipeline {
    let meshes = source.module == Module::AoPrepass;
    let formats: &[wgpu::TextureFormat] = match (source.module, fragment) {
        (Module::AoPrepass, _) => &[NORMAL_DEPTH_FORMAT, SAMPLE_DEPTH_FORMAT],
        (Module::AoSsao, _) | (Module::AoBlur, "fs_across" | "fs_down") => &[AO_DEPTH_FORMAT],
        _ => &[AO_FORMAT],
    };
    let targets: Vec<Option<wgpu::ColorTargetState>> = formats
        .iter()
        .map(|&format| {
            Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })
        })
        .collect();
    let label = match fragment {
        "fs_main" => format!("AmbientOcclusion::{}", source.module.name()),
        entry => format!("AmbientOcclusion::{}::{entry}", source.module.name()),
    };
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
            entry_point: Some(fragment),
            compilation_options: Default::default(),
            targets: &targets,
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
