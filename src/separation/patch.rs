//! Modal integrals on the wetted patch d < s < c, as functions of (d, c); model-bv.md BV2-BV5.
//!
//! With l = c - d and s = d + l (1 - cos theta)/2:
//!
//! - P_k = int sqrt((c-s)/(s-d)) psi_k ds, P'_k, P''_k (with psi_k', psi_k''): (9'), (10'), P1;
//! - I_k = int sqrt((s-d)/(c-s)) psi_k ds, J_k (with psi_k'): (11'), H;
//! - dI_k/dc = I_k/l + (1/l) int sqrt((s-d)/(c-s)) (s-d) psi_k' ds and dI_k/dd = J_k - dI_k/dc
//!   (BV4: (d_d + d_c) I_k = J_k);
//! - Z_k = int psi_k ds / sqrt((s-d)(c-s)) (BV4, BV6: P_k + I_k = l Z_k);
//! - the bilinear form B(f, g) = (pi l^2/8) sum_n C_n\[f\] C_n\[g\]/n on the theta grid of (d, c):
//!   m = B(psi, psi), n = B(psi, psi'), r = B(psi, psi'') (the forces, BV5), q = B(psi', psi'),
//!   w = B(psi', psi'') (the towing power, BV8);
//! - the sine coefficients C_n[psi_k^(m)], m = 0, 1, 2, for the pressure (BV5).
//!
//! [`PatchValues::direct`] is the reference: Gauss-Legendre in theta with the modes evaluated at
//! every node. The time loop uses [`super::table::PatchTable`] instead.

use crate::fluid::quadrature::ThetaRule;
use crate::plate::Modes;
use nalgebra::DMatrixView;
use std::f64::consts::PI;

/// The vectors, in layout order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vector {
    P = 0,
    PPrime = 1,
    PSecond = 2,
    I = 3,
    J = 4,
    DiDc = 5,
    DiDd = 6,
    Z = 7,
}

/// The matrices, in layout order: m, n, r, q, w.
pub const MATRICES: usize = 5;
/// Number of vectors.
pub const VECTORS: usize = 8;

/// Where each quantity sits in the flat vector of entries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PatchLayout {
    /// Number of modes N.
    pub n: usize,
    /// Number of sine terms N_c.
    pub nc: usize,
}

impl PatchLayout {
    /// Vectors and matrices (what the dynamics and the towing power need).
    pub fn core_len(&self) -> usize {
        VECTORS * self.n + MATRICES * self.n * self.n
    }
    /// All entries: the core and 3 coefficient matrices N_c x N.
    pub fn len(&self) -> usize {
        self.core_len() + 3 * self.nc * self.n
    }
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
    pub fn vec_off(&self, v: Vector) -> usize {
        v as usize * self.n
    }
    pub fn mat_off(&self, m: usize) -> usize {
        VECTORS * self.n + m * self.n * self.n
    }
    pub fn spec_off(&self, deriv: usize) -> usize {
        self.core_len() + deriv * self.nc * self.n
    }
}

/// The modal quantities at one patch (d, c), in a flat preallocated vector.
#[derive(Debug, Clone)]
pub struct PatchValues {
    pub layout: PatchLayout,
    pub d: f64,
    pub c: f64,
    pub(crate) flat: Vec<f64>,
}

impl PatchValues {
    pub fn zeros(layout: PatchLayout) -> Self {
        Self {
            layout,
            d: 0.0,
            c: 0.0,
            flat: vec![0.0; layout.len()],
        }
    }

    /// The wetted width l = c - d.
    pub fn width(&self) -> f64 {
        self.c - self.d
    }

    /// All entries, in layout order.
    pub fn flat(&self) -> &[f64] {
        &self.flat
    }

    /// One of the vectors (length N).
    pub fn vector(&self, v: Vector) -> &[f64] {
        let o = self.layout.vec_off(v);
        &self.flat[o..o + self.layout.n]
    }
    pub fn p(&self) -> &[f64] {
        self.vector(Vector::P)
    }
    pub fn p_prime(&self) -> &[f64] {
        self.vector(Vector::PPrime)
    }
    pub fn p_second(&self) -> &[f64] {
        self.vector(Vector::PSecond)
    }
    pub fn i(&self) -> &[f64] {
        self.vector(Vector::I)
    }
    pub fn j(&self) -> &[f64] {
        self.vector(Vector::J)
    }
    pub fn di_dc(&self) -> &[f64] {
        self.vector(Vector::DiDc)
    }
    pub fn di_dd(&self) -> &[f64] {
        self.vector(Vector::DiDd)
    }
    pub fn z(&self) -> &[f64] {
        self.vector(Vector::Z)
    }

    fn mat(&self, m: usize) -> DMatrixView<'_, f64> {
        let n = self.layout.n;
        let o = self.layout.mat_off(m);
        DMatrixView::from_slice(&self.flat[o..o + n * n], n, n)
    }
    /// Added mass m_jk = B(psi_j, psi_k), symmetric positive definite; m_00 = pi l^2/8.
    pub fn added_mass(&self) -> DMatrixView<'_, f64> {
        self.mat(0)
    }
    /// n_jk = B(psi_j, psi_k').
    pub fn n(&self) -> DMatrixView<'_, f64> {
        self.mat(1)
    }
    /// r_jk = B(psi_j, psi_k'').
    pub fn r(&self) -> DMatrixView<'_, f64> {
        self.mat(2)
    }
    /// q_jk = B(psi_j', psi_k').
    pub fn q(&self) -> DMatrixView<'_, f64> {
        self.mat(3)
    }
    /// w_jk = B(psi_j', psi_k'').
    pub fn w(&self) -> DMatrixView<'_, f64> {
        self.mat(4)
    }
    /// C_n[psi_k^(deriv)] as an N_c x N matrix (row n-1, column k).
    pub fn spectral(&self, deriv: usize) -> DMatrixView<'_, f64> {
        let (n, nc) = (self.layout.n, self.layout.nc);
        let o = self.layout.spec_off(deriv);
        DMatrixView::from_slice(&self.flat[o..o + n * nc], nc, n)
    }

    /// All entries at (d, c), 0 <= d < c, by quadrature with direct mode evaluation (the
    /// reference; not for the time loop).
    pub fn direct(modes: &Modes, rule: &ThetaRule, nc: usize, d: f64, c: f64) -> Self {
        let layout = PatchLayout { n: modes.len(), nc };
        let mut out = Self::zeros(layout);
        (out.d, out.c) = (d, c);
        let (n, l) = (layout.n, c - d);
        let mut sin_n = vec![0.0; nc + 1];
        // C2_k = int sqrt((s-d)/(c-s)) (s-d) psi_k' ds, for dI/dc.
        let mut c2 = vec![0.0; n];
        for q in 0..rule.len() {
            let (wq, cq, sq) = (rule.weight[q], rule.cos[q], rule.sin[q]);
            let s = d + 0.5 * l * (1.0 - cq);
            sin_n[1] = rule.theta[q].sin();
            for m in 2..=nc {
                sin_n[m] = 2.0 * cq * sin_n[m - 1] - sin_n[m - 2];
            }
            let wp = 0.5 * l * (1.0 + cq) * wq;
            let wm = 0.5 * l * (1.0 - cq) * wq;
            for (k, c2k) in c2.iter_mut().enumerate() {
                let psi = modes.eval(k, s);
                let add = |out: &mut Self, v: Vector, x: f64| out.flat[layout.vec_off(v) + k] += x;
                add(&mut out, Vector::P, wp * psi[0]);
                add(&mut out, Vector::PPrime, wp * psi[1]);
                add(&mut out, Vector::PSecond, wp * psi[2]);
                add(&mut out, Vector::I, wm * psi[0]);
                add(&mut out, Vector::J, wm * psi[1]);
                add(&mut out, Vector::Z, wq * psi[0]);
                *c2k += wm * 0.5 * l * (1.0 - cq) * psi[1];
                for (deriv, p) in psi.iter().take(3).enumerate() {
                    let v = (2.0 / PI) * wq * sq * p;
                    let o = layout.spec_off(deriv) + nc * k;
                    for (x, s) in out.flat[o..o + nc].iter_mut().zip(&sin_n[1..=nc]) {
                        *x += v * s;
                    }
                }
            }
        }
        for (k, c2) in c2.iter().enumerate() {
            let (i, j) = (out.i()[k], out.j()[k]);
            let di_dc = i / l + c2 / l;
            out.flat[layout.vec_off(Vector::DiDc) + k] = di_dc;
            out.flat[layout.vec_off(Vector::DiDd) + k] = j - di_dc;
        }
        out.bilinear_from_spectral();
        out
    }

    /// m, n, r, q, w from the sine coefficients: (pi l^2/8) sum_n C_n[f] C_n[g]/n.
    fn bilinear_from_spectral(&mut self) {
        let (n, nc, l) = (self.layout.n, self.layout.nc, self.width());
        let scale = PI * l * l / 8.0;
        let pairs = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2)];
        for (mi, (df, dg)) in pairs.iter().enumerate() {
            let (of, og) = (self.layout.spec_off(*df), self.layout.spec_off(*dg));
            for j in 0..n {
                for k in 0..n {
                    let mut s = 0.0;
                    for m in 0..nc {
                        s += self.flat[of + m + nc * j] * self.flat[og + m + nc * k]
                            / (m + 1) as f64;
                    }
                    let o = self.layout.mat_off(mi) + j + n * k;
                    self.flat[o] = scale * s;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fluid::modal::ModalValues;

    /// d = 0 is the base model's wetted length: every entry equals `ModalValues::direct` (same
    /// quadrature; dI/dc by another formula, equal to round-off).
    #[test]
    fn attached_patch_equals_the_base_modal_values() {
        let modes = Modes::new(7);
        let rule = ThetaRule::new(128);
        for c in [0.05, 0.4, 0.93, 1.1] {
            let v = PatchValues::direct(&modes, &rule, 34, 0.0, c);
            let b = ModalValues::direct(&modes, &rule, 34, c);
            let close = |x: &[f64], y: &[f64], what: &str| {
                let scale = y.iter().fold(1e-300f64, |m, v| m.max(v.abs()));
                for (i, (x, y)) in x.iter().zip(y).enumerate() {
                    assert!(
                        (x - y).abs() <= 1e-13 * scale,
                        "{what}[{i}] at c={c}: {x} vs {y}"
                    );
                }
            };
            close(v.p(), b.p(), "P");
            close(v.p_prime(), b.p_prime(), "P'");
            close(v.i(), b.i(), "I");
            close(v.j(), b.j(), "J");
            close(v.di_dc(), b.di_dc(), "dI/dc");
            let mats = [
                (v.added_mass(), b.added_mass()),
                (v.n(), b.n()),
                (v.r(), b.r()),
                (v.q(), b.q()),
                (v.w(), b.w()),
            ];
            for (i, (x, y)) in mats.iter().enumerate() {
                let (x, y): (Vec<f64>, Vec<f64>) =
                    (x.iter().copied().collect(), y.iter().copied().collect());
                close(&x, &y, &format!("matrix {i}"));
            }
            for deriv in 0..3 {
                let (x, y) = (v.spectral(deriv), b.spectral(deriv));
                let (x, y): (Vec<f64>, Vec<f64>) =
                    (x.iter().copied().collect(), y.iter().copied().collect());
                close(&x, &y, "spectral");
            }
        }
    }

    /// BV12 item 10: dI/dc and dI/dd against central differences of I (step 1e-5: error
    /// ~1e-10 I''', with I''' up to lambda^3 ~ 5e3 for 7 modes); m_00 = pi l^2/8; and the
    /// identity P + I = l Z (BV4).
    #[test]
    fn derivatives_of_i_equal_finite_differences() {
        let modes = Modes::new(7);
        let rule = ThetaRule::new(128);
        let h = 1e-5;
        for &(d, c) in &[(0.1, 0.5), (0.35, 0.93), (0.6, 0.75), (0.0, 0.8)] {
            let v = PatchValues::direct(&modes, &rule, 34, d, c);
            let (cp, cm) = (
                PatchValues::direct(&modes, &rule, 34, d, c + h),
                PatchValues::direct(&modes, &rule, 34, d, c - h),
            );
            let (dp, dm) = (
                PatchValues::direct(&modes, &rule, 34, d + h, c),
                PatchValues::direct(&modes, &rule, 34, (d - h).max(0.0), c),
            );
            let dd = d + h - (d - h).max(0.0);
            for k in 0..7 {
                let fc = (cp.i()[k] - cm.i()[k]) / (2.0 * h);
                let fd = (dp.i()[k] - dm.i()[k]) / dd;
                // One-sided at d = 0: error h I'' / 2 ~ 1e-3.
                let tol_d = if d > 0.0 { 2e-6 } else { 5e-3 };
                assert!((fc - v.di_dc()[k]).abs() < 2e-6, "dI/dc k={k} ({d},{c})");
                assert!((fd - v.di_dd()[k]).abs() < tol_d, "dI/dd k={k} ({d},{c})");
                let z = v.p()[k] + v.i()[k] - (c - d) * v.z()[k];
                assert!(z.abs() < 1e-13, "P + I = l Z, k={k}");
            }
            let l = c - d;
            assert!((v.added_mass()[(0, 0)] - PI * l * l / 8.0).abs() < 1e-15);
        }
    }
}
