//! The File menu's scenes (issue 14, items 9 and 16): New says how to get the old scene back,
//! and Examples opens the scenes of `assets/scenes/` one click away, untitled.

mod common;

use common::explorer::explorer;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shadelab::app::ShadelabApp;

fn file_menu(harness: &mut Harness<'_, ShadelabApp>) {
    harness.get_by_label("File").click();
    harness.run_steps(2);
}

#[test]
fn new_scene_says_ctrl_z_brings_the_old_one_back_and_it_does() {
    let mut harness = explorer();
    harness.state_mut().state.scene.objects[0]
        .material
        .shininess = 99.0;
    harness.run_steps(2);
    file_menu(&mut harness);
    harness.get_by_label("New (the thesis scene)").click();
    harness.run_steps(2);
    let shininess = harness.state().state.scene.objects[0].material.shininess;
    assert_ne!(shininess, 99.0, "New kept the scene");
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(status.contains("Ctrl+Z brings back"), "status: {status}");
    harness.hover_at(harness.state().viewport_rect().center());
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.objects[0].material.shininess,
        99.0
    );
}

#[test]
fn every_example_is_in_file_examples_and_opens_untitled() {
    let mut harness = explorer();
    file_menu(&mut harness);
    harness.get_by_label("Examples").click();
    harness.run_steps(2);
    for (name, _, _) in shadelab::app::examples::EXAMPLES {
        harness.get_by_label(name);
    }
    harness.get_by_label("three-lights.ron").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.scene.lights.len(), 3);
    assert_eq!(harness.state().state.current_file, None);
    assert_eq!(harness.state().window_title(), "untitled — shadelab");
}
