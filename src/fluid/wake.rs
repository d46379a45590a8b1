//! The frozen wake 0 < x < t and its kernel integrals: Kutta, \[P\] eq. (9); Wagner, \[P\] eqs.
//! (10)-(12); model.md 2.3, 2.5, 2.6, 3.2.
//!
//! The wake functions g1 = phi~_x(x) and g2 = Phi_x(x, 0, x) are continuous and piecewise
//! linear between nodes x_0 = 0 < x_1 < ... < x_n, the time levels (second order in the step;
//! docs/numerics.md, "Wake"). With u = t - xi and d = c, the kernel integrals over a linear
//! piece are closed-form in the antiderivatives K and second antiderivatives KK of
//! `antiderivatives`: by parts, for a node function G with slopes s_i on [x_{i-1}, x_i],
//!
//!   int_0^{x_n} G(xi) k(t - xi) dxi = G_0 K(t) - G_n K(t - x_n) + sum_b KK(t - x_b) ds_b,
//!
//! ds_b = s_{b+1} - s_b the slope jumps (s_0 = s_{n+1} = 0). The open cell [x_n, t] is linear
//! from G_n to the new node value X solved from (9) and (10); with delta = t - x_n its share
//! is G_n (K(delta) - K(0) - B) + X B, B the open weights ([`open_weights`]), so that in all
//! the known part is G_0 K(t) - G_n (K(0) + B) + sum_b KK ds_b and X enters with B.
//! The self-similar start (model.md 2.10: g1 = A_s, g2 = B_s x) is exact in this form: the
//! first cell [0, t_1] has g1 constant and g2 linear from g2(0) = 0.
//!
//! Over the wake, (9) is int g1 k1; (10) is int (g1 k3 + g2 k1) since Phi_x = (t-xi) g1 + g2
//! by (12); (11) is int (g1 k6 + g2 k2); the wake integral Q of (13) is int g1 k2; and E of
//! model.md 2.6 is int (g1 k5 + g2 k4).

pub(crate) mod antiderivatives;
mod direct;
pub mod moving;
mod normalized;
mod sums;

pub use antiderivatives::{
    kernels, kernels_fast, ln_fast, open_weights, second_kernels, second_kernels_fast,
};
use normalized::{first_normalized, origin, second_closed, second_series, SERIES_X};
pub use sums::WakeSums;

/// Lanes of the exact sums.
const LANES: usize = 4;

/// The sums of one evaluation: kutta, wagner10, wagner11, q, e ([`WakeSums`]), and with a
/// moving rear point ([`moving`]) e_g1, the part of E it shifts. The count is a const
/// parameter of the summation, so that the trailing edge's loops carry five accumulators (a
/// sixth in them costs its runs ~50 %: measured on the rigid map).
pub(crate) const SUMS_EDGE: usize = 5;
pub(crate) const SUMS_MOVING: usize = 6;

/// Adds node weights g1, g2 against the normalised second antiderivatives k into lane l.
#[inline(always)]
fn add_lane<const S: usize>(acc: &mut [[f64; LANES]; S], l: usize, k: &[f64; 6], g1: f64, g2: f64) {
    acc[0][l] += k[0] * g1;
    acc[1][l] += k[2] * g1 + k[0] * g2;
    acc[2][l] += k[5] * g1 + k[1] * g2;
    acc[3][l] += k[1] * g1;
    acc[4][l] += k[4] * g1 + k[3] * g2;
    if let Some(row) = acc.get_mut(5) {
        row[l] += k[3] * g1;
    }
}

/// Piecewise-linear wake: node values g1, g2 at x_0 = 0 (`start`) and at the cell ends xi_i.
///
/// The sums over the frozen part are evaluated by parts (module docs): sum_b KK(t - x_b) ds_b
/// over the nodes x_b = 0, xi_1, ..., xi_n with the slope jumps ds as weights, kept up to date
/// as nodes are frozen, plus two end terms. Each node is one independent term (two square roots
/// and one logarithm), and the loop vectorises.
#[derive(Debug, Clone, Default)]
pub struct Wake {
    /// The nodes xi_i > 0, the cell ends (the time levels).
    pub xi: Vec<f64>,
    /// g1 = phi~_x at each node xi_i.
    pub g1: Vec<f64>,
    /// g2 = Phi_x(x, 0, x) at each node xi_i.
    pub g2: Vec<f64>,
    /// g1, g2 at x_0 = 0: g1 of the first cell (constant there), g2(0) = 0.
    start: (f64, f64),
    /// Slopes of g1, g2 on each cell.
    s1: Vec<f64>,
    s2: Vec<f64>,
    /// Nodes x_b = 0, xi_1, .., xi_n and the by-parts weights (slope jumps) of g1 and g2.
    xb: Vec<f64>,
    ds1: Vec<f64>,
    ds2: Vec<f64>,
    /// Multipole blocks of the frozen nodes (all but the last, whose weight changes).
    tree: far::Tree,
}

impl Wake {
    pub fn with_capacity(n: usize) -> Self {
        let v = |n| Vec::with_capacity(n);
        Self {
            xi: v(n),
            g1: v(n),
            g2: v(n),
            start: (0.0, 0.0),
            s1: v(n),
            s2: v(n),
            xb: v(n + 1),
            ds1: v(n + 1),
            ds2: v(n + 1),
            tree: far::Tree::with_capacity(n + 1),
        }
    }

    /// End of the frozen wake (0 when empty).
    pub fn end(&self) -> f64 {
        self.xi.last().copied().unwrap_or(0.0)
    }

    pub fn len(&self) -> usize {
        self.xi.len()
    }

    pub fn is_empty(&self) -> bool {
        self.xi.is_empty()
    }

    /// The newest node's values and the slopes of the last cell, None when empty.
    pub fn last_node(&self) -> Option<((f64, f64), (f64, f64))> {
        let n = self.len().checked_sub(1)?;
        Some(((self.g1[n], self.g2[n]), (self.s1[n], self.s2[n])))
    }

    /// g1, g2 at node b (b = 0 is x = 0).
    fn node(&self, b: usize) -> (f64, f64) {
        if b == 0 {
            self.start
        } else {
            (self.g1[b - 1], self.g2[b - 1])
        }
    }

    /// Freezes a new node at xi with values g1, g2 (the open cell's solution). The first
    /// cell [0, xi] is g1 constant, g2 linear from 0 (module docs).
    pub fn push(&mut self, xi: f64, g1: f64, g2: f64) {
        if self.xb.is_empty() {
            self.start = (g1, 0.0);
            self.xb.push(0.0);
            self.ds1.push(0.0);
            self.ds2.push(0.0);
        }
        let n = self.len();
        let (x0, (h1, h2)) = (self.end(), self.node(n));
        let (s1, s2) = ((g1 - h1) / (xi - x0), (g2 - h2) / (xi - x0));
        // The last weight was -s_n; it becomes s_{n+1} - s_n, and -s_{n+1} follows.
        *self.ds1.last_mut().expect("node") += s1;
        *self.ds2.last_mut().expect("node") += s2;
        self.xb.push(xi);
        self.ds1.push(-s1);
        self.ds2.push(-s2);
        self.xi.push(xi);
        self.g1.push(g1);
        self.g2.push(g2);
        self.s1.push(s1);
        self.s2.push(s2);
        let fixed = self.xb.len() - 1;
        self.tree.extend(fixed, &self.xb, &self.ds1, &self.ds2);
    }

    /// Drops cells beyond the first `n`.
    pub fn truncate(&mut self, n: usize) {
        if n >= self.xi.len() {
            return;
        }
        for v in [
            &mut self.xi,
            &mut self.g1,
            &mut self.g2,
            &mut self.s1,
            &mut self.s2,
        ] {
            v.truncate(n);
        }
        self.tree.truncate(n);
        if n == 0 {
            self.xb.clear();
            self.ds1.clear();
            self.ds2.clear();
            return;
        }
        self.xb.truncate(n + 1);
        self.ds1.truncate(n + 1);
        self.ds2.truncate(n + 1);
        self.ds1[n] = -self.s1[n - 1];
        self.ds2[n] = -self.s2[n - 1];
    }

    /// The wake integrals at time t >= end() and wetted length c > 0 (no allocation): blocks
    /// of old nodes far from t by their multipole expansions (`far`, relative truncation
    /// below 1e-11 of the sums' scale), the rest exactly; O(log n) blocks per evaluation.
    pub fn sums(&self, t: f64, c: f64) -> WakeSums {
        self.sums_n::<SUMS_EDGE>(t, c)
    }

    /// [`Wake::sums`] with e_g1 too (the moving rear point's, [`moving`]).
    pub(crate) fn sums_moving(&self, t: f64, c: f64) -> WakeSums {
        self.sums_n::<SUMS_MOVING>(t, c)
    }

    fn sums_n<const S: usize>(&self, t: f64, c: f64) -> WakeSums {
        let mut acc = [0.0f64; S];
        let mut exact = |lo: usize, hi: usize, acc: &mut [f64; S]| {
            let r = self.exact_range::<S>(lo, hi, t, c);
            for (a, r) in acc.iter_mut().zip(r) {
                *a += r;
            }
        };
        self.tree.visit(t, c, &mut acc, &mut exact);
        exact(self.tree.leaves() * far::LEAF, self.xb.len(), &mut acc);
        self.finish(acc, t, c)
    }

    /// The exact O(n) sums over every node (the reference for [`Wake::sums`]).
    pub fn sums_exact(&self, t: f64, c: f64) -> WakeSums {
        let acc = self.exact_range::<SUMS_MOVING>(0, self.xb.len(), t, c);
        self.finish(acc, t, c)
    }

    /// The by-parts sums acc = [kutta, wagner10, wagner11, q, e] of sum KK~ ds, with the end
    /// terms G_0 K~(t) - G_n B and the open weights (module docs; sum KK ds = sum KK~ ds +
    /// K(0) (G_n - G_0), so G_0 K(t) - G_n (K(0) + B) + sum KK ds is this).
    fn finish<const S: usize>(&self, acc: [f64; S], t: f64, c: f64) -> WakeSums {
        let mut s = WakeSums {
            kutta: acc[0],
            wagner10: acc[1],
            wagner11: acc[2],
            q: acc[3],
            e: acc[4],
            e_g1: acc.get(5).copied().unwrap_or(0.0),
            open: [0.0; 6],
            open2: [0.0; 6],
        };
        let delta = t - self.end();
        let b = if delta > 0.0 {
            open_weights(delta, c)
        } else {
            [0.0; 6]
        };
        s.open2 = b;
        let kt = first_normalized(t, c, &origin(c).0);
        if self.is_empty() {
            s.open = kt;
            return s;
        }
        s.open = b;
        let (g0, gn) = (self.start, self.node(self.len()));
        s.add(g0.0, &kt, g0.1, &kt);
        s.add(-gn.0, &b, -gn.1, &b);
        s
    }

    /// Exact sums over the nodes lo..hi, dispatched to AVX2 where the CPU has it.
    fn exact_range<const S: usize>(&self, lo: usize, hi: usize, t: f64, c: f64) -> [f64; S] {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.exact_range_avx2::<S>(lo, hi, t, c) };
        }
        self.exact_range_base::<S>(lo, hi, t, c)
    }

    /// [`Wake::exact_range_base`] compiled for AVX2 (4 lanes). Without FMA and with the same
    /// operations in the same order, so the result is bit-identical to the baseline build.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn exact_range_avx2<const S: usize>(
        &self,
        lo: usize,
        hi: usize,
        t: f64,
        c: f64,
    ) -> [f64; S] {
        self.exact_range_base::<S>(lo, hi, t, c)
    }

    /// Accumulators: kutta = sum KK~1 ds1; wagner10 = sum KK~3 ds1 + KK~1 ds2; wagner11 =
    /// sum KK~6 ds1 + KK~2 ds2; q = sum KK~2 ds1; e = sum KK~5 ds1 + KK~4 ds2; e_g1 = sum KK~4
    /// ds1; the nodes at
    /// u = t - x_b >= SERIES_X c by the closed forms, the newer ones by the series
    /// ([`normalized`]). Four independent lanes (a fixed summation order, so the result does
    /// not depend on the machine), which lets the compiler vectorise the kernels.
    #[inline(always)]
    fn exact_range_base<const S: usize>(&self, lo: usize, hi: usize, t: f64, c: f64) -> [f64; S] {
        let (k0, kk0) = origin(c);
        let split = lo + self.xb[lo..hi].partition_point(|&x| t - x >= SERIES_X * c);
        let mut acc = [[0.0f64; LANES]; S];
        let (xb, d1, d2) = (
            &self.xb[lo..split],
            &self.ds1[lo..split],
            &self.ds2[lo..split],
        );
        let (cx, c1, c2) = (
            xb.chunks_exact(LANES),
            d1.chunks_exact(LANES),
            d2.chunks_exact(LANES),
        );
        let (rx, r1, r2) = (cx.remainder(), c1.remainder(), c2.remainder());
        for ((x, g1), g2) in cx.zip(c1).zip(c2) {
            for l in 0..LANES {
                let k = second_closed(t - x[l], c, &k0, &kk0);
                add_lane(&mut acc, l, &k, g1[l], g2[l]);
            }
        }
        for l in 0..rx.len() {
            let k = second_closed(t - rx[l], c, &k0, &kk0);
            add_lane(&mut acc, l, &k, r1[l], r2[l]);
        }
        // The newest nodes (u < SERIES_X c; none to a few in most runs), lane by index.
        for b in split..hi {
            let k = second_series(t - self.xb[b], c);
            add_lane(&mut acc, b % LANES, &k, self.ds1[b], self.ds2[b]);
        }
        let total = |a: &[f64; LANES]| (a[0] + a[1]) + (a[2] + a[3]);
        std::array::from_fn(|i| total(&acc[i]))
    }

    /// phi~ at the nodes xi_i: the running integral of g1 (for post-processing).
    pub fn potential_table(&self) -> Vec<f64> {
        let mut acc = 0.0;
        (0..self.len())
            .map(|i| {
                let (left, ga) = (if i == 0 { 0.0 } else { self.xi[i - 1] }, self.node(i).0);
                acc += 0.5 * (ga + self.g1[i]) * (self.xi[i] - left);
                acc
            })
            .collect()
    }

    /// phi~(x) from the table of [`Wake::potential_table`], by binary search (phi~ is constant
    /// beyond the frozen end).
    pub fn potential_from(&self, table: &[f64], x: f64) -> f64 {
        let i = self.xi.partition_point(|&r| r < x);
        if i >= self.xi.len() {
            return table.last().copied().unwrap_or(0.0);
        }
        let (left, base) = if i == 0 {
            (0.0, 0.0)
        } else {
            (self.xi[i - 1], table[i - 1])
        };
        let dx = (x - left).max(0.0);
        base + dx * (self.node(i).0 + 0.5 * self.s1[i] * dx)
    }

    /// phi~(x) = int_0^x g1, the wake potential of \[P\] eq. (4) (for post-processing).
    pub fn potential(&self, x: f64) -> f64 {
        self.potential_from(&self.potential_table(), x)
    }
}

mod far;

/// The running integral of a piecewise-constant g over cells ending at `ends` (the first cell
/// starts at 0): phi~ at the cell ends, for post-processing.
pub fn running_integral(ends: &[f64], g: &[f64]) -> Vec<f64> {
    let mut acc = 0.0;
    let mut left = 0.0;
    ends.iter()
        .zip(g)
        .map(|(x, g)| {
            acc += g * (x - left);
            left = *x;
            acc
        })
        .collect()
}

#[cfg(test)]
mod tests;
