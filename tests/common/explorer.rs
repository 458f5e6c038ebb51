//! The explorer driven by egui_kittest, for the tests of what a new user meets: the real app
//! with a real wgpu renderer, a fresh scene, and clicks at points of the window.

use egui_kittest::Harness;
use shadelab::app::{AppOptions, ShadelabApp};

pub const STEP: f32 = 1.0 / 60.0;

/// The app with a fresh scene at 1200×800, on egui_kittest's wgpu device.
pub fn explorer() -> Harness<'static, ShadelabApp> {
    explorer_with(AppOptions {
        reset: true,
        ..AppOptions::default()
    })
}

/// The app started with `options`.
pub fn explorer_with(options: AppOptions) -> Harness<'static, ShadelabApp> {
    let mut harness = Harness::builder()
        .with_size([1200.0, 800.0])
        .with_step_dt(STEP)
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = ShadelabApp::new(cc, options);
            // The plot repaints every frame; the tests count frames themselves.
            app.state.show_plot = false;
            app
        });
    harness.run_steps(2);
    harness
}

/// A primary click at `at`, as a mouse gives it: move there, press, release.
pub fn click_at(harness: &mut Harness<'_, ShadelabApp>, at: egui::Pos2) {
    button_at(harness, at, egui::PointerButton::Primary);
}

/// A click of `button` at `at`.
pub fn button_at(
    harness: &mut Harness<'_, ShadelabApp>,
    at: egui::Pos2,
    button: egui::PointerButton,
) {
    harness.hover_at(at);
    harness.step();
    for pressed in [true, false] {
        harness.event(egui::Event::PointerButton {
            pos: at,
            button,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        harness.step();
    }
    harness.run_steps(1);
}
