//! The textures, views, uniform buffer and bind groups of one image size and settings: made
//! once when that size is first prepared, and kept while it stays.
//!
//! Every pass draws into a strip of six faces side by side (a viewport per face), and the
//! faces are copied into the cube's layers: one pass per mip instead of six, so that a whole
//! preparation (23 passes at the default sizes) fits one frame's timed passes.

use super::pipelines::{CUBE_FORMAT, EQUIRECT_FORMAT, MOMENTS_FORMAT, Pipelines};
use super::settings::MapSizes;
use super::uniforms::{SLOT, Slots, UNIFORM_SIZE};
use crate::render::core::Creator;

pub(super) struct SizedMaps {
    pub sizes: MapSizes,
    pub slots: Slots,
    pub equirect: wgpu::Texture,
    pub moments_view: wgpu::TextureView,
    pub irradiance_strip: wgpu::Texture,
    pub irradiance_strip_view: wgpu::TextureView,
    pub irradiance: wgpu::Texture,
    pub irradiance_view: wgpu::TextureView,
    /// 6·side × side, side = [`MapSizes::strip_side`], with [`MapSizes::strip_mips`]: the
    /// source, prefiltered and lobe cubes' faces are drawn here, a mip at a time, and copied out.
    pub strip: wgpu::Texture,
    pub strip_views: Vec<wgpu::TextureView>,
    pub source: wgpu::Texture,
    pub source_view: wgpu::TextureView,
    pub prefiltered: wgpu::Texture,
    pub prefiltered_view: wgpu::TextureView,
    pub lobe: wgpu::Texture,
    pub lobe_view: wgpu::TextureView,
    pub equirect_group: wgpu::BindGroup,
    pub moments_group: wgpu::BindGroup,
    /// `downsample_groups[m]` reads source mip m alone, to draw mip m + 1.
    pub downsample_groups: Vec<wgpu::BindGroup>,
    /// The source cube's whole chain: the prefilter and the sharpest lobe read it.
    pub prefilter_group: wgpu::BindGroup,
    /// Every draw's uniforms, written once here (`Slots::contents`).
    _uniforms: wgpu::Buffer,
}

fn cube_view(texture: &wgpu::Texture, label: &str, mips: Option<(u32, u32)>) -> wgpu::TextureView {
    let (base_mip_level, mip_level_count) = mips.map_or((0, None), |(b, c)| (b, Some(c)));
    texture.create_view(&wgpu::TextureViewDescriptor {
        label: Some(label),
        dimension: Some(wgpu::TextureViewDimension::Cube),
        base_mip_level,
        mip_level_count,
        ..Default::default()
    })
}

fn uniform_entry(buffer: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry {
        binding: 0,
        resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
            buffer,
            offset: 0,
            size: wgpu::BufferSize::new(UNIFORM_SIZE),
        }),
    }
}

fn texture_entry(binding: u32, view: &wgpu::TextureView) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry {
        binding,
        resource: wgpu::BindingResource::TextureView(view),
    }
}

impl SizedMaps {
    pub fn new(
        creator: &mut Creator<'_>,
        queue: &wgpu::Queue,
        pipelines: &Pipelines,
        sizes: MapSizes,
    ) -> Self {
        let slots = Slots::new(sizes);
        let mut texture = |label, width, height, layers, mips, format, usage| {
            creator.texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: layers,
                },
                mip_level_count: mips,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        use wgpu::TextureUsages as U;
        let drawn = U::RENDER_ATTACHMENT | U::COPY_SRC;
        let cube = U::TEXTURE_BINDING | U::COPY_DST | U::COPY_SRC;
        let (s, i) = (sizes.specular, sizes.irradiance);
        let equirect = texture(
            "EnvironmentMaps::equirect",
            sizes.width,
            sizes.height,
            1,
            1,
            EQUIRECT_FORMAT,
            U::TEXTURE_BINDING | U::COPY_DST,
        );
        let moments = texture(
            "EnvironmentMaps::moments",
            3 * sizes.blocks[0],
            sizes.blocks[1],
            1,
            1,
            MOMENTS_FORMAT,
            U::RENDER_ATTACHMENT | U::TEXTURE_BINDING,
        );
        let irradiance_strip = texture(
            "EnvironmentMaps::irradiance_strip",
            6 * i,
            i,
            1,
            1,
            CUBE_FORMAT,
            drawn,
        );
        let irradiance = texture("EnvironmentMaps::irradiance", i, i, 6, 1, CUBE_FORMAT, cube);
        let strip = texture(
            "EnvironmentMaps::strip",
            6 * sizes.strip_side(),
            sizes.strip_side(),
            1,
            sizes.strip_mips(),
            CUBE_FORMAT,
            drawn,
        );
        let source = texture(
            "EnvironmentMaps::source",
            s,
            s,
            6,
            sizes.source_mips,
            CUBE_FORMAT,
            cube,
        );
        let prefiltered = texture(
            "EnvironmentMaps::prefiltered",
            s,
            s,
            6,
            sizes.specular_mips,
            CUBE_FORMAT,
            cube,
        );
        let lobe = texture(
            "EnvironmentMaps::lobe",
            sizes.lobe,
            sizes.lobe,
            6,
            sizes.lobe_mips,
            CUBE_FORMAT,
            cube,
        );
        let uniforms = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("EnvironmentMaps::uniforms"),
            size: u64::from(slots.count()) * SLOT,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        queue.write_buffer(&uniforms, 0, &slots.contents());

        let plain = |t: &wgpu::Texture, label| {
            t.create_view(&wgpu::TextureViewDescriptor {
                label: Some(label),
                ..Default::default()
            })
        };
        let equirect_view = plain(&equirect, "EnvironmentMaps::equirect_view");
        let moments_view = plain(&moments, "EnvironmentMaps::moments_view");
        let irradiance_strip_view = plain(&irradiance_strip, "EnvironmentMaps::irradiance_strip");
        let irradiance_view = cube_view(&irradiance, "EnvironmentMaps::irradiance_view", None);
        let strip_views = (0..sizes.strip_mips())
            .map(|m| {
                strip.create_view(&wgpu::TextureViewDescriptor {
                    label: Some("EnvironmentMaps::strip_mip"),
                    base_mip_level: m,
                    mip_level_count: Some(1),
                    ..Default::default()
                })
            })
            .collect();
        let source_view = cube_view(&source, "EnvironmentMaps::source_view", None);
        let prefiltered_view = cube_view(&prefiltered, "EnvironmentMaps::prefiltered_view", None);
        let lobe_view = cube_view(&lobe, "EnvironmentMaps::lobe_view", None);

        let sampler_entry = wgpu::BindGroupEntry {
            binding: 4,
            resource: wgpu::BindingResource::Sampler(&pipelines.sampler),
        };
        let equirect_group = creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("EnvironmentMaps::equirect_group"),
            layout: &pipelines.equirect_layout,
            entries: &[uniform_entry(&uniforms), texture_entry(1, &equirect_view)],
        });
        let moments_group = creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("EnvironmentMaps::moments_group"),
            layout: &pipelines.moments_layout,
            entries: &[uniform_entry(&uniforms), texture_entry(2, &moments_view)],
        });
        let mut cube_group = |label, view: &wgpu::TextureView| {
            creator.bind_group(&wgpu::BindGroupDescriptor {
                label: Some(label),
                layout: &pipelines.cube_layout,
                entries: &[
                    uniform_entry(&uniforms),
                    texture_entry(3, view),
                    sampler_entry.clone(),
                ],
            })
        };
        let downsample_groups = (0..sizes.source_mips - 1)
            .map(|m| {
                let view = cube_view(&source, "EnvironmentMaps::source_mip", Some((m, 1)));
                cube_group("EnvironmentMaps::downsample_group", &view)
            })
            .collect();
        let prefilter_group = cube_group("EnvironmentMaps::prefilter_group", &source_view);
        Self {
            sizes,
            slots,
            equirect,
            moments_view,
            irradiance_strip,
            irradiance_strip_view,
            irradiance,
            irradiance_view,
            strip,
            strip_views,
            source,
            prefiltered,
            prefiltered_view,
            source_view,
            lobe,
            lobe_view,
            equirect_group,
            moments_group,
            downsample_groups,
            prefilter_group,
            _uniforms: uniforms,
        }
    }

    /// Writes the image's texels into the equirect texture (RGB to RGBA f32).
    pub fn upload(&self, queue: &wgpu::Queue, image: &crate::scene::EnvironmentImage) {
        let texels: Vec<[f32; 4]> = image.texels.iter().map(|t| [t.x, t.y, t.z, 1.0]).collect();
        queue.write_texture(
            self.equirect.as_image_copy(),
            bytemuck::cast_slice(&texels),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(image.width * 16),
                rows_per_image: Some(image.height),
            },
            wgpu::Extent3d {
                width: image.width,
                height: image.height,
                depth_or_array_layers: 1,
            },
        );
    }
}
