//! The CPU reference's traced shadows and ambient occlusion against values worked out by hand:
//! AO on an open plane and at the foot of a wall, shadow edges of a cube from similar
//! triangles, the switches that take a shadow away, and where each model evaluates them.
//! No GPU is needed.

use crate::fixtures;

use glam::Vec3;
use shadelab::scene::{
    AoTarget, Camera, Light, LightKind, Material, MeshKind, Object, RenderSettings, Scene, TermView,
};
use shadelab::shading::evaluation::evaluate;
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::trace::TraceOptions;
use shadelab::shading::{Occlusion, ShadingModel, SurfaceVertex, Triangle};

/// AO rays in the analytic tests: σ ≤ 0.5/√4096 = 0.0078 (a share's variance p(1 − p)/N is
/// at most 1/(4N)); the tolerance is 4σ.
const AO_SAMPLES: u32 = 4096;
const AO_TOLERANCE: f32 = 4.0 * 0.5 / 64.0;

/// [`fixtures::object`] in a matte grey: the AO figures below assume no specular.
fn object(name: &str, mesh: MeshKind, translation: Vec3, scale: Vec3) -> Object {
    Object {
        material: Material {
            ambient: Vec3::splat(0.4),
            diffuse: Vec3::splat(0.6),
            specular: Vec3::ZERO,
            ..Material::default()
        },
        ..fixtures::object(name, mesh, translation, scale)
    }
}

/// A floor 2·`half` wide at y = 0 (the plane mesh spans −1..1), normal +Y.
fn floor(half: f32) -> Object {
    object(
        "floor",
        MeshKind::Plane { subdivisions: 1 },
        Vec3::ZERO,
        Vec3::new(half, 1.0, half),
    )
}

fn scene(objects: Vec<Object>, lights: Vec<Light>) -> Scene {
    Scene {
        objects,
        lights,
        camera: Camera {
            position: Vec3::new(0.0, 6.0, 8.0),
            pitch: -35.0,
            ..Camera::default()
        },
        settings: RenderSettings::default(),
        ..Scene::default()
    }
}

fn options(ao_samples: u32) -> TraceOptions {
    TraceOptions {
        shadows: true,
        ambient_occlusion: true,
        ao_samples,
        ..TraceOptions::default()
    }
}

#[test]
fn ao_on_an_open_plane_is_exactly_one() {
    // Every cosine-weighted ray leaves the plane upwards: none can come back to it.
    let scene = scene(vec![floor(100.0)], vec![]);
    let reference = ReferenceRenderer::new(&scene, 64, 48);
    let tracer = reference.tracer(options(AO_SAMPLES));
    for point in [
        Vec3::ZERO,
        Vec3::new(3.7, 0.0, -2.1),
        Vec3::new(-40.0, 0.0, 55.5),
    ] {
        assert_eq!(tracer.ambient_occlusion(point, Vec3::Y), 1.0, "at {point}");
    }
}

#[test]
fn ao_at_the_foot_of_a_tall_wide_wall_is_one_half() {
    // A wall 100 tall and 100 wide, its face at x = 0.001, on a plane 200 wide; AO rays 1
    // long. By symmetry the wall hides exactly the half of the cosine-weighted hemisphere that
    // faces it; the gap of 0.001 lets through only rays within 0.001 of grazing it (a share
    // of about 2·0.001/π = 0.0006 of them). Expected 0.5 within 4σ = 0.031.
    let gap = 0.001;
    let wall = object(
        "wall",
        MeshKind::Cube { subdivisions: 1 },
        Vec3::new(gap + 0.5, 50.0, 0.0),
        Vec3::new(1.0, 100.0, 100.0),
    );
    let mut scene = scene(vec![floor(100.0), wall], vec![]);
    scene.settings.ambient_occlusion.radius = 1.0;
    let reference = ReferenceRenderer::new(&scene, 64, 48);
    let tracer = reference.tracer(options(AO_SAMPLES));
    for point in [
        Vec3::ZERO,
        Vec3::new(0.0, 0.0, 7.3),
        Vec3::new(0.0, 0.0, -20.0),
    ] {
        let a = tracer.ambient_occlusion(point, Vec3::Y);
        assert!(
            (a - 0.5).abs() <= AO_TOLERANCE,
            "A = {a} at {point}, expected 0.5 ± {AO_TOLERANCE}"
        );
    }
    // Far from the wall (more than the radius away) nothing is in reach.
    assert_eq!(
        tracer.ambient_occlusion(Vec3::new(-1.5, 0.0, 0.0), Vec3::Y),
        1.0
    );
}

/// A unit cube with its bottom at y = 1 and top at y = 2, over x, z in −0.5..0.5.
fn cube_above_floor() -> Vec<Object> {
    vec![
        floor(10.0),
        object(
            "cube",
            MeshKind::Cube { subdivisions: 1 },
            Vec3::new(0.0, 1.5, 0.0),
            Vec3::ONE,
        ),
    ]
}

fn directional(direction: Vec3) -> Light {
    Light {
        kind: LightKind::Directional,
        direction,
        ..Light::default()
    }
}

/// Where V changes along the floor line z = 0.1, x from −3 to 3 in steps of 0.002.
fn shadow_edges(light: Light) -> Vec<f32> {
    let scene = scene(cube_above_floor(), vec![light.clone()]);
    let reference = ReferenceRenderer::new(&scene, 64, 48);
    let tracer = reference.tracer(options(1));
    let v = |x: f32| tracer.light_visibility(0, &light, Vec3::new(x, 0.0, 0.1), Vec3::Y);
    let xs: Vec<f32> = (0..=3000).map(|i| -3.0 + 0.002 * i as f32).collect();
    xs.windows(2)
        .filter(|w| v(w[0]) != v(w[1]))
        .map(|w| 0.5 * (w[0] + w[1]))
        .collect()
}

fn assert_edges(light: Light, expected: &[f32], what: &str) {
    let edges = shadow_edges(light);
    assert_eq!(
        edges.len(),
        expected.len(),
        "{what}: edges at {edges:?}, expected {expected:?}"
    );
    for (got, want) in edges.iter().zip(expected) {
        assert!(
            (got - want).abs() < 0.01,
            "{what}: edge at {got}, expected {want} (all: {edges:?})"
        );
    }
}

#[test]
fn a_cube_shadows_the_floor_where_similar_triangles_say() {
    // Straight down: the shadow is the cube's footprint, |x| ≤ 0.5.
    assert_edges(directional(Vec3::NEG_Y), &[-0.5, 0.5], "directional down");
    // Direction (1, −2, 0): a floor point x sees the cube's x range −0.5..0.5 at heights
    // y ∈ 1..2 where x − y/2 ∈ −0.5..0.5: shadowed for x ∈ 0..1.5.
    assert_edges(
        directional(Vec3::new(1.0, -2.0, 0.0)),
        &[0.0, 1.5],
        "directional slanted",
    );
    // A point light 4 above the origin: the top face's edge (y = 2, x = ±0.5) casts the
    // shadow's edge (the top face is the widest from the light); similar triangles put it at
    // x = ±0.5 · 4 / (4 − 2) = ±1.
    let point = Light {
        position: Vec3::new(0.0, 4.0, 0.0),
        ..Light::default()
    };
    assert_edges(point, &[-1.0, 1.0], "point");
    // A spot 3 above, pointing down with a wide cone: ±0.5 · 3 / (3 − 2) = ±1.5.
    let spot = Light {
        kind: LightKind::Spot,
        position: Vec3::new(0.0, 3.0, 0.0),
        direction: Vec3::NEG_Y,
        inner_cone: 70.0,
        outer_cone: 80.0,
        ..Light::default()
    };
    assert_edges(spot, &[-1.5, 1.5], "spot");
}

/// A small floor triangle around `p`, normals up; its centroid is `p`.
fn triangle_around(p: Vec3) -> Triangle {
    let v = |dx: f32, dz: f32| SurfaceVertex {
        position: p + Vec3::new(dx, 0.0, dz),
        normal: Vec3::Y,
    };
    [v(-0.01, 0.01), v(0.02, 0.0), v(-0.01, -0.01)]
}

/// The Phong model's colour for `term` at floor point `p`, shadows and AO traced (8×8 rays).
fn floor_colour(scene: &Scene, options: TraceOptions, term: TermView, p: Vec3) -> Vec3 {
    let reference = ReferenceRenderer::new(scene, 64, 48);
    let tracer = reference.tracer(options);
    let mut ctx = reference.context_for(0, Some(&tracer));
    ctx.term = term;
    let third = Vec3::splat(1.0 / 3.0);
    let material = &scene.objects[0].material;
    evaluate(
        ShadingModel::Phong.spec(),
        &triangle_around(p),
        third,
        material,
        &ctx,
    )
    .colour
}

#[test]
fn shadow_takes_diffuse_and_specular_but_leaves_ambient() {
    let scene = scene(cube_above_floor(), vec![directional(Vec3::NEG_Y)]);
    let no_ao = TraceOptions {
        ambient_occlusion: false,
        ..options(1)
    };
    let under = Vec3::new(0.2, 0.0, -0.1);
    let outside = Vec3::new(1.5, 0.0, 0.0);
    // Ka·La = 0.4, Kd·Ld·N·L = 0.6 · 1 (straight down).
    let ambient = floor_colour(&scene, no_ao, TermView::Ambient, under);
    let diffuse = floor_colour(&scene, no_ao, TermView::Diffuse, under);
    assert!(
        (ambient - Vec3::splat(0.4)).abs().max_element() < 1e-6,
        "{ambient}"
    );
    assert_eq!(diffuse, Vec3::ZERO);
    let lit = floor_colour(&scene, no_ao, TermView::Diffuse, outside);
    assert!((lit - Vec3::splat(0.6)).abs().max_element() < 1e-6, "{lit}");
    assert_eq!(
        floor_colour(&scene, no_ao, TermView::Shadow, under),
        Vec3::ZERO
    );
    assert_eq!(
        floor_colour(&scene, no_ao, TermView::Shadow, outside),
        Vec3::ONE
    );
}

#[test]
fn every_switch_takes_the_shadow_away() {
    let under = Vec3::new(0.1, 0.0, 0.2);
    let base = scene(cube_above_floor(), vec![directional(Vec3::NEG_Y)]);
    let shadow = |scene: &Scene, options: TraceOptions| {
        floor_colour(scene, options, TermView::Shadow, under).x
    };
    assert_eq!(shadow(&base, options(1)), 0.0, "the cube shadows the point");

    let mut light_casts_none = base.clone();
    light_casts_none.lights[0].casts_shadows = false;
    let mut cube_casts_none = base.clone();
    cube_casts_none.objects[1].casts_shadows = false;
    let mut floor_receives_none = base.clone();
    floor_receives_none.objects[0].receives_shadows = false;
    let shadows_off = TraceOptions {
        shadows: false,
        ..options(1)
    };
    for (scene, options, what) in [
        (&light_casts_none, options(1), "light casts_shadows: false"),
        (&cube_casts_none, options(1), "cube casts_shadows: false"),
        (
            &floor_receives_none,
            options(1),
            "floor receives_shadows: false",
        ),
        (&base, shadows_off, "shadows off"),
    ] {
        assert_eq!(shadow(scene, options), 1.0, "{what}");
        let diffuse = floor_colour(scene, options, TermView::Diffuse, under);
        assert!((diffuse.x - 0.6).abs() < 1e-6, "{what}: diffuse {diffuse}");
    }
    // Two casting lights, one blocked: the view is their mean; a light that casts no shadow
    // is left out of the mean.
    let mut two = base.clone();
    two.lights.push(directional(Vec3::new(-3.0, -1.0, 0.0)));
    // From (0.1, 0, 0.2) towards (3, 1, 0)/√10 the ray rises 1 per 3 sideways: it passes
    // x = 0.5 at y = 0.13, under the cube; the second light reaches the point.
    assert_eq!(shadow(&two, options(1)), 0.5);
    two.lights[1].casts_shadows = false;
    assert_eq!(shadow(&two, options(1)), 0.0);
}

#[test]
fn the_attached_shadow_is_black() {
    // A floor point facing away from the light (normal −Y, light from above): V = 0 even
    // though no object is in the way.
    let scene = scene(vec![floor(10.0)], vec![directional(Vec3::NEG_Y)]);
    let reference = ReferenceRenderer::new(&scene, 64, 48);
    let tracer = reference.tracer(options(1));
    let ctx = reference.context_for(0, Some(&tracer));
    let p = Vec3::new(0.0, 0.0, 0.0);
    assert_eq!(ctx.visibility(0, &scene.lights[0], p, Vec3::NEG_Y), 0.0);
    assert_eq!(ctx.visibility(0, &scene.lights[0], p, Vec3::Y), 1.0);
}

#[test]
fn per_vertex_models_shadow_at_the_vertices_and_flat_at_the_centroid() {
    // Floor triangle with one vertex under the cube's footprint (V = 0) and two outside
    // (V = 1), light straight down. At weights (0.6, 0.2, 0.2) the point (0.4, 0, 0.4) is
    // under the cube: Phong's shadow view is 0; Gouraud blends its vertices: 0.6·0 + 0.2 +
    // 0.2 = 0.4; Flat uses the centroid (2/3, 0, 2/3), outside: 1.
    let scene = scene(cube_above_floor(), vec![directional(Vec3::NEG_Y)]);
    let reference = ReferenceRenderer::new(&scene, 64, 48);
    let tracer = reference.tracer(options(1));
    let mut ctx = reference.context_for(0, Some(&tracer));
    ctx.term = TermView::Shadow;
    let v = |x: f32, z: f32| SurfaceVertex {
        position: Vec3::new(x, 0.0, z),
        normal: Vec3::Y,
    };
    let triangle = [v(0.0, 0.0), v(2.0, 0.0), v(0.0, 2.0)];
    let bary = Vec3::new(0.6, 0.2, 0.2);
    let material = &scene.objects[0].material;
    let shadow = |model: ShadingModel| evaluate(model.spec(), &triangle, bary, material, &ctx);
    assert_eq!(shadow(ShadingModel::Phong).colour.x, 0.0);
    assert!((shadow(ShadingModel::Gouraud).colour.x - 0.4).abs() < 1e-6);
    assert_eq!(shadow(ShadingModel::Flat).colour.x, 1.0);
    // Gouraud's vertex sites carry their own V.
    let sites = shadow(ShadingModel::Gouraud).sites;
    let v: Vec<f32> = sites.iter().map(|s| s.lights[0].visibility).collect();
    assert_eq!(v, vec![0.0, 1.0, 1.0]);
}

#[test]
fn ao_darkens_the_ambient_term_or_all_of_them() {
    // The wall foot again (A = 0.5 ± 0.031), intensity 0.5: d = 1 − 0.5·(1 − A) = 0.75 ±
    // 0.016. Ka·La = 0.4 → ambient 0.3; diffuse 0.6 from a light straight down that casts no
    // shadow is untouched, unless AO applies to all terms (0.45).
    let wall = object(
        "wall",
        MeshKind::Cube { subdivisions: 1 },
        Vec3::new(0.5005, 50.0, 0.0),
        Vec3::new(1.0, 100.0, 100.0),
    );
    let light = Light {
        casts_shadows: false,
        ..directional(Vec3::NEG_Y)
    };
    let mut scene = scene(vec![floor(100.0), wall], vec![light]);
    scene.settings.ambient_occlusion.radius = 1.0;
    scene.settings.ambient_occlusion.intensity = 0.5;
    let tolerance = 0.5 * AO_TOLERANCE + 1e-6;
    let at = |scene: &Scene, term| floor_colour(scene, options(AO_SAMPLES), term, Vec3::ZERO).x;
    assert!((at(&scene, TermView::Ambient) - 0.3).abs() <= 0.4 * tolerance);
    assert!((at(&scene, TermView::Diffuse) - 0.6).abs() < 1e-6);
    let ao = at(&scene, TermView::Ao);
    assert!(
        (ao - 0.5).abs() <= AO_TOLERANCE,
        "the ao view is A itself: {ao}"
    );
    scene.settings.ambient_occlusion.applies_to = AoTarget::All;
    assert!((at(&scene, TermView::Diffuse) - 0.45).abs() <= 0.6 * tolerance);
}

#[test]
fn the_whole_image_is_its_pixels_and_reports_progress() {
    let mut scene = scene(
        cube_above_floor(),
        vec![directional(Vec3::new(1.0, -2.0, 0.5))],
    );
    scene.settings.term = TermView::Shadow;
    let (w, h) = (48, 36);
    let reference = ReferenceRenderer::new(&scene, w, h);
    let options = options(16);
    let reports = std::sync::Mutex::new(Vec::new());
    let image = reference.render_image(ShadingModel::Phong, options, &|p| {
        reports.lock().expect("not poisoned").push(p);
    });
    let reports = reports.into_inner().expect("not poisoned");
    assert_eq!(reports.len(), h as usize, "one report per row");
    assert!(reports.windows(2).all(|w| w[0] < w[1]));
    assert_eq!(reports.last().copied(), Some(1.0));
    let tracer = reference.tracer(options);
    let (mut black, mut white) = (0, 0);
    for (x, y, pixel) in image.enumerate_pixels() {
        let want = match reference.pixel_with(ShadingModel::Phong, x, y, Some(&tracer)) {
            Some(p) => (p.colour * 255.0).round(),
            None => (scene.settings.background * 255.0).round(),
        };
        assert_eq!(
            [pixel[0], pixel[1], pixel[2]],
            [want.x as u8, want.y as u8, want.z as u8],
            "pixel ({x}, {y})"
        );
        black += usize::from(pixel[0] == 0);
        white += usize::from(pixel[0] == 255);
    }
    assert!(
        black > 20 && white > 200,
        "{black} black, {white} white pixels"
    );
}
