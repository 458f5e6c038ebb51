//! The command line: the window by default, `shadelab render`, `shadelab bench`,
//! `shadelab radiosity`. It checks
//! what the user typed and hands the rest of the crate plain values (the app's options, a
//! scene, a size); nothing outside `cli` knows a flag.

mod args;
mod bench;
mod gpu_memory;
mod headless;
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
            if error.downcast_ref::<UsageError>().is_some() {
                ExitCode::from(2)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}

/// `--out`'s folder must exist, so a long run never ends on an unwritable path.
pub(crate) fn check_out_folder(out: &std::path::Path) -> Result<(), UsageError> {
    let dir = out.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(dir) = dir
        && !dir.is_dir()
    {
        return Err(UsageError(format!(
            "bad --out '{}': folder {} does not exist",
            out.display(),
            dir.display()
        )));
    }
    Ok(())
}
