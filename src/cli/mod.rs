//! The command line: the window by default, `shadelab render`, `shadelab bench`,
//! `shadelab radiosity`. It checks
//! what the user typed and hands the rest of the crate plain values (the app's options, a
//! scene, a size); nothing outside `cli` knows a flag.

mod args;
mod bench;
mod gpu_memory;
mod headless;
mod interrupt;
mod progress;
mod radiosity_command;
mod render_command;
mod window_command;

use std::process::ExitCode;

use clap::Parser;

pub use args::{
    AoFlag, BenchArgs, Cli, Command, RadiosityArgs, RenderArgs, ShadowsFlag, WindowArgs, parse_size,
};

/// A problem with what the user typed: exit code 2, one line on stderr.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);

pub fn main() -> ExitCode {
    let logger = env_logger::Builder::from_env(
        env_logger::Env::default().default_filter_or("warn,wgpu_hal=off"),
    )
    .build();
    // rfd only logs that no file dialog could open; the recording logger keeps that for the
    // window, which then opens its own dialog instead of doing nothing.
    log::set_max_level(logger.filter().max(log::LevelFilter::Error));
    let _ = log::set_boxed_logger(Box::new(
        crate::app::file_dialog::native::RecordingLogger::new(Box::new(logger)),
    ));
    let cli = Cli::parse();
    if matches!(
        cli.command,
        Some(Command::Render(_) | Command::Bench(_) | Command::Radiosity(_))
    ) {
        headless::without_window_system();
    }
    let result = match cli.command {
        Some(Command::Render(args)) => render_command::run(&args),
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Radiosity(args)) => radiosity_command::run(&args),
        None => window_command::run(&cli.window),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("shadelab: error: {error:#}");
            if let Some(interrupted) = error.downcast_ref::<interrupt::Interrupted>() {
                ExitCode::from(interrupted.exit_code())
            } else if is_usage_error(&error) {
                ExitCode::from(2)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}

/// An output file's folder must exist and the file must be one shadelab may replace (a
/// regular file, a symlink to one, or nothing yet: see [`crate::files`]), checked before any
/// long work so that a run never ends on an unwritable path. `flag` names the option.
pub(crate) fn check_destination(out: &std::path::Path, flag: &str) -> Result<(), UsageError> {
    let dir = out.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(dir) = dir
        && !dir.is_dir()
    {
        return Err(UsageError(format!(
            "bad {flag} '{}': folder {} does not exist",
            out.display(),
            dir.display()
        )));
    }
    let target = crate::files::resolve_destination(out)
        .map_err(|e| UsageError(format!("bad {flag}: {e}")))?;
    // A dangling symlink is written at its target, whose folder must exist too.
    let target_dir = target.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(dir) = target_dir
        && !dir.is_dir()
    {
        return Err(UsageError(format!(
            "bad {flag} '{}': it is a symlink to {}, whose folder does not exist",
            out.display(),
            target.display()
        )));
    }
    Ok(())
}

/// Whether `error` is the user's to fix: a usage error, or an output refused for what it is
/// (found only at the write, if it changed after the check).
fn is_usage_error(error: &anyhow::Error) -> bool {
    error.chain().any(|cause| {
        cause.is::<UsageError>()
            || cause
                .downcast_ref::<crate::files::FileError>()
                .is_some_and(crate::files::FileError::is_refused_destination)
    })
}
