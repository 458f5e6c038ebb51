use std::ops::RangeInclusive;

use glam::Vec3;

use super::lighting::{LightLoop, light_terms, reflect, specular_power};
use super::{LightingTerms, ShadingContext, incidence};
use crate::scene::{Light, Material};

/// The band counts the toon model accepts; a setting outside is clamped.
pub const TOON_BANDS: RangeInclusive<u32> = 2..=16;

/// The specular spot covers where Phong's lobe `max(V·R, 0)^n` is at least this (half its
/// peak), i.e. where `V·R ≥ 0.5^(1/n)`.
pub const TOON_SPOT_THRESHOLD: f32 = 0.5;

/// Toon / cel: lit per fragment. Each light's diffuse is `banded(N·L)·Kd·Ld`: N·L quantised
/// into `toon_bands` equal bands, `min(floor(N·L·bands), bands − 1) / (bands − 1)`, so the
/// darkest band gets no diffuse and the brightest the full Kd·Ld. The specular is a hard-edged
/// spot: `Ks·Ls` where Phong's lobe is at least [`TOON_SPOT_THRESHOLD`], nothing elsewhere.
/// Ambient, attenuation and the spot cone are as in every model.
pub fn toon(point: Vec3, normal: Vec3, material: &Material, ctx: &ShadingContext) -> LightingTerms {
    let how = LightLoop {
        diffuse_bands: Some(ctx.toon_bands),
        ..LightLoop::default()
    };
    light_terms(point, normal, material, ctx, how, |n, l, v| {
        spot_lobe(n, l, v, material.shininess)
    })
}

/// 1 where `max(V·R, 0)^n ≥ 0.5`, else 0; `specular_lobe` in toon.wgsl.
pub(crate) fn spot_lobe(n: Vec3, l: Vec3, v: Vec3, shininess: f32) -> f32 {
    if specular_power(v.dot(reflect(-l, n)), shininess) >= TOON_SPOT_THRESHOLD {
        1.0
    } else {
        0.0
    }
}

/// How far the point is from a toon edge: the smallest distance, over the lit lights, of N·L
/// from a band edge `i / bands` and of V·R from the spot's edge `0.5^(1/n)`. Near an edge a
/// rounding difference between GPU and CPU can flip the band, so exact tests skip points
/// whose margin is tiny.
pub fn toon_edge_margin(
    point: Vec3,
    normal: Vec3,
    material: &Material,
    ctx: &ShadingContext,
) -> f32 {
    let v = (ctx.camera_position - point).normalize_or_zero();
    let bands = ctx.toon_bands.max(2);
    let spot_edge =
        (material.shininess > 0.0).then(|| TOON_SPOT_THRESHOLD.powf(1.0 / material.shininess));
    let mut margin = f32::INFINITY;
    for light in Light::active(ctx.lights) {
        let (l, _) = incidence(light, point);
        let n_dot_l = normal.dot(l);
        for i in 0..bands {
            margin = margin.min((n_dot_l - i as f32 / bands as f32).abs());
        }
        if let Some(edge) = spot_edge
            && n_dot_l > 0.0
        {
            margin = margin.min((v.dot(reflect(-l, normal)) - edge).abs());
        }
    }
    margin
}

#[cfg(test)]
mod tests {
    use super::super::lighting::banded;
    use super::*;

    #[test]
    fn four_bands_by_hand() {
        // Edges at 0.25, 0.5, 0.75; values 0, 1/3, 2/3, 1.
        assert_eq!(banded(0.1, 4), 0.0);
        assert!((banded(0.3, 4) - 1.0 / 3.0).abs() < 1e-6);
        assert!((banded(0.6, 4) - 2.0 / 3.0).abs() < 1e-6);
        assert_eq!(banded(0.8, 4), 1.0);
        assert_eq!(banded(1.0, 4), 1.0);
        assert_eq!(banded(0.99, 2), 1.0);
        assert_eq!(banded(0.49, 2), 0.0);
    }

    #[test]
    fn toon_takes_few_values_and_a_hard_spot() {
        // A light straight above a plane, the eye straight above too: along the x axis N·L
        // falls off, so the diffuse steps through the bands, and the spot is all or nothing.
        let lights = [Light {
            position: Vec3::new(0.0, 1.0, 0.0),
            ambient: Vec3::ZERO,
            ..Light::default()
        }];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 1.0, 0.0),
            toon_bands: 3,
            ..ShadingContext::default()
        };
        let material = Material {
            shininess: 20.0,
            ..Material::default()
        };
        let mut diffuse = Vec::new();
        let mut specular = Vec::new();
        for i in 0..200 {
            let t = toon(
                Vec3::new(i as f32 * 0.02, 0.0, 0.0),
                Vec3::Y,
                &material,
                &ctx,
            );
            diffuse.push((t.diffuse.x * 1000.0).round() as i32);
            specular.push((t.specular.x * 1000.0).round() as i32);
        }
        diffuse.dedup();
        specular.dedup();
        assert_eq!(diffuse.len(), 3, "{diffuse:?}");
        assert_eq!(specular, vec![500, 0]);
    }
}
