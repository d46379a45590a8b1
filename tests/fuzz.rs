//! Issue 25: random mutations of every shipped sweep file, of a checkpoint and of a shard file.
//! Each mutated document is either accepted (and solved: a grid point of a sweep file, the
//! rest of a resumed checkpoint, the map of merged shards) or refused with an error that names
//! a field or a line; never a panic, never a hang (the whole run is timed), and never a file
//! written or changed on refusal. In-process, through the library the CLI calls, so that
//! thousands of mutations fit in CI's minute (a process per mutation would not).

use plate_impact::plot::map::figures;
use plate_impact::sweep::cancel::Cancel;
use plate_impact::sweep::driver::{self, Options, Quiet};
use plate_impact::sweep::{cell, shard, shipped, spec};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use std::cell::Cell as Counter;
use std::path::Path;
use std::time::{Duration, Instant};

/// Values a mutation writes in place of a token: edge numbers, wrong types, broken syntax.
const TOKENS: [&str; 24] = [
    "0",
    "-1",
    "1e300",
    "1e-300",
    "-0.0",
    "NaN",
    "1e999",
    "2",
    "12",
    "13",
    "0.5",
    "\"x\"",
    "true",
    "null",
    "[]",
    "{}",
    "\"failed\"",
    "\"\"",
    ",",
    "}",
    "{",
    "\"i\": 3",
    "9e-9",
    "1.0",
];

/// One edit of a text: replace a span with a token, delete a span, or duplicate one.
#[derive(Debug, Clone)]
struct Edit {
    kind: u8,
    at: usize,
    len: usize,
    token: usize,
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    prop::collection::vec(
        (0u8..4, any::<usize>(), 0usize..12, 0..TOKENS.len()).prop_map(|(kind, at, len, token)| {
            Edit {
                kind,
                at,
                len,
                token,
            }
        }),
        1..4,
    )
}

/// `text` with `edits` applied (at char boundaries; a number's digits are the likeliest
/// target of kind 3, which replaces the number around the position).
fn mutate(text: &str, edits: &[Edit]) -> String {
    let mut s = text.to_string();
    for e in edits {
        let chars: Vec<char> = s.chars().collect();
        if chars.is_empty() {
            break;
        }
        let at = e.at % chars.len();
        let end = (at + e.len).min(chars.len());
        let (head, tail): (String, String) =
            (chars[..at].iter().collect(), chars[end..].iter().collect());
        let span: String = chars[at..end].iter().collect();
        s = match e.kind {
            0 => format!("{head}{}{tail}", TOKENS[e.token]),
            1 => format!("{head}{tail}"),
            2 => format!("{head}{span}{span}{tail}"),
            _ => {
                // The number (or word) around `at`, replaced whole.
                let word = |c: &char| c.is_ascii_alphanumeric() || "+-.".contains(*c);
                let start = chars[..at]
                    .iter()
                    .rposition(|c| !word(c))
                    .map_or(0, |i| i + 1);
                let stop = chars[at..]
                    .iter()
                    .position(|c| !word(c))
                    .map_or(chars.len(), |i| at + i);
                let head: String = chars[..start].iter().collect();
                let tail: String = chars[stop..].iter().collect();
                format!("{head}{}{tail}", TOKENS[e.token])
            }
        };
    }
    s
}

/// Whether a refusal's message names a field, a line or the document's kind.
fn named(msg: &str) -> bool {
    [
        "field `",
        "line ",
        "malformed JSON",
        "not a sweep file",
        "not a shard file",
        "= ",
    ]
    .iter()
    .any(|n| msg.contains(n))
}

/// Files in `dir` with their bytes.
fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

/// A small rigid sweep (3 x 3 cells, each a few ms): the checkpoint and the shards.
const SMALL: &str = r#"{"name": "f", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
    "alpha_deg": {"from": 6.0, "to": 10.0, "count": 3}, "v_m_s": {"from": 2.0, "to": 6.0, "count": 3}}"#;

/// Mutations of each shipped sweep file: refused naming a field or line, or accepted and one
/// grid point solved (where its numerics are not a minutes-long convergence study).
fn sweep_files(per_file: u32) -> (u32, u32) {
    let (accepted, refused) = (Counter::new(0u32), Counter::new(0u32));
    for s in shipped::SHIPPED {
        let config = Config {
            cases: per_file,
            failure_persistence: None,
            ..Config::default()
        };
        TestRunner::new(config)
            .run(&edits(), |e| {
                let text = mutate(s.text, &e);
                match spec::parse(&text, "fuzz.json") {
                    Err(err) => {
                        let msg = err.to_string();
                        prop_assert!(named(&msg), "unnamed refusal: {msg}\n{text}");
                        refused.set(refused.get() + 1);
                    }
                    Ok(plan) => {
                        accepted.set(accepted.get() + 1);
                        let n = &plan.numerics;
                        let cheap = n.dt.is_none()
                            && n.t_max <= 3.0
                            && n.tolerance >= 1e-7
                            && plan.template.modes <= 7
                            && n.quadrature <= 256;
                        if cheap {
                            let p = &plan.grid.points()[0];
                            let c = cell::solve_cell(&plan, &plan.model(), p.x.1, p.y.1);
                            prop_assert!(c.t_end.is_finite() || c.failure.is_some());
                        }
                    }
                }
                Ok(())
            })
            .unwrap();
    }
    (accepted.get(), refused.get())
}

/// Mutations of a full checkpoint of [`SMALL`], resumed: accepted and completed into a map,
/// or refused naming the checkpoint's line, with the directory exactly as it was.
fn checkpoints(cases: u32) -> (u32, u32) {
    let plan = spec::parse(SMALL, "f.json").unwrap();
    let model = plan.model();
    let dir = tempfile::tempdir().unwrap();
    // A checkpoint of every cell, as the writer of an interrupted sweep leaves it.
    let options = Options {
        out_dir: dir.path().join("o"),
        ..Options::default()
    };
    std::fs::create_dir_all(&options.out_dir).unwrap();
    let ckpt = options.out_dir.join("f.partial.jsonl");
    {
        let mut w =
            plate_impact::sweep::checkpoint::CheckpointWriter::open(&ckpt, "f", &plan.file, None)
                .unwrap();
        for (i, p) in plan.grid.points().iter().enumerate() {
            w.append(i, &cell::solve_cell(&plan, &model, p.x.1, p.y.1))
                .unwrap();
        }
        w.finish().unwrap();
    }
    let original = std::fs::read_to_string(&ckpt).unwrap();
    let (accepted, refused) = (Counter::new(0u32), Counter::new(0u32));
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&edits(), |e| {
            let text = mutate(&original, &e);
            for f in std::fs::read_dir(&options.out_dir).unwrap() {
                std::fs::remove_file(f.unwrap().path()).unwrap();
            }
            std::fs::write(&ckpt, &text).unwrap();
            let before = snapshot(&options.out_dir);
            let resume = Options {
                resume: true,
                cancel: Cancel::new(),
                ..options.clone()
            };
            match driver::execute(&plan, &model, &resume, (figures, &Quiet)) {
                Ok(_) => accepted.set(accepted.get() + 1),
                Err(err) => {
                    let msg = err.to_string();
                    prop_assert!(msg.contains("f.partial.jsonl"), "unnamed: {msg}");
                    prop_assert!(named(&msg) || msg.contains("checkpoint"), "no line: {msg}");
                    prop_assert!(
                        snapshot(&options.out_dir) == before,
                        "files changed on refusal: {msg}"
                    );
                    refused.set(refused.get() + 1);
                }
            }
            Ok(())
        })
        .unwrap();
    (accepted.get(), refused.get())
}

/// Mutations of shard 1 of 2 of [`SMALL`]: merged into a map, or refused naming the shard,
/// nothing written.
fn shards(cases: u32) -> (u32, u32) {
    let plan = spec::parse(SMALL, "f.json").unwrap();
    let model = plan.model();
    let dir = tempfile::tempdir().unwrap();
    let mut texts = Vec::new();
    for k in [1, 2] {
        let options = Options {
            out_dir: dir.path().to_path_buf(),
            shard: Some(format!("{k}/2").parse().unwrap()),
            ..Options::default()
        };
        driver::execute(&plan, &model, &options, (figures, &Quiet)).unwrap();
        texts.push(
            std::fs::read_to_string(dir.path().join(format!("f.shard-{k}-of-2.json"))).unwrap(),
        );
    }
    let two = shard::read(&dir.path().join("f.shard-2-of-2.json")).unwrap();
    let one = dir.path().join("f.shard-1-of-2.json");
    let out = dir.path().join("m");
    let (accepted, refused) = (Counter::new(0u32), Counter::new(0u32));
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&edits(), |e| {
            std::fs::write(&one, mutate(&texts[0], &e)).unwrap();
            let merged = shard::read(&one)
                .map(|s| {
                    vec![
                        ("f.shard-1-of-2.json".to_string(), s),
                        ("f.shard-2-of-2.json".to_string(), two.clone()),
                    ]
                })
                .and_then(|v| shard::merge(&v));
            match merged {
                Ok(m) => {
                    let done =
                        driver::merge_map(m, &model, None, &out, (&Cancel::new(), figures, &Quiet));
                    prop_assert!(done.is_ok(), "{:?}", done.err());
                    accepted.set(accepted.get() + 1);
                }
                Err(err) => {
                    let msg = err.to_string();
                    prop_assert!(
                        msg.contains("f.shard-1-of-2.json") || msg.contains("shard"),
                        "unnamed: {msg}"
                    );
                    prop_assert!(
                        !out.exists() || snapshot(&out).iter().all(|(n, _)| n.starts_with("f.")),
                        "{msg}"
                    );
                    refused.set(refused.get() + 1);
                }
            }
            Ok(())
        })
        .unwrap();
    (accepted.get(), refused.get())
}

#[test]
fn mutated_sweep_files_checkpoints_and_shards_are_solved_or_refused_by_name() {
    let start = Instant::now();
    // 6 shipped files x 200, 500 checkpoints, 500 shards: 2,200 mutations (the issue asks
    // for at least 2,000 within 60 s in CI).
    let files = sweep_files(200);
    let ckpt = checkpoints(500);
    let sh = shards(500);
    let total = files.0 + files.1 + ckpt.0 + ckpt.1 + sh.0 + sh.1;
    let took = start.elapsed();
    eprintln!("fuzz: sweep files {files:?}, checkpoints {ckpt:?}, shards {sh:?} (accepted, refused): {total} in {took:?}");
    assert!(total >= 2000, "{total} mutations");
    // Each kind must exercise both outcomes, or the mutations test nothing.
    for (what, (a, r)) in [
        ("sweep files", files),
        ("checkpoints", ckpt),
        ("shards", sh),
    ] {
        assert!(a > 0 && r > 0, "{what}: {a} accepted, {r} refused");
    }
    // 60 s: the issue's bound for CI, on the loaded 2-core machine.
    assert!(took < Duration::from_secs(60), "took {took:?}");
}
