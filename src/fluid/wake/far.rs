//! Far-field (multipole) sums of the frozen wake: O(log n) work per evaluation instead of O(n).
//!
//! The by-parts sums of [`super::Wake`] are sum_b ds_b KK(t - x_b, c) over the wake's nodes
//! x_b, KK the second antiderivatives of the kernels. Group the frozen nodes into aligned
//! blocks (leaves of [`LEAF`] nodes, and binary unions of them); a block with centre xc and
//! half-width w has, with z_b = (x_b - xc)/w in [-1, 1] and u0 = t - xc,
//!
//!   sum_b ds_b KK(u0 - w z_b) = KK(u0) M_0 - w K(u0) M_1
//!                               + pref w^2 sum_{m>=2} e_{m-2} M_m / (m (m - 1)),
//!
//! where M_m = sum_b ds_b z_b^m are the block's moments (fixed once its nodes are frozen,
//! independent of t and c) and pref sum_k e_k z^k is the Taylor series of the integrand
//! k = dK/du = u^a (u + c)^b at u0 - w z (KK^(m) = k^(m-2)). Every integrand is
//! sqrt(u (u + c)) divided by u, u + c or (u + c)^2, so with alpha = w/u0, beta = w/(u0 + c) and
//! h(z) = sqrt((1 - alpha z)(1 - beta z)):
//!   (k + 1) h_{k+1} = (alpha + beta)(k - 1/2) h_k - alpha beta (k - 2) h_{k-1},  h_0 = 1,
//! (from 2 Q h' = Q' h, Q = h^2) and the divisions by (1 - alpha z), (1 - beta z) are one-term
//! recurrences. The recurrence for h is forward-stable: the wanted solution (~alpha^k) is the
//! dominant one (alpha >= beta).
//!
//! **Error bound.** The nearest singularity of the integrands in z is at z = 1/alpha (u = 0),
//! and (1 - alpha z)^(-1/2) is the worst factor, whose coefficients are <= alpha^k; so the
//! remainder after [`ORDER`] terms of e is at most pref w^2 sum_b |ds_b| alpha^P/((P+2)(P+1)(1 -
//! alpha)) (times a factor <= 2 from the other factor (1 - beta z)^(1/2) or its inverse powers,
//! beta <= alpha). A block is used only when alpha <= [`THETA`]: with THETA = 0.35 and P = 20
//! the relative truncation is <= 2 * 0.35^20 / (462 * 0.65) ~ 5e-12 of the block's scale
//! pref w^2 sum |ds| (tests: against the exact sums over solver wakes to 1e-11, `tests.rs`),
//! five orders below the tightest tolerance's 1e-9. Blocks closer to t are split into their
//! halves, and leaves closer than that are summed exactly. (THETA = 1/4 with P = 18, 1e-13,
//! summed 64 nodes exactly per evaluation of the paper's elastic case; 0.35 with 20 terms takes
//! 2.4 % fewer instructions per run.)

use super::normalized::{first_normalized, origin, second_normalized};

/// Boundaries per leaf block.
pub const LEAF: usize = 32;
/// Taylor order of the block expansions.
pub const ORDER: usize = 20;
/// A block is used when its half-width is at most THETA times its distance t - xc.
pub const THETA: f64 = 0.35;
/// Recurrence factors of h: RA[k] = (k - 1/2)/(k + 1), RB[k] = (k - 2)/(k + 1) (no division
/// in the dependency chain of the series).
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

/// Levels kept: blocks of up to LEAF * 2^(LEVELS - 1) boundaries.
const LEVELS: usize = 24;

/// One block: centre, half-width and the moments of ds1, ds2: M_0 at index 0, M_{m+1} / ((m +
/// 1) m) at m >= 1, and M_1 apart.
#[derive(Debug, Clone, Copy)]
pub struct Block {
    xc: f64,
    w: f64,
    m1: [f64; ORDER + 1],
    m2: [f64; ORDER + 1],
    first: [f64; 2],
}

impl Block {
    fn new(xb: &[f64], ds1: &[f64], ds2: &[f64]) -> Self {
        let (lo, hi) = (xb[0], xb[xb.len() - 1]);
        let xc = 0.5 * (lo + hi);
        let w = (0.5 * (hi - lo)).max(f64::MIN_POSITIVE);
        let (mut r1, mut r2) = ([0.0; ORDER + 2], [0.0; ORDER + 2]);
        let iw = 1.0 / w;
        for ((x, g1), g2) in xb.iter().zip(ds1).zip(ds2) {
            let z = ((x - xc) * iw).clamp(-1.0, 1.0);
            let mut p = 1.0;
            for m in 0..ORDER + 2 {
                r1[m] += g1 * p;
                r2[m] += g2 * p;
                p *= z;
            }
        }
        let mut b = Block {
            xc,
            w,
            m1: [0.0; ORDER + 1],
            m2: [0.0; ORDER + 1],
            first: [r1[1], r2[1]],
        };
        b.m1[0] = r1[0];
        b.m2[0] = r2[0];
        for m in 1..=ORDER {
            let f = ((m + 1) * m) as f64;
            b.m1[m] = r1[m + 1] / f;
            b.m2[m] = r2[m + 1] / f;
        }
        b
    }

    /// Whether the expansion holds at t to the bound above.
    #[inline]
    fn accepts(&self, t: f64) -> bool {
        self.w <= THETA * (t - self.xc)
    }
}

/// Accepted blocks waiting to be evaluated, four at a time.
struct Batch<'a> {
    blocks: [Option<&'a Block>; LANES],
    len: usize,
}

const LANES: usize = 4;

impl<'a> Batch<'a> {
    fn push<const S: usize>(&mut self, b: &'a Block, t: f64, c: f64, out: &mut [f64; S]) {
        self.blocks[self.len] = Some(b);
        self.len += 1;
        if self.len == LANES {
            self.flush(t, c, out);
        }
    }

    /// Evaluates the pending blocks (a partial batch is padded with copies of its first block
    /// of weight 0).
    fn flush<const S: usize>(&mut self, t: f64, c: f64, out: &mut [f64; S]) {
        let Some(first) = self.blocks[0] else {
            return;
        };
        let mut lanes = [first; LANES];
        let mut weight = [0.0f64; LANES];
        for l in 0..self.len {
            lanes[l] = self.blocks[l].unwrap_or(first);
            weight[l] = 1.0;
        }
        add_lanes(&lanes, &weight, t, c, out);
        self.blocks = [None; LANES];
        self.len = 0;
    }
}

/// Adds the blocks' shares of the wake sums (kutta, wagner10, wagner11, q, e, e_g1) to `out`,
/// on AVX2 where the CPU has it (the lanes are independent blocks).
fn add_lanes<const S: usize>(
    b: &[&Block; LANES],
    weight: &[f64; LANES],
    t: f64,
    c: f64,
    out: &mut [f64; S],
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked above).
        return unsafe { add_lanes_avx2(b, weight, t, c, out) };
    }
    add_lanes_base(b, weight, t, c, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn add_lanes_avx2<const S: usize>(
    b: &[&Block; LANES],
    weight: &[f64; LANES],
    t: f64,
    c: f64,
    out: &mut [f64; S],
) {
    add_lanes_base(b, weight, t, c, out)
}

#[inline(always)]
fn add_lanes_base<const S: usize>(
    b: &[&Block; LANES],
    weight: &[f64; LANES],
    t: f64,
    c: f64,
    out: &mut [f64; S],
) {
    const L: usize = LANES;
    let mut u0 = [0.0; L];
    let (mut alpha, mut beta, mut ab, mut apb) = ([0.0; L], [0.0; L], [0.0; L], [0.0; L]);
    for l in 0..L {
        u0[l] = t - b[l].xc;
        alpha[l] = b[l].w / u0[l];
        beta[l] = b[l].w / (u0[l] + c);
        ab[l] = alpha[l] * beta[l];
        apb[l] = alpha[l] + beta[l];
    }
    let (k0, kk0) = origin(c);
    // h_k and the series of h/(1 - alpha z), h/(1 - beta z), h/(1 - beta z)^2, lane by lane.
    let (mut h_prev, mut h) = ([0.0; L], [1.0; L]);
    let (mut e1, mut e2, mut e4) = ([0.0; L], [0.0; L], [0.0; L]);
    let mut acc = [[0.0f64; L]; 8];
    for m in 1..=ORDER {
        for l in 0..L {
            e1[l] = h[l] + alpha[l] * e1[l];
            e2[l] = h[l] + beta[l] * e2[l];
            e4[l] = e2[l] + beta[l] * e4[l];
            let (a1, a2) = (b[l].m1[m], b[l].m2[m]);
            acc[0][l] += e1[l] * a1;
            acc[1][l] += e1[l] * a2;
            acc[2][l] += e2[l] * a1;
            acc[3][l] += e2[l] * a2;
            acc[4][l] += h[l] * a1;
            acc[5][l] += h[l] * a2;
            acc[6][l] += e4[l] * a1;
            acc[7][l] += e4[l] * a2;
            let h_next = apb[l] * RA[m - 1] * h[l] - ab[l] * RB[m - 1] * h_prev[l];
            h_prev[l] = h[l];
            h[l] = h_next;
        }
    }
    for l in 0..L {
        let (u0, w) = (u0[l], b[l].w);
        // K~, KK~ (normalised at u = 0 like the exact sums, `normalized`).
        let k = first_normalized(u0, c, &k0);
        let kk = second_normalized(u0, c, &k0, &kk0);
        let root = (u0 * (u0 + c)).sqrt();
        let r = (u0 / (u0 + c)).sqrt();
        // Prefactors times w: f1 = sqrt((u0+c)/u0), f2 = sqrt(u0/(u0+c)), f3 = root,
        // f4 = f2/(u0+c).
        let pref = [w / r, w * r, w * root, w * r / (u0 + c)];
        // s[2 (i - 1) + j - 1] = sum_b ds_j KK_i for i = 1..4, j = 1, 2.
        let mut s = [0.0f64; 8];
        let bl = b[l];
        for i in 0..4 {
            let j = 2 * i;
            s[j] = kk[i] * bl.m1[0] - w * k[i] * bl.first[0] + w * pref[i] * acc[j][l];
            s[j + 1] = kk[i] * bl.m2[0] - w * k[i] * bl.first[1] + w * pref[i] * acc[j + 1][l];
        }
        // KK5 = KK2 - c KK4, KK6 = KK3 - c KK2 (module docs of `wake`).
        let g = weight[l];
        out[0] += g * s[0];
        out[1] += g * (s[4] + s[1]);
        out[2] += g * ((s[4] - c * s[2]) + s[3]);
        out[3] += g * s[2];
        out[4] += g * ((s[2] - c * s[6]) + s[7]);
        if let Some(o) = out.get_mut(5) {
            *o += g * s[6];
        }
    }
}

/// The block tree over the frozen boundaries of a wake.
#[derive(Debug, Clone, Default)]
pub struct Tree {
    /// levels[l][j]: the block of leaves j 2^l .. (j + 1) 2^l.
    levels: Vec<Vec<Block>>,
}

impl Tree {
    /// Reserves room for the blocks of `n` boundaries.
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

    /// Builds the blocks that `final_len` frozen (final) boundaries complete.
    pub fn extend(&mut self, final_len: usize, xb: &[f64], ds1: &[f64], ds2: &[f64]) {
        if self.levels.is_empty() {
            self.levels = (0..LEVELS).map(|_| Vec::new()).collect();
        }
        while (self.leaves() + 1) * LEAF <= final_len {
            let j = self.leaves();
            for l in 0..LEVELS {
                let span = LEAF << l;
                if !(j + 1).is_multiple_of(1 << l) {
                    break;
                }
                let hi = (j + 1) * LEAF;
                let lo = hi - span;
                let b = Block::new(&xb[lo..hi], &ds1[lo..hi], &ds2[lo..hi]);
                self.levels[l].push(b);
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

    /// Visits the complete leaves in order: accepted blocks are added into `s`, the boundary
    /// ranges of rejected leaves are passed to `exact` (merged when contiguous).
    pub fn visit<const S: usize>(
        &self,
        t: f64,
        c: f64,
        s: &mut [f64; S],
        exact: &mut impl FnMut(usize, usize, &mut [f64; S]),
    ) {
        let n = self.leaves();
        let mut pending = (0usize, 0usize);
        let mut batch = Batch {
            blocks: [None; LANES],
            len: 0,
        };
        let mut j = 0;
        while j < n {
            // The largest aligned complete block starting at leaf j.
            let mut l = 0;
            while l + 1 < self.levels.len() && j.is_multiple_of(2 << l) && j + (2 << l) <= n {
                l += 1;
            }
            self.descend(l, j >> l, (t, c), s, &mut batch, &mut pending, exact);
            j += 1 << l;
        }
        batch.flush(t, c, s);
        if pending.1 > pending.0 {
            exact(pending.0, pending.1, s);
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn descend<'a, const S: usize>(
        &'a self,
        l: usize,
        j: usize,
        (t, c): (f64, f64),
        s: &mut [f64; S],
        batch: &mut Batch<'a>,
        pending: &mut (usize, usize),
        exact: &mut impl FnMut(usize, usize, &mut [f64; S]),
    ) {
        let b = &self.levels[l][j];
        if b.accepts(t) {
            batch.push(b, t, c, s);
        } else if l == 0 {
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
            self.descend(l - 1, 2 * j, (t, c), s, batch, pending, exact);
            self.descend(l - 1, 2 * j + 1, (t, c), s, batch, pending, exact);
        }
    }
}
