//! Helpers shared by the integration tests that run the binary.

#![allow(dead_code)] // each test file uses its own share of these

use std::path::Path;
use std::process::{Command, Output};

/// The `plate-impact` binary of this build.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_plate-impact"))
}

/// Standard error as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Standard output as text.
pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Runs `args` with `--out-dir dir`, asserts exit status 0 and returns standard output.
pub fn run_ok(args: &[&str], dir: &Path) -> String {
    let out = bin().args(args).arg("--out-dir").arg(dir).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
    stdout(&out)
}
