//! The side panel's rough edges (issue 14, items 10 and 11): a shininess slider with room for
//! fine control, and a Light section that shows only what the light has; the Split view
//! section's defaults, divider note and heat-map legend (issue 23, item 15).

mod common;

use common::explorer::{explorer, open_split_view, show_section, show_tab};
use egui::accesskit::Role;
use egui_kittest::kittest::{NodeT, Queryable};
use shadelab::scene::{Light, LightKind, MAX_LIGHTS};
use shadelab::shading::ShadingModel;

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

/// Issue 23: turning the split view on shows A's model against its counterpart (here the
/// issue's Gouraud | Gouraud becomes Gouraud | Phong), not A against itself.
#[test]
fn the_split_view_starts_b_at_another_model_than_a() {
    let mut harness = explorer();
    {
        let state = &mut harness.state_mut().state;
        state.scene.settings.model = ShadingModel::Gouraud;
        state.split_view.second_model = ShadingModel::Gouraud;
    }
    harness.run_steps(2);
    open_split_view(&mut harness);
    assert_eq!(
        harness.state().state.split_view.second_model,
        ShadingModel::Phong
    );
    harness.get_by_label(&format!("A: {}", ShadingModel::Gouraud.label()));
}

/// Issue 23: on gouraud-vs-phong.ron the divider at the middle falls between the two spheres;
/// the section says so and moves it onto the selected sphere when asked.
#[test]
fn the_split_view_says_when_the_divider_misses_the_selection_and_centres_it() {
    let mut harness = explorer();
    // Tall enough that the Split view section is on screen to be clicked.
    harness.set_size(egui::vec2(1200.0, 2000.0));
    harness.state_mut().open_example("gouraud-vs-phong.ron");
    harness.run_steps(2);
    let name = harness.state().state.scene.objects[0].name.clone();
    harness.state_mut().state.selected_object = 0;
    open_split_view(&mut harness);
    harness.run_steps(1);
    let note = format!(
        "The divider does not cross {name}: each half shows other objects, not one object under \
         both models."
    );
    harness.get_by_label(&note);
    harness
        .get_by_label(&format!("centre the divider on {name}"))
        .click();
    harness.run_steps(3);
    let divider = harness.state().state.split_view.divider;
    assert!(
        divider < 0.5,
        "{name} is left of the middle: divider at {divider}"
    );
    assert!(
        harness.query_by_label(&note).is_none(),
        "the divider crosses {name} now"
    );
}

/// Issue 23: the difference view's heat map has a legend with its scale, which follows the
/// gain: at gain 4 white stands for 255 / 4 ≈ 63.8 and more.
#[test]
fn the_difference_view_has_a_legend_with_its_scale() {
    let mut harness = explorer();
    harness.state_mut().state.split_view.gain = 4.0;
    show_section(&mut harness, "Split view");
    harness.get_by_label("Split view").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::RadioButton, "difference")
        .click();
    harness.run_steps(2);
    harness.get_by_label("black 0 · red 21.2 · yellow 42.5 · white ≥ 63.8 (of 255)");
    harness.state_mut().state.split_view.gain = 1.0;
    harness.run_steps(2);
    harness.get_by_label("black 0 · red 85.0 · yellow 170.0 · white ≥ 255.0 (of 255)");
}
