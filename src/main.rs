//! `plate-impact`: parses the command line and exits with the status the command returns;
//! everything else is in the library (`plate_impact::cli` and below).

use clap::Parser;

fn main() {
    let cli = plate_impact::cli::Cli::parse();
    std::process::exit(plate_impact::cli::main_with(cli));
}
