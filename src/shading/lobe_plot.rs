//! The specular lobe plot: how bright the highlight is as the eye moves away from the mirror
//! direction. Evaluated with the real lobe functions on a constructed geometry, so the plot
//! shows exactly what the shaders compute.

use glam::{Quat, Vec3};

use super::ShadingContext;
use super::lobes::{LobeInput, LobeSpec};
use crate::scene::{Light, Material};

/// The light's angle of incidence used for the plot, degrees from the normal.
pub const INCIDENCE_DEGREES: f32 = 45.0;

/// `lobe`'s value (for white Ks) when the eye is `angle_degrees` from the mirror direction R,
/// within the plane of incidence; the light is [`INCIDENCE_DEGREES`] off the normal.
/// Phong's and Blinn's peak at 1 at angle 0.
pub fn specular_at(
    lobe: &LobeSpec,
    ctx: &ShadingContext,
    shininess: f32,
    angle_degrees: f32,
) -> f32 {
    let n = Vec3::Y;
    let l = Quat::from_rotation_z(INCIDENCE_DEGREES.to_radians()) * n;
    let mirror = Vec3::new(-l.x, l.y, 0.0);
    // Turn the eye away from R about the plane of incidence's normal (Z).
    let v = Quat::from_rotation_z(angle_degrees.to_radians()) * mirror;
    let material = Material {
        name: String::new(),
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ONE,
        shininess,
        emission: glam::Vec3::ZERO,
    };
    let lights: [Light; 0] = [];
    let ctx = ShadingContext {
        lights: &lights,
        ..*ctx
    };
    // The loop only asks a lobe where N·L > 0 (always here); an eye below the surface sees none.
    if n.dot(v) <= 0.0 {
        return 0.0;
    }
    (lobe.eval)(&LobeInput {
        n,
        l,
        v,
        material: &material,
        ctx: &ctx,
    })
    .x
}

/// The lobe sampled from −`range` to +`range` degrees, as (angle, value) pairs.
pub fn curve(
    lobe: &LobeSpec,
    ctx: &ShadingContext,
    shininess: f32,
    range: f32,
    samples: usize,
) -> Vec<[f64; 2]> {
    (0..samples)
        .map(|i| {
            let angle = -range + 2.0 * range * i as f32 / (samples.max(2) - 1) as f32;
            [
                f64::from(angle),
                f64::from(specular_at(lobe, ctx, shininess, angle)),
            ]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::lobes::{BLINN, PHONG};

    fn ctx(blinn_factor: f32) -> ShadingContext<'static> {
        ShadingContext {
            blinn_factor,
            ..ShadingContext::default()
        }
    }

    #[test]
    fn lobes_peak_at_the_mirror_direction_with_value_one() {
        for lobe in [&PHONG, &BLINN] {
            let points = curve(lobe, &ctx(4.0), 32.0, 40.0, 81);
            let (peak_angle, peak) = points.iter().fold((0.0, f64::MIN), |best, p| {
                if p[1] > best.1 { (p[0], p[1]) } else { best }
            });
            assert_eq!(peak_angle, 0.0, "{}", lobe.name);
            assert!((peak - 1.0).abs() < 1e-5, "{}: {peak}", lobe.name);
        }
    }

    #[test]
    fn phong_lobe_by_hand() {
        // 10° from R with n = 2: cos²(10°) = 0.96985.
        assert!((specular_at(&PHONG, &ctx(4.0), 2.0, 10.0) - 0.969_846).abs() < 1e-4);
        // Blinn-Phong: H is 5° from N, so (cos 5°)^(2·4) = 0.96985 too — why k = 4 matches.
        assert!((specular_at(&BLINN, &ctx(4.0), 2.0, 10.0) - 0.969_846).abs() < 1e-3);
    }

    #[test]
    fn a_larger_exponent_narrows_the_lobe() {
        let wide = specular_at(&PHONG, &ctx(4.0), 8.0, 15.0);
        let narrow = specular_at(&PHONG, &ctx(4.0), 128.0, 15.0);
        assert!(narrow < wide);
    }
}
