//! `kirchhoff`: simulate the paper's BlueROV2 Heavy helix-tracking study (or any variation of it,
//! or the planar CyberShip II scenario) and write a CSV trajectory, a JSON manifest, plots and a
//! summary.
//!
//! `cargo run --release` with no arguments runs the default scenario into
//! `out/bluerov2-helix/`. `kirchhoff simulate --config FILE` reads a TOML scenario (or a
//! `manifest.json` written by an earlier run); flags override both, before or after the
//! subcommand.
//!
//! Exit codes: 0 the run reached its horizon and everything was written; 1 the run stopped early
//! (diverged, or the integrator gave up) and what it computed was written, marked incomplete;
//! 2 invalid arguments or configuration (nothing written); 3 the output could not be written
//! (the previous results are intact); 4 another run is writing the same output folder.

mod config;
mod error;
mod output;
mod plots;
mod staging;
mod sweep;

use clap::{Parser, Subcommand};
use config::RunArgs;
use std::io::Write as _;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "kirchhoff",
    args_conflicts_with_subcommands = true,
    version,
    about = "Equivariant tracking control on Lie groups: the paper's submersible on SE(3) \
             (bluerov2-helix, the default) and a planar vessel on SE(2) (cybership2-figure-eight)",
    after_help = "Exit codes: 0 complete; 1 stopped early (diverged), partial results written and \
                  marked incomplete; 2 invalid arguments or configuration, nothing written; 3 the \
                  output could not be written, previous results intact; 4 another run is \
                  writing the same output folder."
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
    Simulate(RunArgs),
    /// Print the scenario as TOML (the default, with any scenario flags applied): a starting
    /// point for `--config`.
    DefaultConfig(config::ScenarioArgs),
    /// List the scenarios, one name per line.
    Scenarios,
    /// Run many closed-loop simulations of a scenario over sampled variations, on every core
    /// (`--shard K/N` for one shard of a batch job): the paper's, or the one `--config`,
    /// `--scenario` and `--set` give; `--out DIR` (default out/sweep), `--horizon` each run's.
    Sweep(sweep::SweepArgs),
    /// Join the shards of one sweep into one sweep.csv, manifest and plots (`--out DIR`).
    SweepMerge(sweep::MergeArgs),
}

fn main() -> ExitCode {
    // clap prints --help and --version itself and exits 0 even when stdout cannot take them
    // (a full device, a closed pipe): printed here, a failed write is exit 3
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            let text = e.render().to_string();
            return match error::print_stdout(&text) {
                Ok(()) => ExitCode::SUCCESS,
                Err(err) => {
                    let _ = writeln!(std::io::stderr(), "error: {}", err.message);
                    ExitCode::from(err.code as u8)
                }
            };
        }
        Err(e) => e.exit(),
    };
    // a write past a file-size limit (`ulimit -f`) fails with EFBIG, reported as a failed write
    // (exit 3), instead of SIGXFSZ killing the run and leaving its temporary folder
    let _ = signal_hook::flag::register(
        signal_hook::consts::SIGXFSZ,
        std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false)),
    );
    match command(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // stderr may be closed as well; there is nothing left to tell then
            let _ = writeln!(std::io::stderr(), "error: {}", e.message);
            ExitCode::from(e.code as u8)
        }
    }
}

fn command(cli: Cli) -> Result<(), error::RunError> {
    match cli.command {
        Some(Command::DefaultConfig(a)) => default_config(&a),
        Some(Command::Scenarios) => error::print_stdout(
            &kirchhoff_sim::config::SCENARIOS
                .iter()
                .map(|(name, _)| format!("{name}\n"))
                .collect::<String>(),
        ),
        Some(Command::Sweep(a)) => sweep::sweep(&a),
        Some(Command::SweepMerge(a)) => sweep::merge(&a),
        Some(Command::Simulate(a)) => output::run(&a),
        None => output::run(&cli.args),
    }
}

fn default_config(args: &config::ScenarioArgs) -> Result<(), error::RunError> {
    use error::{Code, RunError};
    let scenario = config::scenario(args).map_err(|e| RunError::new(Code::Invalid, e))?;
    error::print_stdout(&kirchhoff_sim::schema::commented(&scenario.to_toml()))
}
