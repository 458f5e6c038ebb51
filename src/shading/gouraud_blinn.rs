use glam::Vec3;

use super::gouraud::per_vertex;
use super::{ShadingContext, Triangle, blinn_phong};
use crate::scene::Material;

/// Gouraud-Blinn: the Blinn-Phong equation (exponent shininess × k, the k setting) at each
/// vertex, clamped to 0..1 and interpolated: what OpenGL's fixed function computed (there with
/// k = 1, `GL_SHININESS` being the N·H exponent itself).
pub fn gouraud_blinn(
    triangle: &Triangle,
    bary: Vec3,
    material: &Material,
    ctx: &ShadingContext,
) -> Vec3 {
    per_vertex(triangle, bary, |v| {
        ctx.term
            .pick(&blinn_phong(v.position, v.normal, material, ctx), v.normal)
    })
}
