//! The data contract (issue 11): the JSON Schemas committed in `docs/schema/` are the ones the
//! Rust types generate (rewrite them with `PLATE_IMPACT_BLESS=1 cargo test --test schema`), and
//! every kind of output validates against them: run JSON (rigid, elastic, with snapshots), sweep
//! results with and without refinement and with failed cells, shard files, a merged map. The
//! other tests validate what they write through `common::run_ok`.

mod common;
use common::{bin, run_ok, validate_output};
use std::path::Path;

#[test]
fn committed_schemas_are_the_generated_ones() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/schema");
    let bless = std::env::var_os("PLATE_IMPACT_BLESS").is_some();
    let mut stale = Vec::new();
    for f in plate_impact::schema::FILES {
        let text = serde_json::to_string_pretty(&(f.schema)()).unwrap() + "\n";
        let path = dir.join(f.file);
        if bless {
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(&path, &text).unwrap();
        } else if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
            stale.push(f.file);
        }
    }
    assert!(
        stale.is_empty(),
        "docs/schema/{stale:?} are stale: PLATE_IMPACT_BLESS=1 cargo test --test schema rewrites them"
    );
}

fn run_json(args: &[&str], path: &Path) {
    let out = bin()
        .arg("run")
        .args(args)
        .arg("--json")
        .arg(path)
        .output()
        .unwrap();
    assert!(out.status.code().is_some_and(|c| c <= 1), "{args:?}");
    assert_eq!(validate_output(path), Some("run.schema.json"));
}

#[test]
fn every_kind_of_output_validates() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    run_json(&["--modes", "2"], &d.join("rigid.json"));
    run_json(&["--snapshots", "0.3,0.45"], &d.join("elastic.json"));
    // A run that does not reach a regime by t_max, and a failed run (exit 1), whose energy
    // terms and pressure minimum are not finite: null in the JSON.
    run_json(&["--modes", "2", "--t-max", "0.01"], &d.join("short.json"));
    // A plate of (almost) no mass: M = mu + m(c) is singular at small c (the added mass of
    // every mode tends to one rank-one matrix), so the start fails.
    run_json(&["--density-kg-m3", "1e-300"], &d.join("failed.json"));
    let failed = std::fs::read_to_string(d.join("failed.json")).unwrap();
    assert!(failed.contains("\"termination\": \"failed\"") && failed.contains("null"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("rigid.json")).unwrap()).unwrap();
    assert_eq!(
        v["format_version"],
        plate_impact::provenance::FORMAT_VERSION
    );
    assert_eq!(
        v["generator"],
        format!("plate-impact {}", env!("CARGO_PKG_VERSION"))
    );
    // A sweep with refinement and a failed cell (a step bound of 120 attempts stops the run that
    // exits at 8 deg, V = 1, 124 attempts; tests/robust.rs).
    let file = d.join("s.json");
    std::fs::write(
        &file,
        r#"{"name": "s", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
        "alpha_deg": {"from": 4.0, "to": 12.0, "count": 3},
        "v_m_s": {"from": 1.0, "to": 9.0, "count": 3},
        "numerics": {"max_steps": 120}, "refine": {"tolerance_m_s": 0.5}}"#,
    )
    .unwrap();
    let f = file.display().to_string();
    let out = d.join("out");
    run_ok(&["sweep", &f], &out);
    assert_eq!(
        validate_output(&out.join("s.json")),
        Some("sweep-result.schema.json")
    );
    let text = std::fs::read_to_string(out.join("s.json")).unwrap();
    assert!(text.contains("\"failed\"") && text.contains("\"boundaries\""));
    let shards = d.join("shards");
    for k in ["1/2", "2/2"] {
        run_ok(&["sweep", &f, "--shard", k], &shards);
    }
    assert_eq!(
        validate_output(&shards.join("s.shard-1-of-2.json")),
        Some("shard.schema.json")
    );
    let merged = d.join("merged");
    let sp = |k| {
        shards
            .join(format!("s.shard-{k}-of-2.json"))
            .display()
            .to_string()
    };
    run_ok(&["merge", &sp(1), &sp(2)], &merged);
    assert_eq!(
        validate_output(&merged.join("s.json")),
        Some("sweep-result.schema.json")
    );
}

#[test]
fn every_schema_has_its_id_and_every_shipped_sweep_validates_against_the_sweep_schema() {
    for f in plate_impact::schema::FILES {
        let v = (f.schema)();
        assert_eq!(
            v["$id"],
            format!("{}{}", plate_impact::schema::ID_BASE, f.file),
            "{}",
            f.file
        );
    }
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweeps");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
        common::assert_valid(&v, "sweep.schema.json", &p.display().to_string());
        n += 1;
    }
    assert_eq!(n, plate_impact::sweep::shipped::SHIPPED.len());
}

#[test]
fn the_sweep_schema_refuses_what_the_program_refuses_and_a_sweep_may_name_it() {
    let schema = plate_impact::schema::sweep_file();
    let validator = jsonschema::validator_for(&schema).unwrap();
    let good = serde_json::json!({
        "$schema": "../docs/schema/sweep.schema.json",
        "name": "s", "plate": "paper-steel", "modes": 2, "u_m_s": 24.0,
        "alpha_deg": {"from": 4.0, "to": 12.0, "count": 3},
        "v_m_s": {"from": 1.0, "to": 9.0, "count": 3}
    });
    assert!(validator.is_valid(&good));
    // The program reads it too, and drops "$schema" from its outputs.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.json");
    std::fs::write(&file, good.to_string()).unwrap();
    let out = dir.path().join("out");
    run_ok(&["sweep", &file.display().to_string(), "--quiet"], &out);
    let map = std::fs::read_to_string(out.join("s.json")).unwrap();
    assert!(!map.contains("$schema"));
    // A misspelt field, a plate of the wrong type and a missing name: refused by both.
    for bad in [
        serde_json::json!({"name": "s", "plate": "paper-steel", "modes": 2, "mode": 2}),
        serde_json::json!({"name": "s", "plate": 7, "modes": 2}),
        serde_json::json!({"plate": "paper-steel", "modes": 2}),
    ] {
        assert!(!validator.is_valid(&bad), "{bad}");
        std::fs::write(&file, bad.to_string()).unwrap();
        let r = bin().arg("check").arg(&file).output().unwrap();
        assert_eq!(r.status.code(), Some(2), "{bad}");
    }
}
