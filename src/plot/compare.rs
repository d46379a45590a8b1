//! The comparison figure: map A in its class colours with B's class boundaries drawn over it in
//! a line style of their own (named in the legend by what tells B apart: "rigid", "trailing
//! edge"), and the cells whose class differs marked. Drawn from the two result documents and
//! their [`MapComparison`].

use super::annotate;
use super::frame::{self, esc, legend_row, Frame};
use super::map::{class_colour, class_rows, solve_note, MapOptions, GRID_LINE};
use super::palette::hex;
use super::PlotError;
use crate::sweep::compare::MapComparison;
use crate::sweep::result::SweepResult;
use crate::termination::Termination;
use std::fmt::Write as _;

/// The stroke of B's boundaries: dashed black over a white halo, wider than A's own.
const OVERLAY: &str = "stroke=\"#000000\" stroke-width=\"2.5\" stroke-dasharray=\"8,4\"";
const OVERLAY_HALO: &str = "stroke=\"#ffffff\" stroke-width=\"5\"";

/// The comparison of B against A as an SVG document.
pub fn compare_svg(
    a: &SweepResult,
    b: &SweepResult,
    cmp: &MapComparison,
    o: MapOptions,
) -> Result<String, PlotError> {
    let [la, lb] = &cmp.labels;
    let title = format!(
        "{la} map ({}) with the {lb} boundaries ({}) over it",
        a.name, b.name
    );
    let (svg, f) = frame::axes(a, &title)?;
    let mut layers = frame::cells(a, &f, |c| hex(class_colour(c.termination)));
    layers.push_str(&frame::boundaries(a, &f, false));
    layers.push_str(&differing(a, &f, cmp));
    layers.push_str(&overlay(b, &f, lb));
    if o.labels {
        layers.push_str(&annotate::region_labels(a, &f));
    }
    layers.push_str(&annotate::marks(a, &f));
    layers.push_str(&legend(a, &f, cmp));
    Ok(frame::finish(svg, &layers))
}

/// B's class boundaries on the grid, one path per pair of neighbouring classes of B (in the
/// fixed order of the classes), each with its pair as a hover title.
fn overlay(b: &SweepResult, f: &Frame, label: &str) -> String {
    let mut out = String::from("<g id=\"overlay\" fill=\"none\">\n");
    for (k, p) in Termination::ALL.iter().enumerate() {
        for q in &Termination::ALL[k + 1..] {
            let pair =
                |x: Termination, y: Termination| (x == *p && y == *q) || (x == *q && y == *p);
            let segs = frame::edges(b, f, |c, d| pair(c.termination, d.termination));
            if segs.is_empty() {
                continue;
            }
            let d = frame::segments_d(&segs);
            let _ = writeln!(
                out,
                "<path d=\"{d}\" {OVERLAY_HALO} pointer-events=\"none\"/><path class=\"overlay\" d=\"{d}\" {OVERLAY}><title>{}: {} | {}</title></path>",
                esc(label),
                p.words(),
                q.words()
            );
        }
    }
    out.push_str("</g>\n");
    out
}

/// A white-ringed black square at the centre of each cell whose class differs in B.
fn differing(a: &SweepResult, f: &Frame, cmp: &MapComparison) -> String {
    let mut out = String::from("<g id=\"differing\" pointer-events=\"none\">\n");
    for d in &cmp.differences {
        let [x, y, w, h] = f.cell(a, d.i, d.j);
        let s = (0.3 * w.min(h)).clamp(3.0, 10.0);
        let (cx, cy) = (x + 0.5 * w, y + 0.5 * h);
        let _ = writeln!(
            out,
            "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"#000000\" stroke=\"#ffffff\" stroke-width=\"1.5\"/>",
            cx - 0.5 * s,
            cy - 0.5 * s,
            s,
            s
        );
    }
    out.push_str("</g>\n");
    out
}

/// Legend: A's classes present, A's and B's boundaries, the differing cells and their count.
fn legend(a: &SweepResult, f: &Frame, cmp: &MapComparison) -> String {
    let [la, lb] = &cmp.labels;
    let x = f.right() + 40.0;
    let (rows, mut y) = class_rows(a, x, f.top() + 10.0);
    let mut out = format!("<g id=\"legend\">{rows}");
    y += 10.0;
    let mut row = |swatch: &str, words: String| {
        out.push_str(&legend_row(x, y, swatch, &words));
        y += 26.0;
    };
    row(GRID_LINE, format!("{la}: class boundary"));
    let line = format!("<path d=\"M0 8H22\" {OVERLAY_HALO}/><path d=\"M0 8H22\" {OVERLAY}/>");
    row(&line, format!("{lb}: class boundary"));
    let square = "<rect x=\"6\" y=\"3\" width=\"10\" height=\"10\" fill=\"#000000\" stroke=\"#ffffff\" stroke-width=\"1.5\"/><rect width=\"22\" height=\"16\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.7\"/>";
    row(
        square,
        format!("class differs ({} cells)", cmp.differences.len()),
    );
    if !a.spec.marks.is_empty() {
        row(annotate::MARK_SWATCH, "marked case".into());
    }
    out.push_str(&solve_note(a, x, y + 14.0));
    out.push_str("</g>\n");
    out
}
