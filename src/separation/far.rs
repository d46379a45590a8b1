//! Far-field (multipole) sums of the panel wake: O(log n) blocks per evaluation instead of O(n)
//! panels with logarithms; the panel counterpart of [`crate::fluid::wake`]'s `far`.
//!
//! By parts, a panel sum sum_j c_j (K(a - X_j) - K(a - X_{j+1})) over the boundaries X_0 = 0,
//! X_{j+1} = xi_j is sum_i dc_i K(a - X_i), dc_i = c_i - c_{i-1}. The coefficients c_j of
//! [`super::panels`] are g1 alpha_j, g1 beta_j and g2 with alpha_j = t (1 - beta_j) - d beta_j +
//! gamma_j, gamma_j = xi_{j-1} beta_j - t_{j-1}; so every sum is a combination, with the scalars
//! t and d applied after the sum, of four fixed coefficient sets ([`SETS`]): A = g1,
//! C = g1 beta, D = g1 gamma and G = g2 (g1 alpha = t (A - C) - d C + D), each against the five
//! integrands w_0, w_A, w_B, u w_A, w_C of K0..K4 (K5, K6 are combinations).
//!
//! A block of boundaries with centre xc and half-width w, z_i = (X_i - xc)/w, u0 = a - xc, has
//!
//!   sum_i dc_i K(u0 - w z_i) = K(u0) M_0 - pref w sum_{m>=1} e_{m-1} M_m / m,
//!
//! M_m = sum_i dc_i z_i^m fixed once its panels are frozen (independent of t, d and l), and
//! pref sum_k e_k z^k the Taylor series of the integrand at u0 - w z: with alpha = w/u0,
//! beta = w/(u0 + l), h = sqrt((1 - alpha z)(1 - beta z)) (the recurrence of the base far
//! field), w_A = (1/r) h/(1 - alpha z), w_B = r h/(1 - beta z), u w_A = R h,
//! w_C = (r/(u0 + l)) h/(1 - beta z)^2, w_0 = (1/R) h/((1 - alpha z)(1 - beta z)), with
//! r = sqrt(u0/(u0 + l)), R = sqrt(u0 (u0 + l)).
//!
//! **Error bound.** As in the base far field, each series' coefficients are at most
//! 2 alpha^k (beta <= alpha; for w_0 the product (1 - alpha z)^(-1/2) (1 - beta z)^(-1/2) has
//! coefficients <= alpha^k sum_i c_i c_(k-i) = alpha^k, c_i = binom(2i, i)/4^i), so the
//! remainder after [`ORDER`] terms is <= 2 pref w sum |dc| alpha^(P+1) / ((P + 1)(1 - alpha)).
//! A block is used only when alpha <= [`THETA`] = 1/3: with P = 24 that is
//! 2 * 3^-25 / (25 * 2/3) ~ 1.4e-13 of the block's scale pref w sum |dc| (tests: against the exact panel sums over the solver's own
//! rigid and elastic wakes, `tests/bv_far.rs`).

use super::kernels::core_kernels;

/// Boundaries per leaf block.
pub const LEAF: usize = 16;
/// Taylor order of the block expansions.
pub const ORDER: usize = 24;
/// A block is used when its half-width is at most THETA times its distance a - xc.
pub const THETA: f64 = 1.0 / 3.0;
/// Coefficient sets A = g1, C = g1 beta, D = g1 gamma, G = g2.
pub const SETS: usize = 4;
/// Kernels K0..K4 against each set.
pub const KS: usize = 5;
/// Levels kept: blocks of up to LEAF * 2^(LEVELS - 1) boundaries.
const LEVELS: usize = 24;

/// Sums of each coefficient set against K0..K4: `[set][kernel]`.
pub type SetSums = [[f64; KS]; SETS];

/// Recurrence factors of h: RA[k] = (k - 1/2)/(k + 1), RB[k] = (k - 2)/(k + 1).
const RA: [f64; ORDER] = factors(-0.5);
const RB: [f64; ORDER] = factors(-2.0);

const fn factors(shift: f64) -> [f64; ORDER] {
    let mut r = [0.0; ORDER];
    let mut k = 0;
    while k < ORDER {
        r[k] = (k as f64 + shift) / (k as f64 + 1.0);
        k += 1;
    }
    r
}

/// One block: centre, half-width and the moments of each set, `m[order][set]` (M_m / m for
/// m >= 1; the sets contiguous, so that one order is one 4-lane vector).
#[derive(Debug, Clone, Copy)]
struct Block {
    xc: f64,
    w: f64,
    m: [[f64; SETS]; ORDER + 1],
}

impl Block {
    fn new(xb: &[f64], dc: &[[f64; SETS]]) -> Self {
        let (lo, hi) = (xb[0], xb[xb.len() - 1]);
        let xc = 0.5 * (lo + hi);
        let w = (0.5 * (hi - lo)).max(f64::MIN_POSITIVE);
        let mut b = Block {
            xc,
            w,
            m: [[0.0; SETS]; ORDER + 1],
        };
        for (x, c) in xb.iter().zip(dc) {
            let z = ((x - xc) / w).clamp(-1.0, 1.0);
            let mut p = 1.0;
            for row in b.m.iter_mut() {
                for (v, cs) in row.iter_mut().zip(c) {
                    *v += cs * p;
                }
                p *= z;
            }
        }
        for (m, row) in b.m.iter_mut().enumerate().skip(1) {
            for v in row.iter_mut() {
                *v /= m as f64;
            }
        }
        b
    }

    #[inline]
    fn accepts(&self, a: f64) -> bool {
        self.w <= THETA * (a - self.xc)
    }

    /// Adds the block's share of every (set, kernel) sum at the rear point a, width l, on
    /// AVX2 and FMA where the CPU has them (one order's four sets are one vector).
    fn add(&self, a: f64, l: f64, out: &mut SetSums) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the CPU has AVX2 and FMA (checked above).
            return unsafe { self.add_avx2(a, l, out) };
        }
        self.add_base(a, l, out)
    }

    /// [`Block::add_base`] with the four sets of each kernel in one register.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn add_avx2(&self, a: f64, l: f64, out: &mut SetSums) {
        use std::arch::x86_64::*;
        let u0 = a - self.xc;
        let (al, be) = (self.w / u0, self.w / (u0 + l));
        let (ab, apb) = (al * be, al + be);
        let (mut h_prev, mut h) = (0.0, 1.0);
        let (mut e0, mut e1, mut e2, mut e4) = (0.0, 0.0, 0.0, 0.0);
        let mut acc = [_mm256_setzero_pd(); KS];
        for (m, mom) in self.m.iter().enumerate().skip(1) {
            e1 = h + al * e1;
            e0 = e1 + be * e0;
            e2 = h + be * e2;
            e4 = e2 + be * e4;
            // SAFETY: `mom` is four contiguous f64.
            let mv = unsafe { _mm256_loadu_pd(mom.as_ptr()) };
            for (acc_k, ek) in acc.iter_mut().zip([e0, e1, e2, h, e4]) {
                *acc_k = _mm256_fmadd_pd(_mm256_set1_pd(ek), mv, *acc_k);
            }
            let h_next = apb * RA[m - 1] * h - ab * RB[m - 1] * h_prev;
            h_prev = h;
            h = h_next;
        }
        let mut sums = [[0.0f64; SETS]; KS];
        for (dst, v) in sums.iter_mut().zip(acc) {
            // SAFETY: `dst` is four contiguous f64.
            unsafe { _mm256_storeu_pd(dst.as_mut_ptr(), v) };
        }
        self.finish(u0, l, &sums, out);
    }

    /// Adds K(u0) M_0 - pref w (series sums) for every (set, kernel).
    #[inline(always)]
    fn finish(&self, u0: f64, l: f64, acc: &[[f64; SETS]; KS], out: &mut SetSums) {
        let k = core_kernels(u0, l);
        let root = (u0 * (u0 + l)).sqrt();
        let r = (u0 / (u0 + l)).sqrt();
        let w = self.w;
        let pref = [w / root, w / r, w * r, w * root, w * r / (u0 + l)];
        for (s, o) in out.iter_mut().enumerate() {
            for i in 0..KS {
                o[i] += k[i] * self.m[0][s] - pref[i] * acc[i][s];
            }
        }
    }

    fn add_base(&self, a: f64, l: f64, out: &mut SetSums) {
        let u0 = a - self.xc;
        let (al, be) = (self.w / u0, self.w / (u0 + l));
        let (ab, apb) = (al * be, al + be);
        let (mut h_prev, mut h) = (0.0, 1.0);
        let (mut e0, mut e1, mut e2, mut e4) = (0.0, 0.0, 0.0, 0.0);
        // acc[kernel][set].
        let mut acc = [[0.0f64; SETS]; KS];
        for (m, mom) in self.m.iter().enumerate().skip(1) {
            e1 = h + al * e1;
            e0 = e1 + be * e0;
            e2 = h + be * e2;
            e4 = e2 + be * e4;
            let e = [e0, e1, e2, h, e4];
            for (acc_k, ek) in acc.iter_mut().zip(e) {
                for (v, ms) in acc_k.iter_mut().zip(mom) {
                    *v += ek * ms;
                }
            }
            let h_next = apb * RA[m - 1] * h - ab * RB[m - 1] * h_prev;
            h_prev = h;
            h = h_next;
        }
        self.finish(u0, l, &acc, out);
    }
}

/// The block tree over the frozen boundaries of a panel wake.
#[derive(Debug, Clone, Default)]
pub struct Tree {
    /// levels[l][j]: the block of leaves j 2^l .. (j + 1) 2^l.
    levels: Vec<Vec<Block>>,
}

impl Tree {
    /// Reserves room for the blocks of `n` boundaries (no allocation in the time loop).
    pub fn with_capacity(n: usize) -> Self {
        let levels = (0..LEVELS)
            .map(|l| Vec::with_capacity((n / (LEAF << l)) + 1))
            .collect();
        Self { levels }
    }

    /// Leaves complete so far.
    pub fn leaves(&self) -> usize {
        self.levels.first().map_or(0, Vec::len)
    }

    /// Builds the blocks that `final_len` boundaries with final weights complete.
    pub fn extend(&mut self, final_len: usize, xb: &[f64], dc: &[[f64; SETS]]) {
        if self.levels.is_empty() {
            self.levels = (0..LEVELS).map(|_| Vec::new()).collect();
        }
        while (self.leaves() + 1) * LEAF <= final_len {
            let j = self.leaves();
            for l in 0..LEVELS {
                if !(j + 1).is_multiple_of(1 << l) {
                    break;
                }
                let hi = (j + 1) * LEAF;
                let lo = hi - (LEAF << l);
                self.levels[l].push(Block::new(&xb[lo..hi], &dc[lo..hi]));
            }
        }
    }

    /// Keeps only the blocks within the first `final_len` boundaries.
    pub fn truncate(&mut self, final_len: usize) {
        let leaves = final_len / LEAF;
        for (l, v) in self.levels.iter_mut().enumerate() {
            v.truncate(leaves >> l);
        }
    }

    /// Visits the complete leaves: accepted blocks are added into `s`, the boundary ranges of
    /// rejected leaves are passed to `exact` (merged when contiguous).
    pub fn visit(
        &self,
        a: f64,
        l: f64,
        s: &mut SetSums,
        exact: &mut impl FnMut(usize, usize, &mut SetSums),
    ) {
        let n = self.leaves();
        let mut pending = (0usize, 0usize);
        let mut j = 0;
        while j < n {
            let mut lv = 0;
            while lv + 1 < self.levels.len() && j.is_multiple_of(2 << lv) && j + (2 << lv) <= n {
                lv += 1;
            }
            self.descend(lv, j >> lv, (a, l), s, &mut pending, exact);
            j += 1 << lv;
        }
        if pending.1 > pending.0 {
            exact(pending.0, pending.1, s);
        }
    }

    fn descend(
        &self,
        lv: usize,
        j: usize,
        (a, l): (f64, f64),
        s: &mut SetSums,
        pending: &mut (usize, usize),
        exact: &mut impl FnMut(usize, usize, &mut SetSums),
    ) {
        let b = &self.levels[lv][j];
        if b.accepts(a) {
            b.add(a, l, s);
        } else if lv == 0 {
            let (lo, hi) = (j * LEAF, (j + 1) * LEAF);
            if pending.1 == lo {
                pending.1 = hi;
            } else {
                if pending.1 > pending.0 {
                    exact(pending.0, pending.1, s);
                }
                *pending = (lo, hi);
            }
        } else {
            self.descend(lv - 1, 2 * j, (a, l), s, pending, exact);
            self.descend(lv - 1, 2 * j + 1, (a, l), s, pending, exact);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX2 path (where the CPU has it) equals the portable one: the same series, summed
    /// with fused multiply-adds, so within a few ulp of the block's scale (1e-14 of it allowed).
    #[test]
    fn vector_and_portable_block_sums_agree() {
        let n = LEAF;
        let xb: Vec<f64> = (0..n).map(|i| 0.1 + 0.003 * i as f64).collect();
        let dc: Vec<[f64; SETS]> = (0..n)
            .map(|i| {
                let x = i as f64;
                [
                    (0.3 * x).sin(),
                    0.2 - 0.01 * x,
                    (0.7 * x).cos(),
                    1.0 / (1.0 + x),
                ]
            })
            .collect();
        let b = Block::new(&xb, &dc);
        for (a, l) in [(0.5, 0.3), (0.4, 1e-3), (2.0, 1.5)] {
            assert!(b.accepts(a));
            let (mut p, mut q) = ([[0.0; KS]; SETS], [[0.0; KS]; SETS]);
            b.add(a, l, &mut p);
            b.add_base(a, l, &mut q);
            for (rp, rq) in p.iter().zip(&q) {
                for (x, y) in rp.iter().zip(rq) {
                    assert!((x - y).abs() <= 1e-14 * (1.0 + y.abs()), "{x} vs {y}");
                }
            }
        }
    }
}
