//! The radiosity views' pipelines: the solution (Gouraud or flat, one pipeline: the vertex
//! buffers differ), the indirect light added over a lit pass (into the linear scene target, so
//! the sum is linear in either output), and the black objects drawn before a solution exists.

use super::VALUE_SIZE;
use crate::render::core::Creator;
use crate::render::core::scene_target::SceneFormat;
use crate::render::core::target::{DEPTH_FORMAT, Msaa};
use crate::render::core::vertex::GpuVertex;
use crate::render::shaders::ShaderSource;

pub(crate) struct ViewPipelines {
    /// Per MSAA setting, in [`Msaa::ALL`]'s order.
    solution: Vec<wgpu::RenderPipeline>,
    /// Per MSAA setting.
    add: Vec<wgpu::RenderPipeline>,
    black: Vec<wgpu::RenderPipeline>,
}

const PATCH_BUFFERS: &[Option<wgpu::VertexBufferLayout<'static>>] = &[
    Some(wgpu::VertexBufferLayout {
        array_stride: VALUE_SIZE,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![0 => Float32x3],
    }),
    Some(wgpu::VertexBufferLayout {
        array_stride: VALUE_SIZE,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![1 => Float32x3],
    }),
];
const OBJECT_BUFFERS: &[Option<wgpu::VertexBufferLayout<'static>>] = &[Some(GpuVertex::LAYOUT)];

/// Plain addition in linear light: the tone pass clips or maps the sum.
const ADD: wgpu::BlendState = wgpu::BlendState {
    color: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::One,
        dst_factor: wgpu::BlendFactor::One,
        operation: wgpu::BlendOperation::Add,
    },
    alpha: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::Zero,
        dst_factor: wgpu::BlendFactor::One,
        operation: wgpu::BlendOperation::Add,
    },
};

struct Style {
    vertex: &'static str,
    fragment: &'static str,
    buffers: &'static [Option<wgpu::VertexBufferLayout<'static>>],
    format: wgpu::TextureFormat,
    blend: Option<wgpu::BlendState>,
    /// Over a lit pass of coplanar surfaces: LessEqual pulled towards the camera, no write.
    overlay: bool,
}

impl ViewPipelines {
    /// `layouts`: the frame group's layout alone (the patch mesh is in world space, so nothing
    /// else is read), and the scene pipelines' layout (the black objects read group 1).
    /// `source`: the radiosity module (shaders/radiosity.wgsl, as the catalogue composes it).
    pub fn new(
        creator: &mut Creator<'_>,
        (frame_layout, renderer_layout): (&wgpu::BindGroupLayout, &wgpu::PipelineLayout),
        source: &ShaderSource,
        format: SceneFormat,
    ) -> Self {
        let format = format.texture_format();
        let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("RadiosityDraw::shader"),
            source: wgpu::ShaderSource::Wgsl(source.source.as_str().into()),
        });
        let patch_layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("RadiosityDraw::layout"),
            bind_group_layouts: &[Some(frame_layout)],
            immediate_size: 0,
        });
        let patch = |fragment, format, blend, overlay| Style {
            vertex: "vs_main",
            fragment,
            buffers: PATCH_BUFFERS,
            format,
            blend,
            overlay,
        };
        let mut build = |layout: &wgpu::PipelineLayout, style: &Style, msaa: Msaa| {
            let label = format!(
                "RadiosityDraw::{}::{:?}::{msaa:?}",
                style.fragment, style.format
            );
            build(creator, layout, &module, &label, style, msaa)
        };
        let solution = Msaa::ALL
            .map(|m| build(&patch_layout, &patch("fs_main", format, None, false), m))
            .to_vec();
        let add = Msaa::ALL
            .map(|m| build(&patch_layout, &patch("fs_add", format, Some(ADD), true), m))
            .to_vec();
        let black_style = Style {
            vertex: "vs_object",
            fragment: "fs_black",
            buffers: OBJECT_BUFFERS,
            format,
            blend: None,
            overlay: false,
        };
        let black = Msaa::ALL
            .map(|m| build(renderer_layout, &black_style, m))
            .to_vec();
        Self {
            solution,
            add,
            black,
        }
    }

    pub fn solution(&self, msaa: Msaa) -> &wgpu::RenderPipeline {
        &self.solution[msaa_index(msaa)]
    }

    pub fn add(&self, msaa: Msaa) -> &wgpu::RenderPipeline {
        &self.add[msaa_index(msaa)]
    }

    /// Reads the object meshes' vertex buffers and group 1 like the lit passes.
    pub fn black(&self, msaa: Msaa) -> &wgpu::RenderPipeline {
        &self.black[msaa_index(msaa)]
    }
}

fn msaa_index(msaa: Msaa) -> usize {
    match msaa {
        Msaa::Off => 0,
        Msaa::X4 => 1,
    }
}

fn build(
    creator: &mut Creator<'_>,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    label: &str,
    style: &Style,
    msaa: Msaa,
) -> wgpu::RenderPipeline {
    let targets = [Some(wgpu::ColorTargetState {
        format: style.format,
        blend: style.blend,
        write_mask: wgpu::ColorWrites::ALL,
    })];
    let (depth_write, depth_compare, bias) = if style.overlay {
        // As the wireframe overlay: the patch mesh lies in the lit surfaces' planes.
        let bias = wgpu::DepthBiasState {
            constant: -2,
            slope_scale: -1.0,
            clamp: 0.0,
        };
        (false, wgpu::CompareFunction::LessEqual, bias)
    } else {
        let bias = wgpu::DepthBiasState::default();
        (true, wgpu::CompareFunction::Less, bias)
    };
    creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some(style.vertex),
            compilation_options: Default::default(),
            buffers: style.buffers,
        },
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(style.fragment),
            compilation_options: Default::default(),
            targets: &targets,
        }),
        primitive: wgpu::PrimitiveState {
            cull_mode: Some(wgpu::Face::Back),
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(depth_write),
            depth_compare: Some(depth_compare),
            stencil: Default::default(),
            bias,
        }),
        multisample: wgpu::MultisampleState {
            count: msaa.sample_count(),
            ..Default::default()
        },
        multiview_mask: None,
        cache: None,
    })
}
