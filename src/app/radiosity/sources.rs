//! The form-factor sources the window solves with.

use std::sync::Arc;

use super::{FormFactorRequest, Source};
use crate::radiosity::{FormFactors, PatchMesh, RadiosityError};

/// The form factors the window uses: the hemicube on its device, or the ray caster.
pub fn form_factors(
    request: &FormFactorRequest,
    mesh: Arc<PatchMesh>,
) -> Result<Box<dyn FormFactors + Send>, RadiosityError> {
    match request.source {
        // Its BVH built by the first row: in parts where the solution runs in slices.
        Source::Raycast { samples } => Ok(Box::new(
            crate::radiosity::RaycastFormFactors::deferred(mesh, samples),
        )),
        Source::Hemicube { resolution } => {
            let Some(gpu) = &request.gpu else {
                return Err(RadiosityError::FormFactors(
                    "the hemicube draws on the window's GPU, which this window does not have: \
                     choose Ray cast (CPU)"
                        .into(),
                ));
            };
            crate::render::HemicubeFormFactors::with_source(
                &gpu.device,
                &gpu.queue,
                mesh,
                resolution,
                &gpu.hemicube,
            )
            .map(|h| Box::new(h) as Box<dyn FormFactors + Send>)
            .map_err(|e| RadiosityError::FormFactors(e.to_string()))
        }
    }
}
