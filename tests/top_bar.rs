//! The top bar in a narrow window (issue 23, item 12): it wraps instead of cutting its last
//! entries off, so each is inside the window and above the view, and none covers another.

mod common;

use common::explorer::explorer;
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;

/// Every entry of the top bar, left to right, by its text.
const ENTRIES: [&str; 14] = [
    "File",
    "Model",
    "Camera",
    "fly",
    "orbit",
    "reset camera",
    "Gizmo",
    "move",
    "rotate",
    "scale",
    "inspect",
    "frame times",
    "measure",
    "shader source",
];

fn entries_fit(size: egui::Vec2) {
    let mut harness = explorer();
    harness.set_size(size);
    harness.run_steps(3);
    let window = egui::Rect::from_min_size(egui::Pos2::ZERO, size);
    let view_top = harness.state().viewport_rect().top();
    let mut rects = Vec::new();
    for label in ENTRIES.iter().chain(&["help"]) {
        rects.push((*label, harness.get_by_label(label).rect()));
    }
    rects.push((
        "the model box",
        harness
            .get_by_role_and_label(Role::ComboBox, "Model")
            .rect(),
    ));
    for (label, rect) in &rects {
        assert!(
            window.contains_rect(*rect),
            "at {size:?}, {label:?} at {rect:?} is not inside the window"
        );
        assert!(
            rect.bottom() <= view_top + 0.5,
            "at {size:?}, {label:?} at {rect:?} reaches into the view (its top {view_top})"
        );
    }
    for (i, (a, ra)) in rects.iter().enumerate() {
        for (b, rb) in &rects[i + 1..] {
            let overlap = ra.intersect(*rb);
            assert!(
                !overlap.is_positive() || (a == &"Model" && b == &"the model box"),
                "at {size:?}, {a:?} {ra:?} and {b:?} {rb:?} overlap"
            );
        }
    }
}

#[test]
fn every_top_bar_entry_is_inside_a_900_by_600_window() {
    entries_fit(egui::vec2(900.0, 600.0));
}

#[test]
fn every_top_bar_entry_is_inside_the_smallest_window() {
    // The window's minimum inner size (`app::run`).
    entries_fit(egui::vec2(640.0, 400.0));
}

#[test]
fn the_help_entry_works_in_a_narrow_window() {
    let mut harness = explorer();
    harness.set_size(egui::vec2(900.0, 600.0));
    harness.run_steps(2);
    harness.get_by_label("help").click();
    harness.run_steps(3);
    assert!(
        harness
            .state()
            .state
            .windows
            .is_open(shadelab::app::open_windows::WindowId::Help)
    );
}
