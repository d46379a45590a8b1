//! The paper's steel-plate case ([P] section 4) against the acceptance bands and the
//! converged numbers of model.md 4.2.

use plate_impact::{solve, Case, Model, Numerics, Record, Termination};

fn run(modes: usize) -> (plate_impact::Solution, f64) {
    let mut case = Case::paper();
    case.modes = modes;
    let num = Numerics::default();
    let model = Model::new(modes, &num).expect("valid model");
    let kn = case.scales().force_n_per_m / 1e3;
    (solve(case.groups(), &model, &num, Record::Summary), kn)
}

#[test]
fn elastic_paper_case() {
    // Bands from the issue; model.md 4.2 (converged): 432.7 kN/m at 0.4556, c 0.884, t_end 0.4818.
    let (s, kn) = run(7);
    assert_eq!(s.termination, Termination::FullyWetted);
    assert!((0.475..=0.490).contains(&s.t_end), "t_end {}", s.t_end);
    let peak = s.peak.force * kn;
    assert!((395.0..=445.0).contains(&peak), "peak {peak}");
    assert!((0.445..=0.462).contains(&s.peak.t), "t_peak {}", s.peak.t);
    assert!((0.86..=0.90).contains(&s.peak.c), "c at peak {}", s.peak.c);
    // Issue 9's acceptance: within 0.1 % of the converged 432.7 kN/m at t = 0.4556, c 0.884,
    // fully wetted at 0.4818 (model.md 4.2 and the convergence study); c_dot(0) = 2.47068;
    // energy residual <= 1e-4.
    let close = |x: f64, y: f64| (x / y - 1.0).abs() < 1e-3;
    assert!(close(peak, 432.7), "peak {peak}");
    assert!(close(s.peak.t, 0.4556), "t_peak {}", s.peak.t);
    assert!(close(s.peak.c, 0.884), "c at peak {}", s.peak.c);
    assert!(close(s.t_end, 0.4818), "t_end {}", s.t_end);
    assert!(s.peak.converged);
    assert!((s.c_dot_initial - 2.47068).abs() < 5e-6);
    assert!(
        s.energy.residual_rel <= 1e-4,
        "residual {}",
        s.energy.residual_rel
    );
    // Energy split of model.md 4.2 (printed to 3 digits): jet 0.325, fluid 0.067, towing 0.142.
    assert!((s.energy.jet - 0.325).abs() < 2e-3);
    assert!((s.energy.fluid - 0.067).abs() < 2e-3);
    assert!((s.energy.towing - 0.142).abs() < 2e-3);
    assert!((s.energy.plate_initial - 0.269).abs() < 1e-3);
}

#[test]
fn rigid_paper_case_and_ratio() {
    let (r, kn) = run(2);
    assert_eq!(r.termination, Termination::FullyWetted);
    assert!((0.480..=0.495).contains(&r.t_end), "t_end {}", r.t_end);
    let peak = r.peak.force * kn;
    assert!((200.0..=235.0).contains(&peak), "rigid peak {peak}");
    // Issue 9's acceptance: within 0.1 % of 217.7 kN/m at t = 0.442, fully wetted at 0.4869
    // (model.md 4.2); energy residual <= 1e-4.
    let close = |x: f64, y: f64| (x / y - 1.0).abs() < 1e-3;
    assert!(close(peak, 217.7), "rigid peak {peak}");
    assert!(close(r.peak.t, 0.442), "t_peak {}", r.peak.t);
    assert!(close(r.t_end, 0.4869), "t_end {}", r.t_end);
    assert!(
        r.energy.residual_rel <= 1e-4,
        "residual {}",
        r.energy.residual_rel
    );
    assert!((r.c_dot_initial - 2.47068).abs() < 5e-6);
    let (e, _) = run(7);
    let ratio = e.peak.force / r.peak.force;
    // [P]: the elastic peak is "twice as large".
    assert!((1.8..=2.2).contains(&ratio), "ratio {ratio}");
}

#[test]
fn early_time_matches_self_similar_lambda() {
    // model.md 5: the stepper's c/t at t = 0.001 matches lambda = 2.47068 to 4 digits. c/t =
    // lambda + O(t): converged (tolerance 2e-9) c/t = 2.47029 at t = 1e-3, 4e-4 below lambda;
    // the default's error in c adds 3e-4 (c ~ 2.5e-3 is controlled against max(1, c)).
    let case = Case::paper();
    let num = Numerics {
        t_max: 0.001,
        ..Numerics::default()
    };
    let model = Model::new(7, &num).expect("valid model");
    let s = solve(case.groups(), &model, &num, Record::Full);
    let h = s.history.unwrap();
    let i = h.t.iter().position(|t| (t - 0.001).abs() < 1e-9).unwrap();
    let ratio = h.c[i] / h.t[i];
    assert!((ratio - 2.47068).abs() < 1e-3, "c/t = {ratio}");
    // model.md 2.8: F ~ 20.0 t initially.
    assert!(
        (h.force[i] / h.t[i] - 20.0).abs() < 0.5,
        "F/t = {}",
        h.force[i] / h.t[i]
    );
}

#[test]
fn snapshots_match_model_4_2() {
    // model.md 4.2 snapshot table, elastic, printed to 3 digits: (t, c, a0, a1).
    let case = Case::paper();
    let num = Numerics::default();
    let model = Model::new(7, &num).expect("valid model");
    let s = solve(case.groups(), &model, &num, Record::Full);
    let h = s.history.unwrap();
    for (t, c, a0, a1) in [
        (0.10, 0.200, 0.3435, 0.2719),
        (0.29, 0.437, 0.1301, 0.1447),
        (0.45, 0.841, 0.0131, 0.0314),
    ] {
        // Between recorded points the state is interpolated linearly (post-processing).
        let st = plate_impact::snapshots::state_at(&h, t).expect("within the run");
        assert!((st.c - c).abs() < 3e-3, "c({t}) = {}", st.c);
        assert!((st.a[0] - a0).abs() < 1e-3, "a0({t})");
        assert!((st.a[1] - a1).abs() < 1e-3, "a1({t})");
    }
}
