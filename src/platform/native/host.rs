//! What the program runs in, natively: a desktop window, with every feature.

/// The host, for the UI ("desktop").
pub const NAME: &str = "desktop";

/// What wgpu's GL backend is here.
pub const GL_BACKEND: &str = "OpenGL";

/// The frame-time plot's note where the adapter has no timestamp queries.
pub fn no_gpu_timing(adapter: &str) -> String {
    format!("not supported by {adapter}")
}

/// Whether the status bar names the graphics API: in a browser it varies with the browser
/// (WebGPU or WebGL2); a desktop's is in the Measure window's adapter line.
pub const SHOWS_BACKEND: bool = false;

/// The platform's data directory for the autosave and eframe's state.
pub fn data_dir() -> Option<std::path::PathBuf> {
    eframe::storage_dir("shadelab")
}

/// Why the last session's autosave is offered rather than opened, after a crash.
pub const UNCLEAN_ENDING: &str = "shadelab did not close cleanly last time.";

/// How long a declined autosave is kept.
pub const DECLINED_KEPT: &str = "until shadelab next closes cleanly";

/// Where the autosave's directory is kept: the file system, as ever.
pub fn storage() -> Box<dyn crate::platform::storage::Storage> {
    Box::new(crate::platform::storage::FileSystem)
}

/// Why the shader watcher (live WGSL from a folder) is unavailable here: never, natively.
pub fn no_shader_watcher() -> Option<&'static str> {
    None
}

/// Names the scene in the window's title bar.
pub fn set_title(ctx: &egui::Context, title: &str) {
    ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.to_owned()));
}
