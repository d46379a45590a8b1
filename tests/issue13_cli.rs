//! Issue 13 phase B through the binary: `--separation trailing-edge` (the default) writes
//! exactly what no flag writes, and `--separation brillouin-villat` adds the separation point
//! to the summary, the JSON and the CSV.

mod common;

use common::{bin, stderr, stdout, validate_output};
use std::path::Path;

fn run_in(dir: &Path, extra: &[&str], name: &str) -> String {
    let (json, csv) = (format!("{name}.json"), format!("{name}.csv"));
    let out = bin()
        .current_dir(dir)
        .args(["run", "--json", &json, "--csv", &csv])
        .args(extra)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{extra:?}: {}", stderr(&out));
    stdout(&out)
}

/// The paper case, rigid and elastic: `--separation trailing-edge` writes the same bytes as
/// no flag (JSON, CSV, standard output). When the variant landed (main abcad67) these were
/// also byte-identical to main before it (7283616); issue 9's piecewise-linear wake has
/// changed the base model's numbers since, deliberately, so the pin is to the default run.
#[test]
fn trailing_edge_output_is_the_default_output() {
    let outputs = |flag: &[&str]| {
        let dir = tempfile::tempdir().unwrap();
        let mut bytes = Vec::new();
        for (name, modes) in [("rigid", "2"), ("elastic", "7")] {
            let text = run_in(dir.path(), &[&["--modes", modes], flag].concat(), name);
            bytes.push(text.into_bytes());
            for ext in ["json", "csv"] {
                bytes.push(std::fs::read(dir.path().join(format!("{name}.{ext}"))).unwrap());
            }
        }
        bytes
    };
    let (default, flagged) = (outputs(&[]), outputs(&["--separation", "trailing-edge"]));
    assert_eq!(default.len(), 6);
    for (i, (a, b)) in default.iter().zip(&flagged).enumerate() {
        assert!(a.len() > 500, "output {i} is {} bytes", a.len());
        assert!(a == b, "output {i} differs with --separation trailing-edge");
    }
}

#[test]
fn brillouin_villat_run_reports_its_separation_point() {
    let dir = tempfile::tempdir().unwrap();
    let args = ["--modes", "2", "--separation", "brillouin-villat"];
    let summary = run_in(dir.path(), &args, "bv");
    assert!(summary.contains("termination: fully wetted"), "{summary}");
    // To the digits the default earns (src/report/digits.rs: 3e-5 of t_end = 0.46, the fourth
    // decimal); model-bv.md BV13: 0.1005.
    assert!(
        summary.contains("separation (Brillouin-Villat): leaves the trailing edge at t = 0.1008;"),
        "{summary}"
    );
    let path = dir.path().join("bv.json");
    assert_eq!(validate_output(&path), Some("run.schema.json"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(v["case"]["separation"], "brillouin_villat");
    let sep = &v["separation"];
    assert_eq!(sep["model"], "brillouin_villat");
    // model-bv.md BV13, as tests/issue13.rs asserts through the library.
    let t_leave = sep["t_leave"].as_f64().unwrap();
    assert!((t_leave - 0.1005).abs() <= 1e-3, "{sep}");
    let d_max = sep["d_max"].as_f64().unwrap();
    assert!((d_max - 0.774).abs() <= 5e-3, "{sep}");
    assert!(sep["wetted_width_at_peak"].as_f64().unwrap() > 0.2, "{sep}");
    let d = v["series"]["d"].as_array().expect("the d series");
    assert_eq!(d.len(), v["series"]["t"].as_array().unwrap().len());
    assert_eq!(d.last().unwrap().as_f64(), Some(d_max));
    let csv = std::fs::read_to_string(dir.path().join("bv.csv")).unwrap();
    assert!(
        csv.lines().next().unwrap().ends_with(",a0,a1,d"),
        "{}",
        &csv[..80]
    );
    // The elastic case ends in its own class, with exit status 0 (a regime, not a failure).
    let out = bin()
        .args(["run", "--separation", "brillouin-villat"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stdout(&out).contains("termination: rear reversal"),
        "{}",
        stdout(&out)
    );
}

#[test]
fn a_bad_separation_value_is_an_input_error() {
    let out = bin()
        .args(["run", "--separation", "kutta"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(
        e.contains("--separation") && e.contains("brillouin-villat"),
        "{e}"
    );
}

/// A 3 x 3 rigid sweep `s` in `dir/<file>.json` (so that the two models' files may differ).
fn small_sweep(dir: &Path, file: &str, separation: Option<&str>) -> String {
    let name = "s";
    let sep = separation.map_or(String::new(), |s| format!("\"separation\": \"{s}\","));
    let text = format!(
        r#"{{"name": "{name}", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2, {sep}
  "alpha_deg": {{"from": 8.0, "to": 12.0, "count": 3}}, "v_m_s": {{"from": 3.0, "to": 7.0, "count": 3}}}}"#
    );
    let path = dir.join(format!("{file}.json"));
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

/// A sweep file chooses the model; the result records it in its spec, and a checkpoint or shard
/// of one model is never merged with the other's cells (the spec differs).
#[test]
fn sweeps_carry_the_separation_model() {
    let dir = tempfile::tempdir().unwrap();
    let (d, out) = (dir.path(), dir.path().join("out"));
    let bv = small_sweep(d, "bv", Some("brillouin_villat"));
    let run = |args: &[&str]| {
        bin()
            .args(args)
            .arg("--out-dir")
            .arg(&out)
            .output()
            .unwrap()
    };
    let r = run(&["sweep", &bv, "--quiet"]);
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let path = out.join("s.json");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(v["spec"]["separation"], "brillouin_villat");
    // alpha = 10 deg, V = 5 m/s: fully wetted at the trailing edge, zero angle with the
    // variant (its boundary lies at V = 6.81 m/s, sweeps/fig2a-rigid-bv.json).
    let cell = v["cells"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["alpha_deg"] == 10.0 && c["v_m_s"] == 5.0)
        .expect("the centre cell");
    assert_eq!(cell["termination"], "zero_angle", "{cell}");
    // Shards of the two models do not merge.
    let te = small_sweep(d, "te", None);
    let r = run(&["sweep", &te, "--quiet", "--shard", "1/2"]);
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let r = run(&["sweep", &bv, "--quiet", "--shard", "2/2"]);
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let shards = [
        out.join("s.shard-1-of-2.json"),
        out.join("s.shard-2-of-2.json"),
    ];
    let merged = d.join("merged");
    let r = bin()
        .arg("merge")
        .args(&shards)
        .arg("--out-dir")
        .arg(&merged)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2), "shards of two models merged");
    assert!(stderr(&r).contains("foreign shard"), "{}", stderr(&r));
    // A bad value names the field.
    let bad = small_sweep(d, "bad", Some("kutta"));
    let r = run(&["sweep", &bad, "--quiet"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(stderr(&r).contains("separation"), "{}", stderr(&r));
}

/// The figures: trailing-edge ones as the default writes them (`run --modes 2 --plot DIR`
/// with and without `--separation trailing-edge`); a Brillouin-Villat run marks its rear
/// points and wetted patch, and `--compare-separation` overlays the other model's force, named
/// in the title and legend.
#[test]
fn figures_mark_the_patch_and_compare_the_models() {
    let dir = tempfile::tempdir().unwrap();
    let plot = |name: &str, flag: &[&str]| {
        let te = dir.path().join(name);
        let out = bin()
            .args(["run", "--modes", "2", "--plot"])
            .arg(&te)
            .args(flag)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        te
    };
    let (te, flagged) = (
        plot("te", &[]),
        plot("te2", &["--separation", "trailing-edge"]),
    );
    for f in ["motion.svg", "force.svg", "pressure.svg", "energy.svg"] {
        let (a, b) = (
            std::fs::read(te.join(f)).unwrap(),
            std::fs::read(flagged.join(f)).unwrap(),
        );
        assert!(
            a.len() > 10_000 && a == b,
            "{f} differs with --separation trailing-edge"
        );
    }
    let bv = dir.path().join("bv");
    let out = bin()
        .args(["run", "--modes", "2", "--separation", "brillouin-villat"])
        .args(["--compare-separation", "--plot"])
        .arg(&bv)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        // 217.74 kN/m to the four figures a force of this size earns (src/report/digits.rs:
        // 4e-4 of 217.7 is 0.09, the first decimal).
        stdout(&out).contains("separation comparison (trailing_edge): peak force 217.7 kN/m"),
        "{}",
        stdout(&out)
    );
    let motion = std::fs::read_to_string(bv.join("motion.svg")).unwrap();
    assert!(
        motion.contains("rear point x = t + d"),
        "no rear-point legend"
    );
    let force = std::fs::read_to_string(bv.join("force.svg")).unwrap();
    assert!(
        force.contains("Brillouin-Villat separation (solid) and rigid, 2 modes, trailing-edge separation (dashed)"),
        "force title"
    );
    assert!(force.contains("peak 423.8 kN/m") && force.contains("peak 217.7 kN/m"));
}

/// Above the default the variant steps over elastic reversals (the elastic paper case at 1e-4:
/// 0.2207 against the converged 0.1774; alpha 4 deg, V 4 m/s at 1e-5: 0.2665 against 0.1693),
/// with exit status 0: such a tolerance is refused for the variant, on `run` and in a sweep
/// file, naming the field and the range.
#[test]
fn a_tolerance_that_does_not_resolve_the_rear_point_is_refused() {
    let out = bin()
        .args([
            "run",
            "--separation",
            "brillouin-villat",
            "--tolerance",
            "3e-4",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", stdout(&out));
    let e = stderr(&out);
    assert!(e.contains("--tolerance") && e.contains("2e-6"), "{e}");
    // The base model keeps its range, and a fixed step is not bound by it (a tolerance
    // beside --dt is refused in any model: fixed steps do not use it, tests/cli.rs).
    for args in [
        &["--tolerance", "3e-4"][..],
        &["--separation", "brillouin-villat", "--dt", "1e-3"][..],
    ] {
        let out = bin().arg("run").args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
    }
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("bv.json");
    std::fs::write(
        &spec,
        r#"{"name": "bv", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
            "separation": "brillouin_villat", "numerics": {"tolerance": 1e-3},
            "alpha_deg": {"from": 4, "to": 12, "count": 2},
            "v_m_s": {"from": 2, "to": 8, "count": 2}}"#,
    )
    .unwrap();
    let out = bin()
        .current_dir(dir.path())
        .args(["sweep", "bv.json", "--quiet"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(
        e.contains("numerics.tolerance") && e.contains("brillouin_villat"),
        "{e}"
    );
    assert!(!dir.path().join("output").join("bv.json").exists());
}
