//! Bulk kinetic energy of the flow, E_f = (1/2) int phi phi_y dx on y = 0; model.md 2.11.
//!
//! phi vanishes on y = 0 outside (0, b), b = t + c, so with x = b (1 - cos v)/2 the Dirichlet
//! energy of the lower half plane is E_f = -(1/2pi) int int phi_x phi_x ln|x - x'| =
//! (pi/4) sum_n n phi_n^2, with phi_n the sine coefficients of phi(v) on (0, pi) (from
//! ln|cos v - cos v'| = -ln 2 - 2 sum cos(nv) cos(nv')/n). phi is known everywhere on (0, b):
//!
//! - on the wake 0 < x < t, phi = phi~(x) = int_0^x g1 (\[P\] eq. (4));
//! - on the wetted part, model.md 2.4 evaluated with Glauert's integral: the stream-function term
//!   is sum_n (c / 2n) C_n\[W\] sin(n theta) in the local variable s = c (1 - cos theta)/2, and the
//!   wake term -(R/pi) int_0^t phi~(xi) dxi / (sqrt((t-xi)(b-xi)) (xi - x)) is split into its
//!   constant part phi~(t), integrated in closed form, plus a smooth remainder by Gauss-Legendre
//!   in w = sqrt(t - xi).
//!
//! This is computed independently of the power balance, so the energy residual of a run is a
//! real check of the pressure, the jet flux and the time stepping.

use super::modal::ModalValues;
use super::quadrature::{gauss_legendre, gauss_legendre_into};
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
    /// 256 and 64: within 5e-8 of E_f (relative) against 16384 and 384 at the end of the
    /// paper's runs, elastic and rigid (examples/energy_accuracy.rs; 512 points: 9e-8 and 6e-9,
    /// at twice the cost, 3 % of an elastic run); the energy residual needs ~1e-5.
    fn default() -> Self {
        Self {
            points: 256,
            wake_points: DEFAULT_WAKE_POINTS,
        }
    }
}

/// The wake term of the wetted potential, prepared once per evaluation: the Gauss-Legendre
/// nodes w_j in w = sqrt(t - xi) do not depend on the point s, so phi~(t - w_j^2) and
/// sqrt(c + w_j^2) are taken once and each point costs one division per node.
struct WakeTerm {
    /// phi~(t).
    pa: f64,
    /// w_j^2.
    w2: Vec<f64>,
    /// weight_j (sqrt(t)/2) 2 (phi~(t - w_j^2) - phi~(t)) / sqrt(c + w_j^2).
    amp: Vec<f64>,
}

impl WakeTerm {
    /// For the rear point at x = `rear` (the wake's end) and the wetted width `width`, with the
    /// wake potential phi~ as `phi`.
    fn new(rear: f64, width: f64, phi: &dyn Fn(f64) -> f64, gl: (&[f64], &[f64])) -> Self {
        let (t, c) = (rear, width);
        let pa = phi(t);
        let half = 0.5 * t.sqrt();
        let mut w2 = Vec::with_capacity(gl.0.len());
        let mut amp = Vec::with_capacity(gl.0.len());
        for (x, w) in gl.0.iter().zip(gl.1) {
            let ww = half * (x + 1.0);
            let xi = t - ww * ww;
            w2.push(ww * ww);
            amp.push(w * half * 2.0 * (phi(xi) - pa) / (c + ww * ww).sqrt());
        }
        Self { pa, w2, amp }
    }
}

/// Potential on the wetted part at local coordinate s in (0, c) from its rear end, the wake
/// ending there at x = t (t + d behind a moving rear point, c the width); `cw[n-1]` = C_n[W].
fn wetted_potential(s: f64, t: f64, c: f64, cw: &[f64], wt: &WakeTerm) -> f64 {
    let theta = (1.0 - 2.0 * s / c).clamp(-1.0, 1.0).acos();
    // sum_n (c / 2n) C_n[W] sin(n theta), sin(n theta) by the recurrence.
    let (s1, c1) = theta.sin_cos();
    let (mut prev, mut cur) = (0.0, s1);
    let mut phi = 0.0;
    for (i, cn) in cw.iter().enumerate() {
        phi += c / (2.0 * (i + 1) as f64) * cn * cur;
        let next = 2.0 * c1 * cur - prev;
        prev = cur;
        cur = next;
    }
    if t > 0.0 {
        let r = (s * (c - s)).sqrt();
        // Constant part: (2/pi) phi~(t) arctan( sqrt(t (c-s)) / sqrt(s (t+c)) ).
        phi += 2.0 / PI * wt.pa * ((t * (c - s)).sqrt() / (s * (t + c)).sqrt()).atan();
        // Remainder: -(R/pi) int_0^sqrt(t) 2 (phi~(t-w^2) - phi~(t)) / (sqrt(c+w^2) (-(w^2+s))) dw.
        let acc: f64 = wt
            .w2
            .iter()
            .zip(&wt.amp)
            .map(|(w2, a)| a / (-(w2 + s)))
            .sum();
        phi -= r / PI * acc;
    }
    phi
}

/// E_f at time t for wetted length c, with `vals` holding the spectral entries at c and the
/// Points of the default wake rule ([`EnergyResolution::default`]).
const DEFAULT_WAKE_POINTS: usize = 64;

/// The Gauss-Legendre rule of the wake remainder into `scratch` (its Newton iterations cost as
/// much as the rest of an end-of-run energy budget): the default resolution's is built once,
/// without allocating, and borrowed.
fn wake_rule(n: usize, scratch: &mut (Vec<f64>, Vec<f64>)) -> (&[f64], &[f64]) {
    type Rule = ([f64; DEFAULT_WAKE_POINTS], [f64; DEFAULT_WAKE_POINTS]);
    static DEFAULT: std::sync::OnceLock<Rule> = std::sync::OnceLock::new();
    if n == DEFAULT_WAKE_POINTS {
        let r = DEFAULT.get_or_init(|| {
            let mut r = ([0.0; DEFAULT_WAKE_POINTS], [0.0; DEFAULT_WAKE_POINTS]);
            gauss_legendre_into(&mut r.0, &mut r.1);
            r
        });
        return (&r.0, &r.1);
    }
    *scratch = gauss_legendre(n);
    (&scratch.0, &scratch.1)
}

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
    let table = wake.potential_table();
    let phi = |x: f64| wake.potential_from(&table, x);
    energy_of(&cw, (t, c), &phi, res)
}

/// E_f from the wetted part's C_n\[W\] (`cw`), its rear end at x = `rear` with the wetted
/// width (the patch (rear, rear + width)), and the wake potential phi~ on (0, rear): the one
/// computation of both rear-point laws (the trailing edge's rear = t, width = c; the
/// Brillouin-Villat law's t + d and c - d, `crate::separation::energy`).
pub fn energy_of(
    cw: &[f64],
    (rear, width): (f64, f64),
    phi: &dyn Fn(f64) -> f64,
    res: EnergyResolution,
) -> f64 {
    let (t, c) = (rear, width);
    let mut scratch = (Vec::new(), Vec::new());
    let gl = wake_rule(res.wake_points, &mut scratch);
    let wt = WakeTerm::new(t, c, phi, gl);
    let b = t + c;
    let m = res.points;
    let phi: Vec<f64> = (0..m)
        .map(|i| {
            let v = PI * (i as f64 + 0.5) / m as f64;
            let x = 0.5 * b * (1.0 - v.cos());
            if x < t {
                phi(x)
            } else {
                wetted_potential(x - t, t, c, cw, &wt)
            }
        })
        .collect();
    // Sine coefficients by the midpoint rule, phi_n = (2/m) sum phi(v_i) sin(n v_i), n < m/2:
    // for each n the recurrence sin(n v_{i+1}) = 2 cos(n dv) sin(n v_i) - sin(n v_{i-1}) runs
    // over i; four n at a time, so that the chains interleave.
    let nmax = m / 2;
    let dv = PI / m as f64;
    let mut e = 0.0;
    let mut n0 = 1;
    while n0 <= nmax {
        let lanes = (nmax + 1 - n0).min(4);
        let mut two_cos = [0.0; 4];
        let mut prev = [0.0; 4];
        let mut cur = [0.0; 4];
        let mut acc = [0.0; 4];
        for l in 0..lanes {
            let n = (n0 + l) as f64;
            two_cos[l] = 2.0 * (n * dv).cos();
            // sin(n v_{-1}) and sin(n v_0), v_i = (i + 1/2) dv.
            prev[l] = (-0.5 * n * dv).sin();
            cur[l] = (0.5 * n * dv).sin();
        }
        for p in &phi {
            #[allow(clippy::needless_range_loop)] // four recurrences advanced in lockstep
            for l in 0..4 {
                acc[l] += p * cur[l];
                let next = two_cos[l] * cur[l] - prev[l];
                prev[l] = cur[l];
                cur[l] = next;
            }
        }
        for (l, a) in acc.iter().enumerate().take(lanes) {
            let pn = 2.0 * a / m as f64;
            e += (n0 + l) as f64 * pn * pn;
        }
        n0 += 4;
    }
    PI / 4.0 * e
}
