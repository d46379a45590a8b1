//! One evaluation of the variant at (t, c, d, a, a_dot) with the rear point given; model-bv.md
//! BV10 steps 1-6 (TE and BV modes, where (9') holds and C_a = 0):
//!
//! 1. the modal integrals on (d, c) ([`super::table`]);
//! 2. the open cell [wake end, t + d] from (9') and (10') ([`MovingWake`]);
//! 3. Q, E and H;
//! 4. 1 + c_dot from BV4: (1 + c_dot) [sum a_k dI_k/dc - E/2] = -H (d_dot does not enter);
//! 5. a_ddot from the modal equations (M(c, d) = mu 1 + m): M a_ddot = 2 n a_dot - r a
//!    - gamma lambda^4 a + C_b I - mu kappa e_0, C_b = -(1 + c_dot) H/(pi l);
//! 6. P1 (BV3), a function of d alone once the state is given: the rear point's equation.
//!
//! By-products: the residual of (11') (a drift monitor), T_d of BV4 (zero when (10') and (11')
//! hold), the force F_0 = mu (a_ddot_0 + kappa). Nothing here allocates.

use super::patch::PatchValues;
use super::rear;
use super::table::{Part, PatchTable, TableScratch};
use crate::dynamics::Rates;
use crate::fluid::wake::moving::MovingWake;
use crate::params::Groups;
use crate::plate::Modes;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// The rates and by-products of one evaluation on the patch: the trailing edge's [`Rates`]
/// (with l = c - d: beta = (1 + c_dot)/(pi l), C_b = -beta H; g1, g2 the open cell's new node
/// values g1, g3 of [`MovingWake`]; the residual that of (11')), and what the rear point adds.
#[derive(Debug, Clone)]
pub struct BvRates {
    pub base: Rates,
    /// The rear point d the evaluation was made at.
    pub d: f64,
    /// The Brillouin-Villat coefficient P1 (BV3).
    pub p1: f64,
    /// beta = 1/(1 + d_dot) of the open cell.
    pub open_beta: f64,
    /// T_d of BV4 (the factor of 1 + d_dot in d/dt of (11')).
    pub t_d: f64,
}

impl BvRates {
    pub fn zeros(n: usize) -> Self {
        Self {
            base: Rates::zeros(n),
            d: 0.0,
            p1: 0.0,
            open_beta: 0.0,
            t_d: 0.0,
        }
    }

    /// Copies `o` into `self` without allocating.
    pub fn copy_from(&mut self, o: &BvRates) {
        self.base.copy_from(&o.base);
        (self.d, self.p1, self.open_beta, self.t_d) = (o.d, o.p1, o.open_beta, o.t_d);
    }
}

/// Why an evaluation could not be completed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StageError {
    /// The patch is not 0 <= d < c <= c_hi.
    PatchOutOfRange { d: f64, c: f64 },
    /// The rear point is not beyond the frozen wake: the newest cell would have 1 + d_dot <= 0.
    RearBehindWake { a: f64, wake_end: f64 },
    /// mu 1 + m is not positive definite.
    MassNotPositive,
    /// A non-finite quantity appeared.
    NonFinite(&'static str),
}

impl std::fmt::Display for StageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StageError::PatchOutOfRange { d, c } => {
                write!(f, "wetted patch d = {d}, c = {c} out of range")
            }
            StageError::RearBehindWake { a, wake_end } => {
                write!(f, "rear point {a} not beyond the wake's end {wake_end}")
            }
            StageError::MassNotPositive => f.write_str("mass matrix not positive definite"),
            StageError::NonFinite(w) => write!(f, "non-finite {w}"),
        }
    }
}

/// Preallocated scratch of the evaluation.
#[derive(Debug, Clone)]
pub struct BvWorkspace {
    pub vals: PatchValues,
    pub scratch: TableScratch,
    mass: DMatrix<f64>,
    rhs: DVector<f64>,
}

/// The physical system of the variant: groups, stiffness and the shared patch table.
pub struct BvSystem<'m> {
    pub table: &'m PatchTable,
    pub groups: Groups,
    /// gamma lambda_k^4.
    pub stiffness: Vec<f64>,
    /// 2 zeta mu omega_k (empty when undamped; [`Groups::damping`]).
    pub damping: Vec<f64>,
}

fn dot(x: &[f64], y: &DVector<f64>) -> f64 {
    x.iter().zip(y.iter()).map(|(x, y)| x * y).sum()
}

impl<'m> BvSystem<'m> {
    pub fn new(table: &'m PatchTable, modes: &Modes, groups: Groups) -> Self {
        let stiffness: Vec<f64> = (0..modes.len())
            .map(|k| groups.gamma * modes.lambda(k).powi(4))
            .collect();
        Self {
            table,
            damping: groups.damping(&stiffness),
            groups,
            stiffness,
        }
    }

    pub fn workspace(&self) -> BvWorkspace {
        let n = self.table.layout.n;
        let (vals, scratch) = self.table.values();
        BvWorkspace {
            vals,
            scratch,
            mass: DMatrix::zeros(n, n),
            rhs: DVector::zeros(n),
        }
    }

    /// Evaluates the rates at (t, c, d, a, a_dot) with the frozen `wake`; the open cell
    /// [wake end, t + d] is solved into `out.g1_open`, `out.g2_open` (its g1, g3; frozen by the
    /// caller).
    #[allow(clippy::too_many_arguments)] // the state (t, c, d, a, a_dot) spelt out as in BV10
    pub fn evaluate(
        &self,
        t: f64,
        c: f64,
        d: f64,
        a: &DVector<f64>,
        a_dot: &DVector<f64>,
        wake: &MovingWake,
        ws: &mut BvWorkspace,
        out: &mut BvRates,
    ) -> Result<(), StageError> {
        if !(d >= 0.0 && d < c && c <= self.table.c_hi) {
            return Err(StageError::PatchOutOfRange { d, c });
        }
        let (a_pt, wake_end) = (t + d, wake.end().0);
        if a_pt <= wake_end {
            return Err(StageError::RearBehindWake { a: a_pt, wake_end });
        }
        let l = c - d;
        self.table
            .eval_into(d, c, Part::Core, &mut ws.vals, &mut ws.scratch);
        let v = &ws.vals;
        let mut sums = wake.sums(t, d, l);
        let r9 = dot(v.p(), a_dot) - dot(v.p_prime(), a);
        let (g1, g3) = sums.solve_open_cell(r9, dot(v.p(), a));
        let h = dot(v.i(), a_dot) - dot(v.j(), a) + sums.q();
        let bracket = dot(v.di_dc(), a) - 0.5 * sums.e();
        let one_plus_c_dot = -h / bracket;
        if !(one_plus_c_dot.is_finite() && h.is_finite()) {
            return Err(StageError::NonFinite("contact-point speed 1 + c_dot"));
        }
        let beta = one_plus_c_dot / (PI * l);
        self.accelerations(a, a_dot, beta * h, ws)?;
        let r = &mut out.base;
        r.a_ddot.copy_from(&ws.rhs);
        if r.a_ddot.iter().any(|x| !x.is_finite()) {
            return Err(StageError::NonFinite("modal acceleration"));
        }
        let v = &ws.vals;
        let (sa, sad, sadd) = (a.as_slice(), a_dot.as_slice(), r.a_ddot.as_slice());
        out.p1 = rear::p1(v, sa, sad, sadd, one_plus_c_dot, h);
        r.c_dot = one_plus_c_dot - 1.0;
        (r.h, r.bracket, r.beta, r.q) = (h, bracket, beta, sums.q());
        r.force = self.groups.mu * (r.a_ddot[0] + self.groups.kappa);
        (r.g1_open, r.g2_open) = (g1, g3);
        r.wagner_residual = sums.wagner11() + dot(v.i(), a);
        (out.d, out.open_beta) = (d, sums.open_beta);
        out.t_d = 0.5 * sums.s0() + dot(v.di_dd(), a);
        Ok(())
    }

    /// Solves (mu 1 + m) a_ddot = 2 n a_dot - r a - K a - C a_dot - beta H I - mu kappa e_0
    /// into ws.rhs (C the structural damping, model-bv-retreat.md R6).
    fn accelerations(
        &self,
        a: &DVector<f64>,
        a_dot: &DVector<f64>,
        beta_h: f64,
        ws: &mut BvWorkspace,
    ) -> Result<(), StageError> {
        let g = &self.groups;
        let v = &ws.vals;
        ws.mass.copy_from(&v.added_mass());
        for k in 0..ws.mass.nrows() {
            ws.mass[(k, k)] += g.mu;
        }
        ws.rhs.gemv(2.0, &v.n(), a_dot, 0.0);
        ws.rhs.gemv(-1.0, &v.r(), a, 1.0);
        for (k, r) in ws.rhs.iter_mut().enumerate() {
            *r += -self.stiffness[k] * a[k] - beta_h * v.i()[k];
        }
        ws.rhs[0] -= g.mu * g.kappa;
        crate::params::damp(&self.damping, a_dot.as_slice(), ws.rhs.as_mut_slice());
        let mass = std::mem::replace(&mut ws.mass, DMatrix::zeros(0, 0));
        match nalgebra::linalg::Cholesky::new(mass) {
            Some(ch) => {
                ch.solve_mut(&mut ws.rhs);
                ws.mass = ch.unpack();
                Ok(())
            }
            None => {
                let n = ws.rhs.len();
                ws.mass = DMatrix::zeros(n, n);
                Err(StageError::MassNotPositive)
            }
        }
    }

    /// Towing power P_tow = int p zeta_s ds = sum_k a_k G_k, G_k = int p psi_k' = -(n^T a_ddot)_k
    /// \+ 2 (q a_dot)_k - (w a)_k + C_b J_k (BV8; C_a = 0). `ws.vals` must hold the core entries
    /// at the rates' (d, c) (as `evaluate` leaves them).
    pub fn towing_power(
        &self,
        ws: &BvWorkspace,
        a: &DVector<f64>,
        a_dot: &DVector<f64>,
        r: &BvRates,
    ) -> f64 {
        let v = &ws.vals;
        let (nm, qm, wm) = (v.n(), v.q(), v.w());
        let r = &r.base;
        let c_b = -r.beta * r.h;
        let mut p = 0.0;
        for k in 0..a.len() {
            let mut gk = c_b * v.j()[k];
            for j in 0..a.len() {
                gk += -nm[(j, k)] * r.a_ddot[j] + 2.0 * qm[(k, j)] * a_dot[j] - wm[(k, j)] * a[j];
            }
            p += a[k] * gk;
        }
        p
    }

    /// Plate energy E_p = (mu/2)|a_dot|^2 + (gamma/2) sum lambda^4 a^2 + mu kappa a_0 (BV8).
    pub fn plate_energy(&self, a: &DVector<f64>, a_dot: &DVector<f64>) -> f64 {
        let g = &self.groups;
        let strain: f64 = self
            .stiffness
            .iter()
            .zip(a.iter())
            .map(|(s, a)| s * a * a)
            .sum();
        0.5 * g.mu * a_dot.norm_squared() + 0.5 * strain + g.mu * g.kappa * a[0]
    }
}
