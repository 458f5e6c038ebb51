//! Window chrome (issue 23, item 11), at the default 1400×880 window and at a small 900×600
//! one: the Help window's title bar spans its body (the close button sits at its right edge),
//! and the pixel inspector, with an inspected pixel, stays below the top bar and fits its
//! equations. With `SHADELAB_SHOT_DIR` set, each test also saves what it rendered there.

mod common;

use common::explorer::{STEP, click_at, explorer_on};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shadelab::app::open_windows::WindowId;
use shadelab::app::{AppOptions, ShadelabApp};

const SIZES: [[f32; 2]; 2] = [[1400.0, 880.0], [900.0, 600.0]];

/// The app with a fresh scene in a `size` window.
fn explorer_sized(size: [f32; 2]) -> Harness<'static, ShadelabApp> {
    let builder = Harness::builder().with_step_dt(STEP).wgpu().with_size(size);
    let mut harness = explorer_on(
        builder,
        AppOptions {
            reset: true,
            ..AppOptions::default()
        },
    );
    harness.set_size(egui::vec2(size[0], size[1]));
    harness.run_steps(3);
    harness
}

/// Saves the harness's render as `name`.png under `SHADELAB_SHOT_DIR`, when it is set.
fn shot(harness: &mut Harness<'_, ShadelabApp>, name: &str) {
    if let Some(dir) = std::env::var_os("SHADELAB_SHOT_DIR") {
        let image = harness.render().expect("render");
        image
            .save(std::path::Path::new(&dir).join(format!("{name}.png")))
            .expect("save the screenshot");
    }
}

/// The rect of the window titled `title`: its accessibility node's bounds.
fn window_rect(harness: &Harness<'_, ShadelabApp>, title: &str) -> egui::Rect {
    harness
        .query_all_by_label(title)
        .map(|n| n.rect())
        .max_by(|a, b| a.area().total_cmp(&b.area()))
        .unwrap_or_else(|| panic!("no window {title:?}"))
}

#[test]
fn the_help_windows_title_bar_spans_its_body() {
    for size in SIZES {
        let mut harness = explorer_sized(size);
        harness.state_mut().state.windows.open(WindowId::Help);
        harness.run_steps(4);
        shot(&mut harness, &format!("help-{}x{}", size[0], size[1]));
        let window = window_rect(&harness, WindowId::Help.name());
        let close = harness.get_by_label("Close window").rect();
        // The close button ends where the body does, give or take the frame's margin.
        assert!(
            (window.right() - close.right()).abs() <= 12.0,
            "{size:?}: the close button {close:?} floats inside the window {window:?}"
        );
        let view = harness.state().viewport_rect();
        assert!(
            window.top() >= view.top() - 0.5,
            "{size:?}: {window:?} covers the top bar"
        );
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, size.into());
        assert!(
            screen.contains_rect(window),
            "{size:?}: {window:?} leaves the window"
        );
    }
}

/// shadows.ron in a `size` window, the inspector on and a floor pixel inspected.
fn inspected_shadows(size: [f32; 2]) -> Harness<'static, ShadelabApp> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/shadows.ron");
    let scene = shadelab::scene::load_scene_file(&path).expect("shadows.ron loads");
    let builder = Harness::builder().with_step_dt(STEP).wgpu();
    let mut harness = explorer_on(
        builder,
        AppOptions {
            reset: true,
            scene: Some(scene),
            ..AppOptions::default()
        },
    );
    harness.set_size(egui::vec2(size[0], size[1]));
    harness.run_steps(3);
    harness.get_by_label("inspect").click();
    harness.run_steps(3);
    harness.render().expect("render the viewport once");
    let view = harness.state().viewport_rect();
    // The floor in front of the objects, right of the view's centre.
    click_at(
        &mut harness,
        view.min + egui::vec2(view.width() * 0.6, view.height() * 0.85),
    );
    harness.run_steps(4);
    assert!(
        harness.state().pixel_report().is_some(),
        "{size:?}: nothing inspected"
    );
    harness
}

#[test]
fn the_inspector_stays_below_the_top_bar_and_inside_the_window() {
    for size in SIZES {
        let mut harness = inspected_shadows(size);
        shot(&mut harness, &format!("inspector-{}x{}", size[0], size[1]));
        let view = harness.state().viewport_rect();
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, size.into());
        let check = |harness: &Harness<'_, ShadelabApp>, what: &str| {
            let window = window_rect(harness, WindowId::Inspector.name());
            assert!(
                window.top() >= view.top() - 0.5,
                "{size:?} {what}: {window:?} covers the top bar (the view starts at {})",
                view.top()
            );
            assert!(
                screen.contains_rect(window),
                "{size:?} {what}: {window:?} leaves the window"
            );
        };
        check(&harness, "placed");
        // Opened, the whole equation stays inside too; the lights' sections in the inspector
        // folded first (the side panel has "light 1 · point" too), so it is in sight.
        for n in 1..=harness.state().state.scene.lights.len() {
            let header = format!("light {n} · ");
            let inspector = window_rect(&harness, WindowId::Inspector.name());
            let node = harness
                .query_all_by_label_contains(&header)
                .find(|node| inspector.contains(node.rect().center()))
                .unwrap_or_else(|| panic!("no section {header:?} in the inspector"));
            node.click();
            harness.run_steps(2);
        }
        harness
            .get_by_label("the whole equation, site by site")
            .click();
        harness.run_steps(4);
        shot(
            &mut harness,
            &format!("inspector-equation-{}x{}", size[0], size[1]),
        );
        check(&harness, "with the whole equation");
    }
}
