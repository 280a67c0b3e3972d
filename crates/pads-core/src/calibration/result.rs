//! What a calibration run returns: per-state observability, the information analysis, the
//! split of the attitude error by source, the σ(t) history and the replay trace.

use super::config::CalibrationConfig;
use super::model::{Mat18, Vec18};
use crate::covariance::PerformanceMeasures;
use serde::{Deserialize, Serialize};

/// The calibration groups.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum CalibrationGroup {
    /// δS₁..δS₃.
    GyroScaleFactor,
    /// δM₁₂..δM₃₂.
    GyroMisalignment,
    /// φ₁..φ₃.
    TrackerMisalignment,
}

/// Observability of one calibration state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct StateObservability {
    /// State index (0–17, module doc).
    pub index: usize,
    /// Name.
    pub state: String,
    /// Its group.
    pub group: CalibrationGroup,
    /// Unit of the σ fields ("ppm" or "arcsec").
    pub unit: String,
    /// Prior 1σ, in `unit`.
    pub prior_sigma: f64,
    /// 1σ at the end of the run without any sighting (prior and stability walk), in `unit`.
    pub open_loop_sigma: f64,
    /// 1σ at the end of the run, in `unit`.
    pub final_sigma: f64,
    /// final / open-loop (1 for a state with zero prior and walk).
    pub sigma_ratio: f64,
    /// Smallest σ(t)/σ_open(t) over the updates (σ_open(t) = √(prior² + q·t)): how well the
    /// sightings determined the state at best (with a stability walk the knowledge decays
    /// again after a manoeuvre).
    pub best_sigma_ratio: f64,
    /// Time of `best_sigma_ratio`, s.
    pub best_ratio_t_s: f64,
    /// `best_sigma_ratio` < [`OBSERVABLE_RATIO`](super::OBSERVABLE_RATIO).
    pub observable: bool,
}

/// An analytic null direction of the constant-rate model and its residual in the information.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct NullDirectionCheck {
    /// What it is.
    pub direction: String,
    /// ‖J̃ñ‖/(λ_max‖ñ‖) in prior-scaled coordinates: ~1e-15 when the direction is unobservable.
    pub relative_residual: f64,
}

/// The information the sightings carry, without process noise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct InformationAnalysis {
    /// Eigenvalues of D·J·D (J = Σ Φᵀhhᵀ/r Φ from t = 0, D = diag of the prior σ, 1 where
    /// zero), largest first: information relative to the prior per direction.
    pub scaled_eigenvalues: Vec<f64>,
    /// Number of eigenvalues above [`RANK_TOLERANCE`](super::RANK_TOLERANCE) × the largest.
    pub rank: usize,
    /// Number of unobservable directions (18 − rank).
    pub unobservable_directions: usize,
    /// The 12 null directions of the constant-rate model and their residuals.
    pub null_checks: Vec<NullDirectionCheck>,
}

/// RMS attitude σ over the window by source, arcsec per axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CalibrationContributions {
    /// Initial attitude and bias uncertainty.
    pub initial_uncertainty_arcsec: [f64; 3],
    /// Tracker measurement noise.
    pub tracker_noise_arcsec: [f64; 3],
    /// Gyro angle random walk.
    pub gyro_angle_random_walk_arcsec: [f64; 3],
    /// Gyro rate random walk.
    pub gyro_rate_random_walk_arcsec: [f64; 3],
    /// Gyro scale factors (prior and stability).
    pub gyro_scale_factor_arcsec: [f64; 3],
    /// Gyro misalignments (prior and stability).
    pub gyro_misalignment_arcsec: [f64; 3],
    /// Tracker misalignment (prior and stability).
    pub tracker_misalignment_arcsec: [f64; 3],
    /// RMS of the total σ (the RSS of the seven above).
    pub total_rms_arcsec: [f64; 3],
}

/// One sample of the σ(t) history (post-update).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CalibrationSample {
    /// Time, s.
    pub t_s: f64,
    /// Attitude σ, arcsec.
    pub attitude_sigma_arcsec: [f64; 3],
    /// Bias σ, °/h.
    pub bias_sigma_deg_per_h: [f64; 3],
    /// Scale-factor σ, ppm.
    pub scale_factor_sigma_ppm: [f64; 3],
    /// Misalignment σ (M12, M13, M21, M23, M31, M32), arcsec.
    pub misalignment_sigma_arcsec: [f64; 6],
    /// Tracker misalignment σ, arcsec.
    pub tracker_misalignment_sigma_arcsec: [f64; 3],
}

/// A sighting skipped because it fell inside a manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SkippedSighting {
    /// Time, s.
    pub t_s: f64,
    /// Index of the manoeuvre.
    pub maneuver_index: usize,
}

/// Result of a calibration run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CalibrationResult {
    /// The configuration used.
    pub config: CalibrationConfig,
    /// The 12 calibration states.
    pub states: Vec<StateObservability>,
    /// The threshold of `observable`.
    pub observable_ratio_threshold: f64,
    /// The information analysis.
    pub information: InformationAnalysis,
    /// Attitude performance measures over the window.
    pub performance: PerformanceMeasures,
    /// Attitude σ at the end, arcsec.
    pub final_attitude_sigma_arcsec: [f64; 3],
    /// Bias σ at the end, °/h.
    pub final_bias_sigma_deg_per_h: [f64; 3],
    /// RMS σ by source.
    pub contributions: CalibrationContributions,
    /// σ(t) of the calibration states (decimated to at most the requested points).
    pub history: Vec<CalibrationSample>,
    /// Updates processed.
    pub updates: usize,
    /// Sightings skipped inside manoeuvres.
    pub skipped_sightings: Vec<SkippedSighting>,
    /// Remarks.
    pub notes: Vec<String>,
}

/// One scalar update of a trace.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceUpdate {
    /// Measurement row over the 18 states.
    pub h: Vec18,
    /// Noise variance, arcsec².
    pub r_arcsec2: f64,
    /// Gain.
    pub k: Vec18,
}

/// One step of a trace: propagate with Φ, Q, then the scalar updates.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceStep {
    /// Time of the updates, s.
    pub t_s: f64,
    /// Φ of the interval before.
    pub phi: Mat18,
    /// Q of the interval before (all sources).
    pub q: Mat18,
    /// The updates.
    pub updates: Vec<TraceUpdate>,
    /// Covariance after the updates.
    pub p_post: Mat18,
}

/// Replay data of a calibration run.
#[derive(Debug, Clone, PartialEq)]
pub struct CalibrationTrace {
    /// P₀.
    pub p0: Mat18,
    /// Steps.
    pub steps: Vec<TraceStep>,
    /// Covariance at the end of the run.
    pub p_final: Mat18,
}
