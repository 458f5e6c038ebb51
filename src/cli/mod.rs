//! The command line: the window by default, `shadelab render`, `shadelab bench`.

mod args;
mod bench;
mod bench_report;
mod render_command;

use std::process::ExitCode;

use clap::Parser;

pub use args::{BenchArgs, Cli, Command, RenderArgs, WindowArgs, parse_size};
pub use bench::{median, percentile};
pub use bench_report::{BenchReport, BenchRow};

/// A problem with what the user typed: exit code 2, one line on stderr.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);

pub fn main() -> ExitCode {
    env_logger::Builder::from_env(
        env_logger::Env::default().default_filter_or("warn,wgpu_hal=off"),
    )
    .init();
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Render(args)) => render_command::run(&args),
        Some(Command::Bench(args)) => bench::run(&args),
        None => crate::app::run(&cli.window),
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
