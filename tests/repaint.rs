//! When the explorer asks for frames: an idle window (frame-time plot hidden, nothing moving,
//! nothing measured) asks for none, so it uses no CPU; a held camera key, the light's orbit
//! or the plot keep frames coming, and an unsaved edit asks for the one frame that autosaves
//! it. egui_kittest's `try_run` steps until no immediate repaint is requested and fails,
//! naming the causes, when repaints go on past its step limit. (`tests/window_xvfb.rs` counts
//! the same in the real window under Xvfb.)

mod common;

use egui_kittest::Harness;
use shadelab::app::{AppOptions, ShadelabApp};

/// Frames an idle window may take to settle: egui lays out new panels over a couple of
/// passes; anything that still asks for a frame after these is repainting for good.
const SETTLE_STEPS: u64 = 6;

fn idle_explorer() -> Harness<'static, ShadelabApp> {
    let builder = Harness::builder()
        .with_step_dt(1.0 / 60.0)
        .with_max_steps(SETTLE_STEPS)
        .wgpu();
    let options = AppOptions {
        reset: true,
        ..AppOptions::default()
    };
    common::explorer::explorer_on(builder, options)
}

fn settles(harness: &mut Harness<'_, ShadelabApp>) -> bool {
    harness.try_run().is_ok()
}

#[test]
fn an_idle_window_asks_for_no_frames() {
    let mut harness = idle_explorer();
    if let Err(e) = harness.try_run() {
        panic!("the idle explorer keeps repainting: {e}");
    }
}

#[test]
fn a_held_camera_key_keeps_frames_coming_until_it_is_released() {
    let mut harness = idle_explorer();
    assert!(settles(&mut harness), "idle at first");
    harness.hover_at(egui::pos2(800.0, 350.0));
    harness.key_down(egui::Key::W);
    assert!(
        !settles(&mut harness),
        "a held W must keep the camera flying"
    );
    harness.key_up(egui::Key::W);
    assert!(
        settles(&mut harness),
        "released, the window goes idle again"
    );
}

#[test]
fn the_plot_and_the_orbiting_light_keep_frames_coming() {
    let mut harness = idle_explorer();
    assert!(settles(&mut harness), "idle at first");
    harness.state_mut().state.show_plot = true;
    assert!(!settles(&mut harness), "the plot shows the last seconds");
    harness.state_mut().state.show_plot = false;
    assert!(settles(&mut harness), "the plot hidden again, idle again");
    harness.state_mut().state.orbit_light = true;
    assert!(
        !settles(&mut harness),
        "an orbiting light moves every frame"
    );
    harness.state_mut().state.orbit_light = false;
    assert!(settles(&mut harness), "the orbit stopped, idle again");
}

#[test]
fn an_unsaved_edit_asks_for_one_frame_when_the_autosave_is_due() {
    let data = std::env::temp_dir().join(format!("shadelab-repaint-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    let options = AppOptions {
        reset: true,
        data_dir: Some(data.clone()),
        ..AppOptions::default()
    };
    let builder = Harness::builder()
        .with_step_dt(0.5)
        .with_max_steps(SETTLE_STEPS)
        .wgpu();
    let mut harness = common::explorer::explorer_on(builder, options);
    // A fresh data directory holds no scene yet: the first autosave comes after the delay.
    harness.run_steps(8);
    assert!(data.join("autosave.ron").exists(), "the first autosave");
    assert!(settles(&mut harness), "idle once saved");
    let delay = |h: &Harness<'_, ShadelabApp>| {
        h.output().viewport_output[&egui::ViewportId::ROOT].repaint_delay
    };
    assert_eq!(
        delay(&harness),
        std::time::Duration::MAX,
        "nothing to wait for"
    );
    harness.state_mut().state.scene.objects[0]
        .material
        .shininess = 77.0;
    // The edit: the window settles (no stream of frames) but asks for the frame that saves.
    assert!(
        settles(&mut harness),
        "an edit alone starts no stream of frames"
    );
    let wait = delay(&harness);
    assert!(
        wait > std::time::Duration::ZERO && wait <= shadelab::app::autosave::DELAY,
        "the autosave's frame is asked for in {wait:?}"
    );
    let _ = std::fs::remove_dir_all(&data);
}
