//! `kirchhoff`: simulate the paper's BlueROV2 Heavy helix-tracking study (or any variation of it)
//! and write a CSV trajectory, a JSON manifest, plots and a summary.
//!
//! `cargo run --release` with no arguments runs the default scenario into
//! `out/bluerov2-helix/`. `kirchhoff simulate --config FILE` reads a TOML scenario (or a
//! `manifest.json` written by an earlier run); flags override both.

mod config;
mod output;
mod plots;

use clap::{Parser, Subcommand};
use config::RunArgs;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "kirchhoff",
    version,
    about = "Equivariant tracking control of a submersible on SE(3): the paper's simulation"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    args: RunArgs,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate a scenario (the default command).
    Simulate(Box<RunArgs>),
    /// Print the default scenario as TOML (a starting point for `--config`).
    DefaultConfig,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let args = match cli.command {
        Some(Command::DefaultConfig) => {
            match toml::to_string_pretty(&kirchhoff_dynamics::scenario::Scenario::paper()) {
                Ok(s) => {
                    print!("{s}");
                    return ExitCode::SUCCESS;
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    return ExitCode::FAILURE;
                }
            }
        }
        Some(Command::Simulate(a)) => *a,
        None => cli.args,
    };
    match output::run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
