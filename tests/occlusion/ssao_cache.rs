//! SSAO run only when what it reads changes (src/render/ambient_occlusion/cache.rs): a still
//! camera over still objects keeps the last frame's occlusion, reported as skipped; a material,
//! a light or the model keep it too; the camera, an object or an AO setting run it again. The
//! kept occlusion is the one a fresh renderer computes.

use glam::Vec3;
use shadelab::render::{DrawMode, Renderer};
use shadelab::scene::{AoTechnique, Scene, ShadingModel, TermView};

use crate::common;
use crate::fixtures::largest_difference;

const WIDTH: u32 = 160;
const HEIGHT: u32 = 100;

/// assets/scenes/shadows.ron with its own settings (SSAO at half resolution), shadows off so
/// that only SSAO's passes are in question.
fn scene() -> Scene {
    let mut scene = crate::fixtures::shadows_ron();
    assert_eq!(
        scene.settings.ambient_occlusion.technique,
        AoTechnique::Ssao,
        "shadows.ron ships with SSAO on"
    );
    scene.settings.shadows.technique = shadelab::scene::ShadowTechnique::Off;
    scene
}

/// The SSAO passes a measured frame of `scene` ran (None: none), and why they were skipped.
fn ssao_of(renderer: &mut Renderer, scene: &Scene) -> (Option<u32>, Option<&'static str>) {
    let target = common::measuring::target(WIDTH, HEIGHT);
    let mode = DrawMode::Lit(ShadingModel::Phong);
    let m = common::measuring::measure(renderer, scene, mode, &target);
    assert!(m.span("scene").is_some(), "{m:?}");
    (m.span("ssao").map(|s| s.passes), m.skipped("ssao"))
}

#[test]
fn a_still_view_keeps_its_occlusion_until_the_camera_an_object_or_a_setting_changes() {
    let mut renderer = common::renderer();
    let scene = scene();
    let ran = (Some(4), None);
    let kept = (None, Some("nothing moved"));
    assert_eq!(ssao_of(&mut renderer, &scene), ran, "the first frame");
    // What a later frame makes is then its own (a specialised pipeline built in the background
    // is counted when it is installed).
    assert!(
        renderer.wait_for_specialised(std::time::Duration::from_secs(120)),
        "specialised pipelines still building after 120 s"
    );
    assert_eq!(ssao_of(&mut renderer, &scene), kept, "a still frame");
    let before = renderer.resources_created();
    assert_eq!(ssao_of(&mut renderer, &scene), kept, "another");

    let mut material = scene.clone();
    material.objects[0].material.diffuse = Vec3::new(0.9, 0.1, 0.1);
    material.lights[0].position += Vec3::new(0.5, 0.0, 0.0);
    material.settings.ambient_occlusion.intensity *= 0.5;
    assert_eq!(
        ssao_of(&mut renderer, &material),
        kept,
        "a material, a light and AO's intensity (applied in the lit pass) change no input of SSAO"
    );
    assert_eq!(
        renderer.resources_created(),
        before,
        "keeping the occlusion made GPU objects"
    );

    let mut camera = scene.clone();
    camera.camera.position += Vec3::new(0.05, 0.0, 0.0);
    assert_eq!(ssao_of(&mut renderer, &camera), ran, "the camera moved");
    assert_eq!(ssao_of(&mut renderer, &camera), kept, "and stopped");

    let mut object = camera.clone();
    object.objects[1].transform.translation += Vec3::new(0.0, 0.05, 0.0);
    assert_eq!(ssao_of(&mut renderer, &object), ran, "an object moved");

    let mut radius = object.clone();
    radius.settings.ambient_occlusion.radius *= 1.5;
    assert_eq!(ssao_of(&mut renderer, &radius), ran, "the radius changed");

    renderer.redraw_ambient_occlusion();
    assert_eq!(
        ssao_of(&mut renderer, &radius),
        ran,
        "asked to run again (the bench)"
    );
}

/// The AO view after the camera moved back and forth and a material changed is the one a fresh
/// renderer draws: the kept texture holds this frame's occlusion, not an older one.
#[test]
fn kept_occlusion_is_the_picture_a_fresh_renderer_draws() {
    let mut scene = scene();
    scene.settings.term = TermView::Ao;
    let mut kept = common::renderer();
    let draw =
        |r: &mut Renderer, s: &Scene| common::render(r, s, ShadingModel::Phong, WIDTH, HEIGHT);
    let first = draw(&mut kept, &scene);
    let mut moved = scene.clone();
    moved.camera.position += Vec3::new(0.4, 0.1, 0.0);
    let elsewhere = draw(&mut kept, &moved);
    assert!(
        largest_difference(&first, &elsewhere) > 8,
        "moving the camera should change the AO view"
    );
    let mut back = scene.clone();
    back.objects[0].material.diffuse = Vec3::new(0.2, 0.8, 0.3);
    let after = draw(&mut kept, &back);
    let again = draw(&mut kept, &back);
    let fresh = draw(&mut common::renderer(), &back);
    for (what, image) in [("after moving back", &after), ("a still frame", &again)] {
        let difference = largest_difference(image, &fresh);
        if difference > 1 {
            common::save(image, "ssao_cache_kept.png");
            common::save(&fresh, "ssao_cache_fresh.png");
        }
        assert!(
            difference <= 1,
            "{what}: {difference} steps from a fresh renderer"
        );
    }
}
