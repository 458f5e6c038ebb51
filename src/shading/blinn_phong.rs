use glam::Vec3;

use super::lighting::{light_terms, specular_power};
use super::{LightingTerms, ShadingContext};
use crate::scene::Material;

/// Blinn-Phong: lit per fragment; specular `max(N·H, 0)^(shininess × k)` with the half vector
/// `H = normalize(L + V)`. See [`crate::scene::BlinnFactor`] for the choice of k.
pub fn blinn_phong(
    point: Vec3,
    normal: Vec3,
    material: &Material,
    ctx: &ShadingContext,
) -> LightingTerms {
    light_terms(point, normal, material, ctx, |n, l, v| {
        let h = (l + v).normalize_or_zero();
        specular_power(n.dot(h), material.shininess * ctx.blinn_factor)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Light;

    #[test]
    fn half_vector_by_hand() {
        // L at 90° from V (L along +X, V along +Y from the origin): H is 45° from N = +Y,
        // so N·H = cos 45° and with exponent 1 × k = 2 the specular is 0.5.
        let lights = [Light {
            position: Vec3::new(1.0, 0.0001, 0.0),
            ambient: Vec3::ZERO,
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
            ..Light::default()
        }];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 1.0, 0.0),
            blinn_factor: 2.0,
        };
        let material = Material {
            name: "t".into(),
            ambient: Vec3::ZERO,
            diffuse: Vec3::ZERO,
            specular: Vec3::ONE,
            shininess: 1.0,
        };
        let t = blinn_phong(Vec3::ZERO, Vec3::Y, &material, &ctx);
        assert!((t.specular.x - 0.5).abs() < 1e-3, "{t:?}");
    }
}
