//! Modal integrals over the wetted length 0 < u < c, as functions of c; model.md 2.2-2.9.
//!
//! - P_k(c) = int_0^c sqrt((c-u)/u) psi_k du and P'_k(c) (with psi_k'): Kutta, \[P\] eq. (9),
//!   and Wagner, \[P\] eq. (10).
//! - I_k(c) = int_0^c sqrt(u/(c-u)) psi_k du, J_k (with psi_k') and dI_k/dc: \[P\] eq. (11) and its
//!   time derivative (model.md 2.6).
//! - The bilinear form B_c(f, g) = int int f G_c g = (pi c^2 / 8) sum_n C_n\[f\] C_n\[g\] / n with
//!   C_n\[f\] = (2/pi) int_0^pi f(s(theta)) sin(theta) sin(n theta) d theta (model.md 2.8) gives the
//!   added mass m_jk = B_c(psi_j, psi_k), n_jk = B_c(psi_j, psi_k'), r_jk = B_c(psi_j, psi_k''),
//!   and for the towing power q_jk = B_c(psi_j', psi_k'), w_jk = B_c(psi_j', psi_k'').
//! - The coefficients C_n of psi_k, psi_k', psi_k'' themselves, for the pressure (model.md 2.7).
//!
//! Every entry is an entire function of c. [`ModalTable`] samples them once at Chebyshev points
//! of (0, c_hi) and evaluates the Chebyshev interpolant inside the time loop, so that no mode is
//! re-evaluated there; [`ModalValues::direct`] is the reference it is tested against.

use super::quadrature::ThetaRule;
use crate::plate::Modes;
use nalgebra::DMatrixView;
use std::f64::consts::PI;

/// Where each quantity sits in the flat vector of entries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// Number of modes N.
    pub n: usize,
    /// Number of sine terms N_c in C_n, n = 1..N_c.
    pub nc: usize,
}

impl Layout {
    /// Entries needed by the dynamics: 5 vectors and 5 matrices.
    pub fn core_len(&self) -> usize {
        5 * self.n + 5 * self.n * self.n
    }
    /// All entries: the core plus 3 coefficient matrices N_c x N for the pressure.
    pub fn len(&self) -> usize {
        self.core_len() + 3 * self.nc * self.n
    }
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
    fn vec_off(&self, v: usize) -> usize {
        v * self.n
    }
    fn mat_off(&self, m: usize) -> usize {
        5 * self.n + m * self.n * self.n
    }
    fn spec_off(&self, d: usize) -> usize {
        self.core_len() + d * self.nc * self.n
    }
}

/// The modal quantities at one wetted length c, in a flat preallocated vector.
#[derive(Debug, Clone)]
pub struct ModalValues {
    pub layout: Layout,
    pub c: f64,
    flat: Vec<f64>,
    /// Chebyshev polynomials T_k at the current c (scratch for the table), and the piece's
    /// coordinate x they were formed at (NaN: none yet): an evaluation of another part at the
    /// same point (the towing power and the pressure after the dynamics) reuses them.
    cheb: Vec<f64>,
    cheb_x: f64,
    /// C_n of every mode is zero to round-off for n > sine_extent (N_c unless the values
    /// come from a [`ModalTable`], which knows its coefficients on the piece of c).
    sine_extent: usize,
}

impl ModalValues {
    pub fn zeros(layout: Layout) -> Self {
        Self {
            layout,
            c: 0.0,
            flat: vec![0.0; layout.len()],
            cheb: Vec::new(),
            cheb_x: f64::NAN,
            sine_extent: layout.nc,
        }
    }

    /// The number of sine terms that can be above round-off at this c: C_n[psi_k^(d)] is zero
    /// to round-off of its group's scale for every mode k and n > `sine_extent()` (for a
    /// rigid plate 2: psi_0 and psi_1 are polynomials of degree 0 and 1 in cos theta).
    pub fn sine_extent(&self) -> usize {
        self.sine_extent
    }

    /// All entries, in layout order.
    pub fn flat(&self) -> &[f64] {
        &self.flat
    }

    fn vec(&self, v: usize) -> &[f64] {
        let o = self.layout.vec_off(v);
        &self.flat[o..o + self.layout.n]
    }
    fn mat(&self, m: usize) -> DMatrixView<'_, f64> {
        let n = self.layout.n;
        let o = self.layout.mat_off(m);
        DMatrixView::from_slice(&self.flat[o..o + n * n], n, n)
    }

    /// P_k(c), the Kutta/Wagner weight sqrt((c-u)/u) against psi_k.
    pub fn p(&self) -> &[f64] {
        self.vec(0)
    }
    /// P'_k(c): sqrt((c-u)/u) against psi_k'.
    pub fn p_prime(&self) -> &[f64] {
        self.vec(1)
    }
    /// I_k(c): sqrt(u/(c-u)) against psi_k.
    pub fn i(&self) -> &[f64] {
        self.vec(2)
    }
    /// J_k(c): sqrt(u/(c-u)) against psi_k'.
    pub fn j(&self) -> &[f64] {
        self.vec(3)
    }
    /// dI_k/dc = J_k + (1/2) int psi_k du / sqrt(u(c-u)) (model.md 2.6).
    pub fn di_dc(&self) -> &[f64] {
        self.vec(4)
    }
    /// Added mass m_jk = B_c(psi_j, psi_k), symmetric positive definite.
    pub fn added_mass(&self) -> DMatrixView<'_, f64> {
        self.mat(0)
    }
    /// n_jk = B_c(psi_j, psi_k').
    pub fn n(&self) -> DMatrixView<'_, f64> {
        self.mat(1)
    }
    /// r_jk = B_c(psi_j, psi_k'').
    pub fn r(&self) -> DMatrixView<'_, f64> {
        self.mat(2)
    }
    /// q_jk = B_c(psi_j', psi_k').
    pub fn q(&self) -> DMatrixView<'_, f64> {
        self.mat(3)
    }
    /// w_jk = B_c(psi_j', psi_k'').
    pub fn w(&self) -> DMatrixView<'_, f64> {
        self.mat(4)
    }
    /// C_n[psi_k^(d)] for d = 0, 1, 2 as an N_c x N matrix (row n-1, column k).
    pub fn spectral(&self, d: usize) -> DMatrixView<'_, f64> {
        let (n, nc) = (self.layout.n, self.layout.nc);
        let o = self.layout.spec_off(d);
        DMatrixView::from_slice(&self.flat[o..o + n * nc], nc, n)
    }

    /// All entries at c by quadrature with direct mode evaluation (the reference; not for the
    /// time loop).
    pub fn direct(modes: &Modes, rule: &ThetaRule, nc: usize, c: f64) -> Self {
        let layout = Layout { n: modes.len(), nc };
        let mut out = Self::zeros(layout);
        out.c = c;
        let n = layout.n;
        let mut sin_n = vec![0.0; nc + 1];
        // spectral[d][(n-1) + nc*k]
        let mut spec = vec![vec![0.0; nc * n]; 3];
        for q in 0..rule.len() {
            let (th, wq, cq, sq) = (rule.theta[q], rule.weight[q], rule.cos[q], rule.sin[q]);
            let u = rule.u(q, c);
            // sin(m theta) by the recurrence sin((m+1)x) = 2 cos x sin(mx) - sin((m-1)x).
            sin_n[0] = 0.0;
            if nc >= 1 {
                sin_n[1] = th.sin();
            }
            for m in 2..=nc {
                sin_n[m] = 2.0 * cq * sin_n[m - 1] - sin_n[m - 2];
            }
            for k in 0..n {
                let psi = modes.eval(k, u);
                let wp = 0.5 * c * (1.0 + cq) * wq;
                let wm = 0.5 * c * (1.0 - cq) * wq;
                out.flat[layout.vec_off(0) + k] += wp * psi[0];
                out.flat[layout.vec_off(1) + k] += wp * psi[1];
                out.flat[layout.vec_off(2) + k] += wm * psi[0];
                out.flat[layout.vec_off(3) + k] += wm * psi[1];
                out.flat[layout.vec_off(4) + k] += 0.5 * wq * psi[0];
                for d in 0..3 {
                    let v = (2.0 / PI) * wq * sq * psi[d];
                    for m in 1..=nc {
                        spec[d][(m - 1) + nc * k] += v * sin_n[m];
                    }
                }
            }
        }
        for k in 0..n {
            out.flat[layout.vec_off(4) + k] += out.flat[layout.vec_off(3) + k];
        }
        let scale = PI * c * c / 8.0;
        let pairs = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2)];
        for (mi, (df, dg)) in pairs.iter().enumerate() {
            for j in 0..n {
                for k in 0..n {
                    let mut s = 0.0;
                    for m in 1..=nc {
                        s += spec[*df][(m - 1) + nc * j] * spec[*dg][(m - 1) + nc * k] / m as f64;
                    }
                    out.flat[layout.mat_off(mi) + j + n * k] = scale * s;
                }
            }
        }
        for (d, sp) in spec.iter().enumerate() {
            let o = layout.spec_off(d);
            out.flat[o..o + nc * n].copy_from_slice(sp);
        }
        out
    }
}

mod sampler;
mod table;
mod terms;

pub use sampler::Sampler;
pub use table::{ModalTable, Part};
pub use terms::TAIL_TOL;

#[cfg(test)]
mod tests;
