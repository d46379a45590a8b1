//! Any two inputs as axes (issue 10): validation of the file through the binary (exit 2 naming
//! the field, nothing written), and a non-(alpha, V) pair through resume, shards and merge,
//! refinement along a non-V axis, and `check`.

use serde_json::Value;
use std::path::Path;

mod common;
use common::{bin, run_ok, stderr, stdout};

/// A rigid steel bottom, thickness x V (rigid: fast, and the thickness still sets the mass).
const TH: &str = r#"{"name": "th", "plate": {"preset": "steel", "length_m": 2.4}, "modes": 2,
  "alpha_deg": 8.6, "u_m_s": 24.0,
  "axes": [{"name": "thickness_m", "from": 0.01, "to": 0.06, "count": 3},
           {"name": "v_m_s", "from": 1.0, "to": 9.0, "count": 5}]}"#;

/// TH with `field` (a dotted path; `axes.1.name` indexes the list) set to `value`, or removed
/// when `value` is empty.
fn with(field: &str, value: &str) -> String {
    let mut v: Value = serde_json::from_str(TH).unwrap();
    let parts: Vec<&str> = field.split('.').collect();
    let mut target = &mut v;
    for p in &parts[..parts.len() - 1] {
        target = match p.parse::<usize>() {
            Ok(i) => &mut target[i],
            Err(_) => &mut target[*p],
        };
    }
    let last = parts[parts.len() - 1];
    if value.is_empty() {
        target.as_object_mut().unwrap().remove(last);
    } else {
        target[last] = serde_json::from_str(value).unwrap();
    }
    v.to_string()
}

fn sweep_fails(text: &str, needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.json");
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let r = bin()
        .arg("sweep")
        .arg(&file)
        .arg("--out-dir")
        .arg(&out)
        .output()
        .unwrap();
    let err = stderr(&r);
    assert_eq!(r.status.code(), Some(2), "{needle}: {err}");
    assert!(err.contains(needle), "{needle}: {err}");
    assert!(err.contains("s.json"), "file not named: {err}");
    assert!(!out.join("th.json").exists() && !out.join("th.csv").exists());
}

#[test]
fn axis_validation_names_the_field_and_exits_2() {
    // v0 = V/(alpha U) on an axis against alpha, and a fixed v0 with alpha on an axis.
    let v0_alpha = r#"{"name": "th", "plate": {"preset": "steel", "length_m": 2.4, "thickness_m": 0.02},
      "modes": 2, "u_m_s": 24.0,
      "axes": [{"name": "alpha_deg", "from": 4, "to": 12, "count": 3},
               {"name": "v0", "from": 0.5, "to": 2, "count": 3}]}"#;
    let v0_fixed = v0_alpha
        .replace(
            "\"v0\", \"from\": 0.5, \"to\": 2",
            "\"u_m_s\", \"from\": 20, \"to\": 28",
        )
        .replace("\"u_m_s\": 24.0", "\"v0\": 1.5");
    let table: Vec<(String, &str)> = vec![
        // Unknown names, and two axes of one input.
        (with("axes.0.name", "\"thickness\""), "axes[0].name"),
        (with("axes.1.name", "\"thickness_m\""), "axes[1].name"),
        (with("axes", "[]"), "axes"),
        // An input both a number and an axis, or neither.
        (with("v_m_s", "3.0"), "v_m_s"),
        (with("plate.thickness_m", "0.02"), "plate.thickness_m"),
        (with("alpha_deg", ""), "alpha_deg"),
        (with("u_m_s", ""), "u_m_s"),
        (
            with("alpha_deg", r#"{"from": 2, "to": 4, "count": 2}"#),
            "alpha_deg",
        ),
        // v0 = V/(alpha U) with a swept alpha, or beside V.
        (v0_alpha.to_string(), "axes[1].name"),
        (v0_fixed, "field `v0`"),
        (with("v0", "1.5"), "field `v0`"),
        // Ranges per field, through the axis that carries it.
        (with("axes.0.to", "0.6"), "axes[0].to"),
        (with("axes.0.from", "0"), "axes[0].from"),
        (with("axes.1.to", "1e4"), "axes[1].to"),
        (with("axes.0.name", "\"density_kg_m3\""), "axes[0].name"),
        (with("axes.0.name", "\"youngs_modulus_pa\""), "axes[0].name"),
        (with("axes.0.name", "\"rigidity_n_m\""), "axes[0].name"),
        (
            with("axes.1.name", "\"v0\"").replace("\"to\":9.0", "\"to\":2000"),
            "axes[1].to",
        ),
        (with("axes.1.count", "0"), "axes[1].count"),
        (with("axes.0.count", "1"), "axes[0].to"),
        // Closer grid points than the resolution: 4 and 4 + 1 ulp.
        (
            with("axes.1.from", "4").replace("\"to\":9.0", "\"to\":4.000000000000001"),
            "axes[1].to",
        ),
        // Plates: the paper's plate fixes h; a plate by D takes no E; a preset fixes rho_S.
        (with("plate", "\"paper-steel\""), "axes[0].name"),
        (with("plate.rigidity_n_m", "1e6"), "plate.rigidity_n_m"),
        (with("plate.density_kg_m3", "2700"), "plate.density_kg_m3"),
        (with("plate.preset", "\"balsa\""), "plate.preset"),
        (
            with("plate", r#"{"length_m": 2.4, "density_kg_m3": 7850}"#),
            "plate",
        ),
        (
            with(
                "plate",
                r#"{"length_m": 2.4, "density_kg_m3": 7850, "youngs_modulus_pa": 2e11}"#,
            ),
            "plate.poisson_ratio",
        ),
        (with("plate.yield_stress_pa", "-1"), "plate.yield_stress_pa"),
        (with("vapour_pressure_kpa", "200"), "vapour_pressure_kpa"),
        // Refinement named by the second axis' unit and bounded by its resolution.
        (
            with("refine", r#"{"tolerance_m_s": 1e-300}"#),
            "refine.tolerance_m_s",
        ),
        (
            with("refine", r#"{"tolerance_m": 0.001}"#),
            "refine.tolerance_m",
        ),
        // Expectations: axis names only, never `failed`.
        (
            with(
                "expect",
                r#"[{"thickness_m": 0.02, "v_m_s": 5, "termination": "failed"}]"#,
            ),
            "expect[0].termination",
        ),
        (
            with(
                "expect",
                r#"[{"alpha_deg": 8, "v_m_s": 5, "termination": "exit"}]"#,
            ),
            "expect[0].alpha_deg",
        ),
        (
            with(
                "expect",
                r#"[{"thickness_m": 0.02, "boundary": ["exit", "failed"], "v_m_s_within": [1, 2]}]"#,
            ),
            "expect[0].boundary[1]",
        ),
        (
            with(
                "expect",
                r#"[{"v_m_s": 2, "boundary": ["exit", "zero_angle"], "thickness_m_within": [0.01, 0.02]}]"#,
            ),
            "expect[0].thickness_m_within",
        ),
        // Maps: known fields, each once, a log scale only where the field is positive, stress
        // only for an elastic plate.
        (with("maps", r#"["stress"]"#), "maps[0]"),
        (with("maps", r#"["t_end", "t_end"]"#), "maps[1]"),
        (
            with("maps", r#"[{"field": "min_pressure_kpa", "log": true}]"#),
            "maps[0]",
        ),
        (with("maps", r#"["stress_to_yield"]"#), "maps[0]"),
        (
            with("maps", r#"[{"field": "termination", "contours": [1]}]"#),
            "maps[0]",
        ),
    ];
    for (text, needle) in &table {
        sweep_fails(text, needle);
    }
}

/// A material plate at a given point, with `input` on the first axis from `from` to `to` and
/// another input on the second.
fn one_axis(input: &str, from: f64, to: f64) -> String {
    let mut v: Value = serde_json::from_str(
        r#"{"name": "one", "modes": 2, "alpha_deg": 8.6, "u_m_s": 24.0, "v_m_s": 5.0,
           "plate": {"length_m": 2.4, "thickness_m": 0.02, "density_kg_m3": 7850,
                     "youngs_modulus_pa": 2e11, "poisson_ratio": 0.3}}"#,
    )
    .unwrap();
    let second = if input == "alpha_deg" || input == "v0" {
        "u_m_s"
    } else {
        "alpha_deg"
    };
    if input == "rigidity_n_m" {
        let plate = v["plate"].as_object_mut().unwrap();
        plate.remove("youngs_modulus_pa");
        plate.remove("poisson_ratio");
    }
    if input == "v0" {
        v.as_object_mut().unwrap().remove("v_m_s");
    }
    for name in [input, second] {
        v.as_object_mut().unwrap().remove(name);
        v["plate"].as_object_mut().unwrap().remove(name);
    }
    let (lo, hi) = if second == "u_m_s" {
        (20.0, 28.0)
    } else {
        (4.0, 12.0)
    };
    v["axes"] = serde_json::json!([
        {"name": input, "from": from, "to": to, "count": 2},
        {"name": second, "from": lo, "to": hi, "count": 2}
    ]);
    v.to_string()
}

#[test]
fn every_input_s_range_is_checked_on_its_axis() {
    // The ranges of a single run: alpha in (0, 20], speeds and lengths in (0, 1e3], h <= 0.2 L,
    // rho_S in (0, 1e5], D in (0, 1e15], E in (0, 1e13], v0 in (0, 1e3].
    for (input, from, to, field) in [
        ("alpha_deg", 4.0, 30.0, "axes[0].to"),
        ("v_m_s", 0.0, 5.0, "axes[0].from"),
        ("u_m_s", -1.0, 24.0, "axes[0].from"),
        ("length_m", 0.0, 2.4, "axes[0].from"),
        ("thickness_m", 0.01, 0.6, "axes[0].to"),
        ("density_kg_m3", 0.0, 7850.0, "axes[0].from"),
        ("rigidity_n_m", 1e6, 1e16, "axes[0].to"),
        ("youngs_modulus_pa", 1e11, 1e14, "axes[0].to"),
        ("v0", 0.5, 2000.0, "axes[0].to"),
    ] {
        sweep_fails(&one_axis(input, from, to), field);
    }
    // In range, each of them is a valid sweep (validation only: the plan is built).
    for (input, from, to) in [
        ("alpha_deg", 4.0, 12.0),
        ("v_m_s", 1.0, 5.0),
        ("u_m_s", 20.0, 28.0),
        ("length_m", 1.2, 2.4),
        ("thickness_m", 0.01, 0.04),
        ("density_kg_m3", 2700.0, 7850.0),
        ("rigidity_n_m", 1e5, 1e7),
        ("youngs_modulus_pa", 7e10, 2.1e11),
        ("v0", 0.5, 2.0),
    ] {
        let text = one_axis(input, from, to);
        let plan = plate_impact::sweep::spec::parse(&text, "one.json")
            .unwrap_or_else(|e| panic!("{input}: {e}"));
        assert_eq!(plan.grid.x.input.name(), input);
        // v0 sets V = v0 alpha U at every point.
        if input == "v0" {
            let c = plan.case_at(2.0, 20.0);
            assert!((c.v_m_s - 2.0 * c.alpha_deg.to_radians() * 20.0).abs() < 1e-12);
        }
    }
}

#[test]
fn a_byte_order_mark_is_skipped_and_said() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bom.json");
    std::fs::write(&file, format!("\u{feff}{TH}")).unwrap();
    let said = run_ok(&["sweep", &file.display().to_string()], dir.path());
    assert!(said.contains("byte-order mark"), "{said}");
    assert!(dir.path().join("th.json").exists());
}

fn read(dir: &Path, name: &str) -> Vec<u8> {
    std::fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

const FILES: [&str; 3] = ["th.json", "th.svg", "th.csv"];

#[test]
fn a_thickness_pair_resumes_shards_merges_and_refines_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let text = with("refine", r#"{"tolerance_m_s": 0.05}"#);
    let f = dir.path().join("th.json");
    std::fs::write(&f, &text).unwrap();
    let f = f.display().to_string();
    let single = dir.path().join("single");
    run_ok(&["sweep", &f], &single);
    let map: Value = serde_json::from_slice(&read(&single, "th.json")).unwrap();
    // Refined along V at each thickness, to the tolerance, between the classes around it.
    let bs = map["boundaries"].as_array().unwrap();
    assert!(!bs.is_empty());
    for b in bs {
        let [lo, hi] = [
            b["bracket"][0].as_f64().unwrap(),
            b["bracket"][1].as_f64().unwrap(),
        ];
        assert!(hi - lo <= 0.05 && b["thickness_m"].is_number(), "{b}");
        assert!((b["v_m_s"].as_f64().unwrap() - 0.5 * (lo + hi)).abs() < 1e-12);
    }
    // Shards and merge.
    let shards = dir.path().join("shards");
    for k in 1..=2 {
        run_ok(&["sweep", &f, "--shard", &format!("{k}/2")], &shards);
    }
    let sp = |k: usize| {
        shards
            .join(format!("th.shard-{k}-of-2.json"))
            .display()
            .to_string()
    };
    let merged = dir.path().join("merged");
    run_ok(&["merge", &sp(1), &sp(2)], &merged);
    for name in FILES {
        assert!(
            read(&single, name) == read(&merged, name),
            "{name}: merge differs"
        );
    }
    // Resume from a checkpoint holding 5 of the 15 cells (the format of checkpoint.rs: a
    // header with the spec, then one indexed, sealed cell a line), with a torn line at its end.
    let resumed = dir.path().join("resumed");
    std::fs::create_dir_all(&resumed).unwrap();
    let mut ck = serde_json::to_string(&serde_json::json!({
        "format_version": map["format_version"], "generator": map["generator"],
        "checkpoint_of": "th", "spec": map["spec"]
    }))
    .unwrap();
    for (i, c) in map["cells"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
        .step_by(3)
        .take(6)
    {
        let mut line = serde_json::Map::new();
        line.insert("i".into(), i.into());
        line.extend(c.as_object().unwrap().clone());
        // Each line carries the SHA-256 of its bytes (format_version 4).
        let indexed: plate_impact::sweep::checkpoint::Indexed =
            serde_json::from_value(Value::Object(line)).unwrap();
        let sealed = plate_impact::sweep::checkpoint::Sealed::new(indexed);
        ck.push('\n');
        ck.push_str(&serde_json::to_string(&sealed).unwrap());
    }
    ck.push_str("\n{\"i\": 1, \"thickn");
    std::fs::write(resumed.join("th.partial.jsonl"), ck).unwrap();
    let said = run_ok(&["sweep", &f, "--resume"], &resumed);
    assert!(said.contains("5 of 15 cells already done"), "{said}");
    for name in FILES {
        assert!(
            read(&single, name) == read(&resumed, name),
            "{name}: resume differs"
        );
    }
}

/// A rigid plate over (U, alpha) at V = 3 m/s: refined along alpha.
const UA: &str = r#"{"name": "ua", "plate": "paper-steel", "modes": 2, "v_m_s": 3.0,
  "axes": [{"name": "u_m_s", "from": 20.0, "to": 28.0, "count": 3},
           {"name": "alpha_deg", "from": 4.0, "to": 12.0, "count": 5}],
  "refine": {"tolerance_deg": 0.01}}"#;

#[test]
fn refinement_bisects_along_a_second_axis_other_than_v() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("ua.json");
    std::fs::write(&f, UA).unwrap();
    let out = dir.path().join("out");
    let said = run_ok(&["sweep", &f.display().to_string()], &out);
    let map: Value = serde_json::from_slice(&read(&out, "ua.json")).unwrap();
    let cells = map["cells"].as_array().unwrap();
    let bs = map["boundaries"].as_array().unwrap();
    // One boundary per change of class along alpha, each between its neighbours' classes, its
    // bracket at most the tolerance wide: alpha 4..12 in 5 points per U.
    let changes = (0..3)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .filter(|(i, j)| cells[i * 5 + j]["termination"] != cells[i * 5 + j + 1]["termination"])
        .count();
    assert_eq!(bs.len(), changes, "{said}");
    for b in bs {
        let [lo, hi] = [
            b["bracket"][0].as_f64().unwrap(),
            b["bracket"][1].as_f64().unwrap(),
        ];
        assert!(hi - lo <= 0.01 && b["u_m_s"].is_number() && b["alpha_deg"].is_number());
        assert_ne!(b["lower"], b["upper"]);
    }
    // A dense grid at 0.01 deg: (12 - 4) / 0.01 + 1 = 801 points per U, 3 U.
    assert_eq!(map["solves"]["dense_equivalent"], 2403);
    assert!(said.contains("needs 2403"), "{said}");
}

#[test]
fn check_holds_expectations_on_non_alpha_v_axes() {
    let dir = tempfile::tempdir().unwrap();
    // Rigid steel bottom: at h = 60 mm the zero-angle / fully-wetted boundary is near V = 4.2
    // m/s; over (U, alpha) at U = 24 m/s fully wetted turns to zero angle near alpha = 5.94 deg.
    // Brackets +-0.6 either side leave room for the converged numerics of issue 9.
    let th = with(
        "expect",
        r#"[{"thickness_m": 0.06, "v_m_s": 7.0, "termination": "fully_wetted"},
            {"thickness_m": 0.06, "boundary": ["zero_angle", "fully_wetted"], "v_m_s_within": [3.6, 4.8]}]"#,
    );
    let ua = UA.replace(
        "\"refine\"",
        r#""expect": [{"u_m_s": 24.0, "boundary": ["fully_wetted", "zero_angle"], "alpha_deg_within": [5.3, 6.6]},
                      {"u_m_s": 26.0, "alpha_deg": 12.0, "termination": "exit"}], "refine""#,
    );
    for (name, text) in [("th.json", th), ("ua.json", ua)] {
        let f = dir.path().join(name);
        std::fs::write(&f, text).unwrap();
        let r = bin().arg("check").arg(&f).output().unwrap();
        let out = stdout(&r);
        assert_eq!(r.status.code(), Some(0), "{name}: {out}{}", stderr(&r));
        assert!(out.contains("2 passed, 0 failed"), "{out}");
    }
    // A wrong expectation on such axes fails with exit 1.
    let bad = with(
        "expect",
        r#"[{"thickness_m": 0.06, "v_m_s": 7.0, "termination": "exit"}]"#,
    );
    let f = dir.path().join("bad.json");
    std::fs::write(&f, bad).unwrap();
    let r = bin().arg("check").arg(&f).output().unwrap();
    assert_eq!(r.status.code(), Some(1));
    assert!(stdout(&r).contains("FAIL h = 0.06 m, V = 7 m/s: expected exit"));
}
