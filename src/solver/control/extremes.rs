//! The resolution of the loads a user reads (issue 22): the hydrodynamic force
//! F_0 = mu (a_ddot_0 + kappa) (model.md 2.8) near its largest values, as the step rule sees it. The state's error
//! norm bounds dv_0/ds, which stays smooth in s where the spray root nearly jumps (tau = dt/ds
//! falls to ~1e-3 and recovers: a near-miss of the bracket of model.md 2.6); F is dv_0/ds over
//! tau and spikes there, narrower than the steps the state needs. The indicator is the new
//! point's F against the quadratic through the last three accepted points, extrapolated to it
//! (~ F''' sigma^3, a third-order quantity like the wake's), relative to the run's largest
//! force: the parabola that locates the peak ([`crate::solver::monitors`]) is then accurate to
//! a small share of it.

use crate::solver::adams::Stencil;
use crate::solver::point::Point;

/// Tolerance factor of the force's resolution, relative to the run's largest force: with 2000
/// the extrapolation difference is held to 4e-3 of the peak at the default tolerance 2e-6,
/// whose interpolation error on the step (the parabola the peak is located by) is ~1/16 of it,
/// within the located peak's bound ([`crate::solver::monitors::LOCATED_REL`]). The paper case
/// takes 255 elastic steps with it (252 without; 325, with 104 rejections, at 500, where the
/// elastic modes' vibration in F binds).
pub const FORCE_RESOLUTION_FACTOR: f64 = 2000.0;
/// Only where the force is at least this share of the run's largest so far is the indicator
/// applied ("near the extremes"): the rest of the run is held by the state's error norm.
pub const NEAR_PEAK: f64 = 0.25;
/// Nor where the force changes over the step by less than (2000 tol)^(2/3) of the run's
/// largest (2.5e-2 at the default, 1.2e-3 at 2e-8): no spike is straddled there (near a
/// maximum a change d per step leaves the parabola's vertex ~ d^(3/2) off, the indicator's own
/// bound), and the rest is the stiff modes' vibration in F, which no step resolves relative to
/// the peak. Without this bound the D = 1e12 N m paper plate crawled to the step bound at
/// tolerance 2e-8 (29 453 steps to t = 0.37); with it, 5700 steps to the end (5114 without the
/// indicator; 5125 with a fixed 1e-2, which left the top of a resolved spike 1.4e-4 off at
/// 1e-9). D = 1e10 N m at the default: 764 steps without the bound, 522 with it and before.
pub fn step_change(tol: f64) -> f64 {
    (FORCE_RESOLUTION_FACTOR * tol).powf(2.0 / 3.0)
}
/// Below this dt/ds the spray root is at a wetting jump, where F grows without bound like 1/tau
/// (model.md 2.6) and no step resolves it: the indicator would shrink the steps geometrically
/// towards the singularity instead of letting the event be found. 1e-4 is 1 + c_dot = 1e4,
/// ten times faster than the sharpest near-miss of the shipped maps (1 + c_dot = 1.4e3, steel h
/// 10 mm, V 5.5 m/s).
pub const TAU_FLOOR: f64 = 1e-4;

/// The accepted forces the indicator extrapolates, and the run's largest.
#[derive(Debug, Clone, Copy)]
pub struct ForceResolution {
    mu: f64,
    kappa: f64,
    /// F at the accepted points n, n-1, n-2.
    f: [f64; 3],
    f_max: f64,
}

impl ForceResolution {
    /// No points yet; F = 0 at t = 0.
    pub fn new(mu: f64, kappa: f64) -> Self {
        Self {
            mu,
            kappa,
            f: [0.0; 3],
            f_max: 0.0,
        }
    }

    /// F_0 at the evaluated point p (NaN where tau <= 0).
    pub fn force(&self, p: &Point) -> f64 {
        if p.tau > 0.0 {
            self.mu * (p.dv[0] / p.tau + self.kappa)
        } else {
            f64::NAN
        }
    }

    /// The accepted point p becomes point n.
    pub fn push(&mut self, p: &Point) {
        self.push_force(self.force(p));
    }

    /// The accepted force f becomes point n's (a non-finite one repeats the last).
    pub fn push_force(&mut self, f: f64) {
        let f = if f.is_finite() { f } else { self.f[0] };
        self.f = [f, self.f[0], self.f[1]];
        self.f_max = self.f_max.max(f.abs());
    }

    /// The indicator of an attempt with the stencil `fit` ending at the evaluated point `out`,
    /// relative to `tol` (accepted at <= 1); 0 before the third step, away from the peak, and
    /// at a wetting jump.
    pub(crate) fn error(&self, fit: &Stencil, out: &Point, tol: f64) -> f64 {
        if out.tau > TAU_FLOOR {
            self.error_of(fit, self.force(out), tol)
        } else {
            0.0
        }
    }

    /// The indicator of an attempt ending at the force f_new (not at a wetting jump).
    pub(crate) fn error_of(&self, fit: &Stencil, f_new: f64, tol: f64) -> f64 {
        if !fit.third() || !f_new.is_finite() {
            return 0.0;
        }
        let (b, c) = fit.extrapolated(self.f[0], self.f[1], self.f[2]);
        let scale = f_new.abs().max(self.f_max).max(f64::MIN_POSITIVE);
        let change = (f_new - self.f[0]).abs();
        if f_new.abs() < NEAR_PEAK * self.f_max || change < step_change(tol) * self.f_max {
            return 0.0;
        }
        extrapolation_error(
            self.f[0] + b + c,
            f_new,
            scale,
            FORCE_RESOLUTION_FACTOR * tol,
        )
    }
}

/// |new - extrapolated| / (rel scale).
pub fn extrapolation_error(extrapolated: f64, new: f64, scale: f64, rel: f64) -> f64 {
    ((new - extrapolated) / (rel * scale)).abs()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::monitors::{resolved, Track};

    /// A Lorentzian spike of height 1 and half-width 1e-3 at s = 0.5037 on a slow ramp (0.01 +
    /// 0.01 s), stepped from s = 0 by the step rule of the state's error norm as it responds to
    /// this indicator (safety 0.9, growth at most 4, a third-order quantity with the step
    /// exponent 1/4: the factor e^(-1/3)), at most 0.01, ten times the spike's half-width (the
    /// step the state's error norm would take: the spike is narrower than it); the accepted
    /// samples go to the peak's [`Track`].
    fn stepped(tol: f64) -> (crate::solver::monitors::Located, usize) {
        let f = |s: f64| 1.0 / (1.0 + ((s - 0.5037) / 1e-3).powi(2)) + 0.01 + 0.01 * s;
        let mut res = ForceResolution::new(1.0, 0.0);
        let mut track = Track::default();
        let (mut s, mut sig, mut sig_prev, mut sig_prev2) = (0.0, 0.01, 0.01, 0.01);
        for _ in 0..3 {
            res.push_force(f(s));
            track.sample(s, s, f(s), s, 1.0);
            s += sig;
        }
        s -= sig;
        let mut steps = 0;
        while s < 1.0 && steps < 100_000 {
            let fit = Stencil::new(sig, sig_prev, Some(sig_prev2));
            let e = res.error_of(&fit, f(s + sig), tol);
            let factor = 0.9 * e.max(1e-10).powf(-1.0 / 3.0);
            if e > 1.0 {
                sig *= factor.max(0.2);
                continue;
            }
            s += sig;
            steps += 1;
            res.push_force(f(s));
            track.sample(s, s, f(s), s, 1.0);
            (sig_prev2, sig_prev) = (sig_prev, sig);
            sig = (sig * factor.min(4.0)).min(0.01);
        }
        (track.value(), steps)
    }

    #[test]
    fn a_spike_narrower_than_the_step_is_found_to_1e_6_of_its_height() {
        // The spike's top is 1 + 0.01 + 0.01 x 0.5037 (the ramp adds 1e-4 of slope at the top,
        // which moves it by ~1e-10). At tolerance 1e-9 the extrapolation difference is held to
        // 2e-6 of the peak near it, and the located maximum (the cubic through four samples)
        // lands within 1e-6 of the height; flagged converged.
        let top = 1.0 + 0.01 + 0.01 * 0.5037;
        let (l, steps) = stepped(1e-9);
        assert!(
            ((l.v - top) / top).abs() < 1e-6,
            "{l:?} after {steps} steps"
        );
        assert!((l.t - 0.5037).abs() < 1e-5, "{l:?}");
        assert!(resolved(&l, 1e-9), "{l:?}");
        // At the default 2e-6 (4e-3 of the peak per step) it is found to the located bound
        // (1e-3, `monitors::LOCATED_REL`) and flagged so.
        let (l, _) = stepped(2e-6);
        assert!(
            ((l.v - top) / top).abs() < 1e-3 && resolved(&l, 2e-6),
            "{l:?}"
        );
    }

    #[test]
    fn a_spike_the_tolerance_cannot_resolve_is_flagged() {
        // At tolerance 1e-3 (the loosest; the guard of a fixed step) the indicator asks for 2
        // of the peak per step: nothing is refined, the steps of 0.01 straddle the spike, the
        // located value is 8 % of its height, and the cubic term (2.4 % of the located value,
        // against the 1e-3 allowed) flags it as not converged.
        let top = 1.0 + 0.01 + 0.01 * 0.5037;
        let (l, _) = stepped(1e-3);
        assert!(l.v < 0.5 * top && !resolved(&l, 1e-3), "{l:?}");
        // The same with the conditioning left out (a fixed step: tol NaN).
        assert!(!resolved(&l, f64::NAN), "{l:?}");
        // Converged where resolved but conditioned by a near-miss of a wetting jump: a peak
        // at 1 + c_dot = 1e3 at the default tolerance (4 x 2e-6 x 1e3 = 8e-3 > 2.5e-3).
        let (mut l, _) = stepped(2e-6);
        assert!(resolved(&l, 2e-6));
        l.speed = 1e3;
        assert!(!resolved(&l, 2e-6) && resolved(&l, 2e-8), "{l:?}");
    }
}
