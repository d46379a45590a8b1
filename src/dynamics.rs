//! One evaluation of the coupled system at (t, c, a, a_dot): Kutta (9) and Wagner (10) for the
//! newest wake values, d/dt of (11) for c_dot (model.md 2.6), then the modal equations (13)
//! for a_ddot (model.md 2.8).
//!
//! M(c) a_ddot = D(c, c_dot) a_dot + S(c, c_dot) a + b(c, c_dot) Q - mu kappa e_0, with
//! M = mu 1 + m, D = 2n - beta I I^T, S = -gamma diag(lambda^4) - r + beta I J^T, b = -beta I,
//! beta = (1 + c_dot)/(pi c); equivalently the right side is 2 n a_dot - r a - gamma lambda^4 a
//! - beta H I - mu kappa e_0 with H = a_dot.I - a.J + Q.

use crate::fluid::modal::{ModalValues, Part};
use crate::fluid::wake::Wake;
use crate::model::Model;
use crate::params::Groups;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

pub(crate) mod cholesky;
pub use cholesky::{cholesky_in_place, cholesky_solve};

/// The rates and by-products of one evaluation.
#[derive(Debug, Clone)]
pub struct Rates {
    pub c_dot: f64,
    pub a_ddot: DVector<f64>,
    /// H = sum (a_dot_k I_k - a_k J_k) + Q (model.md 2.5): the spray-root strength.
    pub h: f64,
    /// The factor sum a_k dI_k/dc - E/2 multiplying (1 + c_dot) in model.md 2.6.
    pub bracket: f64,
    /// beta = (1 + c_dot) / (pi c).
    pub beta: f64,
    /// Q, the wake integral of (13).
    pub q: f64,
    /// Total vertical hydrodynamic force F_0 (units alpha rho U^2 L).
    pub force: f64,
    /// g1, g2 on the open wake cell [xi_n, t] (0 if none).
    pub g1_open: f64,
    pub g2_open: f64,
    /// Residual of (11), left minus right side: a drift monitor.
    pub wagner_residual: f64,
}

impl Rates {
    pub fn zeros(n: usize) -> Self {
        Self {
            c_dot: 0.0,
            a_ddot: DVector::zeros(n),
            h: 0.0,
            bracket: 0.0,
            beta: 0.0,
            q: 0.0,
            force: 0.0,
            g1_open: 0.0,
            g2_open: 0.0,
            wagner_residual: 0.0,
        }
    }

    pub fn copy_from(&mut self, o: &Rates) {
        self.c_dot = o.c_dot;
        self.a_ddot.copy_from(&o.a_ddot);
        self.h = o.h;
        self.bracket = o.bracket;
        self.beta = o.beta;
        self.q = o.q;
        self.force = o.force;
        self.g1_open = o.g1_open;
        self.g2_open = o.g2_open;
        self.wagner_residual = o.wagner_residual;
    }
}

/// Why an evaluation could not be completed.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// The mass matrix mu 1 + m(c) is not positive definite (it always is for c > 0).
    MassNotPositive,
    /// c outside the tabulated range (0, C_HI].
    WettedLengthOutOfRange(f64),
    /// A non-finite quantity appeared.
    NonFinite(&'static str),
    /// Separation variant: the rear point could not be solved at d (a numerical failure).
    RearPoint { reason: &'static str, d: f64 },
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EvalError::MassNotPositive => write!(f, "mass matrix not positive definite"),
            EvalError::WettedLengthOutOfRange(c) => write!(f, "wetted length c = {c} out of range"),
            EvalError::NonFinite(w) => write!(f, "non-finite {w}"),
            EvalError::RearPoint { reason, d } => write!(f, "rear point: {reason} (d = {d})"),
        }
    }
}

/// The parts of one evaluation before c_dot and a_ddot are formed: what a stepper that treats
/// the structural stiffness implicitly, or that changes the independent variable, needs
/// (docs/numerics.md). With it, 1 + c_dot = -h / bracket, beta = (1 + c_dot) / (pi c) and
/// M(c) a_ddot = r0 - beta h I - gamma lambda^4 a.
#[derive(Debug, Clone)]
pub struct Split {
    /// H = sum (a_dot_k I_k - a_k J_k) + Q (model.md 2.5).
    pub h: f64,
    /// sum a_k dI_k/dc - E/2 (model.md 2.6).
    pub bracket: f64,
    /// Q, the wake integral of (13).
    pub q: f64,
    /// g1, g2 on the open wake cell [xi_n, t] (0 if none).
    pub g1_open: f64,
    pub g2_open: f64,
    /// Residual of (11), left minus right side.
    pub wagner_residual: f64,
    /// Generalised force without the spray-root term and the structural stiffness:
    /// r0 = 2 n a_dot - r a - mu kappa e_0 - C a_dot (C: the damping, `Groups::damping`).
    pub r0: DVector<f64>,
    /// I_k(c): the spray-root term of the generalised force is -beta H I.
    pub i: DVector<f64>,
    /// J_k(c) (for the towing power's spray-root term).
    pub j: DVector<f64>,
    /// The mass matrix M(c) = mu 1 + m(c), column-major, unfactored.
    pub mass: DMatrix<f64>,
}

impl Split {
    pub fn zeros(n: usize) -> Self {
        Self {
            h: 0.0,
            bracket: 0.0,
            q: 0.0,
            g1_open: 0.0,
            g2_open: 0.0,
            wagner_residual: 0.0,
            r0: DVector::zeros(n),
            i: DVector::zeros(n),
            j: DVector::zeros(n),
            mass: DMatrix::zeros(n, n),
        }
    }

    pub fn copy_from(&mut self, o: &Split) {
        self.h = o.h;
        self.bracket = o.bracket;
        self.q = o.q;
        self.g1_open = o.g1_open;
        self.g2_open = o.g2_open;
        self.wagner_residual = o.wagner_residual;
        self.r0.copy_from(&o.r0);
        self.i.copy_from(&o.i);
        self.j.copy_from(&o.j);
        self.mass.copy_from(&o.mass);
    }
}

/// Preallocated scratch of the evaluation.
#[derive(Debug, Clone)]
pub struct Workspace {
    pub vals: ModalValues,
    /// The split evaluation behind [`System::evaluate`].
    pub split: Split,
    /// Cholesky factor of the last mass matrix (scratch).
    chol: DMatrix<f64>,
}

impl Workspace {
    pub fn new(model: &Model) -> Self {
        let n = model.n_modes();
        Self {
            vals: model.table.values(),
            split: Split::zeros(n),
            chol: DMatrix::zeros(n, n),
        }
    }
}

/// The physical system: groups, stiffness gamma lambda_k^4 and the shared model.
pub struct System<'m> {
    pub model: &'m Model,
    pub groups: Groups,
    /// gamma lambda_k^4.
    pub stiffness: Vec<f64>,
    /// 2 zeta mu omega_k (empty when undamped; [`Groups::damping`]).
    pub damping: Vec<f64>,
}

fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y.iter()).map(|(x, y)| x * y).sum()
}

impl<'m> System<'m> {
    pub fn new(model: &'m Model, groups: Groups) -> Self {
        let stiffness: Vec<f64> = (0..model.n_modes())
            .map(|k| groups.gamma * model.modes.lambda(k).powi(4))
            .collect();
        Self {
            model,
            damping: groups.damping(&stiffness),
            groups,
            stiffness,
        }
    }

    /// Plate energy E_p = (mu/2) sum a_dot^2 + (gamma/2) sum lambda^4 a^2 + mu kappa a_0
    /// (model.md 2.11).
    pub fn plate_energy(&self, a: &DVector<f64>, a_dot: &DVector<f64>) -> f64 {
        let g = &self.groups;
        let kinetic = 0.5 * g.mu * a_dot.norm_squared();
        let strain: f64 = 0.5
            * self
                .stiffness
                .iter()
                .zip(a.iter())
                .map(|(s, a)| s * a * a)
                .sum::<f64>();
        kinetic + strain + g.mu * g.kappa * a[0]
    }

    /// The split evaluation at (t, c, a, a_dot) with the frozen `wake` (ending at or before t):
    /// Kutta (9) and Wagner (10) for the open cell, H, the bracket of model.md 2.6, the non-stiff
    /// generalised force r0 and the mass matrix. Evaluates only the `Part::Dynamics` entries of
    /// the table into `ws.vals`; nothing is divided by the bracket, so this is finite through
    /// the wetting jump (bracket -> 0).
    #[allow(clippy::too_many_arguments)] // the state (t, c, a, a_dot) is spelt out as in [P]
    pub fn evaluate_split(
        &self,
        t: f64,
        c: f64,
        a: &DVector<f64>,
        a_dot: &DVector<f64>,
        wake: &Wake,
        ws: &mut Workspace,
        out: &mut Split,
    ) -> Result<(), EvalError> {
        self.split_with(t, c, a, a_dot, wake, ws, out, Part::Dynamics)
    }

    #[allow(clippy::too_many_arguments)]
    fn split_with(
        &self,
        t: f64,
        c: f64,
        a: &DVector<f64>,
        a_dot: &DVector<f64>,
        wake: &Wake,
        ws: &mut Workspace,
        out: &mut Split,
        part: Part,
    ) -> Result<(), EvalError> {
        if !(c > 0.0 && c <= self.model.table.c_hi) {
            return Err(EvalError::WettedLengthOutOfRange(c));
        }
        let g = &self.groups;
        self.model.table.eval_into(c, part, &mut ws.vals);
        let v = &ws.vals;
        let (a_s, ad_s) = (a.as_slice(), a_dot.as_slice());
        let mut sums = wake.sums(t, c);
        // Kutta (9) and Wagner (10) for the open cell's new node values: their weights are
        // sums.open (g1) and sums.open2 (g2).
        let (g1, g2) = if t > wake.end() {
            let kutta_rhs = dot(v.p(), ad_s) - dot(v.p_prime(), a_s);
            let w10_rhs = dot(v.p(), a_s);
            let (w, w2) = (sums.open, sums.open2);
            let g1 = (kutta_rhs - sums.kutta) / w[0];
            let g2 = (w10_rhs - sums.wagner10 - g1 * w[2]) / w2[0];
            sums.close_open_cell(g1, g2);
            (g1, g2)
        } else {
            (0.0, 0.0)
        };
        let h = dot(v.i(), ad_s) - dot(v.j(), a_s) + sums.q;
        let bracket = dot(v.di_dc(), a_s) - 0.5 * sums.e;
        if !(h.is_finite() && bracket.is_finite()) {
            return Err(EvalError::NonFinite("spray-root strength H"));
        }
        out.mass.copy_from(&v.added_mass());
        for k in 0..out.mass.nrows() {
            out.mass[(k, k)] += g.mu;
        }
        out.r0.gemv(2.0, &v.n(), a_dot, 0.0);
        out.r0.gemv(-1.0, &v.r(), a, 1.0);
        out.r0[0] -= g.mu * g.kappa;
        crate::params::damp(&self.damping, ad_s, out.r0.as_mut_slice());
        out.i.copy_from_slice(v.i());
        out.j.copy_from_slice(v.j());
        out.h = h;
        out.bracket = bracket;
        out.q = sums.q;
        out.g1_open = g1;
        out.g2_open = g2;
        out.wagner_residual = sums.wagner11 + dot(v.i(), a_s);
        Ok(())
    }

    /// Evaluates the rates at (t, c, a, a_dot) with the frozen `wake` (ending at or before t).
    /// If t is beyond the wake's end, the open cell [end, t] is solved from (9) and (10) and
    /// returned in `out.g1_open`, `out.g2_open` (the caller freezes it when the step is final).
    /// Leaves the `Part::Core` table entries at c in `ws.vals` (for [`System::towing_power`]).
    #[allow(clippy::too_many_arguments)] // the state (t, c, a, a_dot) is spelt out as in [P]
    pub fn evaluate(
        &self,
        t: f64,
        c: f64,
        a: &DVector<f64>,
        a_dot: &DVector<f64>,
        wake: &Wake,
        ws: &mut Workspace,
        out: &mut Rates,
    ) -> Result<(), EvalError> {
        let g = &self.groups;
        let mut sp = std::mem::replace(&mut ws.split, Split::zeros(0));
        let r = self.split_with(t, c, a, a_dot, wake, ws, &mut sp, Part::Core);
        let r = r.and_then(|()| {
            let one_plus_c_dot = -sp.h / sp.bracket;
            let beta = one_plus_c_dot / (PI * c);
            if !one_plus_c_dot.is_finite() {
                return Err(EvalError::NonFinite("contact-point speed 1 + c_dot"));
            }
            // Right side of (13), then M a_ddot = rhs by Cholesky.
            let n = a.len();
            for k in 0..n {
                out.a_ddot[k] = sp.r0[k] - self.stiffness[k] * a[k] - beta * sp.h * sp.i[k];
            }
            ws.chol.copy_from(&sp.mass);
            if !cholesky_in_place(n, ws.chol.as_mut_slice()) {
                return Err(EvalError::MassNotPositive);
            }
            cholesky_solve(n, ws.chol.as_slice(), out.a_ddot.as_mut_slice());
            if out.a_ddot.iter().any(|x| !x.is_finite()) {
                return Err(EvalError::NonFinite("modal acceleration"));
            }
            out.c_dot = one_plus_c_dot - 1.0;
            out.h = sp.h;
            out.bracket = sp.bracket;
            out.beta = beta;
            out.q = sp.q;
            // F_0 from the heave equation: mu a_ddot_0 + mu kappa (lambda_0 = 0).
            out.force = g.mu * (out.a_ddot[0] + g.kappa);
            out.g1_open = sp.g1_open;
            out.g2_open = sp.g2_open;
            out.wagner_residual = sp.wagner_residual;
            Ok(())
        });
        ws.split = sp;
        r
    }

    /// Towing power P_tow = int p zeta_s ds = sum_k a_k G_k with G_k = int p psi_k' ds
    /// = -(n^T a_ddot)_k + 2 (q a_dot)_k - (w a)_k - beta H J_k (model.md 2.11).
    /// `ws.vals` must hold the core entries at c (as left by `evaluate`).
    pub fn towing_power(
        &self,
        ws: &Workspace,
        a: &DVector<f64>,
        a_dot: &DVector<f64>,
        r: &Rates,
    ) -> f64 {
        let v = &ws.vals;
        let (nm, qm, wm) = (v.n(), v.q(), v.w());
        let n = a.len();
        let mut p = 0.0;
        for k in 0..n {
            let mut gk = -r.beta * r.h * v.j()[k];
            for j in 0..n {
                gk += -nm[(j, k)] * r.a_ddot[j] + 2.0 * qm[(k, j)] * a_dot[j] - wm[(k, j)] * a[j];
            }
            p += a[k] * gk;
        }
        p
    }

    /// The towing power scaled by a factor tau (e.g. dt/ds of a time transformation):
    /// tau P_tow = sum_k a_k [-(n^T acc)_k + tau (2 q a_dot - w a)_k - bh J_k] with acc =
    /// tau a_ddot and bh = tau beta H, finite where a_ddot and beta are not (tau = 1: P_tow).
    /// Evaluates the `Part::Towing` entries at `ws.vals.c`: call it right after
    /// [`System::evaluate_split`] at the same state.
    pub fn towing_power_scaled(
        &self,
        ws: &mut Workspace,
        a: &[f64],
        a_dot: &[f64],
        acc: &[f64],
        tau: f64,
        bh: f64,
    ) -> f64 {
        let c = ws.vals.c;
        self.model.table.eval_into(c, Part::Towing, &mut ws.vals);
        let v = &ws.vals;
        let (nm, qm, wm) = (v.n(), v.q(), v.w());
        let n = a.len();
        let mut p = 0.0;
        for k in 0..n {
            let mut gk = -bh * v.j()[k];
            for j in 0..n {
                gk +=
                    -nm[(j, k)] * acc[j] + tau * (2.0 * qm[(k, j)] * a_dot[j] - wm[(k, j)] * a[j]);
            }
            p += a[k] * gk;
        }
        p
    }
}
