//! The scene's environment as the CPU reference lights with it: the image its source names
//! (`scene::environment::resolve_source`, the renderer's own resolver), turned and scaled by
//! the settings, with the distribution the Monte Carlo estimator samples it by
//! ([`super::ibl::monte_carlo`]); and the background a ray that misses shows.

use std::sync::Arc;

use glam::Vec3;

use super::ibl::{
    AlwaysVisible, EnvironmentDistribution, EnvironmentReference, MonteCarloOptions, Visibility,
};
use super::{Occlusion, TracedVisibility};
use crate::scene::EnvironmentSettings;
use crate::scene::environment::resolve_source;

/// Why the reference cannot light a scene as its settings say.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ReferenceError {
    #[error(
        "the CPU reference cannot light the scene by its environment: {0} (choose another \
         environment source, or none)"
    )]
    Environment(String),
}

/// The environment once resolved, kept with the prepared scene.
pub struct SceneEnvironment {
    distribution: EnvironmentDistribution<'static>,
    /// Whether a ray that misses every object shows the environment.
    background: bool,
}

impl SceneEnvironment {
    /// `settings`' environment: `Ok(None)` when none is chosen; the error (naming the file)
    /// when its image cannot be read.
    pub fn resolve(settings: &EnvironmentSettings) -> Result<Option<Self>, ReferenceError> {
        let Some(image) = resolve_source(&settings.source) else {
            return Ok(None);
        };
        let image = image.map_err(|e| ReferenceError::Environment(e.to_string()))?;
        let distribution = EnvironmentDistribution::shared(
            Arc::new(image),
            settings.rotation_deg,
            settings.intensity,
        )
        .map_err(|e| ReferenceError::Environment(e.to_string()))?;
        Ok(Some(Self {
            distribution,
            background: settings.shows_background(),
        }))
    }

    /// The estimator for a pixel: visibility traced by `occlusion` where it traces the
    /// environment (a [`super::trace::Tracer`]), else seen from everywhere with
    /// `untraced_samples` per site.
    pub fn estimator<'a>(
        &'a self,
        occlusion: Option<&'a dyn Occlusion>,
        untraced_samples: u32,
    ) -> EnvironmentReference<'a> {
        let traced = occlusion.and_then(|o| o.environment_visibility());
        let TracedVisibility {
            visibility,
            ray_offset,
            samples,
        } = traced.unwrap_or(TracedVisibility {
            visibility: &AlwaysVisible as &dyn Visibility,
            ray_offset: 0.0,
            samples: untraced_samples,
        });
        EnvironmentReference {
            environment: &self.distribution,
            visibility,
            options: MonteCarloOptions {
                samples,
                ray_offset,
                ..MonteCarloOptions::default()
            },
        }
    }

    /// The radiance a ray along `direction` (unit) that misses every object shows, when the
    /// environment is the background: the image bilinearly sampled, turned and scaled as it
    /// lights. A blurred background is shown sharp (the reference does not prefilter).
    pub fn background(&self, direction: Vec3) -> Option<Vec3> {
        if !self.background {
            return None;
        }
        let (image, rotation_deg, intensity) = self.distribution.image();
        Some(super::ibl::sample(image, direction, rotation_deg) * intensity)
    }
}

/// The environment's noise over a traced image: each covered pixel's σ (its largest
/// channel's) at the exposure, in units of white (1: the whole 0..255 range), before the tone
/// curve; summed up by the median, since a few pixels that see the sun have a σ far above
/// the rest (and show white whatever it is).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NoiseSum {
    sigmas: Vec<f32>,
}

impl NoiseSum {
    /// Adds a covered pixel's σ, times the exposure's `scale`.
    pub fn add(&mut self, sigma: Vec3, scale: f32) {
        self.sigmas.push(sigma.max_element() * scale);
    }

    pub fn merge(&mut self, other: NoiseSum) {
        self.sigmas.extend(other.sigmas);
    }

    /// The median σ; `None` where no pixel was covered.
    pub fn median(&self) -> Option<f32> {
        let mut sorted = self.sigmas.clone();
        sorted.sort_by(f32::total_cmp);
        sorted.get(sorted.len() / 2).copied()
    }
}
