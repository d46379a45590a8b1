//! The structural oscillator of the modal equations (model.md 2.8) for a mass matrix frozen over
//! a step: M a'' + K a = f with M = M_bar = L L^T and K = gamma diag(lambda_k^4). In the
//! coordinates q = U^T L^T a, with S = L^-1 K L^-T = U diag(omega^2) U^T, the free motion is n
//! uncoupled oscillators q_j'' + omega_j^2 q_j = 0, which the stepper propagates exactly
//! (docs/numerics.md, "Exponential integrator"). The eigenvectors come from cyclic Jacobi
//! started from the last step's, so that one or two sweeps suffice.
//!
//! A rigid plate (K = 0) needs none of this: every basis is modal, L = U = 1, omega = 0.

#![allow(clippy::needless_range_loop)] // small dense kernels indexed in lockstep

mod jacobi;

use crate::dynamics::cholesky::reciprocal_pivots;
use crate::dynamics::cholesky_in_place;
use crate::params::MODES_MAX;
use jacobi::{jacobi_eigen, mat_mul};

/// Fixed-size scratch for one modal vector.
pub type Modal = [f64; MODES_MAX];

/// The decomposition for one frozen mass matrix.
#[derive(Debug, Clone)]
pub struct Oscillator {
    n: usize,
    /// Cholesky factor L of M_bar (lower triangle, column-major; the upper triangle is not read).
    l: Vec<f64>,
    /// 1 / L_ii: the triangular solves, chains of dependent steps, multiply by them.
    inv: Modal,
    /// Eigenvectors U of S in columns.
    u: Vec<f64>,
    /// omega_j.
    pub omega: Modal,
    /// Scratch: S, then its eigenvalues on the diagonal; a product; the Jacobi rotations.
    s: Vec<f64>,
    tmp: Vec<f64>,
    v: Vec<f64>,
    /// Jacobi stops when the off-diagonal mass of U^T S U is at most sqrt(off_bound) of its
    /// diagonal ([`Oscillator::to_accuracy`]); the remainder is dropped, an operator error of
    /// that relative size.
    off_bound: f64,
}

/// The tightest decomposition: off-diagonal mass 1e-12 of the diagonal (fixed steps, whose
/// error falls like dt^2 or faster, far below any tolerance).
pub const OFF_TIGHT: f64 = 1e-12;

impl Oscillator {
    /// Decomposes to a relative off-diagonal residual `rel` (at least [`OFF_TIGHT`]).
    pub fn to_accuracy(mut self, rel: f64) -> Self {
        let r = rel.max(OFF_TIGHT);
        self.off_bound = r * r;
        self
    }

    /// The identity decomposition (L = U = 1, omega = 0).
    pub fn identity(n: usize) -> Self {
        let mut o = Self {
            n,
            l: vec![0.0; n * n],
            inv: [1.0; MODES_MAX],
            u: vec![0.0; n * n],
            omega: [0.0; MODES_MAX],
            s: vec![0.0; n * n],
            tmp: vec![0.0; n * n],
            v: vec![0.0; n * n],
            off_bound: OFF_TIGHT * OFF_TIGHT,
        };
        for i in 0..n {
            o.l[i + n * i] = 1.0;
            o.u[i + n * i] = 1.0;
        }
        o
    }

    /// Decomposes for the mass matrix `m` (column-major, symmetric positive definite) and the
    /// diagonal stiffness `k`, with Jacobi started from the eigenvectors `warm` (the last
    /// step's; `None`: from the identity). False if `m` is not positive definite.
    pub fn build(&mut self, m: &[f64], k: &[f64], warm: Option<&Oscillator>) -> bool {
        crate::with_modes!(self.n, Self::build_fixed(self, m, k, warm))
    }

    /// [`Oscillator::build`] for N = n modes, on AVX2 where the CPU has it.
    pub fn build_fixed<const N: usize>(
        &mut self,
        m: &[f64],
        k: &[f64],
        warm: Option<&Oscillator>,
    ) -> bool {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.build_avx2::<N>(m, k, warm) };
        }
        self.build_base::<N>(m, k, warm)
    }

    /// [`Oscillator::build_base`] compiled for AVX2 (its kernels inlined): no FMA, the same
    /// operations in the same order, so bit-identical to the baseline build.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn build_avx2<const N: usize>(
        &mut self,
        m: &[f64],
        k: &[f64],
        warm: Option<&Oscillator>,
    ) -> bool {
        self.build_base::<N>(m, k, warm)
    }

    #[inline(always)]
    fn build_base<const N: usize>(
        &mut self,
        m: &[f64],
        k: &[f64],
        warm: Option<&Oscillator>,
    ) -> bool {
        debug_assert_eq!(self.n, N);
        match warm {
            Some(w) => {
                // S' = W^T S W = X^T K X with X = L^-T W, nearly diagonal; then U = W V.
                if !self.factor::<N>(m) {
                    return false;
                }
                self.warm_s::<N>(k, &w.u);
                jacobi_eigen::<N>(&mut self.s, &mut self.v, self.off_bound);
                mat_mul::<N>(&w.u, &self.v, &mut self.u);
            }
            None => {
                if !self.build_s::<N>(m, k) {
                    return false;
                }
                jacobi_eigen::<N>(&mut self.s, &mut self.u, self.off_bound);
            }
        }
        for i in 0..N {
            self.omega[i] = self.s[i + N * i].max(0.0).sqrt();
        }
        true
    }

    /// L = chol(M) (its upper triangle is left as M's: nothing reads it); false if M is not
    /// positive definite.
    #[inline(always)]
    fn factor<const N: usize>(&mut self, m: &[f64]) -> bool {
        let l = &mut self.l[..N * N];
        l.copy_from_slice(&m[..N * N]);
        if !cholesky_in_place(N, l) {
            return false;
        }
        reciprocal_pivots::<N>(l, &mut self.inv);
        true
    }

    /// s = X^T diag(k) X (symmetric by construction) with X = L^-T W, X in `tmp`: one
    /// triangular solve per column and half a product, instead of forming S = L^-1 K L^-T
    /// and two products W^T S W.
    #[inline(always)]
    fn warm_s<const N: usize>(&mut self, k: &[f64], w: &[f64]) {
        let (k, w) = (&k[..N], &w[..N * N]);
        let mut col = [0.0; MODES_MAX];
        for j in 0..N {
            col[..N].copy_from_slice(&w[N * j..N * j + N]);
            self.lt_solve::<N>(&mut col[..N]);
            self.tmp[N * j..N * j + N].copy_from_slice(&col[..N]);
        }
        let (x, s) = (&self.tmp[..N * N], &mut self.s[..N * N]);
        for j in 0..N {
            let mut kxj = [0.0; MODES_MAX];
            for r in 0..N {
                kxj[r] = k[r] * x[r + N * j];
            }
            for i in 0..=j {
                let xi = &x[N * i..N * i + N];
                let v: f64 = (0..N).map(|r| xi[r] * kxj[r]).sum();
                s[i + N * j] = v;
                s[j + N * i] = v;
            }
        }
    }

    /// L from M and S = L^-1 K L^-T (symmetrised).
    #[inline(always)]
    fn build_s<const N: usize>(&mut self, m: &[f64], k: &[f64]) -> bool {
        if !self.factor::<N>(m) {
            return false;
        }
        // Column j of S: L^-1 K L^-T e_j.
        let mut col = [0.0; MODES_MAX];
        for j in 0..N {
            col[..N].fill(0.0);
            col[j] = 1.0;
            self.lt_solve::<N>(&mut col[..N]);
            for i in 0..N {
                col[i] *= k[i];
            }
            self.l_solve::<N>(&mut col[..N]);
            self.s[N * j..N * j + N].copy_from_slice(&col[..N]);
        }
        let s = &mut self.s[..N * N];
        for j in 0..N {
            for i in 0..j {
                let x = 0.5 * (s[i + N * j] + s[j + N * i]);
                s[i + N * j] = x;
                s[j + N * i] = x;
            }
        }
        true
    }

    /// x = L^-1 x by columns: each x_i, once final, taken from the rows below it in turn (the
    /// textbook dot products' order, so the same rounding, but contiguous and vectorised).
    #[inline(always)]
    fn l_solve<const N: usize>(&self, x: &mut [f64]) {
        let (l, x) = (&self.l[..N * N], &mut x[..N]);
        for i in 0..N {
            let (head, tail) = x.split_at_mut(i + 1);
            let xi = head[i] * self.inv[i];
            head[i] = xi;
            for (y, lr) in tail.iter_mut().zip(&l[N * i + i + 1..N * i + N]) {
                *y -= lr * xi;
            }
        }
    }

    #[inline(always)]
    fn lt_solve<const N: usize>(&self, x: &mut [f64]) {
        let (l, x) = (&self.l[..N * N], &mut x[..N]);
        for i in (0..N).rev() {
            let mut s = x[i];
            for k in i + 1..N {
                s -= l[k + N * i] * x[k];
            }
            x[i] = s * self.inv[i];
        }
    }

    /// q = U^T L^T x (N = n).
    #[inline(always)]
    pub fn to_modal<const N: usize>(&self, x: &[f64], q: &mut Modal) {
        let (l, x) = (&self.l[..N * N], &x[..N]);
        let mut y = [0.0; MODES_MAX];
        for i in 0..N {
            y[i] = (i..N).map(|k| l[k + N * i] * x[k]).sum();
        }
        self.ut_mul::<N>(&y, q);
    }

    /// x = L^-T U q (N = n); U q by columns (contiguous), each x_i summed in the order of j
    /// from -0 as the iterator sum would.
    #[inline(always)]
    pub fn to_physical<const N: usize>(&self, q: &Modal, x: &mut [f64]) {
        let (u, x) = (&self.u[..N * N], &mut x[..N]);
        x.fill(-0.0);
        for j in 0..N {
            let qj = q[j];
            for (xi, uij) in x.iter_mut().zip(&u[N * j..N * j + N]) {
                *xi += uij * qj;
            }
        }
        self.lt_solve::<N>(x);
    }

    /// The forcing of the modal velocity equation: U^T (L^T dv + tau L^-1 K a) (N = n).
    #[inline(always)]
    pub fn forcing<const N: usize>(
        &self,
        dv: &[f64],
        a: &[f64],
        k: &[f64],
        tau: f64,
        out: &mut Modal,
    ) {
        let (l, dv, a, k) = (&self.l[..N * N], &dv[..N], &a[..N], &k[..N]);
        let mut z = [0.0; MODES_MAX];
        for i in 0..N {
            z[i] = k[i] * a[i];
        }
        self.l_solve::<N>(&mut z[..N]);
        let mut y = [0.0; MODES_MAX];
        for i in 0..N {
            let s: f64 = (i..N).map(|kk| l[kk + N * i] * dv[kk]).sum();
            y[i] = s + tau * z[i];
        }
        self.ut_mul::<N>(&y, out);
    }

    #[inline(always)]
    fn ut_mul<const N: usize>(&self, y: &Modal, out: &mut Modal) {
        let u = &self.u[..N * N];
        for j in 0..N {
            out[j] = (0..N).map(|i| u[i + N * j] * y[i]).sum();
        }
    }
}

/// The phi-functions of the oscillator over one step at theta = tau omega sigma: (cos theta,
/// sin theta / theta, (1 - cos theta) / theta^2, (theta - sin theta) / theta^3,
/// (theta^2 / 2 - 1 + cos theta) / theta^4), the first four by their series below
/// theta = 1e-2 (truncation < 1e-17 there), the last below 0.5 (its closed form cancels like
/// theta^4; 7 terms, truncation < 1e-17 at 0.5).
#[inline(always)]
pub fn phi_functions(theta: f64) -> [f64; 5] {
    let t2 = theta * theta;
    // sum_m (-theta^2)^m / (2m + 4)!
    let series4 = || {
        let mut term = 1.0 / 24.0;
        let mut sum = term;
        for m in 1..7 {
            term *= -t2 / ((2 * m + 3) * (2 * m + 4)) as f64;
            sum += term;
        }
        sum
    };
    if theta.abs() < 1e-2 {
        [
            1.0 - t2 / 2.0 + t2 * t2 / 24.0,
            1.0 - t2 / 6.0 + t2 * t2 / 120.0,
            0.5 - t2 / 24.0 + t2 * t2 / 720.0,
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0,
            series4(),
        ]
    } else {
        let (s, c) = theta.sin_cos();
        let f4 = if theta.abs() < 0.5 {
            series4()
        } else {
            (0.5 * t2 - 1.0 + c) / (t2 * t2)
        };
        [c, s / theta, (1.0 - c) / t2, (theta - s) / (t2 * theta), f4]
    }
}

#[cfg(test)]
mod tests;
