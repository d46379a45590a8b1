//! Batch life (issue 11), through the binary: an existing checkpoint refused without
//! `--resume`, SIGTERM and SIGINT mid-sweep then `--resume`, a second signal, the lock against a
//! recreated directory and against `merge`, progress lines in a log, `--shard auto`.

use std::io::BufRead;
use std::path::Path;
use std::process::{Child, Stdio};
use std::time::{Duration, Instant};

mod common;
use common::{bin, run_ok, stderr, stdout};

/// A rigid (modes 2) or elastic sweep file `name` of na x nv cells over the Figure 2(a) range.
fn sweep_text(name: &str, modes: usize, na: usize, nv: usize, extra: &str) -> String {
    format!(
        r#"{{"name": "{name}", "plate": "paper-steel", "u_m_s": 24.0, "modes": {modes},
  "alpha_deg": {{"from": 4.0, "to": 12.0, "count": {na}}},
  "v_m_s": {{"from": 1.0, "to": 9.0, "count": {nv}}}{extra}}}"#
    )
}

fn lines_in(path: &Path) -> usize {
    std::fs::File::open(path)
        .map(|f| std::io::BufReader::new(f).lines().count())
        .unwrap_or(0)
}

fn wait_for_lines(partial: &Path, lines: usize) {
    let started = Instant::now();
    while lines_in(partial) < lines {
        assert!(started.elapsed().as_secs() < 120, "checkpoint never grew");
        std::thread::sleep(Duration::from_millis(10));
    }
}

fn signal(child: &Child, sig: &str) {
    let ok = std::process::Command::new("kill")
        .args([sig, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(ok.success());
}

/// Waits for `child` to end (reading its output meanwhile); its stderr and exit status.
fn finish(child: Child) -> (String, Option<i32>) {
    let out = child.wait_with_output().unwrap();
    (stderr(&out), out.status.code())
}

fn spawn_sweep(file: &Path, out: &Path, extra: &[&str]) -> Child {
    bin()
        .arg("sweep")
        .arg(file)
        .arg("--out-dir")
        .arg(out)
        .args(extra)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

#[test]
fn a_rerun_without_resume_refuses_and_leaves_the_checkpoint_byte_identical() {
    // issue 11: a rerun without --resume once truncated the checkpoint (46 lines to 23).
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("k.json");
    std::fs::write(&file, sweep_text("k", 7, 10, 20, "")).unwrap();
    let out = dir.path().join("out");
    let partial = out.join("k.partial.jsonl");
    let mut child = spawn_sweep(&file, &out, &[]);
    wait_for_lines(&partial, 20);
    child.kill().unwrap();
    child.wait().unwrap();
    let before = std::fs::read(&partial).unwrap();
    let r = bin()
        .arg("sweep")
        .arg(&file)
        .arg("--out-dir")
        .arg(&out)
        .output()
        .unwrap();
    let err = stderr(&r);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.contains("--resume") && err.contains("--fresh"), "{err}");
    assert!(err.contains("k.partial.jsonl"), "{err}");
    assert_eq!(
        std::fs::read(&partial).unwrap(),
        before,
        "checkpoint changed"
    );
    // --resume and --fresh together make no sense.
    let r = bin()
        .arg("sweep")
        .arg(&file)
        .args(["--resume", "--fresh", "--out-dir"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(
        std::fs::read(&partial).unwrap(),
        before,
        "checkpoint changed"
    );
}

/// Interrupts a sweep with `sig` after `lines` checkpoint lines; returns its stderr and status.
fn interrupt(file: &Path, out: &Path, sig: &str, lines: usize) -> (String, Option<i32>) {
    let child = spawn_sweep(file, out, &["--threads", "2"]);
    wait_for_lines(&out.join("k.partial.jsonl"), lines);
    signal(&child, sig);
    finish(child)
}

#[test]
fn sigterm_and_sigint_save_the_cells_and_resume_gives_the_uninterrupted_bytes() {
    // issue 11: SIGTERM (Slurm's time limit) once ended the sweep with 143 and no message.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("k.json");
    std::fs::write(&file, sweep_text("k", 7, 10, 20, "")).unwrap();
    let f = file.display().to_string();
    let reference = dir.path().join("ref");
    run_ok(&["sweep", &f, "--threads", "2"], &reference);
    let out = dir.path().join("out");
    let partial = out.join("k.partial.jsonl");
    let (err, code) = interrupt(&file, &out, "-TERM", 30);
    assert_eq!(code, Some(143), "{err}");
    let saved = lines_in(&partial) - 1;
    let want = format!(
        "{saved} of 200 cells saved in {}; rerun with --resume",
        partial.display()
    );
    assert!(err.contains(&want), "{err:?} lacks {want:?}");
    assert!(err.contains("SIGTERM"), "{err}");
    assert!(saved < 200 && !out.join("k.json").exists());
    // A rerun without --resume is refused, the checkpoint untouched.
    let r = bin()
        .arg("sweep")
        .arg(&file)
        .arg("--out-dir")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert_eq!(lines_in(&partial) - 1, saved);
    let mut child = spawn_sweep(&file, &out, &["--threads", "2", "--resume"]);
    wait_for_lines(&partial, saved + 20);
    signal(&child, "-INT");
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    let msg = run_ok(&["sweep", &f, "--threads", "1", "--resume"], &out);
    assert!(msg.contains("resuming"), "{msg}");
    for name in ["k.json", "k.svg"] {
        assert!(
            std::fs::read(reference.join(name)).unwrap() == std::fs::read(out.join(name)).unwrap(),
            "{name} after two signals and a resume differs from an uninterrupted run"
        );
    }
    assert!(!partial.exists() && !out.join("k.lock").exists());
}

#[test]
fn a_second_signal_ends_the_program_at_once() {
    // One cell of several seconds (alpha = 4 deg, V = 1 m/s ends zero_angle late; fixed dt
    // 2e-6: ~5 s on the 2-core machine with the O(log n) wake sums of issue 9): the first SIGTERM waits for the cell in
    // flight, which would then be saved and reported; the second ends the program before that
    // cell is done, so nothing more is saved or said.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("k.json");
    let text = r#"{"name": "k", "plate": "paper-steel", "u_m_s": 24.0, "modes": 7,
        "alpha_deg": {"from": 4.0, "to": 4.0, "count": 1},
        "v_m_s": {"from": 1.0, "to": 1.0, "count": 1}, "numerics": {"dt": 2e-6}}"#;
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let partial = out.join("k.partial.jsonl");
    let child = spawn_sweep(&file, &out, &["--threads", "1"]);
    wait_for_lines(&partial, 1);
    std::thread::sleep(Duration::from_millis(300));
    signal(&child, "-TERM");
    std::thread::sleep(Duration::from_millis(200));
    signal(&child, "-TERM");
    let (err, code) = finish(child);
    assert_eq!(code, Some(143), "{err}");
    assert_eq!(lines_in(&partial), 1, "the cell in flight was waited for");
    assert!(!err.contains("cells saved"), "{err}");
}

#[test]
fn a_recreated_output_directory_does_not_let_two_sweeps_write_one_place() {
    // issue 11: delete and recreate the output directory and a second sweep ran beside the
    // first, which then deleted the second's lock and checkpoint.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("k.json");
    std::fs::write(&file, sweep_text("k", 7, 10, 20, "")).unwrap();
    let out = dir.path().join("out");
    let first = spawn_sweep(&file, &out, &["--threads", "1"]);
    wait_for_lines(&out.join("k.partial.jsonl"), 3);
    std::fs::remove_dir_all(&out).unwrap();
    std::fs::create_dir(&out).unwrap();
    let mut second = spawn_sweep(&file, &out, &["--threads", "1"]);
    wait_for_lines(&out.join("k.partial.jsonl"), 3);
    let (err, code) = finish(first);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("deleted or replaced"), "{err}");
    // The second sweep's lock and checkpoint are still there, and it finishes alone.
    assert!(out.join("k.lock").exists() && out.join("k.partial.jsonl").exists());
    second.kill().unwrap();
    second.wait().unwrap();
}

#[test]
fn merge_does_not_write_where_a_sweep_holds_the_lock() {
    let dir = tempfile::tempdir().unwrap();
    let small = dir.path().join("m.json");
    std::fs::write(&small, sweep_text("m", 2, 2, 2, "")).unwrap();
    let shards = dir.path().join("shards");
    let f = small.display().to_string();
    run_ok(&["sweep", &f, "--shard", "1/1"], &shards);
    // A long sweep of the same name holds out/m.lock.
    let big = dir.path().join("big.json");
    std::fs::write(&big, sweep_text("m", 7, 10, 20, "")).unwrap();
    let out = dir.path().join("out");
    let mut sweep = spawn_sweep(&big, &out, &["--threads", "1"]);
    wait_for_lines(&out.join("m.partial.jsonl"), 2);
    let r = bin()
        .arg("merge")
        .arg(shards.join("m.shard-1-of-1.json"))
        .arg("--out-dir")
        .arg(&out)
        .output()
        .unwrap();
    sweep.kill().unwrap();
    sweep.wait().unwrap();
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(stderr(&r).contains("another sweep"), "{}", stderr(&r));
    assert!(!out.join("m.json").exists());
}

#[test]
fn progress_lines_in_a_log_and_quiet() {
    // issue 11: batch logs showed nothing until the end.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("p.json");
    let refine = r#", "refine": {"tolerance_m_s": 0.05}"#;
    std::fs::write(&file, sweep_text("p", 2, 4, 6, refine)).unwrap();
    let run = |extra: &[&str]| {
        bin()
            .arg("sweep")
            .arg(&file)
            .arg("--out-dir")
            .arg(dir.path().join("out"))
            .args(extra)
            .output()
            .unwrap()
    };
    let r = run(&[]);
    assert_eq!(r.status.code(), Some(0));
    let err = stderr(&r);
    let grid: Vec<&str> = err.lines().filter(|l| l.starts_with("p grid: ")).collect();
    // At most one line per tenth of the 24 cells (the 30 s rule does not fire in a second).
    assert!(!grid.is_empty() && grid.len() <= 10, "{err}");
    assert!(
        grid.last().unwrap().contains("24 of 24 cells (100 %)"),
        "{err}"
    );
    assert!(grid[0].contains(" cells/s, "), "{err}");
    assert!(err
        .lines()
        .any(|l| l.starts_with("p refinement: ") && l.contains(" brackets")));
    let r = run(&["--quiet"]);
    assert_eq!(r.status.code(), Some(0));
    assert!(stderr(&r).is_empty(), "{}", stderr(&r));
    assert!(stdout(&r).contains("wrote"));
    // check counts its expectations.
    let r = bin().args(["check", "ci-small"]).output().unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stdout(&r));
    assert!(
        stderr(&r).contains("ci-small check: 6 of 6 expectations (100 %)"),
        "{}",
        stderr(&r)
    );
}

#[test]
fn shard_auto_reads_slurm_and_named_variables_and_says_when_they_are_absent() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a.json");
    std::fs::write(&file, sweep_text("a", 2, 2, 3, "")).unwrap();
    let out = dir.path().join("out");
    let sweep = |shard: &str, vars: &[(&str, &str)]| {
        let mut c = bin();
        c.arg("sweep")
            .arg(&file)
            .args(["--shard", shard, "--out-dir"])
            .arg(&out);
        for k in [
            "SLURM_ARRAY_TASK_ID",
            "SLURM_ARRAY_TASK_COUNT",
            "SLURM_ARRAY_TASK_MIN",
            "SLURM_ARRAY_TASK_STEP",
        ] {
            c.env_remove(k);
        }
        c.envs(vars.iter().copied()).output().unwrap()
    };
    // (--shard, environment, exit status, text in stderr or the shard file written)
    let slurm = |id| {
        vec![
            ("SLURM_ARRAY_TASK_ID", id),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
        ]
    };
    type Row<'a> = (&'a str, Vec<(&'a str, &'a str)>, i32, &'a str);
    let table: Vec<Row> = vec![
        ("auto", vec![], 2, "SLURM_ARRAY_TASK_ID is not set"),
        ("auto", slurm("2"), 0, "a.shard-2-of-3.json"),
        ("auto", slurm("4"), 2, "is not one of 3 tasks"),
        // Issue 25: a 0-based array cannot be told from a 1-based one without the minimum.
        (
            "auto",
            vec![
                ("SLURM_ARRAY_TASK_ID", "1"),
                ("SLURM_ARRAY_TASK_COUNT", "3"),
            ],
            2,
            "SLURM_ARRAY_TASK_MIN is not set",
        ),
        // HTCondor: $(Process) counts from 0.
        (
            "auto0:PROC/NPROC",
            vec![("PROC", "0"), ("NPROC", "3")],
            0,
            "a.shard-1-of-3.json",
        ),
        (
            "auto:K/N",
            vec![("K", "3")],
            2,
            "environment variable N is not set",
        ),
    ];
    for (shard, vars, code, needle) in table {
        let r = sweep(shard, &vars);
        assert_eq!(
            r.status.code(),
            Some(code),
            "{shard} {vars:?}: {}",
            stderr(&r)
        );
        match code {
            0 => assert!(out.join(needle).exists(), "{shard} {vars:?}: no {needle}"),
            _ => assert!(stderr(&r).contains(needle), "{shard}: {}", stderr(&r)),
        }
    }
}
