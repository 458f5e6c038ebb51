use glam::Vec3;

use super::{ShadingContext, SurfaceVertex, Triangle, phong};
use crate::scene::Material;

/// Gouraud: the Phong equation at each vertex, clamped to 0..1 as fixed-function OpenGL did,
/// then interpolated across the triangle with barycentric weights `bary` (perspective-correct
/// weights, i.e. the world-space barycentrics of the point). The term view picks its term at
/// the vertices, before clamping.
pub fn gouraud(triangle: &Triangle, bary: Vec3, material: &Material, ctx: &ShadingContext) -> Vec3 {
    per_vertex(triangle, bary, |v| {
        ctx.term
            .pick(&phong(v.position, v.normal, material, ctx), v.normal)
    })
}

/// `colour` at each vertex, clamped to 0..1, blended with the weights `bary`.
pub(crate) fn per_vertex(
    triangle: &Triangle,
    bary: Vec3,
    colour: impl Fn(&SurfaceVertex) -> Vec3,
) -> Vec3 {
    let at = |i: usize| colour(&triangle[i]).clamp(Vec3::ZERO, Vec3::ONE);
    at(0) * bary.x + at(1) * bary.y + at(2) * bary.z
}
