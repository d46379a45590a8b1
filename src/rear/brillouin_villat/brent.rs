//! Brent's zeroin (Brent 1973, "Algorithms for minimization without derivatives", ch. 4): the
//! bracketing root-finder of the rear point (model-bv.md BV6, BV10). Written here: the crate has
//! no root-finding dependency, phase A of issue 13 adds new files only, and the search needs a
//! stopping test on |f| and a fallible, counted evaluation that a crate's API would not give.

/// Root of `f` on the bracket (a, f(a)), (b, f(b)) with f(a) f(b) <= 0, to `tol` = (absolute
/// tolerance in x, |f| accepted as zero); `Ok(None)` if `max_iter` steps do not reach it, `Err`
/// if an evaluation fails.
pub fn brent<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    (tol, ftol): (f64, f64),
    max_iter: usize,
) -> Result<Option<f64>, E> {
    let (mut a, mut fa, mut b, mut fb) = (a, fa, b, fb);
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (b - a, b - a);
    for _ in 0..max_iter {
        if (fb > 0.0) == (fc > 0.0) {
            (c, fc, d) = (a, fa, b - a);
            e = d;
        }
        if fc.abs() < fb.abs() {
            (a, fa) = (b, fb);
            (b, fb) = (c, fc);
            (c, fc) = (a, fa);
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb.abs() <= ftol {
            return Ok(Some(b));
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let sr = fb / fa;
            // a and c are the same point (bisection-secant case): identity of the stored value.
            let (mut p, mut q) = if a.to_bits() == c.to_bits() {
                (2.0 * xm * sr, 1.0 - sr)
            } else {
                let (q, r) = (fa / fc, fb / fc);
                (
                    sr * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0)),
                    (q - 1.0) * (r - 1.0) * (sr - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()).min((e * q).abs()) {
                (e, d) = (d, p / q);
            } else {
                (d, e) = (xm, xm);
            }
        } else {
            (d, e) = (xm, xm);
        }
        (a, fa) = (b, fb);
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b)?;
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solve(f: impl Fn(f64) -> f64, a: f64, b: f64, tol: (f64, f64)) -> (Option<f64>, usize) {
        let mut count = 0;
        let g = |x: f64| {
            count += 1;
            Ok::<f64, ()>(f(x))
        };
        let r = brent(g, (a, f(a)), (b, f(b)), tol, 1000).unwrap();
        (r, count)
    }

    /// The Dottie number cos x = x (0.7390851332151607 to the last digit) in a handful of
    /// evaluations, and a triple root x^3 (where interpolation gains little and bisection steps
    /// must take over) to the x tolerance.
    #[test]
    fn finds_simple_and_multiple_roots() {
        let (r, n) = solve(|x| x.cos() - x, 0.0, 1.0, (1e-15, 0.0));
        assert!(
            (r.unwrap() - 0.739_085_133_215_160_7).abs() < 2e-16 && n <= 8,
            "{r:?} {n}"
        );
        // Slow there (interpolation gains little at a triple root): 100 evaluations measured.
        let (r, n) = solve(|x| (x - 0.3f64).powi(3), 0.0, 1.0, (1e-12, 0.0));
        assert!((r.unwrap() - 0.3).abs() < 1e-12 && n < 200, "{r:?} {n}");
        // The |f| test stops early: within ftol/f' of the root.
        let (r, _) = solve(|x| 2.0 * (x - 0.4), 0.0, 1.0, (1e-15, 1e-6));
        assert!((r.unwrap() - 0.4).abs() <= 0.5e-6, "{r:?}");
    }

    #[test]
    fn reports_the_iteration_bound_and_failed_evaluations() {
        let f = |x: f64| Ok::<f64, ()>(x - 0.123_456);
        assert_eq!(
            brent(f, (0.0, -0.123_456), (1.0, 0.876_544), (1e-15, 0.0), 2),
            Ok(None)
        );
        let f = |x: f64| {
            if (0.3..0.7).contains(&x) {
                Err("nan")
            } else {
                Ok(x - 0.5)
            }
        };
        assert_eq!(
            brent(f, (0.0, -0.5), (1.0, 0.5), (1e-15, 0.0), 100),
            Err("nan")
        );
    }
}
