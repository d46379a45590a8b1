//! The piecewise Chebyshev table of every modal entry in c ([`ModalTable`]) and its partial
//! evaluation ([`Part`]).

use super::terms::{Block, Coefs, Scales, Terms, B, TAIL_TOL};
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
/// lambda_max terms for the same accuracy). Each piece evaluates per block of entries only the
/// terms above round-off of the entry's group (`Terms`; a rigid plate's entries are
/// polynomials of degree <= 4 in c, and a low mode's converge faster than the top mode's).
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
    /// The scale of each entry's group on each piece (the largest |sample| in it) and the
    /// tail bound relative to it, from which `terms` is computed.
    scales: Scales,
    tail_tol: f64,
    terms: Terms,
    /// The blocks of each [`Part`] (by discriminant) and whether it has spectral entries.
    part_blocks: [(std::ops::Range<usize>, bool); 5],
}

/// Largest Chebyshev degree whose polynomials are formed on the stack (the time loop's tables
/// have 14; the reference global interpolant of the benches may have more).
const MAX_DEGREE: usize = 64;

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
        let mut scales = Scales::new(&layout, pieces);
        for p in 0..pieces {
            for m in 0..degree {
                let x = (PI * (m as f64 + 0.5) / degree as f64).cos();
                let c = width * (p as f64 + 0.5 * (1.0 + x));
                let row = &mut samples[m * len..(m + 1) * len];
                sample(c, row);
                scales.observe(p, row);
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
        let mut table = Self {
            layout,
            c_hi,
            pieces,
            degree,
            spec_terms: degree,
            coef,
            scales,
            tail_tol: TAIL_TOL,
            part_blocks: Part::ALL.map(|_| (0..0, false)),
            terms: Terms {
                blocks: Vec::new(),
                count: Vec::new(),
                packed: Vec::new(),
                offset: Vec::new(),
                sine_extent: Vec::new(),
            },
        };
        table.set_terms();
        table
    }

    fn set_terms(&mut self) {
        let c = Coefs {
            layout: self.layout,
            pieces: self.pieces,
            degree: self.degree,
            coef: &self.coef,
        };
        self.terms = Terms::new(&c, &self.scales, self.spec_terms, self.tail_tol);
        self.part_blocks = Part::ALL.map(|part| {
            let r = part.range(&self.layout);
            (self.terms.blocks_in(&r), r.end > self.layout.core_len())
        });
    }

    /// Evaluates the spectral entries with at most the first `terms` Chebyshev terms per piece
    /// (the rest of their series is below round-off; see [`crate::model::table_pieces`]).
    pub fn with_spectral_terms(mut self, terms: usize) -> Self {
        self.spec_terms = terms.clamp(1, self.degree);
        self.set_terms();
        self
    }

    /// Drops the trailing terms whose |coefficients| sum to at most `tol` times the scale of
    /// the entry's group (default [`TAIL_TOL`]; 0 keeps every term of a nonzero block).
    pub fn with_tail_tolerance(mut self, tol: f64) -> Self {
        self.tail_tol = tol.max(0.0);
        self.set_terms();
        self
    }

    /// The mean number of Chebyshev terms evaluated per entry of `part`, over the pieces.
    pub fn mean_terms(&self, part: Part) -> f64 {
        self.terms.mean_terms(&part.range(&self.layout))
    }

    /// Past this many sine terms every C_n[psi_k^(d)] of the table is zero to round-off at
    /// every c (the largest [`ModalValues::sine_extent`] over the pieces).
    pub fn sine_extent(&self) -> usize {
        self.terms.sine_extent.iter().copied().max().unwrap_or(0)
    }

    /// A value holder sized for this table.
    pub fn values(&self) -> ModalValues {
        let mut v = ModalValues::zeros(self.layout);
        v.cheb = vec![0.0; self.degree];
        v.cheb_x = f64::NAN;
        v.sine_extent = self.sine_extent();
        v
    }

    /// flat[block] = sum_k t_k coef[p, k, block] over each block's terms, on AVX2 where the
    /// CPU has it.
    fn accumulate(&self, p: usize, t: &[f64], blocks: std::ops::Range<usize>, flat: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.accumulate_avx2(p, t, blocks, flat) };
        }
        self.accumulate_base(p, t, blocks, flat)
    }

    /// [`ModalTable::accumulate_base`] compiled for AVX2: no FMA, the same operations in the
    /// same order, so bit-identical to the baseline build.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn accumulate_avx2(
        &self,
        p: usize,
        t: &[f64],
        blocks: std::ops::Range<usize>,
        flat: &mut [f64],
    ) {
        self.accumulate_base(p, t, blocks, flat)
    }

    #[inline(always)]
    fn accumulate_base(
        &self,
        p: usize,
        t: &[f64],
        blocks: std::ops::Range<usize>,
        flat: &mut [f64],
    ) {
        let terms = &self.terms;
        let nb = terms.blocks.len();
        // Each block of B entries is accumulated over its terms in registers and stored once;
        // the summation order per entry is k = 0, 1, ... as in a plain loop.
        for b in blocks {
            let Block { start, width } = terms.blocks[b];
            let (kb, off) = (terms.count[p * nb + b] as usize, terms.offset[p * nb + b]);
            let coef = &terms.packed[off..off + kb * width];
            let dst = &mut flat[start..start + width];
            if width == B {
                let mut acc = [0.0f64; B];
                for (row, tk) in coef.chunks_exact(B).zip(t) {
                    for j in 0..B {
                        acc[j] += row[j] * tk;
                    }
                }
                dst.copy_from_slice(&acc);
            } else {
                for (j, d) in dst.iter_mut().enumerate() {
                    let mut acc = 0.0;
                    for (row, tk) in coef.chunks_exact(width).zip(t) {
                        acc += row[j] * tk;
                    }
                    *d = acc;
                }
            }
        }
    }

    /// Evaluates the chosen entries at c in [0, c_hi] into `out` (no allocation).
    pub fn eval_into(&self, c: f64, part: Part, out: &mut ModalValues) {
        debug_assert!(out.cheb.len() == self.degree);
        let width = self.c_hi / self.pieces as f64;
        let p = ((c / width) as usize).min(self.pieces - 1);
        let x = 2.0 * (c - p as f64 * width) / width - 1.0;
        // T_k(x) by the recurrence in registers (through `out.cheb` in memory, each term
        // waited for the store of the last two: 3 % of an elastic run), then stored once; kept
        // when `out` last held this x (another part at the same point).
        if out.cheb_x.to_bits() != x.to_bits() {
            if self.degree <= MAX_DEGREE {
                let mut t = [0.0f64; MAX_DEGREE];
                chebyshev_into(x, &mut t[..self.degree]);
                out.cheb.copy_from_slice(&t[..self.degree]);
            } else {
                chebyshev_into(x, &mut out.cheb);
            }
            out.cheb_x = x;
        }
        let (blocks, range_has_spectral) = self.part_blocks[part as usize].clone();
        self.accumulate(p, &out.cheb, blocks, &mut out.flat);
        if range_has_spectral {
            out.sine_extent = self.terms.sine_extent[p];
        }
        out.c = c;
    }
}

/// T_k(x), k < t.len(), by the three-term recurrence (the last two values in registers).
#[inline(always)]
fn chebyshev_into(x: f64, t: &mut [f64]) {
    let (mut t0, mut t1) = (1.0, x);
    for (k, tk) in t.iter_mut().enumerate() {
        *tk = match k {
            0 => 1.0,
            1 => x,
            _ => {
                let t2 = 2.0 * x * t1 - t0;
                (t0, t1) = (t1, t2);
                t2
            }
        };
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
    /// Every part, in the order of their discriminants.
    const ALL: [Part; 5] = [
        Part::Core,
        Part::Dynamics,
        Part::Towing,
        Part::Spectral,
        Part::All,
    ];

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
