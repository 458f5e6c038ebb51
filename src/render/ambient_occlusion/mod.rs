//! Screen-space ambient occlusion. Before the scene pass, when the scene's AO technique is
//! SSAO: a pre-pass draws the lit objects' view-space normals and linear depth
//! ([`passes::NORMAL_DEPTH_FORMAT`]), the SSAO pass estimates A (1 = open) from them, and a
//! depth-aware blur smooths it. The lit pipelines read the blurred A per pixel in group 3
//! (shaders/ambient_occlusion.wgsl); with AO off they read a 1×1 white texture made at
//! start-up, so nothing they draw changes.
//!
//! What is made when: the group-3 layout, its uniform and the white texture at start-up; the
//! pipelines when AO is first switched on; the textures and bind groups per target size, the
//! first time AO draws at that size (a few sizes are kept). A steady frame, or a change of
//! radius, intensity, samples or blur, creates nothing: those are uniforms.

mod passes;
mod targets;
mod uniforms;

use std::sync::{Mutex, MutexGuard};

use glam::Vec4;

use crate::render::resources::{Creator, ResourceCounts};
use crate::render::target::RenderTarget;
use crate::render::timing::SpanRecorder;
use crate::scene::{AoSettings, AoTechnique, Scene};
use passes::AoPipelines;
pub use passes::{PASS_FILES, modules};
use targets::SizedAo;
pub use uniforms::{AoApplyUniforms, AoUniforms};

/// Target sizes whose AO textures are kept (the window's view, a split view's, a thumbnail).
const KEPT_SIZES: usize = 4;

/// What AO needs once it has been switched on.
struct Enabled {
    pipelines: AoPipelines,
    params: wgpu::Buffer,
    params_group: wgpu::BindGroup,
}

/// Made lazily while a frame is recorded (recording borrows the renderer immutably, and the
/// window's renderer is shared between threads, hence the mutex), with the objects it creates
/// counted here.
#[derive(Default)]
struct Sized {
    kept: Vec<SizedAo>,
    created: ResourceCounts,
    /// The size AO last drew at: what [`AmbientOcclusion::texture_view`] shows.
    last: Option<(u32, u32)>,
}

pub(crate) struct AmbientOcclusion {
    /// Group 3 of the lit pipelines: A (binding 0) and [`AoApplyUniforms`] (binding 1).
    pub apply_layout: wgpu::BindGroupLayout,
    apply_buffer: wgpu::Buffer,
    /// A = 1 everywhere: what the lit pipelines read while AO is off.
    off_group: wgpu::BindGroup,
    /// The kernel for `kernel_samples` samples, remade when the count changes.
    kernel: [Vec4; uniforms::KERNEL_SIZE],
    kernel_samples: u32,
    enabled: Option<Enabled>,
    /// Whether the prepared frame draws SSAO.
    active: bool,
    sized: Mutex<Sized>,
}

/// Group 3 with `ao` as A.
fn apply_group(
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

impl AmbientOcclusion {
    pub fn new(creator: &mut Creator<'_>, queue: &wgpu::Queue) -> Self {
        let apply_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::apply_layout"),
            entries: &[
                passes::texture_entry(0),
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
            ],
        });
        let apply_buffer = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("AmbientOcclusion::apply_uniforms"),
            size: std::mem::size_of::<AoApplyUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let white = creator.texture(&wgpu::TextureDescriptor {
            label: Some("AmbientOcclusion::white"),
            size: wgpu::Extent3d {
                width: 1,
                height: 1,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::R8Unorm,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        queue.write_texture(
            white.as_image_copy(),
            &[255],
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(1),
                rows_per_image: Some(1),
            },
            wgpu::Extent3d {
                width: 1,
                height: 1,
                depth_or_array_layers: 1,
            },
        );
        let white_view = white.create_view(&Default::default());
        let off_group = apply_group(creator, &apply_layout, &white_view, &apply_buffer);
        queue.write_buffer(
            &apply_buffer,
            0,
            bytemuck::bytes_of(&AoApplyUniforms::default()),
        );
        Self {
            apply_layout,
            apply_buffer,
            off_group,
            kernel: uniforms::kernel(AoSettings::default().samples),
            kernel_samples: AoSettings::default().samples,
            enabled: None,
            active: false,
            sized: Mutex::default(),
        }
    }

    /// The per-size state; a panic while it was held left nothing half-made that matters.
    fn sized(&self) -> MutexGuard<'_, Sized> {
        self.sized.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Objects created since start-up that [`Creator`]s outside this module did not count.
    pub fn created_while_recording(&self) -> ResourceCounts {
        self.sized().created
    }

    /// Writes this frame's AO uniforms; builds the pipelines the first time AO is on.
    pub fn prepare(
        &mut self,
        creator: &mut Creator<'_>,
        queue: &wgpu::Queue,
        scene: &Scene,
        aspect: f32,
        layouts: (&wgpu::BindGroupLayout, &wgpu::BindGroupLayout),
    ) {
        let settings = &scene.settings.ambient_occlusion;
        self.active = settings.technique == AoTechnique::Ssao;
        queue.write_buffer(
            &self.apply_buffer,
            0,
            bytemuck::bytes_of(&AoApplyUniforms::from(settings)),
        );
        if !self.active {
            return;
        }
        let enabled = self.enabled.get_or_insert_with(|| {
            let pipelines = AoPipelines::new(creator, layouts.0, layouts.1);
            let params = creator.buffer(&wgpu::BufferDescriptor {
                label: Some("AmbientOcclusion::params"),
                size: std::mem::size_of::<AoUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let params_group = creator.bind_group(&wgpu::BindGroupDescriptor {
                label: Some("AmbientOcclusion::params_group"),
                layout: &pipelines.params_layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: params.as_entire_binding(),
                }],
            });
            Enabled {
                pipelines,
                params,
                params_group,
            }
        });
        if settings.samples != self.kernel_samples {
            self.kernel = uniforms::kernel(settings.samples);
            self.kernel_samples = settings.samples;
        }
        let uniforms = AoUniforms::new(scene, aspect, &self.kernel);
        queue.write_buffer(&enabled.params, 0, bytemuck::bytes_of(&uniforms));
    }

    /// Group 3 with A = 1: for passes that draw no AO (the unlit baseline).
    pub fn off_group(&self) -> wgpu::BindGroup {
        self.off_group.clone()
    }

    /// Records the pre-pass, SSAO and blur for `target`'s size, if the prepared frame has AO
    /// on. `draw_objects` draws the lit objects (groups 0 and 1 and their meshes) into the
    /// pre-pass, whose group 2 is set. Each of the three passes is a pass of the span "ssao".
    /// Returns group 3 for the scene pass; `None` when AO is off (nothing recorded: use
    /// [`AmbientOcclusion::off_group`]).
    pub fn encode(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        target: &RenderTarget,
        spans: &mut SpanRecorder<'_>,
        draw_objects: impl FnOnce(&mut wgpu::RenderPass<'_>),
    ) -> Option<wgpu::BindGroup> {
        let (Some(enabled), true) = (&self.enabled, self.active) else {
            return None;
        };
        let size = (target.width, target.height);
        let mut sized = self.sized();
        let sized = &mut *sized;
        let index = match sized.kept.iter().position(|s| (s.width, s.height) == size) {
            Some(index) => index,
            None => {
                if sized.kept.len() == KEPT_SIZES {
                    sized.kept.remove(0);
                }
                let mut creator = Creator::new(device, &mut sized.created);
                sized.kept.push(SizedAo::new(
                    &mut creator,
                    size,
                    &enabled.pipelines,
                    &enabled.params,
                    &self.apply_layout,
                    &self.apply_buffer,
                ));
                sized.kept.len() - 1
            }
        };
        sized.last = Some(size);
        let textures = &sized.kept[index];
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("AmbientOcclusion::prepass"),
                color_attachments: &[Some(colour_attachment(&textures.normal_depth))],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &textures.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: spans.pass("ssao"),
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&enabled.pipelines.prepass);
            pass.set_bind_group(2, &enabled.params_group, &[]);
            draw_objects(&mut pass);
        }
        let fullscreen = [
            (
                "AmbientOcclusion::ssao",
                &enabled.pipelines.ssao,
                &textures.ssao_group,
                &textures.raw,
            ),
            (
                "AmbientOcclusion::blur",
                &enabled.pipelines.blur,
                &textures.blur_group,
                &textures.blurred,
            ),
        ];
        for (label, pipeline, group, view) in fullscreen {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some(label),
                color_attachments: &[Some(colour_attachment(view))],
                depth_stencil_attachment: None,
                timestamp_writes: spans.pass("ssao"),
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, group, &[]);
            pass.draw(0..3, 0..1);
        }
        Some(textures.apply_group.clone())
    }

    /// The blurred A (R16Float, 1 = open) of the size AO last drew at; `None` before AO has
    /// drawn. Valid until AO draws at [`KEPT_SIZES`] other sizes.
    pub fn texture_view(&self) -> Option<wgpu::TextureView> {
        let sized = self.sized();
        let size = sized.last?;
        sized
            .kept
            .iter()
            .find(|s| (s.width, s.height) == size)
            .map(|s| s.blurred.clone())
    }
}

fn colour_attachment(view: &wgpu::TextureView) -> wgpu::RenderPassColorAttachment<'_> {
    wgpu::RenderPassColorAttachment {
        view,
        depth_slice: None,
        resolve_target: None,
        ops: wgpu::Operations {
            load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
            store: wgpu::StoreOp::Store,
        },
    }
}
