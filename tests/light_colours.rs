//! Light colours as the file has them (issue 23, items 1 and 13): a lamp brighter than white
//! is shown and kept, and edited as a colour times an intensity; a new light starts modest.

mod common;

use std::path::PathBuf;

use common::explorer::{explorer, show_tab};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use glam::Vec3;
use shadelab::app::ShadelabApp;
use shadelab::app::state::Focus;
use shadelab::scene::read_scene_file;

fn cornell_box() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/cornell-box.ron")
}

/// The number a field holds.
fn field(harness: &Harness<'_, ShadelabApp>, name: &str) -> f32 {
    harness
        .get_by_role_and_label(Role::SpinButton, name)
        .accesskit_node()
        .numeric_value()
        .unwrap_or_else(|| panic!("{name} has no value")) as f32
}

/// What the light section's "diffuse Ld" fields show, multiplied out.
fn shown_diffuse(harness: &Harness<'_, ShadelabApp>) -> Vec3 {
    let colour = Vec3::new(
        field(harness, "diffuse Ld R"),
        field(harness, "diffuse Ld G"),
        field(harness, "diffuse Ld B"),
    );
    colour * field(harness, "diffuse Ld intensity")
}

fn diffuse(harness: &Harness<'_, ShadelabApp>) -> Vec3 {
    harness.state().state.scene.lights[0].diffuse
}

/// The Cornell box open, its lamp selected, the window tall enough to show its section.
fn cornell_box_lamp() -> Harness<'static, ShadelabApp> {
    let mut harness = explorer();
    harness.set_size(egui::Vec2::new(1200.0, 1600.0));
    harness.state_mut().open(&cornell_box());
    let state = &mut harness.state_mut().state;
    state.selected_light = 0;
    state.focus = Focus::Light;
    harness.run_steps(10);
    show_tab(&mut harness, "Lighting");
    harness
}

#[test]
fn a_lamp_brighter_than_white_is_shown_as_the_file_has_it_and_the_scene_stays_unmodified() {
    let harness = cornell_box_lamp();
    let (from_file, _) = read_scene_file(&cornell_box()).expect("the example reads");
    let in_file = Vec3::new(7.39, 5.21, 1.74);
    assert_eq!(from_file.lights[0].diffuse, in_file, "the file changed");
    let shown = shown_diffuse(&harness);
    assert!(
        (shown - in_file).abs().max_element() < 1e-3,
        "the fields show {shown}, the file holds {in_file}"
    );
    // Each colour field is within 0..1; the intensity carries the brightness.
    assert_eq!(field(&harness, "diffuse Ld R"), 1.0);
    assert!((field(&harness, "diffuse Ld intensity") - 7.39).abs() < 1e-6);
    assert_eq!(
        harness.state().state.scene,
        from_file,
        "showing it edited it"
    );
    assert_eq!(harness.state().window_title(), "cornell-box.ron — shadelab");
}

#[test]
fn editing_a_bright_lamp_keeps_it_above_one() {
    let mut harness = cornell_box_lamp();
    harness
        .get_by_role_and_label(Role::SpinButton, "diffuse Ld intensity")
        .set_value_accesskit(10.0);
    harness.run_steps(2);
    let edited = diffuse(&harness);
    assert!((edited.x - 10.0).abs() < 1e-4, "{edited}");
    assert!((edited.y - 10.0 * 5.21 / 7.39).abs() < 1e-4, "{edited}");
    assert!((edited.z - 10.0 * 1.74 / 7.39).abs() < 1e-4, "{edited}");
    assert_eq!(
        harness.state().window_title(),
        "cornell-box.ron * — shadelab"
    );

    // A colour field changes its channel only, at the same intensity.
    harness
        .get_by_role_and_label(Role::SpinButton, "diffuse Ld G")
        .set_value_accesskit(0.5);
    harness.run_steps(2);
    let edited = diffuse(&harness);
    assert!((edited.x - 10.0).abs() < 1e-4, "{edited}");
    assert!((edited.y - 5.0).abs() < 1e-4, "{edited}");
    assert_eq!(
        field(&harness, "diffuse Ld G"),
        0.5,
        "the field moved under the edit"
    );
}

#[test]
fn a_lamp_turned_down_to_zero_comes_back_in_its_colour() {
    let mut harness = cornell_box_lamp();
    harness
        .get_by_role_and_label(Role::SpinButton, "diffuse Ld intensity")
        .set_value_accesskit(0.0);
    harness.run_steps(2);
    assert_eq!(diffuse(&harness), Vec3::ZERO);
    assert!((field(&harness, "diffuse Ld B") - 1.74 / 7.39).abs() < 1e-4);
    harness
        .get_by_role_and_label(Role::SpinButton, "diffuse Ld intensity")
        .set_value_accesskit(2.0);
    harness.run_steps(2);
    let back = diffuse(&harness);
    assert!(
        (back - Vec3::new(2.0, 2.0 * 5.21 / 7.39, 2.0 * 1.74 / 7.39))
            .abs()
            .max_element()
            < 1e-4,
        "{back}"
    );
}

#[test]
fn a_material_colour_above_one_in_a_file_is_kept() {
    let mut harness = explorer();
    harness.set_size(egui::Vec2::new(1200.0, 1600.0));
    let bright = Vec3::new(1.5, 0.25, 2.0);
    harness.state_mut().state.scene.objects[0].material.diffuse = bright;
    harness.run_steps(10);
    show_tab(&mut harness, "Selection");
    assert_eq!(field(&harness, "diffuse Kd R"), 1.5);
    assert_eq!(
        harness.state().state.scene.objects[0].material.diffuse,
        bright
    );
}

#[test]
fn a_new_light_starts_at_half_intensity_with_little_ambient() {
    let mut harness = explorer();
    harness.set_size(egui::Vec2::new(1200.0, 1600.0));
    harness.run_steps(2);
    harness.get_by_label("add light").click();
    harness.run_steps(2);
    let light = harness
        .state()
        .state
        .scene
        .lights
        .last()
        .expect("a new light")
        .clone();
    assert_eq!(light.diffuse, Vec3::splat(0.5));
    assert_eq!(light.specular, Vec3::splat(0.5));
    assert!(
        light.ambient.max_element() <= 0.1,
        "ambient {} lights every surface of the scene",
        light.ambient
    );
    // Selected, its section shows it as a white colour at intensity 0.5.
    show_tab(&mut harness, "Lighting");
    assert_eq!(field(&harness, "diffuse Ld R"), 1.0);
    assert_eq!(field(&harness, "diffuse Ld intensity"), 0.5);
}

#[test]
fn the_object_name_field_is_there_only_while_an_object_is_selected() {
    let mut harness = explorer();
    harness.get_by_label("add object").click();
    harness.run_steps(2);
    harness.get_by_label("teapot").click();
    harness.run_steps(2);
    let name = |h: &Harness<'_, ShadelabApp>| {
        h.query_by_role_and_label(Role::TextInput, "object name")
            .map(|field| field.value().unwrap_or_default())
    };
    assert_eq!(name(&harness).as_deref(), Some("teapot"));
    harness.get_by_label("light 1 · point").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.focus, Focus::Light);
    assert_eq!(
        name(&harness),
        None,
        "a light is selected, the teapot's name shows"
    );
    let cube = &harness.state().state.scene.objects[0];
    let row = format!("{} · {}", cube.name, cube.mesh.describe());
    harness.get_by_label(&row).click();
    harness.run_steps(2);
    assert_eq!(
        name(&harness),
        Some(harness.state().state.scene.objects[0].name.clone())
    );
}
