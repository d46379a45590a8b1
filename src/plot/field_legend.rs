//! The side panel of a field map: the colour bar (the field named above it in the units the
//! figures show, round values marked, the ends of a diverging scale named) and the legend below
//! it, one row for every line style, hatch and mark the map uses, with its meaning.

use super::annotate::MARK_SWATCH;
use super::field_map::{is_failed, CLIPPED, NO_VALUE, OFF_SCALE, UNCONVERGED};
use super::frame::{esc, legend_row, sig, swatch, tick_text, Frame};
use super::palette::hex;
use super::scale::Scale;
use crate::error::show;
use crate::sweep::fields::{Field, MapSpec};
use crate::sweep::result::SweepResult;
use std::fmt::Write as _;

const BAR: (f64, f64) = (22.0, 300.0);
/// A dashed contour at a level of the sweep file's.
const CONTOUR: &str = "stroke=\"#000000\" stroke-width=\"2\" stroke-dasharray=\"7,4\"";
/// The contour where a ratio reaches its limit (stress = yield): solid and thick.
const LIMIT: &str = "stroke=\"#000000\" stroke-width=\"3.5\"";

/// The contour levels of a map: the sweep file's, and for the ratio to yield always 1.
pub(super) struct Levels {
    levels: Vec<f64>,
    limit: Option<f64>,
}

impl Levels {
    pub fn of(spec: &MapSpec) -> Self {
        let limit = (spec.field == Field::StressToYield).then_some(1.0);
        let mut levels = spec.contours.clone();
        if let Some(l) = limit {
            // The file's own contour at 1 is the limit's: drawn once, in the limit's style.
            levels.retain(|v| (v - l).abs() > 1e-12);
        }
        Self { levels, limit }
    }

    /// Each level with its stroke.
    pub fn styled(&self) -> Vec<(f64, &'static str)> {
        let limit = self.limit.map(|l| (l, LIMIT));
        limit
            .into_iter()
            .chain(self.levels.iter().map(|l| (*l, CONTOUR)))
            .collect()
    }
}

/// The factor to the unit shown and the words of a field (its flexural rigidity in kN m).
fn shown(field: Field) -> (f64, &'static str) {
    match field {
        Field::PlateRigidityNM => (1e-3, "flexural rigidity D (kN m)"),
        f => (1.0, f.words()),
    }
}

/// The colour bar beside the plot: the scale from its lowest value (bottom) to its highest,
/// round values marked, the field named above it.
pub(super) fn colour_bar(f: &Frame, scale: &Scale, field: Field) -> String {
    let (x, top) = (f.right() + 40.0, f.top() + 24.0);
    let (w, h) = BAR;
    let (factor, words) = shown(field);
    let mut out = format!("<g id=\"colour-bar\"><text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"14\">{}</text>\n", x - 16.0, top - 10.0, esc(words));
    let strips = 128;
    for k in 0..strips {
        let t = (k as f64 + 0.5) / strips as f64;
        let y = top + h * (1.0 - (k + 1) as f64 / strips as f64);
        let _ = writeln!(out, "<rect x=\"{x:.1}\" y=\"{y:.2}\" width=\"{w}\" height=\"{:.2}\" fill=\"{}\" shape-rendering=\"crispEdges\"/>", h / strips as f64 + 0.3, hex(scale.colour(t)));
    }
    let _ = writeln!(out, "<rect x=\"{x:.1}\" y=\"{top:.1}\" width=\"{w}\" height=\"{h}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.8\"/>");
    let text = |out: &mut String, y: f64, s: &str| {
        let _ = writeln!(
            out,
            "<text x=\"{x:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"12\">{}</text>",
            esc(s)
        );
    };
    if let Some(fl) = scale.floor {
        text(
            &mut out,
            top + h + 16.0,
            &format!("<= {}: cavitation", sig(fl, 5)),
        );
    }
    if scale.centre.is_some() {
        text(&mut out, top + h + 16.0, "blue: below yield; red: yielding");
    }
    let ticks = scale.ticks();
    let step = if ticks.len() > 1 {
        ticks[1] - ticks[0]
    } else {
        scale.hi - scale.lo
    };
    for v in ticks {
        let Some(t) = scale.t(v) else { continue };
        let y = top + h * (1.0 - t);
        let mut label = match scale.log {
            true => sig(v * factor, 2),
            false => tick_text(v * factor, step * factor),
        };
        if scale.centre.is_some_and(|c| (v - c).abs() < 1e-9) {
            label = "1 = yield".into();
        }
        let _ = writeln!(out, "<path d=\"M{:.1} {y:.2}H{:.1}\" stroke=\"#000000\"/><text x=\"{:.1}\" y=\"{:.2}\" font-family=\"sans-serif\" font-size=\"12\">{}</text>", x + w, x + w + 5.0, x + w + 8.0, y + 4.0, esc(&label));
    }
    out.push_str("</g>\n");
    out
}

/// The legend below the colour bar: a row for each kind of cell, hatch, line and mark the map
/// shows (only those it shows), with its meaning.
pub(super) fn legend(
    r: &SweepResult,
    f: &Frame,
    spec: &MapSpec,
    values: &[f64],
    scale: &Scale,
    levels: &Levels,
) -> String {
    let x = f.right() + 40.0;
    let mut y = f.top() + 24.0 + BAR.1 + 34.0;
    let mut out = String::from("<g id=\"legend\">\n");
    for (swatch, words) in cell_rows(r, spec, values, scale)
        .into_iter()
        .chain(line_rows(r, levels))
    {
        out.push_str(&legend_row(x, y, &swatch, &words));
        y += 22.0;
    }
    out.push_str("</g>\n");
    out
}

/// The legend's rows of the kinds of cell: failed, not converged, clipped, off a log scale,
/// cavitating (each only when the map has one).
fn cell_rows(
    r: &SweepResult,
    spec: &MapSpec,
    values: &[f64],
    scale: &Scale,
) -> Vec<(String, String)> {
    let mut rows: Vec<(String, String)> = Vec::new();
    let mut row = |swatch: &str, words: String| rows.push((swatch.to_string(), words));
    let failed = r.cells.iter().filter(|c| is_failed(c)).count();
    if failed > 0 {
        let cross = "<path d=\"M4 3L18 13M4 13L18 3\" stroke=\"#000000\" stroke-width=\"1.2\"/>";
        row(
            &format!("{}{cross}", swatch(NO_VALUE)),
            format!("failed: no value ({failed})"),
        );
    }
    let field = spec.field;
    let unconverged = r
        .cells
        .iter()
        .filter(|c| !field.converged(c) && !is_failed(c))
        .count();
    if unconverged > 0 {
        row(
            &swatch(UNCONVERGED),
            format!("not converged ({unconverged}): end spike"),
        );
        row("", "of or near a wetting jump".into());
    }
    if let Some(top) = scale.clip {
        let n = values.iter().filter(|v| **v > top).count();
        let most = values
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(f64::MIN, f64::max);
        row(CLIPPED, format!("outlier ({n}), up to {}:", sig(most, 4)));
        row("", "above the scale, in its top colour".into());
    }
    if spec.log && values.iter().any(|v| v.is_finite() && *v <= 0.0) {
        row(&swatch(OFF_SCALE), "<= 0: off the log scale".into());
    }
    let cav = r
        .cells
        .iter()
        .filter(|c| c.cavitation == Some(true))
        .count();
    if cav > 0 {
        let hatch = "<rect width=\"22\" height=\"16\" fill=\"url(#cavitation)\" stroke=\"#000000\" stroke-width=\"0.7\"/>";
        row(hatch, format!("cavitation ({cav} cells):"));
        row(
            "",
            format!("p_amb + p_min < {} kPa", r.criteria.vapour_pressure_kpa),
        );
    }
    rows
}

/// The legend's rows of the lines and marks: class boundaries, contours, the sweep's marks.
fn line_rows(r: &SweepResult, levels: &Levels) -> Vec<(String, String)> {
    let halo = |w: f64, style: &str| {
        format!("<path d=\"M0 8H22\" stroke=\"#ffffff\" stroke-width=\"{w}\"/><path d=\"M0 8H22\" {style}/>")
    };
    let mut rows = vec![(
        halo(2.5, "stroke=\"#000000\" stroke-width=\"1\""),
        "class boundary (grid)".to_string(),
    )];
    if r.boundaries.is_some() {
        rows.push((
            halo(4.5, "stroke=\"#000000\" stroke-width=\"2\""),
            "class boundary (refined)".into(),
        ));
    }
    for (level, style) in levels.styled() {
        let words = match style {
            LIMIT => "stress = yield, contour at 1".to_string(),
            _ => format!("contour at {}", show(level)),
        };
        rows.push((halo(5.0, style), words));
    }
    if !r.spec.marks.is_empty() {
        rows.push((MARK_SWATCH.to_string(), "marked case".into()));
    }
    rows
}
