use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use super::UsageError;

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
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render a scene to a PNG file, without a window.
    Render(RenderArgs),
}

#[derive(Debug, Args)]
pub struct RenderArgs {
    /// Scene file (RON); the thesis scene (pearl cube and lamp) when left out.
    #[arg(long, value_name = "FILE")]
    pub scene: Option<PathBuf>,
    /// Shading model: phong, blinn-phong, gouraud or flat (default: the scene's).
    #[arg(long, value_name = "MODEL")]
    pub model: Option<String>,
    /// Library material for every object, by kebab-case name (pearl, black-rubber, ...).
    #[arg(long, value_name = "NAME")]
    pub material: Option<String>,
    /// Image size in pixels, WIDTHxHEIGHT.
    #[arg(long, value_name = "WxH", default_value = "800x600")]
    pub size: String,
    /// Antialias with 4 samples per pixel.
    #[arg(long)]
    pub msaa: bool,
    /// Output PNG file.
    #[arg(long, value_name = "FILE.png")]
    pub out: PathBuf,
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
    fn sizes() {
        assert_eq!(parse_size("800x600").ok(), Some((800, 600)));
        assert_eq!(parse_size("64X32").ok(), Some((64, 32)));
        for bad in ["800", "0x600", "axb", "800x", "99999x10", "-1x5"] {
            let err = parse_size(bad).expect_err(bad);
            assert!(err.0.contains(bad), "{err}");
        }
    }
}
