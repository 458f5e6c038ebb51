use glam::Vec3;

use super::lighting::{LightLoop, light_terms, specular_power};
use super::{LightingTerms, ShadingContext};
use crate::scene::Material;

/// Blinn-Phong: lit per fragment; specular `max(N·H, 0)^e`, e = shininess × k, with the half
/// vector `H = normalize(L + V)`, times (e+8)/(8π) when energy-normalised. See
/// [`crate::scene::BlinnFactor`] for the choice of k.
pub fn blinn_phong(
    point: Vec3,
    normal: Vec3,
    material: &Material,
    ctx: &ShadingContext,
) -> LightingTerms {
    light_terms(
        point,
        normal,
        material,
        ctx,
        LightLoop::default(),
        |n, l, v| blinn_lobe(n, l, v, material.shininess, ctx),
    )
}

/// `max(N·H, 0)^e · (energy-normalised ? (e+8)/(8π) : 1)` with e = n·k; `blinn_lobe` in
/// common.wgsl.
pub(crate) fn blinn_lobe(n: Vec3, l: Vec3, v: Vec3, shininess: f32, ctx: &ShadingContext) -> f32 {
    let h = (l + v).normalize_or_zero();
    let exponent = shininess * ctx.blinn_factor;
    specular_power(n.dot(h), exponent) * ctx.blinn_normalisation(exponent)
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
            ..ShadingContext::default()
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

    #[test]
    fn energy_normalisation_uses_the_blinn_exponent() {
        // N·H = 1 (light and eye straight above): the lobe is (e+8)/(8π) with e = n·k = 8·2.
        let lights = [Light {
            position: Vec3::new(0.0, 2.0, 0.0),
            specular: Vec3::ONE,
            ..Light::default()
        }];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 1.0, 0.0),
            blinn_factor: 2.0,
            energy_normalised: true,
            ..ShadingContext::default()
        };
        let material = Material {
            name: "t".into(),
            ambient: Vec3::ZERO,
            diffuse: Vec3::ZERO,
            specular: Vec3::ONE,
            shininess: 8.0,
        };
        let t = blinn_phong(Vec3::ZERO, Vec3::Y, &material, &ctx);
        let want = (16.0 + 8.0) / (8.0 * std::f32::consts::PI);
        assert!((t.specular.x - want).abs() < 1e-5, "{t:?}");
    }
}
