//! The side panel's rough edges (issue 14, items 10 and 11): a shininess slider with room for
//! fine control, and a Light section that shows only what the light has.

mod common;

use common::explorer::{explorer, show_section, show_tab};
use egui::accesskit::Role;
use egui_kittest::kittest::{NodeT, Queryable};
use shadelab::scene::{Light, LightKind, MAX_LIGHTS};

#[test]
fn the_shininess_slider_spans_the_panel() {
    let mut harness = explorer();
    show_section(&mut harness, "Material");
    let slider = harness.get_by_role_and_label(Role::Slider, "shininess n");
    assert!(
        slider.rect().width() > 180.0,
        "the slider is only {} points wide",
        slider.rect().width()
    );
}

#[test]
fn a_selected_directional_light_has_no_position_and_the_section_names_it() {
    let mut harness = explorer();
    harness.state_mut().state.scene.lights[0].kind = LightKind::Directional;
    harness.run_steps(2);
    harness.get_by_label("light 1 · directional").click();
    harness.run_steps(2);
    show_section(&mut harness, "Light 1 · directional");
    assert!(
        harness
            .query_by_role_and_label(Role::Slider, "position X")
            .is_none(),
        "a directional light shows position sliders"
    );
    // The object's sections make way while a lamp is selected.
    show_tab(&mut harness, "Selection");
    assert!(harness.query_by_label("Material").is_none());
    assert!(harness.query_by_label("Object").is_none());
    harness.get_by_label_contains("select an object");
}

#[test]
fn add_light_says_why_it_is_off_at_the_limit() {
    let mut harness = explorer();
    while harness.state().state.scene.lights.len() < MAX_LIGHTS {
        harness
            .state_mut()
            .state
            .scene
            .lights
            .push(Light::default());
    }
    harness.run_steps(2);
    harness.get_by_label("add light").hover();
    harness.run_steps(90);
    harness.get_by_label_contains(&format!("The scene has {MAX_LIGHTS} lights"));
}

#[test]
fn the_colour_swatch_edits_the_same_zero_to_one_numbers_as_its_fields() {
    let mut harness = explorer();
    let before = harness.state().state.scene.objects[0].material.diffuse;
    show_section(&mut harness, "Material");
    harness.get_by_label("diffuse Kd colour").click();
    harness.run_steps(2);
    harness.get_by_label("Display values, 0 to 1");
    let red = harness.get_by_role_and_label(Role::Slider, "R");
    // The slider holds the field's number, not a byte.
    let shown = red
        .accesskit_node()
        .numeric_value()
        .expect("a slider has a value");
    assert!(
        (shown - f64::from(before.x)).abs() < 1e-3,
        "slider {shown}, field {}",
        before.x
    );
    // No glyph the bundled fonts lack, and no 0–255 byte editor.
    for missing in ["📋", "U8"] {
        assert!(
            harness.query_by_label_contains(missing).is_none(),
            "{missing}"
        );
    }
    red.set_value_accesskit(f64::from(before.x) / 2.0);
    harness.run_steps(2);
    let after = harness.state().state.scene.objects[0].material.diffuse;
    assert!(
        after.x < before.x,
        "the slider edits Kd: {before} → {after}"
    );
    assert_eq!((after.y, after.z), (before.y, before.z));
}
