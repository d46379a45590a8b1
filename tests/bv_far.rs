//! The moving wake's far-field sums (`MovingWake::sums`: the one block tree of
//! src/fluid/wake/far.rs, evaluated at the rear point a = t + d and the width l = c - d) against
//! the exact O(n) sums (`MovingWake::sums_exact`) on the wakes the variant actually lays: the
//! node positions (t_j, xi_j = t_j + d_j) of the library's own Brillouin-Villat runs of the
//! rigid and the elastic paper case at the default tolerance, and at a fixed step of 2e-5
//! (~20 000 nodes, a deep block tree), whose spacing varies with the rear point's speed as the
//! trailing edge's never does. The solver keeps no node values, so g1, g3 at each node are the
//! base run's (same case, trailing edge) at the node's time: the real magnitudes and variation.
//! The bound in far.rs is ~5e-12 of each block's scale; the test's scale, 4 max|K(a, l)|
//! (max|g1| (a + l) + max|g3|), bounds every block's, and 1e-11 of it leaves room for the exact
//! sum's own round-off over 1e4 terms.

use plate_impact::fluid::wake::kernels;
use plate_impact::fluid::wake::moving::MovingWake;
use plate_impact::{simulate, solve, Case, Model, Numerics, Record, Separation};

fn numerics(dt: Option<f64>) -> Numerics {
    Numerics {
        dt,
        ..Numerics::default()
    }
}

/// The variant's nodes for the paper case with `modes`, with the base run's g1, g2.
fn bv_wake(modes: usize, dt: Option<f64>) -> (MovingWake, f64) {
    let num = numerics(dt);
    let bv = Case {
        modes,
        separation: Separation::BrillouinVillat,
        ..Case::paper()
    };
    let s = simulate(&bv, &num, Record::Full).expect("valid case");
    let h = s.history.expect("full record");
    let base_case = Case {
        modes,
        ..Case::paper()
    };
    let model = Model::new(modes, &num).expect("valid model");
    let base = solve(base_case.groups(), &model, &num, Record::Full);
    let bw = base.wake.expect("the base run keeps its wake");
    let mut w = MovingWake::default();
    for i in 1..h.t.len() {
        let (t, xi) = (h.t[i], h.t[i] + h.d[i]);
        let (xi0, t0) = w.end();
        if h.wake_len[i] <= h.wake_len[i - 1] || xi <= xi0 || t <= t0 {
            continue;
        }
        let k = bw.xi.partition_point(|x| *x < t).min(bw.len() - 1);
        w.push(t, h.d[i], bw.g1[k], bw.g2[k]);
    }
    (
        w,
        h.c.last().copied().expect("history") - h.d.last().copied().unwrap_or(0.0),
    )
}

fn check(w: &MovingWake, l_end: f64) {
    assert!(w.len() > 100, "{} nodes", w.len());
    let (xi_end, t_end) = w.end();
    let gmax = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut worst = 0.0f64;
    for dt in [1e-9, 1e-5, 1e-3] {
        for speed in [0.2, 1.0, 16.0] {
            for l in [0.3 * l_end, l_end, 1.2 * l_end] {
                let (t, a) = (t_end + dt, xi_end + speed * dt);
                let d = a - t;
                let (p, q) = (w.sums(t, d, l), w.sums_exact(t, d, l));
                let kmax = kernels(a, l).iter().fold(1.0f64, |m, v| m.max(v.abs()));
                let cells = w.cells();
                let scale = 4.0 * kmax * (gmax(&cells.g1) * (a + l) + gmax(&cells.g2));
                let pairs = [
                    (p.kutta(), q.kutta()),
                    (p.wagner10(), q.wagner10()),
                    (p.wagner11(), q.wagner11()),
                    (p.q(), q.q()),
                    (p.e(), q.e()),
                    (p.cells.e_g1, q.cells.e_g1),
                ];
                for (i, (x, y)) in pairs.iter().enumerate() {
                    worst = worst.max((x - y).abs() / scale);
                    assert!(
                        (x - y).abs() <= 1e-11 * scale,
                        "{} nodes, sum {i}, t {t}, a {a}, l {l}: {x} vs {y}",
                        w.len()
                    );
                }
                for (x, y) in p.cells.open.iter().zip(&q.cells.open) {
                    assert!((x - y).abs() <= 1e-15 * y.abs().max(1.0), "open {x} vs {y}");
                }
            }
        }
    }
    eprintln!("{} nodes: worst {worst:e} of the scale", w.len());
}

#[test]
fn far_field_matches_exact_sums_on_the_rigid_paper_wake() {
    let (w, l) = bv_wake(2, None);
    check(&w, l);
}

#[test]
fn far_field_matches_exact_sums_on_the_elastic_paper_wake() {
    let (w, l) = bv_wake(7, None);
    check(&w, l);
}

#[test]
fn far_field_matches_exact_sums_on_a_fine_rigid_wake() {
    let (w, l) = bv_wake(2, Some(2e-5));
    assert!(w.len() > 10_000, "{} nodes", w.len());
    check(&w, l);
}
