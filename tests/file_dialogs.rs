//! Open and Save where the desktop has no file dialog (issue 14, item 2): shadelab's in-app
//! dialog takes over (a path field that Tab completes, the folder's listing, the recent files),
//! a failed save is never silent, and the window's title names the file and marks unsaved
//! changes.

mod common;

use common::explorer::{explorer_with, type_path};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shadelab::app::file_dialog::DialogKind;
use shadelab::app::{AppOptions, ShadelabApp};

fn app() -> Harness<'static, ShadelabApp> {
    explorer_with(AppOptions {
        reset: true,
        file_dialogs: DialogKind::InApp,
        ..AppOptions::default()
    })
}

fn menu(harness: &mut Harness<'_, ShadelabApp>, entry: &str) {
    harness.get_by_label("File").click();
    harness.run_steps(2);
    harness.get_by_label(entry).click();
    harness.run_steps(2);
}

#[test]
fn save_as_completes_the_path_with_tab_lists_the_folder_and_saves() {
    let dir = common::fresh_output_dir("file_dialogs/save_as");
    std::fs::create_dir_all(dir.join("scenes")).expect("dir");
    std::fs::write(dir.join("old.ron"), "").expect("file");
    let mut harness = app();
    assert_eq!(harness.state().window_title(), "untitled — shadelab");
    harness.state_mut().state.scene.objects[0]
        .material
        .shininess = 50.0;
    harness.run_steps(1);
    assert_eq!(harness.state().window_title(), "untitled * — shadelab");

    menu(&mut harness, "Save As…");
    harness.get_by_label("Save scene as");
    // The folder's listing: its sub-folder and its scene file.
    type_path(&mut harness, &format!("{}/", dir.display()));
    harness.get_by_label("scenes/");
    harness.get_by_label("old.ron");
    // Tab completes "sc" to the one folder it starts, with its slash.
    type_path(&mut harness, &format!("{}/sc", dir.display()));
    harness.key_press(egui::Key::Tab);
    harness.run_steps(2);
    let completed = harness
        .get_by_role_and_label(Role::TextInput, "path")
        .value()
        .unwrap_or_default();
    assert_eq!(completed, format!("{}/scenes/", dir.display()));
    // No name yet: the dialog says so and stays.
    harness.get_by_label("Save").click();
    harness.run_steps(2);
    harness.get_by_label_contains("type a file name");

    let file = dir.join("scenes/mine.ron");
    type_path(&mut harness, &format!("{}/scenes/mine", dir.display()));
    harness.get_by_label("Save").click();
    harness.run_steps(2);
    assert!(file.is_file(), "nothing saved at {}", file.display());
    assert!(
        harness.query_by_label("Save scene as").is_none(),
        "the dialog stayed"
    );
    assert_eq!(harness.state().window_title(), "mine.ron — shadelab");
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert_eq!(status, format!("saved {}", file.display()));
}

#[test]
fn open_offers_the_recent_files_and_names_a_missing_one() {
    let dir = common::fresh_output_dir("file_dialogs/open");
    let file = dir.join("recent.ron");
    let mut harness = app();
    harness.state_mut().save_to(&file);
    harness.state_mut().state.scene.objects[0]
        .material
        .shininess = 77.0;
    harness.run_steps(1);
    assert_eq!(harness.state().window_title(), "recent.ron * — shadelab");

    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::O);
    harness.run_steps(2);
    harness.get_by_label("Open scene");
    type_path(&mut harness, &format!("{}/missing.ron", dir.display()));
    harness.get_by_label("Open").click();
    harness.run_steps(2);
    harness.get_by_label(&format!("{}/missing.ron: no such file", dir.display()));
    // The recent file is one click away; Open takes it.
    harness.get_by_label(&file.display().to_string()).click();
    harness.run_steps(2);
    harness.get_by_label("Open").click();
    harness.run_steps(2);
    assert_ne!(
        harness.state().state.scene.objects[0].material.shininess,
        77.0
    );
    assert_eq!(harness.state().window_title(), "recent.ron — shadelab");
}

#[test]
fn a_save_that_fails_says_why_in_the_window() {
    let mut harness = app();
    let unwritable = std::path::Path::new("/proc/shadelab-cannot-write-here.ron");
    harness.state_mut().save_to(unwritable);
    harness.run_steps(2);
    harness.get_by_label("Something went wrong");
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(
        status.contains("cannot save /proc/shadelab-cannot-write-here.ron"),
        "status: {status}"
    );
    assert_eq!(harness.state().window_title(), "untitled — shadelab");
}

#[test]
fn add_object_obj_file_goes_through_the_same_dialog_and_adds_the_mesh() {
    let dir = common::fresh_output_dir("file_dialogs/obj");
    let file = dir.join("tri.obj");
    std::fs::write(&file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").expect("obj");
    let mut harness = app();
    let before = harness.state().state.scene.objects.len();
    harness.get_by_label("add object").click();
    harness.run_steps(2);
    harness.get_by_label("OBJ file…").click();
    harness.run_steps(2);
    // Where no desktop dialog opens, the in-app one does: never nothing.
    harness.get_by_label("Add an OBJ mesh");
    type_path(&mut harness, &file.display().to_string());
    harness.get_by_label("Add").click();
    harness.run_steps(2);
    let objects = &harness.state().state.scene.objects;
    assert_eq!(objects.len(), before + 1, "the OBJ was not added");
    assert!(
        matches!(&objects[before].mesh, shadelab::scene::MeshKind::Obj { path, .. } if *path == file)
    );
}
