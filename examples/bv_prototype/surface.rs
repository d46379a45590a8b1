//! The free surface behind the rear point (model-bv.md BV7), by quadrature: a diagnostic of the
//! prototype for BV12 item 7 (gap = zeta - eta > 0 under the dry plate, ~ (d - s)^(5/2)).
//!
//! F = Phi_x - i Phi_y is analytic in y < 0 and O(1/z^2) at infinity; with the branch
//! sqrt((z - a)(z - b)) ~ z, the function 𝓕 = F sqrt((z - a)(z - b)) has, on y = 0^-,
//!
//! - Re 𝓕 = -sqrt((a - x)(b - x)) Phi_x on the wake 0 < x < a (Phi_x from (12') on the panels),
//! - Re 𝓕 = -sqrt((x - a)(b - x)) zeta(x - t) on the wetted patch a < x < b,
//! - Re 𝓕 = 0 elsewhere (Phi = 0 on the undisturbed surface),
//!
//! so Im 𝓕(x) = (1/pi) PV int Re 𝓕(xi)/(xi - x) dxi, and on the wake eta = Phi_y =
//! Im 𝓕 / sqrt((a - x)(b - x)).
//!
//! Quadrature: on the wake in w = sqrt(a - xi) (smooth across the square root at a), Phi_x
//! continuous piecewise linear through the panels' middles, segment by segment, with the
//! integrand's value at the point subtracted (its logarithm in closed form); on the patch in
//! phi, xi = a + l sin^2 phi, on intervals graded geometrically towards phi = 0.

use plate_impact::fluid::quadrature::gauss_legendre;
use plate_impact::plate::Modes;
use plate_impact::separation::panels::PanelWake;
use std::f64::consts::PI;

/// The state the surface is computed at: time, rear point and spray root, the plate's modal
/// amplitudes, the frozen wake and the open panel [wake end, a] (g1, g2, beta).
pub struct Surface<'a> {
    pub t: f64,
    pub d: f64,
    pub c: f64,
    pub a: &'a [f64],
    pub modes: &'a Modes,
    pub wake: &'a PanelWake,
    pub open: (f64, f64, f64),
}

/// A panel in w = sqrt(a - xi): w from w_hi (its front end) to w_lo (its rear end), where
/// Phi_x = (alpha + beta w^2) g1 + g2.
struct Panel {
    w_front: f64,
    w_rear: f64,
    alpha: f64,
    beta: f64,
    g1: f64,
    g2: f64,
}

impl Surface<'_> {
    fn zeta(&self, s: f64) -> f64 {
        (0..self.a.len())
            .map(|k| self.a[k] * self.modes.eval(k, s)[0])
            .sum()
    }

    fn panels(&self) -> Vec<Panel> {
        let (t, a) = (self.t, self.t + self.d);
        let wk = self.wake;
        let beta = wk.beta();
        let mut out = Vec::with_capacity(wk.len() + 1);
        let (mut xi_prev, mut t_prev) = (0.0, 0.0);
        for (j, &bj) in beta.iter().enumerate() {
            out.push(Panel {
                w_front: (a - wk.xi[j]).max(0.0).sqrt(),
                w_rear: (a - xi_prev).sqrt(),
                alpha: t - t_prev - (a - xi_prev) * bj,
                beta: bj,
                g1: wk.g1[j],
                g2: wk.g2[j],
            });
            (xi_prev, t_prev) = (wk.xi[j], wk.t[j]);
        }
        let (g1, g2, beta) = self.open;
        out.push(Panel {
            w_front: 0.0,
            w_rear: (a - xi_prev).max(0.0).sqrt(),
            alpha: 0.0,
            beta,
            g1,
            g2,
        });
        out
    }

    /// Phi_x on the wake as a continuous piecewise-linear function of xi: nodes (xi, Phi_x) at
    /// xi = 0, at every panel's middle (its value there) and at xi = a (the open panel's g2).
    /// The panels' own Phi_x jumps between panels, which would put logarithmic spikes into eta
    /// at every panel end; the nodes keep it to second order in the step.
    fn nodes(&self) -> Vec<(f64, f64)> {
        let a = self.t + self.d;
        let panels = self.panels();
        let at = |p: &Panel, w: f64| (p.alpha + p.beta * w * w) * p.g1 + p.g2;
        let mut out = Vec::with_capacity(panels.len() + 2);
        let first = &panels[0];
        out.push((0.0, at(first, first.w_rear)));
        for p in &panels {
            let xi_mid = a - 0.5 * (p.w_front * p.w_front + p.w_rear * p.w_rear);
            out.push((xi_mid, at(p, (a - xi_mid).max(0.0).sqrt())));
        }
        out.push((a, panels.last().map_or(0.0, |p| p.g2)));
        out
    }

    /// eta at x in (0, a).
    pub fn eta(&self, x: f64) -> f64 {
        let (a, b) = (self.t + self.d, self.t + self.c);
        let l = b - a;
        let (gx, gw) = gauss_legendre(12);
        let wx = (a - x).sqrt();
        // Wake: int W/(xi - x) dxi, W = -sqrt((a - xi)(b - xi)) Phi_x; in w = sqrt(a - xi),
        // dxi = -2 w dw and xi - x = (wx - w)(wx + w): int h(w)/(wx - w) dw over (0, sqrt a) with
        // h = -2 w^2 sqrt(l + w^2) Phi_x/(wx + w), continuous. h(wx) is subtracted on every
        // segment and its integral, h(wx) [ln wx - ln |wx - sqrt a|], added in closed form.
        let nodes = self.nodes();
        let h = |w: f64, (x0, f0): (f64, f64), (x1, f1): (f64, f64)| {
            let xi = a - w * w;
            let phi_x = f0 + (f1 - f0) * (xi - x0) / (x1 - x0);
            -2.0 * w * w * (l + w * w).sqrt() * phi_x / (wx + w)
        };
        let k = nodes.partition_point(|n| n.0 < x).clamp(1, nodes.len() - 1);
        let hx = h(wx, nodes[k - 1], nodes[k]);
        let mut wake = hx * (wx.ln() - (wx - a.sqrt()).abs().ln());
        for seg in nodes.windows(2) {
            let (lo, hi) = ((a - seg[1].0).max(0.0).sqrt(), (a - seg[0].0).sqrt());
            if hi <= lo {
                continue;
            }
            let (m, r) = (0.5 * (hi + lo), 0.5 * (hi - lo));
            for (z, wt) in gx.iter().zip(&gw) {
                let w = m + r * z;
                wake += wt * r * (h(w, seg[0], seg[1]) - hx) / (wx - w);
            }
        }
        // Patch: xi = a + l sin^2 phi, so sqrt((xi - a)(b - xi)) dxi = 2 l^2 sin^2 cos^2 dphi and
        // xi - x = l sin^2 phi + (a - x); the integrand varies on the scale sqrt((a - x)/l)
        // near phi = 0, where the intervals are graded.
        let delta = a - x;
        let f = |phi: f64| {
            let (sn, cs) = phi.sin_cos();
            let s = self.d + l * sn * sn;
            -2.0 * l * l * sn * sn * cs * cs * self.zeta(s) / (l * sn * sn + delta)
        };
        let mut edges = vec![0.0];
        let mut e = 1e-3 * (delta / l).sqrt();
        while e < 0.5 * PI {
            edges.push(e);
            e *= 2.0;
        }
        edges.push(0.5 * PI);
        let mut patch = 0.0;
        for ab in edges.windows(2) {
            let (m, r) = (0.5 * (ab[1] + ab[0]), 0.5 * (ab[1] - ab[0]));
            patch += gx
                .iter()
                .zip(&gw)
                .map(|(z, wt)| wt * r * f(m + r * z))
                .sum::<f64>();
        }
        (wake + patch) / PI / ((a - x) * (b - x)).sqrt()
    }

    /// gap = zeta(s) - eta(t + s) under the dry plate, 0 < s < d.
    pub fn gap(&self, s: f64) -> f64 {
        self.zeta(s) - self.eta(self.t + s)
    }
}
