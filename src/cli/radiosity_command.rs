//! `shadelab radiosity`: solve a scene by progressive refinement, then render a view of the
//! solution. Every argument and the scene's solvability are checked before the GPU is touched;
//! the PNG and the CSV are written atomically, so a failure never leaves a partial file.
//! Ctrl+C or SIGTERM stops the solve between shots: the solution so far is still written to
//! `--save-solution`, marked partial, so a long solve is never wholly lost.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use anyhow::Context as _;

use super::interrupt::{Interrupt, Interrupted, Signal};
use super::progress::Progress;
use super::{RadiosityArgs, UsageError, parse_size};
use crate::radiosity::{
    FormFactors, PatchMesh, RadiosityFrame, SolutionStatus, Solver, solution_csv,
};
use crate::render::{
    DrawMode, GpuContext, GpuMemoryBudget, GpuMemoryEstimate, HemicubeFormFactors, Msaa,
    RenderTarget, Renderer, Specialisation, ViewPlan,
};
use crate::scene::{FormFactorMethod, RadiosityView, Scene, StopCriterion, load_scene_file};

/// What the arguments ask for, checked.
#[derive(Clone, Debug, PartialEq)]
struct Plan {
    width: u32,
    height: u32,
    stop: StopCriterion,
    method: FormFactorMethod,
    view: RadiosityView,
    out: PathBuf,
    save_solution: Option<PathBuf>,
}

impl Plan {
    /// The plan for `args` on a scene with `settings`, each flag left out following the scene.
    fn new(
        args: &RadiosityArgs,
        settings: &crate::scene::RadiositySettings,
    ) -> Result<Plan, UsageError> {
        let (width, height) = parse_size(&args.size)?;
        let stop = match (&args.steps, &args.until) {
            (Some(_), Some(_)) => {
                return Err(UsageError(
                    "--steps and --until are two stop criteria: give one of them, not both".into(),
                ));
            }
            (Some(text), None) => StopCriterion::Steps(parse_steps(text)?),
            (None, Some(text)) => StopCriterion::Unshot(parse_fraction(text)?),
            (None, None) => settings.stop,
        };
        let method = match &args.method {
            Some(text) => parse_method(text)?,
            None => settings.method,
        };
        let direct_only = stop == StopCriterion::Steps(0);
        let view = match &args.view {
            Some(text) => {
                let view = parse_view(text)?;
                if direct_only && view != RadiosityView::Direct {
                    return Err(UsageError(format!(
                        "--steps 0 renders direct lighting only, with no solution to show in \
                         --view {text}: leave --view out or give more steps"
                    )));
                }
                view
            }
            None if direct_only => RadiosityView::Direct,
            // The command exists to show a solution: a scene that opens on local lighting
            // still renders its radiosity unless asked otherwise.
            None if settings.view == RadiosityView::Direct => RadiosityView::Radiosity,
            None => settings.view,
        };
        check_extension(&args.out, "--out", "png")?;
        if let Some(path) = &args.save_solution {
            check_extension(path, "--save-solution", "csv")?;
        }
        Ok(Plan {
            width,
            height,
            stop,
            method,
            view,
            out: args.out.clone(),
            save_solution: args.save_solution.clone(),
        })
    }

    /// Whether a solution is computed at all: not for `--steps 0` without `--save-solution`.
    fn solves(&self) -> bool {
        self.stop != StopCriterion::Steps(0) || self.save_solution.is_some()
    }
}

fn parse_steps(text: &str) -> Result<u32, UsageError> {
    text.trim().parse::<u32>().map_err(|_| {
        UsageError(format!(
            "bad --steps '{text}': expected a whole number of shots, 0 or more (0 renders direct \
             lighting only)"
        ))
    })
}

fn parse_fraction(text: &str) -> Result<f32, UsageError> {
    text.trim()
        .parse::<f32>()
        .ok()
        .filter(|f| f.is_finite() && *f > 0.0 && *f < 1.0)
        .ok_or_else(|| {
            UsageError(format!(
                "bad --until '{text}': expected a fraction of the emitted power between 0 and 1, \
                 e.g. 0.01"
            ))
        })
}

fn parse_method(text: &str) -> Result<FormFactorMethod, UsageError> {
    FormFactorMethod::ALL
        .into_iter()
        .find(|m| m.name() == text.trim())
        .ok_or_else(|| {
            UsageError(format!(
                "bad --method '{text}': expected {}",
                or_list(&FormFactorMethod::ALL.map(FormFactorMethod::name))
            ))
        })
}

fn parse_view(text: &str) -> Result<RadiosityView, UsageError> {
    RadiosityView::ALL
        .into_iter()
        .find(|v| v.name() == text.trim())
        .ok_or_else(|| {
            UsageError(format!(
                "bad --view '{text}': expected {}",
                or_list(&RadiosityView::ALL.map(RadiosityView::name))
            ))
        })
}

/// "a, b or c".
fn or_list(names: &[&str]) -> String {
    match names.split_last() {
        Some((last, [])) => (*last).to_owned(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

fn check_extension(path: &Path, flag: &str, ext: &str) -> Result<(), UsageError> {
    let ok = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case(ext));
    if !ok {
        return Err(UsageError(format!(
            "bad {flag} '{}': the file name must end in .{ext}",
            path.display()
        )));
    }
    super::check_destination(path, flag)
}

pub fn run(args: &RadiosityArgs) -> anyhow::Result<()> {
    let scene = load_scene_file(&args.scene).map_err(|e| UsageError(e.to_string()))?;
    let plan = Plan::new(args, &scene.settings.radiosity)?;
    // A scene that cannot be solved is the user's to fix, like a bad scene file.
    let not_solvable = |e: crate::radiosity::RadiosityError| {
        UsageError(format!("cannot solve {}: {e}", args.scene.display()))
    };
    let solver = if plan.solves() {
        let mesh = Arc::new(PatchMesh::from_scene(&scene).map_err(not_solvable)?);
        let names: Vec<String> = scene.objects.iter().map(|o| o.name.clone()).collect();
        Some(Solver::new(mesh, &names).map_err(not_solvable)?)
    } else {
        None
    };

    let gpu = GpuContext::headless()?;
    if let Some(warning) = gpu.driver_warning() {
        eprintln!("shadelab: warning: {warning}");
    }
    // Before the solve: a long run must not end on a frame the GPU cannot hold.
    let budget = args.gpu.budget_for(&gpu.device);
    let view = ViewPlan {
        size: [plan.width, plan.height],
        msaa: Msaa::Off,
        targets: 1,
    };
    GpuMemoryEstimate::check(&scene, view, &budget).map_err(|e| UsageError(e.to_string()))?;
    let frame = match solver {
        Some(mut solver) => {
            let settings = &scene.settings.radiosity;
            let mesh = solver.mesh().clone();
            let (mut source, setting): (Box<dyn FormFactors>, String) = match plan.method {
                FormFactorMethod::Hemicube => {
                    let r = settings.hemicube_resolution;
                    let source = HemicubeFormFactors::new(&gpu.device, &gpu.queue, mesh, r)?;
                    (Box::new(source), format!("hemicube {r}×{r}"))
                }
                FormFactorMethod::Raycast => {
                    let n = settings.raycast_samples;
                    let source = crate::radiosity::RaycastFormFactors::new(mesh, n);
                    (Box::new(source), format!("ray cast, {n} rays per patch"))
                }
            };
            let stopped_by = solve(&mut solver, source.as_mut(), plan.stop, &setting)?;
            let frame = RadiosityFrame {
                mesh: solver.mesh().clone(),
                solution: Arc::new(solver.solution()),
            };
            let status = match stopped_by {
                Some(signal) => SolutionStatus::Partial(format!(
                    "stopped by {} after {} steps, before the stop criterion was met",
                    signal.name(),
                    frame.solution.steps
                )),
                None => SolutionStatus::Complete,
            };
            if let Some(path) = &plan.save_solution {
                let csv = solution_csv(&scene, &frame.mesh, &frame.solution, &status);
                crate::files::write_atomically(path, csv.as_bytes())
                    .with_context(|| format!("cannot write the solution to {}", path.display()))?;
            }
            if let Some(signal) = stopped_by {
                return Err(interrupted(signal, &frame, plan.save_solution.as_deref()).into());
            }
            Some(frame)
        }
        None => None,
    };
    let image = render(&gpu, budget, &scene, &plan, frame.as_ref())?;
    crate::files::save_png_atomically(&image, &plan.out)?;
    Ok(())
}

/// Shoots until `stop` is met, nothing is left to shoot or Ctrl+C / SIGTERM arrives (which
/// it returns), the progress on stderr ([`Progress`]), then a summary line.
fn solve(
    solver: &mut Solver,
    source: &mut dyn FormFactors,
    stop: StopCriterion,
    setting: &str,
) -> anyhow::Result<Option<Signal>> {
    let patches = solver.mesh().patches.len();
    let interrupt = Interrupt::catch();
    let mut progress = Progress::on_stderr();
    let mut exhausted = false;
    let mut stopped_by = None;
    while !stop.is_met(solver.steps(), solver.unshot_fraction()) {
        if let Some(signal) = interrupt.received() {
            stopped_by = Some(signal);
            break;
        }
        if solver.step(source)?.is_none() {
            exhausted = true;
            break;
        }
        let (done, elapsed) = (share_done(stop, solver), progress.elapsed());
        progress.update(Some(done), || {
            format!("radiosity: {}", progress_line(solver, elapsed))
        });
    }
    let end = match stopped_by {
        Some(signal) => format!(", stopped by {}", signal.name()),
        None if exhausted => ", nothing left to shoot".into(),
        None => String::new(),
    };
    progress.finish(&format!(
        "radiosity: {} on {patches} patches ({setting}){end}",
        progress_line(solver, progress.elapsed())
    ));
    Ok(stopped_by)
}

/// How far the solve is towards `stop`, 0..=1: the share of the steps, or of the way from all
/// the power unshot to the fraction asked for (on a log scale: each tenth of the power takes
/// about as long as the one before).
fn share_done(stop: StopCriterion, solver: &Solver) -> f32 {
    let done = match stop {
        StopCriterion::Steps(0) => 1.0,
        StopCriterion::Steps(n) => solver.steps() as f32 / n as f32,
        StopCriterion::Unshot(goal) => {
            let unshot = solver.unshot_fraction();
            if unshot.is_finite() && unshot > 0.0 && goal > 0.0 && goal < 1.0 {
                unshot.ln() / goal.ln()
            } else {
                0.0
            }
        }
    };
    done.clamp(0.0, 1.0)
}

/// The error a stopped solve ends the command with: what was kept, and what was not.
fn interrupted(signal: Signal, frame: &RadiosityFrame, saved: Option<&Path>) -> Interrupted {
    let kept = match saved {
        Some(path) => format!(
            "the solution so far is in {}, marked partial; no image was written",
            path.display()
        ),
        None => "nothing was written (--save-solution FILE.csv keeps the solution so far)".into(),
    };
    Interrupted {
        signal,
        what: format!(
            "radiosity stopped by {} after {} steps: {kept}",
            signal.name(),
            frame.solution.steps
        ),
    }
}

/// "412 steps in 7.3 s (56.4 steps/s), 0.99% of the emitted power unshot".
fn progress_line(solver: &Solver, elapsed: Duration) -> String {
    let steps = solver.steps();
    let seconds = elapsed.as_secs_f64();
    let rate = if seconds > 0.0 {
        format!("{:.1}", f64::from(steps) / seconds)
    } else {
        "-".into()
    };
    format!(
        "{steps} steps in {seconds:.1} s ({rate} steps/s), {:.2}% of the emitted power unshot",
        100.0 * solver.unshot_fraction()
    )
}

/// One frame of `plan.view`: the solution drawn by the renderer, or the scene's shading model
/// alone where there is none.
fn render(
    gpu: &GpuContext,
    budget: GpuMemoryBudget,
    scene: &Scene,
    plan: &Plan,
    frame: Option<&RadiosityFrame>,
) -> anyhow::Result<image::RgbaImage> {
    let mut renderer = Renderer::for_adapter(&gpu.adapter, &gpu.device, &gpu.queue);
    renderer.set_memory_budget(budget);
    // One frame: a specialised pipeline would cost more to build than it saves.
    renderer.set_specialisation(Specialisation::Generic);
    let target = RenderTarget::new(&gpu.device, plan.width, plan.height, Msaa::Off)?;
    let mode = match frame {
        Some(frame) => {
            renderer.set_radiosity(frame);
            DrawMode::for_view(plan.view, scene.settings.model)
        }
        None => DrawMode::Lit(scene.settings.model),
    };
    renderer.render(scene, mode, &target)?;
    Ok(target.read_rgba(&gpu.device, &gpu.queue)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::RadiositySettings;

    fn args(extra: &[&str]) -> RadiosityArgs {
        use clap::Parser;
        let mut all = vec![
            "shadelab",
            "radiosity",
            "--scene",
            "s.ron",
            "--out",
            "o.png",
        ];
        all.extend_from_slice(extra);
        match super::super::Cli::try_parse_from(all) {
            Ok(super::super::Cli {
                command: Some(super::super::Command::Radiosity(args)),
                ..
            }) => args,
            other => panic!("not a radiosity command: {other:?}"),
        }
    }

    fn plan(extra: &[&str], settings: &RadiositySettings) -> Result<Plan, String> {
        Plan::new(&args(extra), settings).map_err(|e| e.0)
    }

    #[test]
    fn flags_left_out_follow_the_scene_and_a_direct_scene_renders_radiosity() {
        let scene = RadiositySettings {
            method: FormFactorMethod::Raycast,
            stop: StopCriterion::Steps(40),
            view: RadiosityView::Direct,
            ..RadiositySettings::default()
        };
        let p = plan(&[], &scene).expect("valid");
        assert_eq!(p.method, FormFactorMethod::Raycast);
        assert_eq!(p.stop, StopCriterion::Steps(40));
        assert_eq!(p.view, RadiosityView::Radiosity);
        assert_eq!((p.width, p.height), (512, 512));
        let patches = RadiositySettings {
            view: RadiosityView::Patches,
            ..scene.clone()
        };
        assert_eq!(
            plan(&[], &patches).map(|p| p.view),
            Ok(RadiosityView::Patches)
        );
        let p = plan(
            &[
                "--until",
                "0.05",
                "--method",
                "hemicube",
                "--view",
                "direct-plus-indirect",
            ],
            &scene,
        )
        .expect("valid");
        assert_eq!(p.stop, StopCriterion::Unshot(0.05));
        assert_eq!(p.method, FormFactorMethod::Hemicube);
        assert_eq!(p.view, RadiosityView::DirectPlusIndirect);
    }

    #[test]
    fn zero_steps_is_direct_lighting_and_solves_only_to_save() {
        let settings = RadiositySettings {
            view: RadiosityView::Radiosity,
            ..RadiositySettings::default()
        };
        let p = plan(&["--steps", "0"], &settings).expect("valid");
        assert_eq!(p.view, RadiosityView::Direct);
        assert!(!p.solves());
        let p = plan(&["--steps", "0", "--save-solution", "s.csv"], &settings).expect("valid");
        assert!(p.solves());
        let err = plan(&["--steps", "0", "--view", "patches"], &settings).expect_err("refused");
        assert!(
            err.contains("--steps 0") && err.contains("patches"),
            "{err}"
        );
    }

    #[test]
    fn bad_values_are_named_with_the_valid_ones() {
        let s = RadiositySettings::default();
        let cases: [(&[&str], &[&str]); 8] = [
            (
                &["--steps", "5", "--until", "0.1"],
                &["--steps", "--until", "not both"],
            ),
            (&["--until", "1.5"], &["'1.5'", "between 0 and 1"]),
            (&["--until", "0"], &["'0'", "between 0 and 1"]),
            (&["--until", "lots"], &["'lots'"]),
            (&["--steps", "-3"], &["'-3'", "whole number"]),
            (
                &["--method", "photon"],
                &["'photon'", "hemicube or raycast"],
            ),
            (
                &["--view", "flat"],
                &[
                    "'flat'",
                    "direct, radiosity, direct-plus-indirect or patches",
                ],
            ),
            (
                &["--save-solution", "s.txt"],
                &["--save-solution", "s.txt", ".csv"],
            ),
        ];
        for (extra, expected) in cases {
            let err = plan(extra, &s).expect_err("refused");
            for text in expected {
                assert!(
                    err.contains(text),
                    "{extra:?}: '{text}' missing from: {err}"
                );
            }
        }
    }
}
