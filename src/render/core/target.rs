//! Offscreen colour + depth targets. The renderer draws only into these; the window and the
//! command line decide what to do with the picture.

use crate::render::error::RenderError;

pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// The colour texture seen as sRGB, where the device can reinterpret it: blending into this
/// view adds in linear light (the radiosity views' indirect light over a linear-output pass).
pub const COLOR_SRGB_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// Samples per pixel of the scene pass.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Msaa {
    #[default]
    Off,
    X4,
}

impl Msaa {
    pub const ALL: [Msaa; 2] = [Msaa::Off, Msaa::X4];

    pub fn sample_count(self) -> u32 {
        match self {
            Msaa::Off => 1,
            Msaa::X4 => 4,
        }
    }
}

/// How a pass begins and ends ([`RenderTarget::begin_pass_with`]).
#[derive(Clone, Copy, Debug)]
pub struct PassOps {
    pub colour: wgpu::LoadOp<wgpu::Color>,
    pub depth: wgpu::LoadOp<f32>,
    /// Store the depth for a later pass (otherwise it is discarded).
    pub keep_depth: bool,
    /// Draw into the sRGB views, where the target has them (see [`COLOR_SRGB_FORMAT`]).
    pub srgb: bool,
}

/// A colour texture (8-bit RGBA, values as written by the shaders), a depth texture and, with
/// MSAA, a multisampled colour texture that resolves into the colour texture.
pub struct RenderTarget {
    pub color: wgpu::Texture,
    pub color_view: wgpu::TextureView,
    pub depth_view: wgpu::TextureView,
    pub msaa_view: Option<wgpu::TextureView>,
    /// The colour (and multisampled) texture as [`COLOR_SRGB_FORMAT`], where the device has
    /// view formats: (colour, multisampled).
    pub srgb_views: Option<(wgpu::TextureView, Option<wgpu::TextureView>)>,
    pub width: u32,
    pub height: u32,
    pub msaa: Msaa,
}

impl RenderTarget {
    pub fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        msaa: Msaa,
    ) -> Result<Self, RenderError> {
        let max = device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::BadSize { width, height, max });
        }
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        // GL (ES) lacks view formats (wgpu's DownlevelFlags::VIEW_FORMATS); the others have them.
        let srgb = device.adapter_info().backend != wgpu::Backend::Gl;
        let srgb_formats: &[wgpu::TextureFormat] = if srgb { &[COLOR_SRGB_FORMAT] } else { &[] };
        let texture = |label: &str, format, samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: if format == COLOR_FORMAT {
                    srgb_formats
                } else {
                    &[]
                },
            })
        };
        let samples = msaa.sample_count();
        // An allocation the device cannot make is an error to report, not a panic.
        let scope = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let color = texture(
            "RenderTarget::color",
            COLOR_FORMAT,
            1,
            // COPY_DST: a CPU image (the traced reference) can be shown in place of a pass.
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::COPY_DST,
        );
        let depth = texture(
            "RenderTarget::depth",
            DEPTH_FORMAT,
            samples,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let msaa_texture = (samples > 1).then(|| {
            texture(
                "RenderTarget::msaa_color",
                COLOR_FORMAT,
                samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
        });
        let msaa_view = msaa_texture
            .as_ref()
            .map(|t| t.create_view(&Default::default()));
        let srgb_view = |t: &wgpu::Texture| {
            t.create_view(&wgpu::TextureViewDescriptor {
                label: Some("RenderTarget::srgb_view"),
                format: Some(COLOR_SRGB_FORMAT),
                ..Default::default()
            })
        };
        let srgb_views = srgb.then(|| (srgb_view(&color), msaa_texture.as_ref().map(srgb_view)));
        if let Some(error) = crate::platform::gpu::scope_error(scope) {
            return Err(RenderError::OutOfMemory {
                what: format!("making a {width}×{height} render target"),
                message: error.to_string(),
            });
        }
        Ok(Self {
            srgb_views,
            color_view: color.create_view(&Default::default()),
            depth_view: depth.create_view(&Default::default()),
            color,
            msaa_view,
            width,
            height,
            msaa,
        })
    }

    /// The GPU textures this target holds: colour, depth and, with MSAA, the multisampled one.
    pub fn texture_count(&self) -> u64 {
        2 + u64::from(self.msaa_view.is_some())
    }

    /// A pass drawing into this target: colour cleared to `clear` (drawn into the
    /// multisampled texture and resolved, with MSAA), depth cleared to 1 and not kept.
    pub fn begin_pass<'e>(
        &'e self,
        encoder: &'e mut wgpu::CommandEncoder,
        label: &str,
        clear: wgpu::Color,
        timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'e>>,
    ) -> wgpu::RenderPass<'e> {
        let ops = PassOps {
            colour: wgpu::LoadOp::Clear(clear),
            depth: wgpu::LoadOp::Clear(1.0),
            keep_depth: false,
            srgb: false,
        };
        self.begin_pass_with(encoder, label, ops, timestamp_writes)
    }

    /// A pass as [`RenderTarget::begin_pass`], with its loads and stores chosen: a pass that
    /// another draws on top of keeps its depth; that one loads both.
    pub fn begin_pass_with<'e>(
        &'e self,
        encoder: &'e mut wgpu::CommandEncoder,
        label: &str,
        ops: PassOps,
        timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'e>>,
    ) -> wgpu::RenderPass<'e> {
        let (view, resolve_target) = match (&self.srgb_views, &self.msaa_view) {
            (Some((srgb, Some(msaa_srgb))), _) if ops.srgb => (msaa_srgb, Some(srgb)),
            (Some((srgb, None)), _) if ops.srgb => (srgb, None),
            (_, Some(msaa)) => (msaa, Some(&self.color_view)),
            (_, None) => (&self.color_view, None),
        };
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some(label),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target,
                ops: wgpu::Operations {
                    load: ops.colour,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &self.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: ops.depth,
                    store: if ops.keep_depth {
                        wgpu::StoreOp::Store
                    } else {
                        wgpu::StoreOp::Discard
                    },
                }),
                stencil_ops: None,
            }),
            timestamp_writes,
            occlusion_query_set: None,
            multiview_mask: None,
        })
    }

    pub fn aspect(&self) -> f32 {
        self.width as f32 / self.height as f32
    }

    /// Writes a CPU image of this target's size into the colour texture, in place of a pass
    /// (nothing is created). An image of another size is ignored.
    pub fn write_rgba(&self, queue: &wgpu::Queue, image: &image::RgbaImage) {
        if image.dimensions() != (self.width, self.height) {
            return;
        }
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &self.color,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            image.as_raw(),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * self.width),
                rows_per_image: Some(self.height),
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
    }

    /// Records a pass that only clears the colour to `colour`.
    pub fn clear(&self, encoder: &mut wgpu::CommandEncoder, colour: glam::Vec3) {
        let clear = wgpu::Color {
            r: f64::from(colour.x),
            g: f64::from(colour.y),
            b: f64::from(colour.z),
            a: 1.0,
        };
        drop(self.begin_pass(encoder, "RenderTarget::clear", clear, None));
    }

    /// Copies the colour texture to the CPU (waits for the GPU).
    pub fn read_rgba(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<image::RgbaImage, RenderError> {
        crate::render::readback::read_texture_rgba(
            device,
            queue,
            &self.color,
            self.width,
            self.height,
        )
    }
}
