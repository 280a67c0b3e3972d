//! Which arithmetic an analysis follows: the corrected one (spec §5) or the 1974 program's,
//! defects included (spec §6). A leaf: every layer may name it.

use serde::{Deserialize, Serialize};

/// Which arithmetic the covariance analysis (and LOOK1's obliquity) follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// The corrected analysis (default; spec §5).
    #[default]
    Corrected,
    /// The 1974 program's arithmetic exactly, defects included (spec §6).
    Seed1974,
}
