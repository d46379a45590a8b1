//! Regression tests for what a hostile user found: wrong answers with exit status 0, inputs
//! destroyed by an output, edited results drawn as if they were maps. Each test names the
//! command that once misbehaved.

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;
use common::{bin, stderr};

/// A rigid steel bottom, thickness x V, 2 x 2 (four rigid solves of about 10 ms).
const TH: &str = r#"{"name": "th", "plate": {"preset": "steel", "length_m": 2.4}, "modes": 2,
  "alpha_deg": 8.6, "u_m_s": 24.0,
  "axes": [{"name": "thickness_m", "from": 0.02, "to": 0.06, "count": 2},
           {"name": "v_m_s", "from": 2.0, "to": 8.0, "count": 2}]"#;

/// TH closed with `extra` fields (`, "expect": [...]`).
fn sweep_text(extra: &str) -> String {
    format!("{TH}{extra}}}")
}

/// Writes `text` as `dir/name`.
fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// `sweep FILE --out-dir OUT -q` and `extra`.
fn sweep(file: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut c = bin();
    c.arg("sweep").arg(file).arg("--out-dir").arg(out).arg("-q");
    c.args(extra).output().unwrap()
}

fn run(args: &[&std::ffi::OsStr]) -> Output {
    bin().args(args).output().unwrap()
}

#[test]
fn a_result_is_never_written_through_a_link_to_the_sweep_file() {
    // `sweep sl/src.json --out-dir sl` with sl/th.json -> src.json replaced the sweep file by
    // its own result (the write follows the link), exit 0.
    let dir = tempfile::tempdir().unwrap();
    let text = sweep_text("");
    let src = write(dir.path(), "src.json", &text);
    std::os::unix::fs::symlink("src.json", dir.path().join("th.json")).unwrap();
    let out = sweep(&src, dir.path(), &[]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("would overwrite the input file"),
        "{}",
        stderr(&out)
    );
    assert_eq!(std::fs::read_to_string(&src).unwrap(), text);
    assert!(
        !dir.path().join("th.svg").exists(),
        "half the outputs written"
    );
}

#[test]
fn plot_never_writes_an_svg_through_a_link_to_its_result() {
    // `plot r/th.json` with r/th.svg -> th.json wrote the class map over the result.
    let dir = tempfile::tempdir().unwrap();
    let src = write(dir.path(), "s.json", &sweep_text(""));
    let res = dir.path().join("r");
    let out = sweep(&src, &res, &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json = res.join("th.json");
    let before = std::fs::read(&json).unwrap();
    std::fs::remove_file(res.join("th.svg")).unwrap();
    std::os::unix::fs::symlink("th.json", res.join("th.svg")).unwrap();
    let out = run(&["plot".as_ref(), json.as_os_str()]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("th.svg: the output would overwrite the input file"));
    assert_eq!(std::fs::read(&json).unwrap(), before, "result overwritten");
}

/// `check` of TH (with `modes`) and these expectations: (status, stderr, stdout).
fn check(modes: usize, expect: &str) -> (Option<i32>, String, String) {
    let dir = tempfile::tempdir().unwrap();
    let text = sweep_text(expect).replace(r#""modes": 2"#, &format!(r#""modes": {modes}"#));
    let f = write(dir.path(), "s.json", &text);
    let out = run(&["check".as_ref(), f.as_os_str(), "-q".as_ref()]);
    let so = String::from_utf8_lossy(&out.stdout).into_owned();
    (out.status.code(), stderr(&out), so)
}

#[test]
fn an_expectation_at_a_run_the_model_refuses_is_refused_not_solved() {
    // `check` solved an expectation at h = 0.9 m on a 2.4 m plate (h > 0.2 L, which `run`
    // refuses) and reported its class: with the class it found, exit 0.
    let (code, err, out) = check(
        2,
        r#", "expect": [{"thickness_m": 0.9, "v_m_s": 4.0, "termination": "fully_wetted"}]"#,
    );
    assert_eq!(code, Some(2), "{err}{out}");
    assert!(
        err.contains("field `expect[0]` = h = 0.9 m, V = 4 m/s: is not a run the model takes")
            && err.contains("0.2 length_m"),
        "{err}"
    );
    // (A given numerics.dt once had a stability limit, checked at each bracket end too; since
    // issue 9 a fixed step is stable at any size, docs/numerics.md.)
}

/// TH swept with refinement into `dir/r`: the result's path and its JSON.
fn refined_result(dir: &Path) -> (PathBuf, serde_json::Value) {
    let src = write(dir, "s.json", &sweep_text(""));
    let res = dir.join("r");
    let out = sweep(&src, &res, &["--refine"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json = res.join("th.json");
    let v = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    (json, v)
}

/// An edit of a result document.
type Edit = fn(&mut serde_json::Value);

#[test]
fn plot_refuses_a_result_whose_boundaries_or_cells_were_edited() {
    // `plot` drew a boundary at V = 1e6 m/s, one from `failed`, one repeated, and cells whose
    // failure text, cavitation, stress_to_yield or t_end_s contradict their own values: exit 0.
    let dir = tempfile::tempdir().unwrap();
    let (json, v) = refined_result(dir.path());
    assert!(
        !v["boundaries"].as_array().unwrap().is_empty(),
        "no boundary to edit"
    );
    let svg = json.with_extension("svg");
    let before = std::fs::read(&svg).unwrap();
    let edits: [(&str, Edit); 8] = [
        ("boundaries[0]`: bracket [1000000, 2000000]", |v| {
            v["boundaries"][0]["bracket"] = serde_json::json!([1e6, 2e6]);
            v["boundaries"][0]["v_m_s"] = serde_json::json!(1.5e6);
        }),
        ("boundaries[0]`: at h = 0.5 m", |v| {
            v["boundaries"][0]["thickness_m"] = serde_json::json!(0.5)
        }),
        ("not a change of class", |v| {
            v["boundaries"][0]["lower"] = serde_json::json!("failed")
        }),
        ("boundaries[1]`: at", |v| {
            let b = v["boundaries"][0].clone();
            v["boundaries"].as_array_mut().unwrap().insert(0, b);
        }),
        (
            "cells[0].failure`",
            |v| {
                v["cells"][0]["failure"] =
                    serde_json::json!({"kind": "panic", "t": null, "c": null, "message": "x"})
            },
        ),
        ("cells[0].cavitation`", |v| {
            v["cells"][0]["min_pressure_kpa"] = serde_json::json!(-500.0)
        }),
        ("cells[0].t_end_s`", |v| {
            v["cells"][0]["t_end_s"] = serde_json::json!(1.0)
        }),
        ("cells[0].plate_mass_kg_m2`", |v| {
            v["cells"][0]["plate_mass_kg_m2"] = serde_json::json!(1.0)
        }),
    ];
    for (needle, edit) in edits {
        let mut e = v.clone();
        edit(&mut e);
        std::fs::write(&json, serde_json::to_string_pretty(&e).unwrap()).unwrap();
        let out = run(&["plot".as_ref(), json.as_os_str()]);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{needle}: {err}");
        assert!(err.contains(needle), "{needle}: {err}");
        assert_eq!(std::fs::read(&svg).unwrap(), before, "{needle}: drawn");
    }
    // The result as written is drawn.
    std::fs::write(&json, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let out = run(&["plot".as_ref(), json.as_os_str()]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
}

#[test]
fn a_yield_stress_no_material_has_is_refused() {
    // `run --yield-stress-pa 1e-300` printed a stress-to-yield ratio of 300 digits, exit 0;
    // the sweep file's plate.yield_stress_pa took it too.
    let out = bin()
        .args(["run", "--modes", "2", "--yield-stress-pa", "1e-300"])
        .output()
        .unwrap();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--yield-stress-pa = 1e-300: must be in [1000000, 100000000000]"),
        "{err}"
    );
    let dir = tempfile::tempdir().unwrap();
    let text = sweep_text("").replace(
        r#""length_m": 2.4}"#,
        r#""length_m": 2.4, "yield_stress_pa": 1.0}"#,
    );
    let f = write(dir.path(), "s.json", &text);
    let res = dir.path().join("r");
    let out = sweep(&f, &res, &[]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("field `plate.yield_stress_pa` = 1: must be in [1000000"),
        "{err}"
    );
    assert!(!res.join("th.json").exists());
}

#[test]
fn a_contour_level_is_labelled_as_written() {
    // `plot --field t_end --contour 1e-300` labelled the contour and its legend row with the
    // 300 digits of 1e-300.
    let dir = tempfile::tempdir().unwrap();
    let (json, _) = refined_result(dir.path());
    let out = run(&[
        "plot".as_ref(),
        json.as_os_str(),
        "--field".as_ref(),
        "t_end".as_ref(),
        "--contour".as_ref(),
        "1e-300,0.5".as_ref(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let svg = std::fs::read_to_string(json.with_extension("t_end.svg")).unwrap();
    assert!(svg.contains("contour at 1e-300"), "label not as written");
    assert!(svg.contains("contour at 0.5"));
    assert!(
        !svg.contains("0.00000000000"),
        "digits the value does not have"
    );
}

#[test]
fn a_failed_cell_is_drawn_without_a_value_on_a_field_map() {
    // With numerics.max_steps 100 (the least allowed) every run stops `failed` (they take
    // ~125-160 attempts), with the peak force of its first 100 attempts: the field map coloured those on viridis (setting the colour scale)
    // beside a legend saying "failed: no value".
    let dir = tempfile::tempdir().unwrap();
    let text = sweep_text(r#", "numerics": {"max_steps": 100}, "maps": ["peak_force_kn_per_m"]"#);
    let src = write(dir.path(), "s.json", &text);
    let res = dir.path().join("r");
    let out = sweep(&src, &res, &[]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(res.join("th.json")).unwrap()).unwrap();
    assert_eq!(
        v["counts"]["failed"], 4,
        "not every run failed: {}",
        v["counts"]
    );
    assert!(v["cells"][0]["peak_force_kn_per_m"].is_number());
    let svg = std::fs::read_to_string(res.join("th.peak_force_kn_per_m.svg")).unwrap();
    // Every cell rectangle (one per grid point, with its hover title) is the no-value grey.
    assert_eq!(svg.matches("><title>").count(), 4);
    assert_eq!(
        svg.matches("fill=\"#d9d9d9\"><title>").count(),
        4,
        "a failed cell in colour"
    );
}

#[test]
fn a_boundary_bracket_narrower_than_the_resolution_is_refused() {
    // `check` sampled [2, 2.0000000000000004] at nine equal points and reported FAIL (exit 1),
    // as if the model had no boundary there.
    let (code, err, out) = check(
        2,
        r#", "expect": [{"thickness_m": 0.04, "boundary": ["exit", "zero_angle"],
        "v_m_s_within": [2.0, 2.0000000000000004]}]"#,
    );
    assert_eq!(code, Some(2), "{err}{out}");
    assert!(
        err.contains(
            "field `expect[0].v_m_s_within` = [2, 2.0000000000000004]: must be an increasing pair"
        ) && err.contains("1e-9 of the larger end"),
        "{err}"
    );
    let (code, err, _) = check(
        2,
        r#", "expect": [{"thickness_m": 0.04, "boundary": ["exit", "zero_angle"], "v_m_s_within": [3.0, 1.0]}]"#,
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("must be an increasing pair"), "{err}");
}

#[test]
fn merge_refuses_a_shard_cell_that_contradicts_itself() {
    // A shard cell edited to `"cavitation": true` beside its own lowest pressure of a few kPa
    // was merged into the map and hatched on it, exit 0.
    let dir = tempfile::tempdir().unwrap();
    let src = write(dir.path(), "s.json", &sweep_text(""));
    let sh = dir.path().join("sh");
    for k in ["1/2", "2/2"] {
        let out = sweep(&src, &sh, &["--shard", k]);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    }
    let two = sh.join("th.shard-2-of-2.json");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&two).unwrap()).unwrap();
    let cell = &mut v["cells"][0];
    assert_eq!(cell["i"], 1);
    let cav = cell["cavitation"]
        .as_bool()
        .expect("a rigid run knows its cavitation");
    cell["cavitation"] = serde_json::json!(!cav);
    // Resealed, as by someone who recomputes the digest (issue 25): the consistency check
    // still refuses it.
    let sealed: plate_impact::sweep::checkpoint::Sealed =
        serde_json::from_value(cell.clone()).unwrap();
    let sealed = plate_impact::sweep::checkpoint::Sealed::new(sealed.indexed);
    *cell = serde_json::to_value(&sealed).unwrap();
    std::fs::write(&two, serde_json::to_string(&v).unwrap()).unwrap();
    let res = dir.path().join("r");
    let out = run(&[
        "merge".as_ref(),
        sh.join("th.shard-1-of-2.json").as_os_str(),
        two.as_os_str(),
        "--out-dir".as_ref(),
        res.as_os_str(),
    ]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("th.shard-2-of-2.json: line 1: cell 1: field `cavitation` contradicts"),
        "{err}"
    );
    assert!(!res.join("th.json").exists());
}

#[test]
fn a_shard_or_a_sweep_file_given_to_plot_and_a_result_given_to_check_are_named() {
    // `plot shard.json` said "unknown field `i`", `plot sweep.json` "written by an earlier
    // version of plate-impact", `check result.json` "field `format_version`: unknown field".
    let dir = tempfile::tempdir().unwrap();
    let src = write(dir.path(), "s.json", &sweep_text(""));
    let sh = dir.path().join("sh");
    let out = sweep(&src, &sh, &["--shard", "1/2"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let (json, _) = refined_result(dir.path());
    let shard = sh.join("th.shard-1-of-2.json");
    for (cmd, file, needle) in [
        (
            "plot",
            &shard,
            "a shard file, not a sweep result: merge the shards first",
        ),
        ("plot", &src, "a sweep file, not a sweep result: run it"),
        (
            "check",
            &json,
            "a result of plate-impact (a map or a shard), not a sweep file",
        ),
        (
            "check",
            &shard,
            "a result of plate-impact (a map or a shard), not a sweep file",
        ),
    ] {
        let out = run(&[cmd.as_ref(), file.as_os_str()]);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{cmd}: {err}");
        assert!(err.contains(needle), "{cmd}: {err}");
    }
}

/// The run summary printed a tiny input in full: `run --v-m-s 1e-300` wrote V as 300 digits
/// (the JSON was right). Inputs print as error messages do (`error::show`): exponent form
/// outside [1e-4, 1e16), as written inside.
#[test]
fn a_tiny_input_prints_in_exponent_form_in_the_summary() {
    let out = bin()
        .args([
            "run", "--modes", "2", "--v-m-s", "1e-300", "--t-max", "0.05",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text.lines().nth(1).unwrap_or_default();
    assert!(
        line.contains("V = 1e-300 m/s") && line.len() < 200,
        "{line}"
    );
    assert!(
        text.lines()
            .next()
            .unwrap_or_default()
            .contains("D = 2.86e6 N m"),
        "{text}"
    );
}

/// `run --u-m-s 1e-6` printed gamma = 206886574074074.093750 (21 digits, the last five beyond a
/// double's), c_dot(0) = 53309786.64718, the energy terms as 154967405802880.8750 and t_end as 0.00000 L/U: the groups
/// now print in exponent form outside [1e-4, 1e6), and every figure to its earned digits
/// relative to itself or the run's duration (src/report/digits.rs), so none is a long string
/// of digits or a zero standing for a time.
#[test]
fn a_huge_group_and_a_tiny_duration_print_their_digits_in_the_summary() {
    let out = bin()
        .args(["run", "--modes", "2", "--u-m-s", "1e-6"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("gamma = 2.06887e14"), "{text}");
    assert!(text.contains("c_dot(0) = 5.33098e7"), "{text}");
    // The impact takes 0.054 s, 2.25e-8 of L/U = 2.4e6 s.
    assert!(text.contains("t_end = 2.251e-8 L/U (0.05402 s)"), "{text}");
    for word in text.split_whitespace() {
        let digits = word.chars().filter(char::is_ascii_digit).count();
        assert!(digits <= 12, "{word} in\n{text}");
    }
}
