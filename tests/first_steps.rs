//! The first-run hint (issue 23, item 9): over the view, it names the three things to try
//! (the model keys, dragging to orbit, the inspector); "Got it" hides it, and that is
//! remembered with the rest of the persisted state, so it is shown once.

mod common;

use common::explorer::explorer;
use egui_kittest::kittest::Queryable;
use shadelab::app::state::AppState;

#[test]
fn a_fresh_state_shows_the_hint_and_a_dismissed_one_stays_dismissed() {
    assert!(AppState::default().show_first_steps, "a first run shows it");
    let dismissed = AppState {
        show_first_steps: false,
        ..AppState::default()
    };
    let text = ron::ser::to_string(&dismissed).expect("serialise");
    let loaded = AppState::from_ron(&text).expect("load");
    assert!(
        !loaded.show_first_steps,
        "the dismissal was not kept: {text}"
    );
}

/// The selected cube's box on screen, from its corners (a unit cube at the origin).
fn cube_on_screen(harness: &egui_kittest::Harness<'_, shadelab::app::ShadelabApp>) -> egui::Rect {
    let app = harness.state();
    let rect = app.viewport_rect();
    let view_projection = app
        .state
        .scene
        .camera
        .view_projection(rect.width() / rect.height());
    let corners = (0..8).map(|i| {
        let corner = glam::Vec3::new(
            if i & 1 == 0 { -0.5 } else { 0.5 },
            if i & 2 == 0 { -0.5 } else { 0.5 },
            if i & 4 == 0 { -0.5 } else { 0.5 },
        );
        let ndc = view_projection.project_point3(corner);
        egui::pos2(
            rect.left() + (ndc.x + 1.0) * 0.5 * rect.width(),
            rect.top() + (1.0 - ndc.y) * 0.5 * rect.height(),
        )
    });
    egui::Rect::from_points(&corners.collect::<Vec<_>>())
}

#[test]
fn the_hint_names_what_to_try_inside_the_view_and_got_it_hides_it() {
    for (size, plot) in [
        (egui::vec2(1200.0, 800.0), false),
        (egui::vec2(900.0, 600.0), true),
    ] {
        let mut harness = explorer();
        harness.state_mut().state.show_first_steps = true;
        harness.state_mut().state.show_plot = plot;
        harness.set_size(size);
        harness.run_steps(3);
        let view = harness.state().viewport_rect();
        let cube = cube_on_screen(&harness);
        for words in [
            "Keys 1 … 9",
            "drag in the view to orbit",
            "\"inspect\"",
            "click a pixel",
        ] {
            let line = harness.get_by_label_contains(words).rect();
            assert!(
                view.contains_rect(line),
                "at {size:?}: {words:?} at {line:?} is not inside the view {view:?}"
            );
            assert!(
                !line.intersects(cube),
                "at {size:?}: {words:?} at {line:?} covers the cube at {cube:?}"
            );
        }
        harness.get_by_label("Got it").click();
        harness.run_steps(3);
        assert!(!harness.state().state.show_first_steps);
        assert!(harness.query_by_label("First steps").is_none());
    }
}

#[test]
fn a_click_on_the_cube_still_selects_it_with_the_hint_showing() {
    let mut harness = explorer();
    harness.state_mut().state.show_first_steps = true;
    harness.run_steps(3);
    // A click on the cube still reaches the view: the light is selected first, then the
    // click selects the cube again.
    harness.get_by_label("light 1 · point").click();
    harness.run_steps(2);
    // On the cube's front face, below the gizmo's handles.
    let view = harness.state().viewport_rect();
    let on_the_cube = view.min + egui::vec2(view.width() * 0.35, view.height() * 0.6);
    common::explorer::click_at(&mut harness, on_the_cube);
    assert_eq!(
        harness.state().state.focus,
        shadelab::app::state::Focus::Object,
        "a click on the cube did not select it with the hint showing"
    );
    harness.get_by_label("First steps");
}
