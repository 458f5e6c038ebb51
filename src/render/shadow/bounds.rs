//! The PCF early-out's depth bounds: for each layer, a texture with one texel per
//! [`BOUNDS_TILE`]² tile of the map holding the least and greatest stored depth over the tile
//! grown by [`KERNEL_REACH`] texels (shaders/shadow_bounds.wgsl). Every soft kernel weighs only
//! texels within that reach of its lookup's texel, so where the biased reference is at most
//! the least depth every comparison passes (V = 1 exactly) and where it exceeds the greatest
//! every one fails (V = 0): shadow.wgsl then skips the kernel, whose taps run only in the
//! penumbra. Exact, so the CPU reference stays the truth.
//!
//! A layer's bounds are computed in the frame that draws its depth pass, one dispatch each,
//! in one compute pass after the depth passes; a still frame runs none. The texture and bind
//! group are made with the maps ([`super::storage::MapStorage`]), the pipeline the first time
//! a map is drawn, so nothing is created in a steady frame. An adapter that cannot write a
//! storage texture from a compute shader (WebGL2) gets the texture unwritten and no pipeline;
//! the lit pass is then told (`ShadowUniforms::early_out`) to run every kernel.

use super::uniforms::MAX_SHADOW_LAYERS;
use crate::render::core::Creator;
use crate::render::core::bind_groups::{depth_array_entry, uniform_entry, write_storage_entry};
use crate::render::shaders::{Module, ShaderSource, embedded_source};
use crate::shading::shadow_filter::{BOUNDS_TILE, KERNEL_REACH};

/// Least depth in r, greatest in g; read with `textureLoad` (no filtering feature needed).
pub const BOUNDS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rg32Float;

/// Dynamic uniform offsets must be multiples of 256 bytes on every adapter.
const SLOT: u64 = 256;

/// The shader's workgroup side (`@workgroup_size(8, 8)`).
const WORKGROUP: u32 = 8;

const _: () = assert!(KERNEL_REACH >= 1 && BOUNDS_TILE >= 1);

/// Tiles per side of a `resolution`² map.
pub fn tiles(resolution: u32) -> u32 {
    resolution.div_ceil(BOUNDS_TILE)
}

/// What computing the bounds needs, on an adapter that can.
struct Compute {
    /// The compute pass's group 0: the map array, the bounds (storage) and the layer index.
    layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    /// Slot k (at k × 256 bytes) holds layer index k: written once, read at a dynamic offset.
    layer_indices: wgpu::Buffer,
}

pub(crate) struct BoundsPipeline {
    /// None where the adapter has no storage textures for compute shaders (WebGL2).
    compute: Option<Compute>,
    source: ShaderSource,
    pipeline: Option<wgpu::ComputePipeline>,
}

impl BoundsPipeline {
    pub fn new(creator: &mut Creator<'_>) -> Self {
        let limits = creator.device.limits();
        let compute = (limits.max_storage_textures_per_shader_stage > 0
            && limits.max_compute_workgroups_per_dimension > 0)
            .then(|| Compute::new(creator));
        Self {
            compute,
            source: embedded_source(Module::ShadowBounds),
            pipeline: None,
        }
    }

    /// Whether this adapter computes the bounds (else the lit pass runs every kernel).
    pub fn computes(&self) -> bool {
        self.compute.is_some()
    }
}

impl Compute {
    fn new(creator: &mut Creator<'_>) -> Self {
        let stage = wgpu::ShaderStages::COMPUTE;
        let layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("Shadows::bounds_layout"),
            entries: &[
                depth_array_entry(0, stage),
                write_storage_entry(1, BOUNDS_FORMAT, wgpu::TextureViewDimension::D2Array),
                uniform_entry(2, stage, true),
            ],
        });
        let pipeline_layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("Shadows::bounds_pipeline_layout"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let mut indices = vec![0u8; SLOT as usize * MAX_SHADOW_LAYERS];
        for layer in 0..MAX_SHADOW_LAYERS {
            let at = layer * SLOT as usize;
            indices[at..at + 4].copy_from_slice(&(layer as u32).to_ne_bytes());
        }
        let layer_indices = creator.buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("Shadows::bounds_layer_indices"),
            contents: &indices,
            usage: wgpu::BufferUsages::UNIFORM,
        });
        Self {
            layout,
            pipeline_layout,
            layer_indices,
        }
    }
}

impl BoundsPipeline {
    /// Builds the pipeline unless it exists (or the adapter cannot run it).
    pub fn ensure(&mut self, creator: &mut Creator<'_>) {
        let Some(compute) = &self.compute else {
            return;
        };
        if self.pipeline.is_some() {
            return;
        }
        let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("Shadows::bounds_module"),
            source: wgpu::ShaderSource::Wgsl(self.source.source.as_str().into()),
        });
        self.pipeline = Some(creator.compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("Shadows::bounds_pipeline"),
            layout: Some(&compute.pipeline_layout),
            module: &module,
            entry_point: Some("cs_main"),
            compilation_options: Default::default(),
            cache: None,
        }));
    }

    /// Live editing: the pipeline again from `source`, if it was built.
    pub fn rebuild(&mut self, creator: &mut Creator<'_>, source: &ShaderSource) {
        let built = self.pipeline.is_some();
        self.source = source.clone();
        self.pipeline = None;
        if built {
            self.ensure(creator);
        }
    }

    /// Records one compute pass that computes the bounds of each of `layers` of the maps
    /// bound by `group` (side `resolution`); nothing when `layers` is empty.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        group: &wgpu::BindGroup,
        resolution: u32,
        layers: impl Iterator<Item = u32>,
    ) {
        let Some(pipeline) = &self.pipeline else {
            return;
        };
        let mut layers = layers.peekable();
        if layers.peek().is_none() {
            return;
        }
        let groups = tiles(resolution).div_ceil(WORKGROUP);
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("Shadows::bounds_pass"),
            timestamp_writes: None,
        });
        pass.set_pipeline(pipeline);
        for layer in layers {
            pass.set_bind_group(0, group, &[(u64::from(layer) * SLOT) as u32]);
            pass.dispatch_workgroups(groups, groups, 1);
        }
    }
}

/// The bounds of `layers` maps of side `resolution`: the texture and its whole-array view
/// (bound for writing by the compute pass and for loads by the lit pass).
pub fn texture(
    creator: &mut Creator<'_>,
    pipeline: &BoundsPipeline,
    resolution: u32,
    layers: u32,
) -> (wgpu::Texture, wgpu::TextureView) {
    let written = if pipeline.computes() {
        wgpu::TextureUsages::STORAGE_BINDING
    } else {
        wgpu::TextureUsages::empty()
    };
    let side = tiles(resolution);
    let texture = creator.texture(&wgpu::TextureDescriptor {
        label: Some("Shadows::bounds"),
        size: wgpu::Extent3d {
            width: side,
            height: side,
            depth_or_array_layers: layers,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: BOUNDS_FORMAT,
        usage: written | wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = texture.create_view(&wgpu::TextureViewDescriptor {
        label: Some("Shadows::bounds::array"),
        dimension: Some(wgpu::TextureViewDimension::D2Array),
        array_layer_count: Some(layers),
        ..Default::default()
    });
    (texture, view)
}

/// The compute pass's group for one map array and its bounds (None where nothing computes
/// them).
pub fn bind_group(
    creator: &mut Creator<'_>,
    pipeline: &BoundsPipeline,
    maps: &wgpu::TextureView,
    bounds: &wgpu::TextureView,
) -> Option<wgpu::BindGroup> {
    let compute = pipeline.compute.as_ref()?;
    Some(creator.bind_group(&wgpu::BindGroupDescriptor {
        label: Some("Shadows::bounds_bind_group"),
        layout: &compute.layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(maps),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(bounds),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &compute.layer_indices,
                    offset: 0,
                    size: wgpu::BufferSize::new(16),
                }),
            },
        ],
    }))
}
