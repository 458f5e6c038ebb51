//! The 3D view keeps its keys after a click in it (issue 14, item 1): a click or a drag in the
//! view once gave it egui's keyboard focus, which read as "typing", and WASD, the number keys,
//! O, R and scroll zoom stopped until Esc.

mod common;

use common::explorer::{click_at, explorer};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use shadelab::app::camera_control::CameraMode;
use shadelab::shading::ShadingModel;

fn view_centre(harness: &egui_kittest::Harness<'_, shadelab::app::ShadelabApp>) -> egui::Pos2 {
    harness.state().viewport_rect().center()
}

fn hold(harness: &mut egui_kittest::Harness<'_, shadelab::app::ShadelabApp>, key: egui::Key) {
    harness.key_down(key);
    harness.run_steps(10);
    harness.key_up(key);
    harness.run_steps(1);
}

#[test]
fn after_a_click_in_the_view_w_and_a_number_key_both_act() {
    let mut harness = explorer();
    let centre = view_centre(&harness);
    click_at(&mut harness, centre);
    let start = harness.state().state.scene.camera.position;
    hold(&mut harness, egui::Key::W);
    let moved = harness.state().state.scene.camera.position - start;
    assert!(
        moved.length() > 0.1,
        "W did not move the camera after a click"
    );
    harness.key_press(egui::Key::Num3);
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.settings.model,
        ShadingModel::Gouraud,
        "3 did not pick Gouraud after a click"
    );
    harness.key_press(egui::Key::O);
    harness.run_steps(2);
    assert_eq!(harness.state().state.camera_mode, CameraMode::Orbit);
    harness.key_press(egui::Key::R);
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.camera,
        harness.state().state.home_camera,
        "R did not reset the camera"
    );
}

/// A right-button drag from `from` to `to`, in a few moves.
fn right_drag(
    harness: &mut egui_kittest::Harness<'_, shadelab::app::ShadelabApp>,
    from: egui::Pos2,
    to: egui::Pos2,
) {
    harness.hover_at(from);
    harness.step();
    let button = |pos, pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Secondary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    harness.event(button(from, true));
    harness.step();
    for i in 1..=4 {
        harness.hover_at(from + (to - from) * (i as f32 / 4.0));
        harness.step();
    }
    harness.event(button(to, false));
    harness.run_steps(2);
}

#[test]
fn after_a_right_drag_to_look_scroll_still_zooms() {
    let mut harness = explorer();
    let centre = view_centre(&harness);
    right_drag(&mut harness, centre, centre + egui::vec2(40.0, 0.0));
    let fov = harness.state().state.scene.camera.fov_y;
    harness.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, 120.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers: egui::Modifiers::NONE,
    });
    harness.run_steps(20);
    let zoomed = harness.state().state.scene.camera.fov_y;
    assert!(
        (zoomed - fov).abs() > 0.5,
        "scroll did not zoom: {fov} → {zoomed}"
    );
}

#[test]
fn the_view_keeps_its_keys_with_the_pointer_elsewhere_until_a_panel_is_clicked() {
    let mut harness = explorer();
    let centre = view_centre(&harness);
    click_at(&mut harness, centre);
    // The pointer leaves the view for the side panel: the view was the last thing clicked.
    harness.hover_at(egui::pos2(100.0, 700.0));
    harness.run_steps(1);
    let start = harness.state().state.scene.camera.position;
    hold(&mut harness, egui::Key::W);
    assert_ne!(harness.state().state.scene.camera.position, start);

    // A click on the side panel takes the keys back: with the pointer still there, W is not
    // the view's.
    click_at(&mut harness, egui::pos2(100.0, 700.0));
    let start = harness.state().state.scene.camera.position;
    hold(&mut harness, egui::Key::W);
    assert_eq!(
        harness.state().state.scene.camera.position,
        start,
        "W moved the camera after a click on the panel"
    );

    // A text field takes the keys, whatever was clicked before.
    harness
        .get_by_role_and_label(Role::TextInput, "object name")
        .focus();
    harness.run_steps(1);
    harness.hover_at(centre);
    harness.run_steps(1);
    let start = harness.state().state.scene.camera.position;
    hold(&mut harness, egui::Key::W);
    assert_eq!(
        harness.state().state.scene.camera.position,
        start,
        "typing moved the camera"
    );
}

#[test]
fn help_opens_below_the_top_bar_and_says_what_esc_does() {
    let mut harness = explorer();
    let view = harness.state().viewport_rect();
    harness.key_press(egui::Key::F1);
    harness.run_steps(3);
    let title = harness.get_by_label("Help: keys and mouse");
    assert!(
        title.rect().top() >= view.top(),
        "help covers the top bar: its title at {:?}, the view starts at {}",
        title.rect(),
        view.top()
    );
    harness.get_by_label("Esc");
}
