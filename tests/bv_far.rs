//! The panel wake's far-field sums (`PanelWake::sums`, multipole blocks of old panels,
//! src/separation/far.rs) against the exact O(n) panel sums (`PanelWake::sums_exact`) on the
//! wakes the variant actually lays: the panel ends (t_j, xi_j = t_j + d_j) of the library's own
//! Brillouin-Villat runs of the rigid and the elastic paper case at the default tolerance, and at
//! a fixed step of 2e-5 (~20 000 panels, a deep block tree). The solver keeps no panel values, so
//! g1, g2 on each panel are the base run's (same case, trailing edge) at the panel's time: the
//! real magnitudes and variation. The bound in far.rs is ~1.4e-13 of each block's scale (pref w
//! sum |dc|); the test's scale, 4 max|K(a, l)| (max|g1| (t + a max beta) + max|g2|), bounds every
//! block's, and 1e-11 of it leaves room for the exact sum's own round-off over 1e4 terms.

use plate_impact::separation::kernels::core_kernels;
use plate_impact::separation::panels::PanelWake;
use plate_impact::{simulate, solve, Case, Model, Numerics, Record, Separation};

fn numerics(dt: Option<f64>) -> Numerics {
    Numerics {
        dt,
        ..Numerics::default()
    }
}

/// The variant's panel ends for the paper case with `modes`, with the base run's g1, g2.
fn bv_wake(modes: usize, dt: Option<f64>) -> (PanelWake, f64) {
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
    let mut w = PanelWake::default();
    for i in 1..h.t.len() {
        let (t, xi) = (h.t[i], h.t[i] + h.d[i]);
        let (xi0, t0) = w.end();
        if h.wake_len[i] <= h.wake_len[i - 1] || xi <= xi0 || t <= t0 {
            continue;
        }
        let k = bw.xi.partition_point(|x| *x < t).min(bw.len() - 1);
        w.push(xi, t, bw.g1[k], bw.g2[k]);
    }
    (
        w,
        h.c.last().copied().expect("history") - h.d.last().copied().unwrap_or(0.0),
    )
}

fn check(w: &PanelWake, l_end: f64) {
    assert!(w.len() > 100, "{} panels", w.len());
    let (xi_end, t_end) = w.end();
    let gmax = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let bmax = gmax(w.beta());
    let mut worst = 0.0f64;
    for dt in [1e-9, 1e-5, 1e-3] {
        for speed in [0.2, 1.0, 16.0] {
            for l in [0.3 * l_end, l_end, 1.2 * l_end] {
                let (t, a) = (t_end + dt, xi_end + speed * dt);
                let (p, q) = (w.sums(t, a, l), w.sums_exact(t, a, l));
                let kmax = core_kernels(a, l)
                    .iter()
                    .fold(1.0f64, |m, v| m.max(v.abs()));
                let scale = 4.0 * kmax * (gmax(&w.g1) * (t + a * bmax) + gmax(&w.g2));
                let pairs = [
                    (p.kutta, q.kutta),
                    (p.wagner10, q.wagner10),
                    (p.wagner11, q.wagner11),
                    (p.q, q.q),
                    (p.e, q.e),
                    (p.s0, q.s0),
                ];
                for (i, (x, y)) in pairs.iter().enumerate() {
                    worst = worst.max((x - y).abs() / scale);
                    assert!(
                        (x - y).abs() <= 1e-11 * scale,
                        "{} panels, sum {i}, t {t}, a {a}, l {l}: {x} vs {y}",
                        w.len()
                    );
                }
                for (x, y) in p.open.iter().zip(&q.open) {
                    assert!((x - y).abs() <= 1e-15 * y.abs().max(1.0), "open {x} vs {y}");
                }
            }
        }
    }
    eprintln!("{} panels: worst {worst:e} of the scale", w.len());
}

#[test]
fn far_field_matches_exact_panel_sums_on_the_rigid_paper_wake() {
    let (w, l) = bv_wake(2, None);
    check(&w, l);
}

#[test]
fn far_field_matches_exact_panel_sums_on_the_elastic_paper_wake() {
    let (w, l) = bv_wake(7, None);
    check(&w, l);
}

#[test]
fn far_field_matches_exact_panel_sums_on_a_fine_rigid_wake() {
    let (w, l) = bv_wake(2, Some(2e-5));
    assert!(w.len() > 10_000, "{} panels", w.len());
    check(&w, l);
}
