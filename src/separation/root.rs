//! The rear point at one stage: the TE/BV decision and the root of P1(d) = 0; model-bv.md BV6,
//! BV10, BV11.
//!
//! Given the state (t, c, a, a_dot, wake), P1 is a function of d alone (BV6). With
//! lo = max(0, wake end - t + 1e-3 dt) (the newest panel must have 1 + d_dot > 0):
//!
//! - P1(0) >= 0 with lo = 0: the flow stays at the trailing edge (TE), d = 0;
//! - otherwise the root of P1 above lo, on the branch that continues from the previous d (a
//!   second, unphysical root exists near d -> c): bracketed next to the guess, then Brent;
//! - P1(lo) >= 0 with lo > 0: the root would need 1 + d_dot <= 0, a rear reversal (class R).
//!
//! Brent's method is written here (zeroin, Brent 1973, ch. 4): the crate has no root-finding
//! dependency, and the phase-A brief allows new files only.

/// What the root-finder met.
#[derive(Debug, Clone, PartialEq)]
pub enum RearFailure<E> {
    /// P1 >= 0 already at lo > 0: the separation point would have to move backwards.
    Reversal { lo: f64, p1: f64 },
    /// No sign change of P1 on (lo, hi).
    NoRoot { lo: f64, hi: f64 },
    /// Brent did not converge in its iteration bound.
    NotConverged,
    /// An evaluation of P1 failed.
    Evaluation(E),
}

/// The rear point found at one stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RearPoint {
    /// d (0 when attached).
    pub d: f64,
    /// The flow leaves the trailing edge (TE mode): d = 0 with P1(0) >= 0.
    pub attached: bool,
    /// P1(0), where it was evaluated (the TE/BV decision).
    pub p1_edge: Option<f64>,
    /// The last d at which P1 was evaluated (the caller's workspace holds that evaluation).
    pub last: f64,
    /// Number of evaluations of P1.
    pub evaluations: usize,
}

/// Settings of the search.
#[derive(Debug, Clone, Copy)]
pub struct RearSearch {
    /// Lowest admissible d (>= 0).
    pub lo: f64,
    /// Highest admissible d (below c).
    pub hi: f64,
    /// First bracketing step (grows by 4 per try).
    pub step: f64,
    /// Absolute tolerance on d.
    pub tol: f64,
}

struct Counted<F> {
    f: F,
    evaluations: usize,
    last: f64,
}

impl<F: FnMut(f64) -> Result<f64, E>, E> Counted<F> {
    fn call(&mut self, x: f64) -> Result<f64, RearFailure<E>> {
        self.evaluations += 1;
        self.last = x;
        (self.f)(x).map_err(RearFailure::Evaluation)
    }
}

/// Solves the rear point from `guess` (None: the previous stage was attached).
pub fn solve_rear<E>(
    p1: impl FnMut(f64) -> Result<f64, E>,
    guess: Option<f64>,
    s: RearSearch,
) -> Result<RearPoint, RearFailure<E>> {
    let mut f = Counted {
        f: p1,
        evaluations: 0,
        last: f64::NAN,
    };
    let start = guess.filter(|g| *g > s.lo).map(|g| g.min(s.hi));
    let x0 = start.unwrap_or(s.lo);
    let v0 = f.call(x0)?;
    let p1_edge = (x0 <= 0.0).then_some(v0);
    let ((a, fa), (b, fb)) = if v0 < 0.0 {
        bracket_up(&mut f, x0, v0, s)?
    } else if x0 <= s.lo {
        return at_lower_end(s.lo, v0, f.evaluations);
    } else {
        match bracket_down(&mut f, x0, v0, s)? {
            Ok(br) => br,
            Err(v_lo) => return at_lower_end(s.lo, v_lo, f.evaluations),
        }
    };
    let d = brent(&mut f, a, fa, b, fb, s.tol, 100)?;
    Ok(RearPoint {
        d,
        attached: false,
        p1_edge,
        last: f.last,
        evaluations: f.evaluations,
    })
}

/// P1 >= 0 at the lowest admissible d: attached if that is d = 0, else a reversal.
fn at_lower_end<E>(lo: f64, p1: f64, evaluations: usize) -> Result<RearPoint, RearFailure<E>> {
    if lo <= 0.0 {
        Ok(RearPoint {
            d: 0.0,
            attached: true,
            p1_edge: Some(p1),
            last: 0.0,
            evaluations,
        })
    } else {
        Err(RearFailure::Reversal { lo, p1 })
    }
}

type Bracket = ((f64, f64), (f64, f64));

/// From x0 with P1 < 0 upwards until P1 >= 0.
fn bracket_up<F: FnMut(f64) -> Result<f64, E>, E>(
    f: &mut Counted<F>,
    x0: f64,
    v0: f64,
    s: RearSearch,
) -> Result<Bracket, RearFailure<E>> {
    let (mut lo, mut vlo, mut step) = (x0, v0, s.step);
    loop {
        let x = (lo + step).min(s.hi);
        let v = f.call(x)?;
        if v >= 0.0 {
            return Ok(((lo, vlo), (x, v)));
        }
        if x >= s.hi {
            return Err(RearFailure::NoRoot { lo: x0, hi: s.hi });
        }
        (lo, vlo, step) = (x, v, 4.0 * step);
    }
}

/// From x0 with P1 >= 0 downwards until P1 < 0; Err(P1(lo)) if P1 >= 0 down to lo.
fn bracket_down<F: FnMut(f64) -> Result<f64, E>, E>(
    f: &mut Counted<F>,
    x0: f64,
    v0: f64,
    s: RearSearch,
) -> Result<Result<Bracket, f64>, RearFailure<E>> {
    let (mut hi, mut vhi, mut step) = (x0, v0, s.step);
    loop {
        let x = (hi - step).max(s.lo);
        let v = f.call(x)?;
        if v < 0.0 {
            return Ok(Ok(((x, v), (hi, vhi))));
        }
        if x <= s.lo {
            return Ok(Err(v));
        }
        (hi, vhi, step) = (x, v, 4.0 * step);
    }
}

/// Brent's zeroin on [a, b] with f(a) f(b) <= 0, to absolute tolerance `tol` in x.
fn brent<F: FnMut(f64) -> Result<f64, E>, E>(
    f: &mut Counted<F>,
    a: f64,
    fa: f64,
    b: f64,
    fb: f64,
    tol: f64,
    max_iter: usize,
) -> Result<f64, RearFailure<E>> {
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
        if xm.abs() <= tol1 || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            // a and c are the same point (bisection-secant case): identity of the stored value.
            let (mut p, mut q) = if a.to_bits() == c.to_bits() {
                (2.0 * xm * s, 1.0 - s)
            } else {
                let (q, r) = (fa / fc, fb / fc);
                (
                    s * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0)),
                    (q - 1.0) * (r - 1.0) * (s - 1.0),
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
        fb = f.call(b)?;
    }
    Err(RearFailure::NotConverged)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn search(lo: f64) -> RearSearch {
        RearSearch {
            lo,
            hi: 0.9,
            step: 1e-3,
            tol: 1e-14,
        }
    }

    /// A P1(d) with the features of BV6: increasing through a root at d*, an unphysical second
    /// root near d -> c = 1.
    fn model(root: f64) -> impl FnMut(f64) -> Result<f64, ()> {
        move |d: f64| Ok((d - root) * (1.0 + 3.0 * d) - 0.5 * (d - root).powi(2) - 1e-4 / (1.0 - d))
    }

    #[test]
    fn finds_the_branch_root_next_to_the_guess() {
        let exact = |r: f64| {
            // The root of the model near r, by bisection to round-off.
            let mut f = model(r);
            let (mut lo, mut hi) = (r - 0.01, r + 0.01);
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if f(m).unwrap() < 0.0 { lo = m } else { hi = m }
            }
            0.5 * (lo + hi)
        };
        for (r, guess) in [(0.3, Some(0.2999)), (0.3, Some(0.5)), (0.05, None), (0.3, Some(0.01))] {
            let p = solve_rear(model(r), guess, search(0.0)).unwrap();
            assert!(!p.attached);
            assert!((p.d - exact(r)).abs() < 1e-13, "root {r} from {guess:?}: {}", p.d);
            // A good guess costs few evaluations (bracket of 2 plus superlinear Brent).
            if guess == Some(0.2999) {
                assert!(p.evaluations <= 8, "{} evaluations", p.evaluations);
            }
        }
    }

    #[test]
    fn attached_when_p1_at_the_edge_is_not_negative() {
        let p = solve_rear(model(-0.01), None, search(0.0)).unwrap();
        assert!(p.attached && p.d == 0.0 && p.evaluations == 1);
        assert!(p.p1_edge.unwrap() > 0.0);
        // From a separated guess the downward search reaches d = 0 and re-attaches.
        let p = solve_rear(model(-0.01), Some(0.02), search(0.0)).unwrap();
        assert!(p.attached && p.last == 0.0);
    }

    #[test]
    fn reversal_when_the_root_lies_behind_the_wake_end() {
        let e = solve_rear(model(0.1), Some(0.2), search(0.15)).unwrap_err();
        assert!(matches!(e, RearFailure::Reversal { lo, .. } if (lo - 0.15).abs() < 1e-15));
        let e = solve_rear(model(0.1), None, search(0.15)).unwrap_err();
        assert!(matches!(e, RearFailure::Reversal { .. }));
    }

    #[test]
    fn no_root_below_hi_is_reported() {
        let e = solve_rear(|d: f64| Ok::<f64, ()>(d - 5.0), Some(0.5), search(0.0)).unwrap_err();
        assert!(matches!(e, RearFailure::NoRoot { .. }));
    }
}
