//! The tracker kinds: the single-axis gimbal of the report (with optional tracking passes), the
//! two-axis gimbal of its reference \[1\], and body-fixed heads — which one an analysis uses, and
//! the resolved configuration of each (the two-axis tracker's inner gimbal and policy, the fixed
//! heads, the single gimbal's passes).

use super::fixed_head::HeadConfig;
use super::two_axis::TwoAxisConfig;
use serde::{Deserialize, Serialize};

/// Which tracker the analysis uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum TrackerKind {
    /// Single-axis gimbal (the report's instrument).
    #[default]
    SingleGimbal,
    /// Two-axis gimbal seeking a star every update period.
    TwoAxis,
    /// Body-fixed heads giving full attitude.
    FixedHead,
}

impl TrackerKind {
    /// Every kind, in comparison order.
    pub const ALL: [TrackerKind; 3] = [Self::SingleGimbal, Self::TwoAxis, Self::FixedHead];

    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Self::SingleGimbal => "single_gimbal",
            Self::TwoAxis => "two_axis",
            Self::FixedHead => "fixed_head",
        }
    }
}

/// Most measurements of one tracking pass.
pub const MAX_MEASUREMENTS_PER_PASS: u32 = 20;
/// Most fixed heads.
pub const MAX_HEADS: usize = 4;

/// Tracking passes of the single gimbal.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PassConfig {
    /// Measurements per star crossing (1: the report's one sighting at the scan plane).
    pub measurements_per_pass: u32,
    /// Time between them, s (`None`: the pass duration / measurements_per_pass).
    pub pass_interval_s: Option<f64>,
}

/// The resolved tracker kinds of a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TrackerKinds {
    /// The kind the analysis uses.
    pub kind: TrackerKind,
    /// Tracking passes of the single gimbal.
    pub passes: PassConfig,
    /// The two-axis tracker (outer gimbal = the single-gimbal fields).
    pub two_axis: TwoAxisConfig,
    /// The fixed heads.
    pub heads: Vec<HeadConfig>,
}
