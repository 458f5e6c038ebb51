//! The preparation's pipelines, their bind-group layouts and sampler: made once, in
//! [`super::EnvironmentMaps::new`], for every environment and size.

use super::uniforms::UNIFORM_SIZE;
use crate::render::core::Creator;
use crate::render::shaders::{Module, embedded_source};

/// The equirect as uploaded: f32, read texel by texel.
pub(super) const EQUIRECT_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
/// Each irradiance block's first moment per channel: f32, as it sums many texels.
pub(super) const MOMENTS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
/// The cubes: half floats, filterable everywhere (WebGL2 included).
pub const CUBE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;
/// The DFG table's (A, B).
pub const DFG_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rg16Float;

pub(super) struct Pipelines {
    /// Bindings 0 (uniforms) and 1 (the equirect): moments, to_cube and the narrow lobes.
    pub equirect_layout: wgpu::BindGroupLayout,
    /// 0 and 2 (the moments): irradiance and the wide lobes.
    pub moments_layout: wgpu::BindGroupLayout,
    /// 0, 3 (a cube) and 4 (the sampler): downsample, prefilter and the sharpest lobe.
    pub cube_layout: wgpu::BindGroupLayout,
    /// 0 alone: the DFG table.
    pub uniform_layout: wgpu::BindGroupLayout,
    pub moments: wgpu::RenderPipeline,
    pub irradiance: wgpu::RenderPipeline,
    pub to_cube: wgpu::RenderPipeline,
    pub downsample: wgpu::RenderPipeline,
    pub prefilter: wgpu::RenderPipeline,
    pub lobe_grid: wgpu::RenderPipeline,
    pub lobe_texels: wgpu::RenderPipeline,
    pub lobe_blocks: wgpu::RenderPipeline,
    pub dfg: wgpu::RenderPipeline,
    /// Trilinear, clamped: what the downsample and prefilter read with (and what the scene
    /// pass should read the cubes with).
    pub sampler: wgpu::Sampler,
}

fn uniform_entry() -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding: 0,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: true,
            min_binding_size: wgpu::BufferSize::new(UNIFORM_SIZE),
        },
        count: None,
    }
}

fn texture_entry(
    binding: u32,
    filterable: bool,
    view_dimension: wgpu::TextureViewDimension,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable },
            view_dimension,
            multisampled: false,
        },
        count: None,
    }
}

impl Pipelines {
    pub fn new(creator: &mut Creator<'_>) -> Self {
        let d2 = wgpu::TextureViewDimension::D2;
        let mut layout = |label, entries: &[wgpu::BindGroupLayoutEntry]| {
            creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some(label),
                entries,
            })
        };
        let equirect_layout = layout(
            "EnvironmentMaps::equirect_layout",
            &[uniform_entry(), texture_entry(1, false, d2)],
        );
        let moments_layout = layout(
            "EnvironmentMaps::moments_layout",
            &[uniform_entry(), texture_entry(2, false, d2)],
        );
        let cube_layout = layout(
            "EnvironmentMaps::cube_layout",
            &[
                uniform_entry(),
                texture_entry(3, true, wgpu::TextureViewDimension::Cube),
                wgpu::BindGroupLayoutEntry {
                    binding: 4,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        );
        let uniform_layout = layout("EnvironmentMaps::uniform_layout", &[uniform_entry()]);
        let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("EnvironmentMaps::shader"),
            source: wgpu::ShaderSource::Wgsl(embedded_source(Module::Environment).source.into()),
        });
        let mut pipeline = |name: &'static str,
                            entry: &'static str,
                            bind: &wgpu::BindGroupLayout,
                            format: wgpu::TextureFormat| {
            let pipeline_layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(name),
                bind_group_layouts: &[Some(bind)],
                immediate_size: 0,
            });
            creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(name),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    targets: &[Some(format.into())],
                }),
                primitive: Default::default(),
                depth_stencil: None,
                multisample: Default::default(),
                multiview_mask: None,
                cache: None,
            })
        };
        let moments = pipeline(
            "EnvironmentMaps::moments",
            "fs_moments",
            &equirect_layout,
            MOMENTS_FORMAT,
        );
        let irradiance = pipeline(
            "EnvironmentMaps::irradiance",
            "fs_irradiance",
            &moments_layout,
            CUBE_FORMAT,
        );
        let to_cube = pipeline(
            "EnvironmentMaps::to_cube",
            "fs_to_cube",
            &equirect_layout,
            CUBE_FORMAT,
        );
        let downsample = pipeline(
            "EnvironmentMaps::downsample",
            "fs_downsample",
            &cube_layout,
            CUBE_FORMAT,
        );
        let prefilter = pipeline(
            "EnvironmentMaps::prefilter",
            "fs_prefilter",
            &cube_layout,
            CUBE_FORMAT,
        );
        let lobe_grid = pipeline(
            "EnvironmentMaps::lobe_grid",
            "fs_lobe_grid",
            &cube_layout,
            CUBE_FORMAT,
        );
        let lobe_texels = pipeline(
            "EnvironmentMaps::lobe_texels",
            "fs_lobe_texels",
            &equirect_layout,
            CUBE_FORMAT,
        );
        let lobe_blocks = pipeline(
            "EnvironmentMaps::lobe_blocks",
            "fs_lobe_blocks",
            &moments_layout,
            CUBE_FORMAT,
        );
        let dfg = pipeline(
            "EnvironmentMaps::dfg",
            "fs_dfg",
            &uniform_layout,
            DFG_FORMAT,
        );
        let sampler = creator.sampler(&wgpu::SamplerDescriptor {
            label: Some("EnvironmentMaps::sampler"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });
        Self {
            equirect_layout,
            moments_layout,
            cube_layout,
            uniform_layout,
            moments,
            irradiance,
            to_cube,
            downsample,
            prefilter,
            lobe_grid,
            lobe_texels,
            lobe_blocks,
            dfg,
            sampler,
        }
    }
}
