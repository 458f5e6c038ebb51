//! The scene renderer: reads a [`Scene`] and draws it with one shading model into a
//! [`RenderTarget`]. It knows nothing of windows or egui, so the command line, the tests and
//! the app's viewport all draw through this same code.

use glam::Vec3;

use super::mesh_cache::MeshCache;
use super::pipelines::{PassKind, Pipelines};
use super::uniforms::{FrameUniforms, ObjectUniforms};
use super::{RenderError, RenderTarget};
use crate::scene::{MAX_LIGHTS, MeshKind, Scene, Transform};
use crate::shading::{Evaluation, ShadingModel};

/// Objects one frame can draw (light markers come on top of these).
pub const MAX_OBJECTS: usize = 256;
const OBJECT_SLOTS: usize = MAX_OBJECTS + MAX_LIGHTS;
/// Dynamic uniform offsets must be multiples of 256 bytes on every adapter.
const OBJECT_SLOT_SIZE: u64 = 256;
const MARKER_MESH: MeshKind = MeshKind::Cube { subdivisions: 1 };

/// One draw of the prepared frame.
#[derive(Clone, Copy)]
struct Draw {
    mesh: MeshKind,
    slot: u32,
    lit: bool,
}

pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    pipelines: Pipelines,
    frame_buffer: wgpu::Buffer,
    frame_bind_group: wgpu::BindGroup,
    object_buffer: wgpu::Buffer,
    object_bind_group: wgpu::BindGroup,
    meshes: MeshCache,
    /// Reused every frame: the object slots' bytes and the draw list.
    object_bytes: Vec<u8>,
    draws: Vec<Draw>,
    background: Vec3,
}

impl Renderer {
    /// Builds every pipeline and buffer the renderer will use.
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Self {
        let pipelines = Pipelines::new(device);
        let frame_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("Renderer::frame_uniforms"),
            size: std::mem::size_of::<FrameUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let object_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("Renderer::object_uniforms"),
            size: OBJECT_SLOT_SIZE * OBJECT_SLOTS as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let frame_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("Renderer::frame_bind_group"),
            layout: &pipelines.frame_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: frame_buffer.as_entire_binding(),
            }],
        });
        let object_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("Renderer::object_bind_group"),
            layout: &pipelines.object_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &object_buffer,
                    offset: 0,
                    size: wgpu::BufferSize::new(std::mem::size_of::<ObjectUniforms>() as u64),
                }),
            }],
        });
        Self {
            device: device.clone(),
            queue: queue.clone(),
            pipelines,
            frame_buffer,
            frame_bind_group,
            object_buffer,
            object_bind_group,
            meshes: MeshCache::default(),
            object_bytes: Vec::with_capacity(OBJECT_SLOT_SIZE as usize * OBJECT_SLOTS),
            draws: Vec::with_capacity(OBJECT_SLOTS),
            background: Vec3::ZERO,
        }
    }

    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    /// Render pipelines built at start-up.
    pub fn pipeline_count(&self) -> usize {
        self.pipelines.count()
    }

    /// GPU buffers created for meshes since start-up.
    pub fn mesh_buffers_created(&self) -> u64 {
        self.meshes.buffers_created
    }

    /// Writes this frame's uniforms and makes sure the scene's meshes are on the GPU. Call once
    /// per frame before [`Renderer::encode`]; any number of encodes (models) may follow.
    pub fn prepare(&mut self, scene: &Scene, aspect: f32) -> Result<(), RenderError> {
        if scene.objects.len() > MAX_OBJECTS {
            return Err(RenderError::TooManyObjects {
                count: scene.objects.len(),
                max: MAX_OBJECTS,
            });
        }
        self.draws.clear();
        self.object_bytes.clear();
        let mut push = |uniforms: ObjectUniforms, mesh, lit, draws: &mut Vec<Draw>| {
            let slot = draws.len() as u32;
            let bytes = bytemuck::bytes_of(&uniforms);
            self.object_bytes.extend_from_slice(bytes);
            self.object_bytes
                .resize((slot as usize + 1) * OBJECT_SLOT_SIZE as usize, 0);
            draws.push(Draw { mesh, slot, lit });
        };
        let mut draws = std::mem::take(&mut self.draws);
        for object in &scene.objects {
            let uniforms = ObjectUniforms::new(&object.transform, &object.material);
            push(uniforms, object.mesh, true, &mut draws);
        }
        if scene.settings.show_light_markers {
            for light in scene.lights.iter().take(MAX_LIGHTS) {
                let transform = Transform {
                    translation: light.position,
                    scale: Vec3::splat(scene.settings.light_marker_size),
                    ..Transform::default()
                };
                push(
                    ObjectUniforms::unlit(&transform, light.diffuse),
                    MARKER_MESH,
                    false,
                    &mut draws,
                );
            }
        }
        self.draws = draws;

        let kinds: Vec<MeshKind> = self.draws.iter().map(|d| d.mesh).collect();
        self.meshes.ensure(&self.device, &kinds);
        self.queue.write_buffer(
            &self.frame_buffer,
            0,
            bytemuck::bytes_of(&FrameUniforms::new(scene, aspect)),
        );
        if !self.object_bytes.is_empty() {
            self.queue
                .write_buffer(&self.object_buffer, 0, &self.object_bytes);
        }
        self.background = scene.settings.background;
        Ok(())
    }

    /// Records the scene pass for `model` into `target`, with what [`Renderer::prepare`] wrote.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        model: ShadingModel,
        target: &RenderTarget,
    ) {
        let (view, resolve_target) = match &target.msaa_view {
            Some(msaa) => (msaa, Some(&target.color_view)),
            None => (&target.color_view, None),
        };
        let bg = self.background;
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("Renderer::scene_pass"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color {
                        r: f64::from(bg.x),
                        g: f64::from(bg.y),
                        b: f64::from(bg.z),
                        a: 1.0,
                    }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &target.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.frame_bind_group, &[]);
        for draw in &self.draws {
            let Some(mesh) = self.meshes.get(draw.mesh) else {
                continue;
            };
            let kind = if draw.lit {
                PassKind::Lit(model)
            } else {
                PassKind::Unlit
            };
            pass.set_pipeline(self.pipelines.get(kind, target.msaa));
            let offset = draw.slot * OBJECT_SLOT_SIZE as u32;
            pass.set_bind_group(1, &self.object_bind_group, &[offset]);
            if draw.lit && model.evaluation() == Evaluation::PerFace {
                pass.set_vertex_buffer(0, mesh.per_face.slice(..));
                pass.draw(0..mesh.per_face_count, 0..1);
            } else {
                pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, 0..1);
            }
        }
    }

    /// Prepares, draws and submits one frame of `scene` with `model` into `target`.
    pub fn render(
        &mut self,
        scene: &Scene,
        model: ShadingModel,
        target: &RenderTarget,
    ) -> Result<(), RenderError> {
        self.prepare(scene, target.aspect())?;
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("Renderer::render"),
            });
        self.encode(&mut encoder, model, target);
        self.queue.submit([encoder.finish()]);
        Ok(())
    }
}
