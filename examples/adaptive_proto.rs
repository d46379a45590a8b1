//! Prototype of the error-controlled time stepper of issue 9, against the library's public API
//! (docs/numerics-issue9-design.md). Run: `cargo run --release --example adaptive_proto`
//! (`-- quick` for the paper case only, `-- cases` for the table without the old-Heun columns).
//!
//! - Integrator: IMEX trapezoidal. The structural stiffness gamma lambda_k^4 a_k is treated by
//!   the trapezoidal rule (implicit, A-stable: no step limit from the top mode), everything else
//!   (hydrodynamics, gravity, c) by Heun's explicit trapezoid. Predictor = IMEX Euler (implicit
//!   in the stiffness), which is also the embedded first-order solution for the error estimate.
//!   Two evaluations per accepted step (predictor stage + the end point, which is the next
//!   step's start), one per rejected step. Both stages see the mass matrix M(c) of their own c.
//! - Independent variable: s, the arc length of the spray-root path in the (t, b = t + c)
//!   plane, ds = sqrt(1 + (1 + c_dot)^2) dt. With 1 + c_dot = -H/B (model.md 2.6),
//!   dt/ds = B / sqrt(B^2 + H^2) and every rate times dt/ds is finite through B -> 0, so the
//!   wetting jump (B = 0, c_dot -> infinity, c ~ sqrt(t* - t)) is a regular root in s.
//! - Error norm: max over components of |y - y_euler| / (tol max(1, |y|)), with elastic
//!   amplitudes weighted by lambda_k^2 (curvature, the bending stress) and elastic velocities by
//!   sqrt(mu/gamma) (the same energy).
//! - Events: sign changes of c - 1, a_1, t - t_max (state components), -H (1 + c_dot, with
//!   B > 0) and B (wetting jump) between accepted points, then the step is redone with the
//!   step length found by the Illinois method, so the run's last step lands on the event.
//!   Exit (c -> 0, where the evaluation is singular) is declared when the local quadratic of
//!   c(t) reaches 0 within the next step; t_end is that root.
//! - Start: the self-similar solution (model.md 2.10) at t_1, with t_1 shrunk until the
//!   deviation of a_ddot from the self-similar one, times t_1/2, is below tol/10 (no absolute
//!   threshold).

// Numerical kernels below advance several arrays index by index in lockstep, and
// comparisons like `!(x > 0.0)` deliberately treat NaN as failure.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::{DMatrix, DVector};
use plate_impact::dynamics::{cholesky_in_place, cholesky_solve, Split, System, Workspace};
use plate_impact::fluid::energy::{bulk_energy, EnergyResolution};
use plate_impact::fluid::modal::Part;
use plate_impact::fluid::self_similar::SelfSimilar;
use plate_impact::fluid::wake::Wake;
use plate_impact::params::Groups;
use plate_impact::{solve, Case, Model, Numerics, Record, Termination};
use std::f64::consts::PI;
use std::time::Instant;

/// Eigen-decomposition of the symmetric n x n matrix `a` (column-major) by cyclic Jacobi:
/// eigenvalues left on the diagonal of `a`, eigenvectors in the columns of `v`.
static SWEEPS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
static BUILDS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

fn jacobi_eigen(n: usize, a: &mut [f64], v: &mut [f64]) {
    v.fill(0.0);
    for i in 0..n {
        v[i + n * i] = 1.0;
    }
    BUILDS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    for _sweep in 0..50 {
        let mut off = 0.0;
        let mut diag = 0.0;
        for j in 0..n {
            diag += a[j + n * j] * a[j + n * j];
            for i in 0..j {
                off += a[i + n * j] * a[i + n * j];
            }
        }
        // Off-diagonal below 1e-12 of the diagonal (relative coupling left in the operator).
        if off <= 1e-24 * diag {
            break;
        }
        SWEEPS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p + n * q];
                if apq.abs() <= 1e-300 {
                    continue;
                }
                let (app, aqq) = (a[p + n * p], a[q + n * q]);
                let theta = (aqq - app) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (akp, akq) = (a[k + n * p], a[k + n * q]);
                    a[k + n * p] = c * akp - s * akq;
                    a[k + n * q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let (apk, aqk) = (a[p + n * k], a[q + n * k]);
                    a[p + n * k] = c * apk - s * aqk;
                    a[q + n * k] = s * apk + c * aqk;
                }
                for k in 0..n {
                    let (vkp, vkq) = (v[k + n * p], v[k + n * q]);
                    v[k + n * p] = c * vkp - s * vkq;
                    v[k + n * q] = s * vkp + c * vkq;
                }
            }
        }
    }
}

/// The structural oscillator K phi = omega^2 Mbar phi for a frozen mass matrix Mbar = L L^T:
/// S = L^-1 K L^-T = U diag(omega^2) U^T; modal coordinates q = U^T L^T a.
#[derive(Clone)]
struct Oscillator {
    n: usize,
    l: Vec<f64>,
    u: Vec<f64>,
    omega: Vec<f64>,
    s: Vec<f64>,
    /// Scratch of the builds.
    tmp: Vec<f64>,
    v: Vec<f64>,
    col: Vec<f64>,
}

impl Oscillator {
    fn new(n: usize) -> Self {
        Self {
            n,
            l: vec![0.0; n * n],
            u: vec![0.0; n * n],
            omega: vec![0.0; n],
            s: vec![0.0; n * n],
            tmp: vec![0.0; n * n],
            v: vec![0.0; n * n],
            col: vec![0.0; n],
        }
    }
    /// The identity (L = U = 1, omega = 0): for a rigid plate (K = 0) every basis is modal.
    fn identity(n: usize) -> Self {
        let mut o = Self::new(n);
        for i in 0..n {
            o.l[i + n * i] = 1.0;
            o.u[i + n * i] = 1.0;
        }
        o
    }

    /// Decomposes for mass `m` (column-major) and diagonal stiffness k, starting the Jacobi
    /// iteration from the eigenvectors `warm` (e.g. the last step's; S is then nearly diagonal).
    fn build_warm(&mut self, m: &[f64], k: &[f64], warm: &[f64]) -> bool {
        if !self.build_s(m, k) {
            return false;
        }
        let n = self.n;
        // S' = W^T S W (column-major: column j of S W is S times column j of W).
        let t = &mut self.tmp;
        for j in 0..n {
            let wj = &warm[n * j..n * j + n];
            let tj = &mut t[n * j..n * j + n];
            tj.fill(0.0);
            for (l, w) in wj.iter().enumerate() {
                for (ti, si) in tj.iter_mut().zip(&self.s[n * l..n * l + n]) {
                    *ti += si * w;
                }
            }
        }
        for j in 0..n {
            let tj = &t[n * j..n * j + n];
            for i in 0..n {
                let wi = &warm[n * i..n * i + n];
                self.s[i + n * j] = wi.iter().zip(tj).map(|(a, b)| a * b).sum::<f64>();
            }
        }
        jacobi_eigen(n, &mut self.s, &mut self.v);
        // U = W V.
        for j in 0..n {
            let uj = &mut self.u[n * j..n * j + n];
            uj.fill(0.0);
            for (l, vl) in self.v[n * j..n * j + n].iter().enumerate() {
                for (ui, wi) in uj.iter_mut().zip(&warm[n * l..n * l + n]) {
                    *ui += wi * vl;
                }
            }
        }
        for i in 0..n {
            self.omega[i] = self.s[i + n * i].max(0.0).sqrt();
        }
        true
    }

    /// Decomposes for mass `m` (column-major) and diagonal stiffness k.
    fn build(&mut self, m: &[f64], k: &[f64]) -> bool {
        if !self.build_s(m, k) {
            return false;
        }
        let n = self.n;
        jacobi_eigen(n, &mut self.s, &mut self.u);
        for i in 0..n {
            self.omega[i] = self.s[i + n * i].max(0.0).sqrt();
        }
        true
    }

    fn build_s(&mut self, m: &[f64], k: &[f64]) -> bool {
        let n = self.n;
        self.l.copy_from_slice(&m[..n * n]);
        if !cholesky_in_place(n, &mut self.l) {
            return false;
        }
        // Zero the strict upper triangle of L.
        for j in 0..n {
            for i in 0..j {
                self.l[i + n * j] = 0.0;
            }
        }
        // S = L^-1 K L^-T: columns e_j -> L^-T e_j, scale by K, L^-1.
        let mut col = std::mem::take(&mut self.col);
        for j in 0..n {
            col.fill(0.0);
            col[j] = 1.0;
            self.lt_solve(&mut col);
            for i in 0..n {
                col[i] *= k[i];
            }
            self.l_solve(&mut col);
            self.s[n * j..n * j + n].copy_from_slice(&col);
        }
        self.col = col;
        // Symmetrise.
        for j in 0..n {
            for i in 0..j {
                let x = 0.5 * (self.s[i + n * j] + self.s[j + n * i]);
                self.s[i + n * j] = x;
                self.s[j + n * i] = x;
            }
        }
        true
    }
    fn l_solve(&self, x: &mut [f64]) {
        let n = self.n;
        for i in 0..n {
            let mut s = x[i];
            for k in 0..i {
                s -= self.l[i + n * k] * x[k];
            }
            x[i] = s / self.l[i + n * i];
        }
    }
    fn lt_solve(&self, x: &mut [f64]) {
        let n = self.n;
        for i in (0..n).rev() {
            let mut s = x[i];
            for k in i + 1..n {
                s -= self.l[k + n * i] * x[k];
            }
            x[i] = s / self.l[i + n * i];
        }
    }
    /// q = U^T L^T x.
    fn to_modal(&self, x: &[f64], q: &mut [f64]) {
        let n = self.n;
        let mut y = [0.0f64; 16];
        for i in 0..n {
            let mut s = 0.0;
            for k in i..n {
                s += self.l[k + n * i] * x[k];
            }
            y[i] = s;
        }
        for j in 0..n {
            let mut s = 0.0;
            for i in 0..n {
                s += self.u[i + n * j] * y[i];
            }
            q[j] = s;
        }
    }
    /// x = L^-T U q.
    fn to_physical(&self, q: &[f64], x: &mut [f64]) {
        let n = self.n;
        for i in 0..n {
            let mut s = 0.0;
            for j in 0..n {
                s += self.u[i + n * j] * q[j];
            }
            x[i] = s;
        }
        self.lt_solve(x);
    }
    /// Forcing in modal coordinates: U^T (L^T dv + tau L^-1 K a).
    fn forcing(&self, dv: &[f64], a: &[f64], k: &[f64], tau: f64, out: &mut [f64]) {
        let n = self.n;
        let mut y = [0.0f64; 16];
        let mut z = [0.0f64; 16];
        for i in 0..n {
            z[i] = k[i] * a[i];
        }
        self.l_solve(&mut z[..n]);
        for i in 0..n {
            let mut s = 0.0;
            for kk in i..n {
                s += self.l[kk + n * i] * dv[kk];
            }
            y[i] = s + tau * z[i];
        }
        for j in 0..n {
            let mut s = 0.0;
            for i in 0..n {
                s += self.u[i + n * j] * y[i];
            }
            out[j] = s;
        }
    }
}

/// phi-function values for the oscillator q' = tau p, p' = -tau w^2 q over sigma:
/// theta = tau w sigma, returns (cos, sin/theta, (1-cos)/theta^2, (theta - sin)/theta^3).
fn osc_fns(theta: f64) -> (f64, f64, f64, f64) {
    if theta.abs() < 1e-2 {
        let t2 = theta * theta;
        (
            1.0 - t2 / 2.0 + t2 * t2 / 24.0,
            1.0 - t2 / 6.0 + t2 * t2 / 120.0,
            0.5 - t2 / 24.0 + t2 * t2 / 720.0,
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0,
        )
    } else {
        let (s, c) = theta.sin_cos();
        (
            c,
            s / theta,
            (1.0 - c) / (theta * theta),
            (theta - s) / (theta * theta * theta),
        )
    }
}

/// Exit: c has fallen to this fraction of its largest value in the run (the limit c -> 0 is
/// singular: 1 + c_dot changes by O(1) within the last 1e-4 of c, model.md 2.10 in reverse).
const EXIT_FRACTION: f64 = 1e-3;

/// One evaluated point: state and its derivatives with respect to s.
#[derive(Clone)]
struct Point {
    t: f64,
    c: f64,
    a: DVector<f64>,
    v: DVector<f64>,
    sp: Split,
    /// dt/ds.
    tau: f64,
    /// dc/ds.
    dc: f64,
    /// tau * beta.
    tb: f64,
    /// Scaled non-stiff force tau r0 - tau beta H I.
    fs: DVector<f64>,
    /// dv/ds = M^-1 (fs - tau K a).
    dv: DVector<f64>,
    /// Cholesky factor of M(c).
    chol: DMatrix<f64>,
}

impl Point {
    fn new(n: usize) -> Self {
        Self {
            t: 0.0,
            c: 0.0,
            a: DVector::zeros(n),
            v: DVector::zeros(n),
            sp: Split::zeros(n),
            tau: 0.0,
            dc: 0.0,
            tb: 0.0,
            fs: DVector::zeros(n),
            dv: DVector::zeros(n),
            chol: DMatrix::zeros(n, n),
        }
    }
    fn copy_from(&mut self, o: &Point) {
        self.t = o.t;
        self.c = o.c;
        self.a.copy_from(&o.a);
        self.v.copy_from(&o.v);
        self.sp.copy_from(&o.sp);
        self.tau = o.tau;
        self.dc = o.dc;
        self.tb = o.tb;
        self.fs.copy_from(&o.fs);
        self.dv.copy_from(&o.dv);
        self.chol.copy_from(&o.chol);
    }
    /// 1 + c_dot (physical; infinite at the jump).
    fn one_plus_c_dot(&self) -> f64 {
        -self.sp.h / self.sp.bracket
    }
    /// Physical a_ddot_0 -> force F_0 = mu (a_ddot_0 + kappa).
    fn force(&self, g: &Groups) -> f64 {
        g.mu * (self.dv[0] / self.tau + g.kappa)
    }
}

#[derive(Debug, Clone, Copy)]
struct Opts {
    tol: f64,
    t_max: f64,
    /// Use t as the independent variable (no arc length); for comparison.
    time_param: bool,
    /// Treat the stiffness explicitly (plain Heun-Euler); for comparison.
    explicit: bool,
    /// Exponential (exact oscillator) treatment of the stiffness instead of the trapezoid.
    exponential: bool,
    /// With `exponential`: AB2-extrapolated predictor and Milne estimate (else exponential
    /// Euler predictor and its difference as the estimate).
    pece: bool,
    /// Print every accepted point.
    trace: bool,
    /// Largest step growth factor.
    grow: f64,
    /// What a regime map needs: no towing power, no bulk energy.
    regime: bool,
    /// Largest step in t (the wake cells' length).
    hmax: f64,
    /// Tolerance factor of the wake-resolution indicator |g1 jump| dt (0: off).
    w_factor: f64,
    /// PEC mode: no evaluation at the corrected state; the predicted point's evaluation (its
    /// wake cell, rates) stands for it.
    pec: bool,
    /// Fixed step (no error control) if > 0.
    fixed: f64,
    /// Tolerance factors of the elastic (curvature-energy) group and of the derived force.
    el_factor: f64,
    f_factor: f64,
}

impl Default for Opts {
    fn default() -> Self {
        Self {
            tol: 2e-6,
            t_max: 3.0,
            time_param: false,
            explicit: false,
            exponential: true,
            pece: true,
            trace: false,
            el_factor: 30.0,
            f_factor: 3.0,
            grow: 4.0,
            regime: false,
            hmax: f64::INFINITY,
            w_factor: 5.0,
            pec: false,
            fixed: 0.0,
        }
    }
}

/// A tracked extremum over the accepted points with 3-point parabolic refinement in t; the
/// third component (c at the force peak, s at a pressure or stress extremum) is interpolated
/// linearly to the refined time.
#[derive(Debug, Clone, Copy, Default)]
struct Track {
    best: Option<(f64, f64, f64)>, // t, value, s
    before: Option<(f64, f64, f64)>,
    after: Option<(f64, f64, f64)>,
    last: Option<(f64, f64, f64)>,
    best_is_last: bool,
}

impl Track {
    fn sample(&mut self, t: f64, v: f64, s: f64) {
        if !v.is_finite() {
            return;
        }
        if self.best.is_none_or(|b| v > b.1) {
            self.before = self.last;
            self.after = None;
            self.best = Some((t, v, s));
            self.best_is_last = true;
        } else if self.best_is_last {
            self.after = Some((t, v, s));
            self.best_is_last = false;
        }
        self.last = Some((t, v, s));
    }
    fn value(&self) -> (f64, f64, f64) {
        let Some((t1, f1, s1)) = self.best else {
            return (f64::NAN, f64::NAN, f64::NAN);
        };
        if let (Some((t0, f0, s0)), Some((t2, f2, s2))) = (self.before, self.after) {
            let (tv, fv) = parabola_vertex(t0, f0, t1, f1, t2, f2);
            let sv = if tv < t1 {
                s1 + (s0 - s1) * (tv - t1) / (t0 - t1)
            } else if tv > t1 {
                s1 + (s2 - s1) * (tv - t1) / (t2 - t1)
            } else {
                s1
            };
            return (tv, fv, sv);
        }
        (t1, f1, s1)
    }
}

/// Vertex of the parabola through three points (x1 the middle, largest); the middle point if
/// the parabola is not concave.
fn parabola_vertex(x0: f64, f0: f64, x1: f64, f1: f64, x2: f64, f2: f64) -> (f64, f64) {
    let d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    if d == 0.0 {
        return (x1, f1);
    }
    let a = (x2 * (f1 - f0) + x1 * (f0 - f2) + x0 * (f2 - f1)) / d;
    let b = (x2 * x2 * (f0 - f1) + x1 * x1 * (f2 - f0) + x0 * x0 * (f1 - f2)) / d;
    if a >= 0.0 {
        return (x1, f1);
    }
    let xv = (-b / (2.0 * a)).clamp(x0.min(x2), x0.max(x2));
    let l0 = (xv - x1) * (xv - x2) / ((x0 - x1) * (x0 - x2));
    let l1 = (xv - x0) * (xv - x2) / ((x1 - x0) * (x1 - x2));
    let l2 = (xv - x0) * (xv - x1) / ((x2 - x0) * (x2 - x1));
    (xv, f0 * l0 + f1 * l1 + f2 * l2)
}

/// Integral over the last interval (length h1) of the parabola through three points spaced
/// h0, h1 with values f0, f1, f2: trapezoid minus a h1^3 / 6 (third-order accurate).
fn quad3(h0: f64, h1: f64, f0: f64, f1: f64, f2: f64) -> f64 {
    let trap = 0.5 * h1 * (f1 + f2);
    if !(h0 > 0.0) || std::env::var("TRAPQ").is_ok() {
        return trap;
    }
    let a = (f0 - f1 + h0 * (f2 - f1) / h1) / (h0 * (h0 + h1));
    trap - a * h1 * h1 * h1 / 6.0
}

/// Largest of samples y_j at x_j refined by a parabola through the neighbours.
fn refine_max(x: &[f64], y: &[f64]) -> (f64, f64) {
    let (mut j, mut best) = (0, f64::NEG_INFINITY);
    for (i, v) in y.iter().enumerate() {
        if *v > best {
            best = *v;
            j = i;
        }
    }
    if j == 0 || j + 1 >= y.len() {
        return (x[j], y[j]);
    }
    parabola_vertex(x[j - 1], y[j - 1], x[j], y[j], x[j + 1], y[j + 1])
}

#[derive(Debug, Clone)]
struct Outcome {
    class: Termination,
    t_end: f64,
    peak: (f64, f64, f64),
    min_p: (f64, f64, f64),
    max_k: (f64, f64, f64),
    c_dot0: f64,
    residual: f64,
    steps: usize,
    rejected: usize,
    evals: usize,
    wake_cells: usize,
    note: String,
}

struct Stepper<'m> {
    sys: System<'m>,
    model: &'m Model,
    n: usize,
    opts: Opts,
    ws: Workspace,
    wake: Wake,
    evals: usize,
    // scratch
    mat: DMatrix<f64>,
    rhs: DVector<f64>,
    tmp: DVector<f64>,
    p_buf: Vec<f64>,
    an_buf: Vec<f64>,
    /// Error weights of a and v.
    wa: Vec<f64>,
    wv: Vec<f64>,
    /// Oscillator of the last accepted step (predictor) and of the current attempt.
    osc_prev: Oscillator,
    osc: Oscillator,
    /// The accepted point before the current one, and the s-length of the step between them.
    prev: Point,
    sigma_prev: f64,
    /// Milne factor r / (3 (1 + r)) of the last attempt (1 for the Euler-type estimates).
    milne: f64,
    /// gamma lambda^4 (copy), and whether the plate is rigid (K = 0).
    kvec: Vec<f64>,
    rigid: bool,
    /// Monitor scratch.
    kbuf: Vec<f64>,
    accbuf: Vec<f64>,
    /// c of the Dynamics entries now in ws.vals (for the towing power).
    dyn_c: f64,
    /// Curvature scale of the elastic error norm: the largest curvature norm so far, at least
    /// the quasi-static curvature of a unit load on the first elastic mode / 100.
    kappa_ref: f64,
    /// Largest |dv_0| (scaled force) so far.
    force_ref: f64,
    /// Largest c so far.
    c_max: f64,
    /// max(1, |phi~|) at the end of the frozen wake, and phi~ there.
    phi_ref: f64,
    phi_end: f64,
    /// Which component limited the last error norm (0 t, 1 c, 2+k a_k, 2+n+k v_k).
    lim: usize,
    /// Error estimates of a and v of the last attempt.
    ea: Vec<f64>,
    ev: Vec<f64>,
}

#[derive(Debug)]
#[allow(dead_code)] // the message is for debugging
enum Fail {
    Eval(String),
}

impl<'m> Stepper<'m> {
    fn new(model: &'m Model, groups: Groups, opts: Opts) -> Self {
        let n = model.n_modes();
        let sys = System::new(model, groups);
        let wa = (0..n)
            .map(|k| model.modes.lambda(k).powi(2).max(1.0))
            .collect();
        let wv = (0..n)
            .map(|k| {
                if k < 2 || groups.gamma == 0.0 {
                    1.0
                } else {
                    (groups.mu / groups.gamma).sqrt()
                }
            })
            .collect();
        Self {
            sys,
            model,
            n,
            opts,
            ws: Workspace::new(model),
            wake: Wake::with_capacity(50_000),
            evals: 0,
            mat: DMatrix::zeros(n, n),
            rhs: DVector::zeros(n),
            tmp: DVector::zeros(n),
            p_buf: vec![0.0; model.pressure_grid.len()],
            an_buf: vec![0.0; model.sine_terms],
            wa,
            wv,
            osc_prev: if n <= 2 {
                Oscillator::identity(n)
            } else {
                Oscillator::new(n)
            },
            osc: if n <= 2 {
                Oscillator::identity(n)
            } else {
                Oscillator::new(n)
            },
            prev: Point::new(n),
            sigma_prev: 0.0,
            milne: 1.0,
            kvec: (0..n)
                .map(|k| groups.gamma * model.modes.lambda(k).powi(4))
                .collect(),
            rigid: n <= 2,
            kbuf: vec![0.0; model.stress_s.len()],
            accbuf: vec![0.0; n],
            dyn_c: f64::NAN,
            lim: 0,
            kappa_ref: if n > 2 {
                1.0 / (groups.gamma * model.modes.lambda(2).powi(2))
            } else {
                1.0
            },
            force_ref: 0.0,
            c_max: 0.0,
            phi_ref: 1.0,
            phi_end: 0.0,
            ea: vec![0.0; n],
            ev: vec![0.0; n],
        }
    }

    /// Evaluates the derivatives at p's state (t, c, a, v) with the frozen wake.
    fn eval(&mut self, p: &mut Point) -> Result<(), Fail> {
        self.evals += 1;
        self.sys
            .evaluate_split(p.t, p.c, &p.a, &p.v, &self.wake, &mut self.ws, &mut p.sp)
            .map_err(|e| Fail::Eval(e.to_string()))?;
        self.dyn_c = p.c;
        let (b, h) = (p.sp.bracket, p.sp.h);
        let n = self.n;
        if self.opts.time_param {
            p.tau = 1.0;
            p.dc = -h / b - 1.0;
            p.tb = -h / b / (PI * p.c);
        } else {
            let r = b.hypot(h);
            p.tau = b / r;
            p.dc = (-h - b) / r;
            p.tb = -h / (PI * p.c * r);
        }
        for k in 0..n {
            p.fs[k] = p.tau * p.sp.r0[k] - p.tb * h * p.sp.i[k];
        }
        p.chol.copy_from(&p.sp.mass);
        if !cholesky_in_place(n, p.chol.as_mut_slice()) {
            return Err(Fail::Eval("mass matrix not positive definite".into()));
        }
        for k in 0..n {
            p.dv[k] = p.fs[k] - p.tau * self.sys.stiffness[k] * p.a[k];
        }
        cholesky_solve(n, p.chol.as_slice(), p.dv.as_mut_slice());
        if !(p.dc.is_finite() && p.dv.iter().all(|x| x.is_finite())) {
            return Err(Fail::Eval("non-finite rates".into()));
        }
        Ok(())
    }

    /// One attempted step of length sigma in s from p0 (evaluated). Writes the predictor
    /// (evaluated) into `st` and the corrected state (not evaluated) into `out`; returns the
    /// error norm.
    fn attempt(
        &mut self,
        p0: &Point,
        sigma: f64,
        st: &mut Point,
        out: &mut Point,
    ) -> Result<f64, Fail> {
        if self.opts.exponential && self.opts.pece {
            let prev = std::mem::replace(&mut self.prev, Point::new(0));
            let r = self.attempt_pece(p0, &prev, sigma, st, out);
            self.prev = prev;
            return r;
        }
        self.milne = 1.0;
        let n = self.n;
        let k = &self.sys.stiffness;
        // Predictor: IMEX Euler.
        let e = sigma * p0.tau;
        st.t = p0.t + sigma * p0.tau;
        st.c = p0.c + sigma * p0.dc;
        if self.opts.exponential {
            // Exponential Euler with the last step's oscillator, tau frozen at tau_n.
            let o = &self.osc_prev;
            let (mut q0, mut p0m, mut gp, mut q1, mut p1) = (
                [0.0f64; 16],
                [0.0f64; 16],
                [0.0f64; 16],
                [0.0f64; 16],
                [0.0f64; 16],
            );
            o.to_modal(p0.a.as_slice(), &mut q0);
            o.to_modal(p0.v.as_slice(), &mut p0m);
            o.forcing(p0.dv.as_slice(), p0.a.as_slice(), k, p0.tau, &mut gp);
            let tau = p0.tau;
            for j in 0..n {
                let w = o.omega[j];
                let (cth, f1, f2, _) = osc_fns(tau * w * sigma);
                q1[j] = cth * q0[j] + tau * sigma * f1 * p0m[j] + tau * sigma * sigma * f2 * gp[j];
                p1[j] = -tau * w * w * sigma * f1 * q0[j] + cth * p0m[j] + sigma * f1 * gp[j];
            }
            o.to_physical(&q1[..n], st.a.as_mut_slice());
            o.to_physical(&p1[..n], st.v.as_mut_slice());
        } else if self.opts.explicit {
            st.a.copy_from(&p0.a);
            st.a.axpy(e, &p0.v, 1.0);
            st.v.copy_from(&p0.v);
            st.v.axpy(sigma, &p0.dv, 1.0);
        } else {
            // (M + e^2 K) a* = M (a + e v) + e sigma fs
            self.mat.copy_from(&p0.sp.mass);
            for i in 0..n {
                self.mat[(i, i)] += e * e * k[i];
            }
            self.tmp.copy_from(&p0.a);
            self.tmp.axpy(e, &p0.v, 1.0);
            self.rhs.gemv(1.0, &p0.sp.mass, &self.tmp, 0.0);
            self.rhs.axpy(e * sigma, &p0.fs, 1.0);
            if !cholesky_in_place(n, self.mat.as_mut_slice()) {
                return Err(Fail::Eval("predictor matrix".into()));
            }
            cholesky_solve(n, self.mat.as_slice(), self.rhs.as_mut_slice());
            st.a.copy_from(&self.rhs);
            // v* = v + sigma M^-1 (fs - tau K a*)
            for i in 0..n {
                self.tmp[i] = p0.fs[i] - p0.tau * k[i] * st.a[i];
            }
            cholesky_solve(n, p0.chol.as_slice(), self.tmp.as_mut_slice());
            st.v.copy_from(&p0.v);
            st.v.axpy(sigma, &self.tmp, 1.0);
        }
        if !(st.c > 0.0) {
            return Err(Fail::Eval("predicted c <= 0".into()));
        }
        self.eval(st)?;
        let k = &self.sys.stiffness;
        // Corrector: trapezoid (implicit in K).
        out.t = p0.t + 0.5 * sigma * (p0.tau + st.tau);
        out.c = p0.c + 0.5 * sigma * (p0.dc + st.dc);
        let mut exp_err = false;
        if self.opts.exponential {
            let tb = 0.5 * (p0.tau + st.tau);
            let mut mbar = [0.0f64; 256];
            for i in 0..n * n {
                mbar[i] = 0.5 * (p0.sp.mass.as_slice()[i] + st.sp.mass.as_slice()[i]);
            }
            if !self.osc.build(&mbar[..n * n], k) {
                return Err(Fail::Eval("corrector mass".into()));
            }
            let o = &self.osc;
            let mut q0 = [0.0f64; 16];
            let mut pm0 = [0.0f64; 16];
            let mut pms = [0.0f64; 16];
            let mut gp0 = [0.0f64; 16];
            let mut gps = [0.0f64; 16];
            o.to_modal(p0.a.as_slice(), &mut q0);
            o.to_modal(p0.v.as_slice(), &mut pm0);
            o.to_modal(st.v.as_slice(), &mut pms);
            o.forcing(p0.dv.as_slice(), p0.a.as_slice(), k, tb, &mut gp0);
            o.forcing(st.dv.as_slice(), st.a.as_slice(), k, tb, &mut gps);
            let (mut q1, mut p1, mut eq, mut ep) =
                ([0.0f64; 16], [0.0f64; 16], [0.0f64; 16], [0.0f64; 16]);
            for j in 0..n {
                let w = o.omega[j];
                let (cth, f1, f2, f3) = osc_fns(tb * w * sigma);
                let gq0 = (p0.tau - tb) * pm0[j];
                let dgq = (st.tau - tb) * pms[j] - gq0;
                let dgp = gps[j] - gp0[j];
                let w2 = tb * w * w;
                eq[j] = sigma * f2 * dgq + tb * sigma * sigma * f3 * dgp;
                ep[j] = -w2 * sigma * sigma * f3 * dgq + sigma * f2 * dgp;
                q1[j] = cth * q0[j]
                    + tb * sigma * f1 * pm0[j]
                    + sigma * f1 * gq0
                    + tb * sigma * sigma * f2 * gp0[j]
                    + eq[j];
                p1[j] = -w2 * sigma * f1 * q0[j] + cth * pm0[j] - w2 * sigma * sigma * f2 * gq0
                    + sigma * f1 * gp0[j]
                    + ep[j];
            }
            o.to_physical(&q1[..n], out.a.as_mut_slice());
            o.to_physical(&p1[..n], out.v.as_mut_slice());
            o.to_physical(&eq[..n], &mut self.ea);
            o.to_physical(&ep[..n], &mut self.ev);
            exp_err = true;
        } else if self.opts.explicit {
            out.a.copy_from(&p0.a);
            out.a.axpy(0.5 * sigma * p0.tau, &p0.v, 1.0);
            out.a.axpy(0.5 * sigma * st.tau, &st.v, 1.0);
            out.v.copy_from(&p0.v);
            out.v.axpy(0.5 * sigma, &p0.dv, 1.0);
            out.v.axpy(0.5 * sigma, &st.dv, 1.0);
        } else {
            let es = 0.5 * sigma * st.tau;
            self.mat.copy_from(&st.sp.mass);
            for i in 0..n {
                self.mat[(i, i)] += es * es * k[i];
            }
            self.tmp.copy_from(&p0.a);
            self.tmp.axpy(0.5 * sigma * (p0.tau + st.tau), &p0.v, 1.0);
            self.tmp.axpy(es * 0.5 * sigma, &p0.dv, 1.0);
            self.rhs.gemv(1.0, &st.sp.mass, &self.tmp, 0.0);
            self.rhs.axpy(es * 0.5 * sigma, &st.fs, 1.0);
            if !cholesky_in_place(n, self.mat.as_mut_slice()) {
                return Err(Fail::Eval("corrector matrix".into()));
            }
            cholesky_solve(n, self.mat.as_slice(), self.rhs.as_mut_slice());
            out.a.copy_from(&self.rhs);
            for i in 0..n {
                self.tmp[i] = st.fs[i] - st.tau * k[i] * out.a[i];
            }
            cholesky_solve(n, st.chol.as_slice(), self.tmp.as_mut_slice());
            out.v.copy_from(&p0.v);
            out.v.axpy(0.5 * sigma, &p0.dv, 1.0);
            out.v.axpy(0.5 * sigma, &self.tmp, 1.0);
        }
        if !exp_err {
            for i in 0..n {
                self.ea[i] = out.a[i] - st.a[i];
                self.ev[i] = out.v[i] - st.v[i];
            }
        }
        self.norm(st, out)
    }

    /// The weighted error norm of the estimates in `ea`, `ev` (and t, c from st vs out), times
    /// the Milne factor.
    fn norm(&mut self, st: &Point, out: &Point) -> Result<f64, Fail> {
        let n = self.n;
        let m = self.milne;
        for i in 0..n {
            self.ea[i] *= m;
            self.ev[i] *= m;
        }
        let tol = self.opts.tol;
        let sc = |x: f64, y: f64| tol * x.abs().max(y.abs()).max(1.0);
        let mut err = (m * (out.t - st.t) / sc(out.t, st.t))
            .abs()
            .max((m * (out.c - st.c) / sc(out.c, st.c)).abs());
        self.lim = if (m * (out.t - st.t) / sc(out.t, st.t)).abs() >= err {
            0
        } else {
            1
        };
        // Rigid modes: plain mixed absolute/relative.
        for i in 0..n.min(2) {
            let xa = (self.ea[i] / sc(out.a[i], st.a[i])).abs();
            if xa > err {
                err = xa;
                self.lim = 2 + i;
            }
            let xv = (self.ev[i] / sc(out.v[i], st.v[i])).abs();
            if xv > err {
                err = xv;
                self.lim = 2 + n + i;
            }
        }
        // Elastic modes: curvature-energy norm sqrt(sum lambda^4 da^2 + (mu/gamma) dv^2)
        // relative to the run's curvature scale.
        if n > 2 {
            let mut e2 = 0.0;
            for i in 2..n {
                e2 += (self.wa[i] * self.ea[i]).powi(2) + (self.wv[i] * self.ev[i]).powi(2);
            }
            let xe = e2.sqrt() / (tol * self.opts.el_factor * self.kappa_ref);
            if xe > err {
                err = xe;
                self.lim = 2 + 2 * n;
            }
        }
        if !err.is_finite() {
            return Err(Fail::Eval("non-finite error estimate".into()));
        }
        Ok(err)
    }

    /// Exponential PECE: AB2-extrapolated forcing, midpoint mass and tau extrapolated, for the
    /// predictor; exponential trapezoid (ETD2) with the predicted forcing for the corrector; the
    /// Milne estimate of the corrector's local error.
    fn attempt_pece(
        &mut self,
        p0: &Point,
        pm: &Point,
        sigma: f64,
        st: &mut Point,
        out: &mut Point,
    ) -> Result<f64, Fail> {
        let n = self.n;
        let r = sigma / self.sigma_prev;
        self.milne = r / (3.0 * (1.0 + r));
        let hr = 0.5 * r;
        // Predictor operator: M and tau extrapolated to the midpoint.
        let taup = p0.tau + hr * (p0.tau - pm.tau);
        let mut mbar = [0.0f64; 256];
        let (m0, m1) = (p0.sp.mass.as_slice(), pm.sp.mass.as_slice());
        for i in 0..n * n {
            mbar[i] = m0[i] + hr * (m0[i] - m1[i]);
        }
        if !self.rigid
            && !self
                .osc
                .build_warm(&mbar[..n * n], &self.kvec, &self.osc_prev.u)
        {
            self.osc.build(m0, &self.kvec);
        }
        let k = &self.kvec;
        st.t = p0.t + sigma * (p0.tau + hr * (p0.tau - pm.tau));
        st.c = p0.c + sigma * (p0.dc + hr * (p0.dc - pm.dc));
        // cos, sin/theta, ... of theta_j = tau omega_j sigma: the same in both stages.
        let mut fns = [(0.0f64, 0.0f64, 0.0f64, 0.0f64); 16];
        // Modal coordinates and forcing of the start point: shared by both stages.
        let (mut q0, mut v0m, mut gp0) = ([0.0f64; 16], [0.0f64; 16], [0.0f64; 16]);
        {
            let o = &self.osc;
            let (mut v1m, mut gp1) = ([0.0f64; 16], [0.0f64; 16]);
            o.to_modal(p0.a.as_slice(), &mut q0);
            o.to_modal(p0.v.as_slice(), &mut v0m);
            o.to_modal(pm.v.as_slice(), &mut v1m);
            o.forcing(p0.dv.as_slice(), p0.a.as_slice(), k, taup, &mut gp0);
            o.forcing(pm.dv.as_slice(), pm.a.as_slice(), k, taup, &mut gp1);
            let (mut q1, mut p1) = ([0.0f64; 16], [0.0f64; 16]);
            for j in 0..n {
                let w = o.omega[j];
                let (cth, f1, f2, f3) = osc_fns(taup * w * sigma);
                fns[j] = (cth, f1, f2, f3);
                let gq0 = (p0.tau - taup) * v0m[j];
                let gq1 = (pm.tau - taup) * v1m[j];
                let dgq = r * (gq0 - gq1);
                let dgp = r * (gp0[j] - gp1[j]);
                let w2 = taup * w * w;
                q1[j] = cth * q0[j]
                    + taup * sigma * f1 * v0m[j]
                    + sigma * f1 * gq0
                    + taup * sigma * sigma * f2 * gp0[j]
                    + sigma * f2 * dgq
                    + taup * sigma * sigma * f3 * dgp;
                p1[j] = -w2 * sigma * f1 * q0[j] + cth * v0m[j] - w2 * sigma * sigma * f2 * gq0
                    + sigma * f1 * gp0[j]
                    - w2 * sigma * sigma * f3 * dgq
                    + sigma * f2 * dgp;
            }
            o.to_physical(&q1[..n], st.a.as_mut_slice());
            o.to_physical(&p1[..n], st.v.as_mut_slice());
        }
        if !(st.c > 0.0) {
            return Err(Fail::Eval("predicted c <= 0".into()));
        }
        self.eval(st)?;
        let k = &self.kvec;
        // Corrector: ETD2 with the predictor's operator (mass and tau extrapolated to the
        // midpoint); the splitting remainder is in the forcing, evaluated at both stages.
        let tb = taup;
        out.t = p0.t + 0.5 * sigma * (p0.tau + st.tau);
        out.c = p0.c + 0.5 * sigma * (p0.dc + st.dc);
        let o = &self.osc;
        let pm0 = v0m;
        let mut pms = [0.0f64; 16];
        let mut gps = [0.0f64; 16];
        o.to_modal(st.v.as_slice(), &mut pms);
        o.forcing(st.dv.as_slice(), st.a.as_slice(), k, tb, &mut gps);
        let (mut q1, mut p1) = ([0.0f64; 16], [0.0f64; 16]);
        for j in 0..n {
            let w = o.omega[j];
            let (cth, f1, f2, f3) = fns[j];
            let gq0 = (p0.tau - tb) * pm0[j];
            let dgq = (st.tau - tb) * pms[j] - gq0;
            let dgp = gps[j] - gp0[j];
            let w2 = tb * w * w;
            q1[j] = cth * q0[j]
                + tb * sigma * f1 * pm0[j]
                + sigma * f1 * gq0
                + tb * sigma * sigma * f2 * gp0[j]
                + sigma * f2 * dgq
                + tb * sigma * sigma * f3 * dgp;
            p1[j] = -w2 * sigma * f1 * q0[j] + cth * pm0[j] - w2 * sigma * sigma * f2 * gq0
                + sigma * f1 * gp0[j]
                - w2 * sigma * sigma * f3 * dgq
                + sigma * f2 * dgp;
        }
        o.to_physical(&q1[..n], out.a.as_mut_slice());
        o.to_physical(&p1[..n], out.v.as_mut_slice());
        for i in 0..n {
            self.ea[i] = out.a[i] - st.a[i];
            self.ev[i] = out.v[i] - st.v[i];
        }
        self.norm(st, out)
    }

    /// Pressure minimum (value, s) and curvature maximum (value, s) at an evaluated point.
    fn monitors(&mut self, p: &Point) -> ((f64, f64), (f64, f64)) {
        let model = self.model;
        let n = self.n;
        let mut kmax = (0.0, 0.0);
        if n > 2 {
            let mut kv = std::mem::take(&mut self.kbuf);
            model.curvature_into(p.a.as_slice(), &mut kv);
            for k in kv.iter_mut() {
                *k = k.abs();
            }
            let (s, v) = refine_max(&model.stress_s, &kv);
            kmax = (v, s);
            self.kbuf = kv;
        }
        if !(p.tau > 0.0) {
            return ((f64::NAN, f64::NAN), kmax);
        }
        let pg = &model.pressure_grid;
        model
            .table
            .eval_into(p.c, Part::Spectral, &mut self.ws.vals);
        for (o, d) in self.accbuf.iter_mut().zip(p.dv.iter()) {
            *o = d / p.tau;
        }
        let beta_h = p.tb / p.tau * p.sp.h;
        pg.profile(
            &self.ws.vals,
            p.a.as_slice(),
            p.v.as_slice(),
            &self.accbuf,
            beta_h,
            &mut self.an_buf,
            &mut self.p_buf,
        );
        for x in self.p_buf.iter_mut() {
            *x = -*x;
        }
        let (th, v) = refine_max(&pg.theta, &self.p_buf);
        ((-v, 0.5 * (1.0 - th.cos()) * p.c), kmax)
    }

    fn towing(&mut self, p: &Point) -> f64 {
        if self.opts.regime {
            return 0.0;
        }
        // Needs the Dynamics entries at p.c in ws.vals (left by the last evaluation, normally).
        if self.dyn_c != p.c {
            self.model
                .table
                .eval_into(p.c, Part::Dynamics, &mut self.ws.vals);
            self.dyn_c = p.c;
        }
        self.sys.towing_power_scaled(
            &mut self.ws,
            p.a.as_slice(),
            p.v.as_slice(),
            p.dv.as_slice(),
            p.tau,
            p.tb * p.sp.h,
        )
    }

    /// The end point of a step: evaluated at the corrected state, or in PEC mode the
    /// predicted point's evaluation (time, wake cell, rates) with the corrected c, a, v.
    fn finish(&mut self, st: &Point, out: &mut Point) -> bool {
        if !self.opts.pec {
            return self.eval(out).is_ok();
        }
        out.t = st.t;
        out.sp.copy_from(&st.sp);
        out.tau = st.tau;
        out.dc = st.dc;
        out.tb = st.tb;
        out.fs.copy_from(&st.fs);
        out.dv.copy_from(&st.dv);
        out.chol.copy_from(&st.chol);
        true
    }

    /// Event functions, each an event where it changes from < 0 to >= 0: c - 1 (fully
    /// wetted), -a_1 (zero angle), t - t_max, H (1 + c_dot = -H/B through 0 with B > 0:
    /// contact reversal), -B (wetting jump). The last two need an evaluated point.
    fn events(&self, q: &Point, evaluated: bool) -> [f64; 6] {
        let (h, b) = if evaluated {
            (q.sp.h, -q.sp.bracket)
        } else {
            (f64::NAN, f64::NAN)
        };
        [
            q.c - 1.0,
            -q.a[1],
            q.t - self.opts.t_max,
            h,
            b,
            EXIT_FRACTION * self.c_max - q.c,
        ]
    }

    /// The step length x in (0, xb] at which event i is zero, by the Illinois method on the
    /// step redone from p0; leaves the evaluated point at x in `out`.
    #[allow(clippy::too_many_arguments)]
    fn root(
        &mut self,
        p0: &Point,
        i: usize,
        ga: f64,
        xb: f64,
        gb: f64,
        st: &mut Point,
        out: &mut Point,
    ) -> f64 {
        let (mut xa, mut fa, mut xb, mut fb) = (0.0, ga, xb, gb);
        let mut side = 0i32;
        let mut x = xb;
        for _ in 0..80 {
            x = if fb.is_finite() {
                (xa * fb - xb * fa) / (fb - fa)
            } else {
                0.5 * (xa + xb)
            };
            if !(x > xa && x < xb) {
                x = 0.5 * (xa + xb);
            }
            let ok = self.attempt(p0, x, st, out).is_ok() && self.finish(st, out);
            let fx = if ok {
                self.events(out, true)[i]
            } else {
                f64::NAN
            };
            if !fx.is_finite() {
                xb = x;
                fb = f64::NAN;
                continue;
            }
            if fx < 0.0 {
                xa = x;
                fa = fx;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            } else {
                xb = x;
                fb = fx;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            }
            if fx == 0.0 || (xb - xa) <= 1e-13 * xb {
                break;
            }
        }
        // Land on the side where the event has happened (fx >= 0).
        if x != xb {
            x = xb;
            let _ = self.attempt(p0, x, st, out).is_ok() && self.finish(st, out);
        }
        x
    }

    fn run(&mut self) -> Outcome {
        let g = self.sys.groups;
        let n = self.n;
        let tol = self.opts.tol;
        let ss = SelfSimilar::solve(g.v0).expect("self-similar start");
        let r3 = 3f64.sqrt();
        let mut a0 = DVector::zeros(n);
        a0[0] = 0.5;
        a0[1] = 1.0 / (2.0 * r3);
        let mut v0 = DVector::zeros(n);
        v0[0] = -g.v0;
        let plate_initial = self.sys.plate_energy(&a0, &v0);
        let mut p = Point::new(n);
        // Start: t1 such that |a_ddot - a_ddot_ss| t1 / 2 <= tol / 10 (weighted).
        let mut t1 = 1e-3f64.min(self.opts.t_max);
        for _ in 0..30 {
            p.t = t1;
            p.c = ss.lambda * t1;
            p.a.copy_from(&a0);
            p.a.axpy(t1, &v0, 1.0);
            p.a[0] -= 0.5 * g.kappa * t1 * t1;
            p.v.copy_from(&v0);
            p.v[0] -= g.kappa * t1;
            self.wake.truncate(0);
            if self.eval(&mut p).is_err() {
                t1 *= 0.1;
                continue;
            }
            let mut dev: f64 = 0.0;
            for k in 0..n {
                let mut acc = p.dv[k] / p.tau;
                if k == 0 {
                    acc += g.kappa;
                }
                dev = dev.max((self.wv[k] * acc).abs());
            }
            let sf: f64 = std::env::var("STARTF")
                .ok()
                .and_then(|v| v.parse().ok())
                .unwrap_or(0.1);
            let err = dev * t1 / 2.0 / (sf * tol);
            if err <= 1.0 {
                break;
            }
            t1 *= (0.9 / err.sqrt()).clamp(0.05, 0.9);
        }
        self.wake.push(p.t, p.sp.g1_open, p.sp.g2_open);
        self.c_max = p.c;
        self.phi_end = p.sp.g1_open * p.t;
        self.phi_ref = self.phi_end.abs().max(1.0);
        if !self.rigid {
            let kk = self.sys.stiffness.clone();
            self.osc_prev.build(p.sp.mass.as_slice(), &kk);
        }
        // The point at t = 0 (c = 0, no force: a_ddot = -kappa e_0, M = mu 1), for the AB2
        // predictor of the first step.
        {
            let q = &mut self.prev;
            q.t = 0.0;
            q.c = 0.0;
            q.a.copy_from(&a0);
            q.v.copy_from(&v0);
            let opc = 1.0 + ss.lambda;
            q.tau = if self.opts.time_param {
                1.0
            } else {
                1.0 / (1.0 + opc * opc).sqrt()
            };
            q.dc = ss.lambda * q.tau;
            q.dv.fill(0.0);
            q.dv[0] = -g.kappa * q.tau;
            q.sp.mass.fill(0.0);
            for i in 0..n {
                q.sp.mass[(i, i)] = g.mu;
            }
            self.sigma_prev = t1 / (0.5 * (q.tau + p.tau));
        }
        let mut peak = Track::default();
        let mut minp = Track::default();
        let mut maxk = Track::default();
        peak.sample(0.0, 0.0, 0.0);
        let record =
            |s: &mut Self, p: &Point, peak: &mut Track, minp: &mut Track, maxk: &mut Track| {
                peak.sample(p.t, p.force(&s.sys.groups), p.c);
                let (pm, km) = s.monitors(p);
                minp.sample(p.t, -pm.0, pm.1);
                maxk.sample(p.t, km.0, km.1);
            };
        record(self, &p, &mut peak, &mut minp, &mut maxk);
        let mut p_tow = self.towing(&p);
        let mut p_jet = p.tb * p.sp.h * p.sp.h / 2.0;
        // Trapezoid from t = 0 (both powers vanish there), in t for the start segment.
        let mut towing = 0.5 * t1 * p_tow / p.tau;
        let mut jet = 0.5 * t1 * p_jet / p.tau;
        let mut sigma = t1 / p.tau;
        // Powers at t = 0 vanish (F = 0, c = 0).
        let mut p_tow_prev = 0.0;
        let mut p_jet_prev = 0.0;
        let mut st = Point::new(n);
        let mut nx = Point::new(n);
        let mut steps = 1usize;
        let mut rejected = 0usize;
        let mut prev_cdot = p.one_plus_c_dot() - 1.0;
        let class;
        let t_end;
        let mut note = String::new();
        loop {
            if steps > 2_000_000 {
                class = Termination::Failed;
                note = "step bound".into();
                t_end = p.t;
                break;
            }
            // Attempt.
            let err = match self.attempt(&p, sigma, &mut st, &mut nx) {
                Ok(e) => e,
                Err(_) => {
                    rejected += 1;
                    sigma *= 0.25;
                    if sigma < 1e-14 * (1.0 + p.t) {
                        class = Termination::Failed;
                        note = "step size underflow".into();
                        t_end = p.t;
                        break;
                    }
                    continue;
                }
            };
            let expo = if self.opts.exponential && self.opts.pece {
                1.0 / 3.0
            } else {
                0.5
            };
            let err = if self.opts.fixed > 0.0 { 0.0 } else { err };
            if err > 1.0 {
                rejected += 1;
                sigma *= (0.9 * err.powf(-expo)).max(0.2);
                continue;
            }
            // End point evaluation (FSAL); then the derived quantities' error (force, c rate:
            // corrected minus predicted), then the event functions, each normalised so that
            // the event is a change from < 0 to >= 0.
            let fsal_ok = self.finish(&st, &mut nx);
            let mut err = err;
            if fsal_ok && self.opts.fixed == 0.0 && !self.opts.pec {
                let f_ref = nx.dv[0].abs().max(st.dv[0].abs()).max(0.1 * self.force_ref);
                let m = self.milne;
                let ef = (m * (nx.dv[0] - st.dv[0])
                    / (tol * self.opts.f_factor * f_ref.max(1e-300)))
                .abs();
                let ec = (m * (nx.dc - st.dc) / (tol * nx.dc.abs().max(1.0))).abs();
                if ef.max(ec) > err {
                    self.lim = if ef > ec { 90 } else { 91 };
                    err = ef.max(ec);
                }
            }
            if fsal_ok && self.opts.fixed == 0.0 {
                // Wake resolution: the new cell's g1 against the last frozen one, times its
                // length (~ g1' dt^2, the piecewise-constant error of phi~ on the cell), relative
                // to max(1, |phi~|). Second order in the step: mapped to the Milne scale by the
                // power 3/2 so that one controller exponent serves both.
                if self.opts.w_factor > 0.0 {
                    if let (Some(g_last), Some(g2_last)) =
                        (self.wake.g1.last(), self.wake.g2.last())
                    {
                        let dt = nx.t - p.t;
                        let jump = (nx.sp.g1_open - g_last)
                            .abs()
                            .max((nx.sp.g2_open - g2_last).abs());
                        let ew = (jump * dt) / (tol * self.opts.w_factor * self.phi_ref);
                        let ew = ew.powf(1.5);
                        if ew > err {
                            self.lim = 92;
                            err = ew;
                        }
                    }
                }
                if err > 1.0 {
                    rejected += 1;
                    sigma *= (0.9 * err.powf(-expo)).max(0.2);
                    continue;
                }
            }
            let sigma_next = if self.opts.fixed > 0.0 {
                // Uniform dt, reached from the start's t_1 by growth of at most 4 per step
                // (the AB2 extrapolation needs bounded step ratios).
                (self.opts.fixed / if self.opts.time_param { 1.0 } else { 0.4 })
                    .min(self.opts.grow * sigma)
            } else {
                sigma * (0.9 * err.max(1e-10).powf(-expo)).min(self.opts.grow)
            };
            let g0 = self.events(&p, true);
            let g1 = self.events(&nx, fsal_ok);
            let crossed = |g0: &[f64; 6], g1: &[f64; 6], i: usize| g0[i] < 0.0 && g1[i] >= 0.0;
            let any = (0..6).any(|i| crossed(&g0, &g1, i));
            if !fsal_ok && !any {
                rejected += 1;
                sigma *= 0.25;
                continue;
            }
            if any {
                let mut xb = sigma;
                let mut gb = g1;
                let mut landed = None;
                for _ in 0..5 {
                    // Earliest by linear interpolation of the crossing events.
                    let mut pick: Option<(usize, f64)> = None;
                    for i in 0..6 {
                        if crossed(&g0, &gb, i) {
                            let f = if gb[i].is_finite() {
                                g0[i] / (g0[i] - gb[i])
                            } else {
                                1.0
                            };
                            if pick.is_none_or(|(_, b)| f < b) {
                                pick = Some((i, f));
                            }
                        }
                    }
                    let Some((i, _)) = pick else { break };
                    let x = self.root(&p, i, g0[i], xb, gb[i], &mut st, &mut nx);
                    let gx = self.events(&nx, true);
                    landed = Some((i, x));
                    // Another event crossed before this one within (0, x)?
                    let other = (0..6).any(|j| j != i && crossed(&g0, &gx, j));
                    if !other {
                        break;
                    }
                    xb = x;
                    gb = gx;
                    gb[i] = -1.0; // this one has not crossed within (0, x)
                }
                let (i, x) = landed.expect("an event");
                class = [
                    Termination::FullyWetted,
                    Termination::ZeroAngle,
                    Termination::TimeLimit,
                    Termination::ContactReversal,
                    Termination::WettingJump,
                    Termination::Exit,
                ][i];
                t_end = nx.t;
                self.wake.push(nx.t, nx.sp.g1_open, nx.sp.g2_open);
                steps += 1;
                let ptow_new = self.towing(&nx);
                let pjet_new = nx.tb * nx.sp.h * nx.sp.h / 2.0;
                towing += quad3(self.sigma_prev, x, p_tow_prev, p_tow, ptow_new);
                jet += quad3(self.sigma_prev, x, p_jet_prev, p_jet, pjet_new);
                if class != Termination::WettingJump {
                    record(self, &nx, &mut peak, &mut minp, &mut maxk);
                } else {
                    note = "force at the jump singular (not converged)".into();
                }
                p.copy_from(&nx);
                break;
            }
            // Accept.
            std::mem::swap(&mut self.osc_prev, &mut self.osc);
            self.wake.push(nx.t, nx.sp.g1_open, nx.sp.g2_open);
            steps += 1;
            let ptow_new = self.towing(&nx);
            let pjet_new = nx.tb * nx.sp.h * nx.sp.h / 2.0;
            towing += quad3(self.sigma_prev, sigma, p_tow_prev, p_tow, ptow_new);
            jet += quad3(self.sigma_prev, sigma, p_jet_prev, p_jet, pjet_new);
            p_tow_prev = p_tow;
            p_jet_prev = p_jet;
            p_tow = ptow_new;
            p_jet = pjet_new;
            let cdot = nx.one_plus_c_dot() - 1.0;
            let c_ddot = (cdot - prev_cdot) / (nx.t - p.t);
            prev_cdot = cdot;
            let prev_t_tr = p.t;
            self.prev.copy_from(&p);
            self.sigma_prev = sigma;
            p.copy_from(&nx);
            record(self, &p, &mut peak, &mut minp, &mut maxk);
            if self.opts.trace {
                let n = self.n;
                let acc: Vec<f64> = (0..n).map(|k| p.dv[k] / p.tau).collect();
                let (pm, km) = self.monitors(&p);
                println!(
                    "TR lim {:2} {:.6} dt {:.3e} c {:.5} 1+cd {:.3} F {:.5} pmin {:.5} k {:.5} a[n-1] {:.3e} acc[n-2] {:.4e} acc[n-1] {:.4e}",
                    self.lim,
                    p.t,
                    p.t - prev_t_tr,
                    p.c,
                    p.one_plus_c_dot(),
                    p.force(&self.sys.groups),
                    pm.0,
                    km.0,
                    p.a[n - 1],
                    acc[n - 2],
                    acc[n - 1]
                );
            }
            let e_p = self.sys.plate_energy(&p.a, &p.v);
            if e_p > 1.25 * (plate_initial + towing).abs() + 1e-12 {
                class = Termination::Failed;
                note = "numerical instability (energy)".into();
                t_end = p.t;
                break;
            }
            sigma = sigma_next.min(self.opts.hmax / p.tau.max(1e-300));
            // Leaving the water: c may at most halve in a step (relative to the state; the
            // limit c -> 0 is singular, and a fixed step must not jump across it).
            if p.dc < 0.0 {
                sigma = sigma.min(0.5 * p.c / (-p.dc));
            }
            self.force_ref = self.force_ref.max(p.dv[0].abs());
            self.c_max = self.c_max.max(p.c);
            let phi_end =
                self.phi_end + self.wake.g1.last().copied().unwrap_or(0.0) * (p.t - prev_t_tr);
            self.phi_end = phi_end;
            self.phi_ref = phi_end.abs().max(1.0);
            if n > 2 {
                let mut k2 = 0.0;
                for i in 2..n {
                    k2 += (self.wa[i] * p.a[i]).powi(2);
                }
                self.kappa_ref = self.kappa_ref.max(k2.sqrt());
            }
            let _ = c_ddot;
        }
        // Energy budget at the last point.
        let plate_final = self.sys.plate_energy(&p.a, &p.v);
        let fluid = if p.c > 0.0 && class != Termination::Failed && !self.opts.regime {
            self.model
                .table
                .eval_into(p.c, Part::Spectral, &mut self.ws.vals);
            bulk_energy(
                &self.ws.vals,
                &self.wake,
                p.t,
                p.a.as_slice(),
                p.v.as_slice(),
                EnergyResolution::default(),
            )
        } else {
            f64::NAN
        };
        let input = plate_initial + towing;
        let residual = ((input - (jet + fluid + plate_final)) / input).abs();
        if self.opts.trace && p.c > 0.0 {
            for (pts, wp) in [(2048usize, 96usize), (8192, 96), (2048, 384), (8192, 384)] {
                self.model
                    .table
                    .eval_into(p.c, Part::Spectral, &mut self.ws.vals);
                let f = bulk_energy(
                    &self.ws.vals,
                    &self.wake,
                    p.t,
                    p.a.as_slice(),
                    p.v.as_slice(),
                    EnergyResolution {
                        points: pts,
                        wake_points: wp,
                    },
                );
                println!("FLUID {pts} {wp} {f:.9}");
            }
            println!(
                "ENERGY t {:.6} plate0 {:.7} tow {:.7} jet {:.7} fluid {:.7} plate {:.7} res {:.2e}",
                p.t, plate_initial, towing, jet, fluid, plate_final, residual
            );
        }
        let (tp, fp, cp) = peak.value();
        let (tm, vm, sm) = minp.value();
        let (tk, vk, sk) = maxk.value();
        Outcome {
            class,
            t_end,
            peak: (fp, tp, cp),
            min_p: (-vm, tm, sm),
            max_k: (vk, tk, sk),
            c_dot0: ss.lambda,
            residual,
            steps,
            rejected,
            evals: self.evals,
            wake_cells: self.wake.len(),
            note,
        }
    }
}

fn proto(case: &Case, model: &Model, opts: Opts) -> (Outcome, f64) {
    let mut best = f64::INFINITY;
    let mut out = None;
    let reps = if opts.tol < 1e-6 { 1 } else { 3 };
    for _ in 0..reps {
        let t0 = Instant::now();
        let mut s = Stepper::new(model, case.groups(), opts);
        let o = s.run();
        best = best.min(t0.elapsed().as_secs_f64() * 1e6);
        out = Some(o);
    }
    (out.unwrap(), best)
}

fn print_row(label: &str, case: &Case, o: &Outcome, us: f64) {
    let sc = case.scales();
    let kn = sc.force_n_per_m / 1e3;
    let kpa = sc.pressure_pa / 1e3;
    let mpa = sc.stress_pa / 1e6;
    println!(
        "  {label:<14} {:<16} c_dot(0) {:.5} t_end {:.6}  F {:8.3} kN/m at {:.5} (c {:.4})  pmin {:8.2} kPa at {:.4}  \
         stress {:7.2} MPa at {:.4}  res {:.1e}  steps {:5} rej {:3} evals {:5} cells {:5}  {:8.0} us {}",
        o.class.name(),
        o.c_dot0,
        o.t_end,
        o.peak.0 * kn,
        o.peak.1,
        o.peak.2,
        o.min_p.0 * kpa,
        o.min_p.1,
        o.max_k.0 * mpa,
        o.max_k.1,
        o.residual,
        o.steps,
        o.rejected,
        o.evals,
        o.wake_cells,
        us,
        o.note
    );
}

fn old_heun(case: &Case, dt: Option<f64>) -> (Outcome, f64) {
    let num = Numerics {
        dt,
        ..Numerics::default()
    };
    let model = Model::new(case.modes, &num).expect("valid model");
    let t0 = Instant::now();
    let s = solve(case.groups(), &model, &num, Record::Summary);
    let us = t0.elapsed().as_secs_f64() * 1e6;
    (
        Outcome {
            class: s.termination,
            t_end: s.t_end,
            peak: (s.peak.force, s.peak.t, s.peak.c),
            min_p: (s.min_pressure.value, s.min_pressure.t, s.min_pressure.s),
            max_k: (s.max_curvature.value, s.max_curvature.t, s.max_curvature.s),
            c_dot0: s.c_dot_initial,
            residual: s.energy.residual_rel,
            steps: s.steps,
            rejected: 0,
            evals: 2 * s.steps,
            wake_cells: 0,
            note: String::new(),
        },
        us,
    )
}

fn cases() -> Vec<(&'static str, Case)> {
    let p = Case::paper();
    let with = |f: &dyn Fn(&mut Case)| {
        let mut c = p;
        f(&mut c);
        c
    };
    vec![
        ("paper elastic", p),
        ("paper rigid", with(&|c| c.modes = 2)),
        (
            "zero angle r",
            with(&|c| {
                c.modes = 2;
                c.v_m_s = 4.0
            }),
        ),
        ("D = 1e10", with(&|c| c.plate.rigidity_n_m = 1e10)),
        ("rho_S = 1", with(&|c| c.plate.density_kg_m3 = 1.0)),
        (
            "12m a16 V0.5",
            with(&|c| {
                c.modes = 12;
                c.alpha_deg = 16.0;
                c.v_m_s = 0.5
            }),
        ),
        (
            "jump a2 V8.7",
            with(&|c| {
                c.alpha_deg = 2.0;
                c.v_m_s = 8.7
            }),
        ),
        (
            "jump a10 V5.4",
            with(&|c| {
                c.alpha_deg = 10.0;
                c.v_m_s = 5.4
            }),
        ),
        (
            "zero a10 V5",
            with(&|c| {
                c.alpha_deg = 10.0;
                c.v_m_s = 5.0
            }),
        ),
        (
            "exit r a14 V1",
            with(&|c| {
                c.modes = 2;
                c.alpha_deg = 14.0;
                c.v_m_s = 1.0
            }),
        ),
        (
            "exit r a12 V2",
            with(&|c| {
                c.modes = 2;
                c.alpha_deg = 12.0;
                c.v_m_s = 2.0
            }),
        ),
        (
            "revers r a10 V3",
            with(&|c| {
                c.modes = 2;
                c.alpha_deg = 10.0;
                c.v_m_s = 3.0
            }),
        ),
        (
            "revers r a12 V3.5",
            with(&|c| {
                c.modes = 2;
                c.alpha_deg = 12.0;
                c.v_m_s = 3.5
            }),
        ),
        (
            "jump a5.5 V8.7",
            with(&|c| {
                c.alpha_deg = 5.5;
                c.v_m_s = 8.7
            }),
        ),
        (
            "jump a2 V6",
            with(&|c| {
                c.alpha_deg = 2.0;
                c.v_m_s = 6.0
            }),
        ),
        (
            "full a10 V6",
            with(&|c| {
                c.alpha_deg = 10.0;
                c.v_m_s = 6.0
            }),
        ),
        (
            "alu U40 e",
            with(&|c| {
                // Aluminium, thinner: h 20 mm, rho 2700, D = E h^3 / (12 (1 - nu^2)), E 70 GPa.
                c.plate.thickness_m = 0.02;
                c.plate.density_kg_m3 = 2700.0;
                c.plate.rigidity_n_m = 70e9 * 0.02f64.powi(3) / (12.0 * (1.0 - 0.33 * 0.33));
                c.u_m_s = 40.0;
            }),
        ),
        (
            "alu U40 a6 V3",
            with(&|c| {
                c.plate.thickness_m = 0.02;
                c.plate.density_kg_m3 = 2700.0;
                c.plate.rigidity_n_m = 70e9 * 0.02f64.powi(3) / (12.0 * (1.0 - 0.33 * 0.33));
                c.u_m_s = 40.0;
                c.alpha_deg = 6.0;
                c.v_m_s = 3.0;
            }),
        ),
    ]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let quick = args.iter().any(|a| a == "quick");
    let no_old = args.iter().any(|a| a == "cases");
    let getf = |k: &str, d: f64| -> f64 {
        args.iter()
            .find_map(|a| a.strip_prefix(k).and_then(|v| v.parse().ok()))
            .unwrap_or(d)
    };
    let elf = getf("elf=", Opts::default().el_factor);
    let ff = getf("ff=", Opts::default().f_factor);
    let grow = getf("grow=", 4.0);
    let tparam = args.iter().any(|a| a == "tparam");
    let fixed = getf("fixed=", 0.0);
    let hmax = getf("hmax=", f64::INFINITY);
    let wf = getf("wf=", Opts::default().w_factor);
    let pec = args.iter().any(|a| a == "pec");
    let method = |o: Opts| -> Opts {
        let o = Opts {
            el_factor: elf,
            f_factor: ff,
            grow,
            time_param: tparam,
            fixed,
            hmax,
            w_factor: wf,
            pec,
            ..o
        };
        if args.iter().any(|a| a == "expeuler") {
            Opts { pece: false, ..o }
        } else if args.iter().any(|a| a == "trap") {
            Opts {
                exponential: false,
                ..o
            }
        } else if args.iter().any(|a| a == "heun") {
            Opts {
                exponential: false,
                explicit: true,
                ..o
            }
        } else {
            o
        }
    };
    let tol: f64 = args
        .iter()
        .find_map(|a| a.strip_prefix("tol=").and_then(|v| v.parse().ok()))
        .unwrap_or(Opts::default().tol);
    if args.iter().any(|a| a == "trace") {
        let pick = args.iter().find_map(|a| {
            a.strip_prefix("case=")
                .and_then(|v| v.parse::<usize>().ok())
        });
        let mut case = match pick {
            Some(i) => cases()[i].1,
            None => Case::paper(),
        };
        if args.iter().any(|a| a == "rigid") {
            case.modes = 2;
        }
        let model = Model::new(case.modes, &Numerics::default()).expect("valid model");
        let mut s = Stepper::new(
            &model,
            case.groups(),
            method(Opts {
                tol,
                trace: true,
                ..Opts::default()
            }),
        );
        let o = s.run();
        print_row("trace", &case, &o, 0.0);
        return;
    }
    let list = cases();
    if let Some(reps) = args.iter().find_map(|a| {
        a.strip_prefix("bench=")
            .and_then(|v| v.parse::<usize>().ok())
    }) {
        // Wall time of repeated runs with the model prebuilt (as in a sweep): min and median.
        for (label, case) in &list[..2] {
            let model = Model::new(case.modes, &Numerics::default()).expect("valid model");
            for (what, regime) in [("summary", false), ("regime", true)] {
                let mut times = Vec::new();
                let mut steps = 0;
                for _ in 0..reps {
                    let t0 = Instant::now();
                    let mut s = Stepper::new(
                        &model,
                        case.groups(),
                        method(Opts {
                            tol,
                            regime,
                            ..Opts::default()
                        }),
                    );
                    let o = s.run();
                    times.push(t0.elapsed().as_secs_f64() * 1e6);
                    steps = o.steps;
                }
                times.sort_by(|a, b| a.partial_cmp(b).unwrap());
                println!(
                    "{label:<14} {what:<8} steps {steps:4}  min {:8.0} us  median {:8.0} us",
                    times[0],
                    times[reps / 2]
                );
            }
        }
        return;
    }
    if let Some(i) = args
        .iter()
        .find_map(|a| a.strip_prefix("one=").and_then(|v| v.parse::<usize>().ok()))
    {
        let (label, case) = &list[i];
        let model = Model::new(case.modes, &Numerics::default()).expect("valid model");
        let regime = args.iter().any(|a| a == "regime");
        let mut s = Stepper::new(
            &model,
            case.groups(),
            method(Opts {
                tol,
                regime,
                ..Opts::default()
            }),
        );
        let o = s.run();
        print_row(label, case, &o, 0.0);
        println!(
            "jacobi builds {} sweeps {}",
            BUILDS.load(std::sync::atomic::Ordering::Relaxed),
            SWEEPS.load(std::sync::atomic::Ordering::Relaxed)
        );
        return;
    }
    let first = args
        .iter()
        .find_map(|a| {
            a.strip_prefix("first=")
                .and_then(|v| v.parse::<usize>().ok())
        })
        .unwrap_or(list.len());
    let list = if quick { &list[..2] } else { &list[..first] };
    if let Some(modes) = args.iter().find_map(|a| {
        a.strip_prefix("grid=")
            .and_then(|v| v.parse::<usize>().ok())
    }) {
        // The 6 x 8 grid of benches/sweep.rs, Regime record: prototype vs old solver, runs
        // interleaved (same load), class agreement.
        let num = Numerics::default();
        let model = Model::new(modes, &num).expect("valid model");
        let (mut t_new, mut t_old, mut steps_new, mut steps_old, mut agree, mut total) =
            (0.0, 0.0, 0usize, 0usize, 0usize, 0usize);
        for ia in 0..6 {
            for iv in 0..8 {
                let mut case = Case::paper();
                case.modes = modes;
                case.alpha_deg = 2.0 + 14.0 * ia as f64 / 5.0;
                case.v_m_s = 0.5 + 9.5 * iv as f64 / 7.0;
                let t0 = Instant::now();
                let mut st = Stepper::new(
                    &model,
                    case.groups(),
                    method(Opts {
                        tol,
                        regime: true,
                        ..Opts::default()
                    }),
                );
                let o = st.run();
                t_new += t0.elapsed().as_secs_f64();
                let t0 = Instant::now();
                let s = solve(case.groups(), &model, &num, Record::Regime);
                t_old += t0.elapsed().as_secs_f64();
                steps_new += o.steps;
                steps_old += s.steps;
                total += 1;
                if o.class == s.termination {
                    agree += 1;
                } else {
                    println!(
                        "  differ at alpha {:.1} V {:.2}: new {} (t {:.4}) old {} (t {:.4})",
                        case.alpha_deg,
                        case.v_m_s,
                        o.class.name(),
                        o.t_end,
                        s.termination.name(),
                        s.t_end
                    );
                }
            }
        }
        println!(
            "grid {modes} modes: new {:.1} ms ({} steps), old {:.1} ms ({} steps), classes agree {agree}/{total}",
            t_new * 1e3, steps_new, t_old * 1e3, steps_old
        );
        return;
    }
    if args.iter().any(|a| a == "fixedcheck") {
        // Fixed steps (no error control), t as the variable: the class must not depend on dt.
        for (label, case) in list {
            let model = Model::new(case.modes, &Numerics::default()).expect("valid model");
            let mut row = format!("{label:<18}");
            let dts: Vec<f64> = args
                .iter()
                .find_map(|a| {
                    a.strip_prefix("dts=")
                        .map(|v| v.split(',').filter_map(|x| x.parse().ok()).collect())
                })
                .unwrap_or_else(|| vec![1e-3, 1e-4, 1e-5]);
            for dt in dts {
                let opts = Opts {
                    fixed: dt,
                    time_param: true,
                    ..method(Opts::default())
                };
                let o = proto(case, &model, opts).0;
                row += &format!(
                    " dt {dt:.0e}: {:<16} t_end {:.5} |",
                    o.class.name(),
                    o.t_end
                );
            }
            let old = old_heun(case, Some(1e-5)).0;
            row += &format!(
                " old Heun dt 1e-5: {} t_end {:.5}",
                old.class.name(),
                old.t_end
            );
            println!("{row}");
        }
        return;
    }
    if args.iter().any(|a| a == "conv") {
        // Default vs 100x tighter: class, t_end, peak force, min pressure, max stress.
        println!(
            "{:<16} {:<13} {:>9} {:>8} {:>8} {:>8} {:>6} {:>6} {:>8} {:>8}",
            "case", "class", "dt_end", "dF%", "dp%", "dk%", "steps", "evals", "us", "res"
        );
        let mut tot = (0usize, 0usize, 0.0f64);
        for (label, case) in list {
            let model = Model::new(case.modes, &Numerics::default()).expect("valid model");
            let (o1, us) = proto(
                case,
                &model,
                method(Opts {
                    tol,
                    ..Opts::default()
                }),
            );
            let (o2, _) = proto(
                case,
                &model,
                method(Opts {
                    tol: tol / 100.0,
                    ..Opts::default()
                }),
            );
            let rel = |a: f64, b: f64| {
                if b.abs() > 0.0 {
                    100.0 * (a / b - 1.0)
                } else {
                    0.0
                }
            };
            let jump = o1.class == Termination::WettingJump;
            let df = if jump {
                f64::NAN
            } else {
                rel(o1.peak.0, o2.peak.0)
            };
            let dp = if jump {
                f64::NAN
            } else {
                rel(o1.min_p.0, o2.min_p.0)
            };
            let dk = rel(o1.max_k.0, o2.max_k.0);
            let dt = o1.t_end - o2.t_end;
            let ok = o1.class == o2.class
                && dt.abs() <= 1e-4
                && !(df.abs() > 0.5)
                && !(dp.abs() > 0.5)
                && !(dk.abs() > 0.5);
            println!(
                "{:<16} {:<13} {:>9.1e} {:>8.3} {:>8.3} {:>8.3} {:>6} {:>6} {:>8.0} {:>8.1e} {}",
                label,
                o1.class.name(),
                dt,
                df,
                dp,
                dk,
                o1.steps,
                o1.evals,
                us,
                o1.residual,
                if ok { "ok" } else { "FAIL" }
            );
            tot.0 += o1.steps;
            tot.1 += o1.evals;
            tot.2 += us;
        }
        println!("total steps {} evals {} us {:.0}", tot.0, tot.1, tot.2);
        return;
    }
    for (label, case) in list {
        println!(
            "{label}: alpha {} V {} modes {} D {:.3e} rho_S {}",
            case.alpha_deg,
            case.v_m_s,
            case.modes,
            case.plate.rigidity_n_m,
            case.plate.density_kg_m3
        );
        let model = Model::new(case.modes, &Numerics::default()).expect("valid model");
        for (name, opts) in [
            (
                "tol",
                method(Opts {
                    tol,
                    ..Opts::default()
                }),
            ),
            (
                "tol/100",
                method(Opts {
                    tol: tol / 100.0,
                    ..Opts::default()
                }),
            ),
        ] {
            let (o, us) = proto(case, &model, opts);
            print_row(name, case, &o, us);
        }
        if !no_old {
            for dt in [None, Some(2.5e-5)] {
                let omega = case.omega_max();
                if let Some(d) = dt {
                    if omega * d > 0.5 {
                        continue;
                    }
                }
                let (o, us) = old_heun(case, dt);
                let label = match dt {
                    None => "heun default".to_string(),
                    Some(d) => format!("heun {d:.1e}"),
                };
                print_row(&label, case, &o, us);
            }
        }
    }
}
