//! Radiance `.hdr` (RGBE) environments through the `image` crate's decoder: the size comes from
//! the header and is checked before the pixels are decoded.

use std::io::Cursor;

use glam::Vec3;
use image::ImageDecoder as _;
use image::codecs::hdr::HdrDecoder;

use super::{check_shape, guarded};

/// A Radiance file's first line: `#?RADIANCE` (or the older `#?RGBE`).
pub(super) const MAGICS: [&[u8]; 2] = [b"#?RADIANCE", b"#?RGBE"];

pub(super) fn decode(bytes: &[u8]) -> Result<(u32, u32, Vec<Vec3>), String> {
    guarded("Radiance HDR", || {
        let decoder = HdrDecoder::new(Cursor::new(bytes))
            .map_err(|e| format!("is not a readable Radiance HDR file: {e}"))?;
        let (width, height) = decoder.dimensions();
        check_shape(width, height)?;
        let mut floats = vec![0f32; width as usize * height as usize * 3];
        decoder
            .read_image(bytemuck::cast_slice_mut(&mut floats))
            .map_err(|e| format!("cannot be decoded: {e}"))?;
        Ok((
            width,
            height,
            floats
                .chunks_exact(3)
                .map(|c| Vec3::new(c[0], c[1], c[2]))
                .collect(),
        ))
    })
}
