//! The 3D viewport, and the only part of the app that touches the GPU.
//!
//! Three stages, as in egui's custom 3D demo, but rendering offscreen like rerun's viewer:
//! 1. At start-up, [`ViewportResources`] (renderer, view targets) are made once and stored in
//!    egui_wgpu's `callback_resources` ([`WindowGpu::install`]).
//! 2. Each frame the UI adds a small [`ViewportCallback`] with that frame's scene and size.
//!    Its `prepare` draws the scene into the resources' own colour + depth targets (A, and B
//!    for the split view; recreated only when the size or MSAA changes) with egui's command
//!    encoder, through [`crate::render::split::ViewTargets`], the code the split-view tests drive.
//! 3. Its `paint` only composites those finished images into egui's render pass. egui's pass has
//!    no depth buffer (nor does egui_kittest's), and needs none.
//!
//! Everything else the app asks of the GPU (a pixel for the inspector, the difference view's
//! numbers, "Save image", a shader reload, the Measure window's timed frames, GPU errors) goes
//! through [`WindowGpu`], so no other module reaches into egui_wgpu's resources.

mod callback;
mod gpu;
mod resources;
mod shadow_map_image;

pub use callback::ViewportCallback;
pub use gpu::WindowGpu;
pub use resources::{ViewportMeasurement, ViewportResources};

/// Fails with the renderer's one-sentence "no GPU adapter" error (naming the fix) when there is
/// no adapter to open the window on.
pub fn probe() -> Result<(), crate::render::RenderError> {
    crate::render::GpuContext::probe()
}

/// The window's GPU settings: the present mode (`vsync` off: frames are presented as fast as
/// they render), and the measuring features where the adapter has them (nothing requires them).
pub fn configure_window_gpu(config: &mut egui_wgpu::WgpuConfiguration, vsync: bool) {
    config.surface.present_mode = if vsync {
        wgpu::PresentMode::AutoVsync
    } else {
        wgpu::PresentMode::AutoNoVsync
    };
    if let egui_wgpu::WgpuSetup::CreateNew(setup) = &mut config.wgpu_setup {
        setup.device_descriptor = std::sync::Arc::new(|adapter| wgpu::DeviceDescriptor {
            label: Some("shadelab::window_device"),
            required_features: adapter.features() & crate::render::optional_features(),
            required_limits: adapter.limits(),
            ..Default::default()
        });
    }
}

/// The viewport's size in pixels for a rect in points, clamped to what a texture can be; `None`
/// when there is nothing to draw (a minimised window).
pub fn pixel_size(rect: egui::Rect, pixels_per_point: f32, max_side: u32) -> Option<[u32; 2]> {
    let w = (rect.width() * pixels_per_point).round();
    let h = (rect.height() * pixels_per_point).round();
    if !(w >= 1.0 && h >= 1.0) {
        return None;
    }
    Some([(w as u32).min(max_side), (h as u32).min(max_side)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_size_rounds_clamps_and_refuses_empty_rects() {
        let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(100.4, 50.6));
        assert_eq!(pixel_size(rect, 2.0, 8192), Some([201, 101]));
        assert_eq!(pixel_size(rect, 2.0, 64), Some([64, 64]));
        let empty = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(0.2, 50.0));
        assert_eq!(pixel_size(empty, 1.0, 8192), None);
        assert_eq!(pixel_size(egui::Rect::NOTHING, 1.0, 8192), None);
    }
}
