//! The figures as a designer reads them (issue 23): legends that list exactly the classes
//! present, a ratio-to-yield scale whose neutral centre is 1, colours that stay apart under
//! colour-vision deficiency, no reliance on SVG `paint-order`, and PNGs of the width asked for.

use plate_impact::plot::cvd::{difference, lab, Vision};
use plate_impact::plot::map::class_colour;
use plate_impact::plot::palette::SERIES_PALETTE;
use plate_impact::sweep::shipped::SHIPPED;
use plate_impact::Termination;
use std::path::Path;

mod common;
use common::{bin, stderr};

fn rgb(c: plotters::style::RGBColor) -> (u8, u8, u8) {
    (c.0, c.1, c.2)
}

#[test]
fn every_class_and_every_run_series_colour_stays_apart_under_colour_blindness() {
    // Threshold: CIEDE2000 >= 8 under simulated protanopia, deuteranopia and tritanopia (the
    // issue's acceptance; about 1 is a just-noticeable difference between large patches, and
    // regions and curves are told apart by colour alone). Every pair, not only the classes
    // that touch on some map: every class the program can produce, through `class_colour`.
    let classes: Vec<_> = Termination::ALL
        .iter()
        .map(|t| rgb(class_colour(*t)))
        .collect();
    let series: Vec<_> = SERIES_PALETTE.iter().map(|c| rgb(*c)).collect();
    for (what, set) in [("class", &classes), ("series", &series)] {
        for v in Vision::DEFICIENT {
            for (i, a) in set.iter().enumerate() {
                for b in &set[i + 1..] {
                    let d = difference(*a, *b, v);
                    assert!(d >= 8.0, "{what} {a:?} vs {b:?} under {v:?}: {d:.1}");
                }
            }
        }
    }
}

/// The SVG text of `path`.
fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap()
}

/// The class rows of a class map's legend: "words (count)" between the legend's heading and
/// its first line swatch.
fn legend_classes(svg: &str) -> Vec<String> {
    let legend = &svg[svg.find("<g id=\"legend\">").expect("a legend")..];
    let mut out = Vec::new();
    for row in legend.split("<g transform=").skip(1) {
        let text = row.split("font-size=\"13\">").nth(1).unwrap_or("");
        let text = text.split("</text>").next().unwrap_or("");
        if !row.contains("<rect") {
            break; // the boundary rows: lines, not swatches
        }
        out.push(text.to_string());
    }
    out
}

#[test]
fn shipped_maps_list_exactly_their_classes_and_have_no_paint_order() {
    let dir = tempfile::tempdir().unwrap();
    for s in SHIPPED {
        let out = bin()
            .args(["sweep", s.name, "-q", "--threads", "2", "--out-dir"])
            .arg(dir.path())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{}: {}", s.name, stderr(&out));
        let doc: serde_json::Value =
            serde_json::from_str(&read(&dir.path().join(format!("{}.json", s.name)))).unwrap();
        let want: Vec<String> = Termination::ALL
            .iter()
            .filter_map(|t| {
                let n = doc["counts"][t.name()].as_u64()?;
                (n > 0).then(|| format!("{} ({n})", t.words()))
            })
            .collect();
        let svg = read(&dir.path().join(format!("{}.svg", s.name)));
        assert_eq!(legend_classes(&svg), want, "{}", s.name);
    }
    for e in std::fs::read_dir(dir.path()).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "svg") {
            assert!(!read(&p).contains("paint-order"), "{}", p.display());
        }
    }
    yield_scale_is_neutral_at_1(&read(
        &dir.path().join("thickness-steel.stress_to_yield.svg"),
    ));
}

/// The colour-bar strip at the tick "1 = yield" of a stress_to_yield map is the lightest of the
/// bar (L* within 5 of the bar's largest: one of 128 strips of a scale whose lightness peaks
/// at its centre) and lighter than both ends.
fn yield_scale_is_neutral_at_1(svg: &str) {
    let bar = &svg[svg.find("<g id=\"colour-bar\">").unwrap()..];
    let bar = &bar[..bar.find("</g>").unwrap()];
    let attr = |s: &str, k: &str| -> f64 {
        let at = s.find(&format!(" {k}=\"")).unwrap() + k.len() + 3;
        s[at..].split('"').next().unwrap().parse().unwrap()
    };
    let mut strips: Vec<(f64, f64, f64)> = Vec::new(); // (top, height, L*)
    for r in bar
        .split("<rect")
        .skip(1)
        .filter(|r| r.contains("crispEdges"))
    {
        let fill = r.split("fill=\"#").nth(1).unwrap();
        let c = |k: usize| u8::from_str_radix(&fill[k..k + 2], 16).unwrap();
        let l = lab((c(0), c(2), c(4)), Vision::Normal)[0];
        strips.push((attr(r, "y"), attr(r, "height"), l));
    }
    let tick = bar
        .split("<text")
        .find(|t| t.contains(">1 = yield<"))
        .expect("the tick at 1");
    let y = attr(tick, "y") - 4.0; // the label sits 4 px below its tick
    let at = strips
        .iter()
        .find(|(top, h, _)| (*top..top + h).contains(&y))
        .unwrap()
        .2;
    let max = strips.iter().map(|s| s.2).fold(f64::MIN, f64::max);
    assert!(
        at >= max - 5.0,
        "L* at 1 = {at:.1}, the bar's largest {max:.1}"
    );
    assert!(at > strips[0].2 && at > strips[strips.len() - 1].2);
}

/// The width in a PNG's IHDR chunk, after checking the signature.
fn png_width(path: &Path) -> u32 {
    let b = std::fs::read(path).unwrap();
    assert_eq!(
        &b[..8],
        b"\x89PNG\r\n\x1a\n",
        "{}: PNG signature",
        path.display()
    );
    assert_eq!(&b[12..16], b"IHDR");
    u32::from_be_bytes([b[16], b[17], b[18], b[19]])
}

#[test]
fn pngs_are_pngs_of_the_width_asked_for() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let ok = |args: &[&str]| {
        let out = bin().current_dir(d).args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
    };
    ok(&[
        "sweep",
        "ci-small",
        "-q",
        "--out-dir",
        "m",
        "--format",
        "png",
        "--png-width",
        "800",
    ]);
    assert_eq!(png_width(&d.join("m/ci-small.png")), 800);
    ok(&["plot", "m/ci-small.json", "--labels", "--format", "png"]);
    assert_eq!(
        png_width(&d.join("m/ci-small.png")),
        2 * 1060,
        "default: twice the SVG"
    );
    ok(&[
        "run",
        "--plot",
        "r",
        "--format",
        "png",
        "--png-width",
        "900",
    ]);
    for f in ["motion", "force", "pressure", "energy"] {
        assert_eq!(png_width(&d.join(format!("r/{f}.png"))), 900, "{f}");
        assert!(!read(&d.join(format!("r/{f}.svg"))).contains("paint-order"));
    }
    // The paper's panel letters only when asked for.
    assert!(!read(&d.join("r/motion.svg")).contains("(b) Plate position"));
    ok(&["run", "--plot", "l", "--panel-letters"]);
    assert!(read(&d.join("l/motion.svg")).contains("(b) Plate position"));
    assert!(read(&d.join("l/force.svg")).contains("(c) Force per metre span"));
    assert!(read(&d.join("l/pressure.svg")).contains("(d) Pressure along the plate"));
    // A width out of range: exit 2, nothing written.
    let out = bin()
        .current_dir(d)
        .args([
            "run",
            "--plot",
            "bad",
            "--format",
            "png",
            "--png-width",
            "50",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--png-width = 50: must be in [200, 8000] pixels"));
    assert!(!d.join("bad").exists());
}
