//! Each lobe by hand: values worked out on paper for simple geometries.

use glam::Vec3;

use super::*;
use crate::scene::{Light, Material};
use crate::shading::diffuse::{BANDED, LAMBERT};
use crate::shading::{LightingTerms, ShadingContext, light_terms};

fn white_light(position: Vec3) -> Light {
    Light {
        position,
        ambient: Vec3::splat(0.5),
        diffuse: Vec3::ONE,
        specular: Vec3::ONE,
        ..Light::default()
    }
}

fn material(shininess: f32) -> Material {
    Material {
        name: "test".into(),
        ambient: Vec3::new(0.1, 0.2, 0.3),
        diffuse: Vec3::new(0.5, 0.5, 0.5),
        specular: Vec3::ONE,
        shininess,
        emission: glam::Vec3::ZERO,
    }
}

/// The terms at the origin with normal +Y, `lights` and the eye at `eye`.
fn terms(
    lobe: &LobeSpec,
    lights: &[Light],
    eye: Vec3,
    tweak: impl Fn(&mut ShadingContext),
) -> LightingTerms {
    let mut ctx = ShadingContext {
        lights,
        camera_position: eye,
        ..ShadingContext::default()
    };
    tweak(&mut ctx);
    light_terms(Vec3::ZERO, Vec3::Y, &material(2.0), &ctx, lobe, &LAMBERT)
}

#[test]
fn phong_head_on_gives_full_terms() {
    // Light and eye straight above the surface: N·L = 1 and V·R = 1.
    let lights = [white_light(Vec3::new(0.0, 5.0, 0.0))];
    let t = terms(&PHONG, &lights, Vec3::new(0.0, 3.0, 0.0), |_| {});
    assert!((t.ambient - Vec3::new(0.05, 0.1, 0.15)).length() < 1e-6);
    assert!((t.diffuse - Vec3::splat(0.5)).length() < 1e-6);
    assert!((t.specular - Vec3::ONE).length() < 1e-6);
}

#[test]
fn phong_forty_five_degrees_by_hand() {
    // L at 45° from N, eye straight above: N·L = cos 45°, R is 45° on the other side, so
    // V·R = cos 45° and the specular is cos²(45°) = 0.5 with exponent 2.
    let lights = [white_light(Vec3::new(1.0, 1.0, 0.0))];
    let t = terms(&PHONG, &lights, Vec3::new(0.0, 1.0, 0.0), |_| {});
    let c45 = std::f32::consts::FRAC_1_SQRT_2;
    assert!((t.diffuse.x - 0.5 * c45).abs() < 1e-6);
    assert!((t.specular.x - 0.5).abs() < 1e-6);
}

#[test]
fn a_light_behind_the_surface_leaves_only_ambient() {
    let lights = [white_light(Vec3::new(0.0, -5.0, 0.0))];
    for lobe in [&PHONG, &BLINN, &MICROFACET, &TOON_SPOT] {
        let t = terms(lobe, &lights, Vec3::new(0.0, -3.0, 0.0), |_| {});
        assert_eq!(t.diffuse, Vec3::ZERO, "{}", lobe.name);
        assert_eq!(t.specular, Vec3::ZERO, "{}", lobe.name);
        assert!(t.ambient.x > 0.0);
    }
}

#[test]
fn phong_energy_normalisation_scales_by_n_plus_2_over_2_pi() {
    // Head on, V·R = 1: the lobe is (n+2)/(2π) = 4/(2π) = 2/π for n = 2.
    let lights = [white_light(Vec3::new(0.0, 5.0, 0.0))];
    let t = terms(&PHONG, &lights, Vec3::new(0.0, 3.0, 0.0), |c| {
        c.energy_normalised = true
    });
    assert!(
        (t.specular.x - std::f32::consts::FRAC_2_PI).abs() < 1e-5,
        "{t:?}"
    );
    assert!(
        (t.diffuse - Vec3::splat(0.5)).length() < 1e-6,
        "diffuse unchanged"
    );
}

#[test]
fn blinn_half_vector_by_hand() {
    // L along +X, V along +Y from the origin: H is 45° from N = +Y, so N·H = cos 45° and with
    // exponent 2 (n = 2... here n·k = 2·2 = 4): cos⁴ 45° = 0.25.
    let lights = [Light {
        position: Vec3::new(1.0, 0.0001, 0.0),
        specular: Vec3::ONE,
        ..Light::default()
    }];
    let t = terms(&BLINN, &lights, Vec3::new(0.0, 1.0, 0.0), |c| {
        c.blinn_factor = 2.0
    });
    assert!((t.specular.x - 0.25).abs() < 1e-3, "{t:?}");
}

#[test]
fn blinn_energy_normalisation_uses_the_blinn_exponent() {
    // N·H = 1: the lobe is (e+8)/(8π) with e = n·k = 2·2.
    let lights = [white_light(Vec3::new(0.0, 2.0, 0.0))];
    let t = terms(&BLINN, &lights, Vec3::new(0.0, 1.0, 0.0), |c| {
        c.blinn_factor = 2.0;
        c.energy_normalised = true;
    });
    let want = (4.0 + 8.0) / (8.0 * std::f32::consts::PI);
    assert!((t.specular.x - want).abs() < 1e-5, "{t:?}");
}

#[test]
fn none_has_no_specular_even_in_the_mirror_direction() {
    let lights = [white_light(Vec3::new(0.0, 5.0, 0.0))];
    let t = terms(&NONE, &lights, Vec3::new(0.0, 3.0, 0.0), |_| {});
    assert_eq!(t.specular, Vec3::ZERO);
    assert!((t.diffuse - Vec3::splat(0.5)).length() < 1e-6);
}

#[test]
fn ggx_alpha_from_shininess() {
    assert!((ggx_alpha(None, 11.264) - 0.388_30).abs() < 1e-4);
    assert!((ggx_alpha(None, 0.0) - 1.0).abs() < 1e-6);
    assert_eq!(ggx_alpha(Some(0.5), 11.264), 0.5);
    assert_eq!(ggx_alpha(Some(0.0), 11.264), 0.02);
}

#[test]
fn microfacet_head_on_by_hand() {
    // Light and eye straight above: N·L = N·V = N·H = V·H = 1, so D = 1/(π·α²), G = 1,
    // F = F0 and the specular is F0 / (4π·α²) · Ls. α = 0.5: 1/π; with F0 = 0.5: 0.159155.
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
    let t = light_terms(Vec3::ZERO, Vec3::Y, &material, &ctx, &MICROFACET, &LAMBERT);
    assert!((t.specular.x - 0.159_155).abs() < 1e-5, "{t:?}");
    assert!((t.diffuse - material.diffuse).length() < 1e-6, "{t:?}");
}

#[test]
fn microfacet_fresnel_brightens_grazing_reflection() {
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
        light_terms(Vec3::ZERO, Vec3::Y, &material, &ctx, &MICROFACET, &LAMBERT)
            .specular
            .x
    };
    assert_eq!(at(Vec3::new(0.0, 4.0, 0.0), Vec3::new(0.0, 2.0, 0.0)), 0.0);
    assert!(at(Vec3::new(-4.0, 0.4, 0.0), Vec3::new(4.0, 0.4, 0.0)) > 0.1);
}

#[test]
fn microfacet_eye_below_the_surface_gets_no_highlight() {
    let ctx = ShadingContext::default();
    let material = Material::default();
    let input = LobeInput {
        n: Vec3::Y,
        l: Vec3::Y,
        v: Vec3::new(1.0, -0.01, 0.0).normalize(),
        material: &material,
        ctx: &ctx,
    };
    assert_eq!((MICROFACET.eval)(&input), Vec3::ZERO);
}

#[test]
fn toon_takes_few_values_and_a_hard_spot() {
    // A light straight above a plane, the eye straight above too: along the x axis N·L falls
    // off, so the diffuse steps through the bands, and the spot is all or nothing.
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
        let p = Vec3::new(i as f32 * 0.02, 0.0, 0.0);
        let t = light_terms(p, Vec3::Y, &material, &ctx, &TOON_SPOT, &BANDED);
        diffuse.push((t.diffuse.x * 1000.0).round() as i32);
        specular.push((t.specular.x * 1000.0).round() as i32);
    }
    diffuse.dedup();
    specular.dedup();
    assert_eq!(diffuse.len(), 3, "{diffuse:?}");
    assert_eq!(specular, vec![500, 0]);
}

#[test]
fn every_lobe_explains_the_value_it_computes() {
    // The filled-in equation ends in the number the lobe gives (its scalar part).
    let lights = [white_light(Vec3::new(1.0, 1.0, 0.0))];
    let ctx = ShadingContext {
        lights: &lights,
        camera_position: Vec3::new(0.0, 1.0, 0.0),
        ..ShadingContext::default()
    };
    let material = material(2.0);
    let input = LobeInput {
        n: Vec3::Y,
        l: Vec3::new(1.0, 1.0, 0.0).normalize(),
        v: Vec3::Y,
        material: &material,
        ctx: &ctx,
    };
    // Phong: V·R = cos 45°, squared: 0.5.
    assert!(
        (PHONG.explain)(&input).ends_with("= 0.5000 · Ks"),
        "{}",
        (PHONG.explain)(&input)
    );
    // Blinn, k = 4, n = 2: N·H = cos 22.5° = 0.92388, ^8 = 0.530790.
    assert!(
        (BLINN.explain)(&input).ends_with("= 0.5308 · Ks"),
        "{}",
        (BLINN.explain)(&input)
    );
    // Toon with the eye on R: V·R = 1 ≥ 0.5, so the spot is on.
    let on_r = LobeInput {
        v: reflect(-input.l, input.n),
        ..input
    };
    assert!(
        (TOON_SPOT.explain)(&on_r).ends_with("→ 1 · Ks"),
        "{}",
        (TOON_SPOT.explain)(&on_r)
    );
}
