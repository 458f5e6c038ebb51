//! The side panel's rough edges (issue 14, items 10 and 11): a shininess slider with room for
//! fine control, and a Light section that shows only what the light has.

mod common;

use common::explorer::explorer;
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use shadelab::scene::{Light, LightKind, MAX_LIGHTS};

#[test]
fn the_shininess_slider_spans_the_panel() {
    let harness = explorer();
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
    harness.get_by_label("Light 1 · directional");
    assert!(
        harness
            .query_by_role_and_label(Role::Slider, "position X")
            .is_none(),
        "a directional light shows position sliders"
    );
    // The object's sections make way while a lamp is selected.
    assert!(harness.query_by_label("Material").is_none());
    assert!(harness.query_by_label("Object").is_none());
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
