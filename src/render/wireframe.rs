//! Pipelines of the wireframe overlay (shaders/wireframe.wgsl), built at start-up with the
//! others: line polygon mode where the adapter has it, else a barycentric-edge shader.

use super::resources::Creator;
use super::shaders;
use super::target::{COLOR_FORMAT, DEPTH_FORMAT, Msaa};
use super::vertex::GpuVertex;

/// How the overlay is drawn on this adapter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WireframeKind {
    /// `PolygonMode::Line` on the indexed mesh.
    Lines,
    /// Edge-distance shader on the per-face mesh.
    Edges,
}

pub(crate) fn build(
    creator: &mut Creator<'_>,
    layout: &wgpu::PipelineLayout,
) -> (WireframeKind, Vec<(Msaa, wgpu::RenderPipeline)>) {
    let kind = if creator
        .device
        .features()
        .contains(wgpu::Features::POLYGON_MODE_LINE)
    {
        WireframeKind::Lines
    } else {
        WireframeKind::Edges
    };
    let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("wireframe.wgsl"),
        source: wgpu::ShaderSource::Wgsl(shaders::compose(shaders::WIREFRAME).into()),
    });
    let (vs, fs, polygon_mode) = match kind {
        WireframeKind::Lines => ("vs_main", "fs_main", wgpu::PolygonMode::Line),
        WireframeKind::Edges => ("vs_edges", "fs_edges", wgpu::PolygonMode::Fill),
    };
    let pipelines = Msaa::ALL
        .into_iter()
        .map(|msaa| {
            let label = format!("Pipelines::wireframe.wgsl::{kind:?}::{msaa:?}");
            let pipeline = creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(&label),
                layout: Some(layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some(vs),
                    compilation_options: Default::default(),
                    buffers: &[Some(GpuVertex::LAYOUT)],
                },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(fs),
                    compilation_options: Default::default(),
                    targets: &[Some(COLOR_FORMAT.into())],
                }),
                primitive: wgpu::PrimitiveState {
                    cull_mode: Some(wgpu::Face::Back),
                    polygon_mode,
                    ..Default::default()
                },
                // On top of the shaded surface it outlines: same depth passes, nothing written.
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(false),
                    depth_compare: Some(wgpu::CompareFunction::LessEqual),
                    stencil: Default::default(),
                    bias: wgpu::DepthBiasState {
                        constant: -2,
                        slope_scale: -1.0,
                        clamp: 0.0,
                    },
                }),
                multisample: wgpu::MultisampleState {
                    count: msaa.sample_count(),
                    ..Default::default()
                },
                multiview_mask: None,
                cache: None,
            });
            (msaa, pipeline)
        })
        .collect();
    (kind, pipelines)
}
