//! Figures of one impact (`run --plot`) and the pressure snapshots of the run JSON: the pressure
//! integrates to the force, the SVG files are valid XML with axis titles and legends, and the
//! paper's sub-atmospheric pressures show (model.md 4.2).

use plate_impact::snapshots::{pressure_snapshots, state_at, PressureSnapshot, SNAPSHOT_POINTS};
use plate_impact::{solve, Case, Model, Numerics, Record};
use std::path::Path;

mod common;
use common::bin;

/// int_0^c p ds from the returned (s, p) alone, in the units of p times L.
///
/// With s = c (1 - cos theta)/2, ds = (c/2) sin theta d theta turns the spray-root singularity
/// p ~ (c - s)^(-1/2) ~ 1/(pi - theta) into the bounded, smooth integrand p sin theta. The
/// trapezoid rule in theta is used between the points, and the two end gaps are closed with the
/// integrand's values at theta = 0 (zero: p is bounded at the trailing edge) and at theta = pi
/// (extrapolated linearly from the last two points).
fn integrate(s: &[f64], p: &[f64], c: f64) -> f64 {
    let th: Vec<f64> = s
        .iter()
        .map(|s| (1.0 - 2.0 * s / c).clamp(-1.0, 1.0).acos())
        .collect();
    let f: Vec<f64> = th
        .iter()
        .zip(p)
        .map(|(t, p)| p * 0.5 * c * t.sin())
        .collect();
    let n = th.len();
    let mut sum = 0.5 * th[0] * f[0];
    for i in 1..n {
        sum += 0.5 * (th[i] - th[i - 1]) * (f[i] + f[i - 1]);
    }
    let slope = (f[n - 1] - f[n - 2]) / (th[n - 1] - th[n - 2]);
    let f_pi = f[n - 1] + slope * (std::f64::consts::PI - th[n - 1]);
    sum + 0.5 * (std::f64::consts::PI - th[n - 1]) * (f[n - 1] + f_pi)
}

#[test]
fn snapshots_integrate_to_the_force() {
    let case = Case::paper();
    let num = Numerics::default();
    let model = Model::new(case.modes, &num).expect("valid model");
    let sol = solve(case.groups(), &model, &num, Record::Full);
    let sc = case.scales();
    let l = case.plate.length_m;
    let kn = sc.force_n_per_m / 1e3;
    // The paper's Figure 2(b) times, the two of 2(d), the peak and the end.
    let times = [
        0.05, 0.10, 0.19, 0.29, 0.39, 0.45, sol.peak.t, 0.47, 0.48, sol.t_end,
    ];
    let (snaps, skipped) = pressure_snapshots(&model, &sol, &sc, &times);
    assert!(skipped.is_empty(), "{skipped:?}");
    assert_eq!(snaps.len(), times.len());
    let h = sol.history.as_ref().unwrap();
    for s in &snaps {
        assert_eq!(s.s.len(), SNAPSHOT_POINTS);
        assert_eq!(s.p_kpa.len(), SNAPSHOT_POINTS);
        assert!(s.s.windows(2).all(|w| w[0] < w[1]) && s.s[0] > 0.0 && *s.s.last().unwrap() < s.c);
        // kPa times s in L (metres / L): kN per metre span.
        let from_p = integrate(&s.s, &s.p_kpa, s.c) * l;
        let force = state_at(h, s.t).unwrap().force * kn;
        let rel = (from_p / force - 1.0).abs();
        println!(
            "t = {:.4}: c = {:.4}, int p ds = {from_p:.3} kN/m, force = {force:.3} kN/m, rel {rel:.2e}",
            s.t, s.c
        );
        // 2 %: the acceptance. The force is mu (a_ddot_0 + kappa) from (13), the
        // integral the pressure of model.md 2.7 at the interpolated state; they agree to the
        // quadrature error above, O(h^2) with h = pi/256, far inside 2 % even at t = 0.48
        // where F (22 kN/m) is a small difference of +-100 kPa regions.
        assert!(rel < 0.02, "t = {}: {from_p} vs {force} kN/m", s.t);
        // Tighter, as a regression check: what is left is the mismatch between the
        // interpolated force and the pressure of the interpolated state (bilinear in c and the
        // amplitudes), largest at the end point interpolated by the event search (2.7e-4 when
        // written); everywhere else ~1e-6.
        assert!(rel < 1e-3, "t = {}: rel {rel:.2e}", s.t);
    }
    // The elastic minimum at t = 0.48 (model.md 4.2: -112 kPa at s = 0.18): within 5 kPa and
    // 0.02 in s (the grid spacing there is ~0.01; model.md prints 3 digits).
    let s48 = snaps.iter().find(|s| s.t == 0.48).unwrap();
    let (j, p) = min_of(s48);
    assert!((p + 112.0).abs() < 5.0, "min {p} kPa");
    assert!((s48.s[j] - 0.18).abs() < 0.02, "at s = {}", s48.s[j]);
}

fn min_of(s: &PressureSnapshot) -> (usize, f64) {
    s.p_kpa.iter().enumerate().fold(
        (0, f64::INFINITY),
        |b, (j, p)| if *p < b.1 { (j, *p) } else { b },
    )
}

#[test]
fn t_zero_and_times_after_the_end_are_dropped() {
    let mut case = Case::paper();
    case.modes = 2;
    let num = Numerics::default();
    let model = Model::new(2, &num).expect("valid model");
    let sol = solve(case.groups(), &model, &num, Record::Full);
    let (snaps, skipped) = pressure_snapshots(&model, &sol, &case.scales(), &[0.0, 0.3, 5.0]);
    assert_eq!(snaps.len(), 1);
    assert_eq!(snaps[0].t, 0.3);
    let dropped: Vec<f64> = skipped.iter().map(|s| s.t).collect();
    assert_eq!(dropped, vec![0.0, 5.0]);
}

/// Parses an SVG file as XML and returns all its text, one string per text node.
fn svg_texts(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{}: not valid XML: {e}", path.display()));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    doc.descendants()
        .filter(|n| n.is_text())
        .filter_map(|n| n.text())
        .map(|t| t.trim().to_string())
        .filter(|t| !t.is_empty())
        .collect()
}

fn has(texts: &[String], needle: &str) -> bool {
    texts.iter().any(|t| t.contains(needle))
}

#[test]
fn paper_case_figures_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("r.json");
    let out = bin()
        .args([
            "run",
            "--compare-rigid",
            "--snapshots",
            "0.45,0.48",
            "--plot",
        ])
        .arg(dir.path())
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    common::validate_output(&json);

    // Four figures, valid XML, each with its axis titles, a legend and a title.
    let svgs: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "svg"))
        .collect();
    assert!(svgs.len() >= 4, "{svgs:?}");
    let expect: [(&str, &[&str]); 4] = [
        (
            "motion.svg",
            &[
                "Plate position",
                "x = t + s, position in the fluid frame (units L = 2.4 m)",
                "plate height zeta (units alpha L",
                "contact point x = t + c",
                "t = 0.48, c = 0.99",
                "t = 0.00, c = 0.000",
            ],
        ),
        (
            "force.svg",
            &[
                "Force per metre span",
                "time t (units L/U = 0.1000 s)",
                "force F (kN per metre span)",
                "elastic, 7 modes: peak 432",
                "rigid, 2 modes: peak 217",
            ],
        ),
        (
            "pressure.svg",
            &[
                "Pressure along the plate at t = 0.450, 0.480",
                "s, distance from the trailing edge (units L = 2.4 m)",
                "gauge pressure p (kPa)",
                "p = 0 (atmospheric)",
                "elastic, 7 modes, t = 0.480",
                "rigid, 2 modes, t = 0.450",
            ],
        ),
        (
            "energy.svg",
            &[
                "Energy budget",
                "energy (kJ per metre span)",
                "bending stress at the wetted face (MPa",
                "jet energy",
                "bulk fluid kinetic energy",
                "towing work",
                "max |stress| 160 MPa",
            ],
        ),
    ];
    for (name, needles) in expect {
        let texts = svg_texts(&dir.path().join(name));
        for n in needles {
            assert!(has(&texts, n), "{name}: no text {n:?} in {texts:?}");
        }
    }

    // The JSON's snapshots: the two times asked for, fine near the spray root, and the
    // sub-atmospheric pressures of [P] Fig. 2(d).
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let snaps = v["snapshots"].as_array().unwrap();
    assert_eq!(snaps.len(), 2);
    let l = v["case"]["plate"]["length_m"].as_f64().unwrap();
    let series_t: Vec<f64> = serde_json::from_value(v["series"]["t"].clone()).unwrap();
    let series_f: Vec<f64> = serde_json::from_value(v["series"]["force_kn_per_m"].clone()).unwrap();
    for (snap, t) in snaps.iter().zip([0.45, 0.48]) {
        assert_eq!(snap["t"].as_f64().unwrap(), t);
        let c = snap["c"].as_f64().unwrap();
        let s: Vec<f64> = serde_json::from_value(snap["s"].clone()).unwrap();
        let p: Vec<f64> = serde_json::from_value(snap["p_kpa"].clone()).unwrap();
        assert_eq!(s.len(), p.len());
        assert!(s.len() >= 200);
        // Resolved spray root: the last point within 1e-4 c of s = c, where p has risen well
        // above any interior value (the sqrt peak).
        assert!(c - s[s.len() - 1] < 1e-4 * c);
        // The force of the series at t, interpolated linearly; 2 % as in the library test.
        let j = series_t.partition_point(|&x| x <= t);
        let w = (t - series_t[j - 1]) / (series_t[j] - series_t[j - 1]);
        let force = series_f[j - 1] + w * (series_f[j] - series_f[j - 1]);
        let from_p = integrate(&s, &p, c) * l;
        assert!(
            (from_p / force - 1.0).abs() < 0.02,
            "t = {t}: {from_p} vs {force}"
        );
    }
    let p48: Vec<f64> = serde_json::from_value(snaps[1]["p_kpa"].clone()).unwrap();
    let min48 = p48.iter().cloned().fold(f64::INFINITY, f64::min);
    // The acceptance: below -95 kPa (model.md 4.2: -112 kPa; the rigid plate -68).
    assert!(min48 < -95.0, "elastic min at t = 0.48: {min48} kPa");
}

#[test]
fn rigid_run_figures_and_dropped_snapshots() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("figs");
    let json = dir.path().join("r.json");
    let out = bin()
        .args(["run", "--modes", "2", "--snapshots", "0,0.3,9", "--plot"])
        .arg(&plot)
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    // Warnings go to stderr, the summary (data) to stdout.
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("warning: pressure snapshot at t = 0 dropped"),
        "{stderr}"
    );
    assert!(stderr.contains("t = 9 dropped"), "{stderr}");
    assert!(!String::from_utf8_lossy(&out.stdout).contains("dropped"));
    common::validate_output(&json);
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(v["snapshots"].as_array().unwrap().len(), 1);
    for name in plate_impact::plot::FIGURE_FILES {
        let texts = svg_texts(&plot.join(name));
        assert!(!texts.is_empty(), "{name}");
    }
    assert!(has(
        &svg_texts(&plot.join("energy.svg")),
        "rigid plate: no bending"
    ));
}

#[test]
fn json_without_snapshots_flag_has_peak_and_end() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("r.json");
    let out = bin()
        .args(["run", "--modes", "2", "--json"])
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    common::validate_output(&json);
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let snaps = v["snapshots"].as_array().unwrap();
    assert_eq!(snaps.len(), 2);
    assert_eq!(snaps[0]["t"], v["t_peak"]);
    assert_eq!(snaps[1]["t"], v["t_end"]);
}

#[test]
fn bad_snapshots_and_plot_dir_exit_2_before_solving() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("r.json");
    for bad in ["-0.1", "abc", "nan", "inf", "", "0.4,,0.5", "0.45;0.48"] {
        let out = bin()
            .args(["run", "--snapshots", bad, "--json"])
            .arg(&json)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("--snapshots") && err.contains(">= 0"),
            "{bad:?}: {err}"
        );
        assert!(!json.exists(), "{bad:?} wrote a file");
    }
    // A directory that cannot be created: its parent is a regular file.
    let file = dir.path().join("plain");
    std::fs::write(&file, b"").unwrap();
    let out = bin()
        .args(["run", "--plot"])
        .arg(file.join("figs"))
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--plot"));
    assert!(!json.exists());
    assert!(
        String::from_utf8_lossy(&out.stdout).is_empty(),
        "solved before failing"
    );
}

/// A rigid map's hover text says the plate does not bend, instead of a stress of 0 MPa that
/// reads as a computed value (issue 24's hostile reading of the maps).
#[test]
fn rigid_map_hover_text_has_no_bending_stress() {
    let dir = tempfile::tempdir().unwrap();
    let r = bin()
        .args(["sweep", "ci-small", "-q", "--out-dir"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0));
    let svg = std::fs::read_to_string(dir.path().join("ci-small.svg")).unwrap();
    assert!(svg.contains("largest bending stress: none (a rigid plate does not bend)"));
    assert!(!svg.contains("bending stress 0 MPa"));
}
