//! The form-factor sources the window solves with.

use std::sync::Arc;

use super::{FormFactorRequest, Source};
use crate::radiosity::{FormFactors, PatchMesh, RadiosityError};

/// Until the ray caster and the hemicube are merged from their branches, no source: the
/// window says so in the panel.
pub fn form_factors(
    request: &FormFactorRequest,
    _mesh: Arc<PatchMesh>,
) -> Result<Box<dyn FormFactors>, RadiosityError> {
    let method = match request.source {
        Source::Raycast { .. } => "ray caster",
        Source::Hemicube { .. } => "hemicube",
    };
    Err(RadiosityError::FormFactors(format!(
        "the {method} is not in this build yet"
    )))
}
