use glam::{EulerRot, Mat3, Mat4, Quat, Vec3};
use serde::{Deserialize, Serialize};

use super::limits::{MAX_COORDINATE, SCALE_RANGE};
use super::numbers::vector;
use super::{Material, MaterialLibrary, MeshKind};

/// Where an object is: translation, rotation (Euler XYZ, degrees) and scale.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Transform {
    pub translation: Vec3,
    /// Degrees about X, then Y, then Z.
    pub rotation: Vec3,
    pub scale: Vec3,
}

impl Default for Transform {
    fn default() -> Self {
        Self {
            translation: Vec3::ZERO,
            rotation: Vec3::ZERO,
            scale: Vec3::ONE,
        }
    }
}

impl Transform {
    pub fn matrix(&self) -> Mat4 {
        let r = self.rotation * (std::f32::consts::PI / 180.0);
        let rotation = Quat::from_euler(EulerRot::XYZ, r.x, r.y, r.z);
        Mat4::from_scale_rotation_translation(self.scale, rotation, self.translation)
    }

    /// Why the transform cannot be drawn, as (field under `transform`, why): finite values, the
    /// translation within [`MAX_COORDINATE`] and each scale's magnitude in [`SCALE_RANGE`].
    pub fn check(&self) -> Result<(), (String, String)> {
        for (field, v) in [
            ("translation", self.translation),
            ("rotation", self.rotation),
            ("scale", self.scale),
        ] {
            if !v.is_finite() {
                return Err((
                    field.into(),
                    format!("is {}, expected finite numbers", vector(v)),
                ));
            }
        }
        let t = self.translation;
        if t.abs().max_element() > MAX_COORDINATE {
            return Err((
                "translation".into(),
                format!(
                    "is {}, expected coordinates within ±{MAX_COORDINATE:e}",
                    vector(t)
                ),
            ));
        }
        let s = self.scale;
        if !s.to_array().iter().all(|k| SCALE_RANGE.contains(&k.abs())) {
            return Err((
                "scale".into(),
                format!(
                    "is {}, expected sizes from {:e} to {:e} on each axis (negative mirrors)",
                    vector(s),
                    SCALE_RANGE.start(),
                    SCALE_RANGE.end()
                ),
            ));
        }
        Ok(())
    }

    /// The inverse transpose of the model matrix's 3×3 part: it keeps normals perpendicular to
    /// surfaces under non-uniform scale.
    pub fn normal_matrix(&self) -> Mat3 {
        Mat3::from_mat4(self.matrix()).inverse().transpose()
    }
}

/// A lit object: a mesh, where it is, and what it is made of.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Object {
    pub name: String,
    pub mesh: MeshKind,
    pub transform: Transform,
    pub material: Material,
    /// Whether the object blocks light when shadows are on (it is drawn into shadow maps, and
    /// traced shadow rays stop at it).
    pub casts_shadows: bool,
    /// Whether shadows fall on the object; `false` lights it as if nothing were in the way.
    pub receives_shadows: bool,
    /// How finely radiosity divides the object: each triangle or quad of its mesh becomes N×N
    /// patches (1..=64). More patches show finer shadows and bleeding, and cost O(n) per shot.
    pub patch_subdivision: u32,
}

impl Default for Object {
    fn default() -> Self {
        Self {
            name: "cube".into(),
            mesh: MeshKind::Cube { subdivisions: 1 },
            transform: Transform::default(),
            material: MaterialLibrary::builtin()
                .get("pearl")
                .cloned()
                .unwrap_or_default(),
            casts_shadows: true,
            receives_shadows: true,
            patch_subdivision: 1,
        }
    }
}
