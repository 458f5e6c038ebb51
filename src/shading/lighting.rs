use glam::Vec3;

use crate::scene::{Light, Material};

/// What every model needs besides the surface: the lights, the eye, and the Blinn factor.
#[derive(Clone, Copy, Debug)]
pub struct ShadingContext<'a> {
    pub lights: &'a [Light],
    pub camera_position: Vec3,
    /// Blinn-Phong's exponent multiplier k (exponent = shininess × k).
    pub blinn_factor: f32,
}

/// A point on a surface in world space, with its unit normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceVertex {
    pub position: Vec3,
    pub normal: Vec3,
}

/// A world-space triangle, as the rasteriser sees it.
pub type Triangle = [SurfaceVertex; 3];

/// The three terms of a Phong-style model, summed over all lights.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightingTerms {
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl LightingTerms {
    pub fn total(&self) -> Vec3 {
        self.ambient + self.diffuse + self.specular
    }
}

/// `max(cos, 0)^exponent`, with a zero lobe for a surface facing away; `pow(0, 0)` stays 0 so
/// an exponent of 0 does not light the back of the lobe.
pub(crate) fn specular_power(cos: f32, exponent: f32) -> f32 {
    if cos <= 0.0 { 0.0 } else { cos.powf(exponent) }
}

/// Sums ambient, diffuse and specular over the lights at `point` with unit normal `n`.
/// `lobe(n, l, v)` is the model's specular factor; it only counts where N·L > 0.
pub(crate) fn light_terms(
    point: Vec3,
    n: Vec3,
    material: &Material,
    ctx: &ShadingContext,
    lobe: impl Fn(Vec3, Vec3, Vec3) -> f32,
) -> LightingTerms {
    let v = (ctx.camera_position - point).normalize_or_zero();
    let mut terms = LightingTerms::default();
    for light in ctx.lights {
        let l = (light.position - point).normalize_or_zero();
        let n_dot_l = n.dot(l);
        terms.ambient += material.ambient * light.ambient;
        if n_dot_l > 0.0 {
            terms.diffuse += n_dot_l * material.diffuse * light.diffuse;
            terms.specular += lobe(n, l, v) * material.specular * light.specular;
        }
    }
    terms
}

/// `v − 2(n·v)n`, as GLSL and WGSL define `reflect`.
pub(crate) fn reflect(v: Vec3, n: Vec3) -> Vec3 {
    v - 2.0 * n.dot(v) * n
}
