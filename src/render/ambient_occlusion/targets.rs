//! The AO textures and bind groups of one target size: made the first time AO draws at that
//! size, then reused (a split view draws two targets of one size, which share them).

use super::passes::{AO_FORMAT, AoPipelines, NORMAL_DEPTH_FORMAT};
use crate::render::core::Creator;
use crate::render::core::target::DEPTH_FORMAT;

pub struct SizedAo {
    pub width: u32,
    pub height: u32,
    pub normal_depth: wgpu::TextureView,
    pub depth: wgpu::TextureView,
    /// SSAO's result before the blur.
    pub raw: wgpu::TextureView,
    /// The blurred A the lit models read.
    pub blurred: wgpu::TextureView,
    pub ssao_group: wgpu::BindGroup,
    pub blur_group: wgpu::BindGroup,
    /// Group 3 of the lit pipelines, with `blurred`.
    pub apply_group: wgpu::BindGroup,
}

impl SizedAo {
    pub fn new(
        creator: &mut Creator<'_>,
        (width, height): (u32, u32),
        pipelines: &AoPipelines,
        params: &wgpu::Buffer,
        apply_layout: &wgpu::BindGroupLayout,
        apply_buffer: &wgpu::Buffer,
    ) -> Self {
        let mut texture = |label: &str, format| {
            creator
                .texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d {
                        width,
                        height,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                        | wgpu::TextureUsages::TEXTURE_BINDING,
                    view_formats: &[],
                })
                .create_view(&Default::default())
        };
        let normal_depth = texture("AmbientOcclusion::normal_depth", NORMAL_DEPTH_FORMAT);
        let depth = texture("AmbientOcclusion::prepass_depth", DEPTH_FORMAT);
        let raw = texture("AmbientOcclusion::raw", AO_FORMAT);
        let blurred = texture("AmbientOcclusion::blurred", AO_FORMAT);
        let ssao_group = creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("AmbientOcclusion::ssao_group"),
            layout: &pipelines.ssao_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: params.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&normal_depth),
                },
            ],
        });
        let blur_group = creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("AmbientOcclusion::blur_group"),
            layout: &pipelines.blur_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: params.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&normal_depth),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::TextureView(&raw),
                },
            ],
        });
        let apply_group = apply_group(creator, apply_layout, &blurred, apply_buffer);
        Self {
            width,
            height,
            normal_depth,
            depth,
            raw,
            blurred,
            ssao_group,
            blur_group,
            apply_group,
        }
    }
}

/// The AO group with `ao` as A.
pub fn apply_group(
    creator: &mut Creator<'_>,
    layout: &wgpu::BindGroupLayout,
    ao: &wgpu::TextureView,
    apply: &wgpu::Buffer,
) -> wgpu::BindGroup {
    creator.bind_group(&wgpu::BindGroupDescriptor {
        label: Some("AmbientOcclusion::apply_group"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(ao),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: apply.as_entire_binding(),
            },
        ],
    })
}
