use super::*;

// The antiderivatives K1..K6 are checked against their integrands in tests/props.rs.

#[test]
fn ln_fast_matches_ln() {
    // Relative error within a few ulp over the range the kernels see (sqrt(c) .. ~10) and
    // far beyond; exactly 0 at 1.
    assert!(ln_fast(1.0).abs() <= 0.0, "ln_fast(1) = {}", ln_fast(1.0));
    let mut x = 1e-12;
    while x < 1e12 {
        let (a, b) = (ln_fast(x), x.ln());
        let tol = 4.0 * f64::EPSILON * b.abs().max(1e-300) + 1e-300;
        assert!((a - b).abs() <= tol.max(2e-16), "x = {x}: {a} vs {b}");
        x *= 1.0137;
    }
}

#[test]
fn sums_by_parts_match_direct_sums() {
    // The by-parts sums equal the cell-by-cell differences to round-off (relative 1e-12 of
    // the largest term, g ~ 1 on ~400 uneven cells), also after truncation.
    let mut w = Wake::default();
    let mut x = 0.0;
    for i in 0..400 {
        x += 1e-4 * (1.0 + (i as f64 * 0.37).sin().abs() * 20.0);
        w.push(
            x,
            (i as f64 * 0.01).cos() - 2.0,
            0.3 * (i as f64 * 0.02).sin(),
        );
    }
    for cut in [400usize, 237, 1] {
        w.truncate(cut);
        for (t, c) in [
            (w.end() + 1e-3, 0.5),
            (w.end() + 1e-6, 1.05),
            (w.end() + 0.1, 1e-3),
        ] {
            let (a, b) = (w.sums(t, c), w.sums_direct(t, c));
            let pairs = a.values().into_iter().zip(b.values());
            for (p, q) in pairs {
                assert!(
                    (p - q).abs() <= 1e-12 * (1.0 + q.abs()),
                    "{cut} {t} {c}: {p} vs {q}"
                );
            }
            for k in 0..6 {
                assert!((a.open[k] - b.open[k]).abs() <= 1e-13 * (1.0 + b.open[k].abs()));
            }
        }
    }
    // Continue after truncation.
    w.push(w.end() + 2e-3, 0.7, -0.2);
    let t = w.end() + 1e-3;
    assert!((w.sums(t, 0.4).q - w.sums_direct(t, 0.4).q).abs() < 1e-12);
}

#[test]
fn potential_is_running_integral() {
    // The first cell is constant (g1 = 2 on [0, 0.1]), the second linear from 2 to -1 (slope
    // -15): phi~(0.2) = 0.2 + 0.1 * 2 - 15 * 0.1^2 / 2, phi~(0.3) = 0.2 + 0.2 * (2 - 1) / 2.
    let mut w = Wake::default();
    w.push(0.1, 2.0, 0.0);
    w.push(0.3, -1.0, 0.0);
    assert!((w.potential(0.05) - 0.1).abs() < 1e-15);
    assert!((w.potential(0.2) - 0.325).abs() < 1e-15);
    assert!((w.potential(0.3) - 0.3).abs() < 1e-15);
}

/// A wake like the solver's: n cells of growing width ending at t_end, g1 and g2 smooth with a
/// steep start (the self-similar start has g ~ const, the end steepens).
fn solver_like_wake(n: usize, t_end: f64) -> Wake {
    let mut w = Wake::with_capacity(n);
    for i in 1..=n {
        let s = i as f64 / n as f64;
        let x = t_end * s.powf(1.3);
        w.push(
            x,
            -1.2 + 0.8 * s * s + 0.05 * (9.0 * s).sin(),
            0.4 * s - 0.3 * s.powi(3),
        );
    }
    w
}

#[test]
fn far_field_sums_match_exact_sums() {
    // The multipole sums agree with the exact O(n) sums to 1e-11 of the sums' scale (the bound
    // in far.rs is ~5e-13 of each block's scale; the scale here is sum |dg| |K| ~ the largest
    // K times the total variation of g), over wakes of 20..5000 cells, t just after the end
    // and far beyond it, and wetted lengths from 1e-3 to 2.
    for n in [20usize, 100, 700, 5000] {
        let w = solver_like_wake(n, 0.5);
        let h = 0.5 / n as f64;
        for dt in [1e-9, 0.3 * h, 3.0 * h, 0.2] {
            for c in [1e-3, 0.3, 0.9, 2.0] {
                let t = w.end() + dt;
                let (a, b) = (w.sums(t, c), w.sums_exact(t, c));
                let k = kernels(t, c);
                let scale = 4.0 * k.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                let pairs = a.values().into_iter().zip(b.values());
                for (i, (p, q)) in pairs.enumerate() {
                    assert!(
                        (p - q).abs() <= 1e-11 * scale,
                        "n {n} dt {dt} c {c} sum {i}: {p} vs {q} ({:e})",
                        (p - q) / scale
                    );
                }
                // The open-cell weights are computed by the same code on both paths.
                for (x, y) in a.open.iter().zip(&b.open) {
                    assert!(x.to_bits() == y.to_bits(), "{x} vs {y}");
                }
            }
        }
    }
}

#[test]
fn far_field_survives_truncation() {
    // Blocks beyond a truncation are dropped and rebuilt from the new cells.
    let mut w = solver_like_wake(700, 0.5);
    w.truncate(333);
    for i in 0..400 {
        w.push(w.end() + 4e-4, 0.3 + 1e-3 * i as f64, -0.1);
    }
    let t = w.end() + 1e-4;
    let (a, b) = (w.sums(t, 0.8), w.sums_exact(t, 0.8));
    assert!(
        (a.q - b.q).abs() < 1e-11 && (a.e - b.e).abs() < 1e-11,
        "{a:?} {b:?}"
    );
}

/// The integrands k_j = dK_j/du at u > 0 (module docs of `antiderivatives`).
fn integrands(u: f64, d: f64) -> [f64; 6] {
    let (su, sd) = (u.sqrt(), (u + d).sqrt());
    let k2 = su / sd;
    let k4 = k2 / (sd * sd);
    [sd / su, k2, su * sd, k4, u * k4, u * k2]
}

/// The five wake integrals of g1, g2 over (0, t) by Gauss-Legendre in w, u = t - xi = t w^2
/// (smooth integrands), 8 panels of 24 points: the reference for smooth g.
fn sums_by_quadrature(
    g1: impl Fn(f64) -> f64,
    g2: impl Fn(f64) -> f64,
    t: f64,
    c: f64,
) -> [f64; 5] {
    let (x, wq) = crate::fluid::quadrature::gauss_legendre(24);
    let mut s = [0.0; 5];
    let panels = 8;
    for p in 0..panels {
        for (xq, wq) in x.iter().zip(&wq) {
            let w = (p as f64 + 0.5 * (1.0 + xq)) / panels as f64;
            let jac = 0.5 / panels as f64 * wq * 2.0 * t * w;
            let u = t * w * w;
            let k = integrands(u, c);
            let (a, b) = (g1(t - u), g2(t - u));
            s[0] += jac * a * k[0];
            s[1] += jac * (a * k[2] + b * k[0]);
            s[2] += jac * (a * k[5] + b * k[1]);
            s[3] += jac * a * k[1];
            s[4] += jac * (a * k[4] + b * k[3]);
        }
    }
    s
}

#[test]
fn open_weights_match_a_fine_quadrature() {
    // B_j = int_0^delta ((delta - u)/delta) k_j du against 64 panels of 16 points in v
    // (u = delta v^2), on both sides of the 8- and 16-point thresholds and of the closed form
    // (delta >= d): relative 1e-13.
    let (x, wq) = crate::fluid::quadrature::gauss_legendre(16);
    for d in [1e-4, 0.3, 1.1] {
        for r in [1e-10, 1e-4, 0.0199, 0.0201, 0.5, 0.999, 1.0, 3.0, 40.0] {
            let delta = r * d;
            let mut refw = [0.0; 6];
            for p in 0..64 {
                for (xq, w) in x.iter().zip(&wq) {
                    let v = (p as f64 + 0.5 * (1.0 + xq)) / 64.0;
                    let weight = 0.5 / 64.0 * w * 2.0 * delta * v * (1.0 - v * v);
                    for (b, k) in refw.iter_mut().zip(integrands(delta * v * v, d)) {
                        *b += weight * k;
                    }
                }
            }
            let b = open_weights(delta, d);
            for j in 0..6 {
                assert!(
                    (b[j] - refw[j]).abs() <= 1e-13 * refw[j].abs(),
                    "d {d} delta/d {r} B{}: {} vs {}",
                    j + 1,
                    b[j],
                    refw[j]
                );
            }
        }
    }
}

#[test]
fn second_kernels_integrate_the_first() {
    // KK(b) - KK(a) = int_a^b K du (Gauss-Legendre, 64 points on a smooth K away from 0).
    let (x, wq) = crate::fluid::quadrature::gauss_legendre(64);
    for d in [1e-3, 0.4, 1.1] {
        for (a, b) in [(0.01, 0.02), (0.1, 0.9), (1.0, 3.0)] {
            let mut i = [0.0; 6];
            for (xq, w) in x.iter().zip(&wq) {
                let u = a + 0.5 * (b - a) * (1.0 + xq);
                for (i, k) in i.iter_mut().zip(kernels(u, d)) {
                    *i += 0.5 * (b - a) * w * k;
                }
            }
            let (kb, ka) = (second_kernels(b, d), second_kernels(a, d));
            let (fb, fa) = (second_kernels_fast(b, d), second_kernels_fast(a, d));
            for j in 0..6 {
                let scale = i[j].abs().max(ka[j].abs()).max(1e-300);
                assert!(
                    (kb[j] - ka[j] - i[j]).abs() <= 1e-12 * scale,
                    "KK{} d {d}",
                    j + 1
                );
                assert!(
                    (fb[j] - fa[j] - i[j]).abs() <= 1e-12 * scale,
                    "fast KK{} d {d}",
                    j + 1
                );
            }
        }
    }
}

#[test]
fn linear_wake_is_exact_for_linear_g_and_second_order_otherwise() {
    // The self-similar form g1 = const, g2 linear from g2(0) = 0 (model.md 2.10; the first cell
    // has g1 constant, so a g1 with a slope there is not representable exactly): the sums are
    // exact to round-off, by the far-field, exact and cell-by-cell paths, for wakes of 50 and
    // 3000 uneven cells (relative 1e-11: the reference quadrature's own accuracy is ~1e-14).
    for n in [50usize, 3000] {
        let mut w = Wake::with_capacity(n);
        let mut x = 0.0;
        for i in 0..n {
            x += 0.4 / n as f64 * (1.0 + 0.5 * (i as f64 * 0.7).sin());
            w.push(x, -2.0, 0.7 * x);
        }
        for (dt, c) in [(1e-3, 0.5), (1e-7, 0.9), (0.05, 0.01)] {
            let t = w.end() + dt;
            let q = sums_by_quadrature(|_| -2.0, |x| 0.7 * x, t, c);
            for mut s in [w.sums(t, c), w.sums_exact(t, c), w.sums_direct(t, c)] {
                s.close_open_cell(-2.0, 0.7 * t);
                for (p, r) in s.values().into_iter().zip(q) {
                    assert!(
                        (p - r).abs() <= 1e-11 * (1.0 + r.abs()),
                        "n {n} dt {dt} c {c}: {p} vs {r}"
                    );
                }
            }
        }
    }
    // Smooth g: the error falls like h^2 (ratio ~4 per halving; > 3.5 asserted).
    let g1 = |x: f64| -2.0 + (3.0 * x).sin();
    let g2 = |x: f64| 0.7 * x + x * x;
    let (t, c) = (0.5, 0.6);
    let err = |n: usize| {
        let mut w = Wake::default();
        w.push(0.5 / n as f64, g1(0.0), g2(0.5 / n as f64));
        for i in 2..=n {
            let x = 0.5 * i as f64 / n as f64;
            w.push(x, g1(x), g2(x));
        }
        let q = sums_by_quadrature(g1, g2, t, c);
        let s = w.sums(t, c);
        s.values()
            .iter()
            .zip(q)
            .map(|(p, r)| (p - r).abs())
            .fold(0.0f64, f64::max)
    };
    let (e1, e2) = (err(200), err(400));
    assert!(e1 / e2 > 3.5 && e1 < 1e-4, "errors {e1:e}, {e2:e}");
}
