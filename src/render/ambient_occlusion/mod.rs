//! Screen-space ambient occlusion. Before the scene pass, when the scene's AO technique is
//! SSAO: a pre-pass draws the lit objects' view-space normals and linear depth
//! ([`passes::NORMAL_DEPTH_FORMAT`]), the SSAO pass estimates A (1 = open) from them, and a
//! depth-aware blur smooths it, all at SSAO's resolution. At full resolution
//! ([`AoResolution::Full`]) they run at every pixel, with a square blur, and the lit pipelines
//! read A per pixel; at half (the default) at every second pixel along each axis (the pre-pass
//! drawn at half size), with a separable blur, and the lit pipelines upsample A as they read it,
//! depth-aware, so it is not carried across outlines (shaders/ambient_occlusion.wgsl): no AO
//! pass runs at the target's size. With AO off they read a 1×1 white texture made at start-up,
//! so nothing they draw changes.
//!
//! A [`Feature`]: its passes (three at full resolution, four at half, all timed as `ssao`) run
//! in [`Stage::Pre`], for a lit view, once per prepared frame; its group
//! ([`SceneGroup::AmbientOcclusion`]) is read by the lit models.
//!
//! What is made when: the group's layout, its uniform and the white texture at start-up; the
//! pipelines of both resolutions when AO is first switched on; the textures and bind groups of
//! a size and resolution in the prepare of the first frame that draws a lit view of that size
//! with AO on at that resolution (a few are kept). A steady frame, or a change of radius,
//! intensity, samples or blur, creates nothing: those are uniforms.

mod cache;
mod passes;
mod targets;
mod uniforms;

use glam::Vec4;

use crate::render::core::Creator;
use crate::render::core::bind_groups::{SceneGroup, SceneLayouts, texture_entry, uniform_entry};
use crate::render::core::stage::Stage;
use crate::render::error::RenderError;
use crate::render::frame::{Feature, FeaturePass, Objects, Prepare, View};
use crate::render::shaders::{Module, ShaderSource};
use crate::render::timing::SpanRecorder;
use crate::scene::{AoResolution, AoSettings, AoTechnique};
use passes::{AoPipelines, AoSources, MODULES};
use targets::{SizedAo, SizedAoInputs, apply_group};
pub use uniforms::{AoApplyUniforms, AoUniforms};

/// Target sizes (with their resolution) whose AO textures are kept (the window's view, a split
/// view's, a thumbnail).
const KEPT_SIZES: usize = 4;

/// What AO needs once it has been switched on.
struct Enabled {
    pipelines: AoPipelines,
    params: wgpu::Buffer,
    params_group: wgpu::BindGroup,
}

pub(crate) struct AmbientOcclusion {
    /// The lit pipelines' AO group: A (binding 0) and [`AoApplyUniforms`] (binding 1).
    apply_layout: wgpu::BindGroupLayout,
    apply_buffer: wgpu::Buffer,
    /// A = 1 everywhere: what the lit pipelines read while AO is off.
    off_group: wgpu::BindGroup,
    /// The kernel for `kernel_samples` samples, remade when the count changes.
    kernel: [Vec4; uniforms::KERNEL_SIZE],
    kernel_samples: u32,
    sources: AoSources,
    enabled: Option<Enabled>,
    /// Whether the prepared frame draws SSAO.
    active: bool,
    /// The textures of the sizes drawn lately, oldest first.
    kept: Vec<SizedAo>,
    /// The size the prepared frame draws at: what [`AmbientOcclusion::texture_view`] shows.
    last: Option<[u32; 2]>,
    /// The resolution the prepared frame draws SSAO at.
    resolution: AoResolution,
    /// The prepared frame's key (`cache.rs`): its passes are skipped where the size's
    /// textures were last drawn with it.
    frame_key: u64,
}

impl AmbientOcclusion {
    pub fn new(creator: &mut Creator<'_>, queue: &wgpu::Queue) -> Self {
        let apply_layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("AmbientOcclusion::apply_layout"),
            entries: &[
                texture_entry(0, wgpu::ShaderStages::FRAGMENT, false),
                uniform_entry(1, wgpu::ShaderStages::VERTEX_FRAGMENT, false),
            ],
        });
        let apply_buffer = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("AmbientOcclusion::apply_uniforms"),
            size: std::mem::size_of::<AoApplyUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let one_texel = wgpu::Extent3d {
            width: 1,
            height: 1,
            depth_or_array_layers: 1,
        };
        let white = creator.texture(&wgpu::TextureDescriptor {
            label: Some("AmbientOcclusion::white"),
            size: one_texel,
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
            one_texel,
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
            sources: AoSources::default(),
            enabled: None,
            active: false,
            kept: Vec::with_capacity(KEPT_SIZES),
            last: None,
            resolution: AoResolution::default(),
            frame_key: 0,
        }
    }

    /// Builds the pipelines the first time AO is on.
    fn enable(&mut self, creator: &mut Creator<'_>, layouts: &SceneLayouts) -> &Enabled {
        let sources = &self.sources;
        self.enabled.get_or_insert_with(|| {
            let pipelines = AoPipelines::new(creator, layouts, sources);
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
        })
    }

    /// Makes the textures of `size` at the prepared resolution unless they are kept (dropping
    /// the oldest beyond [`KEPT_SIZES`]).
    fn ensure_size(&mut self, creator: &mut Creator<'_>, size: [u32; 2]) {
        let Some(enabled) = &self.enabled else {
            return;
        };
        if self.sized(size).is_some() {
            return;
        }
        if self.kept.len() == KEPT_SIZES {
            self.kept.remove(0);
        }
        let inputs = SizedAoInputs {
            pipelines: &enabled.pipelines,
            params: &enabled.params,
            apply_layout: &self.apply_layout,
            apply_buffer: &self.apply_buffer,
        };
        self.kept.push(SizedAo::new(
            creator,
            (size[0], size[1]),
            self.resolution,
            &inputs,
        ));
    }

    /// The textures of `size` at the prepared frame's resolution.
    fn sized(&self, size: [u32; 2]) -> Option<&SizedAo> {
        self.kept
            .iter()
            .find(|s| [s.width, s.height] == size && s.resolution == self.resolution)
    }

    /// Has the next frame of every size run SSAO, though nothing it reads changed: to measure
    /// what it costs.
    pub fn redraw(&self) {
        for sized in &self.kept {
            sized.drawn.forget();
        }
    }

    /// Whether the prepared frame draws SSAO (before a lit scene pass).
    pub fn is_on(&self) -> bool {
        self.active && self.enabled.is_some()
    }

    /// The blurred A (1 = open) the lit models read for the prepared frame's size, at SSAO's
    /// resolution: R16Float at full, RGBA32Float (A, depth, normal) at half; `None` while AO is off
    /// or before a lit frame with AO on was prepared. A shared handle (creates no GPU object),
    /// redrawn by each later SSAO frame of that size.
    pub fn texture_view(&self) -> Option<wgpu::TextureView> {
        self.sized(self.last?).map(|s| s.blurred.clone())
    }

    /// Records the pre-pass, SSAO and the blur into `sized`'s textures, each pass timed as the
    /// span `ssao`.
    fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &View<'_>,
        spans: &mut SpanRecorder<'_>,
        sized: &SizedAo,
    ) {
        let Some(enabled) = &self.enabled else {
            return;
        };
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("AmbientOcclusion::prepass"),
                color_attachments: &[
                    Some(colour_attachment(&sized.normal_depth)),
                    Some(colour_attachment(&sized.sample_depth)),
                ],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &sized.depth,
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
            // Half the target's size exactly (not the texture's, rounded up), so SSAO pixel i's
            // centre is target position step·(i + ½) along each axis.
            let step = sized.resolution.step() as f32;
            pass.set_viewport(
                0.0,
                0.0,
                sized.width as f32 / step,
                sized.height as f32 / step,
                0.0,
                1.0,
            );
            pass.set_pipeline(&enabled.pipelines.prepass);
            pass.set_bind_group(2, &enabled.params_group, &[]);
            view.geometry.draw_indexed(&mut pass, Objects::Lit);
        }
        for fullscreen in sized.fullscreen(&enabled.pipelines) {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some(fullscreen.label),
                color_attachments: &[Some(colour_attachment(fullscreen.target))],
                depth_stencil_attachment: None,
                timestamp_writes: spans.pass("ssao"),
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(fullscreen.pipeline);
            pass.set_bind_group(0, fullscreen.group, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}

const PASSES: &[FeaturePass] = &[FeaturePass {
    name: "ssao",
    stage: Stage::Pre,
}];

impl Feature for AmbientOcclusion {
    fn name(&self) -> &'static str {
        "SSAO"
    }

    fn passes(&self) -> &'static [FeaturePass] {
        PASSES
    }

    fn modules(&self) -> &'static [Module] {
        &MODULES
    }

    fn scene_layout(&self) -> Option<(SceneGroup, &wgpu::BindGroupLayout)> {
        Some((SceneGroup::AmbientOcclusion, &self.apply_layout))
    }

    fn neutral_group(&self) -> Option<wgpu::BindGroup> {
        Some(self.off_group.clone())
    }

    /// Writes the frame's AO uniforms; builds the pipelines the first time AO is on, and the
    /// textures of the plan's size the first time a lit view of that size draws with AO.
    fn prepare(&mut self, frame: &mut Prepare<'_>) -> Result<(), RenderError> {
        let settings = &frame.scene.settings.ambient_occlusion;
        self.active = settings.technique == AoTechnique::Ssao;
        self.resolution = settings.resolution;
        frame.queue.write_buffer(
            &self.apply_buffer,
            0,
            bytemuck::bytes_of(&AoApplyUniforms::new(settings)),
        );
        if !self.active {
            return Ok(());
        }
        let params = self
            .enable(&mut frame.creator, frame.layouts)
            .params
            .clone();
        if settings.samples != self.kernel_samples {
            self.kernel = uniforms::kernel(settings.samples);
            self.kernel_samples = settings.samples;
        }
        let uniforms = AoUniforms::new(frame.scene, frame.plan.size, &self.kernel);
        self.frame_key = cache::frame_key(&uniforms, self.resolution, frame.scene);
        frame
            .queue
            .write_buffer(&params, 0, bytemuck::bytes_of(&uniforms));
        if frame.plan.draws_lit() {
            self.ensure_size(&mut frame.creator, frame.plan.size);
            self.last = Some(frame.plan.size);
        }
        Ok(())
    }

    /// The occlusion of `size` while AO is on and was prepared for it, else A = 1.
    fn scene_group(&self, size: [u32; 2]) -> Option<&wgpu::BindGroup> {
        let sized = self.sized(size).filter(|_| self.is_on());
        Some(sized.map_or(&self.off_group, |s| &s.apply_group))
    }

    /// For a lit view, once per prepared frame (the window's split halves share a size, so
    /// one estimate serves both).
    fn record_pre(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &View<'_>,
        spans: &mut SpanRecorder<'_>,
    ) -> bool {
        if !self.is_on() || view.mode.lit_model().is_none() {
            return false;
        }
        let Some(sized) = self.sized(view.size()) else {
            log::warn!(
                "SSAO was not prepared for a {}×{} view: drawn without occlusion",
                view.size()[0],
                view.size()[1]
            );
            return false;
        };
        // Nothing SSAO reads changed since these textures were drawn: they hold this frame's
        // occlusion already.
        if sized.drawn.holds(self.frame_key) {
            spans.skip("ssao", "nothing moved");
            return true;
        }
        self.encode(encoder, view, spans, sized);
        sized.drawn.mark_drawn(self.frame_key);
        true
    }

    fn rebuild(
        &mut self,
        creator: &mut Creator<'_>,
        _module: Module,
        source: &ShaderSource,
    ) -> Result<(), String> {
        self.sources.set(source);
        if let Some(enabled) = &mut self.enabled {
            enabled.pipelines.rebuild(creator, source);
        }
        // A new shader computes another A: draw it again.
        self.redraw();
        Ok(())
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
