//! `shadelab bench`: what each shading model costs, measured headlessly with no vsync.
//!
//! A case is one scene at one size ([`cases`]). In each case the unlit baseline and every model
//! get warm-up frames, then take turns for the measured frames ([`sweep`]); the samples,
//! statistics and the CSV and JSON come from the shared core in [`crate::measure`], the table
//! for people from [`table`]. `--case radiosity` times radiosity shots instead of frames, with
//! its own rows ([`radiosity`]).

mod cases;
mod effects;
mod environment;
mod progress;
mod radiosity;
mod sweep;
mod table;

use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context;

use super::{BenchArgs, UsageError, parse_size};
use crate::render::GpuContext;

/// The full sweep: sphere detail (segments = rings), resolutions and light counts.
pub const SWEEP_DETAIL: [u32; 5] = [8, 32, 128, 512, 1024];
pub const SWEEP_SIZES: [(u32, u32); 3] = [(640, 360), (1280, 720), (1920, 1080)];
pub const SWEEP_LIGHTS: [usize; 3] = [1, 4, 8];
const FRAMES: u32 = 20;
const WARMUP: u32 = 3;

/// `--quick`: small enough to finish in seconds on a software adapter, debug build included.
pub const QUICK_DETAIL: [u32; 3] = [8, 64, 256];
pub const QUICK_SIZES: [(u32, u32); 1] = [(640, 360)];
pub const QUICK_LIGHTS: [usize; 2] = [1, 8];
const QUICK_FRAMES: u32 = 6;
const QUICK_WARMUP: u32 = 2;

const MAX_FRAMES: u32 = 10_000;
const MAX_WARMUP: u32 = 1_000;
/// `--repeat`'s most blocks: each adds a settling frame per mode, and 100 already give the
/// interval's ends to a few per mille.
const MAX_REPEAT: u32 = 100;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Table,
    Json,
    Csv,
}

pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    // Every argument is checked before the GPU is touched.
    let (format, out) = output_choice(args)?;
    // clap's `requires = "case"` lets these through beside --scene (which conflicts with
    // --case): say so rather than ignore them.
    if args.scene.is_some() && (args.lights.is_some() || args.detail.is_some()) {
        let flag = if args.lights.is_some() {
            "--lights"
        } else {
            "--detail"
        };
        return Err(UsageError(format!(
            "{flag} is for --case sphere-fill: --scene measures the file's own lights and \
             meshes, so leave {flag} out"
        ))
        .into());
    }
    if args.case.as_deref() == Some(cases::RADIOSITY) {
        return run_radiosity(args, format, out);
    }
    let frames = args
        .frames
        .unwrap_or(if args.quick { QUICK_FRAMES } else { FRAMES });
    if !(1..=MAX_FRAMES).contains(&frames) {
        return Err(UsageError(format!("bad --frames {frames}: expected 1..={MAX_FRAMES}")).into());
    }
    let warmup = args
        .warmup
        .unwrap_or(if args.quick { QUICK_WARMUP } else { WARMUP });
    if warmup > MAX_WARMUP {
        return Err(UsageError(format!("bad --warmup {warmup}: expected 0..={MAX_WARMUP}")).into());
    }
    let repeat = args.repeat.unwrap_or(1);
    if !(1..=MAX_REPEAT).contains(&repeat) {
        return Err(UsageError(format!(
            "bad --repeat {repeat}: expected 1..={MAX_REPEAT} (blocks of --frames frames per \
             model; {} or more give each ratio a 95 % interval)",
            crate::measure::ranking::MIN_BLOCKS
        ))
        .into());
    }
    let sizes: Vec<(u32, u32)> = match &args.size {
        Some(text) => vec![parse_size(text)?],
        None if args.case.as_deref() == Some(cases::SHADOWS) => vec![cases::SHADOW_SWEEP_SIZE],
        None if args.case.as_deref() == Some(cases::EFFECTS) => vec![effects::EFFECTS_SIZE],
        None if args.case.as_deref() == Some(cases::ENVIRONMENT) => {
            vec![environment::ENVIRONMENT_SIZE]
        }
        None if args.case.is_some() => vec![cases::SPHERE_FILL_SIZE],
        None if args.quick => QUICK_SIZES.to_vec(),
        None => SWEEP_SIZES.to_vec(),
    };
    let kinds = cases::parse_specialisations(&args.specialise)?;
    let cases = match (&args.scene, &args.case) {
        (Some(path), _) => cases::scene_file_cases(path, &sizes)?,
        (None, Some(name)) => cases::named_cases(name, args.lights, args.detail, &sizes)?,
        (None, None) => {
            // The sweep ends with the shadow and AO cases on shadows.ron, at one size (the
            // quick one, or 1280×720) unless --size gives another.
            let shadow_sizes = match (&args.size, args.quick) {
                (Some(_), _) | (None, true) => sizes.clone(),
                (None, false) => vec![cases::SHADOW_SWEEP_SIZE],
            };
            let mut all = cases::sweep_cases(args.quick, &sizes);
            all.extend(cases::shadow_cases(args.quick, &shadow_sizes));
            all
        }
    };
    let cases = cases::per_specialisation(cases, &kinds);

    let gpu = GpuContext::headless()?;
    if let Some(warning) = gpu.driver_warning() {
        eprintln!("shadelab: warning: {warning}");
    }
    let budget = args.gpu.budget_for(&gpu.device);
    let report = sweep::measure(&gpu, &cases, warmup, frames, repeat, budget)?;
    if args.case.as_deref() == Some(cases::ENVIRONMENT) {
        // Then the maps' preparation per image size, in a second table and the JSON.
        let preparation = environment::preparations(&gpu, args.quick, budget)?;
        return emit(
            format,
            out.as_deref(),
            || environment::with_environment_json(&report.to_json(), &cases, &preparation),
            || report.to_csv(),
            || table::to_table(&report) + &environment::preparation_table(&preparation),
        );
    }
    emit(
        format,
        out.as_deref(),
        || report.to_json(),
        || report.to_csv(),
        || table::to_table(&report),
    )
}

/// `--case radiosity`: the shots of a solution at each patch count, by each method. `--frames`
/// and `--warmup` count shots here.
fn run_radiosity(args: &BenchArgs, format: Format, out: Option<PathBuf>) -> anyhow::Result<()> {
    if args.size.is_some()
        || args.lights.is_some()
        || args.detail.is_some()
        || args.repeat.is_some()
    {
        return Err(UsageError(
            "--size, --lights, --detail and --repeat are for the frame cases: --case radiosity times shots \
             on assets/scenes/cornell-box.ron at its own patch counts"
                .into(),
        )
        .into());
    }
    let shots = args.frames.unwrap_or(if args.quick {
        radiosity::QUICK_SHOTS
    } else {
        radiosity::SHOTS
    });
    if !(1..=MAX_FRAMES).contains(&shots) {
        return Err(UsageError(format!(
            "bad --frames {shots} (shots per radiosity case): expected 1..={MAX_FRAMES}"
        ))
        .into());
    }
    let warmup = args.warmup.unwrap_or(if args.quick {
        radiosity::QUICK_WARMUP
    } else {
        radiosity::WARMUP
    });
    if warmup > MAX_WARMUP {
        return Err(UsageError(format!("bad --warmup {warmup}: expected 0..={MAX_WARMUP}")).into());
    }
    let scales: &[f32] = if args.quick {
        &radiosity::QUICK_SCALES
    } else {
        &radiosity::SCALES
    };
    let gpu = GpuContext::headless()?;
    if let Some(warning) = gpu.driver_warning() {
        eprintln!("shadelab: warning: {warning}");
    }
    let report = radiosity::measure(&gpu, scales, warmup, shots)?;
    emit(
        format,
        out.as_deref(),
        || report.to_json(),
        || report.to_csv(),
        || radiosity::to_table(&report),
    )
}

/// The JSON or CSV to `--out` (the table then to stdout) or to stdout.
fn emit(
    format: Format,
    out: Option<&Path>,
    json: impl Fn() -> String,
    csv: impl Fn() -> String,
    table: impl Fn() -> String,
) -> anyhow::Result<()> {
    match (out, format) {
        (Some(path), Format::Json) => write_file(path, &json())?,
        (Some(path), Format::Csv) => write_file(path, &csv())?,
        _ => {}
    }
    let stdout = match (out, format) {
        (None, Format::Json) => json(),
        (None, Format::Csv) => csv(),
        _ => table(),
    };
    let mut lock = std::io::stdout().lock();
    lock.write_all(stdout.as_bytes())
        .and_then(|()| lock.flush())
        .context("cannot write to stdout")?;
    Ok(())
}

/// What goes where: the format of stdout or of `--out`, checked before anything runs.
fn output_choice(args: &BenchArgs) -> Result<(Format, Option<PathBuf>), UsageError> {
    let flagged = if args.json {
        Some(Format::Json)
    } else if args.csv {
        Some(Format::Csv)
    } else {
        None
    };
    let Some(out) = &args.out else {
        return Ok((flagged.unwrap_or(Format::Table), None));
    };
    let by_extension = match out.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("json") => Some(Format::Json),
        Some(e) if e.eq_ignore_ascii_case("csv") => Some(Format::Csv),
        _ => None,
    };
    let format = match (flagged, by_extension) {
        (Some(flagged), Some(named)) if flagged != named => {
            let (flag, ext) = match flagged {
                Format::Csv => ("--csv", "csv"),
                _ => ("--json", "json"),
            };
            return Err(UsageError(format!(
                "bad --out '{}': {flag} writes {}, so the file name must end in .{ext}",
                out.display(),
                ext.to_uppercase()
            )));
        }
        (_, Some(named)) => named,
        _ => {
            return Err(UsageError(format!(
                "bad --out '{}': the file name must end in .json or .csv (the format to write)",
                out.display()
            )));
        }
    };
    crate::cli::check_destination(out, "--out")?;
    Ok((format, Some(out.clone())))
}

/// Writes the results atomically, so an interrupted bench never leaves half a file.
fn write_file(path: &Path, text: &str) -> anyhow::Result<()> {
    crate::files::write_atomically(path, text.as_bytes())
        .with_context(|| format!("cannot write the results to {}", path.display()))
}
