//! The independent end-to-end check of the Brillouin-Villat variant (issue 13 phase A, brief
//! item 4): the prototype of `examples/bv_prototype/` (today's Heun scheme at a fixed step, the
//! rear point by P1(d) = 0 at every stage) against model-bv.md BV13 and the acceptance of issue
//! 13. The prototype's modules are compiled into this test as they are.
//!
//! Each assertion gives the tolerance where it has one and, tighter, what the prototype
//! reproduces; where model-bv.md's figure is not reproduced the comment says why (see also
//! `tests/separation_onset.rs` and docs/separation.md).

#[path = "../examples/bv_prototype/prototype.rs"]
#[allow(dead_code)]
mod prototype;
#[path = "../examples/bv_prototype/report.rs"]
#[allow(dead_code)]
mod report;
#[path = "../examples/bv_prototype/run.rs"]
#[allow(dead_code)]
mod run;
#[path = "../examples/bv_prototype/surface.rs"]
mod surface;
#[path = "../examples/bv_prototype/watch.rs"]
#[allow(dead_code)]
mod watch;

use plate_impact::{simulate, Case, Numerics, Record};
use prototype::{run_case, Options};
use run::End;

fn case(modes: usize) -> Case {
    Case {
        modes,
        ..Case::paper()
    }
}

fn options(dt: f64) -> Options {
    Options {
        dt,
        pinned: false,
        predictor_root: true,
    }
}

/// BV12 items 5 and 6 at the probed separated points: P1(d') increases through a single root,
/// the rear point, on the admissible range up to 5 % of the wetted width short of c (the
/// unphysical second root of BV6 lies in that last 5 %: measured at 1.7-3 % of l from c); and
/// near the rear point p/(s-d)^(3/2) tends to P3 > 0: over the six grid points
/// (s-d)/l = 9.4e-6 .. 1.1e-3 it varies linearly in s - d (the next term, P5 (s-d)), by at most
/// 1.0e-3 relative (rigid, t = 0.45), so 3e-3 is asserted.
fn check_probes(probes: &[watch::Probe], expected: usize) {
    assert_eq!(probes.len(), expected);
    for pr in probes {
        let l = pr.c - pr.d;
        let inner: Vec<_> = pr
            .scan
            .iter()
            .filter(|(x, _)| *x < pr.c - 0.05 * l)
            .collect();
        assert!(inner.len() > 60, "t {}: {} scan points", pr.t, inner.len());
        assert!(
            inner.windows(2).all(|w| w[1].1 > w[0].1),
            "t {}: P1 not increasing",
            pr.t
        );
        let root = inner
            .windows(2)
            .find(|w| w[0].1 < 0.0 && w[1].1 >= 0.0)
            .expect("a root");
        assert!(
            root[0].0 <= pr.d && pr.d <= root[1].0,
            "t {}: root not at d = {}",
            pr.t,
            pr.d
        );
        let changes = pr
            .scan
            .windows(2)
            .filter(|w| (w[0].1 < 0.0) != (w[1].1 < 0.0))
            .count();
        assert_eq!(
            changes, 2,
            "t {}: the physical root and the one near c",
            pr.t
        );
        let (_, p3) = pr.p3[0];
        assert!(p3 > 0.0, "t {}: P3 = {p3}", pr.t);
        assert!(
            pr.p3.iter().all(|(_, r)| (r - p3).abs() < 3e-3 * p3),
            "{:?}",
            pr.p3
        );
    }
}

/// BV12 item 7 at the probed separated points: the free surface lies below the dry plate,
/// gap = zeta - eta > 0 for 0.2 d <= d - s <= 0.95 d (the point at 0.1 d is excluded: there gap
/// is ~1e-5 and the first-order wake leaves errors of that size, 6.8e-6 measured between dt
/// 2.5e-4 and 6.25e-5 at t = 0.15).
fn check_gap(probes: &[watch::Probe]) {
    for pr in probes {
        for (r, g) in pr.gap.iter().filter(|(r, _)| *r >= 0.19 * pr.d) {
            assert!(*g > 0.0, "t {}: gap {g} at d - s = {r}", pr.t);
        }
    }
}

/// Rigid paper case, dt 2.5e-4 (model-bv.md BV13's step; dt 1e-3 gives the same to the digits
/// asserted except the energy residual, 1.1e-4 there).
#[test]
fn rigid_paper_case_reproduces_model_bv_13() {
    let c = case(2);
    let kn = c.scales().force_n_per_m / 1e3;
    let s = run_case(&c, options(2.5e-4)).summary;
    assert_eq!(s.end, End::FullyWetted);
    // Issue: 0.4601 +- 0.0005; BV13: 0.46006; measured 0.4600644.
    assert!((s.t_end - 0.46006).abs() < 1e-5, "t_end {}", s.t_end);
    // Leaves the trailing edge: issue 0.1005 +- 0.001. Measured 0.10078, which is where the
    // base model's own trailing-edge P1 crosses zero (tests/separation_onset.rs): BV13's 0.1005
    // is 2.8e-4 early.
    let leaves = s.leaves.expect("separates");
    assert!(
        (leaves - 0.1005).abs() < 1e-3 && (leaves - 0.10078).abs() < 2e-5,
        "{leaves}"
    );
    // d at the end: issue 0.774 +- 0.005. Measured 0.7753 at t_end; BV13's 0.774 is d(0.46),
    // 6e-5 earlier, where d_dot ~ 15 (measured 0.7743).
    let (c_end, d_end, a1, a1_dot) = s.end_state.expect("ends within a step");
    assert!(
        (c_end - 1.0).abs() < 1e-12 && (d_end - 0.774).abs() < 5e-3,
        "d {d_end}"
    );
    assert!(
        (d_end - 0.7753).abs() < 1e-4 && (a1 - 0.0028).abs() < 1e-4,
        "{d_end} {a1}"
    );
    assert!((a1_dot + 0.400).abs() < 1e-3, "a1_dot {a1_dot}");
    // d(t) of BV13 to its three digits.
    for (t, d) in [
        (0.15, 0.065),
        (0.19, 0.113),
        (0.29, 0.226),
        (0.39, 0.346),
        (0.45, 0.628),
        (0.46, 0.774),
    ] {
        let got = watch::d_at(&s.samples, t).expect("inside the run");
        assert!((got - d).abs() < 6e-4, "d({t}) = {got}, BV13 {d}");
    }
    // Peak: issue 423.7 kN/m +- 1 % at 0.4535 +- 0.002; measured 423.70 at 0.4535, c 0.9308,
    // d 0.6759 (BV13: c 0.931, d 0.677; d moves 1.5e-3 per 1e-4 of time there).
    let (f, t, cp, dp) = s.peak;
    assert!(
        (f * kn - 423.7).abs() < 0.05 && (t - 0.4535).abs() < 1e-4,
        "{} at {t}",
        f * kn
    );
    assert!(
        (cp - 0.931).abs() < 5e-4 && (dp - 0.677).abs() < 2e-3,
        "c {cp} d {dp}"
    );
    // No suction on the patch (issue: >= -1e-6 of the pressure scale); P1 = 0 (issue 1e-9;
    // the root-finder's |P1| tolerance is 1e-12).
    assert!(
        s.min_pressure.0 >= -1e-6,
        "min pressure {:?}",
        s.min_pressure
    );
    assert!(s.max_abs_p1 <= 1e-9, "max |P1| {}", s.max_abs_p1);
    // Energy residual (issue <= 1e-4; measured 1.5e-5) and BV13's energies at the end.
    let b = s.budget;
    assert!(b.residual <= 1e-4, "energy residual {}", b.residual);
    assert!(
        (b.jet - 0.340).abs() < 1e-3 && (b.fluid - 0.063).abs() < 1e-3,
        "{b:?}"
    );
    assert!((b.towing - 0.1505).abs() < 2e-4, "{b:?}");
    // BV12 item 4: T_d = 0 and the residual of (11') (model-bv.md: <= 2e-6).
    assert!(
        s.max_t_d < 1e-5 && s.max_residual11 < 2e-6,
        "{} {}",
        s.max_t_d,
        s.max_residual11
    );
    // Probed at t = 0.15, 0.29, 0.45.
    check_probes(&s.probes, 3);
    check_gap(&s.probes);
    // BV7 at t = 0.30: gap = 1.5-1.66 (d - s)^(5/2) on the whole dry part; here at t = 0.29,
    // d - s = 0.1 d .. 0.95 d: 1.78 .. 1.52 (1.76 .. 1.53 with dt 6.25e-5), the 5/2 law that
    // P1 = 0 predicts, with a slowly varying coefficient.
    for (r, g) in &s.probes[1].gap {
        let k = g / r.powf(2.5);
        assert!((1.5..1.8).contains(&k), "gap/(d-s)^2.5 = {k} at {r}");
    }
    // Closest to the rear point (d - s = 0.1 d) the coefficient is the local expansion's
    // 2 P3 / (5 (1 + d_dot)^2) (BV3 one order further; measured 1.4 % and 0.9 % off at t = 0.29
    // and 0.45), where gap is resolved (> 1e-5, ten times the discretisation error; at t = 0.15
    // it is 6e-6).
    for pr in s.probes.iter().filter(|pr| pr.gap[0].1 > 1e-5) {
        let (r, g) = pr.gap[0];
        let law = 2.0 * pr.p3[0].1 / (5.0 * pr.speed * pr.speed);
        let k = g / r.powf(2.5);
        assert!((k - law).abs() < 0.03 * law, "t {}: {k} vs {law}", pr.t);
    }
    assert!(s.probes.iter().filter(|pr| pr.gap[0].1 > 1e-5).count() == 2);
}

/// Elastic paper case, 7 modes, dt 2.5e-4.
#[test]
fn elastic_paper_case_reproduces_model_bv_13() {
    let c = case(7);
    let sc = c.scales();
    let s = run_case(&c, options(2.5e-4)).summary;
    // Issue: leaves at 0.1465 +- 0.002; measured 0.14648.
    let leaves = s.leaves.expect("separates");
    assert!((leaves - 0.1465).abs() < 1e-4, "leaves {leaves}");
    // Issue: rear_reversal at 0.1775 +- 0.002. The reversal is met in the step from 0.17725 to
    // 0.1775 (BV13 quotes the step's end); 1 + d_dot extrapolated from the last two panels
    // reaches zero at 0.17715 here and at 0.17740 with dt 1e-4 and 5e-5 (the converged value).
    assert_eq!(s.end, End::RearReversal);
    assert!(
        (s.t_end - 0.1775).abs() < 2e-3 && (s.t_end - 0.17725).abs() < 1e-9,
        "{}",
        s.t_end
    );
    let t_r = s.reversal.expect("rear reversal time");
    assert!(
        (t_r - 0.1775).abs() < 2e-3 && t_r > s.t_end - 2.5e-4,
        "reversal at {t_r}"
    );
    // Peak so far: BV13 157 kN/m at 0.118 (the attached phase).
    let (f, t, _, d) = s.peak;
    let kn = sc.force_n_per_m / 1e3;
    assert!((f * kn - 157.2).abs() < 0.1 && (t - 0.1182).abs() < 1e-4 && d == 0.0);
    // Max stress: BV13's 87 MPa is the beam formula (E h/2) kappa with E from nu = 0.3; the
    // library's 6 D kappa/h^2 (plane strain, README) is larger by 1/(1 - 0.3^2): 96.0 MPa.
    let mpa = s.max_curvature.0 * sc.stress_pa / 1e6;
    assert!(
        (mpa - 96.0).abs() < 0.1 && (mpa * (1.0 - 0.09) - 87.0).abs() < 0.5,
        "{mpa}"
    );
    assert!(s.min_pressure.0 >= -1e-6 && s.max_abs_p1 <= 1e-9, "{s:?}");
    assert!(
        s.budget.residual <= 1e-4,
        "energy residual {}",
        s.budget.residual
    );
    // Probed at t = 0.15 (separated from 0.1465 to the reversal).
    check_probes(&s.probes, 1);
    // No check_gap here: at t = 0.15 the elastic rear point moves at 1 + d_dot ~ 6, its panels
    // are 1.5e-3 long, and gap is ~1e-6 on the dry part (d = 0.026); the computed gap there is
    // -1.4e-4, -1.5e-5, -3e-6 at dt 2.5e-4, 6.25e-5, 2.5e-5 (the wake discretisation, falling
    // like dt^1.5), so its sign is not resolved at this step.
}

/// BV12 item 1: d pinned to 0, the prototype is the base model. The prototype is the Heun
/// scheme at a fixed step (the base solver's before issue 9, with which it agreed to 7 digits);
/// the base solver is now error-controlled and converged (tolerance 2e-6), so they agree to the
/// Heun scheme's own discretisation error: t_end within 1e-4 (issue 9's criterion; Heun at
/// dt 1e-3 was 3.2e-5 late on the rigid case) and the peak within 0.2 % (Heun at dt 5.9e-4 was
/// 0.06 % low on the elastic one).
#[test]
fn pinned_prototype_is_the_base_model() {
    for (modes, dt) in [(2, 1e-3), (7, 5e-4)] {
        let c = case(modes);
        let o = Options {
            pinned: true,
            ..options(dt)
        };
        let s = run_case(&c, o).summary;
        let base = simulate(&c, &Numerics::default(), Record::Regime).expect("valid");
        assert_eq!(s.end, End::FullyWetted);
        eprintln!(
            "{modes} modes: t_end {} vs {}, peak {} vs {}",
            s.t_end, base.t_end, s.peak.0, base.peak.force
        );
        assert!(
            (s.t_end - base.t_end).abs() < 1e-4,
            "{} vs {}",
            s.t_end,
            base.t_end
        );
        let rel = (s.peak.0 - base.peak.force).abs() / base.peak.force;
        assert!(rel < 2e-3, "peak {} vs {}", s.peak.0, base.peak.force);
        assert!(s.leaves.is_none() && s.max_abs_p1 == 0.0);
    }
}

/// BV3 and BV12 item 7 at the trailing edge of the base model (d pinned to 0): behind the edge
/// the free surface lies below the plate's continuation by gap = e2 r^(3/2) + O(r^(5/2)) with
/// e2 = -2 P1/3. Rigid, dt 2.5e-4, at r = 4e-3: e2 = 1.273 against 1.307 at t = 0.15 and 1.881
/// against 1.875 at t = 0.29 (model-bv.md: 1.96 against 1.87, "the wake discretisation"); 4 %
/// is asserted (dt 6.25e-5 gives 1.291 and 1.888). At t = 0.45 P1 > 0: the surface rises above
/// the continuation (gap < 0), allowed behind the trailing edge.
#[test]
fn free_surface_behind_the_trailing_edge_follows_the_p1_law() {
    let o = Options {
        pinned: true,
        ..options(2.5e-4)
    };
    let s = run_case(&case(2), o).summary;
    assert_eq!(s.probes.len(), 3);
    for pr in &s.probes {
        let &(r, g) = pr
            .gap
            .iter()
            .find(|(r, _)| (r - 4e-3).abs() < 1e-12)
            .expect("r = 4e-3");
        let (e2, law) = (g / r.powf(1.5), -2.0 * pr.p1 / 3.0);
        if pr.p1 < 0.0 {
            assert!(
                (e2 - law).abs() < 0.04 * law,
                "t {}: e2 {e2}, -2 P1/3 {law}",
                pr.t
            );
        } else {
            assert!(g < 0.0, "t {}: gap {g} with P1 {}", pr.t, pr.p1);
        }
    }
}

/// The switching both ways (BV6) and class C (BV11): a rigid plate at V = 2 m/s (else the
/// paper's) leaves the trailing edge at 0.26463, re-attaches once at 0.7255-0.7260 (the first
/// attached step; 0.72600, 0.72600, 0.72575, 0.725625 at dt 1e-3 .. 1.25e-4) and exits at
/// 0.736114 (dt 1e-3; 0.7361085 at 2.5e-4 and 1.25e-4) with d = 0, as model-bv.md BV11 says of
/// every exit in its maps.
#[test]
fn rigid_plate_at_low_speed_reattaches_then_exits() {
    let c = Case {
        v_m_s: 2.0,
        ..case(2)
    };
    let s = run_case(&c, options(1e-3)).summary;
    assert_eq!(s.end, End::Exit);
    assert!((s.t_end - 0.7361085).abs() < 1e-5, "t_end {}", s.t_end);
    let leaves = s.leaves.expect("separates");
    assert!((leaves - 0.26463).abs() < 1e-4, "leaves {leaves}");
    assert_eq!(s.reattached.len(), 1);
    assert!(
        (0.7250..0.7265).contains(&s.reattached[0]),
        "{:?}",
        s.reattached
    );
    let (_, d_end, _, _) = s.end_state.expect("ends within a step");
    assert!(d_end == 0.0, "d at the exit {d_end}");
    assert!(s.min_pressure.0 >= -1e-6 && s.max_abs_p1 <= 1e-9, "{s:?}");
    // dt 1e-3: 2.3e-5 measured (3.3e-6 at 2.5e-4).
    assert!(
        s.budget.residual <= 1e-4,
        "energy residual {}",
        s.budget.residual
    );
}
