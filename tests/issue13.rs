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

/// The rear point's error is controlled (the predictor's extrapolated d against the end point's
/// root): at tolerance 1e-4 the elastic reversal is where the default puts it (0.17799 against
/// 0.17743; without that indicator 0.2208: d moved unresolved). Issue's tolerance, 0.002.
#[test]
fn the_reversal_time_holds_at_a_coarser_tolerance() {
    let num = Numerics {
        tolerance: 1e-4,
        ..Numerics::default()
    };
    let s = simulate(&case(7), &num, Record::Summary).expect("valid");
    assert_eq!(s.termination, Termination::RearReversal, "{:?}", s.failure);
    assert!((s.t_end - 0.1775).abs() <= 2e-3, "t_end {}", s.t_end);
}
