//! The rear point at one stage: the TE/BV decision and the root of P1(d) = 0; model-bv.md BV6,
//! BV10, BV11.
//!
//! Given the state (t, c, a, a_dot, wake), P1 is a function of d alone (BV6). With
//! lo = max(0, wake end - t + 1e-3 dt) (the newest cell must have 1 + d_dot > 0):
//!
//! - P1(0) >= 0 with lo = 0: the flow stays at the trailing edge (TE), d = 0;
//! - otherwise the root of P1 above lo, on the branch that continues from the previous d (a
//!   second, unphysical root exists near d -> c): from the guess by secant steps that start with
//!   the previous stage's slope dP1/dd (two or three evaluations), accepted at |P1| <= ftol; if
//!   they do not settle, bracketed next to the guess and solved by Brent;
//! - P1(lo) >= 0 with lo > 0: the root would need 1 + d_dot <= 0, a rear reversal (class R).
//!
//! Brent's method is `super::brent`.

use super::brent::brent;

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
    /// P1 was not finite at d (a NaN would otherwise read as "not negative": attached).
    NonFinite { d: f64 },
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
    /// dP1/dd from the last two evaluations (the next stage's first secant slope).
    pub slope: Option<f64>,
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
    /// Absolute tolerance on d (Brent).
    pub tol: f64,
    /// |P1| accepted as zero.
    pub ftol: f64,
}

/// A starting point: the predicted d and, if known, dP1/dd there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Guess {
    pub d: f64,
    pub slope: Option<f64>,
}

struct Counted<F> {
    f: F,
    evaluations: usize,
    /// The last two evaluations (x, P1), newest first.
    last: (f64, f64),
    before: (f64, f64),
}

impl<F: FnMut(f64) -> Result<f64, E>, E> Counted<F> {
    fn call(&mut self, x: f64) -> Result<f64, RearFailure<E>> {
        self.evaluations += 1;
        let v = (self.f)(x).map_err(RearFailure::Evaluation)?;
        if !v.is_finite() {
            return Err(RearFailure::NonFinite { d: x });
        }
        (self.before, self.last) = (self.last, (x, v));
        Ok(v)
    }

    fn slope(&self) -> Option<f64> {
        let ((x1, v1), (x0, v0)) = (self.last, self.before);
        let s = (v1 - v0) / (x1 - x0);
        (s.is_finite() && s > 0.0).then_some(s)
    }

    fn found(&self, d: f64) -> RearPoint {
        RearPoint {
            d,
            attached: false,
            p1_edge: None,
            last: self.last.0,
            evaluations: self.evaluations,
            slope: self.slope(),
        }
    }
}

/// Solves the rear point from `guess` (None: the previous stage was attached).
pub fn solve_rear<E>(
    p1: impl FnMut(f64) -> Result<f64, E>,
    guess: Option<Guess>,
    s: RearSearch,
) -> Result<RearPoint, RearFailure<E>> {
    let nan = (f64::NAN, f64::NAN);
    let mut f = Counted {
        f: p1,
        evaluations: 0,
        last: nan,
        before: nan,
    };
    let start = guess.filter(|g| g.d > s.lo).map(|g| Guess {
        d: g.d.min(s.hi),
        ..g
    });
    if let Some(g) = start {
        if let Some(x) = secant(&mut f, g, s)? {
            return Ok(f.found(x));
        }
    }
    let x0 = start.map_or(s.lo, |g| g.d);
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
    let d = brent(|x| f.call(x), (a, fa), (b, fb), (s.tol, s.ftol), 100)?
        .ok_or(RearFailure::NotConverged)?;
    Ok(RearPoint {
        p1_edge,
        ..f.found(d)
    })
}

/// Secant steps from the guess, the first with the guess's slope; Some(root) once |P1| <= ftol
/// within (lo, hi), None if they do not settle in four steps (the caller then brackets).
fn secant<F: FnMut(f64) -> Result<f64, E>, E>(
    f: &mut Counted<F>,
    g: Guess,
    s: RearSearch,
) -> Result<Option<f64>, RearFailure<E>> {
    let Some(slope) = g.slope else {
        return Ok(None);
    };
    let (mut x0, mut v0) = (g.d, f.call(g.d)?);
    let mut x1 = x0 - v0 / slope;
    for _ in 0..4 {
        if v0.abs() <= s.ftol {
            return Ok(Some(x0));
        }
        if !(x1 > s.lo && x1 < s.hi) {
            return Ok(None);
        }
        let v1 = f.call(x1)?;
        if v1.abs() > 0.5 * v0.abs() {
            return Ok(None);
        }
        let x2 = x1 - v1 * (x1 - x0) / (v1 - v0);
        (x0, v0, x1) = (x1, v1, x2);
    }
    Ok((v0.abs() <= s.ftol).then_some(x0))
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
            slope: None,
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

#[cfg(test)]
mod tests {
    use super::*;

    fn search(lo: f64) -> RearSearch {
        RearSearch {
            lo,
            hi: 0.9,
            step: 1e-3,
            tol: 1e-14,
            ftol: 1e-13,
        }
    }

    fn guess(d: f64) -> Option<Guess> {
        Some(Guess { d, slope: None })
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
                if f(m).unwrap() < 0.0 {
                    lo = m
                } else {
                    hi = m
                }
            }
            0.5 * (lo + hi)
        };
        for (r, g) in [
            (0.3, guess(0.2999)),
            (0.3, guess(0.5)),
            (0.05, None),
            (0.3, guess(0.01)),
        ] {
            let p = solve_rear(model(r), g, search(0.0)).unwrap();
            assert!(!p.attached);
            // |P1| <= 1e-13 with dP1/dd ~ 2: d within ~1e-13.
            assert!(
                (p.d - exact(r)).abs() < 2e-13,
                "root {r} from {g:?}: {}",
                p.d
            );
            // A good guess costs few evaluations (bracket of 2 plus superlinear Brent).
            if g == guess(0.2999) {
                assert!(p.evaluations <= 7, "{} evaluations", p.evaluations);
            }
            // The slope handed to the next stage is a secant of the last two evaluations: near
            // the root its error is ~ P1'' |x1 - x0| / 2 (P1'' = 5 here), within 5 % for the
            // steps the search ends with.
            let exact_slope = 1.0 + 3.0 * r - 1e-4 / (1.0 - r).powi(2);
            let ok = p
                .slope
                .is_some_and(|s| (s - exact_slope).abs() < 0.05 * exact_slope);
            assert!(ok, "root {r} from {g:?}: {p:?}, dP1/dd = {exact_slope}");
        }
        // With the slope of a previous stage the secant converges superlinearly: from a guess
        // 1.75e-4 off, the errors are ~4e-8 (slope and curvature), ~1e-11, ~1e-19, so |P1| <=
        // 1e-13 is met at the fourth evaluation (the third with a guess ~1e-6 off, as in a run).
        let g = Some(Guess {
            d: 0.2999,
            slope: Some(1.9),
        });
        let p = solve_rear(model(0.3), g, search(0.0)).unwrap();
        assert!(
            (p.d - exact(0.3)).abs() < 2e-13 && p.evaluations <= 4,
            "{p:?}"
        );
        let g = Some(Guess {
            d: exact(0.3) - 1e-6,
            slope: Some(1.9),
        });
        let p = solve_rear(model(0.3), g, search(0.0)).unwrap();
        assert!(
            (p.d - exact(0.3)).abs() < 2e-13 && p.evaluations <= 3,
            "{p:?}"
        );
        assert!(p.last.to_bits() == p.d.to_bits());
    }

    #[test]
    fn attached_when_p1_at_the_edge_is_not_negative() {
        let p = solve_rear(model(-0.01), None, search(0.0)).unwrap();
        assert!(p.attached && p.d == 0.0 && p.evaluations == 1);
        assert!(p.p1_edge.unwrap() > 0.0);
        // From a separated guess the downward search reaches d = 0 and re-attaches.
        let p = solve_rear(model(-0.01), guess(0.02), search(0.0)).unwrap();
        assert!(p.attached && p.last == 0.0);
    }

    #[test]
    fn reversal_when_the_root_lies_behind_the_wake_end() {
        let e = solve_rear(model(0.1), guess(0.2), search(0.15)).unwrap_err();
        assert!(matches!(e, RearFailure::Reversal { lo, .. } if (lo - 0.15).abs() < 1e-15));
        let e = solve_rear(model(0.1), None, search(0.15)).unwrap_err();
        assert!(matches!(e, RearFailure::Reversal { .. }));
    }

    /// A NaN from the evaluation is a failure, never a sign (it compares as not negative).
    #[test]
    fn non_finite_p1_is_a_failure_not_attachment() {
        let e = solve_rear(|_: f64| Ok::<f64, ()>(f64::NAN), None, search(0.0)).unwrap_err();
        assert!(matches!(e, RearFailure::NonFinite { d } if d == 0.0));
        let nan_above = |d: f64| Ok::<f64, ()>(if d > 0.25 { f64::NAN } else { d - 0.3 });
        let e = solve_rear(nan_above, guess(0.2), search(0.0)).unwrap_err();
        assert!(matches!(e, RearFailure::NonFinite { .. }), "{e:?}");
    }

    #[test]
    fn no_root_below_hi_is_reported() {
        let e = solve_rear(|d: f64| Ok::<f64, ()>(d - 5.0), guess(0.5), search(0.0)).unwrap_err();
        assert!(matches!(e, RearFailure::NoRoot { .. }));
    }
}
