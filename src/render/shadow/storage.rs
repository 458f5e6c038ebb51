//! Where the maps live: one Depth32Float 2D-array texture (a layer per directional or spot
//! light, six per point light), a view of each layer to draw into, a view of the whole array
//! to sample, the PCF early-out's bounds ([`super::bounds`]), and the lit pipelines' group 2
//! bind group that holds them. Made when shadows are
//! switched on or the resolution or layer count changes, never per frame.

use super::bounds::{self, BoundsPipeline};
use crate::render::core::Creator;
use crate::render::core::bind_groups::{depth_array_entry, sampler_entry, uniform_entry};
use crate::render::error::RenderError;

pub const MAP_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The shadow maps' scene-pass group (2): the shadow uniforms, the map array and the two
/// comparison samplers ([`ComparisonSamplers`]: 2 filtered, 3 nearest) and the maps' depth
/// bounds (4, loaded). Read in the vertex stage too (per-vertex models shade their vertices
/// there).
pub(crate) fn bind_group_layout(creator: &mut Creator<'_>) -> wgpu::BindGroupLayout {
    let stages = wgpu::ShaderStages::VERTEX_FRAGMENT;
    creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("Shadows::bind_group_layout"),
        entries: &[
            uniform_entry(0, stages, false),
            depth_array_entry(1, stages),
            sampler_entry(2, stages, wgpu::SamplerBindingType::Comparison),
            sampler_entry(3, stages, wgpu::SamplerBindingType::Comparison),
            wgpu::BindGroupLayoutEntry {
                binding: 4,
                visibility: stages,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2Array,
                    multisampled: false,
                },
                count: None,
            },
        ],
    })
}

/// The two comparison samplers of group 2, both comparing `reference ≤ stored` (lit ⇔ depth −
/// bias ≤ stored). `filtered` (binding 2) filters linearly: one tap is the bilinear weighting
/// of four texels' comparisons, a 2×2 PCF for the price of one lookup, so shadow.wgsl's 3×3 and
/// 5×5 kernels take 4 and 9 taps (Castaño 2013) and Poisson's 16 taps are each bilinear.
/// `nearest` (binding 3) compares one texel: the hard kernel stays a hard, aliased edge, what
/// the ray-traced reference shows, exactly and on every adapter (not by snapping coordinates
/// to texel centres and trusting the filter's weights there).
pub(crate) struct ComparisonSamplers {
    pub filtered: wgpu::Sampler,
    pub nearest: wgpu::Sampler,
}

/// Both of group 2's samplers, made once with the feature.
pub(crate) fn comparison_sampler(creator: &mut Creator<'_>) -> ComparisonSamplers {
    let mut make = |label, filter| {
        creator.sampler(&wgpu::SamplerDescriptor {
            label: Some(label),
            address_mode_u: wgpu::AddressMode::ClampToEdge,
            address_mode_v: wgpu::AddressMode::ClampToEdge,
            address_mode_w: wgpu::AddressMode::ClampToEdge,
            mag_filter: filter,
            min_filter: filter,
            mipmap_filter: wgpu::MipmapFilterMode::Nearest,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        })
    };
    ComparisonSamplers {
        filtered: make(
            "Shadows::comparison_sampler::filtered",
            wgpu::FilterMode::Linear,
        ),
        nearest: make(
            "Shadows::comparison_sampler::nearest",
            wgpu::FilterMode::Nearest,
        ),
    }
}

/// One map array and what draws into and reads it.
pub(crate) struct MapStorage {
    pub texture: wgpu::Texture,
    /// The whole array, as the lit pass samples it.
    pub array_view: wgpu::TextureView,
    /// One per layer, as a depth pass draws into it.
    pub layer_views: Vec<wgpu::TextureView>,
    pub bind_group: wgpu::BindGroup,
    /// Each layer's tiles' depth bounds, for the PCF early-out; held here, read through the
    /// groups' views.
    #[allow(dead_code)]
    pub bounds: wgpu::Texture,
    /// The compute pass's group that fills `bounds` from the maps (None where the adapter
    /// cannot: see [`BoundsPipeline::computes`]).
    pub bounds_group: Option<wgpu::BindGroup>,
    pub resolution: u32,
    pub layers: u32,
}

impl MapStorage {
    /// `layers` maps of `resolution`² texels; refused beyond the device's limits.
    pub fn new(
        creator: &mut Creator<'_>,
        layout: &wgpu::BindGroupLayout,
        uniforms: &wgpu::Buffer,
        samplers: &ComparisonSamplers,
        bounds_pipeline: &BoundsPipeline,
        resolution: u32,
        layers: u32,
    ) -> Result<Self, RenderError> {
        let limits = creator.device.limits();
        if resolution > limits.max_texture_dimension_2d {
            return Err(RenderError::ShadowResolution {
                resolution,
                max: limits.max_texture_dimension_2d,
            });
        }
        if layers > limits.max_texture_array_layers {
            return Err(RenderError::ShadowLayers {
                layers,
                max: limits.max_texture_array_layers,
            });
        }
        let texture = creator.texture(&wgpu::TextureDescriptor {
            label: Some("Shadows::maps"),
            size: wgpu::Extent3d {
                width: resolution,
                height: resolution,
                depth_or_array_layers: layers,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: MAP_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let array_view = texture.create_view(&wgpu::TextureViewDescriptor {
            label: Some("Shadows::maps::array"),
            dimension: Some(wgpu::TextureViewDimension::D2Array),
            array_layer_count: Some(layers),
            ..Default::default()
        });
        let layer_views = (0..layers)
            .map(|layer| {
                texture.create_view(&wgpu::TextureViewDescriptor {
                    label: Some("Shadows::maps::layer"),
                    dimension: Some(wgpu::TextureViewDimension::D2),
                    base_array_layer: layer,
                    array_layer_count: Some(1),
                    ..Default::default()
                })
            })
            .collect();
        let (bounds, bounds_view) = bounds::texture(creator, bounds_pipeline, resolution, layers);
        let bounds_group = bounds::bind_group(creator, bounds_pipeline, &array_view, &bounds_view);
        let bind_group = creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("Shadows::bind_group"),
            layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniforms.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&array_view),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(&samplers.filtered),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: wgpu::BindingResource::Sampler(&samplers.nearest),
                },
                wgpu::BindGroupEntry {
                    binding: 4,
                    resource: wgpu::BindingResource::TextureView(&bounds_view),
                },
            ],
        });
        Ok(Self {
            texture,
            array_view,
            layer_views,
            bind_group,
            bounds,
            bounds_group,
            resolution,
            layers,
        })
    }
}
