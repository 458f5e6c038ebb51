//! The Shadows and Ambient occlusion sections, the per-light and per-object switches, the new
//! term views and the Shadow map window, driven through the real window with egui_kittest; and
//! a still scene's shadow maps reading "skipped" in the frame-time plot and the status bar.

mod common;

use common::explorer::{explorer, show_section};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shadelab::app::ShadelabApp;
use shadelab::scene::{
    AoResolution, AoTarget, AoTechnique, PcfKernel, ShadowCull, ShadowTechnique, TermView,
};

/// The explorer, tall enough that its sections fit, on the Lighting tab with the Shadows and
/// Ambient occlusion sections opened.
fn opened() -> Harness<'static, ShadelabApp> {
    let mut harness = explorer();
    harness.set_size(egui::vec2(1200.0, 2600.0));
    harness.run_steps(2);
    show_section(&mut harness, "Shadows");
    for section in ["Shadows", "Ambient occlusion"] {
        harness.get_by_label(section).click();
        harness.run_steps(2);
    }
    harness
}

fn viewport_centre(harness: &Harness<'_, ShadelabApp>) -> egui::Pos2 {
    harness.state().viewport_rect().center()
}

#[test]
fn the_shadows_section_edits_the_scenes_shadow_settings() {
    let mut harness = opened();
    assert_eq!(
        harness.state().state.scene.settings.shadows.technique,
        ShadowTechnique::Off
    );
    harness.get_by_label("shadow maps").click();
    harness.run_steps(2);
    harness.get_by_label("5×5").click();
    harness.run_steps(2);
    harness.get_by_label("front").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "constant bias")
        .set_value_accesskit(0.02);
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "slope bias")
        .set_value_accesskit(0.0);
    harness.run_steps(2);
    harness.get_by_label("map resolution").click();
    harness.run_steps(2);
    harness.get_by_label("512 × 512").click();
    harness.run_steps(2);
    let shadows = &harness.state().state.scene.settings.shadows;
    assert_eq!(shadows.technique, ShadowTechnique::Map);
    assert_eq!(shadows.kernel, PcfKernel::Box5);
    assert_eq!(shadows.cull, ShadowCull::Front);
    assert!(
        (shadows.constant_bias - 0.02).abs() < 1e-6,
        "{}",
        shadows.constant_bias
    );
    assert_eq!(shadows.slope_bias, 0.0);
    assert_eq!(shadows.resolution, 512);
}

#[test]
fn a_shadow_edit_is_undone_like_any_other() {
    let mut harness = opened();
    harness.get_by_label("shadow maps").click();
    harness.run_steps(3);
    assert_eq!(
        harness.state().state.scene.settings.shadows.technique,
        ShadowTechnique::Map
    );
    let centre = viewport_centre(&harness);
    harness.hover_at(centre);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.settings.shadows.technique,
        ShadowTechnique::Off
    );
}

#[test]
fn the_ambient_occlusion_section_edits_the_scenes_ao_settings() {
    let mut harness = opened();
    harness.get_by_label("SSAO").click();
    harness.run_steps(2);
    harness.get_by_label("all terms (not physical)").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "samples")
        .set_value_accesskit(32.0);
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "intensity")
        .set_value_accesskit(0.5);
    harness.run_steps(2);
    assert_eq!(
        harness
            .state()
            .state
            .scene
            .settings
            .ambient_occlusion
            .resolution,
        AoResolution::Half,
        "SSAO starts at half resolution"
    );
    harness
        .get_by_role_and_label(Role::RadioButton, "full")
        .click();
    harness.run_steps(2);
    let ao = &harness.state().state.scene.settings.ambient_occlusion;
    assert_eq!(ao.resolution, AoResolution::Full);
    assert_eq!(ao.technique, AoTechnique::Ssao);
    assert_eq!(ao.applies_to, AoTarget::All);
    assert_eq!(ao.samples, 32);
    assert!((ao.intensity - 0.5).abs() < 1e-6, "{}", ao.intensity);
}

#[test]
fn the_light_and_object_switches_change_their_fields() {
    let mut harness = opened();
    let scene = &harness.state().state.scene;
    assert!(scene.lights[0].casts_shadows);
    assert!(scene.objects[0].casts_shadows && scene.objects[0].receives_shadows);
    harness.get_by_label("casts shadows").click();
    harness.run_steps(2);
    show_section(&mut harness, "Object");
    harness.get_by_label("receives").click();
    harness.run_steps(2);
    let scene = &harness.state().state.scene;
    assert!(!scene.lights[0].casts_shadows, "the light's switch");
    assert!(
        !scene.objects[0].receives_shadows,
        "the object's receives switch"
    );
    assert!(scene.objects[0].casts_shadows, "casts is its own switch");
    harness.get_by_label("casts").click();
    harness.run_steps(2);
    assert!(!harness.state().state.scene.objects[0].casts_shadows);
}

#[test]
fn the_term_view_chooser_offers_shadow_and_ao() {
    let mut harness = opened();
    show_section(&mut harness, "Shading model");
    harness.get_by_label("shadow").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.scene.settings.term, TermView::Shadow);
    harness.get_by_label("ao").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.scene.settings.term, TermView::Ao);
}

#[test]
fn the_tooltips_explain_acne_peter_panning_culling_and_what_ssao_misses() {
    let mut harness = opened();
    for (control, role, words) in [
        ("constant bias", Role::Slider, "shadow acne"),
        ("slope bias", Role::Slider, "peter-panning"),
        ("front", Role::RadioButton, "light leaks"),
        ("SSAO", Role::RadioButton, "off screen"),
        ("SSAO", Role::RadioButton, "halo"),
        ("half", Role::RadioButton, "a third of full's cost"),
        ("full", Role::RadioButton, "three times the"),
    ] {
        harness.get_by_role_and_label(role, control).hover();
        harness.run_steps(90);
        harness.get_by_label_contains(words);
        // Away, so the next tooltip is the next control's.
        harness.hover_at(egui::pos2(1190.0, 10.0));
        harness.run_steps(2);
    }
}

#[test]
fn the_shadow_map_window_says_honestly_what_it_can_show() {
    let mut harness = opened();
    harness.get_by_label("show shadow map").click();
    harness.run_steps(2);
    harness.get_by_label("Shadow map");
    harness.get_by_label_contains("Shadows are off");
    harness.get_by_label("shadow maps").click();
    harness.run_steps(2);
    harness.get_by_label_contains("cube map, six faces");
    // The legend names the distances black and white stand for.
    harness.get_by_label_contains("units");
    harness.get_by_label("casts shadows").click();
    harness.run_steps(2);
    // Said both in the window and in the Shadows section.
    assert_eq!(
        harness
            .get_all_by_label_contains("No light casts shadows")
            .count(),
        2
    );
}

#[test]
fn the_help_explains_shadows_and_ambient_occlusion() {
    let mut harness = explorer();
    harness.set_size(egui::vec2(1200.0, 1400.0));
    harness.run_steps(2);
    harness.get_by_label("help").click();
    harness.run_steps(2);
    harness.get_by_label_contains("peter-panning");
    harness.get_by_label_contains("hidden behind the first surface");
}

/// Shadow maps on and nothing moving: after the frame that drew them, the viewport's frames
/// skip the depth passes, and the plot and the status bar say so rather than showing a pass
/// of no cost (issue 25).
#[test]
fn a_still_scene_s_shadow_maps_read_skipped_in_the_plot_and_status_bar() {
    let mut harness = common::explorer::measuring_explorer();
    let timestamps = harness
        .state()
        .device()
        .is_some_and(|d| d.features().contains(wgpu::Features::TIMESTAMP_QUERY));
    if !timestamps {
        eprintln!("skipped: this adapter has no timestamp queries");
        return;
    }
    harness.state_mut().state.scene.settings.shadows.technique = ShadowTechnique::Map;
    let skipped = |h: &Harness<'_, ShadelabApp>| h.state().history().span_skipped("shadow");
    for _ in 0..30 {
        harness.step();
        harness.render().expect("render");
        if skipped(&harness).is_some() {
            break;
        }
    }
    assert_eq!(skipped(&harness), Some("nothing moved"));
    let history = harness.state().history();
    assert!(
        history.samples().any(|s| s.gpu.get("shadow").is_some()),
        "the first frame drew the maps, timed"
    );
    let latest = history.latest_measured().expect("a measured frame");
    assert_eq!(latest.gpu.get("shadow"), None, "no time for a skipped pass");
    harness.state_mut().state.show_plot = true;
    harness.step();
    harness.render().expect("render");
    harness.get_by_label("skipped (nothing moved)");
    harness.get_by_label_contains("(shadow skipped)");
}
