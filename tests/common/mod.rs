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
/// Asserts a refusal of bad input: exit status 2 and `needle` in the message on stderr.
pub fn assert_refused(out: &Output, needle: &str) {
    assert_eq!(out.status.code(), Some(2), "{}", stderr(out));
    assert!(stderr(out).contains(needle), "{}", stderr(out));
}

pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Runs `args` (no output files), asserts exit status 0, and returns standard output.
pub fn stdout_ok(args: &[&str]) -> String {
    let out = bin().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
    stdout(&out)
}

/// Runs `args` with `--out-dir dir`, asserts exit status 0, validates every JSON output in
/// `dir` against the committed schemas, and returns standard output.
pub fn run_ok(args: &[&str], dir: &Path) -> String {
    let out = bin().args(args).arg("--out-dir").arg(dir).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
    validate_outputs_in(dir);
    stdout(&out)
}

/// The committed schema (`docs/schema/<file>`) a JSON output of this program must satisfy,
/// chosen by its shape; `None` for JSON that is not an output (a sweep file in the same place).
fn schema_file_for(v: &serde_json::Value) -> Option<&'static str> {
    if v.get("shard").is_some() {
        Some("shard.schema.json")
    } else if v.get("cells").is_some() && v.get("counts").is_some() {
        Some("sweep-result.schema.json")
    } else if v.get("c_dot_initial").is_some() {
        Some("run.schema.json")
    } else {
        None
    }
}

/// Validates one JSON output against the committed schema of its kind (panics naming the
/// file and the first violations); returns the schema's file name.
pub fn validate_output(path: &Path) -> Option<&'static str> {
    let text = std::fs::read_to_string(path).unwrap();
    // A file this program did not write (a sweep file beside its outputs, perhaps with a
    // byte-order mark) need not be plain JSON; every output is.
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    let file = schema_file_for(&v)?;
    assert_valid(&v, file, &path.display().to_string());
    // A map's or a shard's `spec` is the sweep file it was made from: so every sweep a test
    // runs to a map is checked against the sweep file's schema as well.
    if let Some(spec) = v.get("spec").filter(|_| file != "run.schema.json") {
        assert_valid(
            spec,
            "sweep.schema.json",
            &format!("{}: spec", path.display()),
        );
    }
    Some(file)
}

/// Asserts that `v` validates against `docs/schema/<file>` (panics naming `what` and the first
/// violations).
pub fn assert_valid(v: &serde_json::Value, file: &str, what: &str) {
    let schema_path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("docs/schema")
        .join(file);
    let schema: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&schema_path).unwrap()).unwrap();
    let validator = jsonschema::validator_for(&schema).expect("the schema is valid");
    let errors: Vec<String> = validator
        .iter_errors(v)
        .take(5)
        .map(|e| format!("{} at {}", e, e.instance_path))
        .collect();
    assert!(
        errors.is_empty(),
        "{what} does not validate against {file}: {errors:#?}"
    );
}

/// Validates every JSON output in `dir` (not below it) against its schema.
pub fn validate_outputs_in(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "json") && p.is_file() {
            validate_output(&p);
        }
    }
}
