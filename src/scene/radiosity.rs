//! How the radiosity solution is computed and shown: `settings.radiosity` in scene files.
//! The solver itself is the top-level `radiosity` module; this is only the user's choice of settings.

use std::ops::RangeInclusive;

use serde::{Deserialize, Serialize};

/// Hemicube resolutions (the full face's side in pixels) the GPU form factors accept: powers of
/// two in this range.
pub const HEMICUBE_RESOLUTIONS: RangeInclusive<u32> = 16..=1024;

/// Rays per receiving patch that the ray-cast form factors accept.
pub const RAYCAST_SAMPLES: RangeInclusive<u32> = 1..=256;

/// How fine an object's patches are: each triangle or quad of its mesh is split into N×N.
pub const PATCH_SUBDIVISION: RangeInclusive<u32> = 1..=64;

/// What the viewport shows. In files: `view: radiosity` or `view: direct_plus_indirect` (RON
/// names cannot have hyphens); on the command line the kebab-case [`RadiosityView::name`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RadiosityView {
    /// The scene's shading model with the scene's lights: local lighting only.
    #[default]
    Direct,
    /// The solution's radiosity B per vertex (the area-weighted mean of the patches around the
    /// vertex), Gouraud-interpolated, as in the classic papers.
    Radiosity,
    /// The shading model's direct lighting plus the solution's indirect part (and emission).
    DirectPlusIndirect,
    /// Every patch flat in its own radiosity: the mesh the solver works on.
    Patches,
}

impl RadiosityView {
    pub const ALL: [RadiosityView; 4] = [
        RadiosityView::Direct,
        RadiosityView::Radiosity,
        RadiosityView::DirectPlusIndirect,
        RadiosityView::Patches,
    ];

    /// As written on the command line.
    pub fn name(self) -> &'static str {
        match self {
            RadiosityView::Direct => "direct",
            RadiosityView::Radiosity => "radiosity",
            RadiosityView::DirectPlusIndirect => "direct-plus-indirect",
            RadiosityView::Patches => "patches",
        }
    }

    /// For people.
    pub fn label(self) -> &'static str {
        match self {
            RadiosityView::Direct => "Direct lighting only",
            RadiosityView::Radiosity => "Radiosity only",
            RadiosityView::DirectPlusIndirect => "Direct + indirect",
            RadiosityView::Patches => "Patches (flat)",
        }
    }
}

/// How the form factors of a shot are computed. In files: `method: hemicube`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FormFactorMethod {
    /// The scene drawn on the GPU from the shooting patch's centre into the five faces of a
    /// hemicube, one id per patch; each pixel adds its delta form factor (Cohen & Greenberg 1985).
    #[default]
    Hemicube,
    /// From each receiving patch, rays to points on the shooting patch, weighted by their
    /// point-to-disc form factors (Wallace et al. 1989), say how much of it is in view; that
    /// share of the exact unoccluded factor is the form factor. The CPU reference.
    Raycast,
}

impl FormFactorMethod {
    pub const ALL: [FormFactorMethod; 2] = [FormFactorMethod::Hemicube, FormFactorMethod::Raycast];

    pub fn name(self) -> &'static str {
        match self {
            FormFactorMethod::Hemicube => "hemicube",
            FormFactorMethod::Raycast => "raycast",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            FormFactorMethod::Hemicube => "Hemicube (GPU)",
            FormFactorMethod::Raycast => "Ray cast (CPU)",
        }
    }
}

/// When a solution stops. In files: `stop: steps(500)` or `stop: unshot(0.01)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StopCriterion {
    /// After this many shots.
    Steps(u32),
    /// Once the unshot power is below this fraction (0..1) of the power emitted.
    Unshot(f32),
}

impl Default for StopCriterion {
    fn default() -> Self {
        StopCriterion::Unshot(0.01)
    }
}

impl StopCriterion {
    /// Whether a solution with `steps` shots and `unshot` (a fraction of the emitted power) left
    /// is done.
    pub fn is_met(self, steps: u32, unshot: f32) -> bool {
        match self {
            StopCriterion::Steps(n) => steps >= n,
            StopCriterion::Unshot(fraction) => unshot <= fraction,
        }
    }
}

/// `settings.radiosity` in a scene file:
///
/// ```text
/// radiosity: (view: direct_plus_indirect, method: hemicube, hemicube_resolution: 256,
///             raycast_samples: 16, stop: unshot(0.01), exposure: 1.0),
/// ```
///
/// Patches come from the objects' meshes (see `Object::patch_subdivision`); a material's
/// `diffuse` colour is its reflectance and its `emission` what it emits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RadiositySettings {
    pub view: RadiosityView,
    pub method: FormFactorMethod,
    /// The hemicube's full face, in pixels per side: a power of two in 16..=1024.
    pub hemicube_resolution: u32,
    /// Rays from each receiving patch to the shooter, 1..=256 (ray-cast method).
    pub raycast_samples: u32,
    pub stop: StopCriterion,
    /// What radiosity is multiplied by to be shown (> 0): radiosity is not bounded by 1.
    pub exposure: f32,
}

impl Default for RadiositySettings {
    fn default() -> Self {
        Self {
            view: RadiosityView::Direct,
            method: FormFactorMethod::Hemicube,
            hemicube_resolution: 256,
            raycast_samples: 16,
            stop: StopCriterion::default(),
            exposure: 1.0,
        }
    }
}

impl RadiositySettings {
    /// Why a value cannot be used, as (field, why).
    pub fn check(&self) -> Result<(), (String, String)> {
        let r = self.hemicube_resolution;
        if !(HEMICUBE_RESOLUTIONS.contains(&r) && r.is_power_of_two()) {
            return Err((
                "hemicube_resolution".into(),
                format!(
                    "is {r}, expected a power of two in {}..={}",
                    HEMICUBE_RESOLUTIONS.start(),
                    HEMICUBE_RESOLUTIONS.end()
                ),
            ));
        }
        if !RAYCAST_SAMPLES.contains(&self.raycast_samples) {
            return Err((
                "raycast_samples".into(),
                format!(
                    "is {}, expected {}..={}",
                    self.raycast_samples,
                    RAYCAST_SAMPLES.start(),
                    RAYCAST_SAMPLES.end()
                ),
            ));
        }
        if let StopCriterion::Unshot(f) = self.stop
            && !(f.is_finite() && f > 0.0 && f < 1.0)
        {
            return Err((
                "stop".into(),
                format!("is unshot({f}), expected a fraction between 0 and 1"),
            ));
        }
        if !(self.exposure.is_finite() && self.exposure > 0.0) {
            return Err((
                "exposure".into(),
                format!("is {}, expected a number > 0", self.exposure),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_parse_with_their_file_names() {
        let s: RadiositySettings = ron::from_str(
            "(view: direct_plus_indirect, method: raycast, hemicube_resolution: 128, \
             stop: steps(40), exposure: 2.0)",
        )
        .expect("parses");
        assert_eq!(s.view, RadiosityView::DirectPlusIndirect);
        assert_eq!(s.method, FormFactorMethod::Raycast);
        assert_eq!(s.stop, StopCriterion::Steps(40));
        assert_eq!(s.raycast_samples, 16, "defaulted");
        assert!(s.check().is_ok());
    }

    #[test]
    fn bad_values_name_the_field() {
        let bad = [
            (
                RadiositySettings {
                    hemicube_resolution: 100,
                    ..Default::default()
                },
                "hemicube_resolution",
            ),
            (
                RadiositySettings {
                    stop: StopCriterion::Unshot(1.5),
                    ..Default::default()
                },
                "stop",
            ),
            (
                RadiositySettings {
                    exposure: 0.0,
                    ..Default::default()
                },
                "exposure",
            ),
            (
                RadiositySettings {
                    raycast_samples: 0,
                    ..Default::default()
                },
                "raycast_samples",
            ),
        ];
        for (settings, field) in bad {
            assert_eq!(settings.check().map_err(|(f, _)| f), Err(field.into()));
        }
    }

    #[test]
    fn stop_criteria() {
        assert!(StopCriterion::Steps(3).is_met(3, 0.5));
        assert!(!StopCriterion::Steps(3).is_met(2, 0.0));
        assert!(StopCriterion::Unshot(0.01).is_met(10, 0.009));
        assert!(!StopCriterion::Unshot(0.01).is_met(10, 0.02));
    }
}
