//! The command line: `shadelab render` (and, later, `bench`).

mod args;
mod render_command;

use std::process::ExitCode;

use clap::Parser;

pub use args::{Cli, Command, RenderArgs, parse_size};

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
        None => Err(anyhow::Error::new(UsageError(
            "the explorer window is not built yet; try `shadelab render --help`".into(),
        ))),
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
