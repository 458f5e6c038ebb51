//! The specular lobe: how bright the highlight is as the eye moves away from the mirror
//! direction. Evaluated with the real reference functions on a constructed geometry, so the
//! plot shows exactly what the shaders compute.

use glam::{Quat, Vec3};

use super::{ShadingContext, blinn_phong, phong};
use crate::scene::{Light, Material};

/// The light's angle of incidence used for the plot, degrees from the normal.
pub const INCIDENCE_DEGREES: f32 = 45.0;

/// Which specular lobe to evaluate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lobe {
    Phong,
    BlinnPhong,
}

/// The specular term (for white Ks and Ls) when the eye is `angle_degrees` from the mirror
/// direction R, within the plane of incidence; the light is [`INCIDENCE_DEGREES`] off the
/// normal. Peaks at 1 at angle 0.
pub fn specular_at(lobe: Lobe, shininess: f32, blinn_factor: f32, angle_degrees: f32) -> f32 {
    let n = Vec3::Y;
    let towards_light = Quat::from_rotation_z(INCIDENCE_DEGREES.to_radians()) * n;
    let mirror = Vec3::new(-towards_light.x, towards_light.y, 0.0);
    // Turn the eye away from R about the plane of incidence's normal (Z).
    let eye = Quat::from_rotation_z(angle_degrees.to_radians()) * mirror;
    let lights = [Light {
        position: towards_light * 1000.0,
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ONE,
        ..Light::default()
    }];
    let ctx = ShadingContext {
        lights: &lights,
        camera_position: eye * 1000.0,
        blinn_factor,
        ..ShadingContext::default()
    };
    let material = Material {
        name: String::new(),
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ONE,
        shininess,
    };
    let terms = match lobe {
        Lobe::Phong => phong(Vec3::ZERO, n, &material, &ctx),
        Lobe::BlinnPhong => blinn_phong(Vec3::ZERO, n, &material, &ctx),
    };
    terms.specular.x
}

/// The lobe sampled from −`range` to +`range` degrees, as (angle, value) pairs.
pub fn curve(
    lobe: Lobe,
    shininess: f32,
    blinn_factor: f32,
    range: f32,
    samples: usize,
) -> Vec<[f64; 2]> {
    (0..samples)
        .map(|i| {
            let angle = -range + 2.0 * range * i as f32 / (samples.max(2) - 1) as f32;
            [
                f64::from(angle),
                f64::from(specular_at(lobe, shininess, blinn_factor, angle)),
            ]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lobes_peak_at_the_mirror_direction_with_value_one() {
        for lobe in [Lobe::Phong, Lobe::BlinnPhong] {
            let points = curve(lobe, 32.0, 4.0, 40.0, 81);
            let (peak_angle, peak) = points.iter().fold((0.0, f64::MIN), |best, p| {
                if p[1] > best.1 { (p[0], p[1]) } else { best }
            });
            assert_eq!(peak_angle, 0.0, "{lobe:?}");
            assert!((peak - 1.0).abs() < 1e-5, "{lobe:?}: {peak}");
        }
    }

    #[test]
    fn phong_lobe_by_hand() {
        // 10° from R with n = 2: cos²(10°) = 0.96985.
        assert!((specular_at(Lobe::Phong, 2.0, 4.0, 10.0) - 0.969_846).abs() < 1e-4);
        // Blinn-Phong: H is 5° from N, so (cos 5°)^(2·4) = 0.96985 too — why k = 4 matches.
        assert!((specular_at(Lobe::BlinnPhong, 2.0, 4.0, 10.0) - 0.969_846).abs() < 1e-3);
    }

    #[test]
    fn a_larger_exponent_narrows_the_lobe() {
        let wide = specular_at(Lobe::Phong, 8.0, 4.0, 15.0);
        let narrow = specular_at(Lobe::Phong, 128.0, 4.0, 15.0);
        assert!(narrow < wide);
    }
}
