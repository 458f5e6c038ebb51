//! Rays through pixels and their hits on triangles: for picking objects and for the CPU
//! reference.

use glam::{Mat4, Vec2, Vec3};

/// How far outside a triangle, in barycentric weight, a hit still counts: a ray through the
/// edge two triangles share computes the weights of both with rounding, and without slack it
/// can miss both (a ray level with a sphere's equator fell through it).
pub const EDGE_SLACK: f32 = 1e-6;

/// A ray from `origin` along the unit vector `direction`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: Vec3,
    pub direction: Vec3,
}

impl Ray {
    /// The ray through normalised device coordinates `ndc` (x right, y up, −1..1), starting on
    /// the near plane, for a camera with this view-projection matrix.
    pub fn through_ndc(inverse_view_projection: Mat4, ndc: Vec2) -> Self {
        let near = inverse_view_projection.project_point3(ndc.extend(0.0));
        let far = inverse_view_projection.project_point3(ndc.extend(1.0));
        Self {
            origin: near,
            direction: (far - near).normalize_or(Vec3::NEG_Z),
        }
    }

    /// The ray through the centre of pixel (x, y) of a `width`×`height` image, y down.
    pub fn through_pixel(
        inverse_view_projection: Mat4,
        x: f32,
        y: f32,
        width: u32,
        height: u32,
    ) -> Self {
        let ndc = Vec2::new(x / width as f32 * 2.0 - 1.0, 1.0 - y / height as f32 * 2.0);
        Self::through_ndc(inverse_view_projection, ndc)
    }

    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + self.direction * t
    }

    /// Möller–Trumbore: the distance along the ray and the barycentric weights of the hit on the
    /// front face of triangle (a, b, c) wound counter-clockwise. Back faces are skipped, as the
    /// renderer culls them (callers pass a mirrored object's triangles reversed, as it draws them).
    pub fn hit_triangle(&self, a: Vec3, b: Vec3, c: Vec3) -> Option<(f32, Vec3)> {
        let (e1, e2) = (b - a, c - a);
        let p = self.direction.cross(e2);
        let det = e1.dot(p);
        if det <= 1e-12 {
            return None;
        }
        let s = self.origin - a;
        let u = s.dot(p) / det;
        let q = s.cross(e1);
        let v = self.direction.dot(q) / det;
        if u < -EDGE_SLACK || v < -EDGE_SLACK || u + v > 1.0 + EDGE_SLACK {
            return None;
        }
        let t = e2.dot(q) / det;
        let (u, v) = (u.max(0.0), v.max(0.0));
        (t > 0.0).then_some((t, Vec3::new((1.0 - u - v).max(0.0), u, v)))
    }

    /// Distance to the sphere (centre, radius), if the ray meets it in front of its origin.
    pub fn hit_sphere(&self, centre: Vec3, radius: f32) -> Option<f32> {
        let oc = self.origin - centre;
        let b = oc.dot(self.direction);
        let c = oc.length_squared() - radius * radius;
        let disc = b * b - c;
        if disc < 0.0 {
            return None;
        }
        let t = -b - disc.sqrt();
        let t = if t > 0.0 { t } else { -b + disc.sqrt() };
        (t > 0.0).then_some(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hits_a_triangle_in_front() {
        let ray = Ray {
            origin: Vec3::new(0.25, 0.25, 1.0),
            direction: Vec3::NEG_Z,
        };
        let (t, bary) = ray.hit_triangle(Vec3::ZERO, Vec3::X, Vec3::Y).expect("hit");
        assert!((t - 1.0).abs() < 1e-6);
        assert!((bary - Vec3::new(0.5, 0.25, 0.25)).length() < 1e-6);
        // Seen from behind, the same triangle is culled.
        assert!(ray.hit_triangle(Vec3::ZERO, Vec3::Y, Vec3::X).is_none());
    }

    #[test]
    fn hits_a_sphere() {
        let ray = Ray {
            origin: Vec3::new(0.0, 0.0, 5.0),
            direction: Vec3::NEG_Z,
        };
        assert!((ray.hit_sphere(Vec3::ZERO, 1.0).expect("hit") - 4.0).abs() < 1e-5);
        assert!(ray.hit_sphere(Vec3::new(3.0, 0.0, 0.0), 1.0).is_none());
    }
}
