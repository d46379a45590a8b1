//! Issue 9 regressions through the binary: no class depends on the step (point 1 of the
//! issue: each of these ended `exit` after one step, or a failed run reported t_end = t_max),
//! and the convergence flags of the run JSON.

mod common;

use common::{bin, run_ok, stderr};
use serde_json::Value;

/// `run ARGS --json` -> the run JSON (exit 0 or 1).
fn run_json(args: &[&str]) -> Value {
    run_json_status(args).1
}

/// `run ARGS --json` -> the exit status and the run JSON.
fn run_json_status(args: &[&str]) -> (Option<i32>, Value) {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("r.json");
    let out = bin()
        .arg("run")
        .args(args)
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert!(
        out.status.code().is_some_and(|c| c <= 1),
        "{args:?}: {}",
        stderr(&out)
    );
    let v = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    (out.status.code(), v)
}

fn class_and_end(v: &Value) -> (String, f64) {
    (
        v["termination"].as_str().unwrap().to_string(),
        v["t_end"].as_f64().unwrap(),
    )
}

#[test]
fn small_steps_stiff_light_and_many_mode_plates_keep_their_class() {
    // (flags, class, t_end): t_end from the convergence study (tolerance 2e-8), within 1e-4.
    // Before issue 9 every one ended `exit` after one or a few steps.
    let cases: &[(&[&str], &str, f64)] = &[
        (&["--rigidity-n-m", "1e10"], "fully_wetted", 0.486861),
        (&["--density-kg-m3", "1"], "exit", 0.008980),
        (
            &["--modes", "12", "--alpha-deg", "16", "--v-m-s", "0.5"],
            "exit",
            0.541954,
        ),
        (
            &["--alpha-deg", "8.6", "--v-m-s", "4", "--modes", "2"],
            "zero_angle",
            0.605376,
        ),
    ];
    for (args, class, t_end) in cases {
        let v = run_json(args);
        let (c, t) = class_and_end(&v);
        assert_eq!(&c, class, "{args:?}");
        assert!((t - t_end).abs() < 1e-4, "{args:?}: t_end {t} vs {t_end}");
    }
}

#[test]
fn a_fixed_step_keeps_the_zero_angle_class_and_lands_on_the_event() {
    // `run --alpha-deg 8.6 --v-m-s 4 --modes 2 --dt 2.5e-5` ended `exit` after one step, while
    // dt = 3e-5 gave zero_angle at t = 0.605. Now both end zero_angle at the error-controlled
    // run's t_end (within 1e-4, the issue's criterion), and the last step lands on a_1 = 0, so
    // the end-spike peak is the converged one: the issue's 208.8 kN/m at dt = 2.5e-5 (the
    // error-controlled default within 0.5 %).
    let args = ["--alpha-deg", "8.6", "--v-m-s", "4", "--modes", "2"];
    let controlled = run_json(&args);
    let (class, t_end) = class_and_end(&controlled);
    assert_eq!(class, "zero_angle");
    let peak = controlled["peak_force_kn_per_m"].as_f64().unwrap();
    assert!((peak - 208.8).abs() < 0.005 * 208.8, "peak {peak}");
    for dt in ["2.5e-5", "3e-5", "1e-3"] {
        let v = run_json(&[&args[..], &["--dt", dt]].concat());
        let (c, t) = class_and_end(&v);
        assert_eq!(c, "zero_angle", "dt {dt}");
        assert!((t - t_end).abs() < 1e-4, "dt {dt}: t_end {t} vs {t_end}");
    }
}

#[test]
fn a_fixed_step_longer_than_the_whole_run_keeps_the_class() {
    // The light plate (rho_S = 1 kg/m3) lives 0.009 L/U: at dt = 1e-3 (nine steps) it came out
    // `wetting_jump` at 0.0031, at 7e-4 `contact_reversal`. The fixed step is now shortened
    // where its error exceeds the loosest tolerance (1e-3): exit at the converged t_end.
    for dt in ["1e-3", "7e-4", "1e-4"] {
        let v = run_json(&["--density-kg-m3", "1", "--dt", dt]);
        let (c, t) = class_and_end(&v);
        assert_eq!(c, "exit", "dt {dt}");
        assert!((t - 0.008980).abs() < 1e-4, "dt {dt}: t_end {t}");
    }
}

#[test]
fn a_stiff_thick_plate_of_twelve_modes_is_the_rigid_plate() {
    // `--material steel --thickness-m 0.2 --length-m 1.0` (D = E h^3 / 12 (1 - nu^2) = 1.54e8
    // N m), 12 modes: its top mode is ~1e4 times the paper's, a stiffness the old explicit
    // step could not take. The plate barely bends, so it is the rigid plate: the same class
    // and t_end (within 1e-4), the peak within 0.5 % (the elastic correction, 0.2 %, is inside
    // it).
    let plate = [
        "--material",
        "steel",
        "--thickness-m",
        "0.2",
        "--length-m",
        "1.0",
    ];
    let stiff = run_json(&[&plate[..], &["--modes", "12"]].concat());
    let rigid = run_json(&[&plate[..], &["--modes", "2"]].concat());
    let ((c1, t1), (c2, t2)) = (class_and_end(&stiff), class_and_end(&rigid));
    assert_eq!((c1.as_str(), c2.as_str()), ("fully_wetted", "fully_wetted"));
    assert!((t1 - t2).abs() < 1e-4, "t_end {t1} vs {t2}");
    let f = |v: &Value| v["peak_force_kn_per_m"].as_f64().unwrap();
    assert!(
        (f(&stiff) / f(&rigid) - 1.0).abs() < 5e-3,
        "{} vs {}",
        f(&stiff),
        f(&rigid)
    );
    assert_eq!(stiff["peak_force_converged"], true);
}

#[test]
fn the_default_tolerance_is_the_librarys() {
    // The flag's default is written as text ("2e-6", not clap's "0.000002"): the same number
    // as Numerics::TOLERANCE, in --help and in the run JSON.
    let help = String::from_utf8(bin().args(["run", "--help"]).output().unwrap().stdout).unwrap();
    assert!(help.contains("[default: 2e-6]"), "{help}");
    let v = run_json(&["--modes", "2", "--t-max", "0.01"]);
    assert_eq!(
        v["numerics"]["tolerance"].as_f64(),
        Some(plate_impact::Numerics::TOLERANCE)
    );
}

#[test]
#[ignore = "slow: 48 700 fixed steps with the O(n) wake sum, about a minute"]
fn the_paper_run_at_a_fixed_step_of_1e_5_is_the_converged_one() {
    // The whole of `run --dt 1e-5` (rigid): the class and the numbers of the error-controlled
    // run (model.md 4.2: 217.7 kN/m, fully wetted at 0.4869).
    let v = run_json(&["--dt", "1e-5", "--modes", "2"]);
    let (c, t) = class_and_end(&v);
    assert_eq!(c, "fully_wetted");
    assert!((t - 0.48686).abs() < 1e-4, "t_end {t}");
    let peak = v["peak_force_kn_per_m"].as_f64().unwrap();
    assert!((peak - 217.7).abs() < 0.1, "peak {peak}");
}

#[test]
fn a_fixed_small_step_does_not_end_the_run() {
    // `run --dt 1e-5` ended `exit` after one step at t = 2e-5: the self-similar start put
    // c(dt) below the absolute exit threshold. Up to t = 0.05 (5000 steps) the run is now the
    // error-controlled one: no event; c within 5e-6 of the default run (51 steps held to a
    // local tolerance of 2e-6 each: 1.6e-6 measured) and within 1e-7 of a run 100 times
    // tighter (second order at dt = 1e-5: 4.5e-8 measured).
    let fixed = run_json(&["--dt", "1e-5", "--t-max", "0.05"]);
    let controlled = run_json(&["--t-max", "0.05"]);
    assert_eq!(class_and_end(&fixed).0, "time_limit");
    assert_eq!(class_and_end(&controlled).0, "time_limit");
    let c_end = |v: &Value| {
        v["series"]["c"]
            .as_array()
            .unwrap()
            .last()
            .unwrap()
            .as_f64()
    };
    let tight = run_json(&["--t-max", "0.05", "--tolerance", "2e-8"]);
    let (a, b) = (c_end(&fixed).unwrap(), c_end(&controlled).unwrap());
    assert!((a - b).abs() < 5e-6, "c(0.05): {a} vs {b}");
    let b = c_end(&tight).unwrap();
    assert!((a - b).abs() < 1e-7, "c(0.05): {a} vs {b} (tight)");
    assert_eq!(fixed["dt"].as_f64(), Some(1e-5));
    assert!(controlled["dt"].is_null());
}

#[test]
fn a_near_vertical_impact_is_solved_and_does_not_depend_on_u() {
    // `run --u-m-s 1e-6 --modes 2` reported t_end = t_max = 3; later it failed at a step bound
    // (v0 = V / (alpha U) ~ 4e7, c_dot ~ 5e7: every wake node lies at t - x << c, where the
    // wake sums' constant and linear parts swamped their information). With the sums
    // normalised at u = 0 (src/fluid/wake/normalized.rs) it is solved, and as U -> 0 the
    // impact in seconds is the vertical one, whatever U: t_end in s and the peak force agree
    // with U = 1e-3 m/s to 5e-4, the runs' own convergence at the default tolerance (the
    // convergence study's peak forces: within 0.05 %; 3e-6 and 1.3e-5 measured).
    let (status, v) = run_json_status(&["--u-m-s", "1e-6", "--modes", "2"]);
    assert_eq!(status, Some(0));
    assert_eq!(v["termination"], "fully_wetted");
    let w = run_json(&["--u-m-s", "1e-3", "--modes", "2"]);
    assert_eq!(w["termination"], "fully_wetted");
    for key in ["t_end_s", "peak_force_kn_per_m"] {
        let (a, b) = (v[key].as_f64().unwrap(), w[key].as_f64().unwrap());
        assert!((a - b).abs() <= 5e-4 * b.abs(), "{key}: {a} vs {b}");
    }
}

#[test]
fn a_failed_run_ends_at_the_time_it_failed() {
    // A plate of almost no mass fails at the start (the mass matrix is singular at small c):
    // exit 1, t_end the failure's time, far from t_max = 3.
    let (status, v) = run_json_status(&["--density-kg-m3", "1e-300"]);
    assert_eq!(status, Some(1));
    assert_eq!(v["termination"], "failed");
    let t_end = v["t_end"].as_f64().unwrap();
    let f = &v["failure"];
    let why = f["message"].as_str().unwrap();
    assert!(t_end < 1e-3, "t_end {t_end}");
    assert!(why.contains(&format!("at t = {t_end:.5e}")), "{why}");
    // The failure as data: a failed evaluation at the start, at the run's end time.
    assert_eq!(
        (&f["kind"], &f["stage"]),
        (&"evaluation".into(), &"start".into()),
        "{f}"
    );
    assert_eq!(f["t"].as_f64(), Some(t_end), "{f}");
    assert!(f["c"].as_f64().is_some_and(|c| c > 0.0 && c < 1e-3), "{f}");
}

#[test]
fn a_stiff_plate_sweep_is_the_rigid_map() {
    // A sweep with "rigidity_n_m": 1e12 came out all `exit`. Seven modes of a plate that stiff
    // are the rigid plate: the same classes as the 2-mode map on a 3 x 3 grid away from the
    // boundaries.
    let dir = tempfile::tempdir().unwrap();
    let sweep = |name: &str, plate: &str, modes: usize| {
        let text = format!(
            r#"{{"name": "{name}", "plate": {plate}, "u_m_s": 24.0, "modes": {modes},
            "alpha_deg": {{"from": 4.0, "to": 12.0, "count": 3}},
            "v_m_s": {{"from": 1.0, "to": 9.0, "count": 3}}}}"#
        );
        let file = dir.path().join(format!("{name}.json"));
        std::fs::write(&file, text).unwrap();
        let out = dir.path().join("out");
        run_ok(&["sweep", &file.display().to_string(), "--quiet"], &out);
        let v: Value =
            serde_json::from_slice(&std::fs::read(out.join(format!("{name}.json"))).unwrap())
                .unwrap();
        v["cells"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["termination"].as_str().unwrap().to_string())
            .collect::<Vec<_>>()
    };
    let stiff = sweep(
        "stiff",
        r#"{"length_m": 2.4, "thickness_m": 0.054, "density_kg_m3": 7850, "rigidity_n_m": 1e12}"#,
        7,
    );
    let rigid = sweep("rigid", r#""paper-steel""#, 2);
    assert_eq!(stiff, rigid);
    assert!(stiff.iter().any(|c| c == "fully_wetted"), "{stiff:?}");
}

#[test]
fn the_run_json_says_which_loads_are_converged() {
    // A wetting jump (alpha 2 deg, V 8.7 m/s): the peak force and the lowest pressure are the
    // singular spike at the jump (model.md 2.6), flagged false (at the default tolerance the
    // lowest pressure sample even comes before the jump; 10x tighter it is the spike); the
    // impulse is finite and converged: within 0.5 % of the run 10x tighter. The paper's case
    // is converged throughout.
    let jump = run_json(&["--alpha-deg", "2", "--v-m-s", "8.7"]);
    assert_eq!(jump["termination"], "wetting_jump");
    assert_eq!(jump["peak_force_converged"], false);
    assert_eq!(jump["min_pressure_converged"], false);
    let tight = run_json(&["--alpha-deg", "2", "--v-m-s", "8.7", "--tolerance", "2e-7"]);
    assert_eq!(tight["min_pressure_converged"], false);
    let (i, i_tight) = (
        jump["impulse_kn_s_per_m"].as_f64().unwrap(),
        tight["impulse_kn_s_per_m"].as_f64().unwrap(),
    );
    assert!(
        i > 0.0 && ((i - i_tight) / i_tight).abs() < 5e-3,
        "{i} vs {i_tight}"
    );
    let paper = run_json(&[]);
    assert_eq!(paper["peak_force_converged"], true);
    assert_eq!(paper["min_pressure_converged"], true);
}

#[test]
fn tolerance_and_dt_out_of_range_exit_2_naming_the_flag_and_range() {
    for (args, text) in [
        (
            ["--tolerance", "0"],
            "--tolerance = 0: must be in [1e-9, 0.001]",
        ),
        (
            ["--tolerance", "0.01"],
            "--tolerance = 0.01: must be in [1e-9, 0.001]",
        ),
        (
            ["--tolerance", "NaN"],
            "--tolerance = NaN: must be in [1e-9, 0.001]",
        ),
        (["--dt", "1e-8"], "--dt = 1e-8: must be in [1e-7, 0.01]"),
        (["--dt", "0.1"], "--dt = 0.1: must be in [1e-7, 0.01]"),
    ] {
        let out = bin().arg("run").args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(stderr(&out).contains(text), "{args:?}: {}", stderr(&out));
    }
}
