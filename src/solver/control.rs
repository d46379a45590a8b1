//! Error control (docs/numerics.md, "Error control"): the weighted norm of the corrector's
//! local error estimate, the errors of the derived quantities after the end-point evaluation,
//! the wake-resolution indicator, and the next step length. Every scale is relative to the
//! state or to the run itself (its largest force, curvature and c so far), never an absolute
//! constant that a small step could cross.

use super::point::Point;
use super::step::Integrator;
use crate::params::Groups;
use crate::rear::LastCell;

pub mod extremes;
use extremes::ForceResolution;

/// Tolerance factor of the elastic (curvature-energy) group: the bending stress is reported
/// to 0.5 %, and 30 tol keeps it within 0.1 % in the convergence study.
const ELASTIC_FACTOR: f64 = 30.0;
/// Tolerance factor of the force, relative to the run's force scale.
const FORCE_FACTOR: f64 = 3.0;
/// Tolerance factor of the rear point's error (separation variant): with 50 the elastic paper
/// case's rear reversal is at 0.17799 at tolerance 1e-4 (0.2208 without the indicator) and
/// 0.17743 at the default, for 3 % more steps; with 1 the default's steps double (measured with
/// the second-order stepper; the third-order one gives 0.17746 at the default).
const REAR_FACTOR: f64 = 50.0;
/// Tolerance factor of the wake-resolution indicator of the piecewise-linear wake: with 10 the
/// indicator rarely binds (with the second-order stepper the paper case took 147 rigid / 337
/// elastic steps, against 144 / 329 without it; 104 / 252 with the third-order one), yet every
/// case of the convergence study keeps t_end within 2.5e-5 of the tight run (5e-6 with the
/// third-order stepper), contact reversal within 7e-6 (first-order wake without its indicator:
/// 5.6e-4).
const LINEAR_WAKE_FACTOR: f64 = 10.0;
/// The spray-root speed 1 + c_dot above which a fixed step is held in the spray-root position
/// instead of in t (the paper's runs stay below 9 until the last 1 % of c).
pub const FIXED_SPEED: f64 = 10.0;
/// The tolerance a fixed step is held to: the loosest one accepted (`Numerics::TOLERANCE_RANGE`).
/// A step of dt is shortened only where its local error estimate exceeds this, i.e. where dt
/// does not resolve the run at all (a plate of rho_S = 1 kg/m3 lives 0.009 L/U: at dt = 1e-3,
/// nine steps, it came out `wetting_jump` instead of `exit`); everywhere else the steps are dt.
pub const FIXED_GUARD: f64 = 1e-3;
/// Largest growth of the step from one step to the next.
pub const GROWTH: f64 = 4.0;
/// Safety factor of the step-size rule.
const SAFETY: f64 = 0.9;
/// Smallest factor of a rejection.
const SHRINK_MIN: f64 = 0.2;

/// The scales and weights of the error norm, updated at every accepted point.
#[derive(Debug, Clone)]
pub struct Control {
    tol: f64,
    /// Whether the step is fixed (no error control).
    pub fixed: bool,
    /// Curvature weights max(1, lambda_k^2) and velocity weights sqrt(mu / gamma) (the same
    /// energy) of the elastic modes.
    wa: Vec<f64>,
    wv: Vec<f64>,
    /// The run's curvature scale: the largest sqrt(sum lambda^4 a^2) so far, at least the
    /// quasi-static curvature of a unit load on the first elastic mode.
    kappa_ref: f64,
    /// Largest |dv_0/ds| so far (the force scale).
    force_ref: f64,
    /// Largest wetted width l = c - d so far (c in the base model): the exit event's scale.
    pub c_max: f64,
    /// phi~ at the end of the frozen wake, and max(1, |phi~|) there.
    phi_end: f64,
    phi_ref: f64,
    /// The floor of the rigid velocities' scale: max(1, v0), the initial descent speed (the
    /// velocities of a run are of its order; 1 alone would be an absolute threshold where
    /// v0 >> 1).
    v_ref: f64,
    /// The force near its peaks, as the user reads it ([`extremes`]).
    force: ForceResolution,
}

impl Control {
    pub fn new(tol: f64, fixed: bool, lambda: &[f64], groups: &Groups) -> Self {
        let n = lambda.len();
        let wv = (0..n)
            .map(|k| {
                if k < 2 || groups.gamma <= 0.0 {
                    1.0
                } else {
                    (groups.mu / groups.gamma).sqrt()
                }
            })
            .collect();
        Self {
            tol,
            fixed,
            wa: lambda.iter().map(|l| (l * l).max(1.0)).collect(),
            wv,
            kappa_ref: if n > 2 {
                1.0 / (groups.gamma * lambda[2] * lambda[2])
            } else {
                1.0
            },
            force_ref: 0.0,
            c_max: 0.0,
            phi_end: 0.0,
            phi_ref: 1.0,
            v_ref: groups.v0.max(1.0),
            force: ForceResolution::new(groups.mu, groups.kappa),
        }
    }

    /// The weight of an error in the velocity a_dot_k (at a_dot_k = v) as the error norm
    /// counts it: 1 / max(1, v0, |v|) for the rigid modes, the curvature-energy weight over the
    /// run's curvature scale for the elastic ones (the start's acceleration test).
    pub fn velocity_weight(&self, k: usize, v: f64) -> f64 {
        if k < 2 {
            1.0 / v.abs().max(self.v_ref)
        } else {
            self.wv[k] / (ELASTIC_FACTOR * self.kappa_ref)
        }
    }

    /// The tolerance.
    pub fn tolerance(&self) -> f64 {
        self.tol
    }

    /// An error norm (relative to the tolerance) as the step rule counts it: itself under error
    /// control; relative to [`FIXED_GUARD`] with a fixed step.
    pub fn guarded(&self, err: f64) -> f64 {
        if self.fixed {
            err * self.tol / FIXED_GUARD
        } else {
            err
        }
    }

    /// The norm of the corrector's error estimate (Milne-scaled) of an attempt from the
    /// predictor st to the corrector out: t, c and the rigid modes mixed absolute/relative;
    /// the elastic modes as one curvature-energy norm relative to the run's curvature scale.
    pub fn state_error(&self, int: &Integrator, st: &Point, out: &Point) -> f64 {
        let m = int.stencil().milne();
        let tol = self.tol;
        let sc = |x: f64, y: f64| tol * x.abs().max(y.abs()).max(1.0);
        let (a, b) = (&out.y, &st.y);
        let mut err = (m * (a.t - b.t) / sc(a.t, b.t))
            .abs()
            .max((m * (a.c - b.c) / sc(a.c, b.c)).abs());
        let n = a.a.len();
        for i in 0..n.min(2) {
            err = err.max((m * int.ea[i] / sc(a.a[i], b.a[i])).abs());
            let v = a.a_dot[i].abs().max(b.a_dot[i].abs()).max(self.v_ref);
            err = err.max((m * int.ev[i] / (tol * v)).abs());
        }
        if n > 2 {
            let e2: f64 = (2..n)
                .map(|i| (self.wa[i] * int.ea[i]).powi(2) + (self.wv[i] * int.ev[i]).powi(2))
                .sum();
            err = err.max(m * e2.sqrt() / (tol * ELASTIC_FACTOR * self.kappa_ref));
        }
        err
    }

    /// After the end-point evaluation: the errors of the force (dv_0/ds) and of dc/ds,
    /// corrector minus predictor, Milne-scaled; and the wake-resolution indicator.
    /// `last` = g1, g2 of the newest frozen cell; `cell` the open cell's length in xi, (1 +
    /// d_dot) dt (dt at the trailing edge). The indicators of the wake and of the rear point,
    /// which the step rule counts as third-order quantities, are raised to the power that
    /// keeps the rule's response to them when the attempt is of third order (they still
    /// accept at <= 1). With a fixed step every indicator is taken against [`FIXED_GUARD`]
    /// ([`Control::guarded`]) before any power, so that each still binds only past it.
    pub fn end_error(
        &self,
        int: &Integrator,
        st: &Point,
        out: &Point,
        last: Option<LastCell>,
        cell: f64,
    ) -> f64 {
        let (tol, milne) = (self.tol, int.stencil().milne());
        let f_ref = out.dv[0]
            .abs()
            .max(st.dv[0].abs())
            .max(0.1 * self.force_ref)
            .max(1e-300);
        let ef = (milne * (out.dv[0] - st.dv[0]) / (tol * FORCE_FACTOR * f_ref)).abs();
        let ec = (milne * (out.dc - st.dc) / (tol * out.dc.abs().max(1.0))).abs();
        let mut side = self.wake_error(out, last, cell);
        side = side.max(self.guarded(self.force.error(int.stencil(), out, tol)));
        if out.rear.d > 0.0 || st.rear.d > 0.0 {
            // The separation variant (issue 13): its predictor takes the extrapolated rear point,
            // the end point the root, so their difference is the step's error in d, O(h^2);
            // the wetted width is O(1) like c, so the tolerance is on d itself.
            let rear = (out.rear.d - st.rear.d).abs() / (tol * REAR_FACTOR);
            side = side.max(self.guarded(rear));
        }
        let power = 1.0 / (3.0 * int.exponent());
        self.guarded(ef.max(ec)).max(side.powf(power))
    }

    /// The wake cells are the steps, piecewise linear: the jump of the slopes of g1, g2 from
    /// the last frozen cell to the new one times the new cell's length squared (~ g'' dt^3,
    /// the interpolation error of phi~ on the cell), relative to max(1, |phi~|), against the
    /// guard with a fixed step ([`Control::guarded`]), before the power.
    fn wake_error(&self, out: &Point, last: Option<LastCell>, cell: f64) -> f64 {
        let Some(LastCell {
            g: (g1, g2),
            slope: (s1, s2),
        }) = last.filter(|_| cell > 0.0)
        else {
            return 0.0;
        };
        let (o1, o2) = (out.sp.g1_open, out.sp.g2_open);
        let jump = ((o1 - g1) / cell - s1)
            .abs()
            .max(((o2 - g2) / cell - s2).abs());
        self.guarded(jump * cell * cell / (self.tol * LINEAR_WAKE_FACTOR * self.phi_ref))
    }

    /// The step after an accepted one of length sigma with error `err`, ending at the point
    /// p. With a fixed step `dt`: a step of dt in t, dt / tau in s, while the spray root moves
    /// slower than `FIXED_SPEED`; a step of `FIXED_SPEED` dt in the spray-root position where it
    /// runs faster (the approach to a wetting jump, where dt/ds -> 0); reached from the start's
    /// t_1 by growth of at most 4 per step (the extrapolation needs bounded step ratios);
    /// shorter only where the error against [`FIXED_GUARD`] asks for it.
    pub fn grown(&self, sigma: f64, err: f64, exponent: f64, dt: Option<f64>, p: &Point) -> f64 {
        let factor = SAFETY * err.max(1e-10).powf(-exponent);
        match dt {
            Some(dt) => {
                let tau_min = 1.0 / (1.0 + FIXED_SPEED * FIXED_SPEED).sqrt();
                (dt / p.tau.max(tau_min))
                    .min(GROWTH * sigma)
                    .min(sigma * factor)
            }
            None => sigma * factor.min(GROWTH),
        }
    }

    /// The step from the accepted point p, at most `sigma`: while c decreases it may at most
    /// halve in a step (the approach to c = 0 is singular, and a fixed step must not jump
    /// across it).
    pub fn limited(&self, sigma: f64, p: &Point) -> f64 {
        if p.dc < 0.0 {
            sigma.min(0.5 * p.y.c / -p.dc)
        } else {
            sigma
        }
    }

    /// The step after a rejected one with error `err` > 1, for the step rule's `exponent`
    /// (1 / (order + 1), [`Integrator::exponent`]).
    pub fn shrunk(&self, sigma: f64, err: f64, exponent: f64) -> f64 {
        sigma * (SAFETY * err.powf(-exponent)).max(SHRINK_MIN)
    }

    /// The scales at the first point p (its wake cell [0, t_1] frozen).
    pub fn begin(&mut self, p: &Point) {
        self.c_max = p.width();
        self.phi_end = p.sp.g1_open * p.y.t;
        self.phi_ref = self.phi_end.abs().max(1.0);
        self.force.push(p);
    }

    /// Updates the run's scales with the accepted point p (its wake cell frozen, of length
    /// `cell`).
    pub fn observe(&mut self, p: &Point, last: Option<LastCell>, cell: f64) {
        self.force_ref = self.force_ref.max(p.dv[0].abs());
        self.c_max = self.c_max.max(p.width());
        self.phi_end += last.map_or(0.0, |l| l.g.0) * cell;
        self.phi_ref = self.phi_end.abs().max(1.0);
        self.force.push(p);
        let a = &p.y.a;
        if a.len() > 2 {
            let k2: f64 = (2..a.len()).map(|i| (self.wa[i] * a[i]).powi(2)).sum();
            self.kappa_ref = self.kappa_ref.max(k2.sqrt());
        }
    }
}
