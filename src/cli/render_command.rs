use std::cell::RefCell;
use std::path::Path;

use super::{AoFlag, RenderArgs, ShadowsFlag, UsageError, parse_size};
use crate::render::{GpuContext, Msaa, RenderTarget, Renderer, Specialisation, ViewPlan};
use crate::scene::{
    AoTechnique, MaterialLibrary, RenderSettings, Scene, ShadowTechnique, TermView, load_scene_file,
};
use crate::shading::ShadingModel;
use crate::shading::reference::ReferenceRenderer;
use crate::shading::trace::TraceOptions;

/// Who draws the image.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Plan {
    /// The GPU renderer, with these techniques set on the scene.
    Gpu(ShadowTechnique, AoTechnique),
    /// The CPU reference, tracing what the options say.
    Traced(TraceOptions),
}

impl Plan {
    /// From the flags, each defaulting to the scene's setting. A traced render has no shadow
    /// maps and no SSAO: with one flag `traced`, the other left out follows the scene as
    /// `traced` (if the scene has that effect on) or `off`, and `map` or `ssao` is refused.
    fn choose(
        shadows: Option<ShadowsFlag>,
        ao: Option<AoFlag>,
        settings: &RenderSettings,
    ) -> Result<Plan, UsageError> {
        let traced = shadows == Some(ShadowsFlag::Traced) || ao == Some(AoFlag::Traced);
        if !traced {
            let shadows = match shadows {
                Some(ShadowsFlag::Off) => ShadowTechnique::Off,
                Some(ShadowsFlag::Map) => ShadowTechnique::Map,
                _ => settings.shadows.technique,
            };
            let ao = match ao {
                Some(AoFlag::Off) => AoTechnique::Off,
                Some(AoFlag::Ssao) => AoTechnique::Ssao,
                _ => settings.ambient_occlusion.technique,
            };
            return Ok(Plan::Gpu(shadows, ao));
        }
        let refuse = |traced: &str, other: &str, value: &str, what: &str| {
            UsageError(format!(
                "--{traced} traced renders the whole image through the CPU reference, which has \
                 no {what}: use --{other} traced or --{other} off with it, not --{other} {value}"
            ))
        };
        let shadows = match shadows {
            Some(ShadowsFlag::Traced) => true,
            Some(ShadowsFlag::Off) => false,
            Some(ShadowsFlag::Map) => return Err(refuse("ao", "shadows", "map", "shadow maps")),
            None => settings.shadows.technique != ShadowTechnique::Off,
        };
        let ambient_occlusion = match ao {
            Some(AoFlag::Traced) => true,
            Some(AoFlag::Off) => false,
            Some(AoFlag::Ssao) => return Err(refuse("shadows", "ao", "ssao", "SSAO")),
            None => settings.ambient_occlusion.technique != AoTechnique::Off,
        };
        Ok(Plan::Traced(TraceOptions {
            shadows,
            ambient_occlusion,
            ..TraceOptions::default()
        }))
    }
}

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
    if let Some(name) = &args.term {
        // clap has checked the name against the same list.
        scene.settings.term = TermView::ALL
            .into_iter()
            .find(|t| t.label() == name)
            .ok_or_else(|| UsageError(format!("unknown term view '{name}'")))?;
    }
    let plan = Plan::choose(args.shadows, args.ao, &scene.settings)?;
    if matches!(plan, Plan::Traced(_)) && args.msaa {
        return Err(UsageError(
            "--msaa is for GPU renders; a traced render goes through the CPU reference, one ray \
             per pixel centre: leave --msaa out"
                .into(),
        )
        .into());
    }
    let plan = match (plan, args.ao_samples) {
        (Plan::Traced(options), Some(samples)) if options.ambient_occlusion => {
            Plan::Traced(TraceOptions {
                ao_samples: samples,
                ..options
            })
        }
        (_, Some(_)) => {
            return Err(UsageError(
                "--ao-samples counts the rays of traced AO: use it with --ao traced".into(),
            )
            .into());
        }
        (plan, None) => plan,
    };
    check_output_path(&args.out)?;

    let (shadows, ao) = match plan {
        Plan::Gpu(shadows, ao) => (shadows, ao),
        Plan::Traced(options) => {
            let image = render_traced(&scene, width, height, options);
            crate::files::save_png_atomically(&image, &args.out)?;
            return Ok(());
        }
    };
    scene.settings.shadows.technique = shadows;
    scene.settings.ambient_occlusion.technique = ao;
    let gpu = GpuContext::headless()?;
    if let Some(warning) = gpu.driver_warning() {
        eprintln!("shadelab: warning: {warning}");
    }
    let mut renderer = Renderer::for_adapter(&gpu.adapter, &gpu.device, &gpu.queue);
    // One frame: building a specialised pipeline would cost more than it saves. The generic
    // pipeline draws the same equations (tests/gpu_reference.rs checks both).
    renderer.set_specialisation(Specialisation::Generic);
    let msaa = if args.msaa { Msaa::X4 } else { Msaa::Off };
    let view = ViewPlan {
        size: [width, height],
        msaa,
        targets: 1,
    };
    args.gpu.check(&mut renderer, &scene, view)?;
    let target = RenderTarget::new(&gpu.device, width, height, msaa)?;
    renderer.render(&scene, scene.settings.model, &target)?;
    let image = target.read_rgba(&gpu.device, &gpu.queue)?;
    crate::files::save_png_atomically(&image, &args.out)?;
    Ok(())
}

/// The image through the CPU reference, its progress as a percentage on stderr
/// ([`super::progress::Progress`]: rewritten in place on a terminal, plain lines otherwise).
fn render_traced(
    scene: &Scene,
    width: u32,
    height: u32,
    options: TraceOptions,
) -> image::RgbaImage {
    let reference = ReferenceRenderer::new(scene, width, height);
    let shown = RefCell::new(super::progress::Progress::on_stderr());
    let line = |done: f32| {
        let percent = (done * 100.0).floor() as u32;
        format!("tracing the reference: {percent:3}%")
    };
    let progress = |done: f32| shown.borrow_mut().update(Some(done), || line(done));
    let image = reference.render_image(scene.settings.model, options, &progress);
    let shown = shown.borrow();
    let seconds = shown.elapsed().as_secs_f64();
    shown.finish(&format!("{} in {seconds:.1} s", line(1.0)));
    image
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
    super::check_destination(out, "--out")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings(shadows: ShadowTechnique, ao: AoTechnique) -> RenderSettings {
        let mut settings = RenderSettings::default();
        settings.shadows.technique = shadows;
        settings.ambient_occlusion.technique = ao;
        settings
    }

    fn traced(shadows: bool, ambient_occlusion: bool) -> Plan {
        Plan::Traced(TraceOptions {
            shadows,
            ambient_occlusion,
            ..TraceOptions::default()
        })
    }

    #[test]
    fn flags_left_out_follow_the_scene() {
        use {AoTechnique as A, ShadowTechnique as S};
        let both_on = settings(S::Map, A::Ssao);
        let both_off = settings(S::Off, A::Off);
        let choose = |s, a, settings: &RenderSettings| Plan::choose(s, a, settings).ok();
        // No flag: the GPU draws the scene's techniques.
        assert_eq!(
            choose(None, None, &both_on),
            Some(Plan::Gpu(S::Map, A::Ssao))
        );
        assert_eq!(
            choose(Some(ShadowsFlag::Off), None, &both_on),
            Some(Plan::Gpu(S::Off, A::Ssao))
        );
        assert_eq!(
            choose(None, Some(AoFlag::Ssao), &both_off),
            Some(Plan::Gpu(S::Off, A::Ssao))
        );
        // One traced: the other follows the scene, as traced or off.
        let shadows_traced = Some(ShadowsFlag::Traced);
        assert_eq!(
            choose(shadows_traced, None, &both_on),
            Some(traced(true, true))
        );
        assert_eq!(
            choose(shadows_traced, None, &both_off),
            Some(traced(true, false))
        );
        assert_eq!(
            choose(None, Some(AoFlag::Traced), &both_on),
            Some(traced(true, true))
        );
        assert_eq!(
            choose(Some(ShadowsFlag::Off), Some(AoFlag::Traced), &both_on),
            Some(traced(false, true))
        );
        // A GPU technique named beside a traced one is refused.
        assert_eq!(choose(shadows_traced, Some(AoFlag::Ssao), &both_off), None);
        assert_eq!(
            choose(Some(ShadowsFlag::Map), Some(AoFlag::Traced), &both_off),
            None
        );
    }
}
