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
    let mut w = Wake::default();
    w.push(0.1, 2.0, 0.0);
    w.push(0.3, -1.0, 0.0);
    assert!((w.potential(0.05) - 0.1).abs() < 1e-15);
    assert!((w.potential(0.2) - (0.2 - 0.1)).abs() < 1e-15);
    assert!((w.potential(0.3) - (0.2 - 0.2)).abs() < 1e-15);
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
