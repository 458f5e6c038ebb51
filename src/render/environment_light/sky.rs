//! The environment as the background (`shaders/sky.wgsl`): one full-view triangle in the
//! scene pass, after the objects, where no object wrote a depth. Its pipeline per MSAA setting
//! is made when a frame first shows the environment behind the scene; its group when the maps
//! it reads change.

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec4};

use crate::render::core::Creator;
use crate::render::core::bind_groups::{cube_entry, sampler_entry, uniform_entry};
use crate::render::core::pipeline_style::scene_targets;
use crate::render::core::scene_target::SceneFormat;
use crate::render::core::target::{DEPTH_FORMAT, Msaa};
use crate::render::environment::EnvironmentMapViews;
use crate::render::shaders::ShaderSource;

/// `Sky` in sky.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct SkyUniforms {
    pub inverse_view_proj: Mat4,
    pub camera_position: Vec4,
    /// cos and sin of the rotation, the intensity, the prefiltered mip.
    pub turn: Vec4,
    /// x: 1 for the sharp source cube.
    pub sharp: Vec4,
}

const _: () = assert!(std::mem::size_of::<SkyUniforms>() == 112);

pub(super) struct Sky {
    layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    uniforms: wgpu::Buffer,
    group: Option<wgpu::BindGroup>,
    pipelines: Vec<(Msaa, wgpu::RenderPipeline)>,
    format: SceneFormat,
}

impl Sky {
    pub fn new(creator: &mut Creator<'_>, format: SceneFormat) -> Self {
        let fragment = wgpu::ShaderStages::FRAGMENT;
        let layout = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("Sky::group_layout"),
            entries: &[
                uniform_entry(0, fragment, false),
                cube_entry(1, fragment),
                cube_entry(2, fragment),
                sampler_entry(3, fragment, wgpu::SamplerBindingType::Filtering),
            ],
        });
        let pipeline_layout = creator.pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("Sky::layout"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let uniforms = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("Sky::uniforms"),
            size: std::mem::size_of::<SkyUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            layout,
            pipeline_layout,
            uniforms,
            group: None,
            pipelines: Vec::new(),
            format,
        }
    }

    /// The group over `maps` (after they change), or none without maps.
    pub fn bind(&mut self, creator: &mut Creator<'_>, maps: Option<&EnvironmentMapViews<'_>>) {
        self.group = maps.map(|maps| {
            creator.bind_group(&wgpu::BindGroupDescriptor {
                label: Some("Sky::group"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: self.uniforms.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::TextureView(maps.source),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::TextureView(maps.prefiltered),
                    },
                    wgpu::BindGroupEntry {
                        binding: 3,
                        resource: wgpu::BindingResource::Sampler(maps.sampler),
                    },
                ],
            })
        });
    }

    pub fn write(&self, queue: &wgpu::Queue, uniforms: &SkyUniforms) {
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(uniforms));
    }

    /// Makes the pipeline for `msaa` if it is not made yet.
    pub fn ensure(&mut self, creator: &mut Creator<'_>, msaa: Msaa, source: &ShaderSource) {
        if self.pipelines.iter().all(|(m, _)| *m != msaa) {
            let pipeline = self.build(creator, msaa, source);
            self.pipelines.push((msaa, pipeline));
        }
    }

    /// Pipelines made from `source` again (an edited sky.wgsl), for the settings made so far.
    pub fn rebuild(&mut self, creator: &mut Creator<'_>, source: &ShaderSource) {
        let made: Vec<Msaa> = self.pipelines.iter().map(|(m, _)| *m).collect();
        self.pipelines = made
            .into_iter()
            .map(|msaa| (msaa, self.build(creator, msaa, source)))
            .collect();
    }

    pub fn pipeline_count(&self) -> usize {
        self.pipelines.len()
    }

    fn build(
        &self,
        creator: &mut Creator<'_>,
        msaa: Msaa,
        source: &ShaderSource,
    ) -> wgpu::RenderPipeline {
        let label = format!("Sky::{msaa:?}");
        let module = creator.shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&label),
            source: wgpu::ShaderSource::Wgsl(source.source.as_str().into()),
        });
        let targets = scene_targets(self.format);
        creator.render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(&label),
            layout: Some(&self.pipeline_layout),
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
                targets: &targets,
            }),
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                // Not written: the tone pass tells the background by its cleared depth.
                depth_write_enabled: Some(false),
                // At the far plane: only where the cleared depth (1) is left.
                depth_compare: Some(wgpu::CompareFunction::LessEqual),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState {
                count: msaa.sample_count(),
                ..Default::default()
            },
            multiview_mask: None,
            cache: None,
        })
    }

    /// Draws the background into the open scene pass, if its pipeline and group are made.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, msaa: Msaa) {
        let (Some(group), Some((_, pipeline))) =
            (&self.group, self.pipelines.iter().find(|(m, _)| *m == msaa))
        else {
            return;
        };
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, group, &[]);
        pass.draw(0..3, 0..1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::layout_check::{assert_same_layout, rust_layout as layout};
    use crate::render::shaders::{Module, embedded_source};

    #[test]
    fn the_sky_uniforms_have_the_wgsl_layout() {
        let source = embedded_source(Module::Sky).source;
        let rust = layout!(SkyUniforms; inverse_view_proj, camera_position, turn, sharp);
        assert_same_layout(&source, "Sky", rust);
    }
}
