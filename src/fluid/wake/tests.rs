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
            let pairs = [
                (a.kutta, b.kutta),
                (a.wagner10, b.wagner10),
                (a.wagner11, b.wagner11),
                (a.q, b.q),
                (a.e, b.e),
            ];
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
