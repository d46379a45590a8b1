//! The wake kernels' antiderivatives in u = t - xi (model.md 3.2) and their second
//! antiderivatives, which the piecewise-linear wake of [`super::Wake`] sums; the open cell's
//! weights.
//!
//! With R = sqrt(u (u + d)), l = ln(sqrt u + sqrt(u + d)) (so dl/du = 1/(2R)) and
//! L = (u + d/2) l - R/2 (= int l du):
//!
//! | name | integrand k        | K = int k du                        | KK = int K du             |
//! |------|--------------------|-------------------------------------|---------------------------|
//! | K1   | sqrt((u+d)/u)      | R + d l                             | K3 + d L                  |
//! | K2   | sqrt(u/(u+d))      | R - d l                             | K3 - d L                  |
//! | K3   | sqrt(u(u+d))       | ((2u+d)/4) R - (d^2/4) l            | R^3/6 - (d^2/4) L         |
//! | K4   | u^1/2 (u+d)^-3/2   | -2 sqrt(u/(u+d)) + 2 l              | -3R + (2u + 3d) l         |
//! | K5   | u^3/2 (u+d)^-3/2   | K2 - d K4                           | KK2 - d KK4               |
//! | K6   | u^3/2 (u+d)^-1/2   | K3 - d K2                           | KK3 - d KK2               |
//!
//! (int R du = K3 because d(R^3)/du = (3/2)(2u + d) R; int u/R du = R - d l; int (2u + d) R du =
//! (2/3) R^3.) Each column is checked against the previous one by differentiation in
//! tests/properties.rs.

use std::sync::OnceLock;

/// The six antiderivatives K at u >= 0 for d = c > 0.
#[inline]
pub fn kernels(u: f64, d: f64) -> [f64; 6] {
    let (su, sd, l) = roots(u, d, f64::ln);
    first(u, d, su, sd, l)
}

/// The six second antiderivatives KK at u >= 0 for d > 0 (the reference, with `f64::ln`).
#[inline]
pub fn second_kernels(u: f64, d: f64) -> [f64; 6] {
    let (su, sd, l) = roots(u, d, f64::ln);
    second(u, d, su, sd, l)
}

/// sqrt(u), sqrt(u + d) and ln(sqrt(u) + sqrt(u + d)) with the logarithm `ln`: what every
/// antiderivative is built from.
#[inline(always)]
fn roots(u: f64, d: f64, ln: impl Fn(f64) -> f64) -> (f64, f64, f64) {
    let su = u.sqrt();
    let sd = (u + d).sqrt();
    (su, sd, ln(su + sd))
}

/// K1..K6 from su = sqrt(u), sd = sqrt(u + d) and l = ln(su + sd) (shared with the separation
/// variant's kernels, which need l itself too).
#[inline(always)]
pub(crate) fn first(u: f64, d: f64, su: f64, sd: f64, l: f64) -> [f64; 6] {
    let root = su * sd;
    let k1 = root + d * l;
    let k2 = root - d * l;
    let k3 = 0.25 * (2.0 * u + d) * root - 0.25 * d * d * l;
    let k4 = -2.0 * su / sd + 2.0 * l;
    let k5 = k2 - d * k4;
    let k6 = k3 - d * k2;
    [k1, k2, k3, k4, k5, k6]
}

#[inline(always)]
fn second(u: f64, d: f64, su: f64, sd: f64, l: f64) -> [f64; 6] {
    let root = su * sd;
    let big_l = (u + 0.5 * d) * l - 0.5 * root;
    let k3 = 0.25 * (2.0 * u + d) * root - 0.25 * d * d * l;
    let kk1 = k3 + d * big_l;
    let kk2 = k3 - d * big_l;
    let kk3 = root * root * root / 6.0 - 0.25 * d * d * big_l;
    let kk4 = -3.0 * root + (2.0 * u + 3.0 * d) * l;
    let kk5 = kk2 - d * kk4;
    let kk6 = kk3 - d * kk2;
    [kk1, kk2, kk3, kk4, kk5, kk6]
}

/// ln x for finite x > 0 (normal range), branch-free so that the loop over the wake cells
/// vectorises: x = 2^e m with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh((m - 1)/(m + 1)) by its
/// series to f^23 (|f| <= 0.1716, truncation < 1e-17). Agrees with `f64::ln` to a few ulp
/// (tests in `super::tests`).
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
    // sum_{k=1}^{11} z^(k-1) / (2k + 1) by Estrin's scheme (pairs, then powers z^2, z^4, z^8):
    // a dependency chain of 5 multiply-adds instead of Horner's 10, the same terms.
    let z2 = z * z;
    let z4 = z2 * z2;
    let z8 = z4 * z4;
    let q0 = 1.0 / 3.0 + z * (1.0 / 5.0);
    let q1 = 1.0 / 7.0 + z * (1.0 / 9.0);
    let q2 = 1.0 / 11.0 + z * (1.0 / 13.0);
    let q3 = 1.0 / 15.0 + z * (1.0 / 17.0);
    let q4 = 1.0 / 19.0 + z * (1.0 / 21.0);
    let r0 = q0 + z2 * q1;
    let r1 = q2 + z2 * q3;
    let r2 = q4 + z2 * (1.0 / 23.0);
    let p = (r0 + z4 * r1) + z8 * r2;
    let tail = 2.0 * f * z * p;
    e * LN2_HI + (2.0 * f + (tail + e * LN2_LO))
}

/// The six antiderivatives of [`kernels`] at u >= 0, d > 0, with [`ln_fast`].
#[inline(always)]
pub fn kernels_fast(u: f64, d: f64) -> [f64; 6] {
    let (su, sd, l) = roots(u, d, ln_fast);
    first(u, d, su, sd, l)
}

/// The six second antiderivatives of [`second_kernels`] with [`ln_fast`].
#[inline(always)]
pub fn second_kernels_fast(u: f64, d: f64) -> [f64; 6] {
    let (su, sd, l) = roots(u, d, ln_fast);
    second(u, d, su, sd, l)
}

/// Gauss-Legendre points of the open-cell weights on (0, 1) in v = sqrt(u / delta): 16 for
/// delta < 4 d, 8 for delta < d / 50 (most steps).
const OPEN_POINTS: usize = 16;
const OPEN_POINTS_SHORT: usize = 8;
const SHORT: f64 = 0.02;

/// Gauss-Legendre rule with n points on (0, 1), padded to 16 (no allocation: the first call
/// may come from inside the time loop).
fn rule(n: usize) -> [(f64, f64); OPEN_POINTS] {
    let (mut x, mut w) = ([0.0; OPEN_POINTS], [0.0; OPEN_POINTS]);
    crate::fluid::quadrature::gauss_legendre_into(&mut x[..n], &mut w[..n]);
    let mut r = [(0.0, 0.0); OPEN_POINTS];
    for q in 0..n {
        r[q] = (0.5 * (1.0 + x[q]), 0.5 * w[q]);
    }
    r
}

fn open_rule(short: bool) -> &'static [(f64, f64)] {
    static RULES: OnceLock<[[(f64, f64); OPEN_POINTS]; 2]> = OnceLock::new();
    let r = RULES.get_or_init(|| [rule(OPEN_POINTS), rule(OPEN_POINTS_SHORT)]);
    if short {
        &r[1][..OPEN_POINTS_SHORT]
    } else {
        &r[0][..]
    }
}

/// The weights B_j = int_0^delta ((delta - u)/delta) k_j(u) du of the open cell's new node
/// (at u = 0, xi = t) for a wake linear on the cell, j = 1..6.
///
/// Closed form B = (KK(delta) - KK(0))/delta - K(0) where delta >= 4 d. Below that the
/// difference cancels (relative error ~ eps (d/delta)^(3/2), and K(0) ~ d ln d), so u = delta v^2
/// turns every
/// integrand into a smooth function of v (u^(+-1/2) du = 2 delta^(1/2 +- 1/2) v^(1 +- 1) dv) whose
/// nearest singularity is at v = +-i sqrt(d/delta), |v| >= 1/2: 16 Gauss points on (0, 1) then
/// leave < 2e-15 (Bernstein ellipse of (0, 1) through it: rho >= 2.9, rho^-32), and 8 points
/// where delta < d/50 (|v| >= 7.1, rho >= 28, rho^-16 < 1e-23).
pub fn open_weights(delta: f64, d: f64) -> [f64; 6] {
    if delta >= 4.0 * d {
        let (kk, kk0, k0) = (
            second_kernels_fast(delta, d),
            second_kernels_fast(0.0, d),
            kernels_fast(0.0, d),
        );
        let mut b = [0.0; 6];
        for j in 0..6 {
            b[j] = (kk[j] - kk0[j]) / delta - k0[j];
        }
        return b;
    }
    let mut b = [0.0; 6];
    for &(v, w) in open_rule(delta < SHORT * d) {
        let u = delta * v * v;
        let (su, sd) = (u.sqrt(), (u + d).sqrt());
        let weight = w * 2.0 * delta * v * (1.0 - v * v);
        let (k1, k2, k3) = (sd / su, su / sd, su * sd);
        let k4 = k2 / (sd * sd);
        let k5 = u * k4;
        let k6 = u * k2;
        for (b, k) in b.iter_mut().zip([k1, k2, k3, k4, k5, k6]) {
            *b += weight * k;
        }
    }
    b
}
