//! Issue 25, "hostile input, round three": each reproduction of the issue as a test. Paths
//! (identity, special files, links), names that cannot collide, checkpoints and shards that
//! prove their lines, signals during blocking calls, and the messages.

mod common;

use common::{assert_refused, bin, stderr, stdout};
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
    assert_refused(&out, "are the same file");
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

/// A sweep of ci-small's inputs named `name`, written to `dir/<file>`.
fn named_sweep(dir: &Path, file: &str, name: &str) -> std::path::PathBuf {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("sweeps/ci-small.json"))
            .unwrap()
            .replace("\"ci-small\"", &format!("{name:?}"));
    let p = dir.join(file);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_sweep_name_with_a_dot_cannot_take_another_sweeps_files() {
    // `x.shard-1-of-2` once overwrote shard 1 of `x`, `x.t_end` its field map.
    for name in ["x.shard-1-of-2", "x.t_end", "x.partial", "x.lock"] {
        let dir = tempfile::tempdir().unwrap();
        let file = named_sweep(dir.path(), "s.json", name);
        let out = bin()
            .current_dir(dir.path())
            .args(["sweep", "s.json", "--out-dir", "o", "-q"])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{name}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("field `name`") || stderr(&out).contains("name ="),
            "{name}: {}",
            stderr(&out)
        );
        assert!(stderr(&out).contains("no '.'"), "{}", stderr(&out));
        assert!(!dir.path().join("o").exists(), "{name}: wrote {file:?}");
    }
}

/// An interrupted sweep of ci-small's plate on a grid of about 2,000 cells: its checkpoint
/// with at least 5 cells (SIGTERM as in `sigterm_keeps_the_finished_cells`).
fn interrupted(dir: &Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let text = r#"{"name": "many", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
        "alpha_deg": {"from": 4.0, "to": 12.0, "count": 40}, "v_m_s": {"from": 1.0, "to": 9.0, "count": 50}}"#;
    let file = dir.join("many.json");
    std::fs::write(&file, text).unwrap();
    let mut child = bin()
        .args(["sweep", "--threads", "1", "-q", "--out-dir"])
        .arg(dir.join("o"))
        .arg(&file)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let ckpt = dir.join("o/many.partial.jsonl");
    let lines = || std::fs::read_to_string(&ckpt).map_or(0, |t| t.lines().count());
    while lines() < 6 {
        std::thread::sleep(Duration::from_millis(5));
    }
    kill(&child, "TERM");
    assert_eq!(
        ended_within(&mut child, Duration::from_secs(5)).0,
        Some(143)
    );
    (file, ckpt)
}

/// Line 3 of the checkpoint (the second cell) edited by `edit` on the library's own types.
fn edit_line(ckpt: &Path, reseal: bool, edit: impl Fn(&mut plate_impact::sweep::cell::Cell)) {
    use plate_impact::sweep::checkpoint::Sealed;
    let text = std::fs::read_to_string(ckpt).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut s: Sealed = serde_json::from_str(&lines[2]).unwrap();
    edit(&mut s.indexed.cell);
    if reseal {
        s = Sealed::new(s.indexed);
    }
    lines[2] = serde_json::to_string(&s).unwrap();
    std::fs::write(ckpt, lines.join("\n") + "\n").unwrap();
}

fn resume(file: &Path, dir: &Path) -> Output {
    bin()
        .args(["sweep", "-q", "--resume", "--out-dir"])
        .arg(dir.join("o"))
        .arg(file)
        .output()
        .unwrap()
}

#[test]
fn resume_refuses_an_edited_checkpoint_line_by_file_and_line() {
    use plate_impact::termination::Termination;
    let dir = tempfile::tempdir().unwrap();
    let (file, ckpt) = interrupted(dir.path());
    let original = std::fs::read_to_string(&ckpt).unwrap();
    // An edit of a number of the right shape, or of the class: the digest no longer holds.
    edit_line(&ckpt, false, |c| c.t_end = -c.t_end);
    let out = resume(&file, dir.path());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let e = stderr(&out);
    assert!(e.contains("many.partial.jsonl: line 3: cell"), "{e}");
    assert!(e.contains("sha256 does not match"), "{e}");
    std::fs::write(&ckpt, &original).unwrap();
    // Resealed by someone who recomputes the digest: plot's consistency check still refuses.
    for (what, edit) in [
        (
            "failure",
            Box::new(|c: &mut plate_impact::sweep::cell::Cell| c.termination = Termination::Failed)
                as Box<dyn Fn(&mut _)>,
        ),
        (
            "t_end_s",
            Box::new(|c: &mut plate_impact::sweep::cell::Cell| c.t_end_s *= 2.0),
        ),
        (
            "stress_to_yield",
            Box::new(|c: &mut plate_impact::sweep::cell::Cell| c.stress_to_yield = Some(0.5)),
        ),
    ] {
        edit_line(&ckpt, true, &edit);
        let out = resume(&file, dir.path());
        assert_eq!(out.status.code(), Some(2), "{what}: {}", stderr(&out));
        let e = stderr(&out);
        assert!(
            e.contains("line 3: cell") && e.contains(&format!("field `{what}`")),
            "{what}: {e}"
        );
        assert!(
            !dir.path().join("o/many.json").exists(),
            "{what}: a map was written"
        );
        std::fs::write(&ckpt, &original).unwrap();
    }
    // Untouched again, it resumes.
    let out = resume(&file, dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
}

#[test]
fn merge_refuses_an_edited_shard_cell_by_file_and_line_and_names_a_sweep_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for k in ["1/2", "2/2"] {
        let out = bin()
            .current_dir(d)
            .args(["sweep", "ci-small", "--out-dir", "o", "-q", "--shard", k])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    }
    let shard = d.join("o/ci-small.shard-1-of-2.json");
    let text = std::fs::read_to_string(&shard).unwrap();
    // The first cell's class edited in place (the file is pretty-printed, one field a line).
    let cells = text.find("\"cells\"").unwrap();
    let at = cells + text[cells..].find("\"termination\": \"").unwrap();
    let line = 1 + text[..at].matches('\n').count();
    let end = at + text[at..].find(",\n").unwrap();
    let edited = format!("{}\"termination\": \"failed\"{}", &text[..at], &text[end..]);
    std::fs::write(&shard, edited).unwrap();
    let merge = |files: &[&str]| {
        bin()
            .current_dir(d)
            .arg("merge")
            .args(files)
            .args(["--out-dir", "m", "-q"])
            .output()
            .unwrap()
    };
    let out = merge(&[
        "o/ci-small.shard-1-of-2.json",
        "o/ci-small.shard-2-of-2.json",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let e = stderr(&out);
    assert!(e.contains("ci-small.shard-1-of-2.json: line "), "{e}");
    assert!(e.contains("sha256 does not match"), "{e}");
    // The line named is the one of the edited cell's digest, a few lines below its class.
    let named: usize = e
        .split("json: line ")
        .nth(1)
        .unwrap()
        .split(':')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        named > line && named < line + 30,
        "line {named}, edited {line}"
    );
    assert!(!d.join("m").exists() || names(&d.join("m")).is_empty());
    // A sweep file given to merge is named as one, not as "an earlier version".
    let spec = named_sweep(d, "spec.json", "ci-small");
    let out = merge(&[spec.to_str().unwrap()]);
    assert_refused(&out, "a sweep file, not a shard file");
}

#[test]
fn a_sweep_file_with_dt_and_tolerance_is_refused_as_the_cli_refuses_both_flags() {
    let dir = tempfile::tempdir().unwrap();
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("sweeps/ci-small.json"))
            .unwrap()
            .replacen('{', r#"{"numerics": {"dt": 1e-3, "tolerance": 1e-6},"#, 1);
    std::fs::write(dir.path().join("s.json"), text).unwrap();
    let out = bin()
        .current_dir(dir.path())
        .args(["sweep", "s.json", "--out-dir", "o", "-q"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("field `numerics.dt` = 0.001: cannot be given with tolerance"));
    assert!(!dir.path().join("o").exists());
}

/// A sweep file `text` checked: the message on stderr (exit 2).
fn refused(text: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("s.json"), text).unwrap();
    let out = bin()
        .current_dir(dir.path())
        .args(["check", "s.json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    stderr(&out)
}

#[test]
fn the_messages_of_the_issue_say_what_is_wrong() {
    let ci =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("sweeps/ci-small.json"))
            .unwrap();
    // "separation": 1 was "malformed JSON".
    let e = refused(&ci.replace("\"modes\": 2,", "\"modes\": 2, \"separation\": 1,"));
    assert!(
        e.contains("field `separation` = 1: must be \"trailing_edge\" or \"brillouin_villat\""),
        "{e}"
    );
    // A truncated file named a field `?`.
    let e = refused(&ci[..100]);
    assert!(
        e.contains("malformed JSON: the text ends early") && !e.contains(".?`"),
        "{e}"
    );
    // `[]` was "SweepFile with 17 elements".
    let e = refused("[]");
    assert!(
        e.contains("not a sweep file: the text is a JSON array") && !e.contains("17"),
        "{e}"
    );
    // The refine bound as written: 9e-9 accepted, printed as 9e-9.
    let e = refused(&ci.replace("\"tolerance_m_s\": 0.01", "\"tolerance_m_s\": 8e-9"));
    assert!(e.contains("must be in [9e-9, 9] m/s"), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let ok = ci.replace("\"tolerance_m_s\": 0.01", "\"tolerance_m_s\": 9e-9");
    std::fs::write(dir.path().join("s.json"), ok).unwrap();
    let out = bin()
        .current_dir(dir.path())
        .args(["check", "s.json", "-q"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    // A thickness axis too thin names the rigidity it gives, not the rigidity's range as its own.
    let th = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("sweeps/thickness-steel.json"),
    )
    .unwrap();
    let e = refused(&th.replace("\"from\": 0.01", "\"from\": 1e-300"));
    assert!(
        e.contains("= 1e-300: gives rigidity_n_m = 0 at the grid point"),
        "{e}"
    );
    // The ambient pressure printed to its digits, not with 300 zeros.
    let out = bin()
        .args(QUICK)
        .args(["--ambient-pressure-kpa", "1e-300"])
        .output()
        .unwrap();
    assert_refused(&out, "ambient_pressure_kpa = 1e-300");
}

#[test]
fn quiet_hides_the_resuming_lines_and_a_resume_says_its_time_is_this_runs() {
    let dir = tempfile::tempdir().unwrap();
    let (file, _) = interrupted(dir.path());
    let out = bin()
        .args(["sweep", "-q", "--resume", "--out-dir"])
        .arg(dir.path().join("o"))
        .arg(&file)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let said = stdout(&out);
    assert!(!said.contains("resuming"), "{said}");
    assert!(
        said.contains("of them from the checkpoint, solved earlier"),
        "{said}"
    );
}

#[test]
fn compare_separation_is_in_the_run_json_as_compare_rigid_is() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["--compare-separation", "--json", "r.json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("r.json")).unwrap()).unwrap();
    let c = &v["separation_comparison"];
    assert_eq!(c["separation"], "brillouin_villat", "{c}");
    assert!(c["peak_force_kn_per_m"].as_f64().is_some(), "{c}");
    common::validate_output(&dir.path().join("r.json"));
}

/// `sweep --format png` checks its PNG paths before solving: a directory where a PNG goes is
/// refused at once (exit 2), not after the sweep has written its JSON, SVG and CSV.
#[test]
fn a_directory_at_a_png_path_is_refused_before_the_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    std::fs::create_dir_all(out.join("ci-small.png")).unwrap();
    let r = bin()
        .args(["sweep", "ci-small", "-q", "--format", "png", "--out-dir"])
        .arg(&out)
        .output()
        .unwrap();
    assert_refused(&r, "ci-small.png: is a directory");
    assert_eq!(names(&out), vec!["ci-small.png".to_string()]);
}
