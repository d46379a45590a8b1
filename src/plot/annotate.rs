//! What is written over a map: text with a white halo drawn as its own element (no reliance on
//! SVG `paint-order`, which cairosvg and some PDF converters ignore), region labels at the
//! heart of each region, and the sweep file's marks with their labels.

use super::frame::{esc, Frame};
use crate::sweep::result::SweepResult;
use std::collections::VecDeque;
use std::fmt::Write as _;

/// Text at (x, y) over a white halo: the halo is a copy of the text, stroked white, drawn first.
pub(super) fn halo_text(x: f64, y: f64, size: u32, anchor: &str, bold: bool, text: &str) -> String {
    let weight = if bold { " font-weight=\"bold\"" } else { "" };
    let common = format!(
        "x=\"{x:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"{size}\"{weight} text-anchor=\"{anchor}\""
    );
    let t = esc(text);
    format!(
        "<text {common} fill=\"#ffffff\" stroke=\"#ffffff\" stroke-width=\"3.5\" stroke-linejoin=\"round\">{t}</text><text {common} fill=\"#000000\">{t}</text>\n"
    )
}

/// The legend swatch of a mark: the marker drawn on the map.
pub(super) const MARK_SWATCH: &str = "<circle cx=\"11\" cy=\"8\" r=\"6.5\" fill=\"#ffffff\"/><circle cx=\"11\" cy=\"8\" r=\"4.5\" fill=\"#000000\"/>";

/// The sweep file's marks: a black dot in a white ring at each point, its label to the right
/// (to the left when it would leave the plot).
pub(super) fn marks(r: &SweepResult, f: &Frame) -> String {
    let mut out = String::from("<g id=\"marks-of-the-sweep\" pointer-events=\"none\">\n");
    let [xn, yn] = [r.axes[0].name(), r.axes[1].name()];
    for m in &r.spec.marks {
        let (Some(x), Some(y)) = (m.at.get(xn), m.at.get(yn)) else {
            continue;
        };
        let (px, py) = (f.px(*x), f.py(*y));
        let _ = writeln!(
            out,
            "<circle cx=\"{px:.2}\" cy=\"{py:.2}\" r=\"6.5\" fill=\"#ffffff\"/><circle cx=\"{px:.2}\" cy=\"{py:.2}\" r=\"4.5\" fill=\"#000000\"/>"
        );
        let room = f.right() - px > 9.0 * m.label.chars().count() as f64 + 12.0;
        let (tx, anchor) = if room {
            (px + 10.0, "start")
        } else {
            (px - 10.0, "end")
        };
        out.push_str(&halo_text(tx, py - 6.0, 14, anchor, true, &m.label));
    }
    out.push_str("</g>\n");
    out
}

/// Each region (cells of one class joined edge to edge) of at least 4 cells and 1 % of the grid
/// labelled with its class, at its cell farthest from other classes and from the plot's edge,
/// the text kept inside the plot.
pub(super) fn region_labels(r: &SweepResult, f: &Frame) -> String {
    let (nx, ny) = (r.grid.x.len(), r.grid.y.len());
    let class = |i: usize, j: usize| r.cell(i, j).termination;
    let depth = depths(nx, ny, &|a, b| class(a.0, a.1) == class(b.0, b.1));
    let mut region = vec![usize::MAX; nx * ny];
    let mut out = String::from("<g id=\"region-labels\" pointer-events=\"none\">\n");
    for start in 0..nx * ny {
        if region[start] != usize::MAX {
            continue;
        }
        region[start] = start;
        let (mut queue, mut best, mut size) = (VecDeque::from([start]), start, 0usize);
        while let Some(k) = queue.pop_front() {
            size += 1;
            if depth[k] > depth[best] {
                best = k;
            }
            for n in neighbours(k, nx, ny, false) {
                if region[n] == usize::MAX && class(n / ny, n % ny) == class(k / ny, k % ny) {
                    region[n] = start;
                    queue.push_back(n);
                }
            }
        }
        if size >= 4 && 100 * size >= nx * ny {
            let (i, j) = (best / ny, best % ny);
            let [x, y, w, h] = f.cell(r, i, j);
            let words = class(i, j).words();
            // Half the text's width: about 0.6 em a character in bold sans-serif at 14 px.
            let half = 0.5 * 0.6 * 14.0 * words.chars().count() as f64;
            let cx = (x + 0.5 * w).clamp(f.left() + half + 4.0, f.right() - half - 4.0);
            out.push_str(&halo_text(cx, y + 0.5 * h + 5.0, 14, "middle", true, words));
        }
    }
    out.push_str("</g>\n");
    out
}

/// The index of cell (i, j) is i * ny + j; its 4 (or with `diagonal`, 8) neighbours.
fn neighbours(k: usize, nx: usize, ny: usize, diagonal: bool) -> Vec<usize> {
    let (i, j) = ((k / ny) as isize, (k % ny) as isize);
    let mut out = Vec::with_capacity(8);
    for (di, dj) in [
        (-1, 0),
        (1, 0),
        (0, -1),
        (0, 1),
        (-1, -1),
        (-1, 1),
        (1, -1),
        (1, 1),
    ]
    .into_iter()
    .take(if diagonal { 8 } else { 4 })
    {
        let (a, b) = (i + di, j + dj);
        if (0..nx as isize).contains(&a) && (0..ny as isize).contains(&b) {
            out.push(a as usize * ny + b as usize);
        }
    }
    out
}

/// Each cell's distance in cells (8-connected) to the nearest cell of another class or the
/// edge of the grid, by a breadth-first search from the cells on a boundary (depth 1).
fn depths(nx: usize, ny: usize, same: &dyn Fn((usize, usize), (usize, usize)) -> bool) -> Vec<u32> {
    let at = |k: usize| (k / ny, k % ny);
    let mut depth = vec![u32::MAX; nx * ny];
    let mut queue = VecDeque::new();
    for (k, d) in depth.iter_mut().enumerate() {
        let n = neighbours(k, nx, ny, true);
        if n.len() < 8 || n.iter().any(|m| !same(at(k), at(*m))) {
            *d = 1;
            queue.push_back(k);
        }
    }
    while let Some(k) = queue.pop_front() {
        for m in neighbours(k, nx, ny, true) {
            if depth[m] == u32::MAX {
                depth[m] = depth[k] + 1;
                queue.push_back(m);
            }
        }
    }
    depth
}
