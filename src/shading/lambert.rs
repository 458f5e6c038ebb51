use glam::Vec3;

use super::lighting::{LightLoop, light_terms};
use super::{LightingTerms, ShadingContext};
use crate::scene::Material;

/// Lambert: lit per fragment; ambient and diffuse `max(N·L, 0)·Kd·Ld` only, no highlight.
pub fn lambert(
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
        |_, _, _| 0.0,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Light;

    #[test]
    fn no_specular_even_in_the_mirror_direction() {
        let lights = [Light::default()];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: lights[0].position,
            ..ShadingContext::default()
        };
        let n = lights[0].position.normalize();
        let t = lambert(Vec3::ZERO, n, &Material::default(), &ctx);
        assert_eq!(t.specular, Vec3::ZERO);
        assert!(
            (t.diffuse - Material::default().diffuse).length() < 1e-5,
            "{t:?}"
        );
    }
}
