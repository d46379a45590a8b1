//! The piecewise Chebyshev table of every modal entry in c ([`ModalTable`]) and its partial
//! evaluation ([`Part`]).

use super::Sampler;
use super::{Layout, ModalValues};
use crate::fluid::quadrature::ThetaRule;
use crate::plate::Modes;
use std::f64::consts::PI;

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

    /// dst = sum_k t_k coef[p, k, range] over the given terms, on AVX2 where the CPU has it.
    fn accumulate(&self, p: usize, t: &[f64], range: std::ops::Range<usize>, dst: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.accumulate_avx2(p, t, range, dst) };
        }
        self.accumulate_base(p, t, range, dst)
    }

    /// [`ModalTable::accumulate_base`] compiled for AVX2: no FMA, the same operations in the
    /// same order, so bit-identical to the baseline build.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn accumulate_avx2(
        &self,
        p: usize,
        t: &[f64],
        range: std::ops::Range<usize>,
        dst: &mut [f64],
    ) {
        self.accumulate_base(p, t, range, dst)
    }

    #[inline(always)]
    fn accumulate_base(&self, p: usize, t: &[f64], range: std::ops::Range<usize>, dst: &mut [f64]) {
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
