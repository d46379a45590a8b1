//! The command line: clap parses ([`args`]), each command validates its inputs into a request
//! once, at the boundary, and hands it to the library; this module dispatches and turns the
//! outcome into an exit status. Exit status: 0 success, 1 a numerical failure (run) or a failed
//! check, 2 bad input or an output that cannot be written ([`CliError`], printed as
//! `error: ...`). Flag names are known here and nowhere below.

#![deny(clippy::float_cmp)]

/// Prints a line to stdout, ignoring a closed pipe (`plate-impact sweep ... | head -1`): the
/// results are on disk by then, and a panic would only muddle the exit status.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

pub mod args;
mod check;
mod design;
pub mod error;
mod run;
mod sweep;

pub use args::DEFAULT_SWEEP;
use args::{CheckArgs, MergeArgs, PlotArgs, RunArgs, SweepArgs};
use clap::{Parser, Subcommand};
pub use error::CliError;

#[derive(Debug, Parser)]
#[command(
    name = "plate-impact",
    version,
    about = "Linearised planing impact of a rigid or elastic plate on water (Reinhard, Korobkin & Cooker)"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Integrate one impact from first touch to termination.
    Run(Box<RunArgs>),
    /// Map the termination class and design fields over a grid of two inputs from a sweep
    /// file, in parallel.
    Sweep(SweepArgs),
    /// Evaluate a sweep file's `expect` list: exit 0 if all hold, 1 if any fails.
    Check(CheckArgs),
    /// Redraw a map's SVGs from its JSON, without solving.
    Plot(PlotArgs),
    /// Combine the shard files of one sweep into the map a single run writes.
    Merge(MergeArgs),
}

/// Dispatches a parsed command line; returns the exit status.
pub fn main_with(cli: Cli) -> i32 {
    let result = match &cli.command {
        Command::Run(a) => run::run(a),
        Command::Sweep(a) => sweep::sweep(a),
        Command::Check(a) => check::check(a),
        Command::Plot(a) => check::plot(a),
        Command::Merge(a) => sweep::merge(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}
