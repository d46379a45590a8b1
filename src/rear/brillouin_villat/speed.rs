//! The rear point's speed 1 + d_dot from its accepted positions: the reversal's event function
//! (model-bv.md BV10, BV11) and the step bound of its approach.

use super::{BrillouinVillat, APPROACH_MIN, REAR_MARGIN};
use crate::solver::point::Point;

impl BrillouinVillat<'_> {
    /// d_dot at (t, d): the derivative at t of the parabola through the accepted (t, d) before
    /// the last, the last and (t, d) (the chord from the last where it is the only one),
    /// blended with the last point's own reported d_dot over the first previous step's length
    /// after it, w = (t - t_last)/(t_last - t_before) in [0, 1]: so that the function is
    /// continuous where a step starts (the root of a landing is bracketed from the accepted
    /// point's value), and the root tolerance's noise in d over a short interval, ~1e-10/(t -
    /// t_last), enters with the weight w, i.e. bounded by 1e-10 over the previous step.
    pub(super) fn rear_speed_slope(&self, t: f64, d: f64) -> f64 {
        let (t1, d1) = (self.last.t, self.last.d);
        if (t - t1).abs() <= 1e-12 * t.abs().max(1.0) {
            return self.last.rate;
        }
        match self.before {
            Some((t0, d0)) => {
                let fresh = d0 * (t - t1) / ((t0 - t1) * (t0 - t))
                    + d1 * (t - t0) / ((t1 - t0) * (t1 - t))
                    + d * (2.0 * t - t0 - t1) / ((t - t0) * (t - t1));
                let w = ((t - t1) / (t1 - t0)).clamp(0.0, 1.0);
                w * fresh + (1.0 - w) * self.last.rate
            }
            None => (d - d1) / (t - t1),
        }
    }

    /// While the rear point slows down, the next step reaches at most 1.5 times as far as the
    /// time tau_0 in which its speed 1 + d_dot, extrapolated with its deceleration, would fall
    /// to `REAR_MARGIN` (the reversal's event function's zero): a reversal is then crossed by
    /// the step that reaches it (and landed on), not stepped across when it is shorter than
    /// the steps around it. Never below `APPROACH_MIN` in t: the speed is a difference of
    /// roots each within the root tolerance, so over shorter steps it is noise. The speed and
    /// the deceleration come from the parabola through the last three accepted rear points, in
    /// t; the bound is in s (dt/ds = tau).
    pub(super) fn approach_bound(&self, p: &Point) -> f64 {
        let (Some((t0, d0)), Some((tm, dm))) = (self.before2, self.before) else {
            return f64::INFINITY;
        };
        let (t1, d1) = (self.last.t, self.last.d);
        if self.last.attached || !(t0 < tm && tm < t1) {
            return f64::INFINITY;
        }
        let (k1, k0) = ((d1 - dm) / (t1 - tm), (dm - d0) / (tm - t0));
        let dd = 2.0 * (k1 - k0) / (t1 - t0);
        let speed = 1.0 + k1 + 0.5 * dd * (t1 - tm);
        if !(dd < 0.0 && speed > REAR_MARGIN) || p.tau <= 0.0 {
            return f64::INFINITY;
        }
        (1.5 * (speed - REAR_MARGIN) / -dd).max(APPROACH_MIN) / p.tau
    }
}
