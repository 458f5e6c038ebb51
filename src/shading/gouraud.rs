use glam::Vec3;

use super::{ShadingContext, Triangle, phong};
use crate::scene::Material;

/// Gouraud: the Phong equation at each vertex, clamped to 0..1 as fixed-function OpenGL did,
/// then interpolated across the triangle with barycentric weights `bary` (perspective-correct
/// weights, i.e. the world-space barycentrics of the point).
pub fn gouraud(triangle: &Triangle, bary: Vec3, material: &Material, ctx: &ShadingContext) -> Vec3 {
    let colour = |i: usize| {
        phong(triangle[i].position, triangle[i].normal, material, ctx)
            .total()
            .clamp(Vec3::ZERO, Vec3::ONE)
    };
    colour(0) * bary.x + colour(1) * bary.y + colour(2) * bary.z
}
