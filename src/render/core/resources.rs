//! Counting the GPU objects the renderer creates. Every buffer, texture, bind group, layout,
//! shader module, pipeline and query set the renderer makes goes through [`Creator`], so the
//! tests can assert that steady-state frames create nothing.

use wgpu::util::DeviceExt;

/// How many GPU objects of each kind the renderer has created since start-up (never
/// decremented: a mesh dropped from the cache and uploaded again counts twice).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ResourceCounts {
    pub buffers: u64,
    pub textures: u64,
    pub bind_groups: u64,
    pub bind_group_layouts: u64,
    pub pipeline_layouts: u64,
    pub shader_modules: u64,
    pub pipelines: u64,
    pub query_sets: u64,
    pub samplers: u64,
}

impl ResourceCounts {
    /// All objects of every kind.
    pub fn total(&self) -> u64 {
        self.buffers
            + self.textures
            + self.bind_groups
            + self.bind_group_layouts
            + self.pipeline_layouts
            + self.shader_modules
            + self.pipelines
            + self.query_sets
            + self.samplers
    }
}

impl std::ops::Add for ResourceCounts {
    type Output = Self;

    fn add(self, other: Self) -> Self {
        Self {
            buffers: self.buffers + other.buffers,
            textures: self.textures + other.textures,
            bind_groups: self.bind_groups + other.bind_groups,
            bind_group_layouts: self.bind_group_layouts + other.bind_group_layouts,
            pipeline_layouts: self.pipeline_layouts + other.pipeline_layouts,
            shader_modules: self.shader_modules + other.shader_modules,
            pipelines: self.pipelines + other.pipelines,
            query_sets: self.query_sets + other.query_sets,
            samplers: self.samplers + other.samplers,
        }
    }
}

/// A device that counts what it creates into a [`ResourceCounts`].
pub(crate) struct Creator<'a> {
    pub device: &'a wgpu::Device,
    pub counts: &'a mut ResourceCounts,
}

impl<'a> Creator<'a> {
    pub fn new(device: &'a wgpu::Device, counts: &'a mut ResourceCounts) -> Self {
        Self { device, counts }
    }

    pub fn buffer(&mut self, desc: &wgpu::BufferDescriptor<'_>) -> wgpu::Buffer {
        self.counts.buffers += 1;
        self.device.create_buffer(desc)
    }

    pub fn buffer_init(&mut self, desc: &wgpu::util::BufferInitDescriptor<'_>) -> wgpu::Buffer {
        self.counts.buffers += 1;
        self.device.create_buffer_init(desc)
    }

    pub fn texture(&mut self, desc: &wgpu::TextureDescriptor<'_>) -> wgpu::Texture {
        self.counts.textures += 1;
        self.device.create_texture(desc)
    }

    pub fn bind_group(&mut self, desc: &wgpu::BindGroupDescriptor<'_>) -> wgpu::BindGroup {
        self.counts.bind_groups += 1;
        self.device.create_bind_group(desc)
    }

    pub fn bind_group_layout(
        &mut self,
        desc: &wgpu::BindGroupLayoutDescriptor<'_>,
    ) -> wgpu::BindGroupLayout {
        self.counts.bind_group_layouts += 1;
        self.device.create_bind_group_layout(desc)
    }

    pub fn pipeline_layout(
        &mut self,
        desc: &wgpu::PipelineLayoutDescriptor<'_>,
    ) -> wgpu::PipelineLayout {
        self.counts.pipeline_layouts += 1;
        self.device.create_pipeline_layout(desc)
    }

    pub fn shader_module(&mut self, desc: wgpu::ShaderModuleDescriptor<'_>) -> wgpu::ShaderModule {
        self.counts.shader_modules += 1;
        self.device.create_shader_module(desc)
    }

    pub fn render_pipeline(
        &mut self,
        desc: &wgpu::RenderPipelineDescriptor<'_>,
    ) -> wgpu::RenderPipeline {
        self.counts.pipelines += 1;
        self.device.create_render_pipeline(desc)
    }

    pub fn compute_pipeline(
        &mut self,
        desc: &wgpu::ComputePipelineDescriptor<'_>,
    ) -> wgpu::ComputePipeline {
        self.counts.pipelines += 1;
        self.device.create_compute_pipeline(desc)
    }

    pub fn sampler(&mut self, desc: &wgpu::SamplerDescriptor<'_>) -> wgpu::Sampler {
        self.counts.samplers += 1;
        self.device.create_sampler(desc)
    }

    pub fn query_set(&mut self, desc: &wgpu::QuerySetDescriptor<'_>) -> wgpu::QuerySet {
        self.counts.query_sets += 1;
        self.device.create_query_set(desc)
    }
}
