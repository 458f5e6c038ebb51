use std::f32::consts::PI;
use std::ops::RangeInclusive;

use glam::Vec3;

use super::lighting::{LightLoop, light_terms};
use super::{LightingTerms, ShadingContext};
use crate::scene::Material;

/// The GGX α the renderer uses: a `roughness` setting is clamped to this range.
pub const ROUGHNESS_RANGE: RangeInclusive<f32> = 0.02..=1.0;

/// Cook–Torrance: lit per fragment; diffuse as Phong's (`N·L·Kd·Ld`, no (1 − F) factor), and a
/// microfacet specular
///
/// `specular = D·F·G / (4·(N·L)·(N·V)) · (N·L) · Ls = D·F·G / (4·N·V) · Ls`
///
/// - D: GGX / Trowbridge-Reitz, `α² / (π·((N·H)²·(α² − 1) + 1)²)`;
/// - G: Smith's, separable, with Schlick's GGX form of each factor:
///   `G1(x) = x / (x·(1 − k) + k)`, k = α/2, `G = G1(N·L)·G1(N·V)`;
/// - F: Schlick's, `F0 + (1 − F0)·(1 − V·H)^5` per channel, F0 = Ks;
/// - zero where N·V ≤ 0 (the eye below the surface) as well as where N·L ≤ 0.
///
/// α is [`ggx_alpha`].
pub fn cook_torrance(
    point: Vec3,
    normal: Vec3,
    material: &Material,
    ctx: &ShadingContext,
) -> LightingTerms {
    let alpha = ggx_alpha(ctx.roughness, material.shininess);
    let how = LightLoop {
        fresnel: true,
        ..LightLoop::default()
    };
    light_terms(point, normal, material, ctx, how, |n, l, v| {
        microfacet_lobe(n, l, v, alpha)
    })
}

/// GGX's α: the `roughness` setting if there is one, else derived from the Phong exponent n by
/// the Blinn-Phong ↔ Beckmann equivalence (Walter et al. 2007), `α = sqrt(2 / (n + 2))`;
/// clamped to [`ROUGHNESS_RANGE`]. Pearl (n = 11.26): 0.388; n = 128: 0.124.
pub fn ggx_alpha(roughness: Option<f32>, shininess: f32) -> f32 {
    let alpha = roughness.unwrap_or_else(|| (2.0 / (shininess.max(0.0) + 2.0)).sqrt());
    alpha.clamp(*ROUGHNESS_RANGE.start(), *ROUGHNESS_RANGE.end())
}

/// `D·G / (4·N·V)`: the specular lobe without Fresnel, which the light loop applies per
/// channel. `specular_lobe` in cook_torrance.wgsl.
pub(crate) fn microfacet_lobe(n: Vec3, l: Vec3, v: Vec3, alpha: f32) -> f32 {
    let n_dot_v = n.dot(v);
    let n_dot_l = n.dot(l);
    if n_dot_v <= 0.0 || n_dot_l <= 0.0 {
        return 0.0;
    }
    let h = (l + v).normalize_or_zero();
    let n_dot_h = n.dot(h).max(0.0);
    let a2 = alpha * alpha;
    let t = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    let d = a2 / (PI * t * t);
    let k = alpha * 0.5;
    let g = n_dot_l / (n_dot_l * (1.0 - k) + k) * (n_dot_v / (n_dot_v * (1.0 - k) + k));
    d * g / (4.0 * n_dot_v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Light;

    #[test]
    fn alpha_from_shininess() {
        assert!((ggx_alpha(None, 11.264) - 0.388_30).abs() < 1e-4);
        assert!((ggx_alpha(None, 0.0) - 1.0).abs() < 1e-6);
        assert_eq!(ggx_alpha(Some(0.5), 11.264), 0.5);
        assert_eq!(ggx_alpha(Some(0.0), 11.264), 0.02);
    }

    #[test]
    fn head_on_by_hand() {
        // Light and eye straight above: N·L = N·V = N·H = V·H = 1, so D = 1/(π·α²),
        // G = 1, F = F0 and the specular is F0 / (4π·α²) · Ls.
        // α = 0.5: 1 / (4π · 0.25) = 1/π = 0.318310; with F0 = 0.5: 0.159155.
        let lights = [Light {
            position: Vec3::new(0.0, 4.0, 0.0),
            ambient: Vec3::ZERO,
            ..Light::default()
        }];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 2.0, 0.0),
            roughness: Some(0.5),
            ..ShadingContext::default()
        };
        let material = Material {
            specular: Vec3::splat(0.5),
            ..Material::default()
        };
        let t = cook_torrance(Vec3::ZERO, Vec3::Y, &material, &ctx);
        assert!((t.specular.x - 0.159_155).abs() < 1e-5, "{t:?}");
        assert!((t.diffuse - material.diffuse).length() < 1e-6, "{t:?}");
    }

    #[test]
    fn fresnel_brightens_grazing_reflection_towards_white() {
        // Black F0: at normal incidence no specular at all; near grazing Schlick's term rises.
        let material = Material {
            specular: Vec3::ZERO,
            ..Material::default()
        };
        let at = |light: Vec3, eye: Vec3| {
            let lights = [Light {
                position: light,
                ..Light::default()
            }];
            let ctx = ShadingContext {
                lights: &lights,
                camera_position: eye,
                roughness: Some(0.3),
                ..ShadingContext::default()
            };
            cook_torrance(Vec3::ZERO, Vec3::Y, &material, &ctx)
                .specular
                .x
        };
        assert_eq!(at(Vec3::new(0.0, 4.0, 0.0), Vec3::new(0.0, 2.0, 0.0)), 0.0);
        assert!(at(Vec3::new(-4.0, 0.4, 0.0), Vec3::new(4.0, 0.4, 0.0)) > 0.1);
    }

    #[test]
    fn eye_below_the_surface_gets_no_highlight() {
        let n = Vec3::Y;
        let l = Vec3::new(0.0, 1.0, 0.0);
        let v = Vec3::new(1.0, -0.01, 0.0).normalize();
        assert_eq!(microfacet_lobe(n, l, v, 0.3), 0.0);
    }
}
