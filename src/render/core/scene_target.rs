//! The scene pass's colour target: linear radiance, unclamped, in a floating-point texture
//! where the device can draw into one with MSAA and blending, and the tone-mapping pass reads
//! it into the view's 8-bit [`RenderTarget`](super::target::RenderTarget). Made in the tone
//! feature's prepare, one per view size and MSAA; the depth stays the view target's.

use super::target::{Msaa, PassOps};
use crate::render::error::RenderError;

/// What the scene pass draws into.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SceneFormat {
    /// Rgba16Float: radiance above 1 is kept for exposure and the tone curve.
    #[default]
    Float,
    /// Rgba8UnormSrgb, where a float target cannot be drawn into with MSAA 4× and blending
    /// (WebGL2 without `EXT_color_buffer_float`): linear values in an sRGB-encoded texture,
    /// so the darks keep today's precision, but radiance clips at 1 *before* exposure and
    /// the tone curve.
    Srgb8,
}

impl SceneFormat {
    pub fn texture_format(self) -> wgpu::TextureFormat {
        match self {
            SceneFormat::Float => wgpu::TextureFormat::Rgba16Float,
            SceneFormat::Srgb8 => wgpu::TextureFormat::Rgba8UnormSrgb,
        }
    }

    /// Float where the adapter can render into Rgba16Float with 4× MSAA, resolve it, blend
    /// into it (the radiosity views add indirect light) and sample it; else [`Self::Srgb8`].
    /// WebGPU guarantees all of it; on GL it needs `EXT_color_buffer_float` (or the half-float
    /// one), which wgpu reports here.
    pub fn for_adapter(adapter: &wgpu::Adapter) -> Self {
        let features = adapter.get_texture_format_features(wgpu::TextureFormat::Rgba16Float);
        let usages = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING;
        let flags = wgpu::TextureFormatFeatureFlags::MULTISAMPLE_X4
            | wgpu::TextureFormatFeatureFlags::MULTISAMPLE_RESOLVE
            | wgpu::TextureFormatFeatureFlags::BLENDABLE;
        if features.allowed_usages.contains(usages) && features.flags.contains(flags) {
            SceneFormat::Float
        } else {
            log::warn!(
                "this adapter cannot draw into Rgba16Float with 4× MSAA and blending: the scene \
                 target is 8-bit sRGB, so radiance clips at 1 before exposure and tone mapping"
            );
            SceneFormat::Srgb8
        }
    }

    /// From the device alone (no adapter at hand): Float except on GL, whose float support
    /// only the adapter reports ([`Self::for_adapter`]). Elsewhere wgpu validates against
    /// WebGPU's guaranteed format features, which include all that [`Self::for_adapter`] asks.
    pub fn for_device(device: &wgpu::Device) -> Self {
        if device.adapter_info().backend == wgpu::Backend::Gl {
            SceneFormat::Srgb8
        } else {
            SceneFormat::Float
        }
    }
}

/// The scene pass's colour. Without MSAA one texture. With MSAA a multisampled one, which the
/// tone pass reads sample by sample (`per_sample`: each sample mapped and encoded, then
/// averaged, as the 8-bit target's resolve averaged the encoded samples before), or, where a
/// multisampled texture cannot be bound (GL), resolved into a second one that it reads.
pub struct SceneTarget {
    /// What the scene pass draws into.
    pub colour_view: wgpu::TextureView,
    /// Where that resolves, with MSAA read through a resolve.
    pub resolve_view: Option<wgpu::TextureView>,
    /// What the tone pass reads: the multisampled view, the resolved one, or the only one.
    pub read_view: wgpu::TextureView,
    /// Whether `read_view` is multisampled.
    pub read_samples: bool,
    textures: u64,
    pub size: [u32; 2],
    pub msaa: Msaa,
}

impl SceneTarget {
    pub fn new(
        device: &wgpu::Device,
        size: [u32; 2],
        msaa: Msaa,
        format: SceneFormat,
        per_sample: bool,
    ) -> Result<Self, RenderError> {
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let texture = |label: &str, samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: extent,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format: format.texture_format(),
                usage,
                view_formats: &[],
            })
        };
        let scope = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let drawn_and_read =
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING;
        let samples = msaa.sample_count();
        let view = |t: wgpu::Texture| t.create_view(&Default::default());
        let resolves = samples > 1 && !per_sample;
        // A multisampled texture that is resolved is never read: only an attachment, which
        // is all WebGL2 can make of one (glow has no multisampled texture storage).
        let drawn = if resolves {
            wgpu::TextureUsages::RENDER_ATTACHMENT
        } else {
            drawn_and_read
        };
        let colour = view(texture("SceneTarget::colour", samples, drawn));
        let resolve_view =
            resolves.then(|| view(texture("SceneTarget::resolved", 1, drawn_and_read)));
        if let Some(error) = crate::platform::gpu::scope_error(scope) {
            return Err(RenderError::OutOfMemory {
                what: format!("making a {}×{} scene target", size[0], size[1]),
                message: error.to_string(),
            });
        }
        Ok(Self {
            read_view: resolve_view.clone().unwrap_or_else(|| colour.clone()),
            read_samples: samples > 1 && resolve_view.is_none(),
            textures: 1 + u64::from(resolve_view.is_some()),
            colour_view: colour,
            resolve_view,
            size,
            msaa,
        })
    }

    /// Its textures: the one drawn into and, where it resolves, the resolved one.
    pub fn texture_count(&self) -> u64 {
        self.textures
    }

    /// A pass drawing into this colour (resolved, where it resolves) and `depth` (the view
    /// target's, of the same size and samples), loaded and stored as `ops` says (`ops.srgb`
    /// is moot: this target is linear).
    pub fn begin_pass<'e>(
        &'e self,
        encoder: &'e mut wgpu::CommandEncoder,
        label: &str,
        ops: PassOps,
        depth: &'e wgpu::TextureView,
        timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'e>>,
    ) -> wgpu::RenderPass<'e> {
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some(label),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &self.colour_view,
                depth_slice: None,
                resolve_target: self.resolve_view.as_ref(),
                ops: wgpu::Operations {
                    load: ops.colour,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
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
}
