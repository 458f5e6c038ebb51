//! The browser's entry point: the explorer in the page's canvas, through eframe's `WebRunner`
//! (the desktop's is `app::run`, through `eframe::run_native`). The page (`web/index.html`)
//! loads the wasm and runs `main`, which calls [`start`].
//!
//! The app starts as a desktop window does with no command-line options: the last session's
//! scene (autosaved in the browser's localStorage; a reload that follows an edit is a session
//! that did not close, so its scene is offered, as after a desktop crash), the embedded
//! shaders. WebGPU where the browser has it, else WebGL2: eframe picks (the backend is shown
//! in the status bar).

use wasm_bindgen::JsCast as _;

use crate::app::{AppOptions, ShadelabApp};

/// The canvas the page gives the explorer (`web/index.html`).
const CANVAS_ID: &str = "shadelab_canvas";

/// Starts the explorer in the page; returns at once (the app runs on the page's event loop).
/// Failures are logged to the console and shown in the page's loading line.
pub fn start() {
    // Log records (and panics, through eframe's handler) go to the browser's console.
    let _ = eframe::WebLogger::init(log::LevelFilter::Info);
    let mut web_options = eframe::WebOptions::default();
    crate::app::viewport::configure_window_gpu(&mut web_options.wgpu_options, true);
    wasm_bindgen_futures::spawn_local(async move {
        let Some(canvas) = canvas() else {
            show_failure("the page has no canvas with id shadelab_canvas");
            return;
        };
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                web_options,
                Box::new(|cc| {
                    let backend = cc.wgpu_render_state.as_ref().map_or("none", |rs| {
                        crate::render::backend_label(&rs.adapter.get_info())
                    });
                    // The browser test waits for this line.
                    log::info!("shadelab: started on {backend}");
                    let options = AppOptions {
                        data_dir: crate::app::autosave::default_dir(),
                        ..AppOptions::default()
                    };
                    Ok(Box::new(ShadelabApp::new(cc, options)))
                }),
            )
            .await;
        match started {
            Ok(()) => hide_loading(),
            Err(error) => show_failure(&format!("{error:?}")),
        }
    });
}

fn canvas() -> Option<web_sys::HtmlCanvasElement> {
    web_sys::window()?
        .document()?
        .get_element_by_id(CANVAS_ID)?
        .dyn_into()
        .ok()
}

fn loading_line() -> Option<web_sys::Element> {
    web_sys::window()?.document()?.get_element_by_id("loading")
}

fn hide_loading() {
    if let Some(line) = loading_line() {
        line.remove();
    }
}

fn show_failure(why: &str) {
    log::error!("shadelab could not start: {why}");
    if let Some(line) = loading_line() {
        line.set_text_content(Some(&format!(
            "shadelab could not start: {why}. A browser with WebGPU or WebGL2 is needed."
        )));
    }
}
