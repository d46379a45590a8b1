//! The command line: exit codes, messages naming the flag and range, files written or not.

mod common;

use common::bin;

#[test]
fn bad_input_exits_2_naming_the_flag() {
    let cases: &[(&[&str], &str)] = &[
        (&["--length-m", "0"], "--length-m"),
        (&["--thickness-m", "-0.1"], "--thickness-m"),
        (&["--density-kg-m3", "0"], "--density-kg-m3"),
        (&["--rigidity-n-m", "-5"], "--rigidity-n-m"),
        (&["--u-m-s", "0"], "--u-m-s"),
        (&["--v-m-s", "-3"], "--v-m-s"),
        (&["--alpha-deg", "45"], "--alpha-deg"),
        (&["--alpha-deg", "0"], "--alpha-deg"),
        (&["--alpha-deg", "NaN"], "--alpha-deg"),
        (&["--v-m-s", "inf"], "--v-m-s"),
        (&["--modes", "0"], "--modes"),
        (&["--modes", "1"], "--modes"),
        (&["--modes", "99"], "--modes"),
        (&["--water-density-kg-m3", "0"], "--water-density-kg-m3"),
        (&["--dt", "0"], "--dt"),
        (&["--preset", "balsa"], "--preset"),
        (&["--u-m-s", "fast"], "--u-m-s"),
        // Plates from a material and the design criteria (issue 10).
        (&["--material", "balsa"], "--material"),
        (&["--youngs-modulus-pa", "2e11"], "--poisson-ratio"),
        (
            &["--material", "steel", "--poisson-ratio", "0.6"],
            "--poisson-ratio",
        ),
        (
            &["--material", "steel", "--youngs-modulus-pa", "0"],
            "--youngs-modulus-pa",
        ),
        (
            &["--material", "steel", "--rigidity-n-m", "1e6"],
            "--rigidity-n-m",
        ),
        (
            &["--material", "aluminium", "--thickness-m", "0.6"],
            "--thickness-m",
        ),
        (&["--yield-stress-pa", "0"], "--yield-stress-pa"),
        (&["--vapour-pressure-kpa", "500"], "--vapour-pressure-kpa"),
        (&["--ambient-pressure-kpa", "NaN"], "--ambient-pressure-kpa"),
    ];
    let dir = tempfile::tempdir().unwrap();
    for (args, flag) in cases {
        let json = dir.path().join("out.json");
        let out = bin()
            .arg("run")
            .args(*args)
            .arg("--json")
            .arg(&json)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(!json.exists(), "{args:?} wrote a file");
    }
}

#[test]
fn unwritable_json_exits_2_before_solving() {
    let out = bin()
        .args(["run", "--json", "/nonexistent-dir/x.json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--json"));
}

#[test]
fn run_writes_json_with_the_documented_fields() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("r.json");
    let csv = dir.path().join("r.csv");
    let out = bin()
        .args(["run", "--modes", "2", "--json"])
        .arg(&json)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    common::validate_output(&json);
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(v["termination"], "fully_wetted");
    for k in [
        "t_end",
        "t_end_s",
        "peak_force_kn_per_m",
        "t_peak",
        "c_at_peak",
        "c_dot_initial",
        "min_pressure_kpa",
        "max_bending_stress_mpa",
    ] {
        assert!(v[k].is_number(), "{k}");
    }
    // The rigid paper case does not cavitate (min -68 kPa gauge); no yield stress, no ratio.
    assert_eq!(v["cavitation"], false);
    assert!(v.get("stress_to_yield").is_none() && v.get("material").is_none());
    for k in ["mu", "gamma", "kappa", "v0"] {
        assert!(v["nondimensional"][k].is_number(), "{k}");
    }
    for k in [
        "plate_initial",
        "towing",
        "jet",
        "fluid",
        "plate_final",
        "residual_rel",
    ] {
        assert!(v["energy"][k].is_number(), "{k}");
    }
    let s = &v["series"];
    let n = s["t"].as_array().unwrap().len();
    for k in ["c", "c_dot", "force_kn_per_m", "a", "t_s"] {
        assert_eq!(s[k].as_array().unwrap().len(), n, "{k}");
    }
    assert_eq!(s["a"][0].as_array().unwrap().len(), 2);
    // Seconds are L/U times the nondimensional time (0.1 s for the paper's plate).
    let t = v["t_end"].as_f64().unwrap();
    assert!((v["t_end_s"].as_f64().unwrap() - 0.1 * t).abs() < 1e-12);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("t,t_s,c,c_dot,force_kn_per_m,a0,a1\n"));
    assert_eq!(text.lines().count(), n + 1);
}

#[test]
fn a_material_plate_gives_d_from_e_nu_and_h_and_a_stress_ratio() {
    // Aluminium, L = 1.2 m, h = 12 mm: D = 70e9 0.012^3 / (12 (1 - 0.33^2)) = 11311.86 N m,
    // rho_S = 2700 kg/m3, yield 215 MPa.
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("a.json");
    let out = bin()
        .args([
            "run",
            "--material",
            "aluminium",
            "--length-m",
            "1.2",
            "--thickness-m",
            "0.012",
        ])
        .args(["--modes", "4", "--json"])
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let d = v["case"]["plate"]["rigidity_n_m"].as_f64().unwrap();
    let want = 70e9 * 0.012f64.powi(3) / (12.0 * (1.0 - 0.33 * 0.33));
    assert!((d / want - 1.0).abs() < 1e-14, "{d}");
    assert_eq!(v["case"]["plate"]["density_kg_m3"], 2700.0);
    assert_eq!(v["material"]["yield_stress_pa"], 215e6);
    let ratio = v["stress_to_yield"].as_f64().unwrap();
    let stress = v["max_bending_stress_mpa"].as_f64().unwrap();
    assert!(stress > 0.0 && (ratio - stress / 215.0).abs() < 1e-12);
    // A rigid plate does not bend: no ratio (null), whatever the yield stress.
    let out = bin()
        .args(["run", "--material", "aluminium", "--modes", "2", "--json"])
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert!(v["stress_to_yield"].is_null());
    assert!(String::from_utf8_lossy(&out.stdout).contains("a rigid plate does not bend"));
}

/// Digits from settings looser than the default carry a note under the summary (the
/// convergence study checks the default only, README "Convergence"): a tolerance above 2e-6
/// (at 1e-3 the elastic paper case's peak force is 1.8 % low and its pressure minimum 13 %), or
/// a fixed step; the default and a tighter tolerance print none.
#[test]
fn loose_settings_are_flagged_under_the_summary() {
    let text = |extra: &[&str]| {
        let out = bin()
            .args(["run", "--modes", "2"])
            .args(extra)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{extra:?}");
        String::from_utf8(out.stdout).unwrap()
    };
    let loose = text(&["--tolerance", "1e-3"]);
    assert!(
        loose.contains("note: tolerance 1.0e-3 is looser than the default 2e-6"),
        "{loose}"
    );
    let fixed = text(&["--dt", "1e-3"]);
    assert!(
        fixed.contains("note: fixed dt = 1.0e-3 is for convergence studies"),
        "{fixed}"
    );
    for quiet in [text(&[]), text(&["--tolerance", "1e-7"])] {
        assert!(!quiet.contains("note:"), "{quiet}");
    }
}

/// The same for a sweep file's numerics: its note comes before the map (stdout), and a sweep
/// at the default says nothing of the kind.
#[test]
fn a_sweep_with_loose_numerics_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let sweep = |numerics: &str| small_sweep(dir.path(), numerics, &["--fresh"]);
    let loose = sweep(r#", "numerics": {"tolerance": 1e-4}"#);
    assert!(
        loose.contains("numerics.tolerance 1.0e-4 is looser than the default 2e-6"),
        "{loose}"
    );
    let fixed = sweep(r#", "numerics": {"dt": 1e-3}"#);
    assert!(
        fixed.contains("numerics.dt = 1.0e-3 is a fixed step"),
        "{fixed}"
    );
    assert!(!sweep("").contains("note:"));
}

/// `--resume` with no checkpoint says so (it used to say "resuming DIR/<name>.partial.jsonl: 0
/// of 4 cells already done" of a file that did not exist) and solves every cell.
#[test]
fn resume_without_a_checkpoint_says_there_is_none() {
    let dir = tempfile::tempdir().unwrap();
    let said = small_sweep(dir.path(), "", &["--resume"]);
    assert!(
        said.contains("no checkpoint output/small.partial.jsonl to resume: solving every cell"),
        "{said}"
    );
    assert!(!said.contains("resuming"), "{said}");
    assert!(said.contains("small: 4 cells"), "{said}");
}

/// Writes a 2 x 2 rigid sweep `small.json` into `dir` (its JSON ending in `extra`, e.g. a
/// `numerics` field), runs `sweep small.json --quiet` there with `flags`, and returns stdout
/// (the run must exit 0).
fn small_sweep(dir: &std::path::Path, extra: &str, flags: &[&str]) -> String {
    std::fs::write(
        dir.join("small.json"),
        format!(
            r#"{{"name": "small", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
            "alpha_deg": {{"from": 6, "to": 8, "count": 2}},
            "v_m_s": {{"from": 2, "to": 3, "count": 2}}{extra}}}"#
        ),
    )
    .unwrap();
    let out = bin()
        .current_dir(dir)
        .args(["sweep", "small.json", "--quiet"])
        .args(flags)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{extra} {flags:?}");
    String::from_utf8(out.stdout).unwrap()
}
