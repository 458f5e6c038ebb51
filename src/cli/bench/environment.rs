//! `--case environment` (issue 24): what lighting by the environment costs each model, and what
//! preparing an environment's maps costs per image size.
//!
//! The frame cases are sphere-fill's sphere (the case the other per-model comparisons use: one
//! object, most of the frame lit, so the scene pass is the lit fragments' cost and the
//! background's share is small and known) under no environment and one light (the baseline),
//! the shipped lobby and no light, the lobby and the light, that with the lobby as the
//! background, and the lobby alone with the specular sampled (`SpecularMethod::Sampled`). Their
//! measured frames are steady: the warm-up prepares the maps, so the `environment` span is
//! skipped in every measured frame.
//!
//! The preparation rows time the `environment` span itself, in frames of their own, for
//! procedural skies of each size: two skies of a size (the sun on opposite sides) take turns,
//! so every timed preparation starts afresh; the first preparation (new textures, the DFG
//! table) is a warm-up. Each is prepared as the window prepares, a slice of
//! [`WINDOW_SLICE_SAMPLES`] a frame, and its time is the span summed over its frames.

use std::path::{Path, PathBuf};

use anyhow::Context as _;

use super::cases::{Case, sphere_fill_scene};
use crate::measure::stats::{median, percentile};
use crate::measure::{format_ms as ms, timed_frame};
use crate::render::environment::{
    ENVIRONMENT_SPAN, EnvironmentMapSettings, MapSizes, WINDOW_SLICE_SAMPLES,
};
use crate::render::{DrawMode, GpuContext, GpuMemoryBudget, GpuTime, Msaa, RenderTarget, Renderer};
use crate::scene::environment::{
    EnvironmentBackground, ProceduralSky, ShippedEnvironment, SpecularMethod,
};
use crate::scene::{EnvironmentImage, EnvironmentSource, Scene};
use crate::shading::ShadingModel;

/// The frame cases' size unless --size says otherwise.
pub const ENVIRONMENT_SIZE: (u32, u32) = (1280, 720);
/// The preparation rows' image heights (widths twice these): 256×128 to 2048×1024.
pub const PREPARATION_HEIGHTS: [u32; 4] = [128, 256, 512, 1024];
pub const QUICK_PREPARATION_HEIGHTS: [u32; 2] = [128, 256];
/// Timed preparations per size.
pub const PREPARATIONS: u32 = 10;
pub const QUICK_PREPARATIONS: u32 = 2;
/// The environment the frame cases use.
const LOBBY: ShippedEnvironment = ShippedEnvironment::Lobby;
/// The preparation frames' own size: their scene pass is not what they time.
const PREPARATION_FRAME: (u32, u32) = (64, 36);

/// The five frame cases at each size, each timing the unlit baseline and every model.
pub fn environment_cases(lights: usize, detail: u32, sizes: &[(u32, u32)]) -> Vec<Case> {
    let plural = if lights == 1 { "" } else { "s" };
    let variants = [
        (
            format!("environment: none, {lights} light{plural}"),
            false,
            true,
            false,
            SpecularMethod::Prefiltered,
        ),
        (
            format!("environment: {}, no light", LOBBY.name()),
            true,
            false,
            false,
            SpecularMethod::Prefiltered,
        ),
        (
            format!("environment: {} + {lights} light{plural}", LOBBY.name()),
            true,
            true,
            false,
            SpecularMethod::Prefiltered,
        ),
        (
            format!(
                "environment: {} + {lights} light{plural}, background environment",
                LOBBY.name()
            ),
            true,
            true,
            true,
            SpecularMethod::Prefiltered,
        ),
        // The specular's other method: the lobe sampled at 64 directions a pixel.
        (
            format!("environment: {}, no light, sampled specular", LOBBY.name()),
            true,
            false,
            false,
            SpecularMethod::Sampled,
        ),
    ];
    let mut cases = Vec::new();
    for (name, lobby, lit, background, specular) in variants {
        let mut scene = sphere_fill_scene(lights, detail);
        if !lit {
            scene.lights.clear();
        }
        if lobby {
            scene.settings.environment.source = EnvironmentSource::Shipped(LOBBY);
        }
        if background {
            scene.settings.environment.background = EnvironmentBackground::Environment;
        }
        scene.settings.environment.specular = specular;
        for &size in sizes {
            cases.push(Case::timed(name.clone(), scene.clone(), size));
        }
    }
    cases
}

/// What the table and JSON say of a frame case's environment: its source and background.
pub fn describe(scene: &Scene) -> (String, &'static str) {
    let e = &scene.settings.environment;
    let source = match &e.source {
        EnvironmentSource::None => "none".to_owned(),
        EnvironmentSource::Sky => "sky".to_owned(),
        EnvironmentSource::Shipped(s) => s.name().to_owned(),
        EnvironmentSource::File(p) => p.display().to_string(),
    };
    let background = match e.background {
        EnvironmentBackground::Colour => "colour",
        EnvironmentBackground::Environment => "environment",
    };
    (source, background)
}

/// One image size's preparations.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PreparationRow {
    pub width: u32,
    pub height: u32,
    /// The maps' GPU memory (`MapSizes::needs`, summed) and their sizes.
    pub map_bytes: u64,
    pub specular_side: u32,
    pub specular_mips: u32,
    pub irradiance_side: u32,
    /// Preparations timed, and the GPU time of each (empty where not measured).
    pub preparations: u32,
    pub gpu_ms: Vec<f64>,
    pub gpu_ms_median: Option<f64>,
    pub gpu_ms_p95: Option<f64>,
    /// Render passes per preparation (over all its frames).
    pub passes: Option<u32>,
    /// Frames per preparation, a slice of [`WINDOW_SLICE_SAMPLES`] each, as the window
    /// prepares; `gpu_ms` is their spans summed.
    pub frames: Option<u32>,
    /// The slowest frame's `environment` span: what one frame of the window spends on it.
    pub slice_gpu_ms_max: Option<f64>,
    /// The preparation frames' wall time, submit to completion, summed (includes their scene
    /// passes).
    pub wall_ms_median: Option<f64>,
    /// Why a time is missing, for people; None where every preparation was timed.
    pub note: Option<String>,
}

/// Removes the skies written for the preparations, however the run ends.
struct TempDir(PathBuf);

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// `sky` as a Radiance .hdr file (the renderer reads environments from files or the shipped
/// set; a file lets the bench give it an image of any size).
fn write_hdr(path: &Path, image: &EnvironmentImage) -> anyhow::Result<()> {
    let pixels: Vec<image::Rgb<f32>> = image
        .texels
        .iter()
        .map(|t| image::Rgb([t.x, t.y, t.z]))
        .collect();
    // Encoded in memory, then written: a full disk is an error here, not an empty file.
    let mut bytes = Vec::new();
    image::codecs::hdr::HdrEncoder::new(&mut bytes)
        .encode(&pixels, image.width as usize, image.height as usize)
        .with_context(|| format!("cannot encode the bench's sky {}", path.display()))?;
    std::fs::write(path, bytes)
        .with_context(|| format!("cannot write the bench's sky {}", path.display()))
}

/// The preparation rows `--case environment` adds (fewer sizes and preparations with --quick).
pub fn preparations(
    gpu: &GpuContext,
    quick: bool,
    budget: GpuMemoryBudget,
) -> anyhow::Result<Vec<PreparationRow>> {
    if quick {
        measure_preparations(gpu, &QUICK_PREPARATION_HEIGHTS, QUICK_PREPARATIONS, budget)
    } else {
        measure_preparations(gpu, &PREPARATION_HEIGHTS, PREPARATIONS, budget)
    }
}

/// Times `count` preparations of skies `2·h × h` for each height: each frame alternates the
/// two skies of its size, so each prepares the maps afresh.
pub fn measure_preparations(
    gpu: &GpuContext,
    heights: &[u32],
    count: u32,
    budget: GpuMemoryBudget,
) -> anyhow::Result<Vec<PreparationRow>> {
    let dir =
        TempDir(std::env::temp_dir().join(format!("shadelab-bench-env-{}", std::process::id())));
    std::fs::create_dir_all(&dir.0)
        .with_context(|| format!("cannot make the bench's folder {}", dir.0.display()))?;
    let mut renderer = Renderer::for_adapter(&gpu.adapter, &gpu.device, &gpu.queue);
    renderer.set_memory_budget(budget);
    renderer.set_environment_slice_budget(Some(WINDOW_SLICE_SAMPLES));
    let (w, h) = PREPARATION_FRAME;
    let target = RenderTarget::new(&gpu.device, w, h, Msaa::Off)?;
    let mode = DrawMode::Lit(ShadingModel::Phong);
    let max = gpu.device.limits().max_texture_dimension_2d;
    let mut rows = Vec::new();
    for &height in heights {
        let skies = [0.0, 180.0].map(|turn| {
            let sky = ProceduralSky {
                sun_azimuth_deg: ProceduralSky::default().sun_azimuth_deg + turn,
                ..ProceduralSky::default()
            };
            sky.image(height)
        });
        let mut paths = Vec::new();
        for (i, image) in skies.iter().enumerate() {
            let path = dir.0.join(format!("sky-{height}-{i}.hdr"));
            write_hdr(&path, image)?;
            paths.push(path);
        }
        let width = 2 * height;
        let sizes = MapSizes::of(width, height, &EnvironmentMapSettings::default()).fitted(max);
        eprintln!("environment preparation {width}×{height}: {count} preparations");
        let mut scene = sphere_fill_scene(1, 16);
        let mut times = Vec::new();
        let mut walls = Vec::new();
        let mut worst_slice: Option<f64> = None;
        let mut passes = None;
        let mut frames = None;
        let mut note = None;
        // Preparation 0 is the warm-up: the size's textures (and the first time the DFG table).
        for preparation in 0..=count {
            let path = &paths[preparation as usize % 2];
            scene.settings.environment.source = EnvironmentSource::File(path.clone());
            // A slice a frame, as the window prepares: the frames until the maps are whole.
            let (mut ms, mut wall, mut passes_of, mut frames_of) = (0.0, 0.0, 0, 0);
            let mut timed = true;
            loop {
                let times_of_frame = timed_frame(&mut renderer, &scene, mode, &target)?;
                let measured: Vec<_> = renderer.wait_measurements()?.collect();
                frames_of += 1;
                wall += times_of_frame.wall_ms;
                let span = measured
                    .iter()
                    .rev()
                    .find_map(|m| m.span(ENVIRONMENT_SPAN).cloned());
                match span {
                    Some(span) => {
                        passes_of += span.passes;
                        match span.time {
                            GpuTime::Measured(t) => {
                                ms += t.ms();
                                if preparation > 0 {
                                    worst_slice = Some(worst_slice.unwrap_or(0.0).max(t.ms()));
                                }
                            }
                            GpuTime::Unsupported { adapter } => {
                                timed = false;
                                note = Some(format!("timestamps not supported by {adapter}"));
                            }
                            GpuTime::OverCapacity { untimed_passes } => {
                                timed = false;
                                note = Some(format!(
                                    "not timed: {untimed_passes} passes past the frame's timed \
                                     passes"
                                ));
                            }
                        }
                    }
                    None if measured.is_empty() => {
                        timed = false;
                        note = Some(format!(
                            "not supported: {} gives no measurements",
                            renderer.measurement_support().adapter
                        ));
                    }
                    None => {
                        let why = measured
                            .iter()
                            .find_map(|m| m.skipped(ENVIRONMENT_SPAN))
                            .unwrap_or("no environment pass ran");
                        anyhow::bail!(
                            "environment preparation {width}×{height}: frame {frames_of} of a \
                             preparation recorded no slice of it ({why})"
                        );
                    }
                }
                if renderer.environment_progress().is_none() {
                    break;
                }
            }
            if preparation == 0 {
                continue;
            }
            walls.push(wall);
            passes = Some(passes_of);
            frames = Some(frames_of);
            if timed {
                times.push(ms);
            }
        }
        rows.push(PreparationRow {
            width,
            height,
            map_bytes: sizes.bytes(),
            specular_side: sizes.specular,
            specular_mips: sizes.specular_mips,
            irradiance_side: sizes.irradiance,
            preparations: count,
            gpu_ms_median: median(&times),
            gpu_ms_p95: percentile(&times, 95.0),
            gpu_ms: times,
            passes,
            frames,
            slice_gpu_ms_max: worst_slice,
            wall_ms_median: median(&walls),
            note,
        });
    }
    Ok(rows)
}

/// The preparation rows as a small table of their own, after the frame cases'.
pub fn preparation_table(rows: &[PreparationRow]) -> String {
    let mut out = String::from(
        "\nEnvironment preparation (the `environment` span summed over a preparation's frames, \
         a slice a frame as the window prepares; a fresh preparation each time; procedural \
         skies; GPU ms median (p95); the slowest frame's span):\n",
    );
    let header = [
        "image",
        "maps MiB",
        "specular",
        "irradiance",
        "preps",
        "passes",
        "frames",
        "GPU ms",
        "slice ms max",
        "wall ms",
    ];
    let mut lines: Vec<[String; 10]> = vec![header.map(str::to_owned)];
    for r in rows {
        lines.push([
            format!("{}×{}", r.width, r.height),
            format!("{:.1}", r.map_bytes as f64 / (1024.0 * 1024.0)),
            format!("{}² × {} mips", r.specular_side, r.specular_mips),
            format!("{}²", r.irradiance_side),
            r.preparations.to_string(),
            r.passes.map_or_else(|| "n/a".into(), |p| p.to_string()),
            r.frames.map_or_else(|| "n/a".into(), |f| f.to_string()),
            match (r.gpu_ms_median, r.gpu_ms_p95) {
                (Some(m), Some(p)) => format!("{} ({})", ms(m), ms(p)),
                _ => format!("n/a ({})", r.note.as_deref().unwrap_or("not measured")),
            },
            r.slice_gpu_ms_max.map_or_else(|| "n/a".into(), ms),
            r.wall_ms_median.map_or_else(|| "n/a".into(), ms),
        ]);
    }
    let widths: Vec<usize> = (0..10)
        .map(|c| {
            lines
                .iter()
                .map(|l| l[c].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    for line in &lines {
        let cells: Vec<String> = line
            .iter()
            .zip(&widths)
            .enumerate()
            .map(|(c, (cell, &w))| {
                if c == 0 || c == 2 || c == 7 {
                    format!("{cell:<w$}")
                } else {
                    format!("{cell:>w$}")
                }
            })
            .collect();
        out.push_str(cells.join("  ").trim_end());
        out.push('\n');
    }
    out
}

/// The frame report's JSON with each row's environment and the preparation rows added.
pub fn with_environment_json(json: &str, cases: &[Case], preparation: &[PreparationRow]) -> String {
    // The report's own JSON and rows of numbers and strings: both always (de)serialise.
    let Ok(mut value) = serde_json::from_str::<serde_json::Value>(json) else {
        return json.to_owned();
    };
    if let Some(rows) = value["rows"].as_array_mut() {
        for row in rows {
            let case = row["case"].as_u64().and_then(|i| cases.get(i as usize));
            if let Some(case) = case {
                let (source, background) = describe(&case.scene);
                row["environment"] = source.into();
                row["background"] = background.into();
            }
        }
    }
    value["environment_preparation"] = serde_json::to_value(preparation).unwrap_or_default();
    serde_json::to_string_pretty(&value).unwrap_or_default() + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::timed_modes;

    #[test]
    fn the_cases_are_the_baseline_the_lobby_alone_with_the_light_as_background_and_sampled() {
        let cases = environment_cases(1, 64, &[ENVIRONMENT_SIZE]);
        let found: Vec<(String, usize, String, &str)> = cases
            .iter()
            .map(|c| {
                let (source, background) = describe(&c.scene);
                (c.name.clone(), c.scene.lights.len(), source, background)
            })
            .collect();
        let expect = |name: &str, lights, source: &str, background| {
            (name.to_owned(), lights, source.to_owned(), background)
        };
        assert_eq!(
            found,
            [
                expect("environment: none, 1 light", 1, "none", "colour"),
                expect("environment: lobby, no light", 0, "lobby", "colour"),
                expect("environment: lobby + 1 light", 1, "lobby", "colour"),
                expect(
                    "environment: lobby + 1 light, background environment",
                    1,
                    "lobby",
                    "environment"
                ),
                expect(
                    "environment: lobby, no light, sampled specular",
                    0,
                    "lobby",
                    "colour"
                ),
            ]
        );
        let sampled: Vec<bool> = cases
            .iter()
            .map(|c| c.scene.settings.environment.specular == SpecularMethod::Sampled)
            .collect();
        assert_eq!(sampled, [false, false, false, false, true]);
        assert!(cases.iter().all(|c| c.modes == timed_modes()));
    }

    #[test]
    fn the_preparation_sizes_are_256_to_2048_wide_and_memory_grows_with_them() {
        let widths = PREPARATION_HEIGHTS.map(|h| 2 * h);
        assert_eq!(widths, [256, 512, 1024, 2048]);
        let bytes = PREPARATION_HEIGHTS
            .map(|h| MapSizes::of(2 * h, h, &EnvironmentMapSettings::default()).bytes());
        assert!(bytes.windows(2).all(|w| w[0] < w[1]), "{bytes:?}");
    }

    #[test]
    fn a_missing_time_is_said_not_written_as_zero() {
        let row = PreparationRow {
            width: 256,
            height: 128,
            map_bytes: 3 << 20,
            specular_side: 64,
            specular_mips: 6,
            irradiance_side: 32,
            preparations: 2,
            gpu_ms: Vec::new(),
            gpu_ms_median: None,
            gpu_ms_p95: None,
            passes: None,
            frames: None,
            slice_gpu_ms_max: None,
            wall_ms_median: Some(1.5),
            note: Some("timestamps not supported by Test".into()),
        };
        let table = preparation_table(&[row]);
        let line = table.lines().last().unwrap_or_default();
        assert!(line.starts_with("256×128"), "{table}");
        assert!(line.contains("3.0"), "{table}");
        assert!(
            line.contains("n/a (timestamps not supported by Test)"),
            "{table}"
        );
    }
}
