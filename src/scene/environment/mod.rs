//! Environments as data: an equirectangular image of linear RGB radiance (from a Radiance
//! `.hdr` or an OpenEXR `.exr` file, a shipped one, or the procedural sky) and the settings
//! that choose one. No GPU types; image-based lighting's math is `shading::ibl`'s.

mod equirect;
mod exr_file;
mod hdr_file;
mod resolve;
mod settings;
mod shipped;
mod sky;

use std::path::{Path, PathBuf};

use glam::Vec3;

pub use equirect::{equirect_direction, equirect_uv, texel_direction};
pub use resolve::{SKY_HEIGHT, resolve_source};
pub use settings::{
    BACKGROUND_BLUR_RANGE, EnvironmentBackground, EnvironmentSettings, EnvironmentSource,
    INTENSITY_RANGE, IrradianceMethod, ROTATION_RANGE, SpecularMethod,
};
pub use shipped::ShippedEnvironment;
pub use sky::ProceduralSky;

/// The most texels an environment may have: 4096×2048 (100 MB as f32 RGB), far above what
/// diffuse and prefiltered lighting need. Checked from the header, before decoding.
pub const MAX_ENVIRONMENT_PIXELS: u64 = 4096 * 2048;

/// The largest environment file read: an uncompressed 4096×2048 f32 RGBA EXR fits.
pub const MAX_ENVIRONMENT_FILE_BYTES: u64 = 192 * 1024 * 1024;

/// An equirectangular (latitude–longitude) image of linear RGB radiance, `width = 2·height`.
/// Row 0 is the top (+Y, the zenith), row `height − 1` the bottom; column `i`'s centre is at
/// longitude φ = 2π·((i + ½)/width − ½), with the image's centre (φ = 0) looking along −Z and
/// φ = +90° along +X (`shading::ibl::equirect` has the mapping). Every texel is finite and
/// non-negative.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvironmentImage {
    pub width: u32,
    pub height: u32,
    /// Row-major, `width × height`.
    pub texels: Vec<Vec3>,
}

impl EnvironmentImage {
    /// Checks the shape and the values: `width = 2·height`, `height ≥ 1`, within
    /// [`MAX_ENVIRONMENT_PIXELS`], `width·height` texels, each finite and non-negative.
    pub fn new(width: u32, height: u32, texels: Vec<Vec3>) -> Result<Self, String> {
        check_shape(width, height)?;
        if texels.len() as u64 != u64::from(width) * u64::from(height) {
            return Err(format!(
                "has {} texels, a {width}×{height} image has {}",
                texels.len(),
                u64::from(width) * u64::from(height)
            ));
        }
        if let Some(at) = texels.iter().position(|t| !t.is_finite()) {
            return Err(format!(
                "texel ({}, {}) is {}: every texel must be a finite radiance",
                at % width as usize,
                at / width as usize,
                texels[at]
            ));
        }
        if let Some(at) = texels.iter().position(|t| t.min_element() < 0.0) {
            return Err(format!(
                "texel ({}, {}) is {}: radiance cannot be negative",
                at % width as usize,
                at / width as usize,
                texels[at]
            ));
        }
        Ok(Self {
            width,
            height,
            texels,
        })
    }

    /// The texel in column `x`, row `y`.
    pub fn texel(&self, x: u32, y: u32) -> Vec3 {
        self.texels[(y * self.width + x) as usize]
    }
}

/// Why an image of this size cannot be an environment: not 2:1, empty, or over the budget.
pub(crate) fn check_shape(width: u32, height: u32) -> Result<(), String> {
    let pixels = u64::from(width) * u64::from(height);
    if pixels > MAX_ENVIRONMENT_PIXELS {
        return Err(format!(
            "is {width}×{height} ({:.1} million texels), over the limit of {} million \
             (4096×2048): scale it down first (e.g. `oiiotool in.exr --resize 2048x1024 -o out.exr`)",
            pixels as f64 / 1e6,
            MAX_ENVIRONMENT_PIXELS / 1_000_000
        ));
    }
    if height == 0 || u64::from(width) != 2 * u64::from(height) {
        return Err(format!(
            "is {width}×{height}, not an equirectangular (latitude–longitude) image: its width \
             must be twice its height (a cube map or a cropped panorama must be converted to \
             one first)"
        ));
    }
    Ok(())
}

/// An environment read from a file, with what the reading changed.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadedEnvironment {
    pub image: EnvironmentImage,
    /// Channel values below zero that were set to zero. Lossy compression (DWA) rings around
    /// bright lights and leaves them: the shipped files hold some (docs/environments.md).
    pub negatives_clamped: usize,
}

/// Why an environment file cannot be used. Every message names the file.
#[derive(Debug, thiserror::Error)]
pub enum EnvironmentError {
    #[error("cannot read environment {path}: {source}")]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("environment {path}: {message}")]
    Invalid { path: PathBuf, message: String },
}

impl EnvironmentError {
    fn invalid(path: &Path, message: impl Into<String>) -> Self {
        EnvironmentError::Invalid {
            path: path.to_owned(),
            message: message.into(),
        }
    }
}

/// Reads an environment file (`.hdr` or `.exr`, told apart by their first bytes).
pub fn load_environment(path: &Path) -> Result<LoadedEnvironment, EnvironmentError> {
    // In a browser a path names a file picked in the page (kept by name), as for OBJ meshes.
    let read = crate::platform::user_file::read_regular(path, MAX_ENVIRONMENT_FILE_BYTES);
    let bytes = read.map_err(|source| EnvironmentError::Read {
        path: path.to_owned(),
        source,
    })?;
    environment_from_bytes(&bytes, path)
}

/// Reads an environment from a file's bytes (a file picked in a browser, a shipped one);
/// `path` names it in messages.
pub fn environment_from_bytes(
    bytes: &[u8],
    path: &Path,
) -> Result<LoadedEnvironment, EnvironmentError> {
    if bytes.len() as u64 > MAX_ENVIRONMENT_FILE_BYTES {
        return Err(EnvironmentError::invalid(
            path,
            format!(
                "is {} MiB, over the limit of {} MiB for an environment file",
                bytes.len() >> 20,
                MAX_ENVIRONMENT_FILE_BYTES >> 20
            ),
        ));
    }
    let decoded = if bytes.starts_with(&exr_file::MAGIC) {
        exr_file::decode(bytes)
    } else if hdr_file::MAGICS.iter().any(|m| bytes.starts_with(m)) {
        hdr_file::decode(bytes)
    } else {
        Err(format!(
            "is neither a Radiance .hdr (which starts with `#?RADIANCE`) nor an OpenEXR .exr \
             file (its first bytes are {:02x?})",
            &bytes[..bytes.len().min(8)]
        ))
    };
    let (width, height, mut texels) = decoded.map_err(|m| EnvironmentError::invalid(path, m))?;
    let mut negatives_clamped = 0;
    for t in &mut texels {
        for c in [&mut t.x, &mut t.y, &mut t.z] {
            // NaN fails this too and is refused by `new` below.
            if *c < 0.0 {
                *c = 0.0;
                negatives_clamped += 1;
            }
        }
    }
    let image = EnvironmentImage::new(width, height, texels)
        .map_err(|m| EnvironmentError::invalid(path, m))?;
    Ok(LoadedEnvironment {
        image,
        negatives_clamped,
    })
}

/// Runs a third-party decoder so that a panic inside it on a damaged file is an error.
fn guarded<T>(what: &str, decode: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(decode)).unwrap_or_else(|_| {
        Err(format!(
            "the {what} decoder failed on it (the file is damaged or of a kind it does not read)"
        ))
    })
}
