//! The explorer window: an eframe app whose viewport renders with the core renderer.
//! `state` is what the UI edits; `viewport` is the only place that touches the GPU.

pub mod autosave;
pub mod camera_control;
pub mod documents;
mod explorer;
pub mod frame_history;
pub mod gizmo;
mod help;
pub mod input;
pub mod live_shaders;
mod panels;
mod plot;
pub mod shader_watch;
pub mod state;
pub mod viewport;
mod widgets;

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::Context;

pub use explorer::{AppOptions, ShadelabApp};
pub use panels::measure::{ComparisonResult, Measure, ModelRow, comparison_csv, comparison_modes};

use crate::cli::{UsageError, WindowArgs};
use crate::render::{ShaderSet, optional_features};
use crate::scene::load_scene_file;

/// Opens the window; returns when it is closed.
pub fn run(args: &WindowArgs) -> anyhow::Result<()> {
    let options = app_options(args)?;
    crate::render::GpuContext::probe()?;
    let mut native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("shadelab — lighting explorer")
            .with_inner_size([1400.0, 880.0])
            .with_min_inner_size([640.0, 400.0]),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    native.wgpu_options.surface.present_mode = if args.no_vsync {
        wgpu::PresentMode::AutoNoVsync
    } else {
        wgpu::PresentMode::AutoVsync
    };
    if let egui_wgpu::WgpuSetup::CreateNew(setup) = &mut native.wgpu_options.wgpu_setup {
        // Ask for the measuring features where the adapter has them; nothing requires them.
        setup.device_descriptor = Arc::new(|adapter| wgpu::DeviceDescriptor {
            label: Some("shadelab::window_device"),
            required_features: adapter.features() & optional_features(),
            required_limits: adapter.limits(),
            ..Default::default()
        });
    }
    eframe::run_native(
        "shadelab",
        native,
        Box::new(move |cc| Ok(Box::new(ShadelabApp::new(cc, options)))),
    )
    .map_err(|e| anyhow::anyhow!("the window could not start: {e}"))
}

fn app_options(args: &WindowArgs) -> anyhow::Result<AppOptions> {
    let scene = match &args.scene {
        Some(path) => Some(load_scene_file(path).map_err(|e| UsageError(e.to_string()))?),
        None => None,
    };
    let screenshot_after = match args.screenshot_after.as_slice() {
        [] => None,
        [n, file] => {
            let frames = n.parse::<u64>().map_err(|_| {
                UsageError(format!(
                    "bad --screenshot-after '{n}': expected a frame count"
                ))
            })?;
            Some((frames, PathBuf::from(file)))
        }
        _ => return Err(UsageError("--screenshot-after takes N FILE".into())).context("arguments"),
    };
    Ok(AppOptions {
        reset: args.reset,
        scene,
        screenshot_after,
        data_dir: autosave::default_dir(),
        shaders: shader_set(args)?,
    })
}

/// `--shader-dir`, checked, else the repository's shaders/ in a debug build (see
/// [`ShaderSet::for_run`]).
fn shader_set(args: &WindowArgs) -> anyhow::Result<ShaderSet> {
    if let Some(dir) = &args.shader_dir
        && !dir
            .join(crate::render::shader_source::COMMON_FILE)
            .is_file()
    {
        return Err(UsageError(format!(
            "bad --shader-dir '{}': it has no common.wgsl (copy the repository's shaders/ there)",
            dir.display()
        ))
        .into());
    }
    Ok(ShaderSet::for_run(args.shader_dir.clone()))
}
