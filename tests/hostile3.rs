//! Issue 25, "hostile input, round three": each reproduction of the issue as a test. Paths
//! (identity, special files, links), names that cannot collide, checkpoints and shards that
//! prove their lines, signals during blocking calls, and the messages.

mod common;

use common::{bin, stderr, stdout};
use std::path::Path;
use std::process::Output;
use std::time::{Duration, Instant};

/// A run that takes well under a second (2 modes, the paper's case).
const QUICK: [&str; 3] = ["run", "--modes", "2"];

fn run_in(dir: &Path, args: &[&str]) -> Output {
    bin()
        .current_dir(dir)
        .args(QUICK)
        .args(args)
        .output()
        .unwrap()
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn mkfifo(path: &Path) {
    let status = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .unwrap();
    assert!(status.success());
}

/// Runs `args` with a deadline; a hang is a test failure, not a hung suite.
fn within(args: &[&str], dir: &Path, limit: Duration) -> Output {
    let mut child = bin()
        .current_dir(dir)
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("{args:?} still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

#[test]
fn run_outputs_spelt_differently_are_the_same_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("d")).unwrap();
    let out = run_in(dir.path(), &["--json", "./d/a.json", "--csv", "d/a.json"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("are the same file"),
        "{}",
        stderr(&out)
    );
    let out = run_in(dir.path(), &["--plot", "d", "--json", "./d/force.svg"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--plot d/force.svg are the same file"));
    assert!(names(&dir.path().join("d")).is_empty(), "something written");
}

#[test]
fn two_outputs_to_dev_null_and_json_to_stdout_are_fine() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--json", "/dev/null", "--csv", "/dev/null"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let out = run_in(dir.path(), &["--json", "-"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("stdout is the JSON");
    assert!(v.get("c_dot_initial").is_some());
    assert!(
        stderr(&out).contains("termination:"),
        "summary not on stderr"
    );
    let out = run_in(dir.path(), &["--csv", "-", "--json", "-"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(names(dir.path()).is_empty());
}

#[test]
fn a_closed_pipe_on_json_to_stdout_ends_quietly() {
    let mut child = bin()
        .args(QUICK)
        .args(["--csv", "-"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader stops at once (`| head -0`)
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(!stderr(&out).contains("error"), "{}", stderr(&out));
}

#[test]
fn plot_creates_its_directory_for_json_inside_and_removes_it_on_failure() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(
        dir.path(),
        &["--plot", "newdir", "--json", "./newdir/x.json"],
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(dir.path().join("newdir/x.json").is_file());
    // The write fails at /dev/full after the solve: no empty directory is left behind.
    if Path::new("/dev/full").exists() {
        let out = run_in(dir.path(), &["--plot", "p", "--csv", "/dev/full"]);
        assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
        assert!(!dir.path().join("p").exists(), "an empty p/ was left");
    }
}

#[test]
fn run_and_sweep_both_write_through_a_dangling_link() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::os::unix::fs::symlink("target.json", d.join("link.json")).unwrap();
    let out = run_in(d, &["--json", "link.json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(std::fs::symlink_metadata(d.join("link.json"))
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(d.join("target.json").is_file());
    std::fs::create_dir(d.join("o")).unwrap();
    std::os::unix::fs::symlink("../t.csv", d.join("o/ci-small.csv")).unwrap();
    let out = within(
        &["sweep", "ci-small", "--out-dir", "o", "-q"],
        d,
        Duration::from_secs(60),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(std::fs::symlink_metadata(d.join("o/ci-small.csv"))
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(d.join("t.csv").is_file());
}

/// A FIFO at each path a sweep opens is refused at once (it once blocked `open()` forever).
#[test]
fn a_fifo_at_a_lock_checkpoint_or_result_is_refused_at_once() {
    for file in ["ci-small.lock", "ci-small.partial.jsonl", "ci-small.json"] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("f")).unwrap();
        mkfifo(&dir.path().join("f").join(file));
        // 10 s: far above a refusal (milliseconds), far below the former hang.
        let args = ["sweep", "ci-small", "--out-dir", "f", "-q", "--resume"];
        let out = within(&args, dir.path(), Duration::from_secs(10));
        assert_eq!(out.status.code(), Some(2), "{file}: {}", stderr(&out));
        assert!(
            stderr(&out).contains(&format!("f/{file}: is a FIFO, not a regular file")),
            "{file}: {}",
            stderr(&out)
        );
        assert_eq!(names(&dir.path().join("f")), vec![file.to_string()]);
    }
}

/// As root a sweep once deleted a character device at DIR/<name>.lock.
#[test]
fn a_device_at_the_lock_is_refused_and_kept() {
    let dir = tempfile::tempdir().unwrap();
    let o = dir.path().join("o");
    std::fs::create_dir(&o).unwrap();
    let made = std::process::Command::new("mknod")
        .arg(o.join("ci-small.lock"))
        .args(["c", "1", "3"])
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !made {
        return; // not root: mknod of a device is refused, and so is the deletion
    }
    let out = within(
        &["sweep", "ci-small", "--out-dir", "o", "-q"],
        dir.path(),
        Duration::from_secs(10),
    );
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("is a character device"));
    use std::os::unix::fs::FileTypeExt;
    let meta = std::fs::symlink_metadata(o.join("ci-small.lock")).unwrap();
    assert!(meta.file_type().is_char_device(), "the device was replaced");
}

/// Sends `signal` to a running child.
fn kill(child: &std::process::Child, signal: &str) {
    let ok = std::process::Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(ok.success());
}

/// Waits for `child` at most `limit`; returns its status code and how long it took.
fn ended_within(child: &mut std::process::Child, limit: Duration) -> (Option<i32>, Duration) {
    let start = Instant::now();
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return (s.code(), start.elapsed());
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("still running {limit:?} after the signal");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// A sweep of slow cells: 12 modes at a fixed step of 1e-6 take seconds each (about 5 s of
/// CPU on the 2026 CI machine), so a signal finds every cell in mid-solve.
fn slow_sweep(dir: &Path) -> std::path::PathBuf {
    let text = r#"{"name": "slow", "plate": "paper-steel", "u_m_s": 24.0, "modes": 12,
        "alpha_deg": {"from": 6.0, "to": 10.0, "count": 2}, "v_m_s": {"from": 2.0, "to": 6.0, "count": 2},
        "numerics": {"dt": 1e-6}}"#;
    let p = dir.join("slow.json");
    std::fs::write(&p, text).unwrap();
    p
}

/// The first SIGTERM during a long solve ends the sweep with 143 within 1 s (the documented
/// bound), the checkpoint kept for a resume.
#[test]
fn sigterm_during_a_long_solve_exits_143_within_a_second() {
    let dir = tempfile::tempdir().unwrap();
    let file = slow_sweep(dir.path());
    let mut child = bin()
        .args(["sweep", "--threads", "1", "-q", "--out-dir"])
        .arg(dir.path().join("o"))
        .arg(&file)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let ckpt = dir.path().join("o/slow.partial.jsonl");
    let start = Instant::now();
    while !ckpt.exists() {
        assert!(start.elapsed() < Duration::from_secs(30), "never started");
        std::thread::sleep(Duration::from_millis(10));
    }
    std::thread::sleep(Duration::from_millis(300)); // well inside the first cell's solve
    kill(&child, "TERM");
    // 1 s: the bound the issue asks for; the test allows 1.5 s for a loaded machine's
    // scheduling of the test process itself.
    let (code, took) = ended_within(&mut child, Duration::from_secs(5));
    assert_eq!(code, Some(143));
    assert!(took < Duration::from_millis(1500), "took {took:?}");
    assert!(ckpt.is_file(), "the checkpoint was lost");
    let mut err = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut err).unwrap();
    assert!(err.contains("interrupted by SIGTERM"), "{err}");
}

/// The first SIGTERM after some cells are done: 143 within 1 s and those cells saved.
#[test]
fn sigterm_keeps_the_finished_cells() {
    let dir = tempfile::tempdir().unwrap();
    // ci-small's plate at 2 modes on a finer grid: about 2,000 cells of a few ms each.
    let text = r#"{"name": "many", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
        "alpha_deg": {"from": 4.0, "to": 12.0, "count": 40}, "v_m_s": {"from": 1.0, "to": 9.0, "count": 50}}"#;
    let file = dir.path().join("many.json");
    std::fs::write(&file, text).unwrap();
    let mut child = bin()
        .args(["sweep", "--threads", "1", "-q", "--out-dir"])
        .arg(dir.path().join("o"))
        .arg(&file)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let ckpt = dir.path().join("o/many.partial.jsonl");
    let lines = || std::fs::read_to_string(&ckpt).map_or(0, |t| t.lines().count());
    let start = Instant::now();
    while lines() < 5 {
        assert!(start.elapsed() < Duration::from_secs(60), "no cells saved");
        std::thread::sleep(Duration::from_millis(5));
    }
    kill(&child, "TERM");
    let (code, took) = ended_within(&mut child, Duration::from_secs(5));
    assert_eq!(code, Some(143));
    assert!(took < Duration::from_millis(1500), "took {took:?}"); // as above
    assert!(lines() >= 5, "cells lost");
}
