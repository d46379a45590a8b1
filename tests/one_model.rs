//! Issue 27: the trailing edge is the d = 0 case of the Brillouin-Villat law on one wake. A
//! variant run whose flow never leaves the trailing edge (alpha 10 deg, V 0.5 m/s: P1(0) >= 0
//! throughout) is the base run, through the library and through the binary: the law hands the
//! loop the trailing edge's own evaluation while attached, on the same cells, so class, t_end
//! and the peak force agree to round-off (the bound, 1e-10 relative; measured: the same
//! bits). Before, the variant's first-order panels gave 18.0823 against 18.0890 kN/m (7 modes).

use plate_impact::{simulate, Case, Numerics, Record, Separation};
use std::process::Command;

fn case(modes: usize, separation: Separation) -> Case {
    Case {
        alpha_deg: 10.0,
        v_m_s: 0.5,
        modes,
        separation,
        ..Case::paper()
    }
}

fn close(x: f64, y: f64) -> bool {
    (x - y).abs() <= 1e-10 * y.abs()
}

#[test]
fn a_variant_run_that_never_leaves_the_trailing_edge_is_the_base_run() {
    for modes in [2, 7] {
        let num = Numerics::default();
        let base = simulate(
            &case(modes, Separation::TrailingEdge),
            &num,
            Record::Summary,
        )
        .expect("valid");
        let bv = simulate(
            &case(modes, Separation::BrillouinVillat),
            &num,
            Record::Summary,
        )
        .expect("valid");
        let sep = bv.separation.as_ref().expect("a variant's summary");
        assert!(
            sep.t_leave.is_nan(),
            "{modes} modes: left at {}",
            sep.t_leave
        );
        assert_eq!(bv.termination, base.termination, "{modes} modes");
        assert!(
            close(bv.t_end, base.t_end),
            "{modes}: {} vs {}",
            bv.t_end,
            base.t_end
        );
        let (pb, p0) = (bv.peak.force, base.peak.force);
        assert!(close(pb, p0), "{modes} modes: peak {pb} vs {p0}");
    }
}

#[test]
fn the_binary_reports_the_same_run_for_both_laws() {
    let dir = tempfile::tempdir().unwrap();
    let run = |sep: &str| {
        let path = dir.path().join(format!("{sep}.json"));
        let out = Command::new(env!("CARGO_BIN_EXE_plate-impact"))
            .args([
                "run",
                "--alpha-deg",
                "10",
                "--v-m-s",
                "0.5",
                "--separation",
                sep,
            ])
            .arg("--json")
            .arg(&path)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{sep}");
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        v
    };
    let (te, bv) = (run("trailing-edge"), run("brillouin-villat"));
    assert_eq!(te["termination"], bv["termination"]);
    for key in ["t_end", "peak_force_kn_per_m", "t_peak"] {
        let (x, y) = (te[key].as_f64().unwrap(), bv[key].as_f64().unwrap());
        assert!(close(y, x), "{key}: {y} vs {x}");
    }
}
