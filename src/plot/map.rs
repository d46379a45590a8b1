//! The regime map of [P] Figure 2(a): termination class over (alpha, V), with the boundaries
//! between regions, drawn from a [`SweepResult`] alone.

use super::PlotError;
use crate::sweep::result::{Boundary, SweepResult};
use crate::termination::Termination;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

type Area<'b> = DrawingArea<SVGBackend<'b>, Shift>;
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
type Drawn = Result<(), Box<dyn std::error::Error>>;

/// One colour per class (colour-blind-safe palette; failed cells black).
pub fn class_colour(t: Termination) -> RGBColor {
    match t {
        Termination::FullyWetted => RGBColor(86, 135, 196),
        Termination::ZeroAngle => RGBColor(235, 160, 80),
        Termination::Exit => RGBColor(110, 180, 110),
        Termination::ContactReversal => RGBColor(200, 70, 80),
        Termination::WettingJump => RGBColor(150, 110, 190),
        Termination::TimeLimit => RGBColor(180, 180, 180),
        Termination::Failed => RGBColor(20, 20, 20),
    }
}

fn spacing(v: &[f64]) -> f64 {
    if v.len() > 1 {
        (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64
    } else {
        1.0
    }
}

/// The map as an SVG document.
pub fn regime_map_svg(r: &SweepResult) -> Result<String, PlotError> {
    let mut svg = String::new();
    draw(r, &mut svg).map_err(PlotError::map)?;
    Ok(svg)
}

/// Half a cell in alpha and in V.
fn half_cell(r: &SweepResult) -> (f64, f64) {
    (0.5 * spacing(&r.alpha_deg), 0.5 * spacing(&r.v_m_s))
}

fn draw(r: &SweepResult, svg: &mut String) -> Drawn {
    let (w, h) = (1000u32, 700u32);
    let root = SVGBackend::with_string(svg, (w, h)).into_drawing_area();
    root.fill(&WHITE)?;
    let (plot_area, legend_area) = root.split_horizontally(790);
    let (na, nv) = (r.alpha_deg.len(), r.v_m_s.len());
    let (ha, hv) = half_cell(r);
    let x0 = r.alpha_deg[0] - ha;
    let x1 = r.alpha_deg[na - 1] + ha;
    let y0 = r.v_m_s[0] - hv;
    let y1 = r.v_m_s[nv - 1] + hv;
    let p = &r.plate;
    let title = format!(
        "Regime map: {} plate (L = {} m, h = {} m), U = {} m/s, {}",
        r.plate_name,
        p.length_m,
        p.thickness_m,
        r.u_m_s,
        r.kind()
    );
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(&title, ("sans-serif", 19))
        .margin(12)
        .x_label_area_size(50)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("initial angle of attack α (deg)")
        .y_desc("initial descent speed V (m/s)")
        .axis_desc_style(("sans-serif", 16))
        .label_style(("sans-serif", 13))
        .draw()?;
    cells(&mut chart, r)?;
    grid_edges(&mut chart, r)?;
    if let Some(bs) = &r.boundaries {
        refined(&mut chart, bs, spacing(&r.alpha_deg))?;
    }
    legend(&legend_area, r)?;
    root.present()?;
    Ok(())
}

/// One rectangle per cell in the colour of its class.
fn cells(chart: &mut Chart<'_, '_>, r: &SweepResult) -> Drawn {
    let (ha, hv) = half_cell(r);
    chart.draw_series(r.cells.iter().map(|c| {
        Rectangle::new(
            [
                (c.alpha_deg - ha, c.v_m_s - hv),
                (c.alpha_deg + ha, c.v_m_s + hv),
            ],
            class_colour(c.termination).filled(),
        )
    }))?;
    Ok(())
}

/// Region boundaries on the grid: the edges between neighbouring cells of different class.
fn grid_edges(chart: &mut Chart<'_, '_>, r: &SweepResult) -> Drawn {
    let (na, nv) = (r.alpha_deg.len(), r.v_m_s.len());
    let (ha, hv) = half_cell(r);
    let mut edges = Vec::new();
    for i in 0..na {
        for j in 0..nv {
            let c = r.cell(i, j);
            if j + 1 < nv && r.cell(i, j + 1).termination != c.termination {
                let y = c.v_m_s + hv;
                edges.push(vec![(c.alpha_deg - ha, y), (c.alpha_deg + ha, y)]);
            }
            if i + 1 < na && r.cell(i + 1, j).termination != c.termination {
                let x = c.alpha_deg + ha;
                edges.push(vec![(x, c.v_m_s - hv), (x, c.v_m_s + hv)]);
            }
        }
    }
    let edge_style = BLACK.mix(0.55).stroke_width(1);
    for e in edges {
        chart.draw_series(std::iter::once(PathElement::new(e, edge_style)))?;
    }
    Ok(())
}

/// Refined boundaries: points joined across neighbouring alphas (no further apart than 1.5
/// grid spacings `da`), per pair of classes (and per rank, where the same pair changes more
/// than once at one alpha).
fn refined(chart: &mut Chart<'_, '_>, bs: &[Boundary], da: f64) -> Drawn {
    type Key = (Termination, Termination, usize);
    let mut lines: Vec<(Key, Vec<(f64, f64)>)> = Vec::new();
    let mut i = 0;
    while i < bs.len() {
        let a = bs[i].alpha_deg;
        let mut seen: Vec<(Termination, Termination)> = Vec::new();
        // The boundaries of one alpha carry that grid value itself: identity, not closeness.
        while i < bs.len() && bs[i].alpha_deg.to_bits() == a.to_bits() {
            let b = &bs[i];
            let rank = seen.iter().filter(|s| **s == (b.lower, b.upper)).count();
            seen.push((b.lower, b.upper));
            let key = (b.lower, b.upper, rank);
            match lines
                .iter_mut()
                .find(|(kk, pts)| *kk == key && pts.last().is_some_and(|p| (a - p.0) <= 1.5 * da))
            {
                Some((_, pts)) => pts.push((a, b.v_m_s)),
                None => lines.push((key, vec![(a, b.v_m_s)])),
            }
            i += 1;
        }
    }
    for (_, pts) in &lines {
        chart.draw_series(std::iter::once(PathElement::new(
            pts.clone(),
            BLACK.stroke_width(2),
        )))?;
        chart.draw_series(pts.iter().map(|p| Circle::new(*p, 2, BLACK.filled())))?;
    }
    Ok(())
}

/// Legend, in words, beside the plot: every class, with its count (so that an absent class,
/// failed in particular, is visibly absent), the two kinds of boundary and the solve counts.
fn legend(area: &Area<'_>, r: &SweepResult) -> Drawn {
    let present: Vec<Termination> = Termination::ALL.to_vec();
    let font = ("sans-serif", 15).into_font();
    area.draw(&Text::new("termination", (10, 70), font.clone()))?;
    for (k, t) in present.iter().enumerate() {
        let y = 100 + 28 * k as i32;
        area.draw(&Rectangle::new(
            [(10, y), (32, y + 18)],
            class_colour(*t).filled(),
        ))?;
        area.draw(&Rectangle::new(
            [(10, y), (32, y + 18)],
            BLACK.stroke_width(1),
        ))?;
        let n = r.counts.get(t).copied().unwrap_or(0);
        area.draw(&Text::new(
            format!("{} ({n})", t.words()),
            (40, y + 2),
            font.clone(),
        ))?;
    }
    let y = 110 + 28 * present.len() as i32;
    if r.boundaries.is_some() {
        area.draw(&PathElement::new(
            vec![(10, y + 9), (32, y + 9)],
            BLACK.stroke_width(2),
        ))?;
        area.draw(&Text::new("refined boundary", (40, y + 2), font.clone()))?;
    }
    area.draw(&PathElement::new(
        vec![(10, y + 37), (32, y + 37)],
        BLACK.mix(0.55).stroke_width(1),
    ))?;
    area.draw(&Text::new("grid boundary", (40, y + 30), font.clone()))?;
    let small = ("sans-serif", 12).into_font();
    let s = &r.solves;
    let mut note = vec![format!(
        "{} x {} grid: {} solves",
        r.alpha_deg.len(),
        r.v_m_s.len(),
        s.grid
    )];
    if let Some(d) = s.dense_equivalent {
        note.push(format!("refinement: {} solves", s.refine));
        note.push(format!("(dense grid: {d})"));
    }
    for (k, line) in note.iter().enumerate() {
        area.draw(&Text::new(
            line.clone(),
            (10, y + 70 + 18 * k as i32),
            small.clone(),
        ))?;
    }
    Ok(())
}
