//! Regression tests for what a hostile user found: wrong answers with exit status 0, inputs
//! destroyed by an output, edited results drawn as if they were maps. Each test names the
//! command that once misbehaved.

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;
use common::{bin, stderr};

/// A rigid steel bottom, thickness x V, 2 x 2 (four rigid solves of about 10 ms).
const TH: &str = r#"{"name": "th", "plate": {"preset": "steel", "length_m": 2.4}, "modes": 2,
  "alpha_deg": 8.6, "u_m_s": 24.0,
  "axes": [{"name": "thickness_m", "from": 0.02, "to": 0.06, "count": 2},
           {"name": "v_m_s", "from": 2.0, "to": 8.0, "count": 2}]"#;

/// TH closed with `extra` fields (`, "expect": [...]`).
fn sweep_text(extra: &str) -> String {
    format!("{TH}{extra}}}")
}

/// Writes `text` as `dir/name`.
fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn run(args: &[&std::ffi::OsStr]) -> Output {
    bin().args(args).output().unwrap()
}

#[test]
fn a_result_is_never_written_through_a_link_to_the_sweep_file() {
    // `sweep sl/src.json --out-dir sl` with sl/th.json -> src.json replaced the sweep file by
    // its own result (the write follows the link), exit 0.
    let dir = tempfile::tempdir().unwrap();
    let text = sweep_text("");
    let src = write(dir.path(), "src.json", &text);
    std::os::unix::fs::symlink("src.json", dir.path().join("th.json")).unwrap();
    let out = run(&[
        "sweep".as_ref(),
        src.as_os_str(),
        "--out-dir".as_ref(),
        dir.path().as_os_str(),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("would overwrite the input file"),
        "{}",
        stderr(&out)
    );
    assert_eq!(std::fs::read_to_string(&src).unwrap(), text);
    assert!(
        !dir.path().join("th.svg").exists(),
        "half the outputs written"
    );
}

#[test]
fn plot_never_writes_an_svg_through_a_link_to_its_result() {
    // `plot r/th.json` with r/th.svg -> th.json wrote the class map over the result.
    let dir = tempfile::tempdir().unwrap();
    let src = write(dir.path(), "s.json", &sweep_text(""));
    let res = dir.path().join("r");
    let out = run(&[
        "sweep".as_ref(),
        src.as_os_str(),
        "--out-dir".as_ref(),
        res.as_os_str(),
        "-q".as_ref(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json = res.join("th.json");
    let before = std::fs::read(&json).unwrap();
    std::fs::remove_file(res.join("th.svg")).unwrap();
    std::os::unix::fs::symlink("th.json", res.join("th.svg")).unwrap();
    let out = run(&["plot".as_ref(), json.as_os_str()]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("th.svg: the output would overwrite the input file"));
    assert_eq!(std::fs::read(&json).unwrap(), before, "result overwritten");
}

/// `check` of TH (with `modes`) and these expectations: (status, stderr, stdout).
fn check(modes: usize, expect: &str) -> (Option<i32>, String, String) {
    let dir = tempfile::tempdir().unwrap();
    let text = sweep_text(expect).replace(r#""modes": 2"#, &format!(r#""modes": {modes}"#));
    let f = write(dir.path(), "s.json", &text);
    let out = run(&["check".as_ref(), f.as_os_str(), "-q".as_ref()]);
    let so = String::from_utf8_lossy(&out.stdout).into_owned();
    (out.status.code(), stderr(&out), so)
}

#[test]
fn an_expectation_at_a_run_the_model_refuses_is_refused_not_solved() {
    // `check` solved an expectation at h = 0.9 m on a 2.4 m plate (h > 0.2 L, which `run`
    // refuses) and reported its class: with the class it found, exit 0.
    let (code, err, out) = check(
        2,
        r#", "expect": [{"thickness_m": 0.9, "v_m_s": 4.0, "termination": "fully_wetted"}]"#,
    );
    assert_eq!(code, Some(2), "{err}{out}");
    assert!(
        err.contains("field `expect[0]` = h = 0.9 m, V = 4 m/s: is not a run the model takes")
            && err.contains("0.2 length_m"),
        "{err}"
    );
    // A given time step unstable at a boundary's bracket end off the grid (h = 0.3 m: the
    // grid itself, h <= 0.06 m, is stable at dt = 0.004 with 3 modes).
    let (code, err, _) = check(
        3,
        r#", "numerics": {"dt": 0.004},
        "expect": [{"thickness_m": 0.3, "boundary": ["exit", "zero_angle"], "v_m_s_within": [1.0, 3.0]}]"#,
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("expect[0]") && err.contains("dt = 0.004"),
        "{err}"
    );
}
