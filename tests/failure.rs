//! A numerical failure as data (issue 27): the record (`kind`, `stage`, `t`, `c`, `message`)
//! in the run JSON, the cells of a map, its CSV columns and hover text, kept through a shard
//! merge and a checkpoint resume; documents of format_version 4 (a string `failure`) refused
//! by version with exit 2.

mod common;

use common::{assert_valid, bin, run_ok, stderr};
use serde_json::Value;
use std::path::Path;

/// A 3 x 3 map in which the step bound of 120 fails the cell alpha 8 deg, V 1 m/s (as in
/// tests/robust.rs) and no other.
const SWEEP: &str = r#"{"name": "f", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
 "alpha_deg": {"from": 4.0, "to": 8.0, "count": 3},
 "v_m_s": {"from": 1.0, "to": 9.0, "count": 3}, "numerics": {"max_steps": 120}}"#;

fn json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap()
}

/// The sweep file in `dir` and the map it makes in `dir/single`.
fn single(dir: &Path) -> (String, Value) {
    let f = dir.join("f.json");
    std::fs::write(&f, SWEEP).unwrap();
    let f = f.display().to_string();
    run_ok(&["sweep", &f, "-q"], &dir.join("single"));
    let map = json(&dir.join("single/f.json"));
    (f, map)
}

#[test]
fn a_failed_run_s_json_has_the_record_and_validates() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("r.json");
    let out = bin()
        .args(["run", "--density-kg-m3", "1e-300", "--json"])
        .arg(&p)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let v = json(&p);
    assert_valid(&v, "run.schema.json", "failed run");
    let f = &v["failure"];
    assert_eq!(f["kind"], "evaluation", "{f}");
    assert_eq!(f["stage"], "start", "{f}");
    assert_eq!(f["t"], v["t_end"], "{f}");
    let message = f["message"].as_str().unwrap();
    assert!(message.starts_with("start: mass matrix not positive definite at t = "));
    // The summary on stdout says it in the same words.
    assert!(String::from_utf8_lossy(&out.stdout).contains(&format!("({message})")));
    // A run that does not fail has null.
    let q = dir.path().join("ok.json");
    let out = bin().args(["run", "--json"]).arg(&q).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(json(&q)["failure"].is_null());
}

#[test]
fn a_failed_cell_keeps_its_record_through_merge_and_resume() {
    let dir = tempfile::tempdir().unwrap();
    let (f, map) = single(dir.path());
    let cells = map["cells"].as_array().unwrap();
    let failed: Vec<&Value> = cells
        .iter()
        .filter(|c| c["termination"] == "failed")
        .collect();
    assert_eq!(failed.len(), 1, "{map}");
    let rec = &failed[0]["failure"];
    assert_eq!(rec["kind"], "step_bound", "{rec}");
    assert_eq!(rec["t"], failed[0]["t_end"], "{rec}");
    assert!(rec["c"].as_f64().is_some_and(|c| c > 0.0), "{rec}");
    assert_eq!(
        rec["message"].as_str().unwrap(),
        format!(
            "step bound 120 reached at t = {:.6}",
            rec["t"].as_f64().unwrap()
        )
    );
    let names = ["f.json", "f.csv", "f.svg"];
    // Two shards merged: the same files, byte for byte.
    let shards = dir.path().join("shards");
    for k in 1..=2 {
        run_ok(&["sweep", &f, "-q", "--shard", &format!("{k}/2")], &shards);
    }
    let sp = |k: usize| {
        let name = format!("f.shard-{k}-of-2.json");
        shards.join(name).display().to_string()
    };
    let merged = dir.path().join("merged");
    run_ok(&["merge", "-q", &sp(1), &sp(2)], &merged);
    for name in names {
        let (a, b) = (dir.path().join("single").join(name), merged.join(name));
        assert!(read(&a) == read(&b), "{name}: merge differs");
    }
    // A checkpoint holding every cell but the first, the failed one among them: the resumed
    // map is the same, byte for byte.
    let resumed = dir.path().join("resumed");
    std::fs::create_dir_all(&resumed).unwrap();
    let mut ck = checkpoint_header(&map, &map["format_version"]);
    for (i, c) in cells.iter().enumerate().skip(1) {
        ck.push('\n');
        ck.push_str(&sealed(i, c));
    }
    ck.push('\n');
    std::fs::write(resumed.join("f.partial.jsonl"), ck).unwrap();
    run_ok(&["sweep", &f, "-q", "--resume"], &resumed);
    for name in names {
        let (a, b) = (dir.path().join("single").join(name), resumed.join(name));
        assert!(read(&a) == read(&b), "{name}: resume differs");
    }
}

/// The first line of a checkpoint of `map`, of layout `version`.
fn checkpoint_header(map: &Value, version: &Value) -> String {
    serde_json::json!({
        "format_version": version, "generator": map["generator"],
        "checkpoint_of": "f", "spec": map["spec"]
    })
    .to_string()
}

/// Cell `c` at index `i` as a checkpoint line, with its digest.
fn sealed(i: usize, c: &Value) -> String {
    let mut line = serde_json::Map::new();
    line.insert("i".into(), i.into());
    line.extend(c.as_object().unwrap().clone());
    let indexed: plate_impact::sweep::checkpoint::Indexed =
        serde_json::from_value(Value::Object(line)).unwrap();
    serde_json::to_string(&plate_impact::sweep::checkpoint::Sealed::new(indexed)).unwrap()
}

/// `v` as format_version 4 wrote it: the version, and each failure as its message.
fn version_4(mut v: Value) -> Value {
    v["format_version"] = 4.into();
    if let Some(cells) = v["cells"].as_array_mut() {
        for c in cells {
            if let Some(m) = c.get("failure").map(|f| f["message"].clone()) {
                c["failure"] = m;
            }
        }
    }
    v
}

/// Asserts a refusal by version: exit 2, the message names format_version 4, no panic.
fn refused_by_version(out: &std::process::Output, what: &str) {
    let e = stderr(out);
    assert_eq!(out.status.code(), Some(2), "{what}: {e}");
    assert!(e.contains("format_version 4"), "{what}: {e}");
    assert!(!e.contains("panicked"), "{what}: {e}");
}

#[test]
fn files_of_format_version_4_are_refused_by_version() {
    let dir = tempfile::tempdir().unwrap();
    let (f, map) = single(dir.path());
    // A map: plot.
    let old = dir.path().join("old.json");
    std::fs::write(&old, version_4(map.clone()).to_string()).unwrap();
    let out = bin().arg("plot").arg(&old).output().unwrap();
    refused_by_version(&out, "plot");
    assert!(!dir.path().join("old.svg").exists());
    // Shards: merge.
    let shards = dir.path().join("shards");
    for k in 1..=2 {
        run_ok(&["sweep", &f, "-q", "--shard", &format!("{k}/2")], &shards);
    }
    for k in 1..=2 {
        let p = shards.join(format!("f.shard-{k}-of-2.json"));
        std::fs::write(&p, version_4(json(&p)).to_string()).unwrap();
    }
    let out = bin()
        .arg("merge")
        .arg(shards.join("f.shard-1-of-2.json"))
        .arg(shards.join("f.shard-2-of-2.json"))
        .arg("--out-dir")
        .arg(dir.path().join("merged"))
        .output()
        .unwrap();
    refused_by_version(&out, "merge");
    // A checkpoint whose failed cell holds a string: resume.
    let resumed = dir.path().join("resumed");
    std::fs::create_dir_all(&resumed).unwrap();
    let mut ck = checkpoint_header(&map, &4.into());
    for (i, c) in version_4(map.clone())["cells"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
    {
        let mut line = c.clone();
        line["i"] = i.into();
        line["sha256"] = "0".repeat(64).into();
        ck.push('\n');
        ck.push_str(&line.to_string());
    }
    ck.push('\n');
    let ckpt = resumed.join("f.partial.jsonl");
    std::fs::write(&ckpt, &ck).unwrap();
    let out = bin()
        .args(["sweep", &f, "-q", "--resume", "--out-dir"])
        .arg(&resumed)
        .output()
        .unwrap();
    refused_by_version(&out, "resume");
    assert_eq!(
        std::fs::read_to_string(&ckpt).unwrap(),
        ck,
        "checkpoint touched"
    );
    assert!(!resumed.join("f.json").exists());
}

#[test]
fn plot_refuses_a_failure_whose_time_is_not_the_cell_s_end() {
    let dir = tempfile::tempdir().unwrap();
    let (_, mut map) = single(dir.path());
    let cell = map["cells"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .find(|c| c["termination"] == "failed")
        .unwrap();
    cell["failure"]["t"] = 0.125.into();
    let p = dir.path().join("edited.json");
    std::fs::write(&p, map.to_string()).unwrap();
    let out = bin().arg("plot").arg(&p).output().unwrap();
    let e = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{e}");
    assert!(e.contains("failure`"), "{e}");
    assert!(!dir.path().join("edited.svg").exists());
}
