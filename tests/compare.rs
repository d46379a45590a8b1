//! `plate-impact compare` (issue 23): exit 0 on equal maps, 1 on maps whose classes differ, 2
//! on maps of other grids (nothing written then); its figure holds one overlay path per
//! boundary (pair of neighbouring classes) of B, has no `paint-order`, and its PNG is a PNG of
//! the width asked for.

use std::collections::BTreeSet;
use std::path::Path;

mod common;
use common::{bin, run_ok, stderr, stdout};

/// A small sweep of the paper's plate over alpha x V: `modes` 2 (rigid) or 7 (elastic), `count`
/// values of V.
fn sweep_file(dir: &Path, name: &str, modes: usize, count: usize) -> String {
    let text = format!(
        r#"{{"name": "{name}", "plate": "paper-steel", "u_m_s": 24.0, "modes": {modes},
        "alpha_deg": {{"from": 3.0, "to": 15.0, "count": 7}},
        "v_m_s": {{"from": 0.5, "to": 9.5, "count": {count}}},
        "marks": [{{"alpha_deg": 8.6, "v_m_s": 6.0, "label": "[P] case"}}]}}"#
    );
    let path = dir.join(format!("{name}.json"));
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// The maps: rigid and elastic on one grid, and a rigid one on another grid.
fn maps(dir: &Path) -> [String; 3] {
    let spec = dir.join("spec");
    std::fs::create_dir_all(&spec).unwrap();
    let out = dir.join("out");
    for (name, modes, count) in [("rigid", 2, 10), ("elastic", 7, 10), ("other", 2, 7)] {
        run_ok(
            &["sweep", &sweep_file(&spec, name, modes, count), "-q"],
            &out,
        );
    }
    ["rigid", "elastic", "other"].map(|n| out.join(format!("{n}.json")).display().to_string())
}

/// The unordered pairs of classes that meet across a grid edge in the map at `path`.
fn neighbouring_pairs(path: &str) -> BTreeSet<(String, String)> {
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let ny = v["v_m_s"].as_array().unwrap().len();
    let class: Vec<String> = v["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["termination"].as_str().unwrap().to_string())
        .collect();
    let nx = class.len() / ny;
    let mut out = BTreeSet::new();
    let mut add = |a: &String, b: &String| {
        if a != b {
            out.insert(if a < b {
                (a.clone(), b.clone())
            } else {
                (b.clone(), a.clone())
            });
        }
    };
    for i in 0..nx {
        for j in 0..ny {
            if j + 1 < ny {
                add(&class[i * ny + j], &class[i * ny + j + 1]);
            }
            if i + 1 < nx {
                add(&class[i * ny + j], &class[(i + 1) * ny + j]);
            }
        }
    }
    out
}

#[test]
fn compare_exits_0_1_2_and_draws_one_overlay_path_per_boundary_of_b() {
    let dir = tempfile::tempdir().unwrap();
    let [rigid, elastic, other] = maps(dir.path());
    // Equal: exit 0, no cell differs.
    let out = bin().args(["compare", &rigid, &rigid]).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stdout(&out).contains("70 of 70 cells of the same class; 0 differ"),
        "{}",
        stdout(&out)
    );
    // Different: exit 1, the figure written, the summary per pair adding up.
    let svg = dir.path().join("cmp.svg");
    let out = bin()
        .args(["compare", &elastic, &rigid, "--svg"])
        .arg(&svg)
        .args(["--labels", "--format", "png", "--png-width", "640"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let text = stdout(&out);
    let total: usize = text
        .lines()
        .find_map(|l| l.split("; ").nth(1)?.strip_suffix(" differ")?.parse().ok())
        .expect("the count of differing cells");
    assert!(total > 0, "{text}");
    let per_pair: usize = text
        .lines()
        .filter(|l| l.contains(" (A) -> "))
        .map(|l| {
            l.rsplit(": ")
                .next()
                .unwrap()
                .trim_end_matches(" cells")
                .parse::<usize>()
                .unwrap()
        })
        .sum();
    assert_eq!(per_pair, total, "{text}");
    assert!(
        text.contains("A: elastic (elastic, 7 modes); B: rigid (rigid)"),
        "{text}"
    );
    let doc = std::fs::read_to_string(&svg).unwrap();
    roxmltree::Document::parse(&doc).expect("valid XML");
    let overlay = doc.matches("class=\"overlay\"").count();
    assert_eq!(
        overlay,
        neighbouring_pairs(&rigid).len(),
        "one path per boundary of B"
    );
    assert!(
        doc.contains("rigid: class boundary"),
        "B's line style named in the legend"
    );
    assert!(doc.contains("[P] case"), "the sweep file's mark");
    assert!(!doc.contains("paint-order"));
    assert_eq!(png_width(&svg.with_extension("png")), 640);
    // Not comparable: exit 2, and no figure written.
    let none = dir.path().join("none.svg");
    let out = bin()
        .args(["compare", &rigid, &other, "--svg"])
        .arg(&none)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("not comparable: axis v_m_s: A has 10 values, B 7"),
        "{}",
        stderr(&out)
    );
    assert!(!none.exists());
}

/// The width in the IHDR chunk of a PNG, after checking the signature.
pub fn png_width(path: &Path) -> u32 {
    let b = std::fs::read(path).unwrap();
    assert_eq!(&b[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&b[12..16], b"IHDR");
    u32::from_be_bytes([b[16], b[17], b[18], b[19]])
}

#[test]
fn a_mark_off_the_grid_or_off_the_axes_is_refused_naming_field_value_and_range() {
    let dir = tempfile::tempdir().unwrap();
    let base = r#""name": "m", "plate": "paper-steel", "u_m_s": 24.0, "modes": 2,
        "alpha_deg": {"from": 3.0, "to": 15.0, "count": 3}, "v_m_s": {"from": 0.5, "to": 9.5, "count": 3}"#;
    let cases = [
        (
            r#"[{"alpha_deg": 8.6, "v_m_s": 12.0, "label": "x"}]"#,
            "field `marks[0].v_m_s` = 12: must be in [0.5, 9.5], the grid's range",
        ),
        (
            r#"[{"alpha_deg": 8.6, "thickness_m": 0.01, "label": "x"}]"#,
            "field `marks[0].thickness_m` = 0.01: is not an axis of this sweep",
        ),
        (
            r#"[{"alpha_deg": 8.6, "label": "x"}]"#,
            "field `marks[0].v_m_s` = missing",
        ),
        (
            r#"[{"alpha_deg": 8.6, "v_m_s": 6.0, "label": ""}]"#,
            "field `marks[0].label` = \"\": must be 1 to 40 characters",
        ),
    ];
    for (marks, want) in cases {
        let path = dir.path().join("m.json");
        std::fs::write(&path, format!("{{{base}, \"marks\": {marks}}}")).unwrap();
        let out_dir = dir.path().join("out");
        let out = bin()
            .arg("sweep")
            .arg(&path)
            .arg("--out-dir")
            .arg(&out_dir)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{marks}");
        assert!(stderr(&out).contains(want), "{marks}: {}", stderr(&out));
        assert!(!out_dir.join("m.json").exists(), "nothing written");
    }
}
