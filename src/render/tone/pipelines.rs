//! The tone pass's uniforms, bind-group layouts and pipelines (light, and what is not light;
//! each reading one sample a pixel or every MSAA sample), from `shaders/tone/pass.wgsl`.

use bytemuck::{Pod, Zeroable};

use crate::render::core::Creator;
use crate::render::core::bind_groups::{sampler_entry, texture_entry, uniform_entry};
use crate::render::core::target::{COLOR_FORMAT, DEPTH_FORMAT};
use crate::render::shaders::ShaderSource;
use crate::scene::Scene;

/// `ToneUniforms` in shaders/tone/pass.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct ToneUniforms {
    /// The operator's id ([`crate::scene::ToneOperator::id`]).
    pub tone_operator: u32,
    /// 2^EV, as `shading::tone::tone_map` scales.
    pub exposure: f32,
    pub white_point: f32,
    /// The output mode's id (`OUTPUT_*`).
    pub output: u32,
    /// A display value, written as is where no surface is.
    pub background: [f32; 3],
    pub _pad: u32,
}

impl ToneUniforms {
    pub fn of(scene: &Scene) -> Self {
        let tone = &scene.settings.tone;
        Self {
            tone_operator: tone.operator.id(),
            exposure: tone.exposure_ev.exp2(),
            white_point: tone.white_point,
            output: scene.settings.output.id(),
            background: scene.settings.background.to_array(),
            _pad: 0,
        }
    }
}

/// The group's layout: the uniforms and the scene target, at binding 1 (one sample a pixel,
/// with a nearest sampler at 3) or, `samples`, at binding 2 (multisampled, `textureLoad`).
pub fn group_layout(creator: &mut Creator<'_>, samples: bool) -> wgpu::BindGroupLayout {
    let uniforms = uniform_entry(0, wgpu::ShaderStages::FRAGMENT, false);
    let nearest = sampler_entry(
        3,
        wgpu::ShaderStages::FRAGMENT,
        wgpu::SamplerBindingType::NonFiltering,
    );
    let single = [
        uniforms,
        texture_entry(1, wgpu::ShaderStages::FRAGMENT, false),
        nearest,
    ];
    let multisampled = [
        uniforms,
        wgpu::BindGroupLayoutEntry {
            binding: 2,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: false },
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: true,
            },
            count: None,
        },
    ];
    creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(if samples {
            "ToneMapping::samples_group_layout"
        } else {
            "ToneMapping::group_layout"
        }),
        entries: if samples {
            &multisampled[..]
        } else {
            &single[..]
        },
    })
}

/// A group layout and the pipeline layout of it alone.
pub fn layouts(
    creator: &mut Creator<'_>,
    samples: bool,
) -> (wgpu::BindGroupLayout, wgpu::PipelineLayout) {
    let group = group_layout(creator, samples);
    let pipeline = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("ToneMapping::layout"),
        bind_group_layouts: &[Some(&group)],
        immediate_size: 0,
    });
    (group, pipeline)
}

/// One reading of the scene target: light and not light.
pub struct TonePipelines {
    /// Exposure, operator, encoding.
    pub light: wgpu::RenderPipeline,
    /// Clamped and written as is.
    pub direct: wgpu::RenderPipeline,
}

impl TonePipelines {
    /// `samples`: the entry points that read every MSAA sample (`layout` of [`layouts`] with
    /// `samples` too). `covered_only`: with the scene's (single-sample) depth attached, run only
    /// where a surface wrote one: on llvmpipe a full-screen read of the scene target costs more
    /// than a small object's scene pass, and the background needs no mapping.
    pub fn new(
        creator: &mut Creator<'_>,
        layout: &wgpu::PipelineLayout,
        source: &ShaderSource,
        samples: bool,
        covered_only: bool,
    ) -> Self {
        let depth_stencil = covered_only.then(|| wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(false),
            // The triangle is at the far plane (depth 1), where the background's depth was
            // cleared to: only a nearer depth passes.
            depth_compare: Some(wgpu::CompareFunction::Greater),
            stencil: Default::default(),
            bias: Default::default(),
        });
        let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("ToneMapping::shader"),
            source: wgpu::ShaderSource::Wgsl(source.source.as_str().into()),
        });
        let suffix = if samples { "_samples" } else { "" };
        let mut build = |entry: &str| {
            let entry = format!("{entry}{suffix}");
            let entry = entry.as_str();
            let label = format!(
                "ToneMapping::{entry}{}",
                if covered_only { "_covered" } else { "" }
            );
            creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(&label),
                layout: Some(layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: COLOR_FORMAT,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: depth_stencil.clone(),
                multisample: wgpu::MultisampleState::default(),
                multiview_mask: None,
                cache: None,
            })
        };
        Self {
            light: build("fs_main"),
            direct: build("fs_direct"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::layout_check::{assert_same_layout, rust_layout as layout};
    use crate::render::shaders::{Module, embedded_source};

    #[test]
    fn the_uniforms_match_the_shader() {
        let source = embedded_source(Module::Tone).source;
        let rust = layout!(ToneUniforms; tone_operator, exposure, white_point, output, background);
        assert_same_layout(&source, "ToneUniforms", rust);
    }

    #[test]
    fn one_stop_doubles_the_scale() {
        let mut scene = Scene::default();
        scene.settings.tone.exposure_ev = 1.0;
        assert_eq!(ToneUniforms::of(&scene).exposure, 2.0);
        scene.settings.tone.exposure_ev = -2.0;
        assert_eq!(ToneUniforms::of(&scene).exposure, 0.25);
    }
}
