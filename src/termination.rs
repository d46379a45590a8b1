//! How a run ends: the regimes of \[P\] Figure 2(a), the two ways the model's own assumption
//! 1 + c_dot > 0 can fail (model.md 2.6), and numerical failure, which is never a regime.

use serde::{Deserialize, Serialize};

#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    Serialize,
    Deserialize,
    schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    /// c reaches 1: region A of \[P\] Fig. 2(a).
    FullyWetted,
    /// a_1 reaches 0: region B, the plate pitches to zero angle and may trap air.
    ZeroAngle,
    /// c returns to 0: region C, the plate leaves the water.
    Exit,
    /// 1 + c_dot falls smoothly through 0: the contact point would move backwards.
    ContactReversal,
    /// The bracket multiplying (1 + c_dot) in model.md 2.6 falls to 0, c_dot grows without
    /// bound: the dry plate ahead of the spray root meets the free surface at once.
    WettingJump,
    /// Nothing happened by t_max.
    TimeLimit,
    /// Brillouin-Villat variant only (issue 13, model-bv.md BV6/BV11): the separation point would
    /// have to move backwards (1 + d_dot -> 0), where the rear regime is not pinned down (W mode
    /// is not implemented). Never one of the paper's regimes.
    RearReversal,
    /// Non-finite state or other numerical failure.
    Failed,
}

impl Termination {
    pub const ALL: [Termination; 8] = [
        Termination::FullyWetted,
        Termination::ZeroAngle,
        Termination::Exit,
        Termination::ContactReversal,
        Termination::WettingJump,
        Termination::TimeLimit,
        Termination::RearReversal,
        Termination::Failed,
    ];

    /// The JSON name.
    pub fn name(&self) -> &'static str {
        match self {
            Termination::FullyWetted => "fully_wetted",
            Termination::ZeroAngle => "zero_angle",
            Termination::Exit => "exit",
            Termination::ContactReversal => "contact_reversal",
            Termination::WettingJump => "wetting_jump",
            Termination::TimeLimit => "time_limit",
            Termination::RearReversal => "rear_reversal",
            Termination::Failed => "failed",
        }
    }

    /// The name in words, for legends.
    pub fn words(&self) -> &'static str {
        match self {
            Termination::FullyWetted => "fully wetted",
            Termination::ZeroAngle => "zero angle",
            Termination::Exit => "exit",
            Termination::ContactReversal => "contact reversal",
            Termination::WettingJump => "wetting jump",
            Termination::TimeLimit => "time limit",
            Termination::RearReversal => "rear reversal",
            Termination::Failed => "failed",
        }
    }

    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|t| t.name() == s)
    }
}

impl std::fmt::Display for Termination {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
