//! Draws finished [`RenderTarget`]s into someone else's render pass (the window's), 1:1: one
//! image, two side by side with a divider, or their difference as a heat map. The pipeline
//! is built once for the destination format; the bind group only changes when the targets
//! are recreated; the mode is a small uniform written per frame.

use bytemuck::{Pod, Zeroable};

use super::core::Creator;
use super::shaders::{Module, ShaderReload, ShaderSet, embedded_source};
use crate::render::core::target::RenderTarget;

/// What the composite shows.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum CompositeMode {
    #[default]
    Single,
    /// Image A left of `divider` (0..1 across the view), image B right of it.
    Split { divider: f32 },
    /// max-channel |A − B| × `gain` as a heat map (black, red, yellow, white).
    Difference { gain: f32 },
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct CompositeUniforms {
    target_is_srgb: u32,
    mode: u32,
    divider: f32,
    gain: f32,
}

/// Made once per destination format, by [`super::split::ViewTargets`] (which owns the bind
/// groups); every object it makes is counted.
pub(crate) struct Compositor {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    uniforms: wgpu::Buffer,
    destination: wgpu::TextureFormat,
    target_is_srgb: u32,
}

impl Compositor {
    pub(crate) fn new(creator: &mut Creator<'_>, destination: wgpu::TextureFormat) -> Self {
        let layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("Compositor::layout"),
            entries: &[
                image_entry(0),
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                image_entry(3),
            ],
        });
        let pipeline = build_pipeline(
            creator,
            &layout,
            destination,
            &embedded_source(Module::Composite).source,
        );
        let sampler = creator.sampler(&wgpu::SamplerDescriptor {
            label: Some("Compositor::sampler"),
            ..Default::default()
        });
        let target_is_srgb = u32::from(destination.is_srgb());
        let uniforms = creator.buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("Compositor::uniforms"),
            contents: bytemuck::bytes_of(&CompositeUniforms {
                target_is_srgb,
                mode: 0,
                divider: 0.5,
                gain: 1.0,
            }),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        Self {
            pipeline,
            layout,
            sampler,
            uniforms,
            destination,
            target_is_srgb,
        }
    }

    /// Live shader editing: rebuilds the pipeline from `set` if `files` include one of
    /// composite.wgsl's module; on an error the old pipeline stays and the report says why.
    pub(crate) fn reload(
        &mut self,
        creator: &mut Creator<'_>,
        set: &ShaderSet,
        files: &[String],
    ) -> ShaderReload {
        let mut report = ShaderReload::default();
        let (layout, destination) = (&self.layout, self.destination);
        let device = creator.device;
        let built = report.module(device, (set, files), Module::Composite, |source| {
            Ok(build_pipeline(creator, layout, destination, &source.source))
        });
        if let Some(pipeline) = built {
            self.pipeline = pipeline;
        }
        report
    }

    /// Sets what the next draws show (call in `prepare`, before the pass).
    pub(crate) fn set_mode(&self, queue: &wgpu::Queue, mode: CompositeMode) {
        let (mode, divider, gain) = match mode {
            CompositeMode::Single => (0, 0.5, 1.0),
            CompositeMode::Split { divider } => (1, divider.clamp(0.0, 1.0), 1.0),
            CompositeMode::Difference { gain } => (2, 0.5, gain.max(0.0)),
        };
        let uniforms = CompositeUniforms {
            target_is_srgb: self.target_is_srgb,
            mode,
            divider,
            gain,
        };
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&uniforms));
    }

    /// The bind group that shows `target`; make it when the target is made.
    pub(crate) fn bind(&self, creator: &mut Creator<'_>, target: &RenderTarget) -> wgpu::BindGroup {
        self.bind_pair(creator, target, target)
    }

    /// The bind group for two images (split and difference views): A and B must be the same size.
    pub(crate) fn bind_pair(
        &self,
        creator: &mut Creator<'_>,
        a: &RenderTarget,
        b: &RenderTarget,
    ) -> wgpu::BindGroup {
        creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("Compositor::bind_group"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&a.color_view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: self.uniforms.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: wgpu::BindingResource::TextureView(&b.color_view),
                },
            ],
        })
    }

    /// Draws the bound target over the pass's current viewport.
    pub(crate) fn draw(&self, pass: &mut wgpu::RenderPass<'_>, bind_group: &wgpu::BindGroup) {
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// The compositor's pipeline for `destination`, from `source` (composite.wgsl).
fn build_pipeline(
    creator: &mut Creator<'_>,
    layout: &wgpu::BindGroupLayout,
    destination: wgpu::TextureFormat,
    source: &str,
) -> wgpu::RenderPipeline {
    let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("Compositor::shader"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let pipeline_layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("Compositor::pipeline_layout"),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    });
    creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("Compositor::pipeline"),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(destination.into())],
        }),
        primitive: Default::default(),
        depth_stencil: None,
        multisample: Default::default(),
        multiview_mask: None,
        cache: None,
    })
}

/// A bind-group entry for one of the two images (A at 0, B at 3).
fn image_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: true },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}
