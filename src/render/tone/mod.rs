//! Tone mapping, the frame's last pass ([`Stage::Post`], span `tone`): the scene pass draws
//! linear radiance, unclamped, into a [`SceneTarget`] (Rgba16Float where the device can, see
//! [`SceneFormat`]); this pass reads it and writes the view's 8-bit target: exposure (×2^EV),
//! the operator (`shaders/tone/operators.wgsl`), then the output encoding (`encode_output`,
//! display as is or linear to sRGB). The CPU twin is `encode_output(shading::tone::tone_map(…))`.
//!
//! The normals, shadow and AO term views are not light: their pixels are written as is
//! (clamped), with no exposure or encoding, as they were before.
//!
//! With MSAA the pass maps and encodes each sample and averages them, which is what the 8-bit
//! target's resolve did with the encoded samples before (so edges keep today's look, and a
//! bright edge does not alias); on GL, where a multisampled texture cannot be bound, the
//! scene target is resolved first and its mean mapped.
//!
//! The scene targets are made in prepare, one per (size, MSAA), and at most [`KEPT`] are kept.

mod pipelines;

pub use pipelines::ToneUniforms;
use pipelines::{ToneKey, TonePipelines, layouts};

use crate::render::core::Creator;
use crate::render::core::scene_target::{SceneFormat, SceneTarget};
use crate::render::core::stage::Stage;
use crate::render::core::target::Msaa;
use crate::render::draw_mode::DrawMode;
use crate::render::error::RenderError;
use crate::render::frame::{Feature, FeaturePass, Prepare, View};
use crate::render::shaders::{Module, ShaderSource, embedded_source};
use crate::render::timing::SpanRecorder;
use crate::scene::OutputMode;

/// The span the pass is timed under.
pub const TONE_SPAN: &str = "tone";

/// Scene targets kept (the view's size and the one before: a window being resized makes a new
/// one per size, and a float target with MSAA takes 40 bytes a pixel).
pub const KEPT: usize = 2;

const PASSES: &[FeaturePass] = &[FeaturePass {
    name: TONE_SPAN,
    stage: Stage::Post,
}];

struct Kept {
    target: SceneTarget,
    group: wgpu::BindGroup,
    /// The prepared frame that last asked for it.
    last_used: u64,
}

/// One way of reading the scene target: its layouts and pipelines.
struct Reading {
    group_layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    /// One sample a pixel: only where the scene's depth says a surface is (without MSAA, the
    /// depth is single-sample too). Every MSAA sample: every pixel.
    pipelines: TonePipelines,
    /// One sample a pixel without the depth test: GL's resolved MSAA target, whose depth is
    /// multisampled and so cannot be attached to this single-sample pass, and any target
    /// with the environment as its background (light where no surface is).
    every_pixel: Option<TonePipelines>,
}

impl Reading {
    fn new(creator: &mut Creator<'_>, samples: bool) -> Self {
        let (group_layout, pipeline_layout) = layouts(creator, samples);
        let covered_only = !samples;
        Self {
            group_layout,
            pipeline_layout,
            pipelines: TonePipelines::new(samples, covered_only),
            // Also where the environment is the background: its pixels hold no depth either.
            every_pixel: covered_only.then(|| TonePipelines::new(samples, false)),
        }
    }

    fn clear(&mut self) {
        self.pipelines.clear();
        if let Some(every_pixel) = &mut self.every_pixel {
            every_pixel.clear();
        }
    }

    fn pipeline_count(&self) -> usize {
        self.pipelines.len() + self.every_pixel.as_ref().map_or(0, TonePipelines::len)
    }
}

pub(crate) struct ToneMapping {
    pub format: SceneFormat,
    /// One sample a pixel: without MSAA, or resolved.
    single: Reading,
    /// Every MSAA sample, where a multisampled texture can be bound (not on GL).
    samples: Option<Reading>,
    /// What the pipelines are made from, as each is first needed.
    source: ShaderSource,
    uniforms: wgpu::Buffer,
    /// Reads one sample a pixel at its centre.
    nearest: wgpu::Sampler,
    targets: Vec<Kept>,
    frame: u64,
    /// The prepared scene's term view is not light (normals, shadow, AO).
    not_light: bool,
    /// The prepared scene's background, a display value.
    background: [f32; 3],
    /// The prepared scene's light pipeline.
    light: ToneKey,
    /// The prepared scene shows the environment behind it: every pixel is light.
    sky: bool,
}

impl ToneMapping {
    pub fn new(creator: &mut Creator<'_>, format: SceneFormat) -> Self {
        let source = embedded_source(Module::Tone);
        // WebGL2 (GLES 3.0) has no multisampled texture binding.
        let gl = creator.device.adapter_info().backend == wgpu::Backend::Gl;
        let single = Reading::new(creator, false);
        let samples = (!gl).then(|| Reading::new(creator, true));
        let uniforms = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("ToneMapping::uniforms"),
            size: std::mem::size_of::<ToneUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let nearest = creator.sampler(&wgpu::SamplerDescriptor {
            label: Some("ToneMapping::nearest"),
            ..Default::default()
        });
        Self {
            format,
            single,
            samples,
            source,
            uniforms,
            nearest,
            targets: Vec::new(),
            frame: 0,
            not_light: false,
            background: [0.0; 3],
            light: ToneKey::Direct,
            sky: false,
        }
    }

    /// Its pipelines made so far: light (one per operator and output a frame has used) and
    /// not light, for the readings frames have used.
    pub fn pipeline_count(&self) -> usize {
        self.single.pipeline_count() + self.samples.as_ref().map_or(0, Reading::pipeline_count)
    }

    /// The scene target for views of `size` and `msaa`, if a prepared frame made one.
    pub fn scene_target(&self, size: [u32; 2], msaa: Msaa) -> Option<&SceneTarget> {
        self.find(size, msaa).map(|k| &k.target)
    }

    fn find(&self, size: [u32; 2], msaa: Msaa) -> Option<&Kept> {
        self.targets
            .iter()
            .find(|k| k.target.size == size && k.target.msaa == msaa)
    }

    /// Makes the scene target of the plan's size (dropping the least recently used beyond
    /// [`KEPT`]).
    fn ensure_target(
        &mut self,
        creator: &mut Creator<'_>,
        size: [u32; 2],
        msaa: Msaa,
    ) -> Result<(), RenderError> {
        let frame = self.frame;
        if let Some(kept) = self
            .targets
            .iter_mut()
            .find(|k| k.target.size == size && k.target.msaa == msaa)
        {
            kept.last_used = frame;
            return Ok(());
        }
        let per_sample = self.samples.is_some();
        let target = SceneTarget::new(creator.device, size, msaa, self.format, per_sample)?;
        creator.counts.textures += target.texture_count();
        let uniforms = wgpu::BindGroupEntry {
            binding: 0,
            resource: self.uniforms.as_entire_binding(),
        };
        let scene = |binding| wgpu::BindGroupEntry {
            binding,
            resource: wgpu::BindingResource::TextureView(&target.read_view),
        };
        let group = match &self.samples {
            Some(samples) if target.read_samples => {
                creator.bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("ToneMapping::samples_group"),
                    layout: &samples.group_layout,
                    entries: &[uniforms, scene(2)],
                })
            }
            _ => creator.bind_group(&wgpu::BindGroupDescriptor {
                label: Some("ToneMapping::group"),
                layout: &self.single.group_layout,
                entries: &[
                    uniforms,
                    scene(1),
                    wgpu::BindGroupEntry {
                        binding: 3,
                        resource: wgpu::BindingResource::Sampler(&self.nearest),
                    },
                ],
            }),
        };
        if self.targets.len() >= KEPT
            && let Some(oldest) = (0..self.targets.len()).min_by_key(|&i| self.targets[i].last_used)
        {
            self.targets.swap_remove(oldest);
        }
        self.targets.push(Kept {
            target,
            group,
            last_used: frame,
        });
        Ok(())
    }

    /// The pipelines and layout that read a target of `msaa`: every sample where a
    /// multisampled texture binds, else one sample a pixel (covered pixels only without MSAA,
    /// every pixel of GL's resolved target with it).
    fn reading(&mut self, msaa: Msaa) -> (&mut TonePipelines, &wgpu::PipelineLayout) {
        let single = &mut self.single;
        let sky = self.sky;
        match (&mut self.samples, &mut single.every_pixel) {
            (Some(samples), _) if msaa != Msaa::Off => {
                (&mut samples.pipelines, &samples.pipeline_layout)
            }
            (_, Some(every_pixel)) if msaa != Msaa::Off || sky => {
                (every_pixel, &single.pipeline_layout)
            }
            _ => (&mut single.pipelines, &single.pipeline_layout),
        }
    }

    /// Whether `mode`'s pixels are light (exposed, mapped, encoded) rather than a normal or a
    /// factor written as is.
    fn is_light(&self, mode: DrawMode) -> bool {
        !(self.not_light && mode.lit_model().is_some())
    }
}

impl Feature for ToneMapping {
    fn name(&self) -> &'static str {
        "tone mapping"
    }

    fn passes(&self) -> &'static [FeaturePass] {
        PASSES
    }

    fn modules(&self) -> &'static [Module] {
        &[Module::Tone]
    }

    /// Without MSAA the pass runs only where the scene's depth says a surface is.
    fn reads_scene_depth(&self, _mode: DrawMode) -> bool {
        true
    }

    fn prepare(&mut self, frame: &mut Prepare<'_>) -> Result<(), RenderError> {
        self.frame += 1;
        let scene = frame.scene;
        let uniforms = ToneUniforms::of(scene);
        frame
            .queue
            .write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&uniforms));
        self.not_light = scene.settings.term.encoding(OutputMode::Linear) != OutputMode::Linear;
        self.background = uniforms.background;
        self.light = ToneKey::light(scene);
        self.sky = scene.settings.environment.shows_background();
        let (light, not_light) = (self.light, self.not_light);
        let source = self.source.clone();
        let (pipelines, layout) = self.reading(frame.plan.msaa);
        pipelines.ensure(&mut frame.creator, layout, &source, light);
        if not_light {
            pipelines.ensure(&mut frame.creator, layout, &source, ToneKey::Direct);
        }
        let size = frame.plan.size;
        if size.contains(&0) {
            return Ok(());
        }
        self.ensure_target(&mut frame.creator, size, frame.plan.msaa)
    }

    fn record_post(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &View<'_>,
        spans: &mut SpanRecorder<'_>,
    ) {
        let Some(kept) = self.find(view.size(), view.target.msaa) else {
            return;
        };
        // Without MSAA the scene's depth is single-sample like this pass: attached, so only the
        // covered pixels run the shader.
        // With the environment behind the scene every pixel is light.
        let covered_only = view.target.msaa == Msaa::Off && !self.sky;
        let pipelines = match (&self.samples, &self.single.every_pixel) {
            (Some(samples), _) if kept.target.read_samples => &samples.pipelines,
            (_, Some(every_pixel)) if !covered_only => every_pixel,
            _ => &self.single.pipelines,
        };
        let key = if self.is_light(view.mode) {
            self.light
        } else {
            ToneKey::Direct
        };
        // Prepare made it for this frame's plan.
        let Some(pipeline) = pipelines.get(key) else {
            return;
        };
        // The background is a display value, written as is (as the scene pass's clear was).
        let [r, g, b] = self.background.map(f64::from);
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("ToneMapping::pass"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view.target.color_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a: 1.0 }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: covered_only.then_some(
                wgpu::RenderPassDepthStencilAttachment {
                    view: &view.target.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Load,
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                },
            ),
            timestamp_writes: spans.pass(TONE_SPAN),
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, &kept.group, &[]);
        pass.draw(0..3, 0..1);
    }

    fn rebuild(
        &mut self,
        creator: &mut Creator<'_>,
        _module: Module,
        source: &ShaderSource,
    ) -> Result<(), String> {
        // Made again from the new source as frames need them; the one in use at once, so a
        // reload that breaks it shows now.
        self.source = source.clone();
        self.single.clear();
        if let Some(samples) = &mut self.samples {
            samples.clear();
        }
        let single = &mut self.single;
        let layout = &single.pipeline_layout;
        single.pipelines.ensure(creator, layout, source, self.light);
        Ok(())
    }
}
