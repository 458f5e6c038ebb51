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

/// The scene pass's colour: with MSAA a multisampled texture resolved into `resolved`, which
/// the tone pass reads; without, `resolved` alone.
pub struct SceneTarget {
    pub resolved: wgpu::Texture,
    pub resolved_view: wgpu::TextureView,
    pub msaa_view: Option<wgpu::TextureView>,
    pub size: [u32; 2],
    pub msaa: Msaa,
}

impl SceneTarget {
    pub fn new(
        device: &wgpu::Device,
        size: [u32; 2],
        msaa: Msaa,
        format: SceneFormat,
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
        let resolved = texture(
            "SceneTarget::resolved",
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let samples = msaa.sample_count();
        let msaa_view = (samples > 1).then(|| {
            texture(
                "SceneTarget::msaa",
                samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
            .create_view(&Default::default())
        });
        if let Some(error) = crate::platform::gpu::scope_error(scope) {
            return Err(RenderError::OutOfMemory {
                what: format!("making a {}×{} scene target", size[0], size[1]),
                message: error.to_string(),
            });
        }
        Ok(Self {
            resolved_view: resolved.create_view(&Default::default()),
            resolved,
            msaa_view,
            size,
            msaa,
        })
    }

    /// Its textures: the resolved one and, with MSAA, the multisampled one.
    pub fn texture_count(&self) -> u64 {
        1 + u64::from(self.msaa_view.is_some())
    }

    /// A pass drawing into this colour (resolved, with MSAA) and `depth` (the view target's,
    /// of the same size and samples), loaded and stored as `ops` says (`ops.srgb` is moot:
    /// this target is linear).
    pub fn begin_pass<'e>(
        &'e self,
        encoder: &'e mut wgpu::CommandEncoder,
        label: &str,
        ops: PassOps,
        depth: &'e wgpu::TextureView,
        timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'e>>,
    ) -> wgpu::RenderPass<'e> {
        let (view, resolve_target) = match &self.msaa_view {
            Some(msaa) => (msaa, Some(&self.resolved_view)),
            None => (&self.resolved_view, None),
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
