//! The pixel inspector as a new user meets it (issue 14, items 4 and 5): turning it on leaves
//! the view where it was, and with several lights it says which light adds what, with every
//! equation's numbers, and how the GPU's 8-bit pixel compares with the exact value.

mod common;

use common::explorer::{click_at, explorer};
use egui_kittest::kittest::Queryable;
use glam::Vec3;
use shadelab::app::open_windows::WindowId;
use shadelab::scene::Light;

/// A point on the thesis cube's lit front face: the default camera sees the cube left of and
/// below the view's centre.
fn on_the_cube(view: egui::Rect) -> egui::Pos2 {
    view.min + egui::vec2(view.width() * 0.35, view.height() * 0.6)
}

#[test]
fn turning_inspect_on_leaves_the_view_where_it_was() {
    let mut harness = explorer();
    let before = harness.state().viewport_rect();
    harness.get_by_label("inspect").click();
    harness.run_steps(3);
    assert!(harness.state().state.windows.is_open(WindowId::Inspector));
    assert_eq!(
        harness.state().viewport_rect(),
        before,
        "the inspector moved the view"
    );
    // The first click lands where the cube was drawn before "inspect" was on.
    harness.render().expect("render the viewport once");
    click_at(&mut harness, on_the_cube(before));
    let status = harness.state().status().unwrap_or_default().to_owned();
    let rect = harness.state().viewport_rect();
    let report = harness
        .state()
        .pixel_report()
        .unwrap_or_else(|| panic!("the click inspected no pixel: {status}, view {rect:?}"));
    assert_eq!(report.inspection.object, 0);
}

#[test]
fn with_two_lights_each_lights_share_is_named_and_filled_in() {
    let mut harness = explorer();
    harness.state_mut().state.scene.lights.push(Light {
        position: Vec3::new(-2.0, 1.5, 2.0),
        ..Light::default()
    });
    harness.get_by_label("inspect").click();
    harness.run_steps(2);
    harness.render().expect("render the viewport once");
    let at = on_the_cube(harness.state().viewport_rect());
    click_at(&mut harness, at);
    harness.run_steps(2);
    let report = harness.state().pixel_report().expect("a report");
    let lit = &report.inspection.evaluated.sites[0].lights;
    assert_eq!(lit.len(), 2);
    // Each light has its own section, named by its number and kind, with its own N·L.
    for c in lit {
        let header = format!("light {} · point: N·L {:+.3}", c.light + 1, c.n_dot_l);
        harness.get_by_label_contains(&header);
        // Its ambient equation has the numbers in, not just the symbols.
        let ambient = format!(
            "f · Ka · La = {:.4} · ({:.3}",
            c.factor, report.scene.objects[0].material.ambient.x
        );
        assert!(
            harness.query_all_by_label_contains(&ambient).count() >= 2,
            "no filled-in ambient for light {}",
            c.light + 1
        );
    }
    // The sum over lights shows its parts.
    let a = lit[0].terms.ambient;
    harness.get_by_label_contains(&format!("({:.3}, {:.3}, {:.3}) + (", a.x, a.y, a.z));
    // The GPU's value minus the exact one, not minus the exact one rounded.
    let gpu = report.gpu.expect("the GPU pixel was read");
    let cpu = report.inspection.expected * 255.0;
    let d = Vec3::new(f32::from(gpu[0]), f32::from(gpu[1]), f32::from(gpu[2])) - cpu;
    harness.get_by_label(&format!("({:+.3}, {:+.3}, {:+.3})", d.x, d.y, d.z));
    harness.get_by_label_contains("8-bit rounding step");
}

#[test]
fn the_inspector_window_moves_away_from_the_pixel_it_explains() {
    let mut harness = explorer();
    harness.get_by_label("inspect").click();
    harness.run_steps(3);
    harness.render().expect("render the viewport once");
    let view = harness.state().viewport_rect();
    // The cube is left of the view's centre: the window stays on the right.
    let cube = on_the_cube(view);
    click_at(&mut harness, cube);
    harness.run_steps(3);
    assert!(
        harness.state().pixel_report().is_some(),
        "nothing inspected"
    );
    let window = harness.get_by_label("Pixel inspector").rect();
    assert!(
        !window.contains(cube),
        "the window {window:?} covers {cube:?}"
    );
    // A pixel right of the centre, on the background: the window moves to the left half.
    let right = view.min + egui::vec2(view.width() * 0.9, view.height() * 0.9);
    click_at(&mut harness, right);
    harness.run_steps(3);
    let window = harness.get_by_label("Pixel inspector").rect();
    assert!(
        !window.contains(right),
        "the window {window:?} covers {right:?}"
    );
    assert!(
        window.left() < view.center().x,
        "{window:?} did not move left"
    );
}
