//! The Tone section (Lighting tab), driven through the real window with egui_kittest: the
//! operator combo, the exposure slider and Reinhard's white point change the scene's tone
//! settings, the header names the choice, and an edit is undone like any other.

mod common;

use common::explorer::{explorer, show_section};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shadelab::app::ShadelabApp;
use shadelab::scene::{ToneOperator, ToneSettings};

/// The explorer, tall enough for the Lighting tab, with the Tone section opened.
fn opened() -> Harness<'static, ShadelabApp> {
    let mut harness = explorer();
    harness.set_size(egui::vec2(1200.0, 2600.0));
    harness.run_steps(2);
    show_section(&mut harness, "Tone: clip, +0.0 EV");
    harness.get_by_label("Tone: clip, +0.0 EV").click();
    harness.run_steps(2);
    harness
}

fn tone(harness: &Harness<'_, ShadelabApp>) -> ToneSettings {
    harness.state().state.scene.settings.tone
}

fn choose(harness: &mut Harness<'_, ShadelabApp>, operator: ToneOperator) {
    harness.get_by_label("operator").click();
    harness.run_steps(2);
    harness.get_by_label(operator.label()).click();
    harness.run_steps(2);
}

#[test]
fn the_tone_section_edits_the_scenes_tone_settings() {
    let mut harness = opened();
    assert_eq!(tone(&harness), ToneSettings::default());
    // Only Reinhard has a white point.
    assert!(
        harness
            .query_by_role_and_label(Role::Slider, "white point")
            .is_none()
    );
    choose(&mut harness, ToneOperator::Agx);
    assert_eq!(tone(&harness).operator, ToneOperator::Agx);
    harness
        .get_by_role_and_label(Role::Slider, "exposure")
        .set_value_accesskit(2.5);
    harness.run_steps(2);
    assert!(
        (tone(&harness).exposure_ev - 2.5).abs() < 1e-6,
        "{}",
        tone(&harness).exposure_ev
    );
    // The header says what is chosen, and the formula below the combo is the operator's.
    assert!(harness.query_by_label("Tone: AgX, +2.5 EV").is_some());
    assert!(
        harness
            .query_by_label(ToneOperator::Agx.formula())
            .is_some()
    );

    choose(&mut harness, ToneOperator::Reinhard);
    harness
        .get_by_role_and_label(Role::Slider, "white point")
        .set_value_accesskit(8.0);
    harness.run_steps(2);
    let t = tone(&harness);
    assert_eq!(t.operator, ToneOperator::Reinhard);
    assert!((t.white_point - 8.0).abs() < 1e-4, "{}", t.white_point);
    assert!((t.exposure_ev - 2.5).abs() < 1e-6, "{}", t.exposure_ev);
}

#[test]
fn a_tone_edit_is_undone_like_any_other() {
    let mut harness = opened();
    choose(&mut harness, ToneOperator::PbrNeutral);
    harness.run_steps(2);
    assert_eq!(tone(&harness).operator, ToneOperator::PbrNeutral);
    let centre = harness.state().viewport_rect().center();
    harness.hover_at(centre);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(tone(&harness).operator, ToneOperator::Clip);
}
