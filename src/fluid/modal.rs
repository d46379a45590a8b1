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

/// Margin of the sampler's point count (see [`Sampler`]).
const M_SQRT: f64 = 5.0;
const M_EXTRA: f64 = 12.0;

/// The modal entries at any c by the midpoint rule in theta, for building the table.
///
/// Every integrand is an even, 2 pi-periodic function of theta (a function of cos theta times
/// 1 +- cos theta or sin theta sin m theta), so the M-point midpoint rule on (0, pi) is exact
/// for its Fourier modes below 2M and converges geometrically beyond: psi_k(c (1 - cos theta)/2)
/// has Fourier (Bessel) coefficients that fall like (z/2)^m / m! past m ~ z = lambda_k c / 2.
/// M = (N_c + 1 + m_z) / 2 with m_z = z_max + 5 sqrt(z_max) + 12 leaves the first aliased
/// mode at round-off for every allowed mode count (`sampler_matches_direct_quadrature`;
/// z_max + 4 sqrt(z_max) + 10 still does, z_max + 2 sqrt(z_max) + 6 gives 4e-8). The sines sin(m theta_q) are tabulated once; the
/// coefficients C_m and the bilinear forms are then small dense products.
#[derive(Debug, Clone)]
pub struct Sampler {
    layout: Layout,
    /// Midpoints theta_q and cos theta_q.
    cos: Vec<f64>,
    /// (2/pi)(pi/M) sin(theta_q) sin(m theta_q), row q, column m-1.
    sin_w: Vec<f64>,
    /// Scratch: psi_k^(d)(u_q), row q, column d * n + k.
    psi: Vec<f64>,
    /// Scratch: C_m[psi_k^(d)], row m-1, column d * n + k; the same scaled by pi c^2/(8 m);
    /// and both transposed.
    spec: Vec<f64>,
    specw: Vec<f64>,
    spec_t: Vec<f64>,
    specw_t: Vec<f64>,
}

impl Sampler {
    pub fn new(modes: &Modes, nc: usize, c_hi: f64) -> Self {
        let n = modes.len();
        let lmax = (0..n).map(|k| modes.lambda(k)).fold(0.0, f64::max);
        let z = 0.5 * lmax * c_hi;
        let m_z = z + M_SQRT * z.sqrt() + M_EXTRA;
        let m = ((nc as f64 + 1.0 + m_z) / 2.0).ceil() as usize;
        let theta: Vec<f64> = (0..m).map(|q| PI * (q as f64 + 0.5) / m as f64).collect();
        let mut sin_w = vec![0.0; m * nc];
        for (q, th) in theta.iter().enumerate() {
            for j in 0..nc {
                sin_w[q * nc + j] = 2.0 / m as f64 * th.sin() * ((j + 1) as f64 * th).sin();
            }
        }
        Self {
            layout: Layout { n, nc },
            cos: theta.iter().map(|t| t.cos()).collect(),
            sin_w,
            psi: vec![0.0; m * 3 * n],
            spec: vec![0.0; nc * 3 * n],
            specw: vec![0.0; nc * 3 * n],
            spec_t: vec![0.0; nc * 3 * n],
            specw_t: vec![0.0; nc * 3 * n],
        }
    }

    /// Number of quadrature points M.
    pub fn points(&self) -> usize {
        self.cos.len()
    }

    /// All entries at c into `flat` (layout order).
    pub fn sample(&mut self, modes: &Modes, c: f64, flat: &mut [f64]) {
        let Layout { n, nc } = self.layout;
        let m = self.cos.len();
        let w = PI / m as f64;
        flat.fill(0.0);
        for q in 0..m {
            let cq = self.cos[q];
            let u = 0.5 * c * (1.0 - cq);
            let (wp, wm) = (0.5 * c * (1.0 + cq) * w, 0.5 * c * (1.0 - cq) * w);
            for k in 0..n {
                let p = modes.eval(k, u);
                flat[k] += wp * p[0];
                flat[n + k] += wp * p[1];
                flat[2 * n + k] += wm * p[0];
                flat[3 * n + k] += wm * p[1];
                flat[4 * n + k] += 0.5 * w * p[0];
                for (d, pd) in p.iter().take(3).enumerate() {
                    self.psi[q * 3 * n + d * n + k] = *pd;
                }
            }
        }
        for k in 0..n {
            flat[4 * n + k] += flat[3 * n + k];
        }
        // C_m = sum_q sin_w[q, m] psi[q, :]: one rank-one update of the nc x 3n block per q.
        self.spec.fill(0.0);
        let cols = 3 * n;
        for (prow, srow_w) in self.psi.chunks_exact(cols).zip(self.sin_w.chunks_exact(nc)) {
            for (srow, sw) in self.spec.chunks_exact_mut(cols).zip(srow_w) {
                for (s, p) in srow.iter_mut().zip(prow) {
                    *s += sw * p;
                }
            }
        }
        // Bilinear forms (pi c^2 / 8) sum_m C_m[f] C_m[g] / m: scale the rows by 1/m once, then
        // each matrix entry is a dot product over m of two columns of the transposed block.
        let scale = PI * c * c / 8.0;
        for (jm, row) in self.spec.chunks_exact(cols).enumerate() {
            let f = scale / (jm + 1) as f64;
            for (w, r) in self.specw[jm * cols..(jm + 1) * cols].iter_mut().zip(row) {
                *w = f * r;
            }
        }
        // Transposes: spec_t[col][m].
        for (jm, (row, roww)) in self
            .spec
            .chunks_exact(cols)
            .zip(self.specw.chunks_exact(cols))
            .enumerate()
        {
            for col in 0..cols {
                self.spec_t[col * nc + jm] = row[col];
                self.specw_t[col * nc + jm] = roww[col];
            }
        }
        let pairs = [(0usize, 0usize), (0, 1), (0, 2), (1, 1), (1, 2)];
        let base = 5 * n;
        for (mi, (df, dg)) in pairs.iter().enumerate() {
            let o = base + mi * n * n;
            for kk in 0..n {
                let g = &self.specw_t[(dg * n + kk) * nc..(dg * n + kk + 1) * nc];
                for j in 0..n {
                    let f = &self.spec_t[(df * n + j) * nc..(df * n + j + 1) * nc];
                    flat[o + j + n * kk] = f.iter().zip(g).map(|(a, b)| a * b).sum::<f64>();
                }
            }
        }
        // Spectral block: C_m[psi_k^(d)] at spec_off(d) + (m-1) + nc k.
        let so = self.layout.core_len();
        for d in 0..3 {
            for k in 0..n {
                for jm in 0..nc {
                    flat[so + d * nc * n + jm + nc * k] = self.spec[jm * cols + d * n + k];
                }
            }
        }
    }
}

/// Chebyshev interpolants in c of every modal entry on (0, c_hi), built once per mode count and
/// shared by reference between runs (it depends on no physical parameter).
///
/// The interval is cut into `pieces` equal pieces with a low-degree interpolant on each, so an
/// evaluation costs `degree` multiply-adds per entry (a global interpolant needs 30 + 1.05
/// lambda_max terms for the same accuracy).
#[derive(Debug, Clone)]
pub struct ModalTable {
    pub layout: Layout,
    /// Upper end of the c interval covered (a little beyond 1, for predictor stages).
    pub c_hi: f64,
    /// Number of pieces of (0, c_hi) and Chebyshev coefficients per entry and piece.
    pieces: usize,
    degree: usize,
    /// Terms used for the spectral entries (<= degree): they are functions of one mode, which
    /// oscillate at lambda rather than 2 lambda in c, so their series converge faster.
    spec_terms: usize,
    /// Coefficients, piece- then degree-major: coef[(p * degree + k) * len + e], so that
    /// evaluation is a sequence of vectorisable axpy over the entries.
    coef: Vec<f64>,
}

impl ModalTable {
    /// One global interpolant of `degree` terms, sampling `ModalValues::direct` (the reference
    /// construction; `Model` uses [`ModalTable::build_piecewise`]).
    pub fn build(modes: &Modes, rule: &ThetaRule, nc: usize, c_hi: f64, degree: usize) -> Self {
        let layout = Layout { n: modes.len(), nc };
        Self::from_samples(layout, c_hi, 1, degree, |c, flat| {
            flat.copy_from_slice(ModalValues::direct(modes, rule, nc, c).flat())
        })
    }

    /// `pieces` interpolants of `degree` terms on equal pieces of (0, c_hi), sampled with the
    /// midpoint rule of [`Sampler`].
    pub fn build_piecewise(
        modes: &Modes,
        nc: usize,
        c_hi: f64,
        pieces: usize,
        degree: usize,
    ) -> Self {
        let layout = Layout { n: modes.len(), nc };
        let mut sampler = Sampler::new(modes, nc, c_hi);
        Self::from_samples(layout, c_hi, pieces, degree, |c, flat| {
            sampler.sample(modes, c, flat)
        })
    }

    fn from_samples(
        layout: Layout,
        c_hi: f64,
        pieces: usize,
        degree: usize,
        mut sample: impl FnMut(f64, &mut [f64]),
    ) -> Self {
        let len = layout.len();
        let width = c_hi / pieces as f64;
        let mut coef = vec![0.0; len * degree * pieces];
        let mut cosines = vec![0.0; degree * degree];
        for k in 0..degree {
            for m in 0..degree {
                cosines[k * degree + m] = (PI * k as f64 * (m as f64 + 0.5) / degree as f64).cos();
            }
        }
        let mut samples = vec![0.0; degree * len];
        for p in 0..pieces {
            for m in 0..degree {
                let x = (PI * (m as f64 + 0.5) / degree as f64).cos();
                let c = width * (p as f64 + 0.5 * (1.0 + x));
                sample(c, &mut samples[m * len..(m + 1) * len]);
            }
            for k in 0..degree {
                let norm = if k == 0 { 1.0 } else { 2.0 } / degree as f64;
                let dst = &mut coef[(p * degree + k) * len..(p * degree + k + 1) * len];
                for m in 0..degree {
                    let w = norm * cosines[k * degree + m];
                    for (d, s) in dst.iter_mut().zip(&samples[m * len..(m + 1) * len]) {
                        *d += w * s;
                    }
                }
            }
        }
        Self {
            layout,
            c_hi,
            pieces,
            degree,
            spec_terms: degree,
            coef,
        }
    }

    /// Evaluates the spectral entries with only the first `terms` Chebyshev terms per piece
    /// (the rest of their series is below round-off; see [`crate::model::table_pieces`]).
    pub fn with_spectral_terms(mut self, terms: usize) -> Self {
        self.spec_terms = terms.clamp(1, self.degree);
        self
    }

    /// A value holder sized for this table.
    pub fn values(&self) -> ModalValues {
        let mut v = ModalValues::zeros(self.layout);
        v.cheb = vec![0.0; self.degree];
        v
    }

    /// dst = sum_k t_k coef[p, k, range] over the given terms.
    fn accumulate(&self, p: usize, t: &[f64], range: std::ops::Range<usize>, dst: &mut [f64]) {
        let len = self.layout.len();
        let base = p * self.degree * len + range.start;
        // Blocks of B entries accumulated over all terms in registers, stored once; the
        // summation order per entry is k = 0, 1, ... as in a plain loop.
        const B: usize = 8;
        let coef = &self.coef;
        let mut blocks = dst.chunks_exact_mut(B);
        let mut off = base;
        for chunk in &mut blocks {
            let mut acc = [0.0f64; B];
            for (k, tk) in t.iter().enumerate() {
                let row = &coef[off + k * len..off + k * len + B];
                for j in 0..B {
                    acc[j] += row[j] * tk;
                }
            }
            chunk.copy_from_slice(&acc);
            off += B;
        }
        let rest = blocks.into_remainder();
        for (j, d) in rest.iter_mut().enumerate() {
            let mut acc = 0.0;
            for (k, tk) in t.iter().enumerate() {
                acc += coef[off + k * len + j] * tk;
            }
            *d = acc;
        }
    }

    /// Evaluates the chosen entries at c in [0, c_hi] into `out` (no allocation).
    pub fn eval_into(&self, c: f64, part: Part, out: &mut ModalValues) {
        debug_assert!(out.cheb.len() == self.degree);
        let width = self.c_hi / self.pieces as f64;
        let p = ((c / width) as usize).min(self.pieces - 1);
        let x = 2.0 * (c - p as f64 * width) / width - 1.0;
        let t = &mut out.cheb;
        t[0] = 1.0;
        if self.degree > 1 {
            t[1] = x;
        }
        for k in 2..self.degree {
            t[k] = 2.0 * x * t[k - 1] - t[k - 2];
        }
        let range = part.range(&self.layout);
        let core_end = self.layout.core_len();
        // Core entries with all terms, spectral entries with spec_terms.
        if range.start < core_end {
            let r = range.start..range.end.min(core_end);
            self.accumulate(p, &out.cheb[..self.degree], r.clone(), &mut out.flat[r]);
        }
        if range.end > core_end {
            let r = range.start.max(core_end)..range.end;
            self.accumulate(p, &out.cheb[..self.spec_terms], r.clone(), &mut out.flat[r]);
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
    fn sampler_matches_direct_quadrature() {
        // The midpoint-rule sampler against the 128-point Gauss-Legendre reference, every entry,
        // relative to the largest (round-off: both ~1e-15).
        for n in [2usize, 5, 7, 9, 12] {
            let modes = Modes::new(n);
            let rule = ThetaRule::new(128);
            let lmax = modes.lambda(n - 1);
            let nc = (lmax.ceil() as usize + 16).max(16);
            let mut s = Sampler::new(&modes, nc, 1.1);
            let mut flat = vec![0.0; Layout { n, nc }.len()];
            for c in [1e-4, 0.03, 0.4, 0.77, 1.0, 1.1] {
                s.sample(&modes, c, &mut flat);
                let d = ModalValues::direct(&modes, &rule, nc, c);
                let scale = d.flat().iter().fold(0.0f64, |m, x| m.max(x.abs()));
                for (a, b) in flat.iter().zip(d.flat()) {
                    assert!((a - b).abs() <= 1e-13 * scale, "n {n} c {c}: {a} vs {b}");
                }
            }
        }
    }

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
