//! Scene files: the shipped examples load, save and load back unchanged, and render; bad files
//! and bad values are refused with a message naming the place, and never reach the app's scene.

use crate::common;

use std::path::{Path, PathBuf};

use glam::{Vec2, Vec3};
use shadelab::app::documents;
use shadelab::app::state::AppState;
use shadelab::scene::{
    MeshKind, Object, Scene, Transform, load_scene_file, parse_scene, pick_object, save_scene_file,
};

fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes")
}

fn examples() -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(assets())
        .expect("assets/scenes")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    paths.sort();
    paths
}

fn out_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/test-output")
        .join(name);
    std::fs::create_dir_all(&dir).expect("output dir");
    dir
}

#[test]
fn every_example_scene_loads_and_round_trips() {
    let examples = examples();
    assert!(
        examples.len() >= 4,
        "expected the four example scenes, found {examples:?}"
    );
    let dir = out_dir("round_trip");
    for path in examples {
        let scene = load_scene_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let copy = dir.join(path.file_name().expect("file name"));
        save_scene_file(&copy, &scene).expect("save");
        let back = load_scene_file(&copy).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            back,
            scene,
            "{} changed in a save/load round trip",
            path.display()
        );
    }
}

#[test]
fn thesis_file_is_the_default_scene() {
    let scene = load_scene_file(&assets().join("thesis.ron")).expect("thesis.ron");
    assert_eq!(scene, Scene::default());
}

#[test]
fn every_example_scene_renders() {
    let mut renderer = common::renderer();
    for path in examples() {
        let scene = load_scene_file(&path).expect("loads");
        let image = common::render(&mut renderer, &scene, scene.settings.model, 160, 90);
        let background = *image.get_pixel(0, 0);
        let drawn = image.pixels().filter(|p| **p != background).count();
        assert!(
            drawn > 160 * 90 / 50,
            "{} renders almost nothing ({drawn} pixels)",
            path.display()
        );
    }
}

/// Each bad file: the error names the file and the place (line:column or field).
#[test]
fn malformed_and_out_of_range_files_are_refused_with_the_place() {
    let cases: [(&str, &[&str]); 11] = [
        (
            "(version: 1, objects: [ (name: \"a\", mesh: cube(subdivisions: 1) ]",
            &["bad.ron:1:"],
        ),
        (
            "(version: 1,\n objects: [\n  (mesh: blob(size: 3)),\n ])",
            &["bad.ron:3:", "blob"],
        ),
        (
            "(version: 1, objects: [(material: (shininess: -3.0))])",
            &["objects[0].material.shininess"],
        ),
        (
            "(version: 1, objects: [(transform: (scale: (0.0, 1.0, 1.0)))])",
            &["objects[0].transform"],
        ),
        (
            "(version: 1, camera: (near: 5.0, far: 1.0))",
            &["camera.near/far"],
        ),
        ("(version: 5)", &["version", "is 5"]),
        (
            "(version: 1, lights: [(), (), (), (), (), (), (), (), ()])",
            &["lights", "at most 8"],
        ),
        (
            "(version: 1, objects: [(material: (diffuse: (0.5, -0.1, 0.5)))])",
            &["objects[0].material.diffuse"],
        ),
        (
            "(version: 1, objects: [(material: (ambient: (NaN, 0.0, 0.0)))])",
            &["objects[0].material.ambient"],
        ),
        (
            "(version: 1, lights: [(position: (inf, 0.0, 0.0))])",
            &["lights[0].position"],
        ),
        (
            "(version: 1, objects: [(mesh: obj(path: \"/no/such/model.obj\"))])",
            &["objects[0].mesh", "/no/such/model.obj"],
        ),
    ];
    for (text, expected) in cases {
        let err = parse_scene(text, Path::new("bad.ron"))
            .expect_err(text)
            .to_string();
        for e in expected {
            assert!(err.contains(e), "{text}: '{e}' missing from: {err}");
        }
    }
}

#[test]
fn a_file_that_is_not_an_obj_is_refused_when_the_scene_loads() {
    let dir = out_dir("not_obj");
    let fake = dir.join("fake.obj");
    std::fs::write(&fake, [0x89u8, b'P', b'N', b'G', 0, 1, 2, 3, 255, 254]).expect("write");
    let text = format!(
        "(version: 1, objects: [(mesh: obj(path: {:?}))])",
        fake.display().to_string()
    );
    let err = parse_scene(&text, Path::new("s.ron"))
        .expect_err("must fail")
        .to_string();
    assert!(
        err.contains("objects[0].mesh") && err.contains("fake.obj"),
        "{err}"
    );
}

#[test]
fn a_bad_file_leaves_the_current_scene_untouched() {
    let dir = out_dir("bad_files");
    let bad = dir.join("broken.ron");
    std::fs::write(
        &bad,
        "(version: 1, objects: [ (mesh: cube(subdivisions: -1)) ])",
    )
    .expect("write");
    let mut state = AppState::default();
    state.scene.objects[0].material.shininess = 77.0;
    let before = state.clone();
    let message = documents::open(&mut state, &bad, |_| Ok(())).expect_err("must fail");
    assert!(message.contains("broken.ron"), "{message}");
    assert_eq!(state, before);
    let missing =
        documents::open(&mut state, &dir.join("nope.ron"), |_| Ok(())).expect_err("must fail");
    assert!(missing.contains("nope.ron"), "{missing}");
    assert_eq!(state, before);
}

#[test]
fn picking_the_pixel_at_an_objects_centre_selects_it() {
    let mut scene = Scene::default();
    scene.objects.push(Object {
        name: "right".into(),
        mesh: MeshKind::Sphere {
            segments: 24,
            rings: 12,
        },
        transform: Transform {
            translation: Vec3::new(1.5, 0.0, 0.0),
            ..Transform::default()
        },
        ..Object::default()
    });
    let aspect = 16.0 / 9.0;
    for (index, object) in scene.objects.iter().enumerate() {
        let clip = scene.camera.view_projection(aspect) * object.transform.translation.extend(1.0);
        let ndc = Vec2::new(clip.x / clip.w, clip.y / clip.w);
        assert_eq!(
            pick_object(&scene, aspect, ndc),
            Some(index),
            "{}",
            object.name
        );
    }
    assert_eq!(pick_object(&scene, aspect, Vec2::new(-0.99, 0.99)), None);
}
