//! The shipped scene files load, and the thesis file is the built-in default scene.

use std::path::Path;

use shadelab::scene::{Scene, load_scene_file};

fn assets() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes")
}

#[test]
fn every_example_scene_loads() {
    let mut count = 0;
    for entry in std::fs::read_dir(assets()).expect("assets/scenes") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "ron") {
            load_scene_file(&path).unwrap_or_else(|e| panic!("{e}"));
            count += 1;
        }
    }
    assert!(count >= 2, "only {count} example scenes");
}

#[test]
fn thesis_file_is_the_default_scene() {
    let scene = load_scene_file(&assets().join("thesis.ron")).expect("thesis.ron");
    assert_eq!(scene, Scene::default());
}
