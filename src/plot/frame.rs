//! The frame every map shares: the title block and the axes of the two inputs with their
//! ticks (drawn by plotters), the pixel mapping of the plane, and the layers written as SVG
//! text over them: one rectangle per cell carrying a `<title>` with its inputs, class and
//! values (a browser shows it on hover), the class boundaries on the grid and refined.

use super::palette::hex;
use super::PlotError;
use crate::sweep::cell::Cell;
use crate::sweep::input::Input;
use crate::sweep::result::{Boundary, SweepResult};
use crate::termination::Termination;
use plotters::prelude::*;
use plotters::style::RGBColor;
use std::fmt::Write as _;

/// Size of every map, pixels.
pub(super) const SIZE: (u32, u32) = (1060, 700);
/// Width of the part with the plot; the rest holds the legend or the colour bar.
pub(super) const PLOT_W: u32 = 770;
const GREY: RGBColor = RGBColor(90, 90, 90);

/// The plot's rectangle in pixels and the data range it shows (cell edges).
#[derive(Debug, Clone, Copy)]
pub(super) struct Frame {
    left: f64,
    right: f64,
    top: f64,
    bottom: f64,
    x: (f64, f64),
    y: (f64, f64),
}

impl Frame {
    pub fn px(&self, x: f64) -> f64 {
        self.left + (x - self.x.0) / (self.x.1 - self.x.0) * (self.right - self.left)
    }

    pub fn py(&self, y: f64) -> f64 {
        self.bottom - (y - self.y.0) / (self.y.1 - self.y.0) * (self.bottom - self.top)
    }

    /// The plot's left edge.
    pub fn left(&self) -> f64 {
        self.left
    }

    /// The plot's right edge, where the side panel starts.
    pub fn right(&self) -> f64 {
        self.right
    }

    pub fn top(&self) -> f64 {
        self.top
    }

    /// The rectangle of cell (i, j): x, y, width, height in pixels.
    pub fn cell(&self, r: &SweepResult, i: usize, j: usize) -> [f64; 4] {
        let (hx, hy) = half_cell(r);
        let (xv, yv) = (r.grid.x.values[i], r.grid.y.values[j]);
        let (x0, x1) = (self.px(xv - hx), self.px(xv + hx));
        let (y0, y1) = (self.py(yv + hy), self.py(yv - hy));
        [x0, y0, x1 - x0, y1 - y0]
    }
}

/// Half a grid spacing along x and y.
pub(super) fn half_cell(r: &SweepResult) -> (f64, f64) {
    (0.5 * r.grid.x.spacing(), 0.5 * r.grid.y.spacing())
}

/// Text for SVG: `&`, `<`, `>` and `"` escaped.
pub(super) fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

pub(super) use super::units::{sig, tick_text};

/// Tick labels of an axis spanning `span` (plotters puts about 8 ticks on it), in the unit
/// shown (`factor` from SI, [`super::units::axis`]).
fn tick_label(span: f64, factor: f64) -> impl Fn(&f64) -> String {
    move |v: &f64| tick_text(*v * factor, span * factor / 8.0)
}

/// The plate and the fixed inputs in one line: "steel plate (E = 210 GPa, ...), L = 2.4 m,
/// U = 24 m/s, alpha = 8.6 deg; elastic, 7 modes".
pub(super) fn case_line(r: &SweepResult) -> String {
    let mut parts = vec![match (&r.plate, &r.material) {
        (Some(p), _) => format!(
            "{} plate (L = {} m, {})",
            r.plate_name,
            p.length_m,
            super::units::describe(Input::ThicknessM, p.thickness_m)
        ),
        (None, Some(m)) => format!("{} plate (nu = {})", r.plate_name, m.poisson_ratio),
        (None, None) => format!("{} plate", r.plate_name),
    }];
    let order = [
        Input::LengthM,
        Input::ThicknessM,
        Input::DensityKgM3,
        Input::RigidityNM,
        Input::YoungsModulusPa,
        Input::UMS,
        Input::AlphaDeg,
        Input::VMS,
        Input::V0,
        Input::DampingRatio,
    ];
    for input in order {
        if let Some(v) = r.fixed.get(input.name()) {
            parts.push(super::units::describe(input, *v));
        }
    }
    format!("{}, {}", parts.join(", "), r.kind())
}

/// Draws the title block and the axes; returns the SVG so far and the frame of the plot.
pub(super) fn axes(r: &SweepResult, title: &str) -> Result<(String, Frame), PlotError> {
    let mut svg = String::new();
    let frame = draw_axes(r, title, &mut svg).map_err(PlotError::map)?;
    Ok((svg, frame))
}

fn draw_axes(
    r: &SweepResult,
    title: &str,
    svg: &mut String,
) -> Result<Frame, Box<dyn std::error::Error>> {
    let root = SVGBackend::with_string(svg, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let body = root.titled(title, ("sans-serif", 21))?;
    let body = body.titled(&case_line(r), ("sans-serif", 14).into_font().color(&GREY))?;
    let (plot, _) = body.split_horizontally(PLOT_W);
    let (hx, hy) = half_cell(r);
    let (xs, ys) = (&r.grid.x.values, &r.grid.y.values);
    let x = (xs[0] - hx, xs[xs.len() - 1] + hx);
    let y = (ys[0] - hy, ys[ys.len() - 1] + hy);
    let mut chart = ChartBuilder::on(&plot)
        .margin(12)
        .x_label_area_size(54)
        .y_label_area_size(78)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    let ((kx, tx), (ky, ty)) = (super::units::axis(r.axes[0]), super::units::axis(r.axes[1]));
    let (fx, fy) = (tick_label(x.1 - x.0, kx), tick_label(y.1 - y.0, ky));
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(tx)
        .y_desc(ty)
        .axis_desc_style(("sans-serif", 18))
        .label_style(("sans-serif", 15))
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .draw()?;
    let (l, b) = chart.backend_coord(&(x.0, y.0));
    let (rt, t) = chart.backend_coord(&(x.1, y.1));
    root.present()?;
    Ok(Frame {
        left: l as f64,
        right: rt as f64,
        top: t as f64,
        bottom: b as f64,
        x,
        y,
    })
}

/// Inserts SVG text before the closing tag of a finished drawing.
pub(super) fn finish(mut svg: String, layers: &str) -> String {
    let at = svg.rfind("</svg>").unwrap_or(svg.len());
    svg.insert_str(at, layers);
    svg
}

/// The hover text of a cell: its inputs, class and values, to 4 significant digits.
pub(super) fn hover(r: &SweepResult, c: &Cell) -> String {
    let mut lines = vec![c.at.describe(), c.termination.words().to_string()];
    if let Some(f) = &c.failure {
        lines.push(format!("failure: {}", f.message));
    }
    lines.push(format!(
        "t_end = {} L/U ({} s)",
        sig(c.t_end, 4),
        sig(c.t_end_s, 4)
    ));
    let spike = match (c.peak_force_converged, c.termination) {
        (false, Termination::WettingJump) => " (end spike, not converged)",
        (false, Termination::Failed) | (true, _) => "",
        (false, _) => " (end spike near a jump, not converged)",
    };
    lines.push(format!(
        "peak force {} kN/m{spike}",
        sig(c.peak_force_kn_per_m, 4)
    ));
    let cav = match c.cavitation {
        Some(true) => format!(
            " (cavitation: below {} kPa absolute)",
            r.criteria.vapour_pressure_kpa
        ),
        _ => String::new(),
    };
    lines.push(format!(
        "lowest pressure {} kPa gauge{spike}{cav}",
        sig(c.min_pressure_kpa, 4)
    ));
    let ratio = c
        .stress_to_yield
        .map(|s| format!(" ({} of yield)", sig(s, 3)))
        .unwrap_or_default();
    // A rigid plate (2 modes) does not bend: its stress is none, not 0 MPa.
    lines.push(match r.modes {
        2 => "largest bending stress: none (a rigid plate does not bend)".to_string(),
        _ => format!(
            "largest bending stress {} MPa{ratio}",
            sig(c.max_bending_stress_mpa, 4)
        ),
    });
    if let (Some(d), Some(m)) = (c.plate_rigidity_n_m, c.plate_mass_kg_m2) {
        lines.push(format!(
            "D = {} kN m, mass {} kg/m2",
            sig(d / 1e3, 4),
            sig(m, 4)
        ));
    }
    lines.join("\n")
}

/// One rectangle per cell, filled by `fill`, with its hover text.
pub(super) fn cells(r: &SweepResult, f: &Frame, fill: impl Fn(&Cell) -> String) -> String {
    let mut out = String::from("<g id=\"cells\" shape-rendering=\"crispEdges\" stroke=\"none\">\n");
    for i in 0..r.grid.x.len() {
        for j in 0..r.grid.y.len() {
            let c = r.cell(i, j);
            let [x, y, w, h] = f.cell(r, i, j);
            // Half a pixel over the next cell: crisp edges rounded apart once left a white
            // seam between two columns in a rasterised map.
            let (w, h) = (w + 0.5, h + 0.5);
            let _ = writeln!(
                out,
                "<rect x=\"{x:.2}\" y=\"{y:.2}\" width=\"{w:.2}\" height=\"{h:.2}\" fill=\"{}\"><title>{}</title></rect>",
                fill(c),
                esc(&hover(r, c))
            );
        }
    }
    out.push_str("</g>\n");
    out
}

/// A path through `segments` (pairs of pixel points), as SVG `d`.
pub(super) fn segments_d(segments: &[[(f64, f64); 2]]) -> String {
    let mut d = String::new();
    for [a, b] in segments {
        let _ = write!(d, "M{:.2} {:.2}L{:.2} {:.2}", a.0, a.1, b.0, b.1);
    }
    d
}

/// The edges between neighbouring cells that `differ`, in pixels.
pub(super) fn edges(
    r: &SweepResult,
    f: &Frame,
    differ: impl Fn(&Cell, &Cell) -> bool,
) -> Vec<[(f64, f64); 2]> {
    let (nx, ny) = (r.grid.x.len(), r.grid.y.len());
    let mut out = Vec::new();
    for i in 0..nx {
        for j in 0..ny {
            let [x, y, w, h] = f.cell(r, i, j);
            if j + 1 < ny && differ(r.cell(i, j), r.cell(i, j + 1)) {
                out.push([(x, y), (x + w, y)]);
            }
            if i + 1 < nx && differ(r.cell(i, j), r.cell(i + 1, j)) {
                out.push([(x + w, y), (x + w, y + h)]);
            }
        }
    }
    out
}

/// Class boundaries: grid edges between cells of different class (thin), and the refined
/// boundaries (thick, with their points). With `halo`, each line is drawn over a white one,
/// to stand out on a heatmap.
pub(super) fn boundaries(r: &SweepResult, f: &Frame, halo: bool) -> String {
    let grid = segments_d(&edges(r, f, |a, b| a.termination != b.termination));
    let mut out = String::from("<g id=\"boundaries\" fill=\"none\" pointer-events=\"none\">\n");
    if halo {
        let _ = writeln!(
            out,
            "<path d=\"{grid}\" stroke=\"#ffffff\" stroke-width=\"2.5\"/>"
        );
        let _ = writeln!(
            out,
            "<path d=\"{grid}\" stroke=\"#000000\" stroke-width=\"1\"/>"
        );
    } else {
        let _ = writeln!(
            out,
            "<path d=\"{grid}\" stroke=\"#000000\" stroke-opacity=\"0.55\" stroke-width=\"1\"/>"
        );
    }
    for pts in r
        .boundaries
        .as_deref()
        .map(|b| refined_lines(b, r.grid.x.spacing()))
        .unwrap_or_default()
    {
        let d: Vec<String> = pts
            .iter()
            .map(|(x, y)| format!("{:.2} {:.2}", f.px(*x), f.py(*y)))
            .collect();
        let d = format!("M{}", d.join("L"));
        if halo {
            let _ = writeln!(
                out,
                "<path d=\"{d}\" stroke=\"#ffffff\" stroke-width=\"4.5\"/>"
            );
        }
        let _ = writeln!(
            out,
            "<path d=\"{d}\" stroke=\"#000000\" stroke-width=\"2\"/>"
        );
        for (x, y) in &pts {
            let _ = writeln!(
                out,
                "<circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"2\" fill=\"#000000\"/>",
                f.px(*x),
                f.py(*y)
            );
        }
    }
    out.push_str("</g>\n");
    out
}

/// Refined boundaries as lines: points joined across neighbouring x (no further apart than 1.5
/// grid spacings `dx`), per pair of classes (and per rank, where the same pair changes more
/// than once at one x).
fn refined_lines(bs: &[Boundary], dx: f64) -> Vec<Vec<(f64, f64)>> {
    type Key = (Termination, Termination, usize);
    let mut lines: Vec<(Key, Vec<(f64, f64)>)> = Vec::new();
    let mut i = 0;
    while i < bs.len() {
        let x = bs[i].at.x.1;
        let mut seen: Vec<(Termination, Termination)> = Vec::new();
        // The boundaries of one x carry that grid value itself: identity, not closeness.
        while i < bs.len() && bs[i].at.x.1.to_bits() == x.to_bits() {
            let b = &bs[i];
            let rank = seen.iter().filter(|s| **s == (b.lower, b.upper)).count();
            seen.push((b.lower, b.upper));
            let key = (b.lower, b.upper, rank);
            let near = |pts: &Vec<(f64, f64)>| pts.last().is_some_and(|p| (x - p.0) <= 1.5 * dx);
            match lines.iter_mut().find(|(k, pts)| *k == key && near(pts)) {
                Some((_, pts)) => pts.push((x, b.at.y.1)),
                None => lines.push((key, vec![(x, b.at.y.1)])),
            }
            i += 1;
        }
    }
    lines.into_iter().map(|(_, p)| p).collect()
}

/// A legend row: a swatch (SVG text drawn in the 22 x 16 box at (x, y)) and its words.
pub(super) fn legend_row(x: f64, y: f64, swatch: &str, words: &str) -> String {
    format!(
        "<g transform=\"translate({x:.1},{y:.1})\">{swatch}<text x=\"30\" y=\"12\" font-family=\"sans-serif\" font-size=\"13\">{}</text></g>\n",
        esc(words)
    )
}

/// A filled legend swatch of colour `c`, outlined.
pub(super) fn swatch(c: RGBColor) -> String {
    format!(
        "<rect width=\"22\" height=\"16\" fill=\"{}\" stroke=\"#000000\" stroke-width=\"0.7\"/>",
        hex(c)
    )
}
