//! The reversed index buffers are made once per mesh, the first time a mirrored draw of it
//! appears, and never in a steady frame: two buffers (smooth and per-face indices), none for
//! a mesh whose reversed buffers exist, none for a second mirrored object of the same mesh.

use crate::common;
use crate::{MIRRORS, shadows_scene};

use glam::Vec3;
use shadelab::render::Specialisation;
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;

#[test]
fn reversed_indices_are_made_once_and_steady_frames_create_nothing() {
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Generic);
    let target = common::measuring::target(64, 48);
    let mut draw = |scene: &Scene, model| {
        renderer.render(scene, model, &target).expect("render");
        (
            renderer.resources_created(),
            renderer.mesh_buffers_created(),
        )
    };
    let mut scene = shadows_scene();
    let plain = draw(&scene, ShadingModel::Phong);
    assert_eq!(
        draw(&scene, ShadingModel::Flat),
        plain,
        "unmirrored, steady"
    );

    let teapot = crate::index_of(&scene, "teapot");
    scene.objects[teapot].transform.scale *= MIRRORS[0].teapot;
    let first = draw(&scene, ShadingModel::Phong);
    assert_eq!(
        first.0.buffers,
        plain.0.buffers + 2,
        "the teapot's two index buffers"
    );
    assert_eq!(first.1, plain.1 + 2, "counted as mesh buffers");
    assert_eq!(
        first.0.total(),
        plain.0.total() + 2,
        "nothing but the two buffers"
    );
    for model in [
        ShadingModel::Phong,
        ShadingModel::Flat,
        ShadingModel::Gouraud,
    ] {
        for _ in 0..2 {
            assert_eq!(
                draw(&scene, model),
                first,
                "steady frames of {}",
                model.name()
            );
        }
    }
    // Back and forth, and a second mirrored teapot: the buffers are kept.
    scene.objects[teapot].transform.scale *= MIRRORS[0].teapot;
    assert_eq!(draw(&scene, ShadingModel::Phong), first, "unmirrored again");
    scene.objects[teapot].transform.scale *= MIRRORS[1].teapot;
    let mut twin = scene.objects[teapot].clone();
    twin.transform.translation += Vec3::new(0.0, 0.0, 1.5);
    scene.objects.push(twin);
    assert_eq!(
        draw(&scene, ShadingModel::Phong),
        first,
        "two mirrored teapots"
    );
}
