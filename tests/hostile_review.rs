//! Regressions of the hostile pass on 2026-12-24 (issue 27 / 26 / 22 work): each test names
//! the defect it guards.

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_plate-impact"))
}

/// `plot` and `compare` refused every map with U on an axis ("not a sweep result: invalid
/// type: sequence, expected f64"): the document's scalar `u_m_s` field took the axis' array.
#[test]
fn a_map_with_u_on_an_axis_is_read_back_by_plot_and_compare() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("uv.json"),
        r#"{"name":"uv","plate":"paper-steel","modes":2,"alpha_deg":8.6,
            "axes":[{"name":"u_m_s","from":20,"to":24,"count":2},
                    {"name":"v_m_s","from":2,"to":6,"count":2}]}"#,
    )
    .unwrap();
    let run = |args: &[&str]| {
        let out = bin().current_dir(dir.path()).args(args).output().unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    run(&["sweep", "uv.json", "--out-dir", "o", "-q"]);
    let before = std::fs::read(dir.path().join("o/uv.svg")).unwrap();
    run(&["plot", "o/uv.json"]);
    assert_eq!(std::fs::read(dir.path().join("o/uv.svg")).unwrap(), before);
    run(&["compare", "o/uv.json", "o/uv.json"]);
}

/// A failed run with `--modes auto` said "converged" (the share of a run without curvature is
/// 0): a failed run's figures are not converged in anything.
#[test]
fn a_failed_auto_run_is_not_converged_in_the_mode_count() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("x.json");
    let out = bin()
        .args([
            "run",
            "--density-kg-m3",
            "1e-300",
            "--modes",
            "auto",
            "--json",
        ])
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(
        v["modes_auto"]["modes_converged"], false,
        "{}",
        v["modes_auto"]
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("NOT converged: the run failed"));
}

/// `--dt 1e-2` with the Brillouin-Villat variant jumped over the elastic reversal (0.221
/// against 0.1774) with exit 0; the variant's fixed step is bounded like its tolerance.
#[test]
fn a_fixed_step_too_long_for_the_rear_point_is_refused() {
    let out = bin()
        .args(["run", "--separation", "brillouin-villat", "--dt", "1e-2"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(
        e.contains("--dt = 0.01") && e.contains("brillouin_villat"),
        "{e}"
    );
}

/// `run --compare-separation --tolerance 1e-4` printed the whole trailing-edge summary, then
/// refused the comparison's tolerance: it is refused before anything is solved.
#[test]
fn a_comparison_s_tolerance_is_refused_before_the_main_run() {
    let out = bin()
        .args(["run", "--compare-separation", "--tolerance", "1e-4"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        out.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("--tolerance = 0.0001"));
}
