//! How a scene pipeline is described. Every pipeline that draws the scene's meshes into a
//! scene target ([`SceneTarget`](super::scene_target::SceneTarget)) — the models, the unlit pass, the wireframe,
//! the specialised pipelines — is [`descriptor`] in some [`PipelineStyle`], so they differ only
//! where the style says.

use super::scene_target::SceneFormat;
use super::target::{DEPTH_FORMAT, Msaa};
use super::vertex::GpuVertex;

/// How a module's pipelines differ: entry points, fill mode and depth state. Everything else
/// (vertex layout, target format, culling, MSAA variants, labels) is shared.
pub struct PipelineStyle {
    pub vertex_entry: &'static str,
    pub fragment_entry: &'static str,
    pub polygon_mode: wgpu::PolygonMode,
    pub depth_write: bool,
    pub depth_compare: wgpu::CompareFunction,
    pub depth_bias: wgpu::DepthBiasState,
}

impl PipelineStyle {
    /// A shaded surface: `vs_main` / `fs_main`, filled, depth-tested and written.
    pub const SURFACE: PipelineStyle = PipelineStyle {
        vertex_entry: "vs_main",
        fragment_entry: "fs_main",
        polygon_mode: wgpu::PolygonMode::Fill,
        depth_write: true,
        depth_compare: wgpu::CompareFunction::Less,
        depth_bias: wgpu::DepthBiasState {
            constant: 0,
            slope_scale: 0.0,
            clamp: 0.0,
        },
    };
}

const VERTEX_BUFFERS: &[Option<wgpu::VertexBufferLayout<'static>>] = &[Some(GpuVertex::LAYOUT)];
/// The scene target of `format` (every scene pipeline draws linear radiance into it).
pub fn scene_targets(format: SceneFormat) -> [Option<wgpu::ColorTargetState>; 1] {
    [Some(wgpu::ColorTargetState {
        format: format.texture_format(),
        blend: None,
        write_mask: wgpu::ColorWrites::ALL,
    })]
}

/// Every scene pipeline's description: `module`'s entry points in `style`, for `msaa`, with the
/// values of its pipeline-overridable `constants` (none but in specialised ones), into
/// `targets` ([`scene_targets`]).
pub fn descriptor<'a>(
    layout: &'a wgpu::PipelineLayout,
    module: &'a wgpu::ShaderModule,
    label: &'a str,
    style: &PipelineStyle,
    msaa: Msaa,
    constants: &'a [(&'a str, f64)],
    targets: &'a [Option<wgpu::ColorTargetState>],
) -> wgpu::RenderPipelineDescriptor<'a> {
    let options = wgpu::PipelineCompilationOptions {
        constants,
        ..Default::default()
    };
    wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some(style.vertex_entry),
            compilation_options: options.clone(),
            buffers: VERTEX_BUFFERS,
        },
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(style.fragment_entry),
            compilation_options: options,
            targets,
        }),
        primitive: wgpu::PrimitiveState {
            cull_mode: Some(wgpu::Face::Back),
            polygon_mode: style.polygon_mode,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(style.depth_write),
            depth_compare: Some(style.depth_compare),
            stencil: Default::default(),
            bias: style.depth_bias,
        }),
        multisample: wgpu::MultisampleState {
            count: msaa.sample_count(),
            ..Default::default()
        },
        multiview_mask: None,
        cache: None,
    }
}
