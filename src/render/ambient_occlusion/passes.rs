//! The AO passes' modules and pipelines: the normal/depth pre-pass, SSAO and the blur, built
//! once when AO is first switched on (none depends on the target's size or MSAA).

use crate::render::draw_constants::DrawPart;
use crate::render::pipelines::PassKind;
use crate::render::resources::Creator;
use crate::render::shaders::{self, COMMON_FILE, ComposedModule};
use crate::render::target::DEPTH_FORMAT;
use crate::render::vertex::GpuVertex;

const SHARED: &str = include_str!("../../../shaders/ambient_occlusion/shared.wgsl");
const PREPASS: &str = include_str!("../../../shaders/ambient_occlusion/prepass.wgsl");
const SSAO: &str = include_str!("../../../shaders/ambient_occlusion/ssao.wgsl");
const BLUR: &str = include_str!("../../../shaders/ambient_occlusion/blur.wgsl");
const SHARED_FILE: &str = "ambient_occlusion/shared.wgsl";
const PREPASS_FILE: &str = "ambient_occlusion/prepass.wgsl";

/// The AO passes' files (paths under `shaders/`) and their embedded text. They are built once
/// from these, not rebuilt live like the models' parts.
pub const PASS_FILES: [(&str, &str); 4] = [
    (SHARED_FILE, SHARED),
    (PREPASS_FILE, PREPASS),
    ("ambient_occlusion/ssao.wgsl", SSAO),
    ("ambient_occlusion/blur.wgsl", BLUR),
];

/// The pre-pass target: view-space normal (xyz) and linear view depth (w). One colour target
/// beside its own depth buffer, rather than an MRT on the scene pass, because the scene pass
/// runs after AO and reads it, and its MSAA target would make the normals multisampled. 32-bit
/// floats: half floats lose about 1/2000 of the depth, which at the far end of a floor is
/// already as much as the depth margin, and the samples would start occluding the floor.
pub const NORMAL_DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
/// A, 1 = open: 16-bit float so a smooth gradient survives the blur.
pub const AO_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R16Float;

/// The complete pre-pass module: prelude, common.wgsl (objects and transforms), shared.wgsl,
/// prepass.wgsl and the unlit draw part (which common.wgsl's output helpers call).
pub fn prepass_source() -> String {
    let module = ComposedModule::with_prelude([
        (
            COMMON_FILE.to_owned(),
            shaders::embedded(COMMON_FILE).unwrap_or_default(),
        ),
        (SHARED_FILE.to_owned(), SHARED),
        (PREPASS_FILE.to_owned(), PREPASS),
    ]);
    module
        .with_draw_part(PassKind::Unlit, DrawPart::Generic)
        .source
}

pub fn ssao_source() -> String {
    format!("{SHARED}\n{SSAO}\n")
}

pub fn blur_source() -> String {
    format!("{SHARED}\n{BLUR}\n")
}

/// Every AO module, for validation (see `shaders::all_modules`).
pub fn modules() -> Vec<(&'static str, String)> {
    vec![
        ("ao-prepass", prepass_source()),
        ("ao-ssao", ssao_source()),
        ("ao-blur", blur_source()),
    ]
}

/// The AO passes' layouts and pipelines.
pub struct AoPipelines {
    pub params_layout: wgpu::BindGroupLayout,
    pub ssao_layout: wgpu::BindGroupLayout,
    pub blur_layout: wgpu::BindGroupLayout,
    pub prepass: wgpu::RenderPipeline,
    pub ssao: wgpu::RenderPipeline,
    pub blur: wgpu::RenderPipeline,
}

fn uniform_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// A `texture_2d<f32>` read with textureLoad (so 32-bit floats need no filtering feature).
pub fn texture_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: false },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

impl AoPipelines {
    /// `frame_layout` and `object_layout` are the scene's groups 0 and 1, which the pre-pass
    /// draws the objects with.
    pub fn new(
        creator: &mut Creator<'_>,
        frame_layout: &wgpu::BindGroupLayout,
        object_layout: &wgpu::BindGroupLayout,
    ) -> Self {
        let params_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::params_layout"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT)],
        });
        let ssao_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::ssao_layout"),
            entries: &[
                uniform_entry(0, wgpu::ShaderStages::FRAGMENT),
                texture_entry(1),
            ],
        });
        let blur_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::blur_layout"),
            entries: &[
                uniform_entry(0, wgpu::ShaderStages::FRAGMENT),
                texture_entry(1),
                texture_entry(2),
            ],
        });
        let prepass_layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("AmbientOcclusion::prepass_pipeline_layout"),
            bind_group_layouts: &[
                Some(frame_layout),
                Some(object_layout),
                Some(&params_layout),
            ],
            immediate_size: 0,
        });
        let prepass = build(
            creator,
            &prepass_layout,
            "AmbientOcclusion::prepass",
            prepass_source(),
            ("vs_main", "fs_main"),
            NORMAL_DEPTH_FORMAT,
            true,
        );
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
        let ssao = build(
            creator,
            &ssao_pipeline_layout,
            "AmbientOcclusion::ssao",
            ssao_source(),
            ("vs_main", "fs_main"),
            AO_FORMAT,
            false,
        );
        let blur_pipeline_layout = fullscreen(
            creator,
            &blur_layout,
            "AmbientOcclusion::blur_pipeline_layout",
        );
        let blur = build(
            creator,
            &blur_pipeline_layout,
            "AmbientOcclusion::blur",
            blur_source(),
            ("vs_main", "fs_main"),
            AO_FORMAT,
            false,
        );
        Self {
            params_layout,
            ssao_layout,
            blur_layout,
            prepass,
            ssao,
            blur,
        }
    }
}

/// One pipeline: the pre-pass draws meshes with depth; the fullscreen passes draw one
/// triangle without vertex buffers or depth.
fn build(
    creator: &mut Creator<'_>,
    layout: &wgpu::PipelineLayout,
    label: &str,
    source: String,
    (vertex, fragment): (&str, &str),
    format: wgpu::TextureFormat,
    meshes: bool,
) -> wgpu::RenderPipeline {
    let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let buffers: &[Option<wgpu::VertexBufferLayout<'_>>] = if meshes {
        &[Some(GpuVertex::LAYOUT)]
    } else {
        &[]
    };
    creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some(vertex),
            compilation_options: Default::default(),
            buffers,
        },
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some(fragment),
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
