//! The command line: exit codes, messages naming the flag and range, files written or not.

mod common;

use common::{bin, stdout_ok};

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

/// The numbers of a summary line, each with the unit of its last printed digit ("0.4818":
/// 1e-4, "433": 1, "1.216e6": 1e3), and the words between them; the diagnostics that a tighter
/// tolerance is meant to change (steps, rejected attempts, the tolerance, the residuals, |P1|)
/// are left out.
fn figures(line: &str) -> (Vec<(f64, f64)>, Vec<String>) {
    let tokens: Vec<&str> = line.split_whitespace().collect();
    let (mut numbers, mut words) = (Vec::new(), Vec::new());
    for (i, token) in tokens.iter().enumerate() {
        let t = token
            .trim_start_matches('(')
            .trim_end_matches([')', ',', ';']);
        let Ok(x) = t.parse::<f64>() else {
            words.push(token.to_string());
            continue;
        };
        let prev = |k: usize| i.checked_sub(k).map_or("", |j| tokens[j]);
        let next = tokens.get(i + 1).copied().unwrap_or("");
        let diagnostic = matches!(prev(1), "tolerance" | "residual" | "<=")
            || (prev(1), prev(2)) == ("max", "residual")
            || matches!(next, "steps" | "rejected),");
        if diagnostic {
            continue;
        }
        let (mantissa, exponent) = t.split_once('e').unwrap_or((t, "0"));
        let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
        let unit = 10f64.powi(exponent.parse::<i32>().unwrap() - decimals);
        numbers.push((x, unit));
    }
    (numbers, words)
}

/// Issue 9's rule for the printed figures: a digit is earned when the default run and a run
/// 100 times tighter (2e-8) print the same digits or differ by at most one unit in the last
/// place (src/report/digits.rs). The paper's case, rigid and elastic, with either separation
/// condition (the elastic Brillouin-Villat run ends in a rear reversal, whose digits are
/// fewer): every figure of the two summaries within one unit of the coarser last digit.
#[test]
fn the_summary_prints_only_digits_a_100x_tighter_run_confirms() {
    let summary = |args: &[&str], tolerance: &str| {
        let out = bin()
            .arg("run")
            .args(args)
            .args(["--tolerance", tolerance])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        String::from_utf8(out.stdout).unwrap()
    };
    let bv = ["--separation", "brillouin-villat"];
    // A stiff plate (gamma 126) prints to its own table's digits (src/report/digits.rs STIFF).
    for args in [
        &[][..],
        &["--modes", "2"],
        &bv,
        &["--modes", "2", bv[0], bv[1]],
        &["--rigidity-n-m", "1e9"],
    ] {
        let (default, tight) = (summary(args, "2e-6"), summary(args, "2e-8"));
        assert_eq!(
            default.lines().count(),
            tight.lines().count(),
            "{default}\n{tight}"
        );
        let mut compared = 0;
        for (a, b) in default.lines().zip(tight.lines()) {
            let ((na, wa), (nb, wb)) = (figures(a), figures(b));
            assert_eq!(wa, wb, "{args:?}:\n{a}\n{b}");
            assert_eq!(na.len(), nb.len(), "{args:?}:\n{a}\n{b}");
            for ((x, ux), (y, uy)) in na.into_iter().zip(nb) {
                // One unit of the coarser digit, and round-off of the parse.
                let unit = ux.max(uy);
                assert!(
                    (x - y).abs() <= unit * (1.0 + 1e-9),
                    "{args:?}: {x} vs {y}\n{a}\n{b}"
                );
                compared += 1;
            }
        }
        // The figures of the run's lines (inputs included): none was skipped by accident.
        assert!(compared >= 30, "{args:?}: {compared} figures\n{default}");
    }
    // The issue's figures keep the digits they earn: fully wetted at 0.4818, 433 kN/m (432.6 at
    // the default, 432.7 converged: the fourth figure is not earned over the study's cases), at
    // t = 0.456 (located by the cubic through four samples, issue 22: 0.45555 at the default,
    // 0.45556 converged; sampled before, 0.45550 printed 0.455); the
    // lowest pressure's time to 0.01 (its bound, 4e-3 of t_end, is set by a flat minimum of
    // the study: src/report/digits.rs).
    let elastic = summary(&[], "2e-6");
    assert!(
        elastic.contains("t_end = 0.4818 L/U (0.04818 s)"),
        "{elastic}"
    );
    assert!(
        elastic.contains("peak force 433 kN/m at t = 0.456"),
        "{elastic}"
    );
    assert!(
        elastic.contains("min pressure -127 kPa at t = 0.48,"),
        "{elastic}"
    );
    assert!(
        elastic.contains("energy at t = 0.4818 (units 74.75 kJ/m): plate 0.2690"),
        "{elastic}"
    );
    // The stiff plate's lowest pressure is at the end, t = 0.48690 at 2e-8; located, 0.48682 at
    // the default (sampled before, 0.47719, printed 0.48).
    let stiff = summary(&["--rigidity-n-m", "1e9"], "2e-6");
    assert!(
        stiff.contains("min pressure -70 kPa at t = 0.49, s = 0.6;")
            && stiff.contains("note: a stiff plate (gamma = 126 >= 10)"),
        "{stiff}"
    );
    assert!(!elastic.contains("stiff plate"), "{elastic}");
    let rigid = summary(&["--modes", "2"], "2e-6");
    assert!(
        rigid.contains("peak force 217.7 kN/m at t = 0.442"),
        "{rigid}"
    );
}

#[test]
fn the_figure_parser_reads_the_unit_of_the_last_digit() {
    let (n, w) = figures("peak force 1.216e6 kN/m at t = 0.4818 (c = 0.883); impulse 6 kN s/m");
    assert_eq!(
        n,
        [(1.216e6, 1e3), (0.4818, 1e-4), (0.883, 1e-3), (6.0, 1.0)]
    );
    assert_eq!(w[..3], ["peak", "force", "kN/m"]);
    let (n, _) =
        figures("t_end = 0.4818 L/U (0.04818 s), 337 steps (59 rejected), tolerance 2.0e-6");
    assert_eq!(n, [(0.4818, 1e-4), (0.04818, 1e-5)]);
    let (n, _) = figures("Wagner (11) residual max 5.6e-6");
    assert_eq!(n, [(11.0, 1.0)]);
}

/// Digits from settings looser than the default carry a note under the summary (the
/// convergence study checks the default only, README "Convergence"): a tolerance above 2e-6
/// (at 1e-3 the elastic paper case's peak force is 1.8 % low and its pressure minimum 13 %), or
/// a fixed step; the default and a tighter tolerance print none.
#[test]
fn loose_settings_are_flagged_under_the_summary() {
    let text = |extra: &[&str]| stdout_ok(&[&["run", "--modes", "2"], extra].concat());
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

/// Settings a hostile pass found taken without a word (2026-12-15): --tolerance beside --dt
/// (ignored by fixed steps) is refused; fewer sine terms than the checked ones are noted; the
/// sweep summary counts in the singular too.
#[test]
fn odd_settings_are_refused_or_noted() {
    let out = bin()
        .args(["run", "--dt", "1e-4", "--tolerance", "1e-6"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot be used with"));
    let out = bin().args(["run", "--sine-terms", "8"]).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("note: 8 sine terms, fewer than the automatic 34"),
        "{text}"
    );
    let dir = tempfile::tempdir().unwrap();
    let text = small_sweep(dir.path(), "", &["--threads", "1"]);
    assert!(text.contains(" s on 1 thread\n"), "{text}");
    // Flags that change nothing say so, on stderr (stdout is the summary alone).
    let note = |args: &[&str], said: &str| {
        let out = bin().arg("run").args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        let text = String::from_utf8(out.stderr).unwrap();
        assert!(text.contains(said), "{args:?}: {text}");
        assert!(!String::from_utf8(out.stdout).unwrap().contains(said));
    };
    note(
        &["--modes", "2", "--snapshots", "0.3"],
        "note: --snapshots has no effect",
    );
    note(
        &["--modes", "2", "--compare-rigid"],
        "note: --compare-rigid with 2 modes compares the rigid plate with itself",
    );
}
