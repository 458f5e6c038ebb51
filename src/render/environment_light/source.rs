//! The image an [`EnvironmentSource`] names, resolved once per source ([`resolve_source`]:
//! the procedural sky drawn, a shipped HDRI decoded, a file read). A source that failed is
//! kept with its error, so a missing file is not read again every frame.

use std::sync::Arc;

pub use crate::scene::environment::SKY_HEIGHT;
use crate::scene::environment::resolve_source;
use crate::scene::{EnvironmentImage, EnvironmentSource};

/// The last source resolved and what it gave.
#[derive(Default)]
pub(super) struct SourceCache {
    last: Option<(EnvironmentSource, Result<Arc<EnvironmentImage>, String>)>,
}

impl SourceCache {
    /// `source`'s image (None for [`EnvironmentSource::None`]), read only when it differs
    /// from the last one asked for.
    pub fn resolve(
        &mut self,
        source: &EnvironmentSource,
    ) -> Option<Result<Arc<EnvironmentImage>, String>> {
        if let Some((last, result)) = &self.last
            && last == source
        {
            return Some(result.clone());
        }
        // None is never kept: nothing to read.
        let read = resolve_source(source)?;
        let result = read.map(Arc::new).map_err(|e| e.to_string());
        self.last = Some((source.clone(), result.clone()));
        Some(result)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_file_is_an_error_naming_it_and_is_read_once() {
        let mut cache = SourceCache::default();
        let source = EnvironmentSource::File("/nonexistent/hall.exr".into());
        let first = cache.resolve(&source).expect("a source");
        let message = first.expect_err("no such file");
        assert!(message.contains("/nonexistent/hall.exr"), "{message}");
        // Kept: the same error again without reading (the path still does not exist).
        assert_eq!(cache.resolve(&source).expect("a source"), Err(message));
        assert!(cache.resolve(&EnvironmentSource::None).is_none());
    }

    #[test]
    fn the_sky_is_made_at_the_shipped_size() {
        let mut cache = SourceCache::default();
        let image = cache
            .resolve(&EnvironmentSource::Sky)
            .expect("a source")
            .expect("the sky needs no file");
        assert_eq!((image.width, image.height), (2 * SKY_HEIGHT, SKY_HEIGHT));
    }
}
