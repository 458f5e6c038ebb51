use std::path::PathBuf;

use clap::builder::PossibleValuesParser;
use clap::{Args, Parser, Subcommand, ValueEnum};

use super::UsageError;
use super::gpu_memory::GpuMemoryArg;
use crate::scene::TermView;
use crate::shading::ShadingModel;

/// The largest side `--size` accepts; the adapter's own limit is checked too.
pub const MAX_SIDE: u32 = 16384;

#[derive(Debug, Parser)]
#[command(
    name = "shadelab",
    version,
    about = "A lighting explorer: classic shading models, verified and measured"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Without a command, shadelab opens the explorer window with these options.
    #[command(flatten)]
    pub window: WindowArgs,
}

/// Options of the explorer window.
#[derive(Debug, Args, Clone, Default)]
pub struct WindowArgs {
    /// Open this scene file (RON) instead of the last session's scene.
    #[arg(long, value_name = "FILE")]
    pub scene: Option<PathBuf>,
    /// Start from the default scene and settings, ignoring saved state.
    #[arg(long)]
    pub reset: bool,
    /// Present frames as fast as they render instead of waiting for the display (uncapped frame
    /// times; the present mode is fixed at start).
    #[arg(long)]
    pub no_vsync: bool,
    /// Save a screenshot of the window after N frames to FILE, then exit (for CI).
    #[arg(long, num_args = 2, value_names = ["N", "FILE"])]
    pub screenshot_after: Vec<String>,
    /// Read the WGSL shaders from DIR and reload each one when it changes (live editing; a
    /// shader that fails to compile shows its error and the last good one keeps drawing). A
    /// debug build run where it was built does this with the repository's shaders/ by
    /// default; otherwise the shaders built into the binary are used.
    #[arg(long, value_name = "DIR")]
    pub shader_dir: Option<PathBuf>,
    #[command(flatten)]
    pub gpu: GpuMemoryArg,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render a scene to a PNG file, without a window.
    Render(RenderArgs),
    /// Measure what each shading model costs on the GPU, without a window or vsync.
    #[command(long_about = BENCH_ABOUT)]
    Bench(BenchArgs),
    /// Solve the scene's global illumination by radiosity and render the solution to a PNG
    /// file, without a window.
    #[command(long_about = RADIOSITY_ABOUT)]
    Radiosity(RadiosityArgs),
}

const RADIOSITY_ABOUT: &str = "Solve the scene's global illumination by radiosity and render \
the solution to a PNG file, without a window.

Progressive refinement (Cohen, Chen, Wallace & Greenberg 1988): each step shoots the patch with
the most unshot power to every patch it sees. The patches are the objects' meshes split by each
object's patch_subdivision; a material's diffuse colour is its reflectance and its emission
what it emits. Progress (steps, the share of the emitted power still unshot, steps per second)
goes to stderr. Left out, the stop criterion, method and view are the scene's
settings.radiosity.

Ctrl+C or SIGTERM stops the solve between shots: --save-solution is still written, with the
solution so far and '# status: partial' in its header; no image is written, and the exit code is
130 (Ctrl+C) or 143 (SIGTERM).

Example: shadelab radiosity --scene assets/scenes/cornell-box.ron --out box.png";

#[derive(Debug, Args)]
pub struct RadiosityArgs {
    /// Scene file (RON), e.g. assets/scenes/cornell-box.ron. Something in it must emit (a
    /// material's emission), and every reflectance (diffuse colour) must be below 1.
    #[arg(long, value_name = "FILE")]
    pub scene: PathBuf,
    /// Stop after N shots (default: the scene's stop criterion). --steps 0 renders direct
    /// lighting only: the scene's shading model and lights, no solution.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub steps: Option<String>,
    /// Stop once the unshot power is below FRACTION of the power emitted, 0 < FRACTION < 1
    /// (e.g. 0.01); instead of --steps.
    #[arg(long, value_name = "FRACTION", allow_negative_numbers = true)]
    pub until: Option<String>,
    /// How form factors are computed: hemicube (the scene drawn on the GPU from each shooting
    /// patch) or raycast (rays on the CPU, the reference). Default: the scene's.
    #[arg(long, value_name = "METHOD")]
    pub method: Option<String>,
    /// What the image shows: radiosity (the solution per vertex, Gouraud-interpolated),
    /// direct (the shading model's local lighting), direct-plus-indirect (local lighting plus
    /// the solution's indirect part) or patches (each patch flat in its radiosity). Default:
    /// the scene's view, or radiosity where the scene's is direct.
    #[arg(long, value_name = "VIEW")]
    pub view: Option<String>,
    /// Image size in pixels, WIDTHxHEIGHT.
    #[arg(long, value_name = "WxH", default_value = "512x512")]
    pub size: String,
    /// Output PNG file.
    #[arg(long, value_name = "FILE.png")]
    pub out: PathBuf,
    /// Also write the solution's radiosity per vertex to FILE as CSV (see the README for the
    /// columns); written even when the solve is stopped by Ctrl+C or SIGTERM, marked partial.
    #[arg(long, value_name = "FILE.csv")]
    pub save_solution: Option<PathBuf>,
    #[command(flatten)]
    pub gpu: GpuMemoryArg,
}

const BENCH_ABOUT: &str =
    "Measure what each shading model costs on the GPU, without a window or vsync.

Sweeps the shading models and an unlit baseline (depth + a constant colour: the
rasterisation floor) over a sphere's mesh detail (8x8 to 1024x1024), the resolution
(640x360, 1280x720, 1920x1080) and the light count (1, 4, 8). In each case every model gets
warm-up frames, then the models take turns frame by frame for the measured frames, so a
change in the machine's load hits all of them alike.

The sweep ends with the shadows cases (those of --case shadows), at one size (1280x720, or
--size): assets/scenes/shadows.ron with no shadows, shadow maps at 256 to 4096 texels, each
PCF kernel at 2048, SSAO alone, and maps with SSAO, each timing the unlit baseline, Phong and
Gouraud. --quick ends with three, at 640x360: no shadows, maps at 1024 (hard), maps at 2048
(5x5) with SSAO.

Per model and case: the GPU time of every timed span of the frame (timestamp queries), by
name: the scene pass (scene), the shadow-map depth passes (shadow: one per directional or
spot light, six per point light) and SSAO's passes (ssao; the unlit baseline runs none),
each as its median (gpu_ms.NAME), p95 (gpu_ms_p95.NAME) and passes per frame (passes.NAME);
the wall time per frame (submit to completion, on the CPU clock), the renderer's CPU time per
frame (prepare + encode), the vertex and fragment shader invocations and the clipper's
primitives (pipeline statistics), and the scene pass's GPU time as a ratio to the unlit
baseline. Then the case's shadow and AO settings (shadow_technique, shadow_resolution,
shadow_kernel, ao_technique). What the adapter cannot measure, or a pass that did not run, is
reported as not supported, null or an empty field, never as zero.

--repeat N measures each case N times over, in N blocks: in each block every model draws a
settling frame and then --frames frames in a row, the models' order rotated by one from block
to block, so that a machine that slows down or speeds up meanwhile hits every model alike.
Per block, a model's scene-pass GPU time (the median of its frames) and its process CPU time
per frame are divided by the unlit baseline's in the same block; each ratio is reported as
the median of the blocks' ratios (ratio_to_unlit, process_cpu_ratio_to_unlit) with a 95 %
interval (…_low, …_high: a bootstrap over the blocks with a fixed seed, so the same
measurements always give the same interval; 5 blocks or more, null below), and the table
writes it \"2.13× [2.05, 2.21]\", followed for each case by the models cheapest first, ranked
only where their intervals do not overlap (the window's Measure says it in the same words).
Without --repeat the models take turns frame by frame in one block.

process_cpu_ms is the process's user + system CPU time per frame (getrusage, every thread),
measured around each frame and summed over the block. On a software adapter (Mesa's
llvmpipe) it is the headline figure: the rasteriser runs on this process's threads, so
its CPU time is the frame's work in cycles actually run, and another program taking a core
stops that clock instead of stretching the figure, as it stretches wall-clock and timestamp
times. On a real GPU the CPU time is only the driver's and the renderer's share: there the
GPU time (timestamps) is the headline. frame_ms_median is the whole frame on the wall clock
(prepare + encode, then submit until the GPU is done).

--case effects measures the window's effects on their own example: assets/scenes/shadows.ron
at 1400x880 with its own settings, and with each effect off in turn: none, shadow maps only,
SSAO only, both, and shadow maps with each other PCF kernel; each with the camera still and
orbiting (0.5 degrees a frame about the point it looks at, a new view every frame), and both
effects with the spot light moving (its map must be drawn again each frame). Each case times
the unlit baseline and the scene's model; the rows hold the scene pass, the shadow and SSAO
spans, the process CPU time per frame and the frame's total.

--case environment measures the environment's light (issue 24): sphere-fill's sphere at
1280x720 (or --size; --lights and --detail as for sphere-fill) with every model and the unlit
baseline, under no environment and the point light (the baseline case), the shipped lobby with
no point light, the lobby and the light, and the lobby as the background too (the sky is drawn
in the scene pass, so it adds to the scene span). The warm-up prepares the maps: every measured
frame is steady, its environment span skipped. Rows as the other cases', with the
environment's source and background in the JSON (environment, background). A second table
(JSON: environment_preparation; not in the CSV) times the preparation itself: the GPU time of
the environment span in a frame after the environment changed, for procedural skies of
256x128, 512x256, 1024x512 and 2048x1024 (two skies of each size take turns, so each frame
prepares afresh; the first is a warm-up), 10 preparations each, median and p95, beside the
maps' GPU memory and sizes (--quick: the two smaller sizes, 2 each). Where the adapter has no
timestamp queries it says so.

--case radiosity times radiosity shots instead of frames: the Cornell box with every
object's patch_subdivision x0.5, x1, x2 and x4 (229 to 14,656 patches), hemicube against ray
cast, the wall time per shot (form factors and the update) and the hemicube's GPU time per
shot. It is not part of the sweep: its rows are shots, not frames, with their own columns.

Output: a table on stdout (adapter and backend in its header), progress on stderr. With
--json or --csv, JSON or CSV goes to stdout instead; with --out FILE it goes to FILE and the
table still goes to stdout.";

#[derive(Debug, Args)]
pub struct BenchArgs {
    /// A small sweep (3 meshes, 640x360, 1 and 8 lights, few frames, 3 shadows.ron cases):
    /// seconds, not minutes.
    #[arg(long)]
    pub quick: bool,
    /// Measured frames per model and case (default: 20, quick: 6).
    #[arg(long, value_name = "N")]
    pub frames: Option<u32>,
    /// Unmeasured warm-up frames per model and case (default: 3, quick: 2).
    #[arg(long, value_name = "N")]
    pub warmup: Option<u32>,
    /// Measure every case N times over, in blocks of --frames frames per model with the
    /// models' order rotated per block, and report each ratio to the unlit baseline as the
    /// median over the blocks with a 95 % interval (5 blocks or more); 1..=100, default 1.
    #[arg(long, value_name = "N")]
    pub repeat: Option<u32>,
    /// Measure at this size only, WIDTHxHEIGHT, instead of the sweep's resolutions.
    #[arg(long, value_name = "WxH")]
    pub size: Option<String>,
    /// Measure this scene file (RON) with every model, its own meshes and lights, instead of
    /// the sphere sweep.
    #[arg(long, value_name = "FILE", conflicts_with = "case")]
    pub scene: Option<PathBuf>,
    /// Measure a named case instead of the sweep: sphere-fill (a 64×64 sphere filling 85 % of
    /// a 1920×1080 frame's height, point lights in front of it), or shadows
    /// (assets/scenes/shadows.ron at 1280×720 with no shadows, shadow maps at 256…4096 texels,
    /// each PCF kernel at 2048, SSAO, and maps with SSAO; the unlit baseline, Phong and
    /// Gouraud; the shadow and AO passes timed on their own), or effects (shadows.ron at
    /// 1400×880 with its own settings and each effect off in turn, the camera still and
    /// orbiting, and with a light moving), or environment (sphere-fill's sphere at 1280×720
    /// under no environment, the shipped lobby, the lobby and a light, and the lobby as the
    /// background, every model; then the maps' preparation time per image size, 256×128 to
    /// 2048×1024), or radiosity (the time per
    /// shot of assets/scenes/cornell-box.ron with every object's patch_subdivision ×0.5, ×1,
    /// ×2 and ×4, hemicube against ray cast, and the hemicube's GPU time per shot; --frames and
    /// --warmup count shots, default 10 and 2; with --quick ×0.5 and ×1, 3 shots).
    #[arg(long, value_name = "NAME")]
    pub case: Option<String>,
    /// Point lights in --case, 1..=8 (default 1).
    #[arg(long, value_name = "N", requires = "case")]
    pub lights: Option<usize>,
    /// The sphere's segments and rings in --case, 4..=1024 (default 64: 4,225 vertices; 128
    /// has 16,641).
    #[arg(long, value_name = "N", requires = "case")]
    pub detail: Option<u32>,
    /// Which pipelines draw: generic (one per model, any scene), constants (specialised for the
    /// scene's lights, term view, output and energy normalisation by generated WGSL constants)
    /// or overrides (the same by pipeline-overridable constants). A comma-separated list
    /// measures each in turn, e.g. generic,constants.
    #[arg(long, value_name = "LIST", default_value = "constants")]
    pub specialise: String,
    /// Write JSON (to stdout, or to --out FILE) instead of the table.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Write CSV, one row per model and case (to stdout, or to --out FILE) instead of the table.
    #[arg(long)]
    pub csv: bool,
    /// Write the JSON or CSV to FILE, whose name ends in .json or .csv (the format, which
    /// --json/--csv must match); the table still goes to stdout. FILE must be a regular file, a
    /// symlink to one or new: a device, FIFO or directory is refused.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub gpu: GpuMemoryArg,
}

#[derive(Debug, Args)]
pub struct RenderArgs {
    /// Scene file (RON); the thesis scene (pearl cube and lamp) when left out.
    #[arg(long, value_name = "FILE")]
    pub scene: Option<PathBuf>,
    /// Shading model (default: the scene's); the help lists every one.
    #[arg(long, value_name = "MODEL", help = model_help())]
    pub model: Option<String>,
    /// Library material for every object, by kebab-case name (pearl, black-rubber, ...).
    #[arg(long, value_name = "NAME")]
    pub material: Option<String>,
    /// Image size in pixels, WIDTHxHEIGHT.
    #[arg(long, value_name = "WxH", default_value = "800x600")]
    pub size: String,
    /// Antialias with 4 samples per pixel (GPU renders only).
    #[arg(long)]
    pub msaa: bool,
    /// Shadows: off, map (shadow maps on the GPU) or traced (hard shadows ray-traced by the
    /// CPU reference, which then renders the whole image). Default: the scene's
    /// `shadows.technique`.
    #[arg(long, value_enum, value_name = "HOW")]
    pub shadows: Option<ShadowsFlag>,
    /// Ambient occlusion: off, ssao (screen-space, on the GPU) or traced (cosine-weighted
    /// hemisphere rays, 256 per point, by the CPU reference, which then renders the whole
    /// image). Default: the scene's `ambient_occlusion.technique`.
    #[arg(long, value_enum, value_name = "HOW")]
    pub ao: Option<AoFlag>,
    /// Hemisphere rays per point for --ao traced, 1..=65536, rounded to a square (default
    /// 256); the AO factor's Monte Carlo error is at most 0.5/√N.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=65536))]
    pub ao_samples: Option<u32>,
    /// What the image shows: the full equation, one term, the normals, the shadow factor or
    /// the AO factor (default: the scene's `term`).
    #[arg(long, value_name = "TERM", value_parser = term_parser())]
    pub term: Option<String>,
    /// Output PNG file.
    #[arg(long, value_name = "FILE.png")]
    pub out: PathBuf,
    #[command(flatten)]
    pub gpu: GpuMemoryArg,
}

/// `--shadows`. A traced render goes through the CPU reference as a whole, so with `traced`
/// an `--ao` left out follows the scene as traced AO (if the scene has SSAO) or off.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ShadowsFlag {
    Off,
    Map,
    Traced,
}

/// `--ao`; see [`ShadowsFlag`] for how `traced` combines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum AoFlag {
    Off,
    Ssao,
    Traced,
}

/// `--term`'s values: every term view's name.
fn term_parser() -> PossibleValuesParser {
    PossibleValuesParser::new(TermView::ALL.map(TermView::label))
}

/// `--model`'s help, from the models there are: "Shading model: phong, blinn-phong, … or toon
/// (default: the scene's)".
fn model_help() -> String {
    let names = ShadingModel::ALL.map(ShadingModel::name);
    let list = match names.split_last() {
        Some((last, [])) => (*last).to_owned(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    };
    format!("Shading model: {list} (default: the scene's)")
}

/// `"800x600"` → (800, 600).
pub fn parse_size(text: &str) -> Result<(u32, u32), UsageError> {
    let bad = || {
        UsageError(format!(
            "bad --size '{text}': expected WIDTHxHEIGHT with each side 1..={MAX_SIDE}, e.g. 800x600"
        ))
    };
    let (w, h) = text.trim().split_once(['x', 'X', '×']).ok_or_else(bad)?;
    let side = |s: &str| {
        s.trim()
            .parse::<u32>()
            .ok()
            .filter(|v| (1..=MAX_SIDE).contains(v))
    };
    Ok((side(w).ok_or_else(bad)?, side(h).ok_or_else(bad)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_help_names_every_model() {
        let help = model_help();
        for model in ShadingModel::ALL {
            assert!(
                help.contains(model.name()),
                "{} missing: {help}",
                model.name()
            );
        }
        let last = ShadingModel::ALL[ShadingModel::ALL.len() - 1].name();
        assert!(help.contains(&format!(" or {last} (default")), "{help}");
    }

    #[test]
    fn sizes() {
        assert_eq!(parse_size("800x600").ok(), Some((800, 600)));
        assert_eq!(parse_size("64X32").ok(), Some((64, 32)));
        for bad in ["800", "0x600", "axb", "800x", "99999x10", "-1x5"] {
            let err = parse_size(bad).expect_err(bad);
            assert!(err.0.contains(bad), "{err}");
        }
    }
}
