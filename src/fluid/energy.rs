//! Bulk kinetic energy of the flow, E_f = (1/2) int phi phi_y dx on y = 0; model.md 2.11.
//!
//! phi vanishes on y = 0 outside (0, b), b = t + c, so with x = b (1 - cos v)/2 the Dirichlet
//! energy of the lower half plane is E_f = -(1/2pi) int int phi_x phi_x ln|x - x'| =
//! (pi/4) sum_n n phi_n^2, with phi_n the sine coefficients of phi(v) on (0, pi) (from
//! ln|cos v - cos v'| = -ln 2 - 2 sum cos(nv) cos(nv')/n). phi is known everywhere on (0, b):
//!
//! - on the wake 0 < x < t, phi = phi~(x) = int_0^x g1 ([P] eq. (4));
//! - on the wetted part, model.md 2.4 evaluated with Glauert's integral: the stream-function term
//!   is sum_n (c / 2n) C_n[W] sin(n theta) in the local variable s = c (1 - cos theta)/2, and the
//!   wake term -(R/pi) int_0^t phi~(xi) dxi / (sqrt((t-xi)(b-xi)) (xi - x)) is split into its
//!   constant part phi~(t), integrated in closed form, plus a smooth remainder by Gauss-Legendre
//!   in w = sqrt(t - xi).
//!
//! This is computed independently of the power balance, so the energy residual of a run is a
//! real check of the pressure, the jet flux and the time stepping.

use super::modal::ModalValues;
use super::quadrature::gauss_legendre;
use super::wake::Wake;
use std::f64::consts::PI;

/// Resolution of the energy evaluation.
#[derive(Debug, Clone, Copy)]
pub struct EnergyResolution {
    /// Points in v on (0, pi) for the sine coefficients of phi.
    pub points: usize,
    /// Gauss-Legendre points for the wake remainder integral.
    pub wake_points: usize,
}

impl Default for EnergyResolution {
    fn default() -> Self {
        Self {
            points: 2048,
            wake_points: 96,
        }
    }
}

/// Potential on the wetted part at local coordinate s in (0, c).
/// `cw[n-1]` = C_n[W]; `gl` = Gauss-Legendre rule on (-1, 1) for the wake remainder.
fn wetted_potential(
    s: f64,
    t: f64,
    c: f64,
    cw: &[f64],
    wake: &Wake,
    table: &[f64],
    gl: &(Vec<f64>, Vec<f64>),
) -> f64 {
    let theta = (1.0 - 2.0 * s / c).clamp(-1.0, 1.0).acos();
    let mut phi: f64 = cw
        .iter()
        .enumerate()
        .map(|(i, cn)| {
            let n = (i + 1) as f64;
            c / (2.0 * n) * cn * (n * theta).sin()
        })
        .sum();
    if t > 0.0 {
        let pa = wake.potential_from(table, t);
        let r = (s * (c - s)).sqrt();
        // Constant part: (2/pi) phi~(t) arctan( sqrt(t (c-s)) / sqrt(s (t+c)) ).
        phi += 2.0 / PI * pa * ((t * (c - s)).sqrt() / (s * (t + c)).sqrt()).atan();
        // Remainder: -(R/pi) int_0^sqrt(t) 2 (phi~(t-w^2) - phi~(t)) / (sqrt(c+w^2) (-(w^2+s))) dw.
        let half = 0.5 * t.sqrt();
        let mut acc = 0.0;
        for (x, w) in gl.0.iter().zip(&gl.1) {
            let ww = half * (x + 1.0);
            let xi = t - ww * ww;
            let f = 2.0 * (wake.potential_from(table, xi) - pa)
                / ((c + ww * ww).sqrt() * (-(ww * ww + s)));
            acc += w * half * f;
        }
        phi -= r / PI * acc;
    }
    phi
}

/// E_f at time t for wetted length c, with `vals` holding the spectral entries at c and the
/// wake frozen up to t. Units rho alpha^2 U^2 L^2.
pub fn bulk_energy(
    vals: &ModalValues,
    wake: &Wake,
    t: f64,
    a: &[f64],
    a_dot: &[f64],
    res: EnergyResolution,
) -> f64 {
    let c = vals.c;
    let (c0, c1) = (vals.spectral(0), vals.spectral(1));
    let nc = vals.layout.nc;
    // C_n[W], W = sum (a_dot psi - a psi').
    let cw: Vec<f64> = (0..nc)
        .map(|n| {
            (0..a.len())
                .map(|k| a_dot[k] * c0[(n, k)] - a[k] * c1[(n, k)])
                .sum()
        })
        .collect();
    let gl = gauss_legendre(res.wake_points);
    let table = wake.potential_table();
    let b = t + c;
    let m = res.points;
    let phi: Vec<f64> = (0..m)
        .map(|i| {
            let v = PI * (i as f64 + 0.5) / m as f64;
            let x = 0.5 * b * (1.0 - v.cos());
            if x < t {
                wake.potential_from(&table, x)
            } else {
                wetted_potential(x - t, t, c, &cw, wake, &table, &gl)
            }
        })
        .collect();
    // Sine coefficients by the midpoint rule, phi_n = (2/m) sum phi(v_i) sin(n v_i).
    let nmax = m / 2;
    let mut sums = vec![0.0; nmax + 1];
    for (i, p) in phi.iter().enumerate() {
        let v = PI * (i as f64 + 0.5) / m as f64;
        // sin(n v) by the recurrence sin((n+1)v) = 2 cos v sin(nv) - sin((n-1)v).
        let (s1, c1) = v.sin_cos();
        let (mut prev, mut cur) = (0.0, s1);
        for s in sums.iter_mut().skip(1) {
            *s += p * cur;
            let next = 2.0 * c1 * cur - prev;
            prev = cur;
            cur = next;
        }
    }
    let e: f64 = sums
        .iter()
        .enumerate()
        .skip(1)
        .map(|(n, s)| {
            let pn = 2.0 * s / m as f64;
            n as f64 * pn * pn
        })
        .sum();
    PI / 4.0 * e
}
