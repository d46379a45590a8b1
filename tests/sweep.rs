//! Sweeps: file validation, classification of known points, determinism across thread counts,
//! `check` exit codes, and the SVG map.

use plate_impact::sweep::{cell::solve_cell, spec};
use plate_impact::{Model, Termination};
use std::path::Path;

mod common;
use common::{bin, run_ok};

const GOOD: &str = r#"{"name": "t", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
  "alpha_deg": {"from": 6.0, "to": 10.0, "count": 3},
  "v_m_s": {"from": 2.0, "to": 6.0, "count": 3}}"#;

fn with(field: &str, value: &str) -> String {
    let mut v: serde_json::Value = serde_json::from_str(GOOD).unwrap();
    let new: serde_json::Value = serde_json::from_str(value).unwrap();
    let mut target = &mut v;
    let parts: Vec<&str> = field.split('.').collect();
    for p in &parts[..parts.len() - 1] {
        target = &mut target[*p];
    }
    target[parts[parts.len() - 1]] = new;
    v.to_string()
}

#[test]
fn sweep_file_validation_names_the_field_and_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let cases: Vec<(String, &str)> = vec![
        ("{\"name\": ".to_string(), "malformed"),
        (with("colour", "\"red\""), "colour"),
        (with("modes", "\"two\""), "modes"),
        (with("modes", "0"), "modes"),
        (with("modes", "2.5"), "modes"),
        (with("u_m_s", "-24"), "u_m_s"),
        (with("alpha_deg.count", "0"), "alpha_deg.count"),
        (with("alpha_deg.from", "12"), "alpha_deg.from"),
        (with("alpha_deg.to", "45"), "alpha_deg.to"),
        (with("v_m_s.from", "0"), "v_m_s.from"),
        (with("v_m_s.count", "1"), "v_m_s.to"),
        (with("plate", "\"balsa\""), "plate"),
        (
            with(
                "plate",
                r#"{"length_m": 2.4, "thickness_m": -0.05, "density_kg_m3": 7850, "rigidity_n_m": 2.86e6}"#,
            ),
            "plate.thickness_m",
        ),
        (with("plate", r#"{"length_m": 2.4}"#), "plate"),
        (with("numerics", r#"{"dt": 0}"#), "numerics.dt"),
        (with("numerics", r#"{"step": 1}"#), "numerics"),
        (
            with(
                "expect",
                r#"[{"alpha_deg": 8, "v_m_s": 6, "termination": "splash"}]"#,
            ),
            "expect[0].termination",
        ),
        (
            with(
                "expect",
                r#"[{"alpha_deg": 8, "boundary": ["exit", "fully_wetted"], "v_m_s_within": [5, 4]}]"#,
            ),
            "expect[0].v_m_s_within",
        ),
        (with("name", "\"../escape\""), "name"),
        (
            with("modes", "7").replace("\"numerics\"", "\"x\"").replace(
                "\"modes\":7",
                "\"modes\":7,\"numerics\":{\"tolerance\":0.1}",
            ),
            "numerics.tolerance",
        ),
    ];
    for (text, field) in &cases {
        let path = dir.path().join("s.json");
        std::fs::write(&path, text).unwrap();
        let out_dir = dir.path().join("out");
        let out = bin()
            .arg("sweep")
            .arg(&path)
            .arg("--out-dir")
            .arg(&out_dir)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{field}: {err}");
        assert!(err.contains(field), "{field}: {err}");
        assert!(err.contains("s.json"), "file not named: {err}");
        assert!(!out_dir.join("t.json").exists());
    }
    // A missing file is named too.
    let out = bin()
        .args(["sweep", "/no/such/sweep.json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/no/such/sweep.json"));
}

#[test]
fn axes_are_inclusive_and_single_points_allowed() {
    let p = spec::parse(
        &with("v_m_s", r#"{"from": 3.0, "to": 3.0, "count": 1}"#),
        "x",
    )
    .unwrap();
    assert_eq!(p.grid.y.values, vec![3.0]);
    let p = spec::parse(GOOD, "x").unwrap();
    assert_eq!(p.grid.x.values, vec![6.0, 8.0, 10.0]);
}

#[test]
fn known_points_classify_as_the_paper_map() {
    // [P] Fig. 2(a), rigid: fully wetted at large V (region A), zero angle in a band below (B),
    // exit at small V for the larger angles (C). The paper case is fully wetted.
    let plan = spec::parse(GOOD, "x").unwrap();
    let model = Model::new(2, &plan.numerics).expect("valid model");
    for (a, v, t) in [
        (8.6, 6.0, Termination::FullyWetted),
        (2.0, 0.5, Termination::ZeroAngle),
        (8.0, 3.0, Termination::ZeroAngle),
        (12.0, 1.0, Termination::Exit),
        (16.0, 0.5, Termination::Exit),
    ] {
        assert_eq!(solve_cell(&plan, &model, a, v).termination, t, "({a}, {v})");
    }
}

fn run_sweep(file: &str, threads: usize, dir: &Path) {
    run_ok(&["sweep", file, "--threads", &threads.to_string()], dir);
}

#[test]
fn output_is_identical_on_one_and_two_threads_and_the_svg_is_valid() {
    let (d1, d2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    run_sweep("sweeps/ci-small.json", 1, d1.path());
    run_sweep("sweeps/ci-small.json", 2, d2.path());
    for f in ["ci-small.json", "ci-small.svg"] {
        let a = std::fs::read(d1.path().join(f)).unwrap();
        let b = std::fs::read(d2.path().join(f)).unwrap();
        assert!(a == b, "{f} differs between 1 and 2 threads");
    }
    let svg = std::fs::read_to_string(d1.path().join("ci-small.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("valid XML");
    let text: String = doc
        .descendants()
        .filter_map(|n| n.text())
        .collect::<Vec<_>>()
        .join(" ");
    for w in [
        "fully wetted",
        "zero angle",
        "exit",
        "initial angle of attack",
        "(m/s)",
        "U = 24 m/s",
        "rigid",
    ] {
        assert!(text.contains(w), "SVG lacks {w:?}");
    }
    // The JSON holds the spec, the axes, one cell per grid point and refined boundaries.
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d1.path().join("ci-small.json")).unwrap()).unwrap();
    assert_eq!(v["cells"].as_array().unwrap().len(), 45);
    assert_eq!(v["alpha_deg"].as_array().unwrap().len(), 5);
    assert_eq!(v["spec"]["name"], "ci-small");
    let b = v["boundaries"].as_array().unwrap();
    assert!(!b.is_empty());
    for b in b {
        let w = b["bracket"][1].as_f64().unwrap() - b["bracket"][0].as_f64().unwrap();
        assert!(w <= 0.01 + 1e-12, "bracket {w}");
    }
    // plot redraws the same SVG from the JSON without solving.
    let out = bin()
        .arg("plot")
        .arg(d2.path().join("ci-small.json"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        std::fs::read(d2.path().join("ci-small.svg")).unwrap(),
        svg.as_bytes()
    );
}

#[test]
fn check_exit_codes() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, expect: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, with("expect", expect)).unwrap();
        p
    };
    // At alpha = 10 the rigid zero-angle/fully-wetted boundary is near V = 5.28 m/s.
    let good = write(
        "good.json",
        r#"[{"alpha_deg": 10.0, "boundary": ["zero_angle", "fully_wetted"], "v_m_s_within": [4.9, 5.7]},
            {"alpha_deg": 8.6, "v_m_s": 6.0, "termination": "fully_wetted"}]"#,
    );
    let out = bin().arg("check").arg(&good).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("2 passed, 0 failed"));
    let bad = write(
        "bad.json",
        r#"[{"alpha_deg": 10.0, "boundary": ["zero_angle", "fully_wetted"], "v_m_s_within": [5.5, 6.5]}]"#,
    );
    let out = bin().arg("check").arg(&bad).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(stdout.contains("FAIL") && stdout.contains("expected") && stdout.contains("found"));
    let wrong_point = write(
        "point.json",
        r#"[{"alpha_deg": 8.6, "v_m_s": 6.0, "termination": "exit"}]"#,
    );
    assert_eq!(
        bin()
            .arg("check")
            .arg(&wrong_point)
            .output()
            .unwrap()
            .status
            .code(),
        Some(1)
    );
    let unknown = write(
        "unknown.json",
        r#"[{"alpha_deg": 8.6, "v_m_s": 6.0, "termination": "splash"}]"#,
    );
    assert_eq!(
        bin()
            .arg("check")
            .arg(&unknown)
            .output()
            .unwrap()
            .status
            .code(),
        Some(2)
    );
}
