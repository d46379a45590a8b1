//! The command line: clap parses ([`args`]), each command validates its inputs into a request
//! once, at the boundary, and hands it to the library; this module dispatches and turns the
//! outcome into an exit status ([`EXIT_STATUS`]). Flag names are known here and nowhere below.

#![deny(clippy::float_cmp)]

/// Prints a line to stdout; a write error there is remembered and makes the exit status 2 at
/// the end ([`output`]), a closed pipe is not an error.
macro_rules! say {
    ($($t:tt)*) => {
        $crate::cli::output::out(format_args!("{}\n", format_args!($($t)*)))
    };
}

/// Prints a line to stderr, ignoring a write error there.
macro_rules! tell {
    ($($t:tt)*) => {
        $crate::cli::output::err_line(format_args!($($t)*))
    };
}

pub mod args;
mod check;
mod compare;
mod design;
mod docs;
pub mod error;
pub mod output;
mod png;
mod pool;
mod progress;
mod run;
mod run_outputs;
pub mod separation;
mod shard;
mod signals;
mod sweep;

use args::{CheckArgs, MergeArgs, PlotArgs, RunArgs, SweepArgs};
use clap::{Parser, Subcommand};
use docs::{CompletionsArgs, ManArgs};
pub use error::CliError;

/// The exit statuses, as `--help` and the README give them.
pub const EXIT_STATUS: &str = "\
Exit status:
  0    success
  1    run: a numerical failure (class `failed`); check: an expectation does not hold;
       compare: a cell has another class in B than in A
  2    bad input (compare: maps of other axes or grids), or an output that cannot be written
       (nothing is written then); also when standard output cannot be written (the result
       files are kept then)
  130  sweep or merge stopped by SIGINT (Ctrl-C); 143: by SIGTERM (a Slurm time limit).
       A sweep's finished cells are in DIR/<name>.partial.jsonl: rerun with --resume.
       A second signal ends the program at once.";

const EXAMPLES: &str = "\
Examples:
  plate-impact run --alpha-deg 8.6 --v-m-s 6 --json paper.json
  plate-impact run --material steel --thickness-m 0.04 --json steel.json   # D from E, nu, h
  plate-impact sweep                    # shipped fig2a-rigid -> output/fig2a-rigid.json, .svg, .csv
  plate-impact sweep fig2a-elastic --refine --threads 2
  plate-impact sweep thickness-steel    # a design map: thickness x V, stress against yield
  plate-impact plot output/thickness-steel.json --field stress_to_yield --contour 1
  plate-impact compare output/fig2a-elastic.json output/fig2a-rigid.json --svg cmp.svg
  plate-impact sweeps                   # the shipped sweeps
  plate-impact sweep my.json --shard auto --resume   # inside a Slurm job array";

#[derive(Debug, Parser)]
#[command(
    name = "plate-impact",
    version,
    about = "Linearised planing impact of a rigid or elastic plate on water (Reinhard, Korobkin & Cooker)",
    after_help = format!("{EXAMPLES}\n\n{EXIT_STATUS}")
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
    /// List the sweeps shipped inside the program (`sweep NAME` runs one).
    Sweeps,
    /// Evaluate a sweep file's `expect` list: exit 0 if all hold, 1 if any fails.
    Check(CheckArgs),
    /// Redraw a map's SVGs from its JSON, without solving.
    Plot(PlotArgs),
    /// Compare two maps of one grid: exit 0 if no cell changes class, 1 if some do, 2 if the
    /// maps are not comparable; with --svg, A drawn with B's class boundaries over it.
    Compare(compare::CompareArgs),
    /// Combine the shard files of one sweep into the map a single run writes.
    Merge(MergeArgs),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell) to stdout.
    Completions(CompletionsArgs),
    /// Print the manual page (roff) to stdout: `plate-impact man | man -l -`; `--dir DIR`
    /// writes one page per command.
    Man(ManArgs),
}

/// Dispatches a parsed command line; returns the exit status.
pub fn main_with(cli: Cli) -> i32 {
    let result = match &cli.command {
        Command::Run(a) => run::run(a),
        Command::Sweep(a) => sweep::sweep(a),
        Command::Sweeps => docs::sweeps(),
        Command::Check(a) => check::check(a),
        Command::Plot(a) => check::plot(a),
        Command::Merge(a) => sweep::merge(a),
        Command::Compare(a) => compare::compare(a),
        Command::Completions(a) => docs::completions(a),
        Command::Man(a) => docs::man(a),
    };
    let code = match result {
        Ok(code) => code,
        Err(e) => {
            tell!("error: {e}");
            2
        }
    };
    finish(code)
}

/// The exit status once standard output is flushed: a failed write there turns success into 2.
pub fn finish(code: i32) -> i32 {
    match output::stdout_error() {
        Some(e) => {
            tell!("error: standard output: {e} (files already written are kept)");
            if code == 0 {
                2
            } else {
                code
            }
        }
        None => code,
    }
}

/// Parses the command line and runs it: clap's own errors exit 2, its `--help` and
/// `--version` 0 (or 2 if standard output cannot take them).
pub fn main_from_env() -> i32 {
    match Cli::try_parse() {
        Ok(cli) => main_with(cli),
        Err(e) => {
            let printed = e.print();
            if !e.use_stderr() {
                if let Err(w) = printed {
                    if w.kind() != std::io::ErrorKind::BrokenPipe {
                        tell!("error: standard output: {w}");
                        return 2;
                    }
                }
            }
            finish(e.exit_code())
        }
    }
}
