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

/// Why the CPU solvers cannot run beside the frame here.
pub fn no_worker_threads() -> Option<&'static str> {
    Some(
        "This needs a worker thread, which the browser build does not have yet: run the \
         desktop app for it.",
    )
}
