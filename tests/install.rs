//! What an installed binary needs (issue 11): the shipped sweeps inside it, usable from any
//! directory; a path that exists wins over a shipped name; completions, a man page and
//! `--help` with an example and the exit codes. (`.ci/run` checks `cargo install` itself.)

mod common;
use common::{bin, stderr, stdout};
use std::path::Path;
use std::process::Command;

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
    let r = bin().args(["completions", "tcsh"]).output().unwrap();
    assert_eq!(r.status.code(), Some(2));
    let r = bin().arg("man").output().unwrap();
    assert_eq!(r.status.code(), Some(0));
    let page = stdout(&r);
    assert!(
        page.contains(".TH plate-impact") && page.contains("EXIT STATUS"),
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

/// The completion script of `shell`, written to a file in `dir`.
fn script(shell: &str, dir: &Path) -> std::path::PathBuf {
    let r = bin().args(["completions", shell]).output().unwrap();
    assert_eq!(r.status.code(), Some(0), "{shell}: {}", stderr(&r));
    let path = dir.join(format!("plate-impact.{shell}"));
    std::fs::write(&path, stdout(&r)).unwrap();
    path
}

/// Whether `shell` can be started (zsh and fish are optional on a CI machine; bash is not).
fn have(shell: &str) -> bool {
    Command::new(shell).arg("-c").arg("true").output().is_ok()
}

#[test]
fn bash_completes_subcommands_and_their_flags_through_bash_itself() {
    // The generated script used to dispatch to functions of another name than the one it set
    // for a hyphenated binary, so `plate-impact sweep --re<TAB>` offered nothing.
    let dir = tempfile::tempdir().unwrap();
    let bash = script("bash", dir.path());
    // The completion function as bash calls it: COMP_WORDS, COMP_CWORD, then the command,
    // the word being completed and the word before it as arguments.
    let complete = |words: &[&str]| -> Vec<String> {
        let cword = words.len() - 1;
        let body = format!(
            "source {}; COMP_WORDS=({}); COMP_CWORD={cword}; _plate__impact plate-impact {} {}; \
             printf '%s\\n' \"${{COMPREPLY[@]}}\"",
            bash.display(),
            words.join(" "),
            words[cword],
            words[cword - 1]
        );
        let r = Command::new("bash").arg("-c").arg(&body).output().unwrap();
        assert!(r.status.success(), "{}", stderr(&r));
        stdout(&r).lines().map(str::to_string).collect()
    };
    assert_eq!(
        complete(&["plate-impact", "sweep", "--re"]),
        ["--refine", "--resume"]
    );
    assert_eq!(
        complete(&["plate-impact", "run", "--separ"]),
        ["--separation"]
    );
    assert_eq!(complete(&["plate-impact", "man", "--d"]), ["--dir"]);
    let top = complete(&["plate-impact", "sw"]);
    assert_eq!(top, ["sweep", "sweeps"]);
}

#[test]
fn zsh_and_fish_scripts_load_and_know_the_subcommands_flags() {
    let dir = tempfile::tempdir().unwrap();
    if have("fish") {
        // fish completes a command line non-interactively: `complete -C`.
        let fish = script("fish", dir.path());
        let r = Command::new("fish")
            .arg("-c")
            .arg(format!(
                "source {}; complete -C 'plate-impact sweep --re'",
                fish.display()
            ))
            .output()
            .unwrap();
        let text = stdout(&r);
        let offered: Vec<&str> = text
            .lines()
            .map(|l| l.split('\t').next().unwrap())
            .collect();
        assert_eq!(offered, ["--refine", "--resume"], "{}", stderr(&r));
    } else {
        eprintln!("fish not installed: its completion is not checked");
    }
    let zsh = script("zsh", dir.path());
    let text = std::fs::read_to_string(&zsh).unwrap();
    assert!(text.starts_with("#compdef plate-impact"), "{text}");
    let sweep = &text[text.find("(sweep)").expect("a sweep case")..];
    assert!(sweep[..sweep.find(";;").unwrap()].contains("--resume"));
    if have("zsh") {
        // zsh parses the script (a completion only runs inside the line editor).
        let r = Command::new("zsh").arg("-n").arg(&zsh).output().unwrap();
        assert!(r.status.success(), "{}", stderr(&r));
    } else {
        eprintln!("zsh not installed: its script is not parsed");
    }
}

#[test]
fn man_dir_writes_a_page_per_command_that_man_reads_with_its_examples_on_their_lines() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("man1");
    let r = bin().args(["man", "--dir"]).arg(&out).output().unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let mut pages: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    pages.sort();
    let commands = [
        "check",
        "compare",
        "completions",
        "man",
        "merge",
        "plot",
        "run",
        "sweep",
        "sweeps",
    ];
    let mut expected: Vec<String> = commands
        .iter()
        .map(|c| format!("plate-impact-{c}.1"))
        .collect();
    expected.push("plate-impact.1".into());
    expected.sort();
    assert_eq!(pages, expected);
    if Command::new("man").arg("--version").output().is_err() {
        eprintln!("man not installed: the pages are not rendered");
        return;
    }
    for page in &pages {
        let r = Command::new("man")
            .args(["--warnings", "-l", "-P", "cat"])
            .arg(out.join(page))
            .env("MANWIDTH", "200")
            .output()
            .unwrap();
        assert!(r.status.success(), "{page}: {}", stderr(&r));
        assert_eq!(stderr(&r), "", "{page}: roff warnings");
        let text = stdout(&r);
        assert!(!text.contains("EXTRA"), "{page}");
        let examples = &text[text.find("EXAMPLES").expect("an EXAMPLES section")..];
        let examples = &examples[..examples.find("EXIT STATUS").expect("EXIT STATUS after it")];
        let lines: Vec<&str> = examples
            .lines()
            .skip(1)
            .filter(|l| !l.trim().is_empty())
            .collect();
        // No-fill mode: every example is a line of its own, starting with the command.
        assert!(!lines.is_empty(), "{page}");
        for l in &lines {
            assert!(l.trim_start().starts_with("plate-impact "), "{page}: {l:?}");
        }
    }
    // The top page names each command's page, and each of those pages is there.
    let top = std::fs::read_to_string(out.join("plate-impact.1")).unwrap();
    for c in commands {
        assert!(top.contains(&format!("plate\\-impact\\-{c}(1)")), "{c}");
    }
    let sweep = Command::new("man")
        .args(["-l", "-P", "cat"])
        .arg(out.join("plate-impact-sweep.1"))
        .env("MANWIDTH", "200")
        .output()
        .unwrap();
    assert!(stdout(&sweep).contains(
        "plate-impact sweep my.json --shard auto --resume   # one task of a Slurm job array"
    ));
}
