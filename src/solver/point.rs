//! One evaluated point of a run: the state with its derivatives with respect to the independent
//! variable s (docs/numerics.md, "Independent variable").
//!
//! Under error control s is the arc length of the spray-root path in the (t, t + c) plane,
//! ds = sqrt(1 + (1 + c_dot)^2) dt. With 1 + c_dot = -H/B (model.md 2.6) every derivative with
//! respect to s is finite through the wetting jump (B -> 0, c_dot -> infinity) and through
//! contact reversal (H -> 0): tau = dt/ds = B / sqrt(B^2 + H^2), dc/ds = (-H - B) / sqrt(B^2 +
//! H^2), and tau beta = -H / (pi c sqrt(B^2 + H^2)). With a fixed step s is t itself (tau = 1).

use super::step::State;
use crate::dynamics::{cholesky_in_place, cholesky_solve, EvalError, Split};
use crate::params::Groups;
pub use crate::rear::Rear;
use crate::rear::RearLaw;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// The independent variable of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variable {
    /// The arc length of the spray-root path (error control).
    ArcLength,
    /// The time t (fixed steps).
    Time,
}

/// A state and its evaluation.
#[derive(Debug, Clone)]
pub struct Point {
    pub y: State,
    pub sp: Split,
    /// The rear end of the wetted part.
    pub rear: Rear,
    /// dt/ds.
    pub tau: f64,
    /// dc/ds.
    pub dc: f64,
    /// tau beta = tau (1 + c_dot) / (pi l), l = c - d the wetted width.
    pub tb: f64,
    /// The non-stiff generalised force times tau: tau r0 - tau beta H I.
    pub fs: DVector<f64>,
    /// dv/ds = M^-1 (fs - tau K a), v = a_dot.
    pub dv: DVector<f64>,
    /// Cholesky factor of M(c) (lower triangle).
    pub chol: DMatrix<f64>,
}

impl Point {
    pub fn new(n: usize) -> Self {
        Self {
            y: State {
                t: 0.0,
                c: 0.0,
                a: DVector::zeros(n),
                a_dot: DVector::zeros(n),
            },
            sp: Split::zeros(n),
            rear: Rear::EDGE,
            tau: 0.0,
            dc: 0.0,
            tb: 0.0,
            fs: DVector::zeros(n),
            dv: DVector::zeros(n),
            chol: DMatrix::zeros(n, n),
        }
    }

    pub fn copy_from(&mut self, o: &Point) {
        self.y.t = o.y.t;
        self.y.c = o.y.c;
        self.y.a.copy_from(&o.y.a);
        self.y.a_dot.copy_from(&o.y.a_dot);
        self.sp.copy_from(&o.sp);
        self.rear = o.rear;
        self.tau = o.tau;
        self.dc = o.dc;
        self.tb = o.tb;
        self.fs.copy_from(&o.fs);
        self.dv.copy_from(&o.dv);
        self.chol.copy_from(&o.chol);
    }

    /// Evaluates the flow at `self.y` (and its rear point) and the derivatives with respect to
    /// s (`stiffness` = gamma lambda_k^4).
    pub fn evaluate<F: RearLaw>(
        &mut self,
        flow: &mut F,
        stiffness: &[f64],
        var: Variable,
    ) -> Result<(), EvalError> {
        self.rear = flow.evaluate(&self.y, &mut self.sp)?;
        // The wetted width l = c - d (c in the base model, where d = 0).
        let (b, h, c) = (self.sp.bracket, self.sp.h, self.y.c - self.rear.d);
        match var {
            Variable::Time => {
                self.tau = 1.0;
                self.dc = -h / b - 1.0;
                self.tb = -h / b / (PI * c);
            }
            Variable::ArcLength => {
                let r = b.hypot(h);
                self.tau = b / r;
                self.dc = (-h - b) / r;
                self.tb = -h / (PI * c * r);
            }
        }
        let n = self.fs.len();
        let (tau, tb) = (self.tau, self.tb);
        for (k, &kk) in stiffness.iter().enumerate().take(n) {
            self.fs[k] = tau * self.sp.r0[k] - tb * h * self.sp.i[k];
            self.dv[k] = self.fs[k] - tau * kk * self.y.a[k];
        }
        self.chol.copy_from(&self.sp.mass);
        if !cholesky_in_place(n, self.chol.as_mut_slice()) {
            return Err(EvalError::MassNotPositive);
        }
        cholesky_solve(n, self.chol.as_slice(), self.dv.as_mut_slice());
        if !(self.dc.is_finite() && self.tb.is_finite()) {
            return Err(EvalError::NonFinite("contact-point speed 1 + c_dot"));
        }
        if !self.dv.iter().all(|x| x.is_finite()) {
            return Err(EvalError::NonFinite("modal acceleration"));
        }
        Ok(())
    }

    /// 1 + c_dot = -H / B (infinite at the wetting jump).
    pub fn one_plus_c_dot(&self) -> f64 {
        -self.sp.h / self.sp.bracket
    }

    /// a_ddot_k = (dv/ds)_k / tau.
    pub fn a_ddot(&self, k: usize) -> f64 {
        self.dv[k] / self.tau
    }

    /// The wetted width l = c - d.
    pub fn width(&self) -> f64 {
        self.y.c - self.rear.d
    }

    /// The hydrodynamic force F_0 = mu (a_ddot_0 + kappa) (lambda_0 = 0; model.md 2.8).
    pub fn force(&self, g: &Groups) -> f64 {
        g.mu * (self.a_ddot(0) + g.kappa)
    }

    /// beta H, the coefficient of the singular pressure (model.md 2.7).
    pub fn beta_h(&self) -> f64 {
        self.tb / self.tau * self.sp.h
    }

    /// dt/ds times the jet power (1 + c_dot) H^2 / (2 pi c) (model.md 2.11).
    pub fn jet_power_scaled(&self) -> f64 {
        0.5 * self.tb * self.sp.h * self.sp.h
    }
}
