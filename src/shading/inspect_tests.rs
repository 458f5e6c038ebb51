//! The inspector of every model: the terms it shows add up to the reference's colour at the
//! same pixel, and its equation names the model's own lobe and evaluation.

use glam::Vec3;

use super::*;
use crate::scene::{Camera, Light, LightKind, MeshKind, Object, Scene, TermView, Transform};
use crate::shading::encode_output;
use crate::shading::term_product::FactorValue;

/// A sphere under a point light and a spot, seen from the front: every model lights it with
/// a highlight and a terminator in view.
fn scene(model: ShadingModel) -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.0, 0.4, 3.0),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    let mut scene = Scene {
        objects: vec![Object {
            name: "ball".into(),
            mesh: MeshKind::Sphere {
                segments: 24,
                rings: 16,
            },
            transform: Transform::default(),
            material: Material {
                shininess: 16.0,
                ..Material::default()
            },
            ..Object::default()
        }],
        lights: vec![
            Light {
                position: Vec3::new(1.5, 1.5, 2.0),
                ..Light::default()
            },
            Light {
                kind: LightKind::Spot,
                position: Vec3::new(-1.5, 0.5, 2.0),
                direction: Vec3::new(1.5, -0.5, -2.0),
                inner_cone: 15.0,
                outer_cone: 25.0,
                diffuse: Vec3::new(0.2, 0.3, 0.9),
                ..Light::default()
            },
        ],
        camera,
        ..Scene::default()
    };
    scene.settings.model = model;
    scene
}

/// The colour rebuilt from what the inspector shows: each light's terms added up at each
/// site, the term view picked, clamped at vertices, blended by the sites' weights, shown.
fn rebuilt(i: &Inspection, term: TermView, scene: &Scene) -> Vec3 {
    let mut colour = Vec3::ZERO;
    for site in &i.evaluated.sites {
        let mut sum = LightingTerms::default();
        for c in &site.lights {
            sum.ambient += c.terms.ambient;
            sum.diffuse += c.terms.diffuse;
            sum.specular += c.terms.specular;
        }
        let mut out = term.pick(&sum, site.normal);
        if i.model.evaluation() == Evaluation::PerVertex {
            out = out.clamp(Vec3::ZERO, Vec3::ONE);
        }
        colour += site.weight * out;
    }
    // As the tone pass shows it (at the clip operator and 0 EV only the encoding, but the
    // false-colour view's bands too).
    crate::shading::output::shown_value(colour, term, &scene.settings)
}

#[test]
fn every_models_terms_add_up_to_the_reference_colour() {
    for model in ShadingModel::ALL {
        for term in TermView::ALL {
            let mut scene = scene(model);
            scene.settings.term = term;
            let mut inspected = 0;
            for (x, y) in [(32, 32), (40, 28), (24, 36), (32, 20), (44, 40), (20, 24)] {
                let Some(i) = inspect(&scene, model, 64, 64, x, y, 0) else {
                    continue;
                };
                inspected += 1;
                let want = i.expected;
                let got = rebuilt(&i, term, &scene);
                assert!(
                    (got - want).abs().max_element() < 1e-5,
                    "{model:?} {term:?} at ({x}, {y}): the shown terms give {got}, the \
                     reference {want}"
                );
                // Each light's line is in the equation, with its own number.
                for c in &i.evaluated.sites[0].lights {
                    assert!(
                        i.equation.contains(&format!("light {} (", c.light + 1)),
                        "{model:?}: {}",
                        i.equation
                    );
                }
            }
            assert!(inspected >= 4, "{model:?}: the ball was missed");
        }
    }
}

#[test]
fn the_full_terms_are_the_colour_for_models_lit_at_one_site() {
    for model in ShadingModel::ALL {
        if model.evaluation() == Evaluation::PerVertex {
            continue;
        }
        let scene = scene(model);
        let i = inspect(&scene, model, 64, 64, 32, 32, 0).expect("the ball's centre");
        let encoded = encode_output(i.terms.total(), scene.settings.output);
        assert!(
            (encoded - i.expected).abs().max_element() < 1e-5,
            "{model:?}"
        );
    }
}

#[test]
fn every_equation_names_its_own_lobe_and_evaluation() {
    for model in ShadingModel::ALL {
        let scene = scene(model);
        let i = inspect(&scene, model, 64, 64, 32, 32, 0).expect("the ball's centre");
        let spec = model.spec();
        let first_line = i.equation.lines().next().unwrap_or_default();
        assert!(
            first_line.starts_with(spec.label) && first_line.contains(spec.lobe.label),
            "{model:?}: {first_line}"
        );
        assert!(
            first_line.contains(spec.evaluation.label()),
            "{model:?}: {first_line}"
        );
        assert!(i.equation.contains(spec.evaluation.place()), "{model:?}");
        // No other lobe's equation sneaks in (the old wildcard showed Phong's for any model).
        for other in ShadingModel::ALL {
            let lobe = other.spec().lobe;
            if lobe.name != spec.lobe.name {
                assert!(
                    !i.equation.contains(lobe.formula),
                    "{model:?} shows {}'s lobe",
                    lobe.name
                );
            }
        }
    }
}

#[test]
fn phong_at_the_plane_centre_by_hand() {
    // A plane facing +Z at z = 0, the eye and a white light on the axis at z = 2: at the
    // centre N = L = V = R = H = +Z, so N·L = V·R = 1 and no attenuation (f = 1). With the
    // light's La = 0.25, Ld = Ls = 1 and the material Ka = 0.2, Kd = 0.6, Ks = 0.8: ambient
    // 0.2·0.25 = 0.05, diffuse 0.6, specular 1^10·0.8 = 0.8; 1.45 in all, written as 1.
    let mut camera = Camera {
        position: Vec3::new(0.0, 0.0, 2.0),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    let scene = Scene {
        objects: vec![Object {
            name: "plane".into(),
            mesh: MeshKind::Plane { subdivisions: 1 },
            transform: Transform {
                rotation: Vec3::new(90.0, 0.0, 0.0),
                ..Transform::default()
            },
            material: Material {
                name: "grey".into(),
                ambient: Vec3::splat(0.2),
                diffuse: Vec3::splat(0.6),
                specular: Vec3::splat(0.8),
                shininess: 10.0,
                emission: glam::Vec3::ZERO,
            },
            ..Object::default()
        }],
        lights: vec![Light {
            position: Vec3::new(0.0, 0.0, 2.0),
            ambient: Vec3::splat(0.25),
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
            ..Light::default()
        }],
        camera,
        ..Scene::default()
    };
    // Pixel (32, 32) of 64×64 has its centre half a pixel off the axis; close enough that
    // N·L is 1 to 4 decimals and V·R (twice the angle) to 3.
    let i = inspect(&scene, ShadingModel::Phong, 64, 64, 32, 32, 0).expect("the plane");
    assert!((i.n - Vec3::Z).length() < 1e-5, "{:?}", i.n);
    assert!(
        (i.n_dot_l - 1.0).abs() < 1e-4 && (i.r_dot_v - 1.0).abs() < 1e-3,
        "{i:?}"
    );
    assert!(
        (i.terms.ambient - Vec3::splat(0.05)).length() < 1e-4,
        "{:?}",
        i.terms
    );
    assert!(
        (i.terms.diffuse - Vec3::splat(0.6)).length() < 1e-3,
        "{:?}",
        i.terms
    );
    assert!(
        (i.terms.specular - Vec3::splat(0.8)).length() < 5e-3,
        "{:?}",
        i.terms
    );
    assert_eq!(i.expected, Vec3::ONE);
    let ambient = "ambient  = f · Ka · La\n             = 1.0000 · (0.200, 0.200, 0.200) · \
                   (0.250, 0.250, 0.250)\n             = (0.050, 0.050, 0.050)";
    assert!(i.equation.contains(ambient), "{}", i.equation);
    // The lobe's Ks is filled in too.
    assert!(
        i.equation.contains("with Ks = (0.800, 0.800, 0.800)"),
        "{}",
        i.equation
    );
}

/// A floor with a cube floating over its middle, lit straight down by a directional light:
/// the floor at the origin is in the cube's shadow by geometry alone. The camera looks at the
/// origin past the cube (the line from (0, 3, 3) to the origin is at z = y, outside the cube's
/// z ∈ ±0.3 wherever y is within its 0.7..1.3).
fn shadowed_floor(shadows: crate::scene::ShadowTechnique) -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.0, 3.0, 3.0),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    let mut scene = Scene {
        objects: vec![
            Object {
                name: "floor".into(),
                mesh: MeshKind::Plane { subdivisions: 1 },
                transform: Transform {
                    scale: Vec3::splat(4.0),
                    ..Transform::default()
                },
                ..Object::default()
            },
            Object {
                name: "cube".into(),
                mesh: MeshKind::Cube { subdivisions: 1 },
                transform: Transform {
                    translation: Vec3::new(0.0, 1.0, 0.0),
                    scale: Vec3::splat(0.6),
                    ..Transform::default()
                },
                ..Object::default()
            },
        ],
        lights: vec![Light {
            kind: LightKind::Directional,
            direction: Vec3::NEG_Y,
            ..Light::default()
        }],
        camera,
        ..Scene::default()
    };
    scene.settings.shadows.technique = shadows;
    scene
}

#[test]
fn with_shadows_on_the_inspector_traces_the_light_and_says_it_is_blocked() {
    use crate::scene::ShadowTechnique;
    let on = inspect(
        &shadowed_floor(ShadowTechnique::Map),
        ShadingModel::Phong,
        64,
        64,
        32,
        32,
        0,
    )
    .expect("the floor");
    assert_eq!(on.object, 0, "the centre pixel sees the floor");
    assert!(on.equation.contains("visibility V = 0"), "{}", on.equation);
    assert!(on.equation.contains("in shadow"), "{}", on.equation);
    assert_eq!(on.terms.diffuse, Vec3::ZERO);
    assert_eq!(on.terms.specular, Vec3::ZERO);
    assert!(
        on.terms.ambient.min_element() > 0.0,
        "ambient is not shadowed"
    );
    let off = inspect(
        &shadowed_floor(ShadowTechnique::Off),
        ShadingModel::Phong,
        64,
        64,
        32,
        32,
        0,
    )
    .expect("the floor");
    assert!(!off.equation.contains("visibility"), "{}", off.equation);
    assert!(off.terms.diffuse.min_element() > 0.0);
}

#[test]
fn every_models_products_with_shadows_and_ao_on_multiply_to_the_terms_they_show() {
    use crate::scene::{AoTarget, AoTechnique, ShadowTechnique};
    for applies_to in [AoTarget::Ambient, AoTarget::All] {
        let mut scene = shadowed_floor(ShadowTechnique::Map);
        scene.settings.ambient_occlusion.technique = AoTechnique::Ssao;
        scene.settings.ambient_occlusion.applies_to = applies_to;
        for model in ShadingModel::ALL {
            let i = inspect(&scene, model, 64, 64, 32, 32, 0).expect("the floor");
            assert_eq!(i.products.len(), i.evaluated.sites.len());
            for (site, products) in i.evaluated.sites.iter().zip(&i.products) {
                let mut ambient = Vec3::ZERO;
                for (c, p) in site.lights.iter().zip(products) {
                    for term in [&p.ambient, &p.diffuse, &p.specular] {
                        let d = term.multiplied() - term.result;
                        assert!(d.abs().max_element() < 1e-5, "{model:?}: {term:?}");
                    }
                    let symbols: Vec<&str> = p
                        .diffuse
                        .factors
                        .iter()
                        .map(|f| f.symbol.as_str())
                        .collect();
                    assert_eq!(symbols[..2], ["f", "V"], "{model:?}");
                    assert_eq!(
                        p.diffuse.factors[1].value,
                        FactorValue::Number(c.visibility)
                    );
                    assert!(p.ambient.factors.iter().any(|f| f.symbol == "AO"));
                    ambient += p.ambient.result;
                }
                // The lights' ambient products add up to the site's ambient, AO applied.
                assert!((ambient - site.terms.ambient).abs().max_element() < 1e-5);
            }
        }
    }
}
