use super::*;
use crate::fluid::wake::Wake;

/// A wake whose rear point stayed at the trailing edge: xi_j = t_j, g1 constant and g2 = 0,
/// which the base's piecewise-linear cells (whose first cell has g2 linear from g2(0) = 0)
/// and the panels' piecewise-constant ones both represent exactly.
fn attached(n: usize) -> (PanelWake, Wake) {
    let (mut p, mut w) = (PanelWake::default(), Wake::default());
    for j in 1..=n {
        let t = 0.013 * j as f64 + 1e-4 * (j * j) as f64; // up to 0.68
        p.push(t, t, -1.3, 0.0);
        w.push(t, -1.3, 0.0);
    }
    (p, w)
}

#[test]
fn attached_wake_reproduces_the_base_sums() {
    // d = 0: beta = 1 and alpha = 0 exactly, the same kernels in the same order; a
    // relative 1e-14 leaves room for a reordered base sum (issue 9's by-parts sums).
    // The base's sums include the open cell's share of the last node (its open cell is
    // linear from it): closed at the frozen value (-1.3, 0) they are the frozen integrals
    // plus -1.3 (K(delta) - K(0)), which is taken off again.
    let (p, w) = attached(40);
    let (t, c) = (0.71, 0.47);
    let (s, mut b) = (p.sums(t, t, c), w.sums(t, c));
    let open = s.open;
    b.close_open_cell(-1.3, 0.0);
    let (kd, k00) = (
        crate::fluid::wake::kernels(t - w.end(), c),
        crate::fluid::wake::kernels(0.0, c),
    );
    let share = |j: usize| -1.3 * (kd[j] - k00[j]);
    b.kutta -= share(0);
    b.wagner10 -= share(2);
    b.wagner11 -= share(5);
    b.q -= share(1);
    b.e -= share(4);
    let pairs = [
        (s.kutta, b.kutta),
        (s.wagner10, b.wagner10),
        (s.wagner11, b.wagner11),
        (s.q, b.q),
        (s.e, b.e),
    ];
    for (i, (x, y)) in pairs.iter().enumerate() {
        assert!((x - y).abs() <= 1e-14 * y.abs(), "sum {i}: {x} vs {y}");
    }
    // The panels' open-cell weights are the constant cell's K(delta) - K(0) (with `ln_fast`,
    // within 4 ulp of f64::ln; differences of O(1) antiderivatives, so absolute round-off:
    // 1e-15 allowed).
    let k = crate::fluid::wake::kernels(t - w.end(), c);
    let k0 = crate::fluid::wake::kernels(0.0, c);
    for j in 0..6 {
        let (x, y) = (open[j + 1], k[j] - k0[j]);
        assert!(
            (x - y).abs() <= 1e-14 * y.abs() + 1e-15,
            "open {j}: {x} vs {y}"
        );
    }
    assert!((s.open_beta - 1.0).abs() < 1e-15);
}

/// The sums equal direct quadrature of (12') over a wake whose rear point moved at
/// varying speed: each panel by Gauss-Legendre in sqrt(u - u_j) (smooth), 24 points.
#[test]
fn moving_rear_point_sums_equal_quadrature() {
    use crate::fluid::quadrature::gauss_legendre;
    let mut p = PanelWake::default();
    let (mut xi, mut tt) = (0.0, 0.0);
    for j in 0..30 {
        tt += 0.01;
        xi += 0.01 * (1.0 + 0.8 * (0.3 * j as f64).sin()); // 1 + d_dot in (0.2, 1.8)
        p.push(xi, tt, (0.5 * xi).cos(), 0.2 - xi * xi);
    }
    let (t, d, c) = (tt + 0.004, xi - tt + 0.003, 0.9);
    let (a, l) = (t + d, c - d);
    let s = p.sums(t, a, l);
    let (x, w) = gauss_legendre(24);
    let mut q = [0.0; 6];
    let (mut x0, mut t0) = (0.0, 0.0);
    for j in 0..p.len() {
        let (x1, t1) = (p.xi[j], p.t[j]);
        // u from a - x1 to a - x0; substitute u = u1 + v^2.
        let (u1, u0) = (a - x1, a - x0);
        let vmax = (u0 - u1).sqrt();
        for (xq, wq) in x.iter().zip(&w) {
            let v = 0.5 * vmax * (xq + 1.0);
            let u = u1 + v * v;
            let dxi = 0.5 * vmax * wq * 2.0 * v;
            let tau = t0 + (a - u - x0) * (t1 - t0) / (x1 - x0);
            let phix = (t - tau) * p.g1[j] + p.g2[j];
            let (wa, wb) = (((u + l) / u).sqrt(), (u / (u + l)).sqrt());
            let (wc, w0) = (u.sqrt() * (u + l).powf(-1.5), 1.0 / (u * (u + l)).sqrt());
            let g1 = p.g1[j];
            for (qi, f) in
                q.iter_mut()
                    .zip([wa * g1, wa * phix, wb * phix, wb * g1, wc * phix, w0 * phix])
            {
                *qi += f * dxi;
            }
        }
        (x0, t0) = (x1, t1);
    }
    let got = [s.kutta, s.wagner10, s.wagner11, s.q, s.e, s.s0];
    for i in 0..6 {
        // Quadrature of a smooth integrand on 30 panels: round-off ~1e-14.
        assert!(
            (got[i] - q[i]).abs() < 1e-12 * q[i].abs().max(1.0),
            "{i}: {} vs {}",
            got[i],
            q[i]
        );
    }
    assert!((s.open_beta - 0.004 / (a - xi)).abs() < 1e-15);
}

#[test]
fn potential_is_running_integral_in_xi() {
    let mut p = PanelWake::default();
    p.push(0.1, 0.05, 2.0, 0.0);
    p.push(0.3, 0.1, -1.0, 0.0);
    let tab = p.potential_table();
    assert!((p.potential_from(&tab, 0.05, 0.0) - 0.1).abs() < 1e-15);
    assert!((p.potential_from(&tab, 0.2, 0.0) - 0.1).abs() < 1e-15);
    assert!((p.potential_from(&tab, 0.4, 3.0) - 0.3).abs() < 1e-15);
}

/// The far field stays consistent when the solver drops panels (a rejected step, a restart):
/// after a truncation inside a leaf and new panels, the sums equal the exact ones. The bound of
/// src/separation/far.rs is 1.4e-13 of each block's scale; the scale here (sum |c| max|K| over
/// 400 panels of |g| <= 2) is O(1), and 1e-12 leaves room for the exact sum's round-off.
#[test]
fn far_field_survives_truncation() {
    fn lay(p: &mut PanelWake, n: usize, phase: f64) {
        let (mut xi, mut tt) = p.end();
        for j in 0..n {
            tt += 1e-3;
            xi += 1e-3 * (1.0 + 0.9 * (0.05 * j as f64 + phase).sin());
            p.push(xi, tt, (3.0 * xi).cos() + phase, 0.3 - xi);
        }
    }
    let mut p = PanelWake::default();
    lay(&mut p, 300, 0.0);
    p.truncate(77);
    lay(&mut p, 330, 1.0);
    let (xe, te) = p.end();
    for (dt, speed, l) in [(1e-4, 1.0, 0.4), (1e-6, 5.0, 0.05), (1e-3, 0.3, 1.2)] {
        let (t, a) = (te + dt, xe + speed * dt);
        let (f, e) = (p.sums(t, a, l), p.sums_exact(t, a, l));
        for (x, y) in [
            (f.kutta, e.kutta),
            (f.wagner10, e.wagner10),
            (f.wagner11, e.wagner11),
            (f.q, e.q),
            (f.e, e.e),
            (f.s0, e.s0),
        ] {
            assert!((x - y).abs() <= 1e-12 * (1.0 + y.abs()), "{x} vs {y}");
        }
    }
}
