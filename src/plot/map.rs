//! The class map, \[P\] Figure 2(a) for any two inputs: the termination class of every cell in
//! the Okabe-Ito colours, the boundaries between regions, and a legend with the count of every
//! class; and [`all_maps`], every map of a sweep in the order its files are written.

use super::field_map::field_map_svg;
use super::frame::{self, esc, legend_row, swatch, Frame};
use super::palette::hex;
use super::PlotError;
use crate::sweep::result::SweepResult;
use crate::termination::Termination;
use std::fmt::Write as _;

/// The colour of a class (the Okabe-Ito palette of `palette.rs`).
pub use super::palette::class_colour;

/// The class map as an SVG document.
pub fn regime_map_svg(r: &SweepResult) -> Result<String, PlotError> {
    let mut title = format!(
        "Regime map: termination class over {} and {}",
        r.axes[0].symbol(),
        r.axes[1].symbol()
    );
    if !r.spec.separation.is_trailing_edge() {
        title.push_str(", Brillouin-Villat separation");
    }
    let (svg, f) = frame::axes(r, &title)?;
    let mut layers = frame::cells(r, &f, |c| hex(class_colour(c.termination)));
    layers.push_str(&frame::boundaries(r, &f, false));
    layers.push_str(&legend(r, &f));
    Ok(frame::finish(svg, &layers))
}

/// Every map of a sweep: the class map, then each field map of `r.maps`, in that order.
pub fn all_maps(r: &SweepResult) -> Result<Vec<String>, PlotError> {
    let mut out = vec![regime_map_svg(r)?];
    for m in &r.maps {
        out.push(field_map_svg(r, m)?);
    }
    Ok(out)
}

/// Legend, in words, beside the plot: every class with its count (so that an absent class,
/// failed in particular, is visibly absent), the two kinds of boundary and the solve counts.
fn legend(r: &SweepResult, f: &Frame) -> String {
    let x = f.right() + 40.0;
    let mut y = f.top() + 10.0;
    let mut out = format!(
        "<g id=\"legend\"><text x=\"{x:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"15\">termination</text>\n"
    );
    y += 16.0;
    for t in Termination::ALL {
        let n = r.counts.get(&t).copied().unwrap_or(0);
        // The separation model's own class (issue 13) only where it occurs: the base model's
        // maps stay as they were.
        if t == Termination::RearReversal && n == 0 {
            continue;
        }
        out.push_str(&legend_row(
            x,
            y,
            &swatch(class_colour(t)),
            &format!("{} ({n})", t.words()),
        ));
        y += 26.0;
    }
    y += 10.0;
    if r.boundaries.is_some() {
        let line = "<path d=\"M0 8H22\" stroke=\"#000000\" stroke-width=\"2\"/>";
        out.push_str(&legend_row(x, y, line, "refined boundary"));
        y += 26.0;
    }
    let grid =
        "<path d=\"M0 8H22\" stroke=\"#000000\" stroke-opacity=\"0.55\" stroke-width=\"1\"/>";
    out.push_str(&legend_row(x, y, grid, "grid boundary"));
    y += 40.0;
    let s = &r.solves;
    let mut note = vec![format!(
        "{} x {} grid: {} solves",
        r.grid.x.len(),
        r.grid.y.len(),
        s.grid
    )];
    if let Some(d) = s.dense_equivalent {
        note.push(format!("refinement: {} solves", s.refine));
        note.push(format!("(dense grid: {d})"));
    }
    note.push("hover a cell for its values".into());
    for line in note {
        let _ = writeln!(
            out,
            "<text x=\"{x:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"12\">{}</text>",
            esc(&line)
        );
        y += 17.0;
    }
    out.push_str("</g>\n");
    out
}
