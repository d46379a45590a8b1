//! Property tests (proptest): identities that must hold for any admissible input.

use plate_impact::fluid::modal::{ModalValues, Part};
use plate_impact::fluid::wake::kernels;
use plate_impact::sweep::spec::Axis;
use plate_impact::sweep::shard::Shard;
use plate_impact::{Model, Numerics};
use proptest::prelude::*;
use std::sync::OnceLock;

fn model7() -> &'static Model {
    static M: OnceLock<Model> = OnceLock::new();
    M.get_or_init(|| Model::new(7, &Numerics::default()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Each wake antiderivative K1..K6 differentiates to its integrand (model.md 3.2).
    /// Central differences with a relative step 1e-6: error ~1e-8 relative.
    #[test]
    fn wake_kernels_are_antiderivatives(u in 1e-3f64..5.0, d in 1e-3f64..1.2) {
        let h = 1e-6 * u;
        let (kp, km) = (kernels(u + h, d), kernels(u - h, d));
        let f = [
            ((u + d) / u).sqrt(),
            (u / (u + d)).sqrt(),
            (u * (u + d)).sqrt(),
            u.sqrt() * (u + d).powf(-1.5),
            u.powf(1.5) * (u + d).powf(-1.5),
            u.powf(1.5) * (u + d).powf(-0.5),
        ];
        for i in 0..6 {
            let fd = (kp[i] - km[i]) / (2.0 * h);
            prop_assert!((fd - f[i]).abs() <= 1e-6 * f[i].abs().max(1.0), "K{}", i + 1);
        }
    }

    /// The Chebyshev table equals direct quadrature at any c in the range a run visits
    /// (tolerance as tests/properties.rs).
    #[test]
    fn table_matches_direct(c in 0.02f64..1.08) {
        let m = model7();
        let mut v = m.table.values();
        m.table.eval_into(c, Part::All, &mut v);
        let d = ModalValues::direct(&m.modes, &m.rule, m.sine_terms, c);
        let scale = d.flat().iter().fold(0.0f64, |s, x| s.max(x.abs()));
        for (a, b) in v.flat().iter().zip(d.flat()) {
            prop_assert!((a - b).abs() <= 1e-11 * scale);
        }
    }

    /// An axis has `count` increasing points from `from` to `to` inclusive.
    #[test]
    fn axis_is_inclusive_and_increasing(from in 0.1f64..10.0, span in 0.0f64..10.0, count in 2usize..200) {
        let a = Axis { from, to: from + span, count };
        let v = a.values();
        prop_assert_eq!(v.len(), count);
        prop_assert_eq!(v[0], from);
        prop_assert_eq!(v[count - 1], from + span);
        prop_assert!(v.windows(2).all(|w| w[1] >= w[0]));
    }

    /// The N shards of a grid cover every cell exactly once.
    #[test]
    fn shards_partition_the_grid(n in 1usize..40, total in 0usize..500) {
        for i in 0..total {
            let owners = (1..=n).filter(|k| Shard { k: *k, n }.owns(i)).count();
            prop_assert_eq!(owners, 1);
        }
    }
}
