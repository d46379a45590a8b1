//! Modal structural damping (issue 26; model-bv-retreat.md R6): the reversal times and the
//! stiff plate's ending that R6 and R7 report from an independent fixed-step prototype, the
//! energy budget with the damping's work, and zeta = 0 as the undamped model's bytes.
//!
//! The prototype's numbers are given to 3-4 digits and come from fixed steps of 2.5e-4 and
//! finer; this solver runs at its default tolerance 2e-6. Their agreement is expected to about
//! 1e-3 in t and 1 % in force (the brief of issue 26), the tolerances below.

mod common;

use common::{assert_refused, bin, stderr};
use plate_impact::{solve_with, Case, Model, Numerics, Record, Separation, Solution, Termination};

/// The R6/R7 prototype's time resolution: its reversal and end times agree with ours to this.
const T_AGREE: f64 = 1e-3;
/// ... and its forces to this fraction.
const F_AGREE: f64 = 0.01;

fn bv(modes: usize, rigidity: f64, zeta: f64) -> Case {
    let mut c = Case {
        modes,
        separation: Separation::BrillouinVillat,
        damping_ratio: zeta,
        ..Case::paper()
    };
    c.plate.rigidity_n_m = rigidity;
    c
}

fn solve(case: &Case) -> Solution {
    solve_recorded(case, Record::Regime)
}

fn solve_recorded(case: &Case, record: Record) -> Solution {
    case.validate().expect("valid case");
    let num = Numerics::default();
    let model = Model::new(case.modes, &num).expect("valid model");
    solve_with(case.groups(), case.separation, &model, &num, record)
}

const PAPER_D: f64 = 2.86e6;

#[test]
fn damping_delays_the_paper_plates_first_reversal_as_r6() {
    // R6: 0.1775 undamped, 0.2215, 0.3465, 0.349 at zeta 1, 2, 3 %; measured here 0.17741,
    // 0.22163, 0.34663, 0.34886.
    for (zeta, t_r6) in [(0.0, 0.1775), (0.01, 0.2215), (0.02, 0.3465), (0.03, 0.349)] {
        let s = solve(&bv(7, PAPER_D, zeta));
        assert_eq!(
            s.termination,
            Termination::RearReversal,
            "zeta {zeta}: {:?}",
            s.failure
        );
        assert!(
            (s.t_end - t_r6).abs() <= T_AGREE,
            "zeta {zeta}: reversal at {}",
            s.t_end
        );
    }
}

#[test]
fn the_damped_reversal_converges_in_the_mode_count_as_r6() {
    // R6: with 2 %, 0.346-0.348 for 5, 7, 9 modes; measured 0.34778, 0.34663, 0.34663.
    let t: Vec<f64> = [5, 7, 9]
        .map(|n| {
            let s = solve(&bv(n, PAPER_D, 0.02));
            assert_eq!(s.termination, Termination::RearReversal, "{n} modes");
            s.t_end
        })
        .to_vec();
    for (n, t) in [5, 7, 9].iter().zip(&t) {
        assert!(
            (0.346 - T_AGREE..=0.348 + T_AGREE).contains(t),
            "{n} modes: reversal at {t}"
        );
    }
    let spread = t.iter().fold(0.0f64, |m, x| m.max((x - t[1]).abs()));
    assert!(spread <= 0.002, "{t:?}");
}

#[test]
fn a_damped_stiff_plate_never_reverses_and_ends_as_r7() {
    // R7, D = 1e8 N m, 7 modes, zeta 2 %: no retreat, fully wetted at 0.46064, peak 414.4
    // kN/m; measured 0.460642 and 414.33 (at 0.4488).
    let case = bv(7, 1e8, 0.02);
    let s = solve(&case);
    assert_eq!(s.termination, Termination::FullyWetted, "{:?}", s.failure);
    assert!((s.t_end - 0.46064).abs() <= T_AGREE, "t_end {}", s.t_end);
    let peak = case.scales().force_kn_per_m(s.peak.force);
    assert!((peak / 414.4 - 1.0).abs() <= F_AGREE, "peak {peak} kN/m");
}

#[test]
fn the_energy_budget_closes_with_the_damping_work() {
    // model.md 2.11 with the damping's work on the output side (model-bv-retreat.md R6). The
    // undamped runs close to 3e-6 (trailing edge) and 3e-5 (the variant, issue13.rs); with 2 %
    // damping measured 3.7e-6 (to the end, 0.482) and 2.8e-5 (to the reversal, 0.3466). The
    // work dissipated is 4.3e-3 and 2.3e-3 of the energy put in, 43 and 23 times the bound
    // below, so a budget without it would not close.
    for (case, bound) in [
        (
            Case {
                damping_ratio: 0.02,
                ..Case::paper()
            },
            1e-4,
        ),
        (bv(7, PAPER_D, 0.02), 1e-4),
    ] {
        let s = solve_recorded(&case, Record::Summary);
        let e = &s.energy;
        let input = e.plate_initial + e.towing;
        assert!(
            e.residual_rel < bound,
            "{case:?}: residual {}",
            e.residual_rel
        );
        assert!(
            e.dissipated > 10.0 * bound * input,
            "{case:?}: dissipated {}",
            e.dissipated
        );
        // Undamped, there is no such work.
        let undamped = solve_recorded(
            &Case {
                damping_ratio: 0.0,
                ..case
            },
            Record::Summary,
        );
        assert_eq!(undamped.energy.dissipated.to_bits(), 0.0f64.to_bits());
    }
}

/// Writes the paper case's JSON, CSV and figures into `dir` with `extra` flags; the summary.
fn outputs(dir: &std::path::Path, extra: &[&str]) -> Vec<u8> {
    let d = dir.to_str().unwrap();
    let out = bin()
        .args([
            "run",
            "--json",
            &format!("{d}/run.json"),
            "--csv",
            &format!("{d}/run.csv"),
        ])
        .args(["--plot", d])
        .args(extra)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    // The summary, without the lines naming the files written (their paths differ).
    out.stdout
        .split(|&b| b == b'\n')
        .filter(|l| !l.starts_with(b"wrote "))
        .flat_map(|l| l.iter().copied().chain([b'\n']))
        .collect()
}

#[test]
fn zero_damping_is_the_undamped_model_to_the_byte() {
    for sep in ["trailing-edge", "brillouin-villat"] {
        let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let plain = outputs(a.path(), &["--separation", sep]);
        let zero = outputs(b.path(), &["--separation", sep, "--damping-ratio", "0"]);
        assert_eq!(plain, zero, "{sep}: summary");
        for f in [
            "run.json",
            "run.csv",
            "motion.svg",
            "force.svg",
            "pressure.svg",
            "energy.svg",
        ] {
            let (x, y) = (
                std::fs::read(a.path().join(f)).unwrap(),
                std::fs::read(b.path().join(f)).unwrap(),
            );
            assert!(x == y, "{sep}: {f} differs with --damping-ratio 0");
        }
        let json = std::fs::read_to_string(a.path().join("run.json")).unwrap();
        assert!(
            !json.contains("damping_ratio") && !json.contains("dissipated"),
            "{sep}"
        );
    }
    // Damped, the JSON says so (case, groups, budget) and still meets its schema.
    let d = tempfile::tempdir().unwrap();
    let summary = outputs(d.path(), &["--damping-ratio", "0.02"]);
    assert!(String::from_utf8_lossy(&summary).contains(" + damping 0."));
    let path = d.path().join("run.json");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(v["case"]["damping_ratio"], 0.02);
    assert_eq!(v["nondimensional"]["damping_ratio"], 0.02);
    assert!(v["energy"]["dissipated"].as_f64().unwrap() > 0.0);
    common::validate_outputs_in(d.path());
    let svg = std::fs::read_to_string(d.path().join("energy.svg")).unwrap();
    assert!(svg.contains("structural damping (cumulative work)"));
}

#[test]
fn a_damping_ratio_out_of_range_is_refused_naming_it() {
    for (z, shown) in [("0.25", "0.25"), ("-0.01", "-0.01"), ("nan", "NaN")] {
        let out = bin().args(["run", "--damping-ratio", z]).output().unwrap();
        assert_refused(
            &out,
            &format!("--damping-ratio = {shown}: must be in [0, 0.2]"),
        );
    }
}

const SWEEP: &str = r#"{"name": "z", "plate": "paper-steel", "u_m_s": 24.0, "modes": 7,
  "separation": "brillouin_villat", "v_m_s": 6.0,
  "axes": [{"name": "alpha_deg", "from": 8.6, "to": 8.6, "count": 1},
           {"name": "damping_ratio", "from": 0.0, "to": 0.02, "count": 2}]}"#;

#[test]
fn damping_ratio_is_a_sweep_input_and_a_map_axis() {
    let (input, dir) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let file = input.path().join("z.json");
    std::fs::write(&file, SWEEP).unwrap();
    let out = bin()
        .args([
            "sweep",
            file.to_str().unwrap(),
            "--threads",
            "1",
            "--out-dir",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    common::validate_outputs_in(dir.path());
    let text = std::fs::read_to_string(dir.path().join("z.csv")).unwrap();
    // The two cells reverse at the undamped and the 2 % times of R6.
    assert!(
        text.lines().next().unwrap().contains("damping_ratio"),
        "{text}"
    );
    let ends: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| {
            let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
            let i = header.iter().position(|h| *h == "t_end").unwrap();
            l.split(',').nth(i).unwrap().parse().unwrap()
        })
        .collect();
    assert_eq!(ends.len(), 2, "{text}");
    assert!(
        (ends[0] - 0.1775).abs() <= T_AGREE && (ends[1] - 0.3465).abs() <= T_AGREE,
        "{ends:?}"
    );
    // A fixed value out of range, and a value both fixed and on an axis, are refused.
    let v: serde_json::Value = serde_json::from_str(SWEEP).unwrap();
    let mut fixed = v.clone();
    fixed["axes"][1] = serde_json::json!({"name": "v_m_s", "from": 6.0, "to": 6.0, "count": 1});
    fixed.as_object_mut().unwrap().remove("v_m_s");
    for (z, needle) in [
        (
            serde_json::json!(0.5),
            "`damping_ratio` = 0.5: must be in [0, 0.2]",
        ),
        (
            serde_json::json!(-1.0),
            "`damping_ratio` = -1: must be in [0, 0.2]",
        ),
    ] {
        let mut f = fixed.clone();
        f["damping_ratio"] = z;
        std::fs::write(&file, f.to_string()).unwrap();
        let out = bin()
            .args(["sweep", file.to_str().unwrap()])
            .output()
            .unwrap();
        assert_refused(&out, needle);
    }
    let mut twice = v.clone();
    twice["damping_ratio"] = serde_json::json!(0.01);
    std::fs::write(&file, twice.to_string()).unwrap();
    let out = bin()
        .args(["sweep", file.to_str().unwrap()])
        .output()
        .unwrap();
    assert_refused(&out, "`damping_ratio` = a number: is also on axes[1]");
    let mut axis = v;
    axis["axes"][1]["to"] = serde_json::json!(0.3);
    std::fs::write(&file, axis.to_string()).unwrap();
    let out = bin()
        .args(["sweep", file.to_str().unwrap()])
        .output()
        .unwrap();
    assert_refused(&out, "`axes[1].to` = 0.3: must be in [0, 0.2]");
}
