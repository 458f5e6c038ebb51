use glam::Vec3;

use super::lighting::{LightLoop, light_terms, reflect, specular_power};
use super::{LightingTerms, ShadingContext};
use crate::scene::Material;

/// Phong: lit per fragment; specular `max(V·R, 0)^shininess` with `R = reflect(−L, N)`,
/// times (n+2)/(2π) when energy-normalised.
pub fn phong(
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
        |n, l, v| phong_lobe(n, l, v, material.shininess, ctx),
    )
}

/// `max(V·R, 0)^n · (energy-normalised ? (n+2)/(2π) : 1)`; `phong_lobe` in common.wgsl.
pub(crate) fn phong_lobe(n: Vec3, l: Vec3, v: Vec3, shininess: f32, ctx: &ShadingContext) -> f32 {
    specular_power(v.dot(reflect(-l, n)), shininess) * ctx.phong_normalisation(shininess)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Light;

    fn white_light(position: Vec3) -> Light {
        Light {
            position,
            ambient: Vec3::splat(0.5),
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
            ..Light::default()
        }
    }

    fn material() -> Material {
        Material {
            name: "test".into(),
            ambient: Vec3::new(0.1, 0.2, 0.3),
            diffuse: Vec3::new(0.5, 0.5, 0.5),
            specular: Vec3::ONE,
            shininess: 2.0,
        }
    }

    #[test]
    fn head_on_light_gives_full_terms() {
        // Light and eye straight above the surface: N·L = 1 and V·R = 1.
        let lights = [white_light(Vec3::new(0.0, 5.0, 0.0))];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 3.0, 0.0),
            ..ShadingContext::default()
        };
        let t = phong(Vec3::ZERO, Vec3::Y, &material(), &ctx);
        assert!((t.ambient - Vec3::new(0.05, 0.1, 0.15)).length() < 1e-6);
        assert!((t.diffuse - Vec3::splat(0.5)).length() < 1e-6);
        assert!((t.specular - Vec3::ONE).length() < 1e-6);
    }

    #[test]
    fn forty_five_degrees_by_hand() {
        // L at 45° from N, eye straight above: N·L = cos 45°, R is 45° on the other side,
        // so V·R = cos 45° and the specular is cos²(45°) = 0.5 with exponent 2.
        let lights = [white_light(Vec3::new(1.0, 1.0, 0.0))];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 1.0, 0.0),
            ..ShadingContext::default()
        };
        let t = phong(Vec3::ZERO, Vec3::Y, &material(), &ctx);
        let c45 = std::f32::consts::FRAC_1_SQRT_2;
        assert!((t.diffuse.x - 0.5 * c45).abs() < 1e-6);
        assert!((t.specular.x - 0.5).abs() < 1e-6);
    }

    #[test]
    fn light_behind_surface_leaves_only_ambient() {
        let lights = [white_light(Vec3::new(0.0, -5.0, 0.0))];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, -3.0, 0.0),
            ..ShadingContext::default()
        };
        let t = phong(Vec3::ZERO, Vec3::Y, &material(), &ctx);
        assert_eq!(t.diffuse, Vec3::ZERO);
        assert_eq!(t.specular, Vec3::ZERO);
        assert!(t.ambient.x > 0.0);
    }

    #[test]
    fn energy_normalisation_scales_the_lobe_by_n_plus_2_over_2_pi() {
        // Head on, V·R = 1: the lobe is (n+2)/(2π) = 4/(2π) = 2/π for n = 2.
        let lights = [white_light(Vec3::new(0.0, 5.0, 0.0))];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 3.0, 0.0),
            energy_normalised: true,
            ..ShadingContext::default()
        };
        let t = phong(Vec3::ZERO, Vec3::Y, &material(), &ctx);
        assert!(
            (t.specular.x - std::f32::consts::FRAC_2_PI).abs() < 1e-5,
            "{t:?}"
        );
        // Diffuse and ambient are unchanged.
        assert!((t.diffuse - Vec3::splat(0.5)).length() < 1e-6);
    }
}
