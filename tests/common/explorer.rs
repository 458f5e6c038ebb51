//! The explorer driven by egui_kittest, for the tests of what a new user meets: the real app
//! with a real wgpu renderer, a fresh scene, and clicks at points of the window.

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::{Harness, HarnessBuilder};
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
    let mut harness = explorer_on(Harness::builder().with_step_dt(STEP).wgpu(), options);
    harness.run_steps(2);
    harness
}

/// The app started with `options` at 1200×800, the frame-time plot and the first-run hint
/// hidden, on a harness that `builder` set up (its step, step limit and wgpu device); no frame
/// run yet.
pub fn explorer_on(
    builder: HarnessBuilder<ShadelabApp>,
    options: AppOptions,
) -> Harness<'static, ShadelabApp> {
    builder.with_size([1200.0, 800.0]).build_eframe(move |cc| {
        let mut app = ShadelabApp::new(cc, options);
        // The plot repaints every frame; the tests count frames themselves.
        app.state.show_plot = false;
        // The first-run hint covers a corner of the view; its own tests show it.
        app.state.show_first_steps = false;
        app
    })
}

/// A left-button drag from `start` to `end` in five moves, as a mouse gives it.
pub fn drag(harness: &mut Harness<'_, ShadelabApp>, start: egui::Pos2, end: egui::Pos2) {
    harness.hover_at(start);
    harness.run_steps(2);
    harness.drag_at(start);
    harness.step();
    for i in 1..=5 {
        harness.hover_at(start + (end - start) * (i as f32 / 5.0));
        harness.step();
    }
    harness.drop_at(end);
    harness.run_steps(2);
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

/// Clicks the side panel's tab `label` ("Lighting") and lets the panel show it.
pub fn show_tab(harness: &mut Harness<'_, ShadelabApp>, label: &str) {
    use egui_kittest::kittest::Queryable;
    harness.get_by_label(label).click();
    harness.run_steps(2);
}

/// Shows the side-panel tab that holds the section titled `title` ("Shadows"), trying each
/// tab in turn; panics when none does. The section's header is then in the panel, open or
/// shut as it was.
pub fn show_section(harness: &mut Harness<'_, ShadelabApp>, title: &str) {
    use egui_kittest::kittest::Queryable;
    use shadelab::app::side_tab::SideTab;
    for tab in SideTab::ALL {
        show_tab(harness, tab.label());
        if harness.query_by_label(title).is_some() {
            return;
        }
    }
    panic!("no tab of the side panel shows a section titled {title:?}");
}

/// Opens the Split view section (it starts shut) and chooses "split": A and B side by side.
pub fn open_split_view(harness: &mut Harness<'_, ShadelabApp>) {
    use egui::accesskit::Role;
    use egui_kittest::kittest::Queryable;
    show_section(harness, "Split view");
    harness.get_by_label("Split view").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::RadioButton, "split")
        .click();
    harness.run_steps(2);
}

/// egui_kittest's wgpu setup, its device asking for the measuring features the window uses
/// (timestamp and pipeline-statistics queries where the adapter has them; llvmpipe does; the
/// default kittest device asks for none).
pub fn measuring_setup() -> egui_wgpu::WgpuSetup {
    let mut setup = egui_kittest::wgpu::default_wgpu_setup();
    if let egui_wgpu::WgpuSetup::CreateNew(create) = &mut setup {
        create.device_descriptor = std::sync::Arc::new(|adapter| wgpu::DeviceDescriptor {
            label: Some("tests::measuring_device"),
            required_features: adapter.features() & shadelab::render::optional_features(),
            required_limits: adapter.limits(),
            ..Default::default()
        });
    }
    setup
}

/// [`explorer`] on a [`measuring_setup`] device, so the viewport's frames are timed.
pub fn measuring_explorer() -> Harness<'static, ShadelabApp> {
    let options = AppOptions {
        reset: true,
        ..AppOptions::default()
    };
    let builder = Harness::builder()
        .with_step_dt(STEP)
        .wgpu_setup(measuring_setup());
    let mut harness = explorer_on(builder, options);
    harness.run_steps(2);
    harness
}

/// Replaces the in-app file dialog's path field's text with `text`, as a user does: select
/// all, type.
pub fn type_path(harness: &mut Harness<'_, ShadelabApp>, text: &str) {
    let field = harness.get_by_role_and_label(Role::TextInput, "path");
    field.focus();
    harness.run_steps(1);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness.run_steps(1);
    harness
        .get_by_role_and_label(Role::TextInput, "path")
        .type_text(text);
    harness.run_steps(2);
}
