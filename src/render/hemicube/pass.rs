//! The GPU side of a shot: the patch triangles, the pipeline, the id and depth targets, the
//! read-back buffer and the timestamp queries, all made once in [`HemicubePass::new`]; a shot
//! writes five face uniforms, records one render pass (a viewport per face) and a copy.

use std::sync::Arc;

use bytemuck::{Pod, Zeroable};

use super::delta_factors::FaceLayout;
use super::views::FaceUniforms;
use crate::radiosity::PatchMesh;
use crate::render::core::Creator;
use crate::render::error::RenderError;

const ID_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R32Uint;
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Dynamic uniform offsets must be multiples of 256 bytes on every adapter.
const FACE_SLOT: u64 = 256;

/// One corner of a patch triangle: world position and the patch it belongs to.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct PatchVertex {
    position: [f32; 3],
    patch: u32,
}

const VERTEX_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: std::mem::size_of::<PatchVertex>() as u64,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Uint32],
};

/// Timestamps at the start and end of the shot's render pass, where the device has them.
struct Timestamps {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    /// Nanoseconds per tick.
    period_ns: f32,
}

pub(super) struct HemicubePass {
    pub layout: FaceLayout,
    vertices: wgpu::Buffer,
    vertex_count: u32,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    pipeline: wgpu::RenderPipeline,
    ids: wgpu::Texture,
    id_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    /// The id texture's rows at `bytes_per_row`, then (with timestamps) the two ticks at
    /// `timestamp_offset`.
    pub readback: wgpu::Buffer,
    pub bytes_per_row: u32,
    pub timestamp_offset: u64,
    timestamps: Option<Timestamps>,
    /// Reused every shot.
    face_bytes: Vec<u8>,
}

impl HemicubePass {
    /// `source`: the hemicube module (shaders/hemicube.wgsl, as the catalogue composes it).
    pub fn new(
        creator: &mut Creator<'_>,
        queue: &wgpu::Queue,
        mesh: &Arc<PatchMesh>,
        layout: FaceLayout,
        source: &str,
    ) -> Result<Self, RenderError> {
        let device = creator.device;
        let corners: Vec<PatchVertex> = (0..mesh.triangles.len())
            .flat_map(|t| {
                let patch = mesh.triangle_patch[t];
                mesh.triangle(t).map(|p| PatchVertex {
                    position: p.to_array(),
                    patch,
                })
            })
            .collect();
        let bytes = std::mem::size_of_val(corners.as_slice()) as u64;
        let max = device.limits().max_buffer_size;
        if bytes > max {
            return Err(RenderError::MeshTooLarge {
                mesh: format!("radiosity patches ({} triangles)", mesh.triangles.len()),
                bytes,
                max,
            });
        }
        let vertices = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("HemicubeFormFactors::vertices"),
            // Never empty: a scene without triangles still gets a (never drawn) buffer.
            size: bytes.max(std::mem::size_of::<PatchVertex>() as u64),
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        queue.write_buffer(&vertices, 0, bytemuck::cast_slice(&corners));

        let uniforms = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("HemicubeFormFactors::face_uniforms"),
            size: FACE_SLOT * u64::from(FaceLayout::FACES),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("HemicubeFormFactors::face_layout"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: true,
                    min_binding_size: wgpu::BufferSize::new(
                        std::mem::size_of::<FaceUniforms>() as u64
                    ),
                },
                count: None,
            }],
        });
        let bind_group = creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("HemicubeFormFactors::face_bind_group"),
            layout: &bind_group_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &uniforms,
                    offset: 0,
                    size: wgpu::BufferSize::new(std::mem::size_of::<FaceUniforms>() as u64),
                }),
            }],
        });
        let pipeline = pipeline(creator, &bind_group_layout, source);

        let size = wgpu::Extent3d {
            width: layout.width(),
            height: layout.height(),
            depth_or_array_layers: 1,
        };
        let ids = creator.texture(&wgpu::TextureDescriptor {
            label: Some("HemicubeFormFactors::ids"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: ID_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let depth = creator.texture(&wgpu::TextureDescriptor {
            label: Some("HemicubeFormFactors::depth"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let id_view = ids.create_view(&wgpu::TextureViewDescriptor {
            label: Some("HemicubeFormFactors::id_view"),
            ..Default::default()
        });
        let depth_view = depth.create_view(&wgpu::TextureViewDescriptor {
            label: Some("HemicubeFormFactors::depth_view"),
            ..Default::default()
        });

        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let bytes_per_row = (layout.width() * 4).div_ceil(align) * align;
        let image_bytes = u64::from(bytes_per_row) * u64::from(layout.height());
        let timestamp_offset = image_bytes.div_ceil(wgpu::QUERY_RESOLVE_BUFFER_ALIGNMENT)
            * wgpu::QUERY_RESOLVE_BUFFER_ALIGNMENT;
        let timestamps = device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY)
            .then(|| Timestamps {
                set: creator.query_set(&wgpu::QuerySetDescriptor {
                    label: Some("HemicubeFormFactors::timestamps"),
                    ty: wgpu::QueryType::Timestamp,
                    count: 2,
                }),
                resolve: creator.buffer(&wgpu::BufferDescriptor {
                    label: Some("HemicubeFormFactors::timestamp_resolve"),
                    size: 16,
                    usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                    mapped_at_creation: false,
                }),
                period_ns: queue.get_timestamp_period(),
            });
        let readback = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("HemicubeFormFactors::readback"),
            size: timestamp_offset + 16,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Ok(Self {
            layout,
            vertices,
            vertex_count: corners.len() as u32,
            uniforms,
            bind_group,
            pipeline,
            ids,
            id_view,
            depth_view,
            readback,
            bytes_per_row,
            timestamp_offset,
            timestamps,
            face_bytes: Vec::with_capacity((FACE_SLOT * u64::from(FaceLayout::FACES)) as usize),
        })
    }

    pub fn has_timestamps(&self) -> bool {
        self.timestamps.is_some()
    }

    pub fn period_ns(&self) -> f32 {
        self.timestamps.as_ref().map_or(0.0, |t| t.period_ns)
    }

    /// Writes the faces' cameras and records the shot: the five faces into the id target,
    /// then the copy of ids (and timestamps) into the read-back buffer.
    pub fn encode(
        &mut self,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        faces: &[FaceUniforms; 5],
    ) {
        self.face_bytes.clear();
        for face in faces {
            self.face_bytes.extend_from_slice(bytemuck::bytes_of(face));
            self.face_bytes.resize(
                self.face_bytes.len().next_multiple_of(FACE_SLOT as usize),
                0,
            );
        }
        queue.write_buffer(&self.uniforms, 0, &self.face_bytes);
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("HemicubeFormFactors::pass"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.id_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        // Reversed Z: 0 is infinitely far.
                        load: wgpu::LoadOp::Clear(0.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: self.timestamps.as_ref().map(|t| {
                    wgpu::RenderPassTimestampWrites {
                        query_set: &t.set,
                        beginning_of_pass_write_index: Some(0),
                        end_of_pass_write_index: Some(1),
                    }
                }),
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            for face in 0..FaceLayout::FACES {
                let [x, y, w, h] = self.layout.viewport(face);
                pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
                pass.set_scissor_rect(x, y, w, h);
                pass.set_bind_group(0, &self.bind_group, &[face * FACE_SLOT as u32]);
                pass.draw(0..self.vertex_count, 0..1);
            }
        }
        encoder.copy_texture_to_buffer(
            self.ids.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.bytes_per_row),
                    rows_per_image: Some(self.layout.height()),
                },
            },
            wgpu::Extent3d {
                width: self.layout.width(),
                height: self.layout.height(),
                depth_or_array_layers: 1,
            },
        );
        if let Some(t) = &self.timestamps {
            encoder.resolve_query_set(&t.set, 0..2, &t.resolve, 0);
            encoder.copy_buffer_to_buffer(&t.resolve, 0, &self.readback, self.timestamp_offset, 16);
        }
    }
}

fn pipeline(
    creator: &mut Creator<'_>,
    faces: &wgpu::BindGroupLayout,
    source: &str,
) -> wgpu::RenderPipeline {
    let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("HemicubeFormFactors::shader"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("HemicubeFormFactors::pipeline_layout"),
        bind_group_layouts: &[Some(faces)],
        immediate_size: 0,
    });
    creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("HemicubeFormFactors::pipeline"),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[Some(VERTEX_LAYOUT)],
        },
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: ID_FORMAT,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        primitive: wgpu::PrimitiveState {
            front_face: wgpu::FrontFace::Ccw,
            // Back faces are drawn: they write "nothing" but still hide what is behind them.
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Greater),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        multiview_mask: None,
        cache: None,
    })
}
