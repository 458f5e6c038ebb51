//! Scenes that cannot be solved get one clear sentence each, naming what to change.

use std::sync::Arc;

use glam::Vec3;
use shadelab::radiosity::{MAX_PATCHES, PatchMesh, RadiosityError, Solver};
use shadelab::scene::{Material, MeshKind, Object, Scene};

fn scene_of(objects: Vec<Object>) -> Scene {
    Scene {
        objects,
        ..Scene::default()
    }
}

fn lit_plane(name: &str, diffuse: Vec3, emission: Vec3) -> Object {
    Object {
        name: name.into(),
        mesh: MeshKind::Plane { subdivisions: 1 },
        material: Material {
            diffuse,
            emission,
            ..Material::default()
        },
        ..Object::default()
    }
}

fn solve(scene: &Scene) -> Result<Solver, RadiosityError> {
    let names: Vec<String> = scene.objects.iter().map(|o| o.name.clone()).collect();
    Solver::new(Arc::new(PatchMesh::from_scene(scene)?), &names)
}

/// One sentence: no full stop inside it, none at the end, one line.
fn assert_one_sentence(message: &str) {
    assert!(
        !message.contains(". ") && !message.ends_with('.'),
        "{message}"
    );
    assert!(!message.contains('\n'), "{message}");
}

#[test]
fn a_scene_without_an_emitter_says_so() {
    let scene = scene_of(vec![lit_plane("floor", Vec3::splat(0.5), Vec3::ZERO)]);
    let message = solve(&scene).err().expect("refused").to_string();
    assert!(
        message.contains("nothing in the scene emits light"),
        "{message}"
    );
    assert!(message.contains("emission"), "names the fix: {message}");
    assert_one_sentence(&message);
}

#[test]
fn a_scene_without_patches_says_so() {
    let message = solve(&scene_of(Vec::new()))
        .err()
        .expect("refused")
        .to_string();
    assert!(message.contains("no patches"), "{message}");
    assert_one_sentence(&message);
}

/// The count is the whole scene's, not where counting passed the limit.
#[test]
fn too_many_patches_says_how_many_and_the_limit() {
    let cube = |subdivisions, patch_subdivision| Object {
        mesh: MeshKind::Cube { subdivisions },
        patch_subdivision,
        ..lit_plane("cube", Vec3::splat(0.5), Vec3::ONE)
    };
    let scene = scene_of(vec![cube(64, 2), cube(64, 1), cube(1, 1)]);
    let message = solve(&scene).err().expect("refused").to_string();
    // 6 faces × 64² quads × 2² patches, then 6 × 64², then 6.
    let count = 6 * 64 * 64 * 4 + 6 * 64 * 64 + 6;
    assert!(
        message.contains(&format!("would have {count} patches")),
        "{message}"
    );
    assert!(message.contains(&MAX_PATCHES.to_string()), "{message}");
    assert!(
        message.contains("patch_subdivision"),
        "names the fix: {message}"
    );
    assert_one_sentence(&message);
}

#[test]
fn a_reflectance_of_one_says_which_object_and_why() {
    let scene = scene_of(vec![
        lit_plane("lamp", Vec3::splat(0.5), Vec3::ONE),
        lit_plane("mirror-white wall", Vec3::new(0.5, 1.0, 0.5), Vec3::ZERO),
    ]);
    let message = solve(&scene).err().expect("refused").to_string();
    // Numbered from 1: the second object.
    assert!(
        message.contains("object 2 (\"mirror-white wall\")"),
        "{message}"
    );
    assert!(message.contains("below 1"), "{message}");
    assert_one_sentence(&message);
}

/// Issue 22: a lamp scaled by 1e20 gave "NaN% of the emitted power unshot" (its area, 1e40, is
/// ∞ in f32, so emitted and unshot power were ∞ and their share ∞/∞), and walls of that scale
/// gave "nothing in the scene emits light" (a wall's zero emission × ∞ area is NaN, and the
/// NaN sum was taken for no emitter). Both now name the object that is too large; a file
/// cannot hold such a scale at all (`objects[i].transform.scale`, at most 1e6).
#[test]
fn an_object_too_large_for_f32_is_named() {
    let huge = |mut object: Object| {
        object.transform.scale = Vec3::new(1e20, 1.0, 1e20);
        object
    };
    let lamp = lit_plane("lamp", Vec3::splat(0.5), Vec3::ONE);
    let wall = lit_plane("wall", Vec3::splat(0.5), Vec3::ZERO);
    for (scene, named) in [
        (
            scene_of(vec![wall.clone(), huge(lamp.clone())]),
            "object 2 (\"lamp\")",
        ),
        (
            scene_of(vec![huge(wall.clone()), lamp.clone()]),
            "object 1 (\"wall\")",
        ),
    ] {
        let message = solve(&scene).err().expect("refused").to_string();
        assert!(
            message.starts_with(&format!("{named} is too large for radiosity"))
                && !message.contains("NaN"),
            "{message}"
        );
        assert_one_sentence(&message);
    }
    assert!(solve(&scene_of(vec![wall, lamp])).is_ok());
}
