use glam::Vec3;

use super::{ShadingContext, Triangle, phong};
use crate::scene::Material;

/// Flat: the Phong equation once per triangle, at its centroid with its geometric normal, so
/// every pixel of a triangle has one colour.
pub fn flat(triangle: &Triangle, material: &Material, ctx: &ShadingContext) -> Vec3 {
    let [a, b, c] = triangle.map(|v| v.position);
    let centroid = (a + b + c) / 3.0;
    let mut normal = (b - a).cross(c - a).normalize_or_zero();
    // The geometric normal follows the winding; keep it on the side the vertex normals face.
    if normal.dot(triangle[0].normal) < 0.0 {
        normal = -normal;
    }
    ctx.term
        .pick(&phong(centroid, normal, material, ctx), normal)
}
