//! The values of `run --separation` and the model they choose.

use crate::params::Separation;

/// The values of `--separation`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SeparationArg {
    #[value(alias = "trailing_edge")]
    TrailingEdge,
    #[value(alias = "brillouin_villat")]
    BrillouinVillat,
}

impl From<SeparationArg> for Separation {
    fn from(s: SeparationArg) -> Self {
        match s {
            SeparationArg::TrailingEdge => Self::TrailingEdge,
            SeparationArg::BrillouinVillat => Self::BrillouinVillat,
        }
    }
}

/// The model `--compare-separation` solves beside `s`.
pub fn other(s: Separation) -> Separation {
    match s {
        Separation::TrailingEdge => Separation::BrillouinVillat,
        Separation::BrillouinVillat => Separation::TrailingEdge,
    }
}
