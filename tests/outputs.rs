//! Writing results as a hostile user sees it (issue 11): device nodes, a full disk, a
//! read-only directory, all outputs of one `run` or none, `plot` on its own output, a FIFO or a
//! contradictory map, the terminal streams on `/dev/full`, edited checkpoints and shards.

use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::{Duration, Instant};

mod common;
use common::{bin, run_ok, stderr};

fn sweep_file(dir: &Path, name: &str) -> PathBuf {
    let p = dir.join(format!("{name}.json"));
    std::fs::write(
        &p,
        format!(
            r#"{{"name": "{name}", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
            "alpha_deg": {{"from": 4.0, "to": 12.0, "count": 2}},
            "v_m_s": {{"from": 1.0, "to": 9.0, "count": 3}}}}"#
        ),
    )
    .unwrap();
    p
}

/// Every entry of `dir`, sorted.
fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// A tmpfs of `size` mounted on a new directory, unmounted on drop; `None` where this test
/// may not mount (not root, no mount namespace): the caller falls back or skips.
struct Tmpfs(PathBuf, #[allow(dead_code)] tempfile::TempDir);

impl Tmpfs {
    fn mount(size: &str, extra: &str) -> Option<Tmpfs> {
        let dir = tempfile::tempdir().unwrap();
        let m = dir.path().join("m");
        std::fs::create_dir(&m).unwrap();
        let ok = std::process::Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}{extra}"), "tmpfs"])
            .arg(&m)
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if !ok {
            eprintln!("note: cannot mount a tmpfs here; that part of the test is skipped");
        }
        ok.then_some(Tmpfs(m, dir))
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = std::process::Command::new("umount").arg(&self.0).status();
    }
}

#[test]
fn device_nodes_are_written_straight_and_a_write_error_there_is_exit_2() {
    // issue 11: as root, --json onto /dev/null replaced the node with a regular file, exit 0.
    use std::os::unix::fs::FileTypeExt;
    let r = bin()
        .args(["run", "--modes", "2", "--json", "/dev/null"])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    assert!(std::fs::metadata("/dev/null")
        .unwrap()
        .file_type()
        .is_char_device());
    // /dev/full: exit 2, and the other output of the same run is not written either.
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("r.json");
    let r = bin()
        .args(["run", "--modes", "2", "--csv", "/dev/full", "--json"])
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("--csv /dev/full"), "{}", stderr(&r));
    assert!(std::fs::metadata("/dev/full")
        .unwrap()
        .file_type()
        .is_char_device());
    assert!(entries(dir.path()).is_empty(), "{:?}", entries(dir.path()));
}

#[test]
fn a_full_disk_or_a_read_only_directory_leaves_no_result_and_no_temporary_file() {
    if let Some(fs) = Tmpfs::mount("64k", "") {
        // The elastic run's JSON with its series is far larger than 64 kB.
        let r = bin()
            .args(["run", "--csv"])
            .arg(fs.0.join("r.csv"))
            .arg("--json")
            .arg(fs.0.join("r.json"))
            .output()
            .unwrap();
        assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
        assert!(
            stderr(&r).contains("No space left on device"),
            "{}",
            stderr(&r)
        );
        assert!(entries(&fs.0).is_empty(), "{:?}", entries(&fs.0));
    }
    if let Some(fs) = Tmpfs::mount("1m", ",ro") {
        let r = bin()
            .args(["run", "--json"])
            .arg(fs.0.join("r.json"))
            .output()
            .unwrap();
        assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
        assert!(
            stderr(&r).contains("Read-only file system"),
            "{}",
            stderr(&r)
        );
        let src = tempfile::tempdir().unwrap();
        let f = sweep_file(src.path(), "ro");
        let r = bin()
            .arg("sweep")
            .arg(&f)
            .arg("--out-dir")
            .arg(&fs.0)
            .output()
            .unwrap();
        assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
        assert!(entries(&fs.0).is_empty());
    }
}

#[test]
fn all_outputs_of_one_run_or_none() {
    // issue 11: a figure name that is a directory kept the JSON and two of four SVGs.
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("fig");
    std::fs::create_dir_all(plot.join("pressure.svg")).unwrap();
    let json = dir.path().join("r.json");
    let t = Instant::now();
    let r = bin()
        .args(["run", "--modes", "2", "--plot"])
        .arg(&plot)
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(
        stderr(&r).contains("pressure.svg: is a directory"),
        "{}",
        stderr(&r)
    );
    assert!(!json.exists());
    assert_eq!(entries(&plot), vec!["pressure.svg"]);
    assert!(t.elapsed() < Duration::from_secs(20));
}

fn map_json(dir: &Path) -> PathBuf {
    let f = sweep_file(dir, "p");
    let out = dir.join("out");
    run_ok(&["sweep", &f.display().to_string()], &out);
    out.join("p.json")
}

#[test]
fn plot_refuses_its_own_input_a_fifo_and_contradictory_maps() {
    let dir = tempfile::tempdir().unwrap();
    let json = map_json(dir.path());
    let text = std::fs::read_to_string(&json).unwrap();
    // A JSON named r.svg: its SVG would be itself.
    let svg_named = dir.path().join("r.svg");
    std::fs::write(&svg_named, &text).unwrap();
    let r = bin().arg("plot").arg(&svg_named).output().unwrap();
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert_eq!(std::fs::read_to_string(&svg_named).unwrap(), text);
    // A FIFO: refused, not waited on.
    let fifo = dir.path().join("f.json");
    assert!(std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let mut child = bin()
        .arg("plot")
        .arg(&fifo)
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t = Instant::now();
    let code = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s.code();
        }
        if t.elapsed() > Duration::from_secs(10) {
            child.kill().unwrap();
            panic!("plot hangs on a FIFO");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(code, Some(2));
    // Contradictory data: modes 99, a repeated axis value, a cell off its grid point.
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    type Edit = Box<dyn Fn(&mut serde_json::Value)>;
    let edits: Vec<(&str, Edit)> = vec![
        ("modes", Box::new(|v| v["modes"] = 99.into())),
        ("v_m_s", Box::new(|v| v["v_m_s"][1] = v["v_m_s"][0].clone())),
        (
            "cells[2]",
            Box::new(|v| v["cells"][2]["alpha_deg"] = 99.0.into()),
        ),
        ("counts", Box::new(|v| v["counts"]["exit"] = 1000.into())),
        (
            "format_version",
            Box::new(|v| v["format_version"] = 99.into()),
        ),
    ];
    for (field, edit) in edits {
        let mut w = v.clone();
        edit(&mut w);
        let p = dir.path().join("bad.json");
        std::fs::write(&p, w.to_string()).unwrap();
        let r = bin().arg("plot").arg(&p).output().unwrap();
        assert_eq!(r.status.code(), Some(2), "{field}: {}", stderr(&r));
        assert!(stderr(&r).contains(field), "{field}: {}", stderr(&r));
        assert!(!dir.path().join("bad.svg").exists(), "{field}: drawn");
    }
}

#[test]
fn the_terminal_streams_on_dev_full_and_a_closed_pipe() {
    let full = || {
        std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap()
    };
    // issue 11: stderr to /dev/full panicked (exit 101).
    let r = bin()
        .args(["sweep", "/no/such.json"])
        .stderr(full())
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    // stdout write errors were ignored (exit 0).
    for args in [
        &["sweeps"][..],
        &["--help"],
        &["man"],
        &["completions", "bash"],
    ] {
        let r = bin().args(args).stdout(full()).output().unwrap();
        assert_eq!(r.status.code(), Some(2), "{args:?}");
        assert!(
            stderr(&r).contains("standard output"),
            "{args:?}: {}",
            stderr(&r)
        );
    }
    // A reader that stops reading is not an error.
    let mut child = bin().arg("man").stdout(Stdio::piped()).spawn().unwrap();
    drop(child.stdout.take());
    assert_eq!(child.wait().unwrap().code(), Some(0));
}

#[test]
fn edited_checkpoints_and_shard_headers_are_refused_with_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let f = sweep_file(dir.path(), "e");
    let fs = f.display().to_string();
    // Shards with "n": 0 (a division by zero once) and a huge total (an abort on allocation).
    let shards = dir.path().join("shards");
    run_ok(&["sweep", &fs, "--shard", "1/1"], &shards);
    let shard = shards.join("e.shard-1-of-1.json");
    let text = std::fs::read_to_string(&shard).unwrap();
    for (from, to, needle) in [
        ("\"n\": 1", "\"n\": 0", "must be K/N"),
        (
            "\"total\": 6",
            "\"total\": 9000000000000000000",
            "field `total`",
        ),
        ("\"total\": 6", "\"total\": 7", "field `total`"),
    ] {
        assert!(text.contains(from), "{from}");
        std::fs::write(&shard, text.replace(from, to)).unwrap();
        let r = bin()
            .arg("merge")
            .arg(&shard)
            .arg("--out-dir")
            .arg(dir.path().join("m"))
            .output()
            .unwrap();
        let err = stderr(&r);
        assert_eq!(r.status.code(), Some(2), "{to}: {err}");
        assert!(
            err.contains(needle) && !err.contains("panicked"),
            "{to}: {err}"
        );
    }
    // A checkpoint line edited to alpha = 99, or to null values: refused on resume.
    let out = dir.path().join("out");
    std::fs::create_dir_all(&out).unwrap();
    let ckpt = out.join("e.partial.jsonl");
    fn seal(mut c: serde_json::Value, i: usize) -> String {
        c["i"] = i.into();
        c.as_object_mut().unwrap().remove("sha256"); // a shard cell's digest: resealed here
        let indexed: plate_impact::sweep::checkpoint::Indexed = serde_json::from_value(c).unwrap();
        serde_json::to_string(&plate_impact::sweep::checkpoint::Sealed::new(indexed)).unwrap()
    }
    let header_and_cells = |cell1: &str| {
        let v: serde_json::Value =
            serde_json::from_str(&text.replace("\"n\": 0", "\"n\": 1")).unwrap();
        let header = serde_json::json!({
            "format_version": v["format_version"], "generator": v["generator"],
            "checkpoint_of": "e", "spec": v["spec"]});
        let c0 = serde_json::json!({"i": 0}).as_object().unwrap().clone();
        let mut c0 = serde_json::Value::Object(c0);
        for (k, x) in v["cells"][0].as_object().unwrap() {
            c0[k] = x.clone();
        }
        // Each line sealed with its SHA-256 (format_version 4), so that what is refused is
        // the edit itself, not a missing digest.
        let c0 = seal(c0, 0);
        format!("{header}\n{c0}\n{cell1}\n{c0}\n")
    };

    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut c1 = v["cells"][1].clone();
    c1["alpha_deg"] = 99.0.into();
    let mut c1n = v["cells"][1].clone();
    c1n["t_end"] = serde_json::Value::Null;
    for (cell, needle) in [(c1, "is at alpha = 99 deg"), (c1n, "has null values")] {
        std::fs::write(&ckpt, header_and_cells(&seal(cell, 1))).unwrap();
        let r = bin()
            .arg("sweep")
            .arg(&f)
            .args(["--resume", "--out-dir"])
            .arg(&out)
            .output()
            .unwrap();
        let err = stderr(&r);
        assert_eq!(r.status.code(), Some(2), "{err}");
        assert!(err.contains(needle) && err.contains("line 3"), "{err}");
        assert!(!out.join("e.json").exists());
    }
}

#[test]
fn huge_values_print_as_written_and_long_names_fail_before_solving() {
    let dir = tempfile::tempdir().unwrap();
    let f = sweep_file(dir.path(), "h");
    let text = std::fs::read_to_string(&f).unwrap();
    std::fs::write(&f, text.replace("\"u_m_s\": 24.0", "\"u_m_s\": 1e300")).unwrap();
    let r = bin()
        .arg("sweep")
        .arg(&f)
        .arg("--out-dir")
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        stderr(&r).contains("field `u_m_s` = 1e300: must be in (0, "),
        "{}",
        stderr(&r)
    );
    std::fs::write(&f, text.replace("\"to\": 12.0", "\"to\": 1e-300")).unwrap();
    let r = bin()
        .arg("sweep")
        .arg(&f)
        .arg("--out-dir")
        .arg(dir.path())
        .output()
        .unwrap();
    let err = stderr(&r);
    assert!(err.contains("must be <= alpha_deg.to = 1e-300\n"), "{err}");
    // 245 characters: DIR/<name>.partial.jsonl would be 259 bytes long.
    let name = "n".repeat(245);
    std::fs::write(
        &f,
        text.replace("\"name\": \"h\"", &format!("\"name\": \"{name}\"")),
    )
    .unwrap();
    let out = dir.path().join("out");
    let r = bin()
        .arg("sweep")
        .arg(&f)
        .arg("--out-dir")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(
        stderr(&r).contains("file name too long (259 bytes; at most 255)"),
        "{}",
        stderr(&r)
    );
    assert!(entries(&out).is_empty(), "{:?}", entries(&out));
}
