//! The antiderivatives normalised at u = 0: K~(u) = K(u) - K(0) = int_0^u k and
//! KK~(u) = KK(u) - KK(0) - u K(0) = int_0^u K~, which the by-parts sums of the wake use.
//!
//! Why: the slope jumps ds_b of a piecewise-linear wake satisfy sum_b ds_b = 0 and
//! sum_b (t - x_b) ds_b = G_n - G_0, so sum_b KK(t - x_b) ds_b = sum_b KK~ ds_b + K(0) (G_n - G_0)
//! exactly; but KK(0) ~ d^3 and u K(0) dominate KK where u << d, and a wake whose nodes are all
//! at u << d (a plate whose spray root runs far ahead of its trailing edge, c_dot >> 1: U = 1e-4
//! m/s, or the approach to a wetting jump) would lose every digit of the sum to that constant
//! and linear part. KK~ and K~ vanish at u = 0 like u^(3/2) and u^(1/2) times the size of the
//! information they carry.
//!
//! Evaluation: where u < [`SERIES_X`] d by the binomial series of the integrand
//! k_j = d^p x^a (1 + x)^b, x = u/d (K~ = d^(p+1) sum_k C(b, k) x^(k+a+1)/(k+a+1), KK~ likewise
//! with (k+a+1)(k+a+2)); [`TERMS`] terms leave |C(b, k)| x^K <= 2 (2e-3)^8 < 1e-21. Elsewhere
//! by the closed forms minus K(0), KK(0) + u K(0): their round-off is that of the unnormalised
//! sums (~eps |KK(0)| per node, relative eps x^(-3/2) <= 1e-12 of KK~ at the switch), which is
//! harmless unless every node lies at u << d; those are the ones the series takes.

use super::antiderivatives::{kernels_fast, second_kernels_fast};

/// Below this u/d the series is used.
pub const SERIES_X: f64 = 2e-3;
/// Terms of the series.
pub const TERMS: usize = 8;

/// (p, a, b) of each integrand k_j = d^p x^a (1 + x)^b.
const SHAPE: [(i32, f64, f64); 6] = [
    (0, -0.5, 0.5),
    (0, 0.5, -0.5),
    (1, 0.5, 0.5),
    (-1, 0.5, -1.5),
    (0, 1.5, -1.5),
    (1, 1.5, -0.5),
];

/// Series coefficients: FIRST[j][k] = C(b, k)/(k+a+1), SECOND[j][k] = C(b, k)/((k+a+1)(k+a+2)).
const FIRST: [[f64; TERMS]; 6] = coefficients(1);
const SECOND: [[f64; TERMS]; 6] = coefficients(2);

const fn coefficients(order: usize) -> [[f64; TERMS]; 6] {
    let mut out = [[0.0; TERMS]; 6];
    let mut j = 0;
    while j < 6 {
        let (_, a, b) = SHAPE[j];
        let mut binom = 1.0;
        let mut k = 0;
        while k < TERMS {
            let e = k as f64 + a;
            let mut den = e + 1.0;
            if order == 2 {
                den *= e + 2.0;
            }
            out[j][k] = binom / den;
            binom = binom * (b - k as f64) / (k as f64 + 1.0);
            k += 1;
        }
        j += 1;
    }
    out
}

/// The normalised values at u (0 <= u < SERIES_X d) by the series: K~ if `order` = 1, KK~ if 2.
#[inline(always)]
fn series(u: f64, d: f64, table: &[[f64; TERMS]; 6], order: i32) -> [f64; 6] {
    let x = u / d;
    let sx = x.sqrt();
    let mut out = [0.0; 6];
    for j in 0..6 {
        let mut p = table[j][TERMS - 1];
        for k in (0..TERMS - 1).rev() {
            p = p * x + table[j][k];
        }
        out[j] = p;
    }
    // x^(a + order) d^(p + order): a + order = order - 1/2 (j = 1), order + 1/2 (j = 2, 3, 4),
    // order + 3/2 (j = 5, 6).
    let xo = if order == 1 { x } else { x * x };
    let (d1, d2) = (if order == 1 { d } else { d * d }, d);
    let lo = xo / sx;
    let mid = xo * sx;
    let hi = mid * x;
    out[0] *= d1 * lo;
    out[1] *= d1 * mid;
    out[2] *= d1 * d2 * mid;
    out[3] *= d1 / d2 * mid;
    out[4] *= d1 * hi;
    out[5] *= d1 * d2 * hi;
    out
}

/// The values at u = 0 that the closed forms are normalised by: (K(0), KK(0)).
#[inline]
pub fn origin(d: f64) -> ([f64; 6], [f64; 6]) {
    (kernels_fast(0.0, d), second_kernels_fast(0.0, d))
}

/// K~(u) at u >= 0, d > 0; `k0` = K(0) from [`origin`].
#[inline(always)]
pub fn first_normalized(u: f64, d: f64, k0: &[f64; 6]) -> [f64; 6] {
    if u < SERIES_X * d {
        return series(u, d, &FIRST, 1);
    }
    let k = kernels_fast(u, d);
    let mut out = [0.0; 6];
    for j in 0..6 {
        out[j] = k[j] - k0[j];
    }
    out
}

/// KK~(u) by the closed form (u >= SERIES_X d), from K(0), KK(0) of [`origin`].
#[inline(always)]
pub fn second_closed(u: f64, d: f64, k0: &[f64; 6], kk0: &[f64; 6]) -> [f64; 6] {
    let kk = second_kernels_fast(u, d);
    let mut out = [0.0; 6];
    for j in 0..6 {
        out[j] = (kk[j] - kk0[j]) - u * k0[j];
    }
    out
}

/// KK~(u) by the series (u < SERIES_X d).
#[inline(always)]
pub fn second_series(u: f64, d: f64) -> [f64; 6] {
    series(u, d, &SECOND, 2)
}

/// KK~(u) at u >= 0, d > 0.
#[inline(always)]
pub fn second_normalized(u: f64, d: f64, k0: &[f64; 6], kk0: &[f64; 6]) -> [f64; 6] {
    if u < SERIES_X * d {
        second_series(u, d)
    } else {
        second_closed(u, d, k0, kk0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fluid::wake::{kernels, second_kernels};

    #[test]
    fn series_and_closed_forms_agree_at_the_switch() {
        // Both sides of u = SERIES_X d: the series against the closed form with f64::ln, to
        // the closed form's cancellation there (~eps of K(0), KK(0)); and the series at its
        // largest x against the closed form where that is accurate (x = 2e-3 with 1e-13 of the
        // scales).
        for d in [1e-4, 0.3, 1.1] {
            let (k0, kk0) = (kernels(0.0, d), second_kernels(0.0, d));
            for x in [1e-3, 0.00199, 0.00201] {
                let u = x * d;
                let (k, kk) = (kernels(u, d), second_kernels(u, d));
                let (s1, s2) = (series(u, d, &FIRST, 1), second_series(u, d));
                for j in 0..6 {
                    let e1 = (s1[j] - (k[j] - k0[j])).abs();
                    let e2 = (s2[j] - (kk[j] - kk0[j] - u * k0[j])).abs();
                    assert!(
                        e1 <= 1e-13 * k0[j].abs().max(k[j].abs()).max(d),
                        "K~{} d {d} x {x}",
                        j + 1
                    );
                    assert!(
                        e2 <= 1e-13 * kk0[j].abs().max(kk[j].abs()).max(d * d),
                        "KK~{} d {d} x {x}",
                        j + 1
                    );
                }
            }
        }
    }

    #[test]
    fn series_leading_terms() {
        // K~1 = 2 sqrt(d u) (1 + u/(6d) + ..), KK~1 = (4/3) sqrt(d) u^(3/2) (1 + ..), KK~3 =
        // (4/15) sqrt(d) u^(5/2) (1 + ..): the scalings of `series`.
        let (d, u) = (0.7, 1e-9);
        let s1 = series(u, d, &FIRST, 1);
        let s2 = second_series(u, d);
        assert!((s1[0] / (2.0 * (d * u).sqrt()) - 1.0).abs() < 1e-8);
        assert!((s2[0] / (4.0 / 3.0 * d.sqrt() * u.powf(1.5)) - 1.0).abs() < 1e-8);
        assert!((s2[2] / (4.0 / 15.0 * d.sqrt() * u.powf(2.5)) - 1.0).abs() < 1e-8);
    }
}
