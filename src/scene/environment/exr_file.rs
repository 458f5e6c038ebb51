//! OpenEXR environments through the `exr` crate: the header is checked first (a layer with R,
//! G and B, no DWA compression, an equirectangular size within the budget), then the first such
//! layer's largest level is decoded to f32.

use std::io::Cursor;

use exr::meta::MetaData;
use exr::meta::header::Header;
use exr::prelude::{Compression, ReadChannels as _, ReadLayers as _};
use glam::Vec3;

use super::{check_shape, guarded};

/// OpenEXR's magic number, the file's first four bytes.
pub(super) const MAGIC: [u8; 4] = [0x76, 0x2f, 0x31, 0x01];

/// The converter's sentence for a DWA file.
const CONVERT_DWA: &str = "shadelab cannot read DWA-compressed EXR files (their decoding is not \
    in the Rust `exr` crate to OpenEXR's values): rewrite it losslessly with ZIP compression, \
    e.g. `oiiotool in.exr --compression zip -o out.exr`, or in Python with the OpenEXR package \
    (`pip install OpenEXR`; assets/environments/README.md has the five lines)";

pub(super) fn decode(bytes: &[u8]) -> Result<(u32, u32, Vec<Vec3>), String> {
    let meta = guarded("OpenEXR header", || {
        MetaData::read_from_buffered(Cursor::new(bytes), false)
            .map_err(|e| format!("is not a readable OpenEXR file: {e}"))
    })?;
    let header = meta
        .headers
        .iter()
        .find(|h| !h.deep && has_rgb(h))
        .ok_or_else(|| {
            let names: Vec<String> = meta
                .headers
                .iter()
                .flat_map(|h| h.channels.list.iter().map(|c| c.name.to_string()))
                .collect();
            format!(
                "has no layer with R, G and B channels (its channels: {})",
                names.join(", ")
            )
        })?;
    if matches!(
        header.compression,
        Compression::DWAA(_) | Compression::DWAB(_)
    ) {
        return Err(
            format!("is {:?}-compressed. {CONVERT_DWA}", header.compression).replace("(None)", ""),
        );
    }
    let (w, h) = (header.layer_size.width(), header.layer_size.height());
    let width = u32::try_from(w).map_err(|_| format!("is {w} texels wide, too wide"))?;
    let height = u32::try_from(h).map_err(|_| format!("is {h} texels high, too high"))?;
    check_shape(width, height)?;
    let image = guarded("OpenEXR", || {
        exr::prelude::read()
            .no_deep_data()
            .largest_resolution_level()
            .rgb_channels(
                |size, _| (size.width(), vec![Vec3::ZERO; size.width() * size.height()]),
                |(row, texels): &mut (usize, Vec<Vec3>), at, (r, g, b): (f32, f32, f32)| {
                    texels[at.y() * *row + at.x()] = Vec3::new(r, g, b);
                },
            )
            .first_valid_layer()
            .all_attributes()
            .from_buffered(Cursor::new(bytes))
            .map_err(|e| format!("cannot be decoded: {e}"))
    })?;
    let (decoded_width, texels) = image.layer_data.channel_data.pixels;
    if decoded_width != w || texels.len() != w * h {
        return Err(format!(
            "decoded to {} texels, its header says {w}×{h}",
            texels.len()
        ));
    }
    Ok((width, height, texels))
}

fn has_rgb(header: &Header) -> bool {
    ["R", "G", "B"].iter().all(|name| {
        header
            .channels
            .list
            .iter()
            .any(|c| c.name.to_string() == *name)
    })
}
