//! Design maps (issue 10): a thickness x V sweep against single runs, the paper case's
//! cavitation, every map SVG (hover titles, colour bar), the CSV against the JSON, the class
//! palette under colour-vision deficiency, and a non-(alpha, V) pair through resume, shards,
//! merge, refinement and `check`.

use plate_impact::plot::cvd::{difference, Vision};
use plate_impact::plot::palette::CLASS_PALETTE;
use serde_json::Value;
use std::path::Path;

mod common;
use common::{bin, run_ok, stderr};

/// A steel float bottom, L = 2.4 m, thickness x V at alpha = 8.6 deg, U = 24 m/s.
fn thickness_sweep(name: &str, modes: usize, extra: &str) -> String {
    format!(
        r#"{{"name": "{name}", "plate": {{"preset": "steel", "length_m": 2.4}}, "modes": {modes},
  "alpha_deg": 8.6, "u_m_s": 24.0,
  "axes": [{{"name": "thickness_m", "from": 0.01, "to": 0.06, "count": 3}},
           {{"name": "v_m_s", "from": 1.0, "to": 9.0, "count": 5}}]{extra}}}"#
    )
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

fn json(path: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

/// Bit-for-bit equality of two JSON numbers (or both null).
fn same(a: &Value, b: &Value) -> bool {
    match (a.as_f64(), b.as_f64()) {
        (Some(x), Some(y)) => x.to_bits() == y.to_bits(),
        _ => a == b,
    }
}

#[test]
fn a_thickness_sweep_s_cells_equal_single_runs_with_d_from_e_nu_and_h() {
    // Issue 10 acceptance: the same plate through `run` (D from E, nu and h there too) gives
    // the same class, t_end, peak force and stress: identical numbers, not close ones.
    let dir = tempfile::tempdir().unwrap();
    let f = write(dir.path(), "in.json", &thickness_sweep("t", 7, ""));
    run_ok(&["sweep", &f], dir.path());
    let map = json(&dir.path().join("t.json"));
    let cells = map["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 15);
    let out = dir.path().join("run.json");
    for c in cells.iter().step_by(2) {
        let (h, v) = (c["thickness_m"].to_string(), c["v_m_s"].to_string());
        let args = [
            "run",
            "--material",
            "steel",
            "--length-m",
            "2.4",
            "--thickness-m",
            &h,
        ];
        let r = bin()
            .args(args)
            .args([
                "--v-m-s",
                &v,
                "--alpha-deg",
                "8.6",
                "--u-m-s",
                "24",
                "--json",
            ])
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
        let run = json(&out);
        assert_eq!(c["termination"], run["termination"], "h = {h}, V = {v}");
        for k in [
            "t_end",
            "t_end_s",
            "peak_force_kn_per_m",
            "min_pressure_kpa",
            "max_bending_stress_mpa",
            "stress_to_yield",
            "cavitation",
        ] {
            assert!(
                same(&c[k], &run[k]),
                "{k} at h = {h}, V = {v}: {} vs {}",
                c[k],
                run[k]
            );
        }
        let d = &run["case"]["plate"]["rigidity_n_m"];
        assert!(same(&c["plate_rigidity_n_m"], d), "D at h = {h}");
        // D = E h^3 / (12 (1 - nu^2)) with steel's E = 210 GPa, nu = 0.3 (to round-off).
        let hh = c["thickness_m"].as_f64().unwrap();
        let want = 210e9 * hh.powi(3) / (12.0 * (1.0 - 0.09));
        assert!((d.as_f64().unwrap() / want - 1.0).abs() < 1e-14);
        assert!(same(&c["plate_mass_kg_m2"], &Value::from(7850.0 * hh)));
    }
    // The resolved plate: the material and the fixed inputs at the top, no single `plate`.
    assert!(map.get("plate").is_none());
    assert_eq!(map["material"]["youngs_modulus_pa"], 210e9);
    assert_eq!(map["fixed"]["length_m"], 2.4);
    assert_eq!(map["axes"], serde_json::json!(["thickness_m", "v_m_s"]));
}

#[test]
fn the_paper_case_cavitates_and_its_rigid_run_is_reported() {
    // model.md 4.2: the elastic plate's pressure falls far lower than the rigid plate's; over
    // the whole run the elastic minimum is -127.8 kPa (dt = 5.9e-4), below -(101.325 - 2.34)
    // = -98.985 kPa, the rigid one -68.2 kPa. Bounds of +-10 kPa leave room for the converged
    // numerics of issue 9 and still decide the flag.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("p.json");
    let r = bin()
        .args(["run", "--compare-rigid", "--json"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let text = String::from_utf8_lossy(&r.stdout);
    assert!(text.contains("cavitation: yes"), "{text}");
    let v = json(&out);
    assert_eq!(v["cavitation"], true);
    let p = v["min_pressure_kpa"].as_f64().unwrap();
    assert!((p + 127.8).abs() < 10.0, "{p}");
    assert_eq!(v["criteria"]["ambient_pressure_kpa"], 101.325);
    assert_eq!(v["criteria"]["vapour_pressure_kpa"], 2.34);
    let rigid = &v["rigid_comparison"];
    assert_eq!(rigid["termination"], "fully_wetted");
    assert_eq!(rigid["cavitation"], false);
    let pr = rigid["min_pressure_kpa"].as_f64().unwrap();
    assert!((pr + 68.2).abs() < 10.0, "{pr}");
    // The paper's plate has no yield stress, so no ratio; with one, the ratio is the stress
    // over it: 160.4 MPa / 320 MPa = 0.50 (the stress to +-5 MPa, as above).
    assert!(v.get("stress_to_yield").is_none());
    let r = bin()
        .args(["run", "--yield-stress-pa", "320e6", "--json"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0));
    let v = json(&out);
    let ratio = v["stress_to_yield"].as_f64().unwrap();
    let stress = v["max_bending_stress_mpa"].as_f64().unwrap();
    assert!((ratio - stress / 320.0).abs() < 1e-12 && (stress - 160.4).abs() < 5.0);
}

/// The `<title>` elements of an SVG, after checking that it parses.
fn titles(svg: &str) -> usize {
    let doc = roxmltree::Document::parse(svg).expect("the SVG parses");
    doc.descendants()
        .filter(|n| n.has_tag_name("title"))
        .count()
}

fn has_id(svg: &str, id: &str) -> bool {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let found = doc.descendants().find(|n| n.attribute("id") == Some(id));
    found.is_some_and(|g| g.descendants().any(|n| n.has_tag_name("rect")))
}

#[test]
fn every_map_svg_parses_with_one_title_per_cell_and_a_colour_bar() {
    let dir = tempfile::tempdir().unwrap();
    let maps = r#", "maps": ["termination", "peak_force_kn_per_m",
        {"field": "stress_to_yield", "contours": [1.0]}, "min_pressure_kpa",
        {"field": "t_end", "log": true, "contours": [0.3]}, "plate_mass_kg_m2"]"#;
    let f = write(dir.path(), "in.json", &thickness_sweep("m", 7, maps));
    let said = run_ok(&["sweep", &f], dir.path());
    let fields = [
        "peak_force_kn_per_m",
        "stress_to_yield",
        "min_pressure_kpa",
        "t_end",
        "plate_mass_kg_m2",
    ];
    let class = std::fs::read_to_string(dir.path().join("m.svg")).unwrap();
    assert_eq!(titles(&class), 15);
    assert!(has_id(&class, "legend") && class.contains("fully wetted ("));
    let mut before = vec![class];
    for field in fields {
        let name = format!("m.{field}.svg");
        assert!(said.contains(&name), "{said}");
        let svg = std::fs::read_to_string(dir.path().join(&name)).unwrap();
        assert_eq!(titles(&svg), 15, "{name}");
        assert!(has_id(&svg, "colour-bar"), "{name} has no colour bar");
        assert!(svg.contains("cavitation ("), "{name}: no cavitation legend");
        before.push(svg);
    }
    // Hover text names the inputs, the class and the values.
    assert!(before[0].contains("<title>h = 0.01 m, V = 1 m/s\n"));
    assert!(
        before[2].contains("contour at 1<"),
        "the contour is in the legend"
    );
    // `plot` redraws every map from the JSON alone, byte for byte.
    for n in std::iter::once("m.svg".to_string()).chain(fields.map(|f| format!("m.{f}.svg"))) {
        std::fs::remove_file(dir.path().join(n)).unwrap();
    }
    let r = bin()
        .arg("plot")
        .arg(dir.path().join("m.json"))
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let again = std::fs::read_to_string(dir.path().join("m.svg")).unwrap();
    assert!(again == before[0], "class map redrawn differently");
    for (k, field) in fields.iter().enumerate() {
        let svg = std::fs::read_to_string(dir.path().join(format!("m.{field}.svg"))).unwrap();
        assert!(svg == before[k + 1], "{field} redrawn differently");
    }
    // One map with other options; bad options are exit 2 and write nothing.
    let jp = dir.path().join("m.json");
    let r = bin()
        .arg("plot")
        .arg(&jp)
        .args([
            "--field",
            "max_bending_stress_mpa",
            "--log",
            "--contour",
            "100,200",
        ])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0), "{}", stderr(&r));
    let svg = std::fs::read_to_string(dir.path().join("m.max_bending_stress_mpa.svg")).unwrap();
    assert_eq!(titles(&svg), 15);
    assert!(svg.contains("(log scale)"));
    for (args, needle) in [
        (vec!["--field", "stress"], "--field"),
        (vec!["--field", "min_pressure_kpa", "--log"], "log"),
        (vec!["--log"], "--log"),
        (vec!["--field", "t_end", "--contour", "x"], "--contour"),
    ] {
        let r = bin().arg("plot").arg(&jp).args(&args).output().unwrap();
        assert_eq!(r.status.code(), Some(2), "{args:?}");
        assert!(stderr(&r).contains(needle), "{args:?}: {}", stderr(&r));
    }
}

#[test]
fn the_csv_round_trips_to_the_json_cells() {
    let dir = tempfile::tempdir().unwrap();
    // A step bound of 300 fails the longer runs: failed cells (empty fields, a reason with
    // spaces and punctuation) sit beside finished ones.
    let extra = r#", "numerics": {"max_steps": 300}"#;
    let f = write(dir.path(), "in.json", &thickness_sweep("c", 7, extra));
    run_ok(&["sweep", &f], dir.path());
    let map = json(&dir.path().join("c.json"));
    let cells = map["cells"].as_array().unwrap();
    let mut rd = csv::Reader::from_path(dir.path().join("c.csv")).unwrap();
    let header: Vec<String> = rd.headers().unwrap().iter().map(String::from).collect();
    let rows: Vec<csv::StringRecord> = rd.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), cells.len());
    let mut failed = 0;
    for (row, cell) in rows.iter().zip(cells) {
        // The cell with its failure record flat, as the CSV's `failure_*` columns.
        let mut obj = cell.as_object().unwrap().clone();
        if let Some(Value::Object(f)) = obj.remove("failure") {
            for (k, v) in f {
                obj.insert(format!("failure_{k}"), v);
            }
        }
        // Every field of the cell is a column, and every column a field of the cell.
        let flat = |k: &&String| !k.starts_with("failure_");
        let mut keys: Vec<&String> = obj.keys().filter(flat).collect();
        keys.sort();
        let mut cols: Vec<&String> = header.iter().filter(flat).collect();
        cols.sort();
        assert_eq!(keys, cols);
        for (k, text) in header.iter().zip(row.iter()) {
            let want = obj.get(k).cloned().unwrap_or(Value::Null);
            let got = match (want.is_string(), text) {
                (_, "") => Value::Null,
                (true, t) => Value::from(t),
                (false, t) => serde_json::from_str(t).unwrap(),
            };
            assert!(same(&got, &want), "{k}: {text:?} vs {want}");
        }
        failed += usize::from(cell["termination"] == "failed");
    }
    assert!(
        failed > 0 && failed < cells.len(),
        "no mix of failed and finished cells"
    );
}

#[test]
fn the_class_palette_stays_apart_under_colour_blindness() {
    // Threshold: CIEDE2000 >= 10 for every pair of the eight class colours (seven classes and
    // the one issue 13 adds) under simulated protanopia, deuteranopia and tritanopia. About 1
    // is a just-noticeable difference between large patches side by side; map cells are small
    // and regions are told apart by colour alone, so we ask for "distinct colours" (> 10 in
    // the usual reading of the scale). The Okabe-Ito set meets it with its worst pair at 10.9
    // (orange and reddish purple, tritanopia); the old palette failed at 1.4 (issue 10).
    let rgb = |c: plotters::style::RGBColor| (c.0, c.1, c.2);
    let mut worst = f64::INFINITY;
    for v in Vision::DEFICIENT.into_iter().chain([Vision::Normal]) {
        for (i, a) in CLASS_PALETTE.iter().enumerate() {
            for b in &CLASS_PALETTE[i + 1..] {
                let d = difference(rgb(*a), rgb(*b), v);
                assert!(d >= 10.0, "{a:?} vs {b:?} under {v:?}: Delta E00 = {d:.1}");
                worst = worst.min(d);
            }
        }
    }
    assert!(
        worst < 11.0,
        "{worst}: the test no longer sees the closest pair"
    );
    // The pair the issue reported, fully wetted #5687C4 and wetting jump #966EBE.
    let old = difference((0x56, 0x87, 0xC4), (0x96, 0x6E, 0xBE), Vision::Deuteranopia);
    assert!((old - 1.4).abs() < 0.05, "{old}");
}
