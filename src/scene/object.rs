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

    /// Whether the transform mirrors (its determinant is negative: an odd number of negative
    /// scale axes). A mirror turns counter-clockwise triangles clockwise, so whatever culls
    /// or faces by winding must reverse the mesh's triangles for it. The normal matrix needs
    /// nothing: the inverse transpose keeps outward normals outward under a mirror.
    pub fn mirrors(&self) -> bool {
        // The rotation's determinant is 1: the sign is the scale's. Counted axis by axis, as a
        // product of the scales could underflow to zero or overflow.
        let s = self.scale;
        (s.x < 0.0) ^ (s.y < 0.0) ^ (s.z < 0.0)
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

#[cfg(test)]
mod tests {
    use super::*;

    fn scaled(x: f32, y: f32, z: f32) -> Transform {
        Transform {
            scale: Vec3::new(x, y, z),
            rotation: Vec3::new(30.0, -50.0, 70.0),
            ..Transform::default()
        }
    }

    #[test]
    fn an_odd_number_of_negative_axes_mirrors() {
        for (x, y, z, mirrors) in [
            (1.0, 1.0, 1.0, false),
            (-1.0, 1.0, 1.0, true),
            (1.0, 1.0, -2.0, true),
            (-1.0, -1.0, 1.0, false),
            (-1.0, -1.0, -1.0, true),
            (-1e-30, 1e-30, 1e-30, true),
        ] {
            let t = scaled(x, y, z);
            assert_eq!(t.mirrors(), mirrors, "scale ({x}, {y}, {z})");
            if x.abs() >= 1.0 {
                // The same as the sign of the matrix's determinant.
                let det = Mat3::from_mat4(t.matrix()).determinant();
                assert_eq!(det < 0.0, mirrors, "det {det} of scale ({x}, {y}, {z})");
            }
        }
    }

    #[test]
    fn the_normal_matrix_keeps_outward_normals_outward_under_a_mirror() {
        // A point on a unit sphere has its outward normal equal to its position; after any
        // transform, the normal must point away from the centre: positive dot with a step
        // along the transformed normal from the transformed point.
        for t in [
            scaled(-1.0, 1.0, 1.0),
            scaled(-1.0, -1.0, -1.0),
            scaled(2.0, -0.5, 1.0),
        ] {
            let (m, n) = (t.matrix(), t.normal_matrix());
            for p in [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(0.6, -0.48, 0.64)] {
                let world = m.transform_point3(p);
                let normal = (n * p).normalize();
                let centre = m.transform_point3(Vec3::ZERO);
                assert!((world - centre).dot(normal) > 0.0, "{t:?} at {p}: {normal}");
                // Perpendicular to the surface: to a tangent of the sphere at p.
                let tangent = p.any_orthonormal_vector();
                let world_tangent = m.transform_vector3(tangent);
                assert!(world_tangent.dot(normal).abs() < 1e-5, "{t:?} at {p}");
            }
        }
    }
}
