//! The polynomial in s that an attempt gives its forcing (docs/numerics.md, "Time stepping"):
//! the exponential counterparts of the variable-step Adams pair of third order. In the unit
//! x = s / sigma of the step, the accepted point n is at x = 0, n-1 at x1 = -sigma_prev / sigma,
//! n-2 at x2 = x1 - sigma_prev2 / sigma and the predicted point at x = 1:
//! - predictor: the quadratic through n-2, n-1, n, extrapolated over (0, 1);
//! - corrector: the quadratic through n-1, n and the evaluated predictor.
//!
//! The first steps of a run, before there are three points, are of second order: the line
//! through n-1, n (extrapolated), then through n and the predictor (the exponential AB2 and
//! trapezoid). Every fit returns (b, c) of g(x) = g0 + b x + c x^2.

/// Where the points of an attempt lie, in units of its step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stencil {
    /// x1 = -sigma_prev / sigma.
    pub x1: f64,
    /// x2 = x1 - sigma_prev2 / sigma (NaN at second order).
    pub x2: f64,
}

impl Stencil {
    /// The stencil of a step sigma after the steps sigma_prev and (third order) sigma_prev2.
    pub fn new(sigma: f64, sigma_prev: f64, sigma_prev2: Option<f64>) -> Self {
        let x1 = -sigma_prev / sigma;
        Self {
            x1,
            x2: sigma_prev2.map_or(f64::NAN, |s2| x1 - s2 / sigma),
        }
    }

    /// Whether the attempt is of third order (there are three points).
    #[inline(always)]
    pub fn third(&self) -> bool {
        !self.x2.is_nan()
    }

    /// The predictor's fit through (0, g0), (x1, gm) and, at third order, (x2, gmm).
    #[inline(always)]
    pub fn extrapolated(&self, g0: f64, gm: f64, gmm: f64) -> (f64, f64) {
        let d1 = (gm - g0) / self.x1;
        if !self.third() {
            return (d1, 0.0);
        }
        let d2 = (gmm - g0) / self.x2;
        let c = (d1 - d2) / (self.x1 - self.x2);
        (d1 - c * self.x1, c)
    }

    /// The line through (x1, gm), (0, g0), extrapolated (modes whose forcing is aliased,
    /// `step::QUADRATIC_THETA`).
    #[inline(always)]
    pub fn extrapolated_line(&self, g0: f64, gm: f64) -> (f64, f64) {
        ((gm - g0) / self.x1, 0.0)
    }

    /// The corrector's fit through (0, g0), (1, gs) and, at third order, (x1, gm).
    #[inline(always)]
    pub fn interpolated(&self, gm: f64, g0: f64, gs: f64) -> (f64, f64) {
        let ds = gs - g0;
        if !self.third() {
            return (ds, 0.0);
        }
        let d1 = (gm - g0) / self.x1;
        let c = (d1 - ds) / (self.x1 - 1.0);
        (ds - c, c)
    }

    /// The mean of g0 + b x + c x^2 over the step (0, 1).
    #[inline(always)]
    pub fn mean(g0: f64, (b, c): (f64, f64)) -> f64 {
        g0 + 0.5 * b + c / 3.0
    }

    /// Milne's factor: the corrector's local error is this times (corrector - predictor).
    /// For a smooth forcing the errors of the predictor and of the corrector are C_p K and
    /// C_c K with the same K (sigma^(p+1) times a derivative of the forcing) and
    /// C_p = int_0^1 x (x - x1) (x - x2) dx, C_c = int_0^1 x (x - x1) (x - 1) dx at third
    /// order (C_p = int_0^1 x (x - x1) dx, C_c = int_0^1 x (x - 1) dx at second), so the
    /// corrector's error is
    /// C_c / (C_p - C_c) (corrector - predictor): 1/10 for equal steps at third order,
    /// r / (3 (1 + r)) at second.
    pub fn milne(&self) -> f64 {
        let x1 = self.x1;
        if self.third() {
            let x2 = self.x2;
            let cp = 0.25 - (x1 + x2) / 3.0 + 0.5 * x1 * x2;
            let cc = 0.25 - (1.0 + x1) / 3.0 + 0.5 * x1;
            (cc / (cp - cc)).abs()
        } else {
            let (cp, cc) = (1.0 / 3.0 - 0.5 * x1, -1.0 / 6.0);
            (cc / (cp - cc)).abs()
        }
    }

    /// The exponent of the step rule, 1 / (order + 1): the local error is O(sigma^(p+1)).
    pub fn exponent(&self) -> f64 {
        if self.third() {
            0.25
        } else {
            1.0 / 3.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fits_reproduce_quadratics_and_lines() {
        // Unequal steps: sigma 0.3 after 0.2 and 0.5.
        let s = Stencil::new(0.3, 0.2, Some(0.5));
        let g = |x: f64| 1.5 - 2.0 * x + 0.7 * x * x;
        let (x1, x2) = (s.x1, s.x2);
        for (b, c) in [
            s.extrapolated(g(0.0), g(x1), g(x2)),
            s.interpolated(g(x1), g(0.0), g(1.0)),
        ] {
            // Round-off of a few divided differences of O(1) values.
            assert!(
                (b + 2.0).abs() < 1e-13 && (c - 0.7).abs() < 1e-13,
                "{b} {c}"
            );
        }
        assert!((Stencil::mean(g(0.0), (-2.0, 0.7)) - (1.5 - 1.0 + 0.7 / 3.0)).abs() < 1e-15);
        let line = Stencil::new(0.3, 0.2, None);
        let l = |x: f64| 1.5 - 2.0 * x;
        assert!(line.extrapolated(l(0.0), l(line.x1), f64::NAN).1.abs() <= 0.0);
        let (b, _) = line.interpolated(f64::NAN, l(0.0), l(1.0));
        assert!((b + 2.0).abs() < 1e-14);
    }

    #[test]
    fn milne_factors_are_the_adams_constants() {
        // Equal steps: AB3 / AM3 error constants 3/8 and -1/24 give 1/10; AB2 / trapezoid 1/6
        // (5/12 and -1/12), and r / (3 (1 + r)) for a step r times the last.
        let eq = Stencil::new(1.0, 1.0, Some(1.0));
        assert!((eq.milne() - 0.1).abs() < 1e-15);
        let two = Stencil::new(2.0, 1.0, None);
        assert!((two.milne() - 2.0 / 9.0).abs() < 1e-15);
        assert!((eq.exponent() - 0.25).abs() < 1e-15 && (two.exponent() - 1.0 / 3.0).abs() < 1e-15);
    }
}
