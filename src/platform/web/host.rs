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

/// No data directory: a page has no files (its storage is not wired into the autosave yet).
pub fn data_dir() -> Option<std::path::PathBuf> {
    None
}

/// Why the shader watcher is unavailable here.
pub fn no_shader_watcher() -> Option<&'static str> {
    Some(
        "A browser page cannot watch a folder of shader files: edit the WGSL in the source \
         pane instead, or run the desktop app with --shader-dir DIR.",
    )
}
