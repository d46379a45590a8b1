//! The class map, \[P\] Figure 2(a) for any two inputs: the termination class of every cell in
//! the Okabe-Ito colours, the boundaries between regions, a legend with the count of every
//! class present, optional region labels and the sweep file's marks; and [`all_maps`], every
//! map of a sweep in the order its files are written.

use super::annotate;
use super::field_map::field_map_svg;
use super::frame::{self, esc, legend_row, swatch, Frame};
use super::palette::hex;
use super::PlotError;
use crate::sweep::result::SweepResult;
use crate::termination::Termination;
use std::fmt::Write as _;

/// The colour of a class (the Okabe-Ito palette of `palette.rs`).
pub use super::palette::class_colour;

/// What a class map shows besides its cells, boundaries and legend.
#[derive(Debug, Clone, Copy, Default)]
pub struct MapOptions {
    /// Each region labelled with its class, at its largest cell-distance from other classes.
    pub labels: bool,
}

/// The class map as an SVG document.
pub fn regime_map_svg(r: &SweepResult) -> Result<String, PlotError> {
    regime_map_with(r, MapOptions::default())
}

/// The class map as an SVG document, with the options.
pub fn regime_map_with(r: &SweepResult, o: MapOptions) -> Result<String, PlotError> {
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
    if o.labels {
        layers.push_str(&annotate::region_labels(r, &f));
    }
    layers.push_str(&annotate::marks(r, &f));
    layers.push_str(&legend(r, &f));
    Ok(frame::finish(svg, &layers))
}

/// Every map of a sweep: the class map, then each field map of `r.maps`, in that order.
/// [`all_maps`] with its error as text: the driver's `DrawMaps` (`sweep::driver`).
pub fn figures(r: &SweepResult) -> Result<Vec<String>, String> {
    all_maps(r).map_err(|e| e.to_string())
}

pub fn all_maps(r: &SweepResult) -> Result<Vec<String>, PlotError> {
    let mut out = vec![regime_map_svg(r)?];
    for m in &r.maps {
        out.push(field_map_svg(r, m)?);
    }
    Ok(out)
}

/// The classes a legend lists: those with cells, in the fixed order of [`Termination::ALL`]
/// (`failed`, last, whenever a cell failed).
pub fn present_classes(r: &SweepResult) -> Vec<Termination> {
    Termination::ALL
        .into_iter()
        .filter(|t| r.counts.get(t).copied().unwrap_or(0) > 0)
        .collect()
}

/// The rows of the classes present, each with its colour and count, from (x, y); returns them
/// and the height below them.
pub(super) fn class_rows(r: &SweepResult, x: f64, mut y: f64) -> (String, f64) {
    let mut out = format!(
        "<text x=\"{x:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"15\">termination class</text>\n"
    );
    y += 16.0;
    for t in present_classes(r) {
        let n = r.counts.get(&t).copied().unwrap_or(0);
        out.push_str(&legend_row(
            x,
            y,
            &swatch(class_colour(t)),
            &format!("{} ({n})", t.words()),
        ));
        y += 26.0;
    }
    (out, y)
}

/// The swatch of a grid boundary on a class map: thin, black at 55 %.
pub(super) const GRID_LINE: &str =
    "<path d=\"M0 8H22\" stroke=\"#000000\" stroke-opacity=\"0.55\" stroke-width=\"1\"/>";

/// Legend, in words, beside the plot: the classes present with their counts, the kinds of
/// boundary and mark, and the solve counts.
fn legend(r: &SweepResult, f: &Frame) -> String {
    let x = f.right() + 40.0;
    let (rows, mut y) = class_rows(r, x, f.top() + 10.0);
    let mut out = format!("<g id=\"legend\">{rows}");
    y += 10.0;
    if r.boundaries.is_some() {
        let line = "<path d=\"M0 8H22\" stroke=\"#000000\" stroke-width=\"2\"/>";
        out.push_str(&legend_row(x, y, line, "refined boundary"));
        y += 26.0;
    }
    out.push_str(&legend_row(x, y, GRID_LINE, "grid boundary"));
    y += 26.0;
    if !r.spec.marks.is_empty() {
        out.push_str(&legend_row(x, y, annotate::MARK_SWATCH, "marked case"));
        y += 26.0;
    }
    y += 14.0;
    out.push_str(&solve_note(r, x, y));
    out.push_str("</g>\n");
    out
}

/// The grid size and solve counts, and the hint to hover, in small type from (x, y).
pub(super) fn solve_note(r: &SweepResult, x: f64, mut y: f64) -> String {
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
    let mut out = String::new();
    for line in note {
        let _ = writeln!(
            out,
            "<text x=\"{x:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"12\">{}</text>",
            esc(&line)
        );
        y += 17.0;
    }
    out
}
