//! Picking an environment in the window never freezes it (issue 24): the maps are prepared a
//! slice a frame, the status bar says "preparing environment … n %" with n growing frame by
//! frame, and the frames keep coming until the maps are whole, when the line goes.

mod common;

use common::explorer::{explorer_with, show_section};
use egui_kittest::kittest::{NodeT, Queryable};
use shadelab::app::AppOptions;

/// The status bar's "n %", while it shows one.
fn percent(harness: &egui_kittest::Harness<'_, shadelab::app::ShadelabApp>) -> Option<u32> {
    let node = harness.query_by_label_contains("preparing environment")?;
    let node = node.accesskit_node();
    // egui's labels carry their text as the node's value.
    let label = node.value().or_else(|| node.label())?;
    let digits: String = label.chars().filter(char::is_ascii_digit).collect();
    digits.parse().ok()
}

#[test]
fn picking_an_environment_keeps_frames_coming_with_its_progress_until_whole() {
    let mut harness = explorer_with(AppOptions {
        reset: true,
        ..AppOptions::default()
    });
    harness.set_size(egui::vec2(1200.0, 2600.0));
    harness.render().expect("render");
    harness.run_steps(2);
    show_section(&mut harness, "Environment: None");
    harness.get_by_label("Environment: None").click();
    harness.run_steps(2);
    assert_eq!(percent(&harness), None, "nothing to prepare yet");
    harness.get_by_label("source").click();
    harness.run_steps(2);
    harness.get_by_label("Procedural sky").click();
    // A frame's paint callback (the renderer's frame) runs when the harness renders.
    let step = |harness: &mut egui_kittest::Harness<'_, shadelab::app::ShadelabApp>| {
        harness.run_steps(1);
        harness.render().expect("render");
    };
    step(&mut harness);
    step(&mut harness);
    let mut seen = Vec::new();
    for _ in 0..400 {
        let Some(p) = percent(&harness) else {
            break;
        };
        seen.push(p);
        step(&mut harness);
    }
    assert_eq!(
        percent(&harness),
        None,
        "still preparing after 400 frames: {seen:?}"
    );
    // Many frames, each a slice on: never the whole preparation in one.
    assert!(seen.len() >= 10, "{seen:?}");
    assert!(seen.windows(2).all(|w| w[0] <= w[1]), "{seen:?}");
    assert!(seen.iter().all(|p| *p < 100), "{seen:?}");
}
