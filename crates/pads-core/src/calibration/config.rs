//! The calibration filter's configuration: priors, stabilities, manoeuvres, run options, and
//! the bounds on a run's size.

use serde::{Deserialize, Serialize};

/// Derived default scale-factor stability (module doc), ppm/√h.
pub const DEFAULT_SCALE_FACTOR_STABILITY: f64 = 86.4;
/// Derived default misalignment stability (module doc), arcsec/√h.
pub const DEFAULT_MISALIGNMENT_STABILITY: f64 = 8.91;
/// Default scale-factor prior, ppm.
pub const DEFAULT_SCALE_FACTOR_SIGMA: f64 = 100.0;
/// Default misalignment prior, arcsec.
pub const DEFAULT_MISALIGNMENT_SIGMA: f64 = 20.0;
/// Default tracker misalignment prior, arcsec.
pub const DEFAULT_TRACKER_SIGMA: f64 = 1.0;

/// Largest number of manoeuvres.
pub const MAX_MANEUVERS: usize = 50;
/// Largest number of turns of all manoeuvres together (each turn is ~1600 RK4 sub-steps and
/// as many grid points: ~1 MB and a few ms per turn).
pub const MAX_TOTAL_TURNS: u32 = 60;
/// Largest number of updates of one calibration run (18-state: ~0.1 ms each).
pub const MAX_CALIBRATION_UPDATES: usize = 50_000;
/// Final σ / open-loop σ below which a state counts as observable: the sightings then carry
/// at least three times the information of the prior (and of the walk) about it.
pub const OBSERVABLE_RATIO: f64 = 0.5;
/// Eigenvalues of the prior-scaled information below this fraction of the largest count as
/// zero (unobservable directions).
pub const RANK_TOLERANCE: f64 = 1e-9;
/// Default number of samples of the calibration σ(t) history.
pub const DEFAULT_HISTORY_POINTS: usize = 1000;

/// A body axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Axis {
    /// x (roll).
    Roll,
    /// y (pitch).
    Pitch,
    /// z (yaw).
    Yaw,
}

impl Axis {
    /// 0, 1, 2.
    pub fn index(&self) -> usize {
        match self {
            Self::Roll => 0,
            Self::Pitch => 1,
            Self::Yaw => 2,
        }
    }
}

/// A validated manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Maneuver {
    /// Start, s.
    pub start_s: f64,
    /// End (start + 360°·turns/rate), s.
    pub end_s: f64,
    /// Axis.
    pub axis: Axis,
    /// Rate, deg/s.
    pub rate_deg_per_s: f64,
    /// Full turns.
    pub turns: u32,
}

/// A validated calibration section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CalibrationConfig {
    /// Prior 1σ scale factor, ppm.
    pub gyro_scale_factor_sigma_ppm: f64,
    /// Prior 1σ misalignment, arcsec.
    pub gyro_misalignment_sigma_arcsec: f64,
    /// Prior 1σ tracker misalignment, arcsec.
    pub tracker_misalignment_sigma_arcsec: f64,
    /// Scale-factor random walk, ppm/√h.
    pub gyro_scale_factor_stability_ppm_per_sqrt_h: f64,
    /// Misalignment random walk, arcsec/√h.
    pub gyro_misalignment_stability_arcsec_per_sqrt_h: f64,
    /// Tracker misalignment random walk, arcsec/√h.
    pub tracker_misalignment_stability_arcsec_per_sqrt_h: f64,
    /// Manoeuvres in time order.
    pub maneuvers: Vec<Maneuver>,
}

impl Default for CalibrationConfig {
    fn default() -> Self {
        Self {
            gyro_scale_factor_sigma_ppm: DEFAULT_SCALE_FACTOR_SIGMA,
            gyro_misalignment_sigma_arcsec: DEFAULT_MISALIGNMENT_SIGMA,
            tracker_misalignment_sigma_arcsec: DEFAULT_TRACKER_SIGMA,
            gyro_scale_factor_stability_ppm_per_sqrt_h: DEFAULT_SCALE_FACTOR_STABILITY,
            gyro_misalignment_stability_arcsec_per_sqrt_h: DEFAULT_MISALIGNMENT_STABILITY,
            tracker_misalignment_stability_arcsec_per_sqrt_h: 0.0,
            maneuvers: Vec::new(),
        }
    }
}

/// Options of a calibration run that are not part of the scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationOptions {
    /// κ (default physical, for every schedule; see
    /// [`crate::covariance::RunOptions::coupling_sign`]).
    pub coupling_sign: f64,
    /// Largest number of samples of the σ(t) history (0: none).
    pub history_points: usize,
    /// Whether to keep the replay trace (Φ, Q, rows and gains of every step).
    pub trace: bool,
}

impl Default for CalibrationOptions {
    fn default() -> Self {
        Self {
            coupling_sign: crate::covariance::dynamics::PHYSICAL_COUPLING_SIGN,
            history_points: DEFAULT_HISTORY_POINTS,
            trace: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default stabilities reproduce report Table 3-2's 0.9″ and 0.45″ as the change over
    /// 20 minutes times the orbit motion in 20 minutes (printed to 3 figures: 0.5 % tolerance).
    #[test]
    fn default_stabilities_reproduce_table_3_2() {
        let w0 = 7.292_115e-5; // GEO, rad/s
        let t = 1200.0;
        let change_20min = |q_per_sqrt_h: f64| q_per_sqrt_h * (t / 3600.0f64).sqrt();
        let sf = change_20min(DEFAULT_SCALE_FACTOR_STABILITY)
            * 1e-6
            * w0
            * t
            * crate::units::ARCSEC_PER_RAD;
        let mis = change_20min(DEFAULT_MISALIGNMENT_STABILITY) * w0 * t;
        assert!((sf - 0.9).abs() < 0.005 * 0.9, "{sf}");
        assert!((mis - 0.45).abs() < 0.005 * 0.45, "{mis}");
    }
}
