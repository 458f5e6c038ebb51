//! Pipelines of the wireframe overlay (shaders/wireframe.wgsl), built at start-up with the
//! others: line polygon mode where the adapter has it, else a barycentric-edge shader.

use super::pipelines::{PipelineStyle, build_styled};
use super::resources::Creator;
use super::shaders;
use super::target::Msaa;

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
    let (vertex_entry, fragment_entry, polygon_mode) = match kind {
        WireframeKind::Lines => ("vs_main", "fs_main", wgpu::PolygonMode::Line),
        WireframeKind::Edges => ("vs_edges", "fs_edges", wgpu::PolygonMode::Fill),
    };
    // On top of the shaded surface it outlines: same depth passes, nothing written.
    let style = PipelineStyle {
        vertex_entry,
        fragment_entry,
        polygon_mode,
        depth_write: false,
        depth_compare: wgpu::CompareFunction::LessEqual,
        depth_bias: wgpu::DepthBiasState {
            constant: -2,
            slope_scale: -1.0,
            clamp: 0.0,
        },
    };
    let source = shaders::embedded_module(super::pipelines::PassKind::Wireframe);
    let pipelines = build_styled(creator, layout, "wireframe", source, &style);
    (kind, pipelines)
}
