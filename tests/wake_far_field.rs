//! The far-field wake sums (`Wake::sums`, multipole blocks of old cells) against the exact O(n)
//! sums over the wakes the solver actually freezes: the paper's elastic run at the default
//! tolerance (~600 cells) and a rigid run at a fixed step of 1e-5 (~48 700 cells, a deep block
//! tree). The bound in src/fluid/wake/far.rs is ~5e-13 of each block's scale; 1e-11 of the sums'
//! scale (4 x the largest |K| at u = t, c) leaves room for the exact sum's own round-off over
//! tens of thousands of terms.

use plate_impact::fluid::wake::{kernels, Wake};
use plate_impact::{solve, Case, Model, Numerics, Record};

fn solver_wake(modes: usize, dt: Option<f64>) -> (Wake, f64) {
    let mut case = Case::paper();
    case.modes = modes;
    let num = Numerics {
        dt,
        ..Numerics::default()
    };
    let model = Model::new(modes, &num).expect("valid model");
    let s = solve(case.groups(), &model, &num, Record::Full);
    let c_end = s.history.as_ref().and_then(|h| h.c.last().copied());
    (
        s.wake.expect("Record::Full keeps the wake"),
        c_end.expect("history"),
    )
}

fn check(w: &Wake, c_end: f64) {
    assert!(w.len() > 100, "{} cells", w.len());
    for dt in [1e-9, 1e-5, 1e-3] {
        for c in [0.3 * c_end, c_end, 1.2 * c_end] {
            let t = w.end() + dt;
            let (a, b) = (w.sums(t, c), w.sums_exact(t, c));
            let scale = 4.0 * kernels(t, c).iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for (p, q) in a.values().into_iter().zip(b.values()) {
                assert!(
                    (p - q).abs() <= 1e-11 * scale,
                    "{} cells, t {t}, c {c}: {p} vs {q} ({:e} of the scale)",
                    w.len(),
                    (p - q) / scale
                );
            }
        }
    }
}

#[test]
fn far_field_matches_exact_sums_on_the_paper_wake() {
    let (w, c) = solver_wake(7, None);
    check(&w, c);
}

#[test]
fn far_field_matches_exact_sums_on_a_long_fixed_step_wake() {
    let (w, c) = solver_wake(2, Some(1e-5));
    assert!(w.len() > 40_000, "{} cells", w.len());
    check(&w, c);
}
