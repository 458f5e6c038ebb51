//! The tone pass's uniforms, bind-group layouts and pipelines (light, and what is not light;
//! each reading one sample a pixel or every MSAA sample), from `shaders/tone/pass.wgsl`.

use bytemuck::{Pod, Zeroable};

use crate::render::core::Creator;
use crate::render::core::bind_groups::{sampler_entry, texture_entry, uniform_entry};
use crate::render::core::target::{COLOR_FORMAT, DEPTH_FORMAT};
use crate::render::shaders::ShaderSource;
use crate::scene::{Scene, TermView};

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
            tone_operator: operator_of(scene),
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

/// A tone pipeline: light for one operator and output (their ids), or not light.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ToneKey {
    /// Exposure, the operator, the encoding.
    Light { operator: u32, output: u32 },
    /// Clamped and written as is (the normals, shadow and AO views).
    Direct,
}

/// The id the pass maps light with: the scene's operator, or the false-colour view's bands.
fn operator_of(scene: &Scene) -> u32 {
    if scene.settings.term == TermView::Luminance {
        crate::shading::tone::false_colour::FALSE_COLOUR_OPERATOR
    } else {
        scene.settings.tone.operator.id()
    }
}

impl ToneKey {
    pub fn light(scene: &Scene) -> Self {
        ToneKey::Light {
            operator: operator_of(scene),
            output: scene.settings.output.id(),
        }
    }
}

/// `source` with the operator and output of `key` as constants in the bodies of
/// `operator_id()` and `draw_output()`.
fn specialised(source: &str, key: ToneKey) -> String {
    let ToneKey::Light { operator, output } = key else {
        return source.to_owned();
    };
    let with = source
        .replace(
            "return tone.tone_operator;",
            &format!("return {operator}u;"),
        )
        .replace("return tone.output;", &format!("return {output}u;"));
    debug_assert!(with != source, "pass.wgsl lost its operator_id() body");
    with
}

/// One reading of the scene target's pipelines, each made when a frame first needs it: at
/// most one per operator and output, and the not-light one.
pub struct TonePipelines {
    samples: bool,
    covered_only: bool,
    built: Vec<(ToneKey, wgpu::RenderPipeline)>,
}

impl TonePipelines {
    /// `samples`: the entry points that read every MSAA sample (for a layout of [`layouts`]
    /// with `samples` too). `covered_only`: with the scene's (single-sample) depth attached,
    /// run only where a surface wrote one: on llvmpipe a full-screen read of the scene target
    /// costs more than a small object's scene pass, and the background needs no mapping.
    pub fn new(samples: bool, covered_only: bool) -> Self {
        Self {
            samples,
            covered_only,
            built: Vec::new(),
        }
    }

    pub fn get(&self, key: ToneKey) -> Option<&wgpu::RenderPipeline> {
        self.built.iter().find(|(k, _)| *k == key).map(|(_, p)| p)
    }

    pub fn len(&self) -> usize {
        self.built.len()
    }

    /// Drops every pipeline (the shader changed); frames make them again as they need them.
    pub fn clear(&mut self) {
        self.built.clear();
    }

    /// Makes `key`'s pipeline unless it is made.
    pub fn ensure(
        &mut self,
        creator: &mut Creator<'_>,
        layout: &wgpu::PipelineLayout,
        source: &ShaderSource,
        key: ToneKey,
    ) {
        if self.get(key).is_some() {
            return;
        }
        let pipeline = self.build(creator, layout, source, key);
        self.built.push((key, pipeline));
    }

    fn build(
        &self,
        creator: &mut Creator<'_>,
        layout: &wgpu::PipelineLayout,
        source: &ShaderSource,
        key: ToneKey,
    ) -> wgpu::RenderPipeline {
        let (entry, name) = match key {
            ToneKey::Light { operator, output } => {
                ("fs_main", format!("light::{operator}::{output}"))
            }
            ToneKey::Direct => ("fs_direct", "direct".to_owned()),
        };
        let suffix = if self.samples { "_samples" } else { "" };
        let covered = if self.covered_only { "::covered" } else { "" };
        let label = format!("ToneMapping::{name}{suffix}{covered}");
        let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&label),
            source: wgpu::ShaderSource::Wgsl(specialised(&source.source, key).into()),
        });
        let entry = format!("{entry}{suffix}");
        let depth_stencil = self.covered_only.then(|| wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(false),
            // The triangle is at the far plane (depth 1), where the background's depth was
            // cleared to: only a nearer depth passes.
            depth_compare: Some(wgpu::CompareFunction::Greater),
            stencil: Default::default(),
            bias: Default::default(),
        });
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
                entry_point: Some(&entry),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: COLOR_FORMAT,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil,
            multisample: wgpu::MultisampleState::default(),
            multiview_mask: None,
            cache: None,
        })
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
    fn a_light_pipeline_has_its_operator_and_output_as_constants() {
        let source = embedded_source(Module::Tone).source;
        let key = ToneKey::Light {
            operator: 4,
            output: 1,
        };
        let text = specialised(&source, key);
        assert!(text.contains("fn operator_id() -> u32 {\n    return 4u;"));
        assert!(text.contains("fn draw_output() -> u32 {\n    return 1u;"));
        assert_eq!(specialised(&source, ToneKey::Direct), source);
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
