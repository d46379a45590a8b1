//! `plate-impact`: parses the command line and exits with the status the command returns;
//! everything else is in the library (`plate_impact::cli` and below).

fn main() {
    std::process::exit(plate_impact::cli::main_from_env());
}
