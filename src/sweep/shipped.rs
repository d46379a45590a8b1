//! The sweep files shipped with the program, embedded in the binary (`include_str!` of
//! `sweeps/*.json`), so that an installed `plate-impact sweep` runs its default anywhere:
//! `plate-impact sweep fig2a-elastic` names one, `plate-impact sweeps` lists them. A path that
//! exists wins over a shipped name (the command line decides).

/// One shipped sweep: its name (the file's stem) and its text.
#[derive(Debug, Clone, Copy)]
pub struct Shipped {
    pub name: &'static str,
    /// The file in the source tree it was embedded from.
    pub source: &'static str,
    pub text: &'static str,
    /// What it maps, in a few words.
    pub about: &'static str,
}

/// The default sweep of `plate-impact sweep`: the rigid plate's \[P\] Figure 2(a).
pub const DEFAULT: &str = "fig2a-rigid";

/// Every shipped sweep; `tests/install.rs` checks that this is every file in `sweeps/`.
pub const SHIPPED: [Shipped; 6] = [
    Shipped {
        name: "fig2a-rigid",
        source: "sweeps/fig2a-rigid.json",
        text: include_str!("../../sweeps/fig2a-rigid.json"),
        about: "[P] Figure 2(a), rigid plate (the default)",
    },
    Shipped {
        name: "fig2a-rigid-bv",
        source: "sweeps/fig2a-rigid-bv.json",
        text: include_str!("../../sweeps/fig2a-rigid-bv.json"),
        about: "Figure 2(a)'s grid, rigid plate, Brillouin-Villat separation",
    },
    Shipped {
        name: "fig2a-elastic",
        source: "sweeps/fig2a-elastic.json",
        text: include_str!("../../sweeps/fig2a-elastic.json"),
        about: "[P] Figure 2(a), elastic plate, 7 modes, with its boundary checks",
    },
    Shipped {
        name: "ci-small",
        source: "sweeps/ci-small.json",
        text: include_str!("../../sweeps/ci-small.json"),
        about: "a small rigid map with refinement and boundary checks, for CI",
    },
    Shipped {
        name: "thickness-steel",
        source: "sweeps/thickness-steel.json",
        text: include_str!("../../sweeps/thickness-steel.json"),
        about: "design map: steel float bottom, thickness x V, stress to yield, peak force",
    },
    Shipped {
        name: "aluminium-panel",
        source: "sweeps/aluminium-panel.json",
        text: include_str!("../../sweeps/aluminium-panel.json"),
        about: "design map: 1.2 m x 12 mm aluminium panel, alpha x V, yield and cavitation",
    },
];

/// The shipped sweep called `name`, if any.
pub fn find(name: &str) -> Option<&'static Shipped> {
    SHIPPED.iter().find(|s| s.name == name)
}
