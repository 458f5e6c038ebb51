//! Opening a scene, however it is asked for (issue 23, items 3 and 13): `--scene FILE` opens
//! FILE as File › Open does, and the status bar says what was opened.

mod common;

use std::path::Path;

use common::explorer::{explorer_with, type_path};
use egui_kittest::kittest::Queryable;
use shadelab::app::AppOptions;
use shadelab::app::file_dialog::DialogKind;
use shadelab::scene::{load_scene_file, read_scene_file};

fn example(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenes")
        .join(name)
}

#[test]
fn a_scene_given_at_start_opens_as_its_file_unmodified_and_ctrl_s_saves_there() {
    let dir = common::fresh_output_dir("opening_scenes/at_start");
    let file = dir.join("shadows.ron");
    std::fs::copy(example("shadows.ron"), &file).expect("copy the example");
    let (in_file, _) = read_scene_file(&file).expect("the example reads");

    let mut options = AppOptions {
        reset: true,
        ..AppOptions::default()
    };
    options.open_scene_file(&file).expect("opens");
    let mut harness = explorer_with(options);
    harness.run_steps(5);
    assert_eq!(harness.state().window_title(), "shadows.ron — shadelab");
    assert_eq!(harness.state().state.scene, in_file);
    assert_eq!(
        harness.state().state.current_file.as_deref(),
        Some(file.as_path())
    );
    assert_eq!(harness.state().state.recent_files.first(), Some(&file));

    // An edit, then Ctrl+S: written to the file without asking where.
    harness.state_mut().state.scene.objects[0]
        .material
        .shininess = 42.0;
    harness.run_steps(1);
    assert_eq!(harness.state().window_title(), "shadows.ron * — shadelab");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    harness.run_steps(2);
    assert!(
        harness.query_by_label("Save scene as").is_none(),
        "Save asked where"
    );
    let saved = load_scene_file(&file).expect("saved");
    assert_eq!(saved.objects[0].material.shininess, 42.0);
    assert_eq!(harness.state().window_title(), "shadows.ron — shadelab");
}

#[test]
fn a_relative_scene_path_is_kept_absolute() {
    let mut options = AppOptions::default();
    options
        .open_scene_file(Path::new("assets/scenes/cornell-box.ron"))
        .expect("opens from the repository root");
    let (path, _) = options.scene_file.expect("a file");
    assert!(path.is_absolute(), "{}", path.display());
    assert_eq!(path, example("cornell-box.ron"));
}

#[test]
fn the_status_bar_says_which_file_ctrl_o_opened() {
    let mut harness = explorer_with(AppOptions {
        reset: true,
        file_dialogs: DialogKind::InApp,
        ..AppOptions::default()
    });
    harness.state_mut().new_scene();
    harness.run_steps(1);
    assert!(
        harness
            .state()
            .status()
            .unwrap_or_default()
            .starts_with("New scene")
    );

    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::O);
    harness.run_steps(2);
    let file = example("shadows.ron");
    type_path(&mut harness, &file.display().to_string());
    harness.get_by_label("Open").click();
    harness.run_steps(2);
    assert_eq!(harness.state().window_title(), "shadows.ron — shadelab");
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(
        status.starts_with(&format!("Opened {}", file.display())),
        "status: {status}"
    );
}
