//! One layer of a shadow-map depth array as a grey image, for the window's "Shadow map" view.
//! A compute pass reads the stored depth (linear, 0 at the light's near plane, 1 at its far
//! plane: see `scene::light_view`) and writes it as grey into an RGBA8 texture that egui can
//! show. No egui here: the app registers [`ShadowPreview::output`] with egui's renderer.
//!
//! The pipeline is made once; the output texture once per size; the bind group again only
//! when the depth array or the output changes. A steady frame only writes a 16-byte uniform.

use bytemuck::{Pod, Zeroable};

use super::core::bind_groups::{depth_array_entry, uniform_entry, write_storage_entry};
use super::shaders::{Module, ShaderReload, ShaderSet, embedded_source};

/// The preview's format: plain RGBA8, which egui shows and a compute shader may write.
pub const PREVIEW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The largest side the preview is drawn at: a 4096² map is shown scaled down (nearest texel),
/// since no panel is that wide.
pub const PREVIEW_MAX_SIDE: u32 = 512;

/// How depth becomes grey.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DepthShading {
    /// Near the light dark, far light: grey = depth.
    #[default]
    NearDark,
    /// Inverted: near the light light, far dark: grey = 1 − depth.
    NearLight,
}

impl DepthShading {
    pub fn label(self) -> &'static str {
        match self {
            DepthShading::NearDark => "near dark, far light",
            DepthShading::NearLight => "near light, far dark (inverted)",
        }
    }
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ShadowPreviewError {
    #[error("the shadow-map texture is {format:?}, not a depth format")]
    NotDepth { format: wgpu::TextureFormat },
    #[error("shadow-map layer {layer} does not exist: the array has {layers} layers")]
    NoSuchLayer { layer: u32, layers: u32 },
}

/// The uniform the pass reads. Mirrored by `Params` in shaders/shadow_preview.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct PreviewParams {
    layer: u32,
    /// 1: grey = 1 − depth.
    inverted: u32,
    _pad0: u32,
    _pad1: u32,
}

struct Output {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
}

/// The bind group and the depth array and output it was made for.
struct Bound {
    depth: wgpu::TextureView,
    output: wgpu::TextureView,
    group: wgpu::BindGroup,
}

pub struct ShadowPreview {
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
    params: wgpu::Buffer,
    output: Option<Output>,
    bound: Option<Bound>,
    textures_created: u64,
    bind_groups_created: u64,
}

impl ShadowPreview {
    pub fn new(device: &wgpu::Device) -> Self {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("ShadowPreview::layout"),
            entries: &[
                depth_array_entry(0, wgpu::ShaderStages::COMPUTE),
                write_storage_entry(1, PREVIEW_FORMAT, wgpu::TextureViewDimension::D2),
                uniform_entry(2, wgpu::ShaderStages::COMPUTE, false),
            ],
        });
        let pipeline = build_pipeline(
            device,
            &layout,
            &embedded_source(Module::ShadowPreview).source,
        );
        let params = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ShadowPreview::params"),
            size: std::mem::size_of::<PreviewParams>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            pipeline,
            layout,
            params,
            output: None,
            bound: None,
            textures_created: 0,
            bind_groups_created: 0,
        }
    }

    /// Live shader editing: rebuilds the pipeline from `set` if `files` include one of its
    /// module's; on an error the old pipeline stays and the report says why.
    pub fn reload(
        &mut self,
        device: &wgpu::Device,
        set: &ShaderSet,
        files: &[String],
    ) -> ShaderReload {
        let mut report = ShaderReload::default();
        let layout = &self.layout;
        let built = report.module(device, (set, files), Module::ShadowPreview, |source| {
            Ok(build_pipeline(device, layout, &source.source))
        });
        if let Some(pipeline) = built {
            self.pipeline = pipeline;
        }
        report
    }

    /// The preview's side for a map of side `map_side`.
    pub fn side_for(map_side: u32) -> u32 {
        map_side.clamp(1, PREVIEW_MAX_SIDE)
    }

    /// Records the pass that draws layer `layer` of `depth_maps` (a `D2Array` view of a depth
    /// texture) into the preview, and returns the preview's side. The preview is ready when
    /// `encoder`'s commands have run; draw it after the depth passes it shows.
    pub fn encode(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        depth_maps: &wgpu::TextureView,
        layer: u32,
        shading: DepthShading,
    ) -> Result<u32, ShadowPreviewError> {
        let maps = depth_maps.texture();
        let format = maps.format();
        if !format.is_depth_stencil_format() {
            return Err(ShadowPreviewError::NotDepth { format });
        }
        let layers = maps.depth_or_array_layers();
        if layer >= layers {
            return Err(ShadowPreviewError::NoSuchLayer { layer, layers });
        }
        let side = Self::side_for(maps.width().max(maps.height()));
        let output = self.ensure_output(device, side);
        let bound = match self.bound.take() {
            Some(b) if b.depth == *depth_maps && b.output == output => b,
            _ => self.bind(device, depth_maps, output),
        };
        let params = PreviewParams {
            layer,
            inverted: u32::from(shading == DepthShading::NearLight),
            _pad0: 0,
            _pad1: 0,
        };
        queue.write_buffer(&self.params, 0, bytemuck::bytes_of(&params));
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("ShadowPreview::pass"),
                timestamp_writes: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &bound.group, &[]);
            let groups = side.div_ceil(8);
            pass.dispatch_workgroups(groups, groups, 1);
        }
        self.bound = Some(bound);
        Ok(side)
    }

    /// The RGBA8 preview (for egui's `register_native_texture`); `None` before the first
    /// [`ShadowPreview::encode`]. Replaced only when the map's size changes.
    pub fn output(&self) -> Option<&wgpu::TextureView> {
        self.output.as_ref().map(|o| &o.view)
    }

    pub fn output_texture(&self) -> Option<&wgpu::Texture> {
        self.output.as_ref().map(|o| &o.texture)
    }

    /// Output textures made so far (one per size the preview has had).
    pub fn textures_created(&self) -> u64 {
        self.textures_created
    }

    /// Bind groups made so far (one per depth array or output texture).
    pub fn bind_groups_created(&self) -> u64 {
        self.bind_groups_created
    }

    /// The output texture for `side`, made when there is none of that size.
    fn ensure_output(&mut self, device: &wgpu::Device, side: u32) -> wgpu::TextureView {
        if let Some(o) = &self.output
            && o.texture.width() == side
        {
            return o.view.clone();
        }
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("ShadowPreview::output"),
            size: wgpu::Extent3d {
                width: side,
                height: side,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: PREVIEW_FORMAT,
            usage: wgpu::TextureUsages::STORAGE_BINDING
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor {
            label: Some("ShadowPreview::output_view"),
            ..Default::default()
        });
        self.output = Some(Output {
            texture,
            view: view.clone(),
        });
        self.textures_created += 1;
        view
    }

    fn bind(
        &mut self,
        device: &wgpu::Device,
        depth_maps: &wgpu::TextureView,
        output: wgpu::TextureView,
    ) -> Bound {
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("ShadowPreview::bind_group"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(depth_maps),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&output),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: self.params.as_entire_binding(),
                },
            ],
        });
        self.bind_groups_created += 1;
        Bound {
            depth: depth_maps.clone(),
            output,
            group,
        }
    }
}

fn build_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    source: &str,
) -> wgpu::ComputePipeline {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("ShadowPreview::shader"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("ShadowPreview::pipeline_layout"),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    });
    device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("ShadowPreview::pipeline"),
        layout: Some(&pipeline_layout),
        module: &module,
        entry_point: Some("cs_main"),
        compilation_options: Default::default(),
        cache: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wgsl_params_have_the_rust_layout_and_the_shader_validates() {
        let module = naga::front::wgsl::parse_str(&embedded_source(Module::ShadowPreview).source)
            .expect("the preview shader parses");
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::empty(),
        )
        .validate(&module)
        .expect("the preview shader validates");
        let (members, span) = module
            .types
            .iter()
            .find_map(|(_, ty)| match (&ty.name, &ty.inner) {
                (Some(n), naga::TypeInner::Struct { members, span }) if n == "Params" => Some((
                    members
                        .iter()
                        .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                        .collect::<Vec<_>>(),
                    *span,
                )),
                _ => None,
            })
            .expect("a Params struct");
        assert_eq!(span as usize, std::mem::size_of::<PreviewParams>());
        let rust = [
            ("layer", std::mem::offset_of!(PreviewParams, layer)),
            ("inverted", std::mem::offset_of!(PreviewParams, inverted)),
            ("_pad0", std::mem::offset_of!(PreviewParams, _pad0)),
            ("_pad1", std::mem::offset_of!(PreviewParams, _pad1)),
        ];
        for (name, offset) in rust {
            let wgsl = members.iter().find(|(m, _)| m == name).map(|(_, o)| *o);
            assert_eq!(wgsl, Some(offset as u32), "Params.{name}");
        }
    }

    #[test]
    fn large_maps_are_previewed_at_most_512_wide() {
        assert_eq!(ShadowPreview::side_for(256), 256);
        assert_eq!(ShadowPreview::side_for(4096), 512);
    }
}
