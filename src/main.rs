//! `plate-impact`: exit codes and dispatch; everything else is in the library.

use clap::Parser;

fn main() {
    let cli = plate_impact::cli::Cli::parse();
    std::process::exit(plate_impact::cli::main_with(cli));
}
