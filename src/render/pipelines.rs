//! The generic render pipelines, built once at start-up: each shading model and the unlit pass,
//! for each MSAA setting. Switching model or MSAA only picks another pipeline. They draw any
//! scene; [`super::specialised`] builds faster ones for a scene's constants beside them, from
//! the module bodies kept here.

use std::collections::HashMap;

use super::draw_constants::DrawPart;
use super::resources::Creator;
use super::shaders;
use super::target::{COLOR_FORMAT, DEPTH_FORMAT, Msaa};
use super::vertex::GpuVertex;
use super::wireframe::WireframeKind;
use crate::shading::ShadingModel;

/// What a pipeline draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PassKind {
    Lit(ShadingModel),
    /// Constant colour: light markers (and the unlit baseline of the benchmarks).
    Unlit,
    /// Triangle edges over the shaded picture (see [`super::wireframe`]).
    Wireframe,
}

pub struct Pipelines {
    pub frame_layout: wgpu::BindGroupLayout,
    pub object_layout: wgpu::BindGroupLayout,
    /// Group 2: the shadow maps (see [`super::shadow`]); unlit and wireframe passes ignore it.
    pub shadow_layout: wgpu::BindGroupLayout,
    /// Group 3 with A = 1 (AO off): for draws outside a frame, such as the warm-up.
    pub ao_off: wgpu::BindGroup,
    layout: wgpu::PipelineLayout,
    pipelines: HashMap<(PassKind, Msaa), wgpu::RenderPipeline>,
    /// Each live pass's module body (prelude and files, no draw part), as last built: what
    /// specialised pipelines are made from.
    bodies: HashMap<PassKind, String>,
    pub wireframe: WireframeKind,
}

impl Pipelines {
    /// `ao_layout`: group 3, ambient occlusion (see [`super::ambient_occlusion`]); `ao_off`
    /// one such group with AO off.
    pub(crate) fn new(
        creator: &mut Creator<'_>,
        ao_layout: &wgpu::BindGroupLayout,
        ao_off: wgpu::BindGroup,
    ) -> Self {
        let mut uniform_layout = |label, dynamic| {
            creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some(label),
                entries: &[wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: dynamic,
                        min_binding_size: None,
                    },
                    count: None,
                }],
            })
        };
        let frame_layout = uniform_layout("Pipelines::frame_layout", false);
        let object_layout = uniform_layout("Pipelines::object_layout", true);
        let shadow_layout = super::shadow::bind_group_layout(creator);
        let layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("Pipelines::layout"),
            bind_group_layouts: &[
                Some(&frame_layout),
                Some(&object_layout),
                Some(&shadow_layout),
                Some(ao_layout),
            ],
            immediate_size: 0,
        });

        let mut pipelines = HashMap::new();
        let mut bodies = HashMap::new();
        for kind in super::shader_source::all_passes() {
            let body = shaders::embedded_body(kind);
            let label = super::shader_source::pass_name(kind);
            for (msaa, pipeline) in build_module(creator, &layout, label, kind, &body) {
                pipelines.insert((kind, msaa), pipeline);
            }
            bodies.insert(kind, body);
        }
        let (wireframe, built) = super::wireframe::build(creator, &layout);
        for (msaa, pipeline) in built {
            pipelines.insert((PassKind::Wireframe, msaa), pipeline);
        }
        Self {
            frame_layout,
            object_layout,
            shadow_layout,
            ao_off,
            layout,
            pipelines,
            bodies,
            wireframe,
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

    /// The module body `kind`'s pipelines were last built from.
    pub(crate) fn body(&self, kind: PassKind) -> Option<&str> {
        self.bodies.get(&kind).map(String::as_str)
    }

    /// Puts a rebuilt module's pipelines in place of its old ones (which are dropped).
    pub(crate) fn replace(
        &mut self,
        kind: PassKind,
        body: String,
        built: Vec<(Msaa, wgpu::RenderPipeline)>,
    ) {
        for (msaa, pipeline) in built {
            self.pipelines.insert((kind, msaa), pipeline);
        }
        self.bodies.insert(kind, body);
    }
}

/// How a module's pipelines differ: entry points, fill mode and depth state. Everything else
/// (vertex layout, target format, culling, MSAA variants, labels) is shared.
pub(crate) struct PipelineStyle {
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

/// A live pass's generic pipelines, one per MSAA setting, from its module body.
pub(crate) fn build_module(
    creator: &mut Creator<'_>,
    layout: &wgpu::PipelineLayout,
    file: &str,
    kind: PassKind,
    body: &str,
) -> Vec<(Msaa, wgpu::RenderPipeline)> {
    let source = shaders::with_draw_part(body, kind, DrawPart::Generic);
    build_styled(creator, layout, file, source, &PipelineStyle::SURFACE)
}

/// One module's pipelines in the given style, one per MSAA setting.
pub(crate) fn build_styled(
    creator: &mut Creator<'_>,
    layout: &wgpu::PipelineLayout,
    file: &str,
    source: String,
    style: &PipelineStyle,
) -> Vec<(Msaa, wgpu::RenderPipeline)> {
    let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(file),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    Msaa::ALL
        .into_iter()
        .map(|msaa| {
            let label = format!("Pipelines::{file}::{}::{msaa:?}", style.fragment_entry);
            let desc = descriptor(layout, &module, &label, style, msaa, &[]);
            (msaa, creator.render_pipeline(&desc))
        })
        .collect()
}

const VERTEX_BUFFERS: &[Option<wgpu::VertexBufferLayout<'static>>] = &[Some(GpuVertex::LAYOUT)];
const TARGETS: &[Option<wgpu::ColorTargetState>] = &[Some(wgpu::ColorTargetState {
    format: COLOR_FORMAT,
    blend: None,
    write_mask: wgpu::ColorWrites::ALL,
})];

/// Every pipeline's description: `module`'s entry points in `style`, for `msaa`, with the
/// values of its pipeline-overridable `constants` (none but in specialised ones).
pub(crate) fn descriptor<'a>(
    layout: &'a wgpu::PipelineLayout,
    module: &'a wgpu::ShaderModule,
    label: &'a str,
    style: &PipelineStyle,
    msaa: Msaa,
    constants: &'a [(&'a str, f64)],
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
            targets: TARGETS,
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
