//! The side panel's tabs (issue 23, item 7): from the panel's top every section's header is
//! one tab click away and on screen without scrolling, at the tests' window and at a small
//! one with the plot showing; a newly opened scene starts the panel at its top.

mod common;

use common::explorer::{explorer, show_tab};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shadelab::app::ShadelabApp;
use shadelab::app::side_tab::SideTab;

/// Every section of the thesis scene's panel (a point lamp, an object selected), and the tab
/// a user would look in for it.
const SECTIONS: [(&str, &str); 11] = [
    ("Scene", "Scene & model"),
    ("Shading model", "Scene & model"),
    ("Material", "Selection"),
    ("Object", "Selection"),
    ("Light 1 · point", "Lighting"),
    ("Shadows", "Lighting"),
    ("Ambient occlusion", "Lighting"),
    ("Tone: clip, +0.0 EV", "Lighting"),
    ("Environment: None", "Lighting"),
    ("Split view", "Compare"),
    ("Radiosity", "Compare"),
];

/// The side panel's visible part: left of the view, as tall as it.
fn visible_panel(harness: &Harness<'_, ShadelabApp>) -> egui::Rect {
    let view = harness.state().viewport_rect();
    egui::Rect::from_min_max(
        egui::pos2(0.0, view.top()),
        egui::pos2(view.left(), view.bottom()),
    )
}

/// Whether the header titled `title` is in the panel and wholly on screen.
fn header_on_screen(harness: &Harness<'_, ShadelabApp>, title: &str) -> Result<(), String> {
    let panel = visible_panel(harness);
    let header = harness
        .query_by_label(title)
        .ok_or_else(|| format!("no header {title:?}"))?;
    let rect = header.rect();
    if panel.contains_rect(rect) {
        Ok(())
    } else {
        Err(format!(
            "{title:?} at {rect:?}, outside the visible panel {panel:?}"
        ))
    }
}

/// From a fresh panel's top, one click on the section's tab shows its header on screen.
fn every_header_is_one_click_away(size: egui::Vec2, plot: bool) {
    for (title, tab) in SECTIONS {
        let mut harness = explorer();
        harness.state_mut().state.show_plot = plot;
        harness.set_size(size);
        harness.run_steps(2);
        show_tab(&mut harness, tab);
        if let Err(why) = header_on_screen(&harness, title) {
            panic!("at {size:?} (plot {plot}), after clicking {tab:?}: {why}");
        }
    }
}

#[test]
fn every_section_is_one_tab_click_from_the_top_of_the_panel() {
    every_header_is_one_click_away(egui::vec2(1200.0, 800.0), false);
}

#[test]
fn every_section_is_one_tab_click_away_in_a_small_window_with_the_plot() {
    every_header_is_one_click_away(egui::vec2(900.0, 600.0), true);
}

#[test]
fn the_tabs_are_the_ones_the_panel_offers_and_none_is_a_section_title() {
    let harness = explorer();
    for tab in SideTab::ALL {
        harness.get_by_label(tab.label());
        assert!(
            SECTIONS.iter().all(|(title, _)| *title != tab.label()),
            "the tab {:?} has a section's title",
            tab.label()
        );
    }
    for (_, tab) in SECTIONS {
        assert!(
            SideTab::ALL.iter().any(|t| t.label() == tab),
            "no tab {tab:?}"
        );
    }
}

#[test]
fn a_newly_opened_scene_starts_the_panel_at_its_top() {
    let mut harness = explorer();
    // Small, with the plot: the Scene tab is taller than the panel, so it scrolls.
    harness.state_mut().state.show_plot = true;
    harness.set_size(egui::vec2(900.0, 600.0));
    harness.run_steps(2);
    let top = harness.get_by_label("Scene").rect().top();
    let panel = visible_panel(&harness);
    harness.hover_at(egui::pos2(panel.center().x, panel.bottom() - 40.0));
    harness.step();
    harness.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, -300.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers: egui::Modifiers::NONE,
    });
    harness.run_steps(20);
    let scrolled = harness.get_by_label("Scene").rect().top();
    assert!(
        scrolled < top - 50.0,
        "the panel did not scroll: its first header went from {top} to {scrolled}"
    );

    harness.state_mut().open_example("three-lights.ron");
    harness.run_steps(3);
    assert!(
        harness
            .state()
            .status()
            .is_some_and(|s| s.contains("three-lights.ron"))
    );
    let after = harness.get_by_label("Scene").rect().top();
    assert_eq!(after, top, "the new scene's panel is not at its top");
}

#[test]
fn the_chosen_tab_stays_when_another_scene_opens() {
    let mut harness = explorer();
    show_tab(&mut harness, "Lighting");
    harness.state_mut().open_example("three-lights.ron");
    harness.run_steps(2);
    assert_eq!(harness.state().state.side_tab, SideTab::Lighting);
    harness.get_by_label("Shadows");
}

#[test]
fn a_shut_section_stays_shut_when_another_scene_opens() {
    let mut harness = explorer();
    let inside = |h: &Harness<'_, ShadelabApp>| h.query_by_label("Blinn-Phong").is_some();
    assert!(inside(&harness), "Shading model starts open");
    harness.get_by_label("Shading model").click();
    harness.run_steps(2);
    assert!(!inside(&harness), "the header did not shut");
    harness.state_mut().open_example("three-lights.ron");
    harness.run_steps(2);
    assert!(
        !inside(&harness),
        "opening a scene opened the section again"
    );
}
