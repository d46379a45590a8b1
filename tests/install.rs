//! What an installed binary needs (issue 11): the shipped sweeps inside it, usable from any
//! directory; a path that exists wins over a shipped name; completions, a man page and
//! `--help` with an example and the exit codes. (`.ci/run` checks `cargo install` itself.)

mod common;
use common::{bin, stderr, stdout};

#[test]
fn the_shipped_sweeps_are_every_file_in_sweeps_and_listed() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sweeps");
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".json"))
        .collect();
    on_disk.sort();
    let mut shipped: Vec<String> = plate_impact::sweep::shipped::SHIPPED
        .iter()
        .map(|s| {
            assert_eq!(
                std::fs::read_to_string(dir.join(format!("{}.json", s.name))).unwrap(),
                s.text
            );
            assert_eq!(s.source, format!("sweeps/{}.json", s.name));
            format!("{}.json", s.name)
        })
        .collect();
    shipped.sort();
    assert_eq!(
        on_disk, shipped,
        "a file in sweeps/ is not shipped, or the other way"
    );
    let r = bin().arg("sweeps").output().unwrap();
    assert_eq!(r.status.code(), Some(0));
    let text = stdout(&r);
    for (name, grid) in [
        ("fig2a-rigid", " 57 x 96"),
        ("fig2a-elastic", " 57 x 96"),
        ("ci-small", "  5 x 9"),
    ] {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(name))
            .unwrap();
        assert!(line.contains(grid), "{line}");
    }
}

#[test]
fn a_shipped_name_runs_from_any_directory_and_a_file_of_that_name_wins() {
    // issue 11: an installed `plate-impact sweep` outside the repository failed with
    // "sweeps/fig2a-rigid.json: cannot read".
    let dir = tempfile::tempdir().unwrap();
    let r = bin()
        .args(["sweep", "ci-small", "--quiet"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let json = dir.path().join("output/ci-small.json");
    assert!(json.exists() && dir.path().join("output/ci-small.svg").exists());
    common::validate_output(&json);
    // A file called ci-small in the working directory is read instead.
    std::fs::write(dir.path().join("ci-small"), "{\"name\": ").unwrap();
    let r = bin()
        .args(["sweep", "ci-small"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(
        stderr(&r).contains("ci-small: malformed JSON"),
        "{}",
        stderr(&r)
    );
    // Neither a file nor a shipped name.
    let r = bin()
        .args(["sweep", "fig9"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    let err = stderr(&r);
    assert!(
        err.contains("fig9: no such file, and no shipped sweep") && err.contains("fig2a-elastic"),
        "{err}"
    );
    // In the source tree, a shipped sweep's result never overwrites its source file.
    let r = bin()
        .args(["sweep", "ci-small", "--out-dir", "sweeps"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(
        stderr(&r).contains("would overwrite the input"),
        "{}",
        stderr(&r)
    );
    // check takes shipped names too.
    let r = bin().args(["check", "nope"]).output().unwrap();
    assert_eq!(r.status.code(), Some(2));
}

#[test]
fn completions_man_page_and_help() {
    for shell in ["bash", "zsh", "fish"] {
        let r = bin().args(["completions", shell]).output().unwrap();
        assert_eq!(r.status.code(), Some(0), "{shell}");
        let text = stdout(&r);
        assert!(
            text.contains("plate-impact") && text.contains("--resume"),
            "{shell}"
        );
    }
    let r = bin().args(["completions", "tcsh"]).output().unwrap();
    assert_eq!(r.status.code(), Some(2));
    let r = bin().arg("man").output().unwrap();
    assert_eq!(r.status.code(), Some(0));
    let page = stdout(&r);
    assert!(
        page.contains(".TH plate-impact") && page.contains("Exit status"),
        "{page}"
    );
    let r = bin().args(["man", "sweep"]).output().unwrap();
    assert!(stdout(&r).contains(".TH plate-impact-sweep") && stdout(&r).contains("\\-\\-fresh"));
    assert_eq!(
        bin().args(["man", "nope"]).output().unwrap().status.code(),
        Some(2)
    );
    let help = stdout(&bin().arg("--help").output().unwrap());
    for w in [
        "Examples:",
        "plate-impact sweep fig2a-elastic",
        "Exit status:",
        "143",
        "130",
    ] {
        assert!(help.contains(w), "--help lacks {w:?}");
    }
    let help = stdout(&bin().args(["sweep", "--help"]).output().unwrap());
    for w in [
        "SIGTERM",
        "--resume",
        "--fresh",
        "--shard",
        "auto0:ID/COUNT",
        "a path that exists wins",
    ] {
        assert!(help.contains(w), "sweep --help lacks {w:?}");
    }
}
