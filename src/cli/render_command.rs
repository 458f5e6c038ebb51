use std::path::Path;

use super::{RenderArgs, UsageError, parse_size};
use crate::render::{GpuContext, Msaa, RenderTarget, Renderer, Specialisation};
use crate::scene::{MaterialLibrary, Scene, load_scene_file};
use crate::shading::ShadingModel;

/// `shadelab render`: every argument is checked before the GPU is touched, and the PNG is
/// written to a temporary file and renamed, so a failure never leaves a partial image.
pub fn run(args: &RenderArgs) -> anyhow::Result<()> {
    let (width, height) = parse_size(&args.size)?;
    let mut scene = match &args.scene {
        Some(path) => load_scene_file(path).map_err(|e| UsageError(e.to_string()))?,
        None => Scene::default(),
    };
    if let Some(name) = &args.model {
        scene.settings.model = name
            .parse::<ShadingModel>()
            .map_err(|e| UsageError(e.to_string()))?;
    }
    if let Some(name) = &args.material {
        let library = MaterialLibrary::builtin();
        let material = library.get(name).ok_or_else(|| {
            UsageError(format!(
                "unknown material '{name}' (valid: {})",
                library.names().join(", ")
            ))
        })?;
        for object in &mut scene.objects {
            object.material = material.clone();
        }
    }
    check_output_path(&args.out)?;

    let gpu = GpuContext::headless()?;
    if let Some(warning) = gpu.driver_warning() {
        eprintln!("shadelab: warning: {warning}");
    }
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue);
    // One frame: building a specialised pipeline would cost more than it saves. The generic
    // pipeline draws the same equations (tests/gpu_reference.rs checks both).
    renderer.set_specialisation(Specialisation::Generic);
    let msaa = if args.msaa { Msaa::X4 } else { Msaa::Off };
    let target = RenderTarget::new(&gpu.device, width, height, msaa)?;
    renderer.render(&scene, scene.settings.model, &target)?;
    let image = target.read_rgba(&gpu.device, &gpu.queue)?;
    crate::files::save_png_atomically(&image, &args.out)?;
    Ok(())
}

fn check_output_path(out: &Path) -> Result<(), UsageError> {
    let is_png = out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !is_png {
        return Err(UsageError(format!(
            "bad --out '{}': the file name must end in .png",
            out.display()
        )));
    }
    super::check_out_folder(out)?;
    Ok(())
}
