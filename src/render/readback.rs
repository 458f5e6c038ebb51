//! Copying a texture back to the CPU, for screenshots, the command line and tests: colour
//! images and texels, and the shadow maps' depth layers. These wait for the GPU; the window's
//! read-backs, which a browser cannot wait for, are polled ([`super::pending_read`]).

use crate::render::error::RenderError;

/// Reads an RGBA8 texture into an image. Rows are copied with the padded stride wgpu requires
/// and unpadded here.
pub fn read_texture_rgba(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    width: u32,
    height: u32,
) -> Result<image::RgbaImage, RenderError> {
    read_region(device, queue, texture, [0, 0], width, height)
}

/// One texel of an RGBA8 texture (the pixel inspector's GPU value).
pub fn read_texel(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    x: u32,
    y: u32,
) -> Result<[u8; 4], RenderError> {
    let image = read_region(device, queue, texture, [x, y], 1, 1)?;
    Ok(image.get_pixel(0, 0).0)
}

/// One layer of a `Depth32Float` texture array (a shadow map), `side`×`side`, row by row.
pub fn read_depth_layer(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    layer: u32,
    side: u32,
) -> Result<Vec<f32>, RenderError> {
    let region = Region {
        origin: [0, 0, layer],
        aspect: wgpu::TextureAspect::DepthOnly,
        width: side,
        height: side,
        mip_level: 0,
        texel_bytes: 4,
    };
    let bytes = read_bytes(device, queue, texture, &region)?;
    Ok(bytemuck::pod_collect_to_vec::<u8, f32>(&bytes))
}

/// Mip `mip` of layer `layer` of a texture of `texel_bytes`-byte texels (an environment's
/// half-float maps), row by row, as stored.
pub fn read_layer_bytes(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    layer: u32,
    mip: u32,
    texel_bytes: u32,
) -> Result<Vec<u8>, RenderError> {
    let region = Region {
        origin: [0, 0, layer],
        aspect: wgpu::TextureAspect::All,
        width: (texture.width() >> mip).max(1),
        height: (texture.height() >> mip).max(1),
        mip_level: mip,
        texel_bytes,
    };
    read_bytes(device, queue, texture, &region)
}

fn read_region(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    origin: [u32; 2],
    width: u32,
    height: u32,
) -> Result<image::RgbaImage, RenderError> {
    let region = Region {
        origin: [origin[0], origin[1], 0],
        aspect: wgpu::TextureAspect::All,
        width,
        height,
        mip_level: 0,
        texel_bytes: 4,
    };
    let pixels = read_bytes(device, queue, texture, &region)?;
    image::RgbaImage::from_raw(width, height, pixels)
        .ok_or_else(|| RenderError::Readback("image size mismatch".into()))
}

/// A rectangle of one layer and mip of a texture.
pub(super) struct Region {
    pub origin: [u32; 3],
    pub aspect: wgpu::TextureAspect,
    pub width: u32,
    pub height: u32,
    pub mip_level: u32,
    /// 4 for the colour and depth targets.
    pub texel_bytes: u32,
}

/// The region's texels, rows copied with the padded stride wgpu requires and unpadded here.
/// Waits for the GPU.
fn read_bytes(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    region: &Region,
) -> Result<Vec<u8>, RenderError> {
    let copied = copy_region(device, queue, texture, region);
    let slice = copied.buffer.slice(..);
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        let _ = sender.send(result);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    crate::platform::gpu::answer(&receiver)
        .map_err(RenderError::Readback)?
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    copied.unpad()
}

/// A region copied into a buffer of its own that the CPU can map, the copy submitted: where
/// the blocking read and the polled one ([`super::pending_read`]) both start. The buffer is
/// made per request (a click, a save), never per frame, and dropped with the read.
pub(super) struct Copied {
    pub buffer: wgpu::Buffer,
    /// A row's bytes, and its stride in the buffer (wgpu's copy alignment).
    unpadded: u32,
    padded: u32,
}

impl Copied {
    /// The texels, rows unpadded, once the buffer is mapped; unmaps it.
    pub fn unpad(&self) -> Result<Vec<u8>, RenderError> {
        let data = self
            .buffer
            .slice(..)
            .get_mapped_range()
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let rows = data.len() / self.padded as usize;
        let mut pixels = Vec::with_capacity(self.unpadded as usize * rows);
        for row in data.chunks_exact(self.padded as usize) {
            pixels.extend_from_slice(&row[..self.unpadded as usize]);
        }
        drop(data);
        self.buffer.unmap();
        Ok(pixels)
    }
}

/// Records and submits the copy of `region` into a new mappable buffer.
pub(super) fn copy_region(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    region: &Region,
) -> Copied {
    let &Region {
        origin,
        aspect,
        width,
        height,
        mip_level,
        texel_bytes,
    } = region;
    let unpadded = width * texel_bytes;
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let padded = unpadded.div_ceil(align) * align;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback::buffer"),
        size: u64::from(padded) * u64::from(height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("readback::encoder"),
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            origin: wgpu::Origin3d {
                x: origin[0],
                y: origin[1],
                z: origin[2],
            },
            aspect,
            mip_level,
            ..texture.as_image_copy()
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    Copied {
        buffer,
        unpadded,
        padded,
    }
}
