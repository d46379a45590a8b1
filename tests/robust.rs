//! Robust sweeps: bad input through the binary, crash-safe resume after SIGKILL, sharding and
//! merge, and the numerical guard.

use std::io::BufRead;
use std::path::Path;
use std::process::Stdio;

mod common;
use common::{bin, run_ok};

fn sweep_text(name: &str, na: usize, nv: usize, extra: &str) -> String {
    format!(
        r#"{{"name": "{name}", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
  "alpha_deg": {{"from": 4.0, "to": 12.0, "count": {na}}},
  "v_m_s": {{"from": 1.0, "to": 9.0, "count": {nv}}}{extra}}}"#
    )
}

#[test]
fn bad_input_table_through_the_binary() {
    let dir = tempfile::tempdir().unwrap();
    let good = sweep_text("g", 2, 2, "");
    let file = dir.path().join("bad.json");
    let blocker = dir.path().join("a-file");
    std::fs::write(&blocker, "x").unwrap();
    let no_dir = blocker.join("sub");
    // (file text, extra args, text the message must contain)
    let table: Vec<(String, Vec<String>, &str)> = vec![
        (good.replace("\"count\": 2}", "\"count\": 0}"), vec![], "count"),
        (good.replace("\"modes\": 2", "\"modes\": 1000"), vec![], "modes"),
        (good.replace("24.0", "1e999"), vec![], "u_m_s"),
        (good.replace("24.0", "NaN"), vec![], "malformed JSON"),
        (good.replace("\"from\": 4.0", "\"from\": -4.0"), vec![], "alpha_deg.from"),
        (good.replace("\"from\": 4.0", "\"from\": 30.0"), vec![], "alpha_deg.from"),
        (good.replace("\"u_m_s\": 24.0", "\"u_m_s\": \"fast\""), vec![], "u_m_s"),
        (good.replace("\"plate\": \"paper-steel\"", "\"plate\": {\"length_m\": 0, \"thickness_m\": 0.05, \"density_kg_m3\": 7850, \"rigidity_n_m\": 1e6}"), vec![], "plate.length_m"),
        (good.replace("\"plate\": \"paper-steel\"", "\"plate\": {\"length_m\": 2, \"thickness_m\": 0.05, \"density_kg_m3\": -1, \"rigidity_n_m\": 1e6}"), vec![], "plate.density_kg_m3"),
        (good.replace("\"plate\": \"paper-steel\"", "\"plate\": {\"length_m\": 2, \"thickness_m\": 0.05, \"density_kg_m3\": 7850, \"rigidity_n_m\": 0}"), vec![], "plate.rigidity_n_m"),
        (good.replace("\"plate\": \"paper-steel\"", "\"plate\": {\"length_m\": 2, \"thickness_m\": 0.05, \"density_kg_m3\": 7850, \"rigidity_n_m\": 1e6, \"length_m\": 3}"), vec![], "duplicate field `length_m`"),
        (good.replace("\"count\": 2}}", "\"count\": 2}, \"expect\": [{\"alpha_deg\": 5, \"v_m_s\": 2, \"termination\": \"bounce\"}]}"), vec![], "expect[0].termination"),
        (good.clone(), vec!["--threads".into(), "0".into()], "--threads"),
        (good.clone(), vec!["--shard".into(), "4/3".into()], "--shard"),
        (good.clone(), vec!["--shard".into(), "x".into()], "--shard"),
        (good.clone(), vec!["--out-dir".into(), no_dir.display().to_string()], "output directory"),
    ];
    for (text, extra, needle) in &table {
        std::fs::write(&file, text).unwrap();
        let out_dir = dir.path().join("out");
        let mut cmd = bin();
        cmd.arg("sweep").arg(&file);
        if !extra.iter().any(|a| a == "--out-dir") {
            cmd.arg("--out-dir").arg(&out_dir);
        }
        let out = cmd.args(extra).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{needle}: {err}");
        assert!(err.contains(needle), "{needle}: {err}");
        assert!(!out_dir.join("g.json").exists() && !out_dir.join("g.svg").exists());
    }
    // A directory given as the sweep file is unreadable, and named.
    let out = bin().arg("sweep").arg(dir.path()).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains(&dir.path().display().to_string()));
}

#[test]
fn resume_after_sigkill_writes_the_uninterrupted_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("k.json");
    // 200 elastic cells: several seconds, long enough to be killed midway.
    std::fs::write(
        &file,
        sweep_text("k", 10, 20, "").replace("\"modes\": 2", "\"modes\": 7"),
    )
    .unwrap();
    let f = file.display().to_string();
    let reference = dir.path().join("ref");
    run_ok(&["sweep", &f, "--threads", "2"], &reference);

    let out = dir.path().join("out");
    std::fs::create_dir_all(&out).unwrap();
    let mut child = bin()
        .args(["sweep", &f, "--threads", "2", "--out-dir"])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let partial = out.join("k.partial.jsonl");
    let started = std::time::Instant::now();
    loop {
        let lines = std::fs::File::open(&partial)
            .map(|f| std::io::BufReader::new(f).lines().count())
            .unwrap_or(0);
        if lines >= 40 {
            break;
        }
        assert!(started.elapsed().as_secs() < 120, "checkpoint never grew");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    assert!(!out.join("k.json").exists(), "killed run left a result");
    let done_before = std::io::BufReader::new(std::fs::File::open(&partial).unwrap())
        .lines()
        .count();
    assert!(done_before < 201, "the kill came too late to test anything");
    let msg = run_ok(&["sweep", &f, "--threads", "1", "--resume"], &out);
    assert!(msg.contains("resuming"), "{msg}");
    for name in ["k.json", "k.svg"] {
        let a = std::fs::read(reference.join(name)).unwrap();
        let b = std::fs::read(out.join(name)).unwrap();
        assert!(
            a == b,
            "{name} after resume differs from an uninterrupted run"
        );
    }
    assert!(!partial.exists(), "checkpoint left behind after completion");
}

#[test]
fn three_shards_merge_to_the_single_run_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("m.json");
    std::fs::write(
        &file,
        sweep_text("m", 5, 7, r#", "refine": {"tolerance_m_s": 0.05}"#),
    )
    .unwrap();
    let f = file.display().to_string();
    let single = dir.path().join("single");
    run_ok(&["sweep", &f], &single);
    let shards = dir.path().join("shards");
    for k in 1..=3 {
        run_ok(&["sweep", &f, "--shard", &format!("{k}/3")], &shards);
    }
    let sp = |k: usize| {
        shards
            .join(format!("m.shard-{k}-of-3.json"))
            .display()
            .to_string()
    };
    let merged = dir.path().join("merged");
    run_ok(&["merge", &sp(1), &sp(2), &sp(3)], &merged);
    for name in ["m.json", "m.svg"] {
        assert!(
            std::fs::read(single.join(name)).unwrap() == std::fs::read(merged.join(name)).unwrap(),
            "{name}: merge differs from a single run"
        );
    }
    // Missing, duplicated and foreign shards are clear errors.
    let fail = |args: &[String], needle: &str| {
        let out = bin()
            .arg("merge")
            .args(args)
            .arg("--out-dir")
            .arg(dir.path().join("x"))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{needle}: {err}");
        assert!(err.contains(needle), "{needle}: {err}");
        assert!(!dir.path().join("x").join("m.json").exists());
    };
    fail(&[sp(1), sp(2)], "missing shard(s) 3/3");
    fail(&[sp(1), sp(2), sp(2)], "given twice");
    let other = dir.path().join("o.json");
    std::fs::write(&other, sweep_text("o", 5, 7, "")).unwrap();
    run_ok(
        &["sweep", &other.display().to_string(), "--shard", "3/3"],
        &shards,
    );
    fail(
        &[
            sp(1),
            sp(2),
            shards.join("o.shard-3-of-3.json").display().to_string(),
        ],
        "foreign shard",
    );
}

#[test]
fn numerical_failure_is_a_failed_cell_with_reason_and_the_sweep_goes_on() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("f.json");
    // A step bound of 120 attempts stops the run that exits at alpha 8 deg, V = 1 (124
    // attempts, 35 of them rejected on the approach to c = 0): that cell fails, with the reason
    // and time; the other eight take at most 114 and keep their classes.
    std::fs::write(
        &file,
        sweep_text("f", 3, 3, r#", "numerics": {"max_steps": 120}"#),
    )
    .unwrap();
    let out = dir.path().join("out");
    let msg = run_ok(&["sweep", &file.display().to_string()], &out);
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("f.json")).unwrap()).unwrap();
    let cells = v["cells"].as_array().unwrap();
    let failed: Vec<_> = cells
        .iter()
        .filter(|c| c["termination"] == "failed")
        .collect();
    assert!(!failed.is_empty() && failed.len() < cells.len(), "{msg}");
    for c in &failed {
        // The failure as data: its kind, time (the cell's end time) and wetted length, and the
        // message as the hover text shows it.
        let f = &c["failure"];
        let why = f["message"].as_str().unwrap();
        assert!(
            why.contains("step bound 120") && why.contains("at t ="),
            "{why}"
        );
        assert_eq!(f["kind"], "step_bound", "{f}");
        assert!(f.get("stage").is_none(), "{f}");
        assert_eq!(f["t"], c["t_end"], "{f}");
        assert!(f["c"].as_f64().is_some_and(|x| x > 0.0), "{f}");
    }
    // The CSV's flat failure columns hold the same, empty for the cells that did not fail.
    let mut rd = csv::Reader::from_path(out.join("f.csv")).unwrap();
    let header: Vec<String> = rd.headers().unwrap().iter().map(String::from).collect();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    for (row, c) in rd.records().map(Result::unwrap).zip(cells) {
        let f = &c["failure"];
        let text = |k: &str| f[k].as_str().map(String::from);
        let num = |k: &str| f[k].as_f64().map(|x| format!("{x:?}"));
        for (k, want) in [
            ("kind", text("kind")),
            ("stage", text("stage")),
            ("t", num("t")),
            ("c", num("c")),
            ("message", text("message")),
        ] {
            let got = &row[col(&format!("failure_{k}"))];
            assert_eq!(got, want.unwrap_or_default(), "failure_{k}");
        }
    }
    let svg_hover = std::fs::read_to_string(out.join("f.svg")).unwrap();
    for c in &failed {
        let why = c["failure"]["message"].as_str().unwrap();
        assert!(svg_hover.contains(&format!("failure: {why}")), "{why}");
    }
    assert!(
        msg.contains(&format!("numerical failures: {}", failed.len())),
        "{msg}"
    );
    let svg = std::fs::read_to_string(out.join("f.svg")).unwrap();
    assert!(svg.contains("failed ("), "legend lacks the failed class");
}

// Regression tests for the second review of the sweep machinery (each names what broke).

fn lines_in(path: &Path) -> usize {
    std::fs::File::open(path)
        .map(|f| std::io::BufReader::new(f).lines().count())
        .unwrap_or(0)
}

fn kill_when(child: &mut std::process::Child, partial: &Path, lines: usize) {
    let started = std::time::Instant::now();
    while lines_in(partial) < lines {
        assert!(started.elapsed().as_secs() < 120, "checkpoint never grew");
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    child.kill().unwrap();
    child.wait().unwrap();
}

#[test]
fn resume_survives_a_second_interruption() {
    // Resume once appended a newline after a torn line; the next resume then met a bad line in
    // the middle and refused. Kill, resume, kill again, resume: still the uninterrupted bytes.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("r.json");
    std::fs::write(
        &file,
        sweep_text("r", 10, 20, "").replace("\"modes\": 2", "\"modes\": 7"),
    )
    .unwrap();
    let f = file.display().to_string();
    let reference = dir.path().join("ref");
    run_ok(&["sweep", &f], &reference);
    let out = dir.path().join("out");
    let partial = out.join("r.partial.jsonl");
    let spawn = |resume: bool| {
        let mut c = bin();
        c.args(["sweep", &f, "--out-dir"]).arg(&out);
        if resume {
            c.arg("--resume");
        }
        c.stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap()
    };
    let mut first = spawn(false);
    kill_when(&mut first, &partial, 30);
    let mut second = spawn(true);
    let had = lines_in(&partial);
    kill_when(&mut second, &partial, had + 30);
    run_ok(&["sweep", &f, "--resume"], &out);
    for name in ["r.json", "r.svg"] {
        assert!(
            std::fs::read(reference.join(name)).unwrap() == std::fs::read(out.join(name)).unwrap(),
            "{name} differs after two interruptions"
        );
    }
}

#[test]
fn a_second_sweep_into_the_same_place_is_refused_while_the_first_runs() {
    // Two sweeps of one name into one directory once truncated each other's checkpoint.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("c.json");
    std::fs::write(
        &file,
        sweep_text("c", 10, 20, "").replace("\"modes\": 2", "\"modes\": 7"),
    )
    .unwrap();
    let out = dir.path().join("out");
    let mut first = bin()
        .arg("sweep")
        .arg(&file)
        .arg("--out-dir")
        .arg(&out)
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let partial = out.join("c.partial.jsonl");
    let started = std::time::Instant::now();
    while lines_in(&partial) < 2 {
        assert!(started.elapsed().as_secs() < 60);
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let second = bin()
        .arg("sweep")
        .arg(&file)
        .arg("--out-dir")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(second.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&second.stderr).contains("another sweep"));
    assert!(
        first.wait().unwrap().success(),
        "the first sweep was disturbed"
    );
    assert!(out.join("c.json").exists() && !out.join("c.lock").exists());
}

#[test]
fn shards_keep_refine_and_merge_checks_the_grid() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("g.json");
    std::fs::write(&file, sweep_text("g", 4, 6, "")).unwrap();
    let f = file.display().to_string();
    // --refine with --shard once was silently dropped.
    let single = dir.path().join("single");
    run_ok(&["sweep", &f, "--refine"], &single);
    let shards = dir.path().join("shards");
    for k in 1..=2 {
        run_ok(
            &["sweep", &f, "--refine", "--shard", &format!("{k}/2")],
            &shards,
        );
    }
    let sp = |k: usize| {
        shards
            .join(format!("g.shard-{k}-of-2.json"))
            .display()
            .to_string()
    };
    let merged = dir.path().join("merged");
    run_ok(&["merge", &sp(1), &sp(2)], &merged);
    assert!(
        std::fs::read(single.join("g.json")).unwrap()
            == std::fs::read(merged.join("g.json")).unwrap()
    );
    // Shards whose spec was edited to another grid are refused, not merged into a broken map.
    for k in 1..=2 {
        let p = shards.join(format!("g.shard-{k}-of-2.json"));
        let t = std::fs::read_to_string(&p)
            .unwrap()
            .replace("\"count\": 6", "\"count\": 3");
        std::fs::write(&p, t).unwrap();
    }
    let out = bin()
        .args(["merge", &sp(1), &sp(2), "--out-dir"])
        .arg(dir.path().join("x"))
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!dir.path().join("x").join("g.json").exists());
}

#[test]
fn outputs_are_named_after_the_whole_name_and_written_as_a_pair() {
    let dir = tempfile::tempdir().unwrap();
    // A dot in the name once cut it: "small.v2" wrote small.json. Since issue 25 a name has
    // no dot (one sweep's files could be another's), so the whole name is "small-v2".
    let file = dir.path().join("d.json");
    std::fs::write(&file, sweep_text("small.v2", 2, 2, "")).unwrap();
    let r = bin().arg("sweep").arg(&file).output().unwrap();
    assert_eq!(r.status.code(), Some(2));
    std::fs::write(&file, sweep_text("small-v2", 2, 2, "")).unwrap();
    let out = dir.path().join("out");
    run_ok(&["sweep", &file.display().to_string()], &out);
    assert!(out.join("small-v2.json").exists() && out.join("small-v2.svg").exists());
    assert!(!out.join("small.json").exists());
    // A failure on the second file of the pair once left the first one written.
    let out2 = dir.path().join("out2");
    std::fs::create_dir_all(out2.join("small-v2.svg")).unwrap();
    let r = bin()
        .arg("sweep")
        .arg(&file)
        .arg("--out-dir")
        .arg(&out2)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(!out2.join("small-v2.json").exists());
    let leftovers: Vec<_> = std::fs::read_dir(&out2)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".plate-impact-") || n.ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn more_bad_input_is_refused_with_status_2() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("b.json");
    let out = dir.path().join("out");
    let good = sweep_text("b", 2, 2, "");
    for (text, needle) in [
        (format!("{good} xyz"), "trailing characters"),
        (good.replace("\"to\": 9.0, \"count\": 2", "\"to\": 1.0, \"count\": 2"), "v_m_s.to"),
        (
            good.replace("\"count\": 2}}", "\"count\": 2}, \"expect\": [{\"alpha_deg\": 5, \"boundary\": [\"exit\", \"exit\"], \"v_m_s_within\": [1, 2]}]}"),
            "expect[0].boundary",
        ),
        (good.replace("\"count\": 2}", "\"count\": 5000}"), "alpha_deg.count * v_m_s.count"),
    ] {
        std::fs::write(&file, &text).unwrap();
        let r = bin().arg("sweep").arg(&file).arg("--out-dir").arg(&out).output().unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{needle}: {err}");
        assert!(err.contains(needle), "{needle}: {err}");
    }
    // The input is never overwritten by its own result.
    std::fs::write(&file, &good).unwrap();
    let r = bin()
        .arg("sweep")
        .arg(&file)
        .arg("--out-dir")
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), good);
    // run: two outputs on one path; a --plot directory is not created when --json is bad.
    let same = dir.path().join("s.json");
    let r = bin()
        .arg("run")
        .arg("--json")
        .arg(&same)
        .arg("--csv")
        .arg(&same)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    let pdir = dir.path().join("pdir");
    let r = bin()
        .arg("run")
        .arg("--plot")
        .arg(&pdir)
        .args(["--json", "/nonexistent-dir/x.json"])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(!pdir.exists());
}
