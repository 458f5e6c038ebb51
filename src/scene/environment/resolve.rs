//! The image an [`EnvironmentSource`] names: the procedural sky drawn, a shipped HDRI decoded
//! from the binary, a file read. One function for the renderer (which caches the result per
//! source) and the CPU reference, so both light a scene with the same image.

use super::{EnvironmentError, EnvironmentImage, EnvironmentSource, ProceduralSky};

/// The procedural sky's image height (its width is twice that): 512×256, the shipped HDRIs'
/// size.
pub const SKY_HEIGHT: u32 = 256;

/// `source`'s image; `None` for [`EnvironmentSource::None`]. A file that cannot be read is an
/// error naming it.
pub fn resolve_source(
    source: &EnvironmentSource,
) -> Option<Result<EnvironmentImage, EnvironmentError>> {
    Some(match source {
        EnvironmentSource::None => return None,
        EnvironmentSource::Sky => Ok(ProceduralSky::default().image(SKY_HEIGHT)),
        EnvironmentSource::Shipped(shipped) => shipped.load().map(|loaded| loaded.image),
        EnvironmentSource::File(path) => super::load_environment(path).map(|loaded| loaded.image),
    })
}
