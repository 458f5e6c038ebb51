//! The explorer window: an eframe app whose viewport renders with the core renderer.
//!
//! `state` is what the UI edits (and what of it persists); the windows and the side panel's
//! sections edit it, each a unit behind a small trait (`window`), with every window's open
//! flag in one set (`open_windows`); `messages` is how anything tells the user what happened;
//! `viewport` is the only place that touches the GPU. The app takes its options from
//! [`options`] and knows nothing of the command line, which fills them in.

pub mod autosave;
pub mod camera_control;
pub mod disk_version;
pub mod documents;
pub mod examples;
mod explorer;
pub mod file_dialog;
pub mod frame_costs;
pub mod frame_history;
pub mod frame_report;
pub mod gizmo;
mod help;
pub mod input;
pub mod kept_aside;
pub mod live_shaders;
pub mod messages;
pub mod open_windows;
pub mod options;
mod panels;
pub mod pixel_report;
pub mod placement;
mod plot;
pub mod radiosity;
pub mod shader_watch;
pub mod side_tab;
pub mod split_view;
pub mod state;
pub mod timestamp;
pub mod traced_reference;
pub mod ui_state;
pub mod viewport;
mod widgets;
mod window;

pub use explorer::ShadelabApp;
pub use explorer::screenshot_failed;
pub use options::{AppOptions, ShaderDirError, WindowOptions, shader_set};
pub use panels::measure::Measure;

/// Opens the window; returns when it is closed. (In a browser, `crate::web` starts the app
/// in the page instead.)
#[cfg(not(target_arch = "wasm32"))]
pub fn run(options: WindowOptions) -> anyhow::Result<()> {
    // Without an adapter, one sentence saying how to get one, before any window opens.
    viewport::probe()?;
    let mut native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("shadelab — lighting explorer")
            .with_inner_size([1400.0, 880.0])
            .with_min_inner_size([640.0, 400.0]),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    viewport::configure_window_gpu(&mut native.wgpu_options, options.vsync);
    // eframe's state beside the autosave: its default place when SHADELAB_DATA_DIR is unset,
    // and there the app checks it at start (`ui_state`), so a data directory holds all of it.
    native.persistence_path = options
        .app
        .data_dir
        .as_ref()
        .map(|d| d.join(ui_state::FILE));
    if let Some(dir) = &options.app.data_dir {
        // eframe reads the file before the app exists: a FIFO there would block it.
        ui_state::set_aside_before_eframe(dir);
    }
    let app = options.app;
    eframe::run_native(
        "shadelab",
        native,
        Box::new(move |cc| {
            let mut app = ShadelabApp::new(cc, app);
            app.report_frames(frame_report::FrameReport::from_env());
            Ok(Box::new(app))
        }),
    )
    .map_err(|e| anyhow::anyhow!("the window could not start: {e}"))
}
