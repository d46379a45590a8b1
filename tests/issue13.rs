//! Issue 13 phase B: the Brillouin-Villat separation variant through the library's solver and
//! the binary (model-bv.md BV12, BV13; the acceptance of issue 13). Each tolerance is the
//! issue's; the comments say what the variant reproduces at the default tolerance 2e-6.

use plate_impact::{simulate, Case, Numerics, Record, Separation, Solution, Termination};

fn case(modes: usize) -> Case {
    Case {
        modes,
        separation: Separation::BrillouinVillat,
        ..Case::paper()
    }
}

fn run(modes: usize) -> Solution {
    simulate(&case(modes), &Numerics::default(), Record::Full).expect("valid case")
}

/// Rigid paper case (model-bv.md BV13): leaves the trailing edge at 0.10079 (the issue: 0.1005
/// +- 0.001), fully wetted at 0.46007 with d = 0.7753, peak 423.70 kN/m at 0.45346.
#[test]
fn rigid_paper_case_matches_bv13() {
    let s = run(2);
    let kn = case(2).scales().force_n_per_m / 1e3;
    assert_eq!(s.termination, Termination::FullyWetted, "{:?}", s.failure);
    let sep = s
        .separation
        .expect("the variant reports its separation point");
    assert!(
        (sep.t_leave - 0.1005).abs() <= 1e-3,
        "leaves at {}",
        sep.t_leave
    );
    assert!((s.t_end - 0.4601).abs() <= 5e-4, "t_end {}", s.t_end);
    let h = s.history.as_ref().expect("full record");
    let d_end = *h.d.last().expect("a series");
    assert!((d_end - 0.774).abs() <= 5e-3, "d at the end {d_end}");
    // d only grows in the rigid run: its largest is the last.
    assert!(sep.d_max.to_bits() == d_end.to_bits(), "{sep:?}");
    let peak = s.peak.force * kn;
    assert!((peak - 423.7).abs() <= 0.01 * 423.7, "peak {peak} kN/m");
    assert!((s.peak.t - 0.4535).abs() <= 2e-3, "peak at {}", s.peak.t);
    // The wetted width at the peak is c - d there (c_at_peak of the peak monitor is within a
    // step of the accepted point's).
    assert!(
        (sep.width_at_peak - (s.peak.c - sep.d_at_peak)).abs() < 5e-3,
        "{sep:?}"
    );
    // No suction on the patch: the gauge pressure never below -1e-6 of the pressure scale
    // (measured: +3.5e-6, the pressure vanishes like (s - d)^(3/2) at the rear point).
    assert!(s.min_pressure.value >= -1e-6, "{:?}", s.min_pressure);
    // P1 = 0 at every separated accepted point to the root's tolerance 1e-10 (issue: 1e-9).
    assert!(sep.p1_max <= 1e-9, "{sep:?}");
    // Energy (BV8): residual 2.6e-5 measured.
    assert!(s.energy.residual_rel.abs() <= 1e-4, "{:?}", s.energy);
}

/// Elastic paper case, 7 modes: leaves at 0.14648 (issue: 0.1465 +- 0.002), rear reversal at
/// 0.17743 (issue: 0.1775 +- 0.002), a class of its own, never failed.
#[test]
fn elastic_paper_case_ends_in_rear_reversal() {
    let s = run(7);
    assert_eq!(s.termination, Termination::RearReversal, "{:?}", s.failure);
    assert!(s.failure.is_none());
    let sep = s.separation.expect("separation summary");
    assert!(
        (sep.t_leave - 0.1465).abs() <= 2e-3,
        "leaves at {}",
        sep.t_leave
    );
    assert!((s.t_end - 0.1775).abs() <= 2e-3, "t_end {}", s.t_end);
    assert!(sep.p1_max <= 1e-9, "{sep:?}");
    assert!(s.energy.residual_rel.abs() <= 1e-4, "{:?}", s.energy);
}

/// The base model carries no separation summary, and its d series is 0 throughout.
#[test]
fn trailing_edge_has_no_separation_point() {
    let base = Case {
        modes: 2,
        ..Case::paper()
    };
    let s = simulate(&base, &Numerics::default(), Record::Full).expect("valid");
    assert!(s.separation.is_none());
    assert!(s.history.expect("full").d.iter().all(|d| *d == 0.0));
}

/// The variant's tolerance is bounded by the default (`Numerics::BV_TOLERANCE_MAX`): looser
/// ones step over elastic reversals on the second-order wake (measured: alpha 4 deg, V 4 m/s
/// ends at 0.2665 at 1e-5 against 0.1693), and are refused.
#[test]
fn a_tolerance_looser_than_the_default_is_refused_for_the_variant() {
    let num = Numerics {
        tolerance: 5e-6,
        ..Numerics::default()
    };
    let e = simulate(&case(7), &num, Record::Summary).expect_err("refused");
    assert_eq!(e.field, "tolerance", "{e:?}");
    assert!(e.allowed.contains("brillouin_villat"), "{e:?}");
}

/// Rear reversal is located as the law's event (issue 27), not read from failed attempts: the
/// elastic paper case reverses at 0.17750 at the default, 0.17743 at 2e-7 and 0.17741 at
/// 2e-8: the default within 1e-4 (issue 9's criterion for t_end) of the tight run.
#[test]
fn the_reversal_is_located_at_the_default_and_tighter() {
    let mut ends = Vec::new();
    for tolerance in [2e-6, 2e-8] {
        let num = Numerics {
            tolerance,
            ..Numerics::default()
        };
        let s = simulate(&case(7), &num, Record::Summary).expect("valid");
        assert_eq!(s.termination, Termination::RearReversal, "{:?}", s.failure);
        ends.push(s.t_end);
    }
    assert!((ends[1] - 0.17741).abs() <= 2e-5, "tight t_end {}", ends[1]);
    assert!((ends[0] - ends[1]).abs() <= 1e-4, "t_end {ends:?}");
}

/// The switching both ways (BV6) and class C (BV11), from the retired prototype of issue 13
/// (`examples/bv_prototype/`, Heun at dt 1e-3 .. 1.25e-4: leaves at 0.26463, re-attaches once
/// at 0.7255-0.7260, exits at 0.7361085 with d = 0): a rigid plate at V = 2 m/s leaves the
/// trailing edge within 1e-4 of the prototype (the onset's interpolation between steps), moves
/// its rear point up to d > 0.05 and is back at the trailing edge (d = 0) when it exits, within
/// 2e-3 of the prototype (measured 0.737: the first-order panels at the default
/// tolerance against the prototype's converged fixed step).
#[test]
fn rigid_plate_at_low_speed_reattaches_then_exits() {
    let c = Case {
        v_m_s: 2.0,
        ..case(2)
    };
    let s = simulate(&c, &Numerics::default(), Record::Full).expect("valid case");
    assert_eq!(s.termination, Termination::Exit, "{:?}", s.failure);
    assert!((s.t_end - 0.7361085).abs() <= 2e-3, "t_end {}", s.t_end);
    let sep = s.separation.expect("separation summary");
    assert!(
        (sep.t_leave - 0.26463).abs() <= 1e-4,
        "leaves {}",
        sep.t_leave
    );
    let d = &s.history.as_ref().expect("full record").d;
    assert!(sep.d_max > 0.05, "{sep:?}");
    assert!(*d.last().expect("a series") == 0.0, "d at the exit");
    assert!(sep.p1_max <= 1e-9, "{sep:?}");
    // The prototype's residual was 2.3e-5 at dt 1e-3; 5.4e-5 measured here.
    assert!(s.energy.residual_rel.abs() <= 1e-4, "{:?}", s.energy);
}

/// Where counting failed attempts stepped over a reversal, the located event does not: elastic
/// (7 modes), alpha 10 deg, V 2 m/s at the default tolerance reverses at 0.274019, within 5e-4
/// of the same run at tolerance 2e-9 (0.273604; counted from failures, the default ran on to
/// 0.5290). The located time converges with the tolerance (0.273853, 0.273741, 0.273680 at
/// 1e-6, 5e-7, 2e-7): the reversal is found at the first accepted point past which no rear
/// point lies ahead, so late by up to a step; 5e-4 is the largest lag measured over a 54-cell
/// elastic map at the default (docs/separation.md).
#[test]
fn a_reversal_the_default_once_stepped_over_is_located() {
    let c = Case {
        alpha_deg: 10.0,
        v_m_s: 2.0,
        ..case(7)
    };
    let s = simulate(&c, &Numerics::default(), Record::Summary).expect("valid case");
    assert_eq!(s.termination, Termination::RearReversal, "{:?}", s.failure);
    assert!((s.t_end - 0.273604).abs() <= 5e-4, "t_end {}", s.t_end);
}
