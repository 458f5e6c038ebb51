//! The Environment section (Lighting tab), driven through the real window with egui_kittest:
//! the source combo sets `settings.environment.source` (the procedural sky, a shipped HDRI, a
//! file through the dialog), intensity and rotation land in the scene and undo like any edit,
//! a broken file is refused with its name and leaves the setting alone, the environment
//! examples open with their environment, and a version-3 file is saved as version 4.

mod common;

use std::path::{Path, PathBuf};

use common::explorer::{explorer_with, show_section, type_path};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use shadelab::app::file_dialog::DialogKind;
use shadelab::app::{AppOptions, ShadelabApp};
use shadelab::scene::environment::{
    EnvironmentBackground, EnvironmentSettings, EnvironmentSource, ShippedEnvironment,
};

/// The explorer with the in-app file dialog, tall enough for the Lighting tab, with the
/// Environment section opened.
fn opened() -> Harness<'static, ShadelabApp> {
    let mut harness = explorer_with(AppOptions {
        reset: true,
        file_dialogs: DialogKind::InApp,
        ..AppOptions::default()
    });
    harness.set_size(egui::vec2(1200.0, 2600.0));
    harness.run_steps(2);
    show_section(&mut harness, "Environment: None");
    harness.get_by_label("Environment: None").click();
    harness.run_steps(2);
    harness
}

fn env(harness: &Harness<'_, ShadelabApp>) -> EnvironmentSettings {
    harness.state().state.scene.settings.environment.clone()
}

fn choose(harness: &mut Harness<'_, ShadelabApp>, entry: &str) {
    harness.get_by_label("source").click();
    harness.run_steps(2);
    harness.get_by_label(entry).click();
    harness.run_steps(2);
}

/// Lets the scene stand still past the undo history's settling time (1 s), so that the next
/// edit is undone back to here and not further.
fn settle(harness: &mut Harness<'_, ShadelabApp>) {
    harness.run_steps(75);
}

fn out_dir(name: &str) -> PathBuf {
    common::fresh_output_dir(&format!("environment_section/{name}"))
}

/// Chooses File… and takes `path` in the in-app dialog.
fn open_file(harness: &mut Harness<'_, ShadelabApp>, path: &Path) {
    choose(harness, "File…");
    harness.get_by_label("Open an environment");
    type_path(harness, &path.display().to_string());
    harness.get_by_label("Use").click();
    harness.run_steps(3);
}

#[test]
fn the_source_combo_sets_the_scenes_environment_and_the_section_says_which() {
    let mut harness = opened();
    assert_eq!(env(&harness), EnvironmentSettings::default());
    harness.get_by_label_contains("Active: none");
    // With no environment its controls are off.
    assert!(
        harness
            .get_by_role_and_label(Role::Slider, "rotation")
            .accesskit_node()
            .is_disabled()
    );

    choose(&mut harness, "Procedural sky");
    assert_eq!(env(&harness).source, EnvironmentSource::Sky);
    harness.get_by_label("Environment: Procedural sky");
    harness.get_by_label_contains("Active: the procedural sky");

    let labels = ["Studio", "Sunset", "Park", "Sky (photo)", "Lobby"];
    for (shipped, label) in ShippedEnvironment::ALL.into_iter().zip(labels) {
        choose(&mut harness, label);
        assert_eq!(env(&harness).source, EnvironmentSource::Shipped(shipped));
        harness.get_by_label(&format!("Environment: {label}"));
        harness.get_by_label_contains(&format!("{}.exr", shipped.name()));
    }

    choose(&mut harness, "None");
    assert_eq!(env(&harness), EnvironmentSettings::default());
}

#[test]
fn intensity_rotation_and_background_land_in_the_scene_and_undo_restores_them() {
    let mut harness = opened();
    choose(&mut harness, "Studio");
    settle(&mut harness);

    harness
        .get_by_role_and_label(Role::SpinButton, "intensity")
        .set_value_accesskit(4.5);
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "rotation")
        .set_value_accesskit(-90.0);
    harness.run_steps(2);
    // Blur is for an environment background only.
    assert!(
        harness
            .get_by_role_and_label(Role::Slider, "blur")
            .accesskit_node()
            .is_disabled()
    );
    harness
        .get_by_role_and_label(Role::RadioButton, "environment")
        .click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "blur")
        .set_value_accesskit(0.25);
    harness.run_steps(2);
    let e = env(&harness);
    assert_eq!(
        e.source,
        EnvironmentSource::Shipped(ShippedEnvironment::Studio)
    );
    assert!((e.intensity - 4.5).abs() < 1e-6, "{}", e.intensity);
    assert!((e.rotation_deg + 90.0).abs() < 1e-4, "{}", e.rotation_deg);
    assert_eq!(e.background, EnvironmentBackground::Environment);
    assert!(
        (e.background_blur - 0.25).abs() < 1e-6,
        "{}",
        e.background_blur
    );
    // Out of range is held at the range's ends, as a file would be refused past them.
    harness
        .get_by_role_and_label(Role::SpinButton, "intensity")
        .set_value_accesskit(5000.0);
    harness.run_steps(2);
    assert_eq!(env(&harness).intensity, 1000.0);

    let centre = harness.state().viewport_rect().center();
    harness.hover_at(centre);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    // Back to studio as chosen, before the edits.
    assert_eq!(
        env(&harness),
        EnvironmentSettings {
            source: EnvironmentSource::Shipped(ShippedEnvironment::Studio),
            ..EnvironmentSettings::default()
        }
    );
}

#[test]
fn a_broken_file_is_refused_with_its_name_and_a_good_one_is_used() {
    let dir = out_dir("files");
    let broken = dir.join("broken.hdr");
    std::fs::write(&broken, b"this is no image at all\n\x00\x01\x02junk").expect("write");
    let mut harness = opened();
    choose(&mut harness, "Park");
    let before = env(&harness);

    open_file(&mut harness, &broken);
    assert_eq!(env(&harness), before, "a broken file changed the setting");
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(
        status.contains("broken.hdr") && status.contains("neither a Radiance .hdr"),
        "status: {status}"
    );

    // A real one (8×4 RGBE texels) is taken, and named in the combo and the header.
    let good = dir.join("tiny.hdr");
    let pixels = vec![image::Rgb([0.5f32, 1.0, 2.0]); 8 * 4];
    let mut bytes = Vec::new();
    image::codecs::hdr::HdrEncoder::new(&mut bytes)
        .encode(&pixels, 8, 4)
        .expect("writes");
    std::fs::write(&good, bytes).expect("write");
    if harness.query_by_label("OK").is_some() {
        // The error's dialog, if the broken file left one open.
        harness.get_by_label("OK").click();
        harness.run_steps(2);
    }
    open_file(&mut harness, &good);
    assert_eq!(env(&harness).source, EnvironmentSource::File(good.clone()));
    harness.get_by_label("Environment: tiny.hdr");
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(
        status.contains("tiny.hdr") && status.contains("8×4"),
        "status: {status}"
    );
}

#[test]
fn the_environment_examples_open_with_their_environment() {
    let mut harness = opened();
    for (name, shipped) in [
        ("environment-spheres.ron", ShippedEnvironment::Studio),
        ("environment-lobby.ron", ShippedEnvironment::Lobby),
    ] {
        // Through File › Examples, as a user opens one.
        harness.get_by_label("File").click();
        harness.run_steps(2);
        harness.get_by_label("Examples").click();
        harness.run_steps(2);
        harness.get_by_label(name).click();
        harness.run_steps(3);
        assert_eq!(harness.state().window_title(), "untitled — shadelab");
        let e = env(&harness);
        assert_eq!(e.source, EnvironmentSource::Shipped(shipped), "{name}");
        assert_eq!(e.background, EnvironmentBackground::Environment, "{name}");
        assert_eq!(harness.state().state.scene.version, 4, "{name}");
    }
    // The spheres' roughness row: α = sqrt(2/(n+2)) from each shininess.
    harness.state_mut().open_example("environment-spheres.ron");
    harness.run_steps(2);
    let scene = &harness.state().state.scene;
    assert_eq!(scene.settings.model.name(), "cook-torrance");
    let alphas: Vec<f32> = scene
        .objects
        .iter()
        .map(|o| (2.0 / (o.material.shininess + 2.0)).sqrt())
        .collect();
    for (got, want) in alphas.iter().zip([0.1, 0.3, 0.6, 1.0]) {
        assert!((got - want).abs() < 1e-5, "{alphas:?}");
    }
    assert_eq!(alphas.len(), 4);
}

#[test]
fn a_version_3_file_opens_without_an_environment_and_saves_as_version_4() {
    let dir = out_dir("v3");
    let v3 = dir.join("old.ron");
    std::fs::write(
        &v3,
        "(version: 3, objects: [(name: \"box\")], settings: (tone: (exposure_ev: 1.0)))",
    )
    .expect("write");
    let mut harness = opened();
    harness.state_mut().open(&v3);
    harness.run_steps(2);
    let scene = harness.state().state.scene.clone();
    assert_eq!(scene.objects[0].name, "box");
    assert_eq!(scene.settings.environment, EnvironmentSettings::default());
    harness.get_by_label("Environment: None");
    let saved = dir.join("saved.ron");
    harness.state_mut().save_to(&saved);
    harness.run_steps(2);
    let text = std::fs::read_to_string(&saved).expect("saved");
    assert!(text.contains("version: 4"), "{text}");
    assert!(text.contains("environment:"), "{text}");
    let back = shadelab::scene::load_scene_file(&saved).expect("reads back");
    assert_eq!(back.settings, scene.settings);
    assert_eq!(back.version, 4);
}

/// With an environment on, the section's button switches the view to the split-sum vs Monte
/// Carlo reference difference (B the traced reference), and the Split view section names it.
#[test]
fn the_monte_carlo_button_opens_the_split_sum_vs_reference_difference() {
    use shadelab::app::split_view::{SecondSide, ViewMode};
    let mut harness = opened();
    assert!(
        harness
            .query_by_label("compare with the Monte Carlo reference")
            .is_none(),
        "no button without an environment"
    );
    choose(&mut harness, "Procedural sky");
    harness
        .get_by_label("compare with the Monte Carlo reference")
        .click();
    harness.run_steps(2);
    let split = &harness.state().state.split_view;
    assert_eq!(split.mode, ViewMode::Difference);
    assert_eq!(split.second_side, SecondSide::TracedReference);
    show_section(&mut harness, "Split view");
    harness.get_by_label("Split view").click();
    harness.run_steps(2);
    harness.get_by_label("difference: split-sum vs Monte Carlo reference");
}
