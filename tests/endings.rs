//! How a run ends, where a hostile pass (2026-12-15) found wrong answers with exit 0: a time
//! limit inside the start, the end spike of a run fully wetted just before a wetting jump, an
//! energy budget that does not close, and the worker count from the environment.

mod common;

use common::{bin, stderr, stdout, stdout_ok};

/// The run JSON of `args` (exit 0 asserted) as a value.
fn run_json(args: &[&str]) -> serde_json::Value {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r.json");
    let out = bin()
        .arg("run")
        .args(args)
        .arg("--json")
        .arg(&path)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

#[test]
fn a_time_limit_before_the_first_step_ends_the_run_there() {
    // t_max at or below the first point's time (1e-3 at most) was never an event: the run went
    // on to full wetting at 0.48. Now the first point lies at t_max / 2 or before, and the run
    // ends `time_limit` at t_max, landed on like any event.
    for t_max in [1e-4, 5e-4, 1e-3] {
        let j = run_json(&["--modes", "2", "--t-max", &t_max.to_string()]);
        assert_eq!(j["termination"], "time_limit", "t_max {t_max}");
        let t_end = j["t_end"].as_f64().unwrap();
        // Landed on the event: to the event location's resolution (1e-12 of t).
        assert!((t_end - t_max).abs() <= 1e-9 * t_max, "{t_end} vs {t_max}");
    }
    // Below the first point's least time (c = 1e-6 at c_dot(0) >= 0.1375): refused.
    let out = bin().args(["run", "--t-max", "1e-6"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--t-max = 1e-6: must be in [0.0001, 100]"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn the_end_spike_of_an_approaching_jump_is_not_called_converged() {
    // alpha 5 deg, V 7.7 m/s (a cell of sweeps/fig2a-elastic.json): fully wetted with the
    // spray root at 1 + c_dot = 567 and the force still rising; its peak, 11 580 kN/m, is
    // 3.4 % below the run 100 times tighter (11 992). It was flagged converged.
    let j = run_json(&["--alpha-deg", "5", "--v-m-s", "7.7"]);
    assert_eq!(j["termination"], "fully_wetted");
    assert_eq!(j["t_peak"], j["t_end"], "the peak is the end spike");
    assert_eq!(j["peak_force_converged"], false);
    assert_eq!(j["min_pressure_converged"], false);
    // The paper's case ends at 1 + c_dot = 2.45, its peak at t = 0.456 before the end (0.482):
    // converged, as the convergence study checks.
    let paper = run_json(&[]);
    assert_eq!(paper["termination"], "fully_wetted");
    assert_eq!(paper["peak_force_converged"], true);
    assert_eq!(paper["min_pressure_converged"], true);
    // The summary says why.
    let out = bin()
        .args(["run", "--alpha-deg", "5", "--v-m-s", "7.7"])
        .output()
        .unwrap();
    assert!(
        stdout(&out).contains("(not converged: the end spike of an approaching wetting jump)"),
        "{}",
        stdout(&out)
    );
}

#[test]
fn an_energy_budget_that_does_not_close_is_noted() {
    // rho_S = 1e-6 kg/m3: residual 5.7e-2 of the energy put in, no smaller at a tighter
    // tolerance; the summary printed it with exit 0 and no word. The paper's rigid case closes
    // to 4.9e-7 and says nothing.
    let text = |extra: &[&str]| stdout_ok(&[&["run", "--modes", "2"], extra].concat());
    let light = text(&["--density-kg-m3", "1e-6"]);
    assert!(
        light.contains("note: the energy budget does not close (residual 5.7e-2"),
        "{light}"
    );
    assert!(!text(&[]).contains("energy budget does not close"));
}

#[test]
fn rayon_num_threads_is_checked_like_threads() {
    // RAYON_NUM_THREADS=100000 once started 14 000 threads on a 45-cell sweep.
    let dir = tempfile::tempdir().unwrap();
    for bad in ["100000", "x", "-1"] {
        let out = bin()
            .args(["sweep", "ci-small", "-q", "--out-dir"])
            .arg(dir.path())
            .env("RAYON_NUM_THREADS", bad)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(
            stderr(&out).contains("RAYON_NUM_THREADS") && stderr(&out).contains("[0, 1024]"),
            "{}",
            stderr(&out)
        );
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "{bad}");
    }
}
