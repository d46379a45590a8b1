//! The mode count (issue 22): `--modes auto` against N + 4 modes, the per-run flag, and the
//! thickness refused below the linear-deflection bound.

mod common;

use common::{assert_refused, bin, stdout_ok};
use plate_impact::analysis::{analyse, analyse_auto};
use plate_impact::material::Material;
use plate_impact::{Case, Numerics, Record};

/// The auto run of `case` and the same case with four modes more: (chosen N, converged flag,
/// classes equal, largest relative difference of the figures the auto run flags converged in
/// time: peak force, lowest pressure, bending stress).
fn against_four_more(case: &Case) -> (usize, bool, bool, f64) {
    let n = Numerics::default();
    let a = analyse_auto(case, &n, Record::Summary, None)
        .unwrap()
        .report;
    let more = Case {
        modes: a.case.modes + 4,
        ..*case
    };
    let b = analyse(&more, &n, Record::Summary, None).unwrap().report;
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs();
    let mut worst = rel(a.max_bending_stress_mpa, b.max_bending_stress_mpa);
    if a.peak_force_converged {
        worst = worst.max(rel(a.peak_force_kn_per_m, b.peak_force_kn_per_m));
    }
    if a.min_pressure_converged {
        worst = worst.max(rel(a.min_pressure_kpa, b.min_pressure_kpa));
    }
    let m = a.modes_auto.expect("an auto run reports its choice");
    (
        a.case.modes,
        m.modes_converged,
        a.termination == b.termination,
        worst,
    )
}

#[test]
fn a_count_flagged_converged_agrees_with_four_modes_more() {
    // The acceptance of issue 22: class equal and figures within 1 % of N + 4 wherever the run
    // says modes_converged (measured: 0.86 %, 0.37 %, 0.23 %; docs/convergence.md).
    let p = Case::paper();
    let mut stiff = p;
    stiff.plate.rigidity_n_m = 1e12;
    let panel = Case {
        plate: Material::ALUMINIUM.plate(1.2, 0.012),
        alpha_deg: 14.0,
        v_m_s: 3.5,
        ..p
    };
    for (name, case) in [("paper", p), ("D 1e12", stiff), ("panel", panel)] {
        let (n, converged, same, worst) = against_four_more(&case);
        assert!(converged, "{name}: {n} modes not converged");
        assert!(same && worst <= 0.01, "{name}: {n} modes, {worst}");
    }
}

#[test]
fn the_thin_plates_of_the_issue_are_flagged_not_converged() {
    // 1 mm steel ends contact_reversal at 12 modes and a wetting jump at 16; 3 mm at 4 deg and
    // 2 m/s changes its peak force by 80 %: the flag must say so (the last mode carries 21 %
    // and 4.9 % of the curvature, against 0.8 % for a converged count).
    let p = Case::paper();
    let steel = |h: f64, alpha: f64, v: f64| Case {
        plate: Material::STEEL.plate(2.4, h),
        alpha_deg: alpha,
        v_m_s: v,
        ..p
    };
    for case in [steel(0.001, 8.6, 6.0), steel(0.003, 4.0, 2.0)] {
        let (n, converged, same, worst) = against_four_more(&case);
        assert_eq!(n, plate_impact::modes_rule::AUTO_MAX);
        assert!(!converged && (!same || worst > 0.01), "{n} {same} {worst}");
    }
}

#[test]
fn a_steel_thickness_line_from_1_to_10_mm_is_converged_wherever_flagged() {
    // The thickness map of issue 22's acceptance: h = 1..10 mm at V 2 and 5.5 m/s (0.4 s: each
    // starts at the cap, one solve, and ends early). None is flagged converged (measured: the
    // last mode carries 1.5-24 % of the curvature), and most of them are not (docs/convergence.md).
    for v in [2.0, 5.5] {
        for mm in 1..=10 {
            let case = Case {
                plate: Material::STEEL.plate(2.4, mm as f64 / 1000.0),
                v_m_s: v,
                ..Case::paper()
            };
            let (n, converged, same, worst) = against_four_more(&case);
            assert!(
                !converged || (same && worst <= 0.01),
                "{mm} mm, V {v}: {n} {worst}"
            );
        }
    }
}

#[test]
fn run_without_modes_keeps_seven_and_auto_says_its_choice() {
    // The paper's case keeps its 7 modes and prints no mode line; `auto` prints one.
    let paper = stdout_ok(&["run"]);
    assert!(paper.contains("(elastic, 7 modes)") && !paper.contains("modes: auto"));
    let thin = stdout_ok(&[
        "run",
        "--material",
        "steel",
        "--thickness-m",
        "0.001",
        "--modes",
        "auto",
    ]);
    assert!(thin.contains("modes: auto chose 12 (tried 12)"), "{thin}");
    assert!(thin.contains("NOT converged in the mode count"), "{thin}");
}

#[test]
fn a_thickness_below_the_linear_deflection_bound_is_refused() {
    // 1 nm of steel: alpha L / h = 3.6e8, far past alpha L / 1000 = 0.36 mm (docs/model.md 6).
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("r.json");
    let out = bin()
        .args([
            "run",
            "--material",
            "steel",
            "--thickness-m",
            "1e-9",
            "--json",
        ])
        .arg(&json)
        .output()
        .unwrap();
    assert_refused(
        &out,
        "--thickness-m = 1e-9: must be in [alpha length_m / 1000 = 3.61e-4 (rounded up)",
    );
    assert!(!json.exists());
    // 1 mm (alpha L = 360 h) is accepted.
    stdout_ok(&[
        "run",
        "--material",
        "steel",
        "--thickness-m",
        "0.001",
        "--modes",
        "2",
    ]);
    // A sweep file whose thickness axis starts below the bound is refused by its axis.
    let file = dir.path().join("thin.json");
    std::fs::write(
        &file,
        r#"{"name": "thin", "plate": {"preset": "steel", "length_m": 2.4},
            "axes": [{"name": "thickness_m", "from": 1e-6, "to": 0.01, "count": 2},
                     {"name": "v_m_s", "from": 1, "to": 2, "count": 2}],
            "alpha_deg": 8.6, "u_m_s": 24.0, "modes": 2}"#,
    )
    .unwrap();
    let out = bin()
        .args(["sweep"])
        .arg(&file)
        .arg("--out-dir")
        .arg(dir.path().join("o"))
        .output()
        .unwrap();
    assert_refused(&out, "thickness_m");
    assert!(!dir.path().join("o").exists());
}

#[test]
fn a_design_map_cell_says_whether_its_mode_count_is_converged() {
    // A rigidity axis at 12 modes: the floppy plate (D = 1e4 N m, its last mode carrying 4.7 %
    // of the curvature) is not converged, the stiff one (1e12, 0.74 %) is; a map with no plate
    // input on an axis has no such field (fig2a-elastic's bytes are unchanged).
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("spec.json");
    std::fs::write(
        &file,
        r#"{"name": "d", "plate": {"length_m": 2.4, "thickness_m": 0.054, "density_kg_m3": 7850},
            "axes": [{"name": "rigidity_n_m", "from": 1e4, "to": 1e12, "count": 2},
                     {"name": "v_m_s", "from": 6, "to": 6.5, "count": 2}],
            "alpha_deg": 8.6, "u_m_s": 24.0, "modes": 12}"#,
    )
    .unwrap();
    let out = dir.path().join("o");
    common::run_ok(&["sweep", file.to_str().unwrap()], &out);
    let map: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("d.json")).unwrap()).unwrap();
    let cells = map["cells"].as_array().unwrap();
    let at = |d: f64, v: f64| {
        cells
            .iter()
            .find(|c| c["rigidity_n_m"] == d && c["v_m_s"] == v)
            .unwrap()["modes_converged"]
            .clone()
    };
    assert_eq!(at(1e4, 6.0), false);
    assert_eq!(at(1e4, 6.5), false);
    assert_eq!(at(1e12, 6.0), true);
}
