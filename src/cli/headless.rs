//! `render`, `bench` and `radiosity` need no window system, and say nothing about one on stderr.
//!
//! wgpu's Vulkan backend enables every window-system extension the driver has
//! (`VK_KHR_wayland_surface` among them) on every instance, and wgpu offers no way to leave
//! them out (its instance callback may only add extensions). Mesa's device-selection layer
//! sees the Wayland extension and connects to a Wayland display to find "the" GPU: without
//! `XDG_RUNTIME_DIR` libwayland prints "error: XDG_RUNTIME_DIR is invalid or not set in the
//! environment." once per adapter enumeration (twice per run). That layer only reorders GPUs
//! by the display they drive, which means nothing without a window (wgpu's power preference
//! still picks the adapter), so the headless commands switch it off with the variable the
//! layer's manifest names for that, unless the user set it.

/// Switches Mesa's device-selection layer off for this process (see above).
#[allow(unsafe_code)]
pub fn without_window_system() {
    if std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: called from `main` before any thread is started (clap and env_logger start
        // none), so nothing reads or writes the environment at the same time.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}
