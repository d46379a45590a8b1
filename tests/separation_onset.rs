//! When the Brillouin-Villat variant first leaves the trailing edge (model-bv.md BV9), from the
//! base solver alone: until then the variant is the base model (d = 0, TE mode), so the onset is
//! where the base model's trailing-edge coefficient P1 = lim p/s^(1/2) first turns negative.
//!
//! P1 here comes from the rigid explicit pressure of model.md 5, evaluated on the base solver's
//! recorded history, and none of `plate_impact::separation`:
//!
//!   p = -sqrt(s(c-s)) [a0'' - sqrt3 a1'' - 4 sqrt3 a1' + (sqrt3/2)(2s + c) a1''] - beta H sqrt(s/(c-s))
//!
//! so P1 = -sqrt(c) [a0'' - sqrt3 a1'' - 4 sqrt3 a1' + (sqrt3/2) c a1''] - beta H / sqrt(c).

use plate_impact::{simulate, Case, Numerics, Record};

/// (t, P1 at the trailing edge) at every recorded step of a base rigid run at step dt.
fn trailing_edge_p1(dt: f64) -> Vec<(f64, f64)> {
    let case = Case {
        modes: 2,
        ..Case::paper()
    };
    let numerics = Numerics {
        dt: Some(dt),
        ..Numerics::default()
    };
    let s = simulate(&case, &numerics, Record::Full).expect("the paper case is valid");
    let h = s.history.expect("Record::Full keeps the history");
    let r3 = 3f64.sqrt();
    (1..h.len())
        .map(|i| {
            let (c, ad, add) = (h.c[i], h.a_dot_at(i), h.a_ddot_at(i));
            let bounded = add[0] - r3 * add[1] - 4.0 * r3 * ad[1] + 0.5 * r3 * c * add[1];
            (h.t[i], -c.sqrt() * bounded - h.beta_h[i] / c.sqrt())
        })
        .collect()
}

/// The first downward zero of P1, by linear interpolation between steps.
fn first_crossing(series: &[(f64, f64)]) -> Option<f64> {
    series.windows(2).find_map(|w| {
        let ((t0, p0), (t1, p1)) = (w[0], w[1]);
        (p0 >= 0.0 && p1 < 0.0).then(|| t0 + p0 / (p0 - p1) * (t1 - t0))
    })
}

/// The base model's trailing-edge coefficient is positive in the self-similar start (BV9) and
/// crosses zero at t = 0.10078 (dt 2.5e-4 and 1e-4 agree to 2e-6; P1 falls through zero with slope
/// ~ -68, so the interpolation error is ~ dt^2 P1''/8, below 1e-6). model-bv.md BV9/BV13 give
/// t = 0.1005: that figure is 2.8e-4 early (inside the issue's +-0.001, but its fourth digit is
/// wrong); the variant itself (`tests/issue13.rs`) leaves at 0.1008 with its own P1.
#[test]
fn rigid_paper_case_leaves_the_trailing_edge_at_t_0_1008() {
    let coarse = trailing_edge_p1(2.5e-4);
    let fine = trailing_edge_p1(1e-4);
    assert!(
        coarse[..20].iter().all(|(_, p)| *p > 0.0),
        "attached at the start"
    );
    let (t_coarse, t_fine) = (
        first_crossing(&coarse).unwrap(),
        first_crossing(&fine).unwrap(),
    );
    // Converged in dt: the two steps agree far inside the 1e-4 the claim below needs.
    assert!((t_coarse - t_fine).abs() < 1e-5, "{t_coarse} vs {t_fine}");
    eprintln!("onset: {t_coarse:.7} (dt 2.5e-4), {t_fine:.7} (dt 1e-4)");
    assert!((t_fine - 0.10078).abs() < 2e-5, "onset {t_fine}");
    // model-bv.md's 0.1005 is excluded by more than ten times the dt dependence.
    assert!(t_fine - 0.1005 > 2e-4, "onset {t_fine}");
}
