//! Contour lines of a field sampled on the cell centres of a grid, by marching squares with
//! linear interpolation along the edges; a square with a missing corner (a failed cell) has no
//! contour, and a saddle is resolved by the mean of its corners.

/// The segments of the level `c` of `z` (`z[i][j]` at `(xs[i], ys[j])`; NaN where unknown), in
/// data coordinates.
pub fn segments(xs: &[f64], ys: &[f64], z: &[Vec<f64>], c: f64) -> Vec<[(f64, f64); 2]> {
    let mut out = Vec::new();
    for i in 0..xs.len().saturating_sub(1) {
        for j in 0..ys.len().saturating_sub(1) {
            square(xs, ys, z, (i, j), c, &mut out);
        }
    }
    out
}

/// The square with lower-left corner (i, j).
fn square(
    xs: &[f64],
    ys: &[f64],
    z: &[Vec<f64>],
    (i, j): (usize, usize),
    c: f64,
    out: &mut Vec<[(f64, f64); 2]>,
) {
    // Corners counter-clockwise from the lower left; edge k joins corners k and k + 1.
    let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
    let v: Vec<f64> = corners.iter().map(|&(a, b)| z[a][b]).collect();
    if v.iter().any(|x| !x.is_finite()) {
        return;
    }
    let above: Vec<bool> = v.iter().map(|x| *x >= c).collect();
    let cross = |k: usize| {
        let (p, q) = (corners[k], corners[(k + 1) % 4]);
        let w = (c - v[k]) / (v[(k + 1) % 4] - v[k]);
        (
            xs[p.0] + w * (xs[q.0] - xs[p.0]),
            ys[p.1] + w * (ys[q.1] - ys[p.1]),
        )
    };
    let crossing: Vec<usize> = (0..4).filter(|&k| above[k] != above[(k + 1) % 4]).collect();
    match crossing.len() {
        2 => out.push([cross(crossing[0]), cross(crossing[1])]),
        4 => {
            // Saddle: the centre joins the pair of opposite corners on its side.
            let centre = v.iter().sum::<f64>() / 4.0 >= c;
            if centre == above[0] {
                out.push([cross(0), cross(1)]);
                out.push([cross(2), cross(3)]);
            } else {
                out.push([cross(3), cross(0)]);
                out.push([cross(1), cross(2)]);
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plane_has_straight_contours_where_it_equals_the_level() {
        // z = x + 2 y on a 4 x 3 grid: the level 3 is the line x + 2 y = 3, and linear
        // interpolation of a linear field is exact (to round-off).
        let xs = [0.0, 1.0, 2.0, 3.0];
        let ys = [0.0, 1.0, 2.0];
        let z: Vec<Vec<f64>> = xs
            .iter()
            .map(|x| ys.iter().map(|y| x + 2.0 * y).collect())
            .collect();
        let s = segments(&xs, &ys, &z, 3.0);
        assert!(!s.is_empty());
        for seg in &s {
            for (x, y) in seg {
                assert!((x + 2.0 * y - 3.0).abs() < 1e-12, "({x}, {y})");
            }
        }
        // A missing corner removes its squares' contours, and nothing else.
        let mut holed = z.clone();
        holed[0][0] = f64::NAN;
        assert!(segments(&xs, &ys, &holed, 3.0).len() < s.len());
    }

    #[test]
    fn a_saddle_gives_two_segments() {
        let xs = [0.0, 1.0];
        let ys = [0.0, 1.0];
        let z = vec![vec![1.0, 0.0], vec![0.0, 1.0]];
        assert_eq!(segments(&xs, &ys, &z, 0.5).len(), 2);
    }
}
