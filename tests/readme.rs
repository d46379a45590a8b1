//! README stays true: its table "What to expect" against the program (the shipped sweeps, the
//! default map's counts, file sizes and times), every command in its shell blocks parses as
//! the program's own command line, every link in README and docs/ resolves from a clone, and
//! nothing points outside the repository. (The Python snippets run in python/tests.)
//!
//! The figures live in one place, README's table between its two `checked` comments; when the
//! program changes on purpose, update them there.

mod common;
use common::{bin, stderr, stdout};
use std::path::{Path, PathBuf};
use std::time::Instant;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap()
}

/// README's checked table: figure -> value.
fn table() -> Vec<(String, String)> {
    let text = read("README.md");
    let start = text.find("<!-- checked:").expect("README's checked table");
    let end = text
        .find("<!-- end of checked figures -->")
        .expect("its end");
    text[start..end]
        .lines()
        .filter(|l| l.starts_with('|') && !l.starts_with("|---") && !l.starts_with("| figure"))
        .map(|l| {
            let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
            (cells[0].to_string(), cells[1].to_string())
        })
        .collect()
}

fn row(key: &str) -> String {
    table()
        .into_iter()
        .find(|(k, _)| k.contains(key))
        .unwrap_or_else(|| panic!("README's table has no row {key:?}"))
        .1
}

/// The first number in `s`.
fn number(s: &str) -> f64 {
    let t: String = s
        .chars()
        .skip_while(|c| !c.is_ascii_digit())
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    t.parse().unwrap()
}

/// Stated and measured times agree within a factor 5: the 2-core machine's speed changes by
/// up to 3.3x from one minute to the next (docs/speed.md) and CI shares it with other builds.
/// A release build only: a debug build is ten times slower by design.
fn assert_time(what: &str, stated_s: f64, measured_s: f64) {
    const FACTOR: f64 = 5.0;
    if cfg!(debug_assertions) {
        return;
    }
    assert!(
        measured_s <= stated_s * FACTOR && measured_s >= stated_s / FACTOR,
        "{what}: README says {stated_s} s, measured {measured_s:.2} s (more than {FACTOR}x off): \
         measure it again and update README's table"
    );
}

/// Sizes within 25 %: the binary and the JSON grow and shrink a little with every change;
/// README rounds them to two digits.
fn assert_size(what: &str, stated_mb: f64, bytes: u64) {
    let mb = bytes as f64 / 1e6;
    assert!(
        (mb / stated_mb - 1.0).abs() <= 0.25,
        "{what}: README says {stated_mb} MB, it is {mb:.2} MB: update README's table"
    );
}

#[test]
fn the_shipped_sweeps_are_readme_s() {
    let stated: Vec<String> = row("shipped sweeps")
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let listed: Vec<String> = stdout(&bin().arg("sweeps").output().unwrap())
        .lines()
        .skip(1)
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect();
    assert_eq!(
        stated, listed,
        "README's shipped sweeps against `plate-impact sweeps`"
    );
}

#[test]
fn the_default_map_has_readme_s_counts_size_and_time() {
    let dir = tempfile::tempdir().unwrap();
    let t0 = Instant::now();
    let r = bin()
        .args(["sweep", "--quiet", "--threads", "2"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let took = t0.elapsed().as_secs_f64();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    // "fully wetted 3036, zero angle 1109, ..." against the summary line's counts.
    let summary = stdout(&r);
    for part in row("its classes").split(',') {
        let (words, n) = part.trim().rsplit_once(' ').unwrap();
        let want = format!("{} {n}", words.replace(' ', "_"));
        assert!(
            summary.contains(&want),
            "README: {want}; the program: {summary}"
        );
    }
    assert_time(
        "plate-impact sweep",
        number(&row("`plate-impact sweep` (fig2a-rigid")),
        took,
    );
    let json = dir.path().join("output/fig2a-rigid.json");
    assert_size(
        "output/fig2a-rigid.json",
        number(&row("output/fig2a-rigid.json")),
        std::fs::metadata(json).unwrap().len(),
    );
}

#[test]
fn the_design_map_takes_readme_s_time_and_the_binary_has_its_size() {
    let dir = tempfile::tempdir().unwrap();
    let t0 = Instant::now();
    let r = bin()
        .args(["sweep", "thickness-steel", "--quiet", "--threads", "2"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let stated = number(&row("sweep thickness-steel"));
    assert_time("sweep thickness-steel", stated, t0.elapsed().as_secs_f64());
    // `cargo install` builds the release profile, which `cargo test --release` tests.
    if !cfg!(debug_assertions) {
        let exe = std::fs::metadata(env!("CARGO_BIN_EXE_plate-impact")).unwrap();
        assert_size("the binary", number(&row("the binary")), exe.len());
    }
}

/// The words of a shell line up to a comment or a redirection.
fn words(line: &str) -> Vec<String> {
    let line = line.split(" #").next().unwrap();
    let line = line.split(" > ").next().unwrap();
    let line = line.split(" | ").next().unwrap();
    line.split_whitespace().map(str::to_string).collect()
}

#[test]
fn every_command_in_readme_s_shell_blocks_is_a_valid_command_line() {
    use clap::Parser;
    let text = read("README.md");
    let mut n = 0;
    for block in text.split("```sh\n").skip(1) {
        let block = block.split("```").next().unwrap();
        for line in block.lines() {
            let w = words(line.trim());
            let args: Vec<String> = match w.first().map(String::as_str) {
                Some("plate-impact") => w,
                // `cargo run --release -- ARGS` runs the binary with ARGS.
                Some("cargo") if w.get(1).map(String::as_str) == Some("run") => {
                    let at = w.iter().position(|x| x == "--");
                    let mut a = vec!["plate-impact".to_string()];
                    a.extend(at.map(|i| w[i + 1..].to_vec()).unwrap_or_default());
                    a
                }
                _ => continue,
            };
            // A shell glob stands for the files it matches; one of them will do for the parse.
            let args: Vec<String> = args.into_iter().map(|a| a.replace('*', "1")).collect();
            if let Err(e) = plate_impact::cli::Cli::try_parse_from(&args) {
                panic!("README: `{}` does not parse: {e}", args.join(" "));
            }
            n += 1;
        }
    }
    assert!(n >= 10, "only {n} commands found");
    // The two set-up commands and the locked install, exactly.
    for cmd in [
        "cargo run --release -- sweep ",
        "cargo test --release ",
        "cargo install --path . --locked ",
        "pip install ./python ",
    ] {
        assert!(text.contains(cmd), "README lacks {cmd:?}");
    }
}

/// The Markdown files whose links must resolve: README, docs/ and the Python README.
fn pages() -> Vec<PathBuf> {
    let mut v = vec![root().join("README.md"), root().join("python/README.md")];
    for e in std::fs::read_dir(root().join("docs")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "md") {
            v.push(p);
        }
    }
    v
}

/// GitHub's anchor of a heading: lower case, punctuation but `-` and `_` dropped, spaces `-`.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || *c == ' ' || *c == '-' || *c == '_')
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

#[test]
fn every_link_in_readme_and_docs_resolves_from_a_clone() {
    let mut broken = Vec::new();
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        let dir = page.parent().unwrap();
        for (_, rest) in text.match_indices("](").map(|(i, _)| ((), &text[i + 2..])) {
            let Some(end) = rest.find(')') else { continue };
            let target = &rest[..end];
            if target.starts_with("http") || target.contains(' ') {
                continue;
            }
            let (file, anchor) = target.split_once('#').unwrap_or((target, ""));
            let path = if file.is_empty() {
                page.clone()
            } else {
                dir.join(file)
            };
            let rel = path
                .canonicalize()
                .ok()
                .and_then(|p| p.strip_prefix(root()).ok().map(Path::to_path_buf));
            match rel {
                None => broken.push(format!("{}: {target}", page.display())),
                Some(p) if !anchor.is_empty() => {
                    let linked = std::fs::read_to_string(root().join(&p)).unwrap_or_default();
                    let found = linked
                        .lines()
                        .filter(|l| l.starts_with('#'))
                        .any(|l| slug(l.trim_start_matches('#')) == anchor);
                    if !found {
                        broken.push(format!("{}: {target} (no such heading)", page.display()));
                    }
                }
                Some(_) => {}
            }
        }
    }
    assert!(broken.is_empty(), "links that do not resolve: {broken:#?}");
}

#[test]
fn nothing_points_outside_the_repository() {
    // The papers' sources are not in the repository: README, docs, the messages and the crate
    // docs point to docs/model.md instead. (docs/separation.md, docs/architecture.md and
    // src/separation/ are being rewritten elsewhere and are not checked here.)
    let mut files: Vec<PathBuf> = pages()
        .into_iter()
        .filter(|p| !p.ends_with("separation.md") && !p.ends_with("architecture.md"))
        .collect();
    for dir in ["src/cli", "src/report", "python/src", "python/plate_impact"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            files.push(e.unwrap().path());
        }
    }
    files.push(root().join("src/lib.rs"));
    for f in files.iter().filter(|f| f.is_file()) {
        let text = std::fs::read_to_string(f).unwrap();
        for bad in ["shared/paper", "shared/docs", "../shared"] {
            assert!(!text.contains(bad), "{} names {bad}", f.display());
        }
    }
    let cff = read("CITATION.cff");
    let version = env!("CARGO_PKG_VERSION");
    assert!(
        cff.contains(&format!("\nversion: {version}\n")),
        "CITATION.cff's version"
    );
    assert!(read("CHANGELOG.md").contains(&format!("## [{version}]")));
}
