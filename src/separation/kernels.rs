//! Closed-form wake kernels behind a moving rear point, with their u-moments; model-bv.md BV2,
//! BV4, BV10.
//!
//! With u = a - xi the distance behind the rear point and l = c - d the wetted width, the wake
//! integrals of (9'), (10'), (11'), Q, E and the T_d identity of BV4 have three weights
//!
//! - w_A = sqrt((u + l)/u)           ((9'), (10')),
//! - w_B = sqrt(u/(u + l))           ((11'), Q),
//! - w_C = u^(1/2) (u + l)^(-3/2)    (E),
//! - w_0 = 1/sqrt(u (u + l))         (T_d: (1/l) (w_A - w_B)),
//!
//! and on a panel where t - tau(xi) = alpha + beta u ([`super::panels`]) they meet
//! Phi_x = (alpha + beta u) g1 + g2, so each weight is needed with u^0 and u^1; a second-order
//! (piecewise-linear) wake would need u^2 as well. With L = ln(sqrt u + sqrt(u + l)) and
//! R = sqrt(u (u + l)) every antiderivative is closed-form:
//!
//! | name | integrand          | antiderivative                    |
//! |------|--------------------|-----------------------------------|
//! | K0   | w_0                | 2 L                               |
//! | K1   | w_A                | R + l L                           |
//! | K2   | w_B                | R - l L                           |
//! | K3   | u w_A              | ((2u + l)/4) R - (l^2/4) L        |
//! | K4   | w_C                | -2 sqrt(u/(u+l)) + 2 L            |
//! | K5   | u w_C              | K2 - l K4                         |
//! | K6   | u w_B              | K3 - l K2                         |
//! | K7   | u^2 w_A            | R^3/3 - (l/2) K3                  |
//! | K8   | u^2 w_B            | K7 - l K6                         |
//! | K9   | u^2 w_C            | K6 - l K5                         |
//!
//! K1..K6 are those of the base model (model.md 3.2, [`crate::fluid::wake::kernels`], written
//! here by the same expressions so that d = 0 reproduces the base sums); K0 and K7..K9 are new;
//! the wake sums use K0..K6 ([`core_kernels`], one logarithm per panel end). The differences of the
//! antiderivatives over a panel of width w lose digits like (w/l)^(m + 1/2) relative to the values
//! at u ~ l: for the u^2 moments on the open panel of a fine wake (w ~ 1e-4) that is ~1e-6
//! relative, so a second-order wake must use their series at small u.

/// Index of each kernel in the array returned by [`kernels`].
pub mod k {
    pub const K0: usize = 0;
    pub const K1: usize = 1;
    pub const K2: usize = 2;
    pub const K3: usize = 3;
    pub const K4: usize = 4;
    pub const K5: usize = 5;
    pub const K6: usize = 6;
    pub const K7: usize = 7;
    pub const K8: usize = 8;
    pub const K9: usize = 9;
}

/// Number of kernels K0..K9.
pub const KERNELS: usize = 10;

/// Number of kernels the wake sums of the variant use (K0..K6).
pub const CORE_KERNELS: usize = 7;

/// K0..K6 at u >= 0 for a wetted width l > 0, with one logarithm: K1..K6 by the very
/// expressions of [`crate::fluid::wake::kernels`] (so that d = 0 reproduces the base sums bit for
/// bit while those stay as they are).
#[inline]
pub fn core_kernels(u: f64, l: f64) -> [f64; CORE_KERNELS] {
    let su = u.sqrt();
    let sd = (u + l).sqrt();
    let log = (su + sd).ln();
    let [k1, k2, k3, k4, k5, k6] = crate::fluid::wake::antiderivatives::first(u, l, su, sd, log);
    [2.0 * log, k1, k2, k3, k4, k5, k6]
}

/// The antiderivatives K0..K9 at u >= 0 for a wetted width l > 0.
#[inline]
pub fn kernels(u: f64, l: f64) -> [f64; KERNELS] {
    let [k0, k1, k2, k3, k4, k5, k6] = core_kernels(u, l);
    let root = (u * (u + l)).sqrt();
    let k7 = root * root * root / 3.0 - 0.5 * l * k3;
    let k8 = k7 - l * k6;
    let k9 = k6 - l * k5;
    [k0, k1, k2, k3, k4, k5, k6, k7, k8, k9]
}

/// The integrands of K0..K9 at u > 0 (for tests and brute-force checks).
pub fn integrands(u: f64, l: f64) -> [f64; KERNELS] {
    let wa = ((u + l) / u).sqrt();
    let wb = (u / (u + l)).sqrt();
    let wc = u.sqrt() * (u + l).powf(-1.5);
    let w0 = 1.0 / (u * (u + l)).sqrt();
    [
        w0,
        wa,
        wb,
        u * wa,
        wc,
        u * wc,
        u * wb,
        u * u * wa,
        u * u * wb,
        u * u * wc,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fluid::quadrature::gauss_legendre;

    /// Each antiderivative differentiates to its integrand: central differences with relative
    /// step 1e-5 (truncation ~1e-10, round-off ~1e-16 K / 1e-5 u: 1e-8 relative at most).
    #[test]
    fn antiderivatives_differentiate_to_their_integrands() {
        for &l in &[1e-3, 0.05, 0.4, 1.1] {
            for &u in &[2e-4, 3e-3, 0.07, 0.5, 1.6] {
                let h = 1e-5 * u;
                let (p, m) = (kernels(u + h, l), kernels(u - h, l));
                let f = integrands(u, l);
                for i in 0..KERNELS {
                    let fd = (p[i] - m[i]) / (2.0 * h);
                    let scale = f[i].abs() + m[i].abs() / u;
                    assert!(
                        (fd - f[i]).abs() <= 1e-8 * scale,
                        "K{i} at u = {u}, l = {l}: {fd} vs {}",
                        f[i]
                    );
                }
            }
        }
    }

    /// Differences over a panel equal the integral of the integrand: Gauss-Legendre in
    /// w = sqrt(u) (the integrands are smooth in w away from u = 0, and u^(-1/2) dw-regular at
    /// 0), 40 points on a panel of width <= 1: round-off ~1e-14 relative.
    #[test]
    fn panel_differences_equal_quadrature_including_the_open_panel() {
        let (x, w) = gauss_legendre(40);
        for &l in &[0.02, 0.3, 1.0] {
            for &(u0, u1) in &[(0.0, 1e-3), (0.0, 0.2), (0.01, 0.013), (0.3, 0.9)] {
                let (s0, s1) = (f64::sqrt(u0), f64::sqrt(u1));
                let mut q = [0.0; KERNELS];
                for (xi, wi) in x.iter().zip(&w) {
                    let s = s0 + 0.5 * (s1 - s0) * (xi + 1.0);
                    let f = integrands(s * s, l);
                    for (qi, fi) in q.iter_mut().zip(f) {
                        // du = 2 s ds.
                        *qi += 0.5 * (s1 - s0) * wi * fi * 2.0 * s;
                    }
                }
                let (k0, k1) = (kernels(u0, l), kernels(u1, l));
                for i in 0..KERNELS {
                    let diff = k1[i] - k0[i];
                    // Quadrature round-off, plus that of the terms of the antiderivatives whose
                    // difference is taken (R, l L, l^2 L ...: up to ~max(1, l^2) in size; the
                    // logarithm of a number near 1 is exact only to 1e-16 absolute).
                    let tol = 1e-12 * q[i].abs()
                        + 1e-15 * (k0[i].abs() + k1[i].abs() + l.max(1.0).powi(2));
                    assert!(
                        (diff - q[i]).abs() <= tol,
                        "K{i} on ({u0}, {u1}), l = {l}: {diff} vs {}",
                        q[i]
                    );
                }
            }
        }
    }

    /// K1..K6 are the base model's kernels, bit for bit (so that d = 0 reproduces its sums).
    #[test]
    fn k1_to_k6_are_the_base_kernels() {
        let base = crate::fluid::wake::kernels(0.37, 0.61);
        let mine = kernels(0.37, 0.61);
        for i in 0..6 {
            assert_eq!(base[i].to_bits(), mine[i + 1].to_bits(), "K{}", i + 1);
        }
    }
}
