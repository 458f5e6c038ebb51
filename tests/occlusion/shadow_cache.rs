//! Shadow maps drawn only when they change (issue 25): a still frame draws no depth pass; a
//! moved light redraws its own layers only; a moved caster redraws the layers of the lights
//! whose frusta it was or is in; a point light draws a caster only into the faces that see
//! it; and the picture after any of this is the one a fresh renderer draws.
//!
//! Which layers must be drawn is worked out here from the geometry (which cube face a
//! direction falls in, where a narrow spot cone points), not from the renderer's culling.

use crate::common;
use crate::fixtures::{largest_difference, object};

use glam::Vec3;
use shadelab::render::{DrawMode, Renderer, ShadowDepthPass};
use shadelab::scene::{Camera, Light, LightKind, MeshKind, PcfKernel, Scene, ShadowCull, TermView};
use shadelab::shading::ShadingModel;

const WIDTH: u32 = 192;
const HEIGHT: u32 = 144;

/// Point-light faces, in `CUBE_FACES` order.
const PLUS_X: usize = 0;
const PLUS_Y: usize = 2;
const PLUS_Z: usize = 4;

const POINT: usize = 0;
const SPOT: usize = 1;
const DIRECTIONAL: usize = 2;
/// The object that moves: `scene.objects[CUBE]`.
const CUBE: usize = 2;
const FLOOR: usize = 0;

/// Where the moving cube starts: beside the point light, in its +X face only, far from the
/// spot light's cone.
const START: Vec3 = Vec3::new(2.0, 1.5, 0.0);
/// In the point light's +Z face only, still outside the cone.
const BESIDE: Vec3 = Vec3::new(0.0, 1.5, 2.0);
/// Under the spot light (in its cone) and in the point light's +X face.
const UNDER_SPOT: Vec3 = Vec3::new(3.0, 1.5, 1.0);

/// An 8×8 floor, a pillar in one corner that makes the scene's box 3 high, and a small cube
/// that moves inside that box (so no light's view is refitted when it moves). A point light
/// in the middle, a spot light looking straight down with a 30° cone at (3, ·, 1), and a
/// directional light (whose view holds the whole scene). Shadow maps on, the shadow view.
fn scene() -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.0, 6.0, 7.0),
        fov_y: 50.0,
        near: 0.1,
        far: 50.0,
        ..Camera::default()
    };
    camera.look_at(Vec3::new(0.0, 0.5, 0.0));
    let mut scene = Scene {
        objects: vec![
            object(
                "floor",
                MeshKind::Plane { subdivisions: 1 },
                Vec3::ZERO,
                Vec3::new(4.0, 1.0, 4.0),
            ),
            object(
                "pillar",
                MeshKind::Cube { subdivisions: 1 },
                Vec3::new(-3.5, 1.5, -3.5),
                Vec3::new(0.5, 3.0, 0.5),
            ),
            object(
                "cube",
                MeshKind::Cube { subdivisions: 1 },
                START,
                Vec3::splat(0.3),
            ),
        ],
        lights: vec![
            Light {
                kind: LightKind::Point,
                position: Vec3::new(0.0, 1.5, 0.0),
                ..Light::default()
            },
            Light {
                kind: LightKind::Spot,
                position: Vec3::new(3.0, 2.5, 1.0),
                direction: Vec3::NEG_Y,
                inner_cone: 10.0,
                outer_cone: 15.0,
                ..Light::default()
            },
            Light {
                kind: LightKind::Directional,
                direction: Vec3::new(-0.4, -1.0, -0.3),
                ..Light::default()
            },
        ],
        camera,
        ..Scene::default()
    };
    crate::fixtures::show_shadow_maps(&mut scene, 512);
    scene
}

fn frame(renderer: &mut Renderer, scene: &Scene) {
    let target = common::measuring::target(WIDTH, HEIGHT);
    renderer
        .render(scene, ShadingModel::Phong, &target)
        .expect("render");
}

/// Waits for the specialised pipelines the frames asked for, so that what a later frame
/// makes is the frame's own (a pipeline built in the background is counted when installed).
fn settle(renderer: &mut Renderer) {
    assert!(
        renderer.wait_for_specialised(std::time::Duration::from_secs(120)),
        "specialised pipelines still building after 120 s"
    );
}

/// (light, view) of each depth pass of the last frame, sorted.
fn drawn(renderer: &Renderer) -> Vec<(usize, usize)> {
    let mut layers: Vec<(usize, usize)> = renderer
        .shadow_passes()
        .iter()
        .map(|p| (p.light, p.view))
        .collect();
    layers.sort_unstable();
    layers
}

fn pass_of(renderer: &Renderer, light: usize, view: usize) -> ShadowDepthPass {
    *renderer
        .shadow_passes()
        .iter()
        .find(|p| p.light == light && p.view == view)
        .unwrap_or_else(|| panic!("no pass for light {light} view {view}"))
}

/// Every layer of the three lights: six faces, the spot's and the directional light's.
fn all_layers() -> Vec<(usize, usize)> {
    let mut all: Vec<(usize, usize)> = (0..6).map(|f| (POINT, f)).collect();
    all.extend([(SPOT, 0), (DIRECTIONAL, 0)]);
    all
}

#[test]
fn a_still_frame_draws_no_depth_pass_and_makes_nothing() {
    let mut renderer = common::renderer();
    let scene = scene();
    frame(&mut renderer, &scene);
    assert_eq!(
        drawn(&renderer),
        all_layers(),
        "the first frame draws every layer"
    );
    assert_eq!(renderer.shadow_passes_drawn(), 8);
    settle(&mut renderer);
    frame(&mut renderer, &scene);
    let created = renderer.resources_created();
    for _ in 0..3 {
        frame(&mut renderer, &scene);
        assert_eq!(drawn(&renderer), [], "nothing moved");
    }
    assert_eq!(
        renderer.shadow_passes_drawn(),
        8,
        "no depth pass since the first frame"
    );
    assert_eq!(
        renderer.resources_created(),
        created,
        "skipping makes nothing"
    );
    assert!(
        renderer.shadow_map().is_some(),
        "the maps are still there to read"
    );

    // What does not reach a depth pass draws none: the camera, a light's colour, the kernel
    // and the biases (they are the lit pass's).
    let mut other = scene.clone();
    other.camera.position.x += 1.0;
    other.lights[SPOT].diffuse = Vec3::new(1.0, 0.2, 0.2);
    other.settings.shadows.kernel = PcfKernel::Box5;
    other.settings.shadows.constant_bias *= 2.0;
    frame(&mut renderer, &other);
    assert_eq!(drawn(&renderer), []);

    // The cull mode is the depth passes' own: every layer again (its pipeline is made once,
    // the first time).
    other.settings.shadows.cull = match other.settings.shadows.cull {
        ShadowCull::Back => ShadowCull::Front,
        _ => ShadowCull::Back,
    };
    frame(&mut renderer, &other);
    assert_eq!(drawn(&renderer), all_layers());
    // A new resolution makes new maps: every layer again.
    other.settings.shadows.resolution = 256;
    frame(&mut renderer, &other);
    assert_eq!(drawn(&renderer), all_layers());
    frame(&mut renderer, &other);
    assert_eq!(drawn(&renderer), []);
    // Asked for: every layer again, and nothing made for it.
    settle(&mut renderer);
    frame(&mut renderer, &other);
    let created = renderer.resources_created();
    renderer.redraw_shadow_maps();
    frame(&mut renderer, &other);
    assert_eq!(drawn(&renderer), all_layers());
    assert_eq!(renderer.resources_created(), created);
}

/// A measured still frame has no shadow span (no pass of no cost) and says the maps were
/// skipped.
#[test]
fn a_measured_still_frame_reports_the_shadow_passes_skipped() {
    let mut renderer = common::renderer();
    let scene = scene();
    let target = common::measuring::target(WIDTH, HEIGHT);
    let mode = DrawMode::Lit(ShadingModel::Phong);
    let first = common::measuring::measure(&mut renderer, &scene, mode, &target);
    assert_eq!(first.span("shadow").map(|s| s.passes), Some(8));
    assert_eq!(first.skipped("shadow"), None);
    let still = common::measuring::measure(&mut renderer, &scene, mode, &target);
    assert_eq!(still.span("shadow"), None, "{still:?}");
    assert_eq!(still.skipped("shadow"), Some("nothing moved"));
    assert!(still.span("scene").is_some());
    // One light moved: its passes only, timed as the shadow span.
    let mut moved = scene.clone();
    moved.lights[SPOT].position.x += 0.1;
    let one = common::measuring::measure(&mut renderer, &moved, mode, &target);
    assert_eq!(one.span("shadow").map(|s| s.passes), Some(1));
    assert_eq!(one.skipped("shadow"), None);
}

#[test]
fn moving_one_light_redraws_only_its_layers() {
    let mut renderer = common::renderer();
    let mut scene = scene();
    frame(&mut renderer, &scene);
    settle(&mut renderer);
    frame(&mut renderer, &scene);
    let created = renderer.resources_created();

    scene.lights[SPOT].position += Vec3::new(0.2, 0.0, 0.1);
    frame(&mut renderer, &scene);
    assert_eq!(drawn(&renderer), [(SPOT, 0)]);

    scene.lights[POINT].position.y += 0.1;
    frame(&mut renderer, &scene);
    let point: Vec<(usize, usize)> = (0..6).map(|f| (POINT, f)).collect();
    assert_eq!(drawn(&renderer), point, "a point light's six faces");

    scene.lights[DIRECTIONAL].direction.x += 0.1;
    frame(&mut renderer, &scene);
    assert_eq!(drawn(&renderer), [(DIRECTIONAL, 0)]);
    assert_eq!(
        renderer.resources_created(),
        created,
        "redrawing a layer makes nothing"
    );

    // Turning a light's shadows off and on again: off, its layers go (the array is made
    // again for two layers, both drawn); on again, they come back.
    scene.lights[POINT].casts_shadows = false;
    frame(&mut renderer, &scene);
    assert_eq!(drawn(&renderer), [(SPOT, 0), (DIRECTIONAL, 0)]);
    scene.lights[POINT].casts_shadows = true;
    frame(&mut renderer, &scene);
    assert_eq!(drawn(&renderer), all_layers());
    frame(&mut renderer, &scene);
    assert_eq!(drawn(&renderer), []);
}

#[test]
fn a_moved_caster_redraws_the_layers_it_was_or_is_in_and_no_other() {
    let mut renderer = common::renderer();
    let mut scene = scene();
    frame(&mut renderer, &scene);
    // The first frame's passes, culled: the cube is in the point light's +X face only, not
    // in the spot light's cone; the floor is in the spot's view; the directional light's
    // view holds everything.
    for view in 0..6 {
        let pass = pass_of(&renderer, POINT, view);
        assert_eq!(pass.casters.contains(CUBE), view == PLUS_X, "face {view}");
    }
    let spot = pass_of(&renderer, SPOT, 0);
    assert!(!spot.casters.contains(CUBE) && spot.casters.contains(FLOOR));
    let sun = pass_of(&renderer, DIRECTIONAL, 0);
    assert_eq!(sun.casters.iter().collect::<Vec<_>>(), [0, 1, 2]);
    let created = renderer.resources_created();

    // From +X to +Z: those two faces, and the directional light's map; not the spot's.
    scene.objects[CUBE].transform.translation = BESIDE;
    frame(&mut renderer, &scene);
    assert_eq!(
        drawn(&renderer),
        [(POINT, PLUS_X), (POINT, PLUS_Z), (DIRECTIONAL, 0)]
    );
    assert!(pass_of(&renderer, POINT, PLUS_Z).casters.contains(CUBE));
    assert!(!pass_of(&renderer, POINT, PLUS_X).casters.contains(CUBE));

    // Turned in place: the layers it is in.
    scene.objects[CUBE].transform.rotation.y += 30.0;
    frame(&mut renderer, &scene);
    assert_eq!(drawn(&renderer), [(POINT, PLUS_Z), (DIRECTIONAL, 0)]);

    // Into the spot light's cone (and the point light's +X face again).
    scene.objects[CUBE].transform.translation = UNDER_SPOT;
    frame(&mut renderer, &scene);
    assert_eq!(
        drawn(&renderer),
        [
            (POINT, PLUS_X),
            (POINT, PLUS_Z),
            (SPOT, 0),
            (DIRECTIONAL, 0)
        ]
    );
    assert!(pass_of(&renderer, SPOT, 0).casters.contains(CUBE));

    // No longer casting: the layers it was in.
    scene.objects[CUBE].casts_shadows = false;
    frame(&mut renderer, &scene);
    assert_eq!(
        drawn(&renderer),
        [(POINT, PLUS_X), (SPOT, 0), (DIRECTIONAL, 0)]
    );
    // Another mesh, still not casting: nothing. Casting again: those layers.
    scene.objects[CUBE].mesh = MeshKind::Icosphere { detail: 1 };
    frame(&mut renderer, &scene);
    assert_eq!(drawn(&renderer), []);
    scene.objects[CUBE].casts_shadows = true;
    frame(&mut renderer, &scene);
    assert_eq!(
        drawn(&renderer),
        [(POINT, PLUS_X), (SPOT, 0), (DIRECTIONAL, 0)]
    );
    // No maps were made on the way (only the icosphere's mesh buffers).
    assert_eq!(renderer.resources_created().textures, created.textures);
}

/// A point light with a caster on one side: the caster is drawn into the face that sees it
/// and no other; the floor below into every face but the one looking up.
#[test]
fn a_point_light_draws_a_caster_only_into_the_faces_that_see_it() {
    let mut renderer = common::renderer();
    let mut scene = scene();
    scene.lights.truncate(1);
    frame(&mut renderer, &scene);
    assert_eq!(drawn(&renderer).len(), 6);
    for view in 0..6 {
        let pass = pass_of(&renderer, POINT, view);
        assert_eq!(
            pass.casters.contains(CUBE),
            view == PLUS_X,
            "cube, face {view}"
        );
        assert_eq!(
            pass.casters.contains(FLOOR),
            view != PLUS_Y,
            "floor, face {view}"
        );
    }
}

fn shadow_view(renderer: &mut Renderer, scene: &Scene) -> image::RgbaImage {
    common::render(renderer, scene, ShadingModel::Phong, WIDTH, HEIGHT)
}

/// After a caster and a light moved, with some layers kept from earlier frames and the rest
/// drawn with culled casters, the shadow view is the one a fresh renderer draws with every
/// layer new (within one 8-bit step); and a frame that draws no layer changes nothing.
#[test]
fn a_cached_frame_is_the_picture_a_fresh_renderer_draws() {
    let mut cached = common::renderer();
    let mut scene = scene();
    shadow_view(&mut cached, &scene);
    scene.objects[CUBE].transform.translation = UNDER_SPOT;
    shadow_view(&mut cached, &scene);
    scene.lights[POINT].position.x -= 0.3;
    let after = shadow_view(&mut cached, &scene);
    let still = shadow_view(&mut cached, &scene);
    assert_eq!(drawn(&cached), [], "the last frame drew no layer");
    let fresh = shadow_view(&mut common::renderer(), &scene);
    let (moved, kept) = (
        largest_difference(&after, &fresh),
        largest_difference(&still, &fresh),
    );
    if moved > 1 || kept > 1 {
        common::save(&after, "shadow_cache_after_move.png");
        common::save(&still, "shadow_cache_still.png");
        common::save(&fresh, "shadow_cache_fresh.png");
    }
    assert!(
        moved <= 1,
        "after the move: {moved} steps from a fresh renderer"
    );
    assert!(
        kept <= 1,
        "a still frame: {kept} steps from a fresh renderer"
    );
    // Shadows are in the picture at all: some pixels are shadowed from some light.
    let shadowed = fresh
        .pixels()
        .filter(|p| common::brightness(p) < 0.9)
        .count();
    assert!(shadowed > 50, "{shadowed} shadowed pixels");
}

/// The same on assets/scenes/shadows.ron with its own settings, after moving its first light.
#[test]
fn shadows_ron_after_a_light_moves_is_the_picture_a_fresh_renderer_draws() {
    let mut scene = crate::fixtures::shadows_ron();
    scene.settings.term = TermView::Shadow;
    let mut cached = common::renderer();
    shadow_view(&mut cached, &scene);
    let light = scene
        .lights
        .iter()
        .position(|l| l.casts_shadows && l.enabled)
        .expect("a casting light");
    scene.lights[light].position += Vec3::new(0.3, 0.0, -0.2);
    scene.lights[light].direction += Vec3::new(0.05, 0.0, 0.0);
    let after = shadow_view(&mut cached, &scene);
    let fresh = shadow_view(&mut common::renderer(), &scene);
    let difference = largest_difference(&after, &fresh);
    if difference > 1 {
        common::save(&after, "shadow_cache_shadows_ron_after.png");
        common::save(&fresh, "shadow_cache_shadows_ron_fresh.png");
    }
    assert!(difference <= 1, "{difference} steps from a fresh renderer");
}
