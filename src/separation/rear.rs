//! The pressure on the wetted patch and the linearised Brillouin-Villat coefficient P1;
//! model-bv.md BV3, BV5.
//!
//! p = p0 + C_b sqrt((s-d)/(c-s)) + C_a sqrt((c-s)/(s-d)) on d < s < c, with
//!
//! - p0 = -(l/2) sum_n (A_n/n) sin(n theta), s = d + l (1 - cos theta)/2, A_n = C_n\[A\],
//!   A = sum (a_ddot_k psi_k - 2 a_dot_k psi_k' + a_k psi_k'');
//! - C_b = -(1 + c_dot) H/(pi l), H = sum (a_dot_k I_k - a_k J_k) + Q (the spray root);
//! - C_a = -(1 + d_dot) Res9/(pi l) (the rear point; 0 in TE and BV, where (9') holds).
//!
//! Near the rear point, in TE and BV, p = P1 (s-d)^(1/2) + O((s-d)^(3/2)) with
//!
//! P1 = -(1/(pi sqrt l)) [2 sum (a_ddot_k P_k - 2 a_dot_k P'_k + a_k P''_k) + (1 + c_dot) H/l].
//!
//! The Brillouin-Villat condition is P1 = 0 (BV); at the trailing edge P1 >= 0 is allowed.

use super::patch::PatchValues;
use std::f64::consts::PI;

fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y).map(|(x, y)| x * y).sum()
}

/// H = sum (a_dot_k I_k - a_k J_k) + Q (BV5).
pub fn spray_strength(v: &PatchValues, a: &[f64], a_dot: &[f64], q: f64) -> f64 {
    dot(v.i(), a_dot) - dot(v.j(), a) + q
}

/// The (s-d)^(1/2) coefficient of the pressure, P1 (BV3, modal form: exact for any N).
/// `v` holds the core entries at (d, c); `one_plus_c_dot` = 1 + c_dot; `h` = H.
pub fn p1(
    v: &PatchValues,
    a: &[f64],
    a_dot: &[f64],
    a_ddot: &[f64],
    one_plus_c_dot: f64,
    h: f64,
) -> f64 {
    let l = v.width();
    let bounded = dot(v.p(), a_ddot) - 2.0 * dot(v.p_prime(), a_dot) + dot(v.p_second(), a);
    -(2.0 * bounded + one_plus_c_dot * h / l) / (PI * l.sqrt())
}

/// H of a rigid plate in closed form (BV3): (pi l/2) [a_dot_0 + sqrt3 a_dot_1 (2d + 3l/2 - 1)
/// - 2 sqrt3 a_1] + Q.
pub fn spray_strength_rigid(d: f64, c: f64, a: &[f64], a_dot: &[f64], q: f64) -> f64 {
    let (l, r3) = (c - d, 3f64.sqrt());
    0.5 * PI * l * (a_dot[0] + r3 * a_dot[1] * (2.0 * d + 1.5 * l - 1.0) - 2.0 * r3 * a[1]) + q
}

/// P1 of a rigid plate in closed form (BV3): -sqrt l [a_ddot_0 - sqrt3 a_ddot_1 - 4 sqrt3 a_dot_1
/// + (sqrt3/2)(c + 3d) a_ddot_1] - (1 + c_dot) H/(pi l^(3/2)).
pub fn p1_rigid(d: f64, c: f64, a_dot: &[f64], a_ddot: &[f64], one_plus_c_dot: f64, h: f64) -> f64 {
    let (l, r3) = (c - d, 3f64.sqrt());
    let bracket =
        a_ddot[0] - r3 * a_ddot[1] - 4.0 * r3 * a_dot[1] + 0.5 * r3 * (c + 3.0 * d) * a_ddot[1];
    -l.sqrt() * bracket - one_plus_c_dot * h / (PI * l.powf(1.5))
}

/// The pressure at theta on the patch: `an[n-1]` = A_n/n (see [`sine_coefficients`]),
/// `sin_n[n-1]` = sin(n theta).
pub fn pressure_at(l: f64, an: &[f64], sin_n: &[f64], theta: f64, c_b: f64, c_a: f64) -> f64 {
    let p0 = -0.5 * l * dot(an, sin_n);
    let half = 0.5 * theta;
    p0 + c_b * half.tan() + c_a / half.tan()
}

/// A_n/n = C_n\[A\]/n, n = 1..N_c, into `out`; `v` holds the spectral entries at (d, c).
pub fn sine_coefficients(
    v: &PatchValues,
    a: &[f64],
    a_dot: &[f64],
    a_ddot: &[f64],
    out: &mut [f64],
) {
    let (c0, c1, c2) = (v.spectral(0), v.spectral(1), v.spectral(2));
    for (n, o) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        for k in 0..a.len() {
            s += a_ddot[k] * c0[(n, k)] - 2.0 * a_dot[k] * c1[(n, k)] + a[k] * c2[(n, k)];
        }
        *o = s / (n + 1) as f64;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fluid::quadrature::ThetaRule;
    use crate::plate::Modes;

    /// A state of the kind met in BV runs (values of the rigid paper case near t = 0.3).
    fn rigid_state() -> ([f64; 2], [f64; 2], [f64; 2], f64, f64) {
        ([0.13, 0.145], [-0.9, -0.4], [1.7, 0.6], 2.4, -0.35)
    }

    /// BV3: the rigid closed forms of H and P1 agree with the modal forms to round-off.
    #[test]
    fn rigid_closed_form_equals_modal_form() {
        let modes = Modes::new(2);
        let rule = ThetaRule::new(64);
        let (a, ad, add, opc, q) = rigid_state();
        for &(d, c) in &[(0.0, 0.4), (0.226, 0.437), (0.62, 0.93)] {
            let v = PatchValues::direct(&modes, &rule, 24, d, c);
            let h = spray_strength(&v, &a, &ad, q);
            let hr = spray_strength_rigid(d, c, &a, &ad, q);
            assert!((h - hr).abs() < 1e-14, "H at ({d}, {c}): {h} vs {hr}");
            let (pm, pr) = (
                p1(&v, &a, &ad, &add, opc, h),
                p1_rigid(d, c, &ad, &add, opc, h),
            );
            assert!(
                (pm - pr).abs() < 1e-13 * pr.abs().max(1.0),
                "P1: {pm} vs {pr}"
            );
        }
    }

    /// BV12 item 2: P1 equals the (s-d)^(1/2) coefficient fitted to the computed pressure, for a
    /// rigid and an elastic plate. The fit is the degree-5 polynomial in (s-d) through
    /// p/(s-d)^(1/2) at six points theta = 0.01 .. 0.06, extrapolated to s = d: truncation
    /// ~P13 (s-d)^6 < 1e-16, round-off ~1e-12; the sine series is truncated where C_n < 3e-13.
    #[test]
    fn p1_is_the_fitted_square_root_coefficient() {
        for n in [2usize, 7] {
            let modes = Modes::new(n);
            let rule = ThetaRule::new(128);
            let nc = 40;
            let (d, c) = (0.31, 0.83);
            let v = PatchValues::direct(&modes, &rule, nc, d, c);
            let a: Vec<f64> = (0..n)
                .map(|k| [0.13, 0.145, -0.01, 0.004][k.min(3)] / (1 + k) as f64)
                .collect();
            let ad: Vec<f64> = (0..n).map(|k| -0.9 + 0.3 * k as f64).collect();
            let add: Vec<f64> = (0..n).map(|k| 1.7 - 0.5 * k as f64).collect();
            let (opc, q) = (2.4, -0.35);
            let h = spray_strength(&v, &a, &ad, q);
            let c_b = -opc * h / (PI * (c - d));
            let mut an = vec![0.0; nc];
            sine_coefficients(&v, &a, &ad, &add, &mut an);
            let l = c - d;
            let pts: Vec<(f64, f64)> = (1..=6)
                .map(|i| {
                    let th = 0.01 * i as f64;
                    let sn: Vec<f64> = (1..=nc).map(|m| (m as f64 * th).sin()).collect();
                    let x = 0.5 * l * (1.0 - th.cos());
                    (x, pressure_at(l, &an, &sn, th, c_b, 0.0) / x.sqrt())
                })
                .collect();
            let fitted = neville_at_zero(&pts);
            let closed = p1(&v, &a, &ad, &add, opc, h);
            assert!(
                (fitted - closed).abs() < 1e-8,
                "n={n}: fitted {fitted} vs {closed}"
            );
        }
    }

    /// The value at x = 0 of the polynomial through the points (Neville).
    fn neville_at_zero(pts: &[(f64, f64)]) -> f64 {
        let mut p: Vec<f64> = pts.iter().map(|(_, y)| *y).collect();
        let n = p.len();
        for m in 1..n {
            for i in 0..n - m {
                let (xi, xj) = (pts[i].0, pts[i + m].0);
                p[i] = (xj * p[i] - xi * p[i + 1]) / (xj - xi);
            }
        }
        p[0]
    }
}
