//! Modal integrals over the wetted length 0 < u < c, as functions of c; model.md 2.2-2.9.
//!
//! - P_k(c) = int_0^c sqrt((c-u)/u) psi_k du and P'_k(c) (with psi_k'): Kutta, [P] eq. (9),
//!   and Wagner, [P] eq. (10).
//! - I_k(c) = int_0^c sqrt(u/(c-u)) psi_k du, J_k (with psi_k') and dI_k/dc: [P] eq. (11) and its
//!   time derivative (model.md 2.6).
//! - The bilinear form B_c(f, g) = int int f G_c g = (pi c^2 / 8) sum_n C_n[f] C_n[g] / n with
//!   C_n[f] = (2/pi) int_0^pi f(s(theta)) sin(theta) sin(n theta) d theta (model.md 2.8) gives the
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
    /// Chebyshev polynomials T_k at the current c (scratch for the table).
    cheb: Vec<f64>,
}

impl ModalValues {
    pub fn zeros(layout: Layout) -> Self {
        Self {
            layout,
            c: 0.0,
            flat: vec![0.0; layout.len()],
            cheb: Vec::new(),
        }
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

/// Chebyshev interpolants in c of every modal entry on (0, c_hi), built once per mode count and
/// shared by reference between runs (it depends on no physical parameter).
#[derive(Debug, Clone)]
pub struct ModalTable {
    pub layout: Layout,
    /// Upper end of the c interval covered (a little beyond 1, for predictor stages).
    pub c_hi: f64,
    /// Number of Chebyshev coefficients per entry.
    degree: usize,
    /// Coefficients, degree-major: coef[k * len + e], so that evaluation is a sequence of
    /// vectorisable axpy over the entries.
    coef: Vec<f64>,
}

impl ModalTable {
    /// Samples `ModalValues::direct` at `degree` Chebyshev points of (0, c_hi).
    pub fn build(modes: &Modes, rule: &ThetaRule, nc: usize, c_hi: f64, degree: usize) -> Self {
        let layout = Layout { n: modes.len(), nc };
        let len = layout.len();
        let samples: Vec<ModalValues> = (0..degree)
            .map(|m| {
                let x = (PI * (m as f64 + 0.5) / degree as f64).cos();
                ModalValues::direct(modes, rule, nc, 0.5 * c_hi * (1.0 + x))
            })
            .collect();
        let mut coef = vec![0.0; len * degree];
        let mut cosines = vec![0.0; degree * degree];
        for k in 0..degree {
            for m in 0..degree {
                cosines[k * degree + m] = (PI * k as f64 * (m as f64 + 0.5) / degree as f64).cos();
            }
        }
        for e in 0..len {
            for k in 0..degree {
                let mut s = 0.0;
                for (m, sm) in samples.iter().enumerate() {
                    s += sm.flat[e] * cosines[k * degree + m];
                }
                let norm = if k == 0 { 1.0 } else { 2.0 };
                coef[k * len + e] = norm * s / degree as f64;
            }
        }
        Self {
            layout,
            c_hi,
            degree,
            coef,
        }
    }

    /// A value holder sized for this table.
    pub fn values(&self) -> ModalValues {
        let mut v = ModalValues::zeros(self.layout);
        v.cheb = vec![0.0; self.degree];
        v
    }

    /// Evaluates the chosen entries at c into `out` (no allocation).
    pub fn eval_into(&self, c: f64, part: Part, out: &mut ModalValues) {
        debug_assert!(out.cheb.len() == self.degree);
        let x = 2.0 * c / self.c_hi - 1.0;
        let t = &mut out.cheb;
        t[0] = 1.0;
        if self.degree > 1 {
            t[1] = x;
        }
        for k in 2..self.degree {
            t[k] = 2.0 * x * t[k - 1] - t[k - 2];
        }
        let range = part.range(&self.layout);
        let len = self.layout.len();
        let dst = &mut out.flat[range.clone()];
        dst.fill(0.0);
        for (k, tk) in t.iter().enumerate() {
            let src = &self.coef[k * len + range.start..k * len + range.end];
            for (d, s) in dst.iter_mut().zip(src) {
                *d += s * tk;
            }
        }
        out.c = c;
    }
}

/// Which entries of the table to evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// Vectors and matrices of the dynamics and the towing power: `Dynamics` + `Towing`.
    Core,
    /// What one evaluation of the rates needs: P, P', I, J, dI/dc, m, n, r.
    Dynamics,
    /// q and w, needed only for the towing power (at accepted steps, for the energy budget).
    Towing,
    /// The sine coefficients C_n of the modes, for the pressure and the flow potential.
    Spectral,
    All,
}

impl Part {
    /// The entries of this part, a contiguous range of the layout.
    pub fn range(&self, l: &Layout) -> std::ops::Range<usize> {
        match self {
            Part::Core => 0..l.core_len(),
            Part::Dynamics => 0..l.mat_off(3),
            Part::Towing => l.mat_off(3)..l.core_len(),
            Part::Spectral => l.core_len()..l.len(),
            Part::All => 0..l.len(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rigid_closed_forms() {
        // model.md 5: m_00 = pi c^2/8, P_0 = I_0 = pi c/2; psi_1 = sqrt3(2u-1).
        let modes = Modes::new(2);
        let rule = ThetaRule::new(64);
        let c = 0.6;
        let v = ModalValues::direct(&modes, &rule, 24, c);
        let r3 = 3f64.sqrt();
        assert!((v.added_mass()[(0, 0)] - PI * c * c / 8.0).abs() < 1e-14);
        assert!((v.p()[0] - PI * c / 2.0).abs() < 1e-14);
        assert!((v.i()[0] - PI * c / 2.0).abs() < 1e-14);
        // P_1 = sqrt3 (2 pi c^2/8 - pi c/2), I_1 = sqrt3 (2*3 pi c^2/8 - pi c/2)
        assert!((v.p()[1] - r3 * (PI * c * c / 4.0 - PI * c / 2.0)).abs() < 1e-14);
        assert!((v.i()[1] - r3 * (3.0 * PI * c * c / 4.0 - PI * c / 2.0)).abs() < 1e-14);
        assert!((v.j()[1] - 2.0 * r3 * PI * c / 2.0).abs() < 1e-14);
    }
}
