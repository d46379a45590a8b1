//! The frozen wake 0 < x < t and its kernel integrals: Kutta, [P] eq. (9); Wagner, [P] eqs.
//! (10)-(12); model.md 2.3, 2.5, 2.6, 3.2.
//!
//! The wake functions g1 = phi~_x(x) and g2 = Phi_x(x, 0, x) are piecewise constant on cells
//! [xi_{i-1}, xi_i] whose ends are the time levels. With u = t - xi and d = c every kernel
//! integral over a cell is closed-form (model.md 3.2, with l = ln(sqrt u + sqrt(u + d))):
//!
//! | name | integrand            | antiderivative                          |
//! |------|----------------------|-----------------------------------------|
//! | K1   | sqrt((u+d)/u)        | sqrt(u(u+d)) + d l                      |
//! | K2   | sqrt(u/(u+d))        | sqrt(u(u+d)) - d l                      |
//! | K3   | sqrt(u(u+d))         | ((2u+d)/4) sqrt(u(u+d)) - (d^2/4) l     |
//! | K4   | u^1/2 (u+d)^-3/2     | -2 sqrt(u/(u+d)) + 2 l                  |
//! | K5   | u^3/2 (u+d)^-3/2     | K2 - d K4                               |
//! | K6   | u^3/2 (u+d)^-1/2     | K3 - d K2                               |
//!
//! Over the wake, (9) is sum g1 dK1; (10) is sum (g1 dK3 + g2 dK1) since Phi_x = (t-xi) g1 + g2
//! by (12); (11) is sum (g1 dK6 + g2 dK2); the wake integral Q of (13) is sum g1 dK2; and
//! E of model.md 2.6 is sum (g1 dK5 + g2 dK4).

/// The six antiderivatives at u >= 0 for d = c > 0.
#[inline]
pub fn kernels(u: f64, d: f64) -> [f64; 6] {
    let su = u.sqrt();
    let sd = (u + d).sqrt();
    let root = su * sd;
    let l = (su + sd).ln();
    let k1 = root + d * l;
    let k2 = root - d * l;
    let k3 = 0.25 * (2.0 * u + d) * root - 0.25 * d * d * l;
    let k4 = -2.0 * su / sd + 2.0 * l;
    let k5 = k2 - d * k4;
    let k6 = k3 - d * k2;
    [k1, k2, k3, k4, k5, k6]
}

/// Wake integrals at (t, c) over the frozen cells, plus the weights of the open cell [xi_n, t].
#[derive(Debug, Clone, Copy, Default)]
pub struct WakeSums {
    /// Left side of (9): int sqrt((t+c-xi)/(t-xi)) g1.
    pub kutta: f64,
    /// Left side of (10): int sqrt((t+c-xi)/(t-xi)) Phi_x.
    pub wagner10: f64,
    /// Left side of (11): int sqrt((t-xi)/(t+c-xi)) Phi_x.
    pub wagner11: f64,
    /// Q = int sqrt((t-xi)/(t+c-xi)) g1, the wake integral of (13).
    pub q: f64,
    /// E = int (t-xi)^1/2 (t+c-xi)^-3/2 Phi_x (model.md 2.6).
    pub e: f64,
    /// Open-cell weights K(delta) - K(0), delta = t - xi_n, for K1..K6.
    pub open: [f64; 6],
}

impl WakeSums {
    /// Adds a cell with values g1, g2 and kernel weights dk.
    #[inline]
    fn add(&mut self, g1: f64, g2: f64, dk: &[f64; 6]) {
        self.kutta += g1 * dk[0];
        self.wagner10 += g1 * dk[2] + g2 * dk[0];
        self.wagner11 += g1 * dk[5] + g2 * dk[1];
        self.q += g1 * dk[1];
        self.e += g1 * dk[4] + g2 * dk[3];
    }

    /// The five sums as [kutta, wagner10, wagner11, q, e].
    pub fn values(&self) -> [f64; 5] {
        [self.kutta, self.wagner10, self.wagner11, self.q, self.e]
    }

    /// Includes the open cell with values g1, g2.
    pub fn close_open_cell(&mut self, g1: f64, g2: f64) {
        let w = self.open;
        self.add(g1, g2, &w);
    }
}

/// ln x for finite x > 0 (normal range), branch-free so that the loop over the wake cells
/// vectorises: x = 2^e m with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh((m - 1)/(m + 1)) by its
/// series to f^23 (|f| <= 0.1716, truncation < 1e-17). Agrees with `f64::ln` to a few ulp
/// (tests below).
#[inline(always)]
pub fn ln_fast(x: f64) -> f64 {
    const LN2_HI: f64 = 6.931_471_803_691_238e-1;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    let bits = x.to_bits();
    // The unbiased exponent as f64 by the 2^52 trick (exact, and vectorisable, unlike an
    // integer-to-float conversion): bits >> 52 <= 2047 for x > 0.
    let e = f64::from_bits((bits >> 52) | 0x4330_0000_0000_0000) - 4_503_599_627_371_519.0;
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let big = m > std::f64::consts::SQRT_2;
    let m = if big { 0.5 * m } else { m };
    let e = if big { e + 1.0 } else { e };
    let f = (m - 1.0) / (m + 1.0);
    let z = f * f;
    // sum_{k=0}^{11} z^k / (2k + 1), Horner.
    let p = 1.0 / 23.0;
    let p = p * z + 1.0 / 21.0;
    let p = p * z + 1.0 / 19.0;
    let p = p * z + 1.0 / 17.0;
    let p = p * z + 1.0 / 15.0;
    let p = p * z + 1.0 / 13.0;
    let p = p * z + 1.0 / 11.0;
    let p = p * z + 1.0 / 9.0;
    let p = p * z + 1.0 / 7.0;
    let p = p * z + 1.0 / 5.0;
    let p = p * z + 1.0 / 3.0;
    let tail = 2.0 * f * z * p;
    e * LN2_HI + (2.0 * f + (tail + e * LN2_LO))
}

/// The six antiderivatives of [`kernels`] at u >= 0, d > 0, with [`ln_fast`].
#[inline(always)]
fn kernels_fast(u: f64, d: f64) -> [f64; 6] {
    let su = u.sqrt();
    let sd = (u + d).sqrt();
    let root = su * sd;
    let l = ln_fast(su + sd);
    let k1 = root + d * l;
    let k2 = root - d * l;
    let k3 = 0.25 * (2.0 * u + d) * root - 0.25 * d * d * l;
    let k4 = -2.0 * su / sd + 2.0 * l;
    let k5 = k2 - d * k4;
    let k6 = k3 - d * k2;
    [k1, k2, k3, k4, k5, k6]
}

/// Piecewise-constant wake: cell i spans [xi_{i-1}, xi_i] with xi_0 = 0.
///
/// The sums over the cells are evaluated by parts: sum_i g_i [K(t - xi_{i-1}) - K(t - xi_i)]
/// = sum_b K(t - x_b) dg_b over the cell boundaries x_b = 0, xi_1, ..., xi_n with weights
/// dg = (g_1, g_2 - g_1, ..., g_n - g_{n-1}, -g_n), kept up to date as cells are frozen. Each
/// boundary is then one independent term (two square roots and one logarithm, no difference
/// of neighbours), and the loop vectorises.
#[derive(Debug, Clone, Default)]
pub struct Wake {
    /// Right ends xi_i of the cells (the time levels).
    pub xi: Vec<f64>,
    /// g1 = phi~_x on each cell.
    pub g1: Vec<f64>,
    /// g2 = Phi_x(x, 0, x) on each cell.
    pub g2: Vec<f64>,
    /// Boundaries x_b = 0, xi_1, .., xi_n and the by-parts weights of g1 and g2 on them.
    xb: Vec<f64>,
    dg1: Vec<f64>,
    dg2: Vec<f64>,
    /// Multipole blocks of the frozen boundaries (all but the last, whose weight changes).
    tree: far::Tree,
}

impl Wake {
    pub fn with_capacity(n: usize) -> Self {
        Self {
            xi: Vec::with_capacity(n),
            g1: Vec::with_capacity(n),
            g2: Vec::with_capacity(n),
            xb: Vec::with_capacity(n + 1),
            dg1: Vec::with_capacity(n + 1),
            dg2: Vec::with_capacity(n + 1),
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

    /// Freezes a new cell [end, xi] with values g1, g2.
    pub fn push(&mut self, xi: f64, g1: f64, g2: f64) {
        if self.xb.is_empty() {
            self.xb.push(0.0);
            self.dg1.push(0.0);
            self.dg2.push(0.0);
        }
        // The last weight was -g_n; it becomes g_{n+1} - g_n, and -g_{n+1} follows.
        *self.dg1.last_mut().expect("boundary") += g1;
        *self.dg2.last_mut().expect("boundary") += g2;
        self.xb.push(xi);
        self.dg1.push(-g1);
        self.dg2.push(-g2);
        self.xi.push(xi);
        self.g1.push(g1);
        self.g2.push(g2);
        let fixed = self.xb.len() - 1;
        self.tree.extend(fixed, &self.xb, &self.dg1, &self.dg2);
    }

    /// Drops cells beyond the first `n`.
    pub fn truncate(&mut self, n: usize) {
        if n >= self.xi.len() {
            return;
        }
        self.xi.truncate(n);
        self.g1.truncate(n);
        self.g2.truncate(n);
        self.tree.truncate(n);
        if n == 0 {
            self.xb.clear();
            self.dg1.clear();
            self.dg2.clear();
            return;
        }
        self.xb.truncate(n + 1);
        self.dg1.truncate(n + 1);
        self.dg2.truncate(n + 1);
        self.dg1[n] = -self.g1[n - 1];
        self.dg2[n] = -self.g2[n - 1];
    }

    /// The wake integrals at time t >= end() and wetted length c > 0 (no allocation): blocks
    /// of old cells far from t by their multipole expansions ([`far`], relative truncation
    /// below 1e-12 of the sums' scale), the rest exactly; O(log n) blocks per evaluation.
    pub fn sums(&self, t: f64, c: f64) -> WakeSums {
        let mut acc = [0.0f64; 5];
        let mut exact = |lo: usize, hi: usize, acc: &mut [f64; 5]| {
            let r = self.exact_range(lo, hi, t, c);
            for (a, r) in acc.iter_mut().zip(r) {
                *a += r;
            }
        };
        self.tree.visit(t, c, &mut acc, &mut exact);
        exact(self.tree.leaves() * far::LEAF, self.xb.len(), &mut acc);
        self.finish(acc, t, c)
    }

    /// The exact O(n) sums over every cell boundary (the reference for [`Wake::sums`]).
    pub fn sums_exact(&self, t: f64, c: f64) -> WakeSums {
        let acc = self.exact_range(0, self.xb.len(), t, c);
        self.finish(acc, t, c)
    }

    /// The five sums as [kutta, wagner10, wagner11, q, e] into WakeSums, with the open cell.
    fn finish(&self, acc: [f64; 5], t: f64, c: f64) -> WakeSums {
        let mut s = WakeSums {
            kutta: acc[0],
            wagner10: acc[1],
            wagner11: acc[2],
            q: acc[3],
            e: acc[4],
            open: [0.0; 6],
        };
        let k_last = kernels_fast(t - self.end(), c);
        let k0 = kernels_fast(0.0, c);
        for (o, (kp, k0)) in s.open.iter_mut().zip(k_last.iter().zip(k0.iter())) {
            *o = kp - k0;
        }
        s
    }

    /// Exact sums over the boundaries lo..hi, dispatched to AVX2 where the CPU has it.
    fn exact_range(&self, lo: usize, hi: usize, t: f64, c: f64) -> [f64; 5] {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.exact_range_avx2(lo, hi, t, c) };
        }
        self.exact_range_base(lo, hi, t, c)
    }

    /// [`Wake::exact_range_base`] compiled for AVX2 (4 lanes). Without FMA and with the same
    /// operations in the same order, so the result is bit-identical to the baseline build.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn exact_range_avx2(&self, lo: usize, hi: usize, t: f64, c: f64) -> [f64; 5] {
        self.exact_range_base(lo, hi, t, c)
    }

    /// Accumulators: kutta = sum K1 dg1; wagner10 = sum K3 dg1 + K1 dg2; wagner11 =
    /// sum K6 dg1 + K2 dg2; q = sum K2 dg1; e = sum K5 dg1 + K4 dg2. Four independent lanes (a
    /// fixed summation order, so the result does not depend on the machine), which lets the
    /// compiler vectorise the kernels.
    #[inline(always)]
    fn exact_range_base(&self, lo: usize, hi: usize, t: f64, c: f64) -> [f64; 5] {
        const L: usize = 4;
        let mut acc = [[0.0f64; L]; 5];
        let xb = self.xb[lo..hi].chunks_exact(L);
        let d1 = self.dg1[lo..hi].chunks_exact(L);
        let d2 = self.dg2[lo..hi].chunks_exact(L);
        let (rx, r1, r2) = (xb.remainder(), d1.remainder(), d2.remainder());
        for ((x, g1), g2) in xb.zip(d1).zip(d2) {
            for l in 0..L {
                let k = kernels_fast(t - x[l], c);
                acc[0][l] += k[0] * g1[l];
                acc[1][l] += k[2] * g1[l] + k[0] * g2[l];
                acc[2][l] += k[5] * g1[l] + k[1] * g2[l];
                acc[3][l] += k[1] * g1[l];
                acc[4][l] += k[4] * g1[l] + k[3] * g2[l];
            }
        }
        for l in 0..rx.len() {
            let k = kernels_fast(t - rx[l], c);
            acc[0][l] += k[0] * r1[l];
            acc[1][l] += k[2] * r1[l] + k[0] * r2[l];
            acc[2][l] += k[5] * r1[l] + k[1] * r2[l];
            acc[3][l] += k[1] * r1[l];
            acc[4][l] += k[4] * r1[l] + k[3] * r2[l];
        }
        let total = |a: &[f64; L]| (a[0] + a[1]) + (a[2] + a[3]);
        [
            total(&acc[0]),
            total(&acc[1]),
            total(&acc[2]),
            total(&acc[3]),
            total(&acc[4]),
        ]
    }

    /// The wake integrals by the direct cell-by-cell differences with `f64::ln` (the reference
    /// that [`Wake::sums`] is tested against).
    pub fn sums_direct(&self, t: f64, c: f64) -> WakeSums {
        let mut s = WakeSums::default();
        let mut k_prev = kernels(t, c);
        for i in 0..self.xi.len() {
            let k = kernels(t - self.xi[i], c);
            let dk = [
                k_prev[0] - k[0],
                k_prev[1] - k[1],
                k_prev[2] - k[2],
                k_prev[3] - k[3],
                k_prev[4] - k[4],
                k_prev[5] - k[5],
            ];
            s.add(self.g1[i], self.g2[i], &dk);
            k_prev = k;
        }
        let k0 = kernels(0.0, c);
        for (o, (kp, k0)) in s.open.iter_mut().zip(k_prev.iter().zip(k0.iter())) {
            *o = kp - k0;
        }
        s
    }

    /// phi~ at the cell ends: the running integral of g1 (for post-processing).
    pub fn potential_table(&self) -> Vec<f64> {
        running_integral(&self.xi, &self.g1)
    }

    /// phi~(x) from the table of [`Wake::potential_table`], by binary search.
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
        base + self.g1[i] * (x - left).max(0.0)
    }

    /// phi~(x) = int_0^x g1, the wake potential of [P] eq. (4) (for post-processing).
    pub fn potential(&self, x: f64) -> f64 {
        let mut acc = 0.0;
        let mut left = 0.0;
        for i in 0..self.xi.len() {
            let right = self.xi[i];
            if x <= right {
                return acc + self.g1[i] * (x - left).max(0.0);
            }
            acc += self.g1[i] * (right - left);
            left = right;
        }
        acc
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
