//! What the program runs in on the web: a browser page, without files or threads.

/// The host, for the UI.
pub const NAME: &str = "browser";

/// What wgpu's GL backend is here.
pub const GL_BACKEND: &str = "WebGL2";

/// The frame-time plot's note where the adapter has no timestamp queries.
pub fn no_gpu_timing(adapter: &str) -> String {
    format!(
        "not supported by {adapter}: a browser gives WebGL2 no timer queries and WebGPU's \
         timestamp-query only behind a flag, so the plot shows the CPU's frame time only"
    )
}

/// Whether the status bar names the graphics API: yes, it varies with the browser.
pub const SHOWS_BACKEND: bool = true;

/// The autosave's "directory": a key prefix in the page's localStorage (see
/// [`storage`]); its entries read as `localStorage:shadelab/autosave.ron` in messages.
pub fn data_dir() -> Option<std::path::PathBuf> {
    Some(std::path::PathBuf::from("localStorage:shadelab"))
}

/// Why the last session's autosave is offered rather than opened: a page is never closed
/// cleanly (a reload or a closed tab gives it no exit to record), so its scene is offered as
/// after a desktop crash.
pub const UNCLEAN_ENDING: &str =
    "The page was reloaded or closed with this scene in it (a browser page has no clean exit).";

/// How long a declined autosave is kept: a page never exits cleanly, so the limit on kept
/// files (`kept_aside::LIMIT`) drops the oldest instead.
pub const DECLINED_KEPT: &str = "in the browser's storage, with the last few declined ones";

/// Where the autosave's directory is kept: the browser's localStorage (about 5 MB per site),
/// through the same file-like interface as a desktop's data directory.
pub fn storage() -> Box<dyn crate::platform::storage::Storage> {
    Box::new(crate::platform::storage::Flat::new(
        super::storage::LocalStorage,
        "page",
    ))
}

/// Why the shader watcher is unavailable here.
pub fn no_shader_watcher() -> Option<&'static str> {
    Some(
        "A browser page cannot watch a folder of shader files: edit the WGSL in the source \
         pane instead, or run the desktop app with --shader-dir DIR.",
    )
}

/// Names the scene in the page's title (its tab): eframe's web runner has no title command.
pub fn set_title(_ctx: &egui::Context, title: &str) {
    if let Some(document) = web_sys::window().and_then(|w| w.document()) {
        document.set_title(title);
    }
}
