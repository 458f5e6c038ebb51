//! Reading the maps back (tests, the inspector): one face and mip of a half-float texture,
//! decoded to f32. Waits for the GPU; never per frame.

use super::error::EnvironmentMapError;

/// A half float's value.
pub fn f16_to_f32(h: u16) -> f32 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exponent = i32::from((h >> 10) & 0x1f);
    let fraction = f32::from(h & 0x3ff);
    match exponent {
        0 => sign * fraction * 2f32.powi(-24),
        31 if fraction == 0.0 => sign * f32::INFINITY,
        31 => f32::NAN,
        e => sign * (1.0 + fraction / 1024.0) * 2f32.powi(e - 15),
    }
}

/// Layer `layer`, mip `mip` of a half-float texture of `channels` channels (Rgba16Float: 4,
/// Rg16Float: 2), row by row, `channels` values a texel.
pub fn read_half_texels(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    layer: u32,
    mip: u32,
    channels: u32,
) -> Result<Vec<f32>, EnvironmentMapError> {
    let bytes = crate::render::read_layer_bytes(device, queue, texture, layer, mip, channels * 2)
        .map_err(|e| EnvironmentMapError::Readback(e.to_string()))?;
    Ok(bytes
        .chunks_exact(2)
        .map(|b| f16_to_f32(u16::from_le_bytes([b[0], b[1]])))
        .collect())
}
