//! In-flight calibration: an extended covariance analysis with gyro scale factors, gyro
//! misalignments and the tracker misalignment as filter states (report §2.1: "in-flight
//! calibration may be utilized to determine compensation for systematic errors").
//!
//! # State (18, this order)
//!
//! | index | state | unit |
//! |---|---|---|
//! | 0–5 | δθ₁, δb₁, δθ₂, δb₂, δθ₃, δb₃ — the 6 states of [`crate::covariance`], same order and signs | arcsec, arcsec/s |
//! | 6–8 | δS₁, δS₂, δS₃ — gyro scale-factor errors (diagonal of the gyro input-axis matrix) | ppm |
//! | 9–14 | δM₁₂, δM₁₃, δM₂₁, δM₂₃, δM₃₁, δM₃₂ — gyro misalignments (its off-diagonal elements; δMᵢⱼ puts rate about axis j into gyro i) | arcsec |
//! | 15–17 | φ₁, φ₂, φ₃ — small rotation of the tracker frame relative to the body | arcsec |
//!
//! 18 = 6 + 3 + 6 + 3: every first-order error of a gyro triad's input axes (a general 3×3
//! matrix I + δS + δM; the symmetric/antisymmetric split of δM into non-orthogonality and a
//! rotation of the triad is left to the user: both are in the six elements) and of the
//! tracker mount.
//!
//! # Dynamics
//!
//! The attitude error δθ is expressed in the body frame; the gyros measure
//! ω_m = (I + δS + δM)ω + b + v, so the gyro errors enter exactly like the bias, with the
//! body rate ω(t):
//!
//!   δθ̇ = −ω×δθ − δb − (δS + δM)ω − v,  δḃ = u,  δṠ = w_S,  δṀ = w_M,  φ̇ = w_φ,
//!
//! v, u the gyro noises of [`crate::covariance::dynamics`] and w_S, w_M, w_φ white (the
//! "stability" random walks). For the earth-pointing spacecraft ω = (0, −κω₀, 0): the rate
//! whose −ω×δθ term is the κω₀ roll/yaw coupling of the 6-state dynamics, physically κ = −1
//! (+ω₀ about y_r = +h of spec §2) for every schedule (κ =
//! [`CalibrationOptions::coupling_sign`]; +1, the report's pitch rate −ω₀ about its y = −h, is
//! wrong in this frame and, through a pitch manoeuvre, wrong by a large factor: the body turns
//! at ρ + ω₀, not ρ − ω₀; the nonlinear simulation shows it). Without manoeuvres the 6-state
//! part of Φ and Q is exactly that of [`crate::covariance::dynamics`] (tested to 1e-10).
//!
//! During a calibration manoeuvre (full turns at rate ρ about a body axis a) the body rate is
//! ω = ρa + C(φ)ω_r with φ = ρ(t − t₀), and Φ, Q are integrated numerically ([`model`]: RK4,
//! ≤ 0.004 rad of rotation per sub-step). After whole turns the body is back at its nominal
//! attitude, so the measurement rows are unchanged; sightings that fall inside a manoeuvre are
//! skipped (and reported).
//!
//! # Measurements
//!
//! Each scalar row of the tracker model (`h_theta` of [`MeasurementModel`]) measures the
//! attitude the tracker sees, body attitude plus its misalignment: z = hᵀ(δθ + φ) + n, so the
//! tracker columns equal the attitude columns.
//!
//! # Observability (what the analysis shows)
//!
//! At constant orbit rate ω = (0, w, 0) only three gyro combinations enter the dynamics:
//! δS₂ (pitch scale factor), δM₁₂ and δM₃₂ (pitch rate into roll and yaw), each exactly a
//! constant bias (δb₂ + k_s w δS₂, δb₁ + wδM₁₂, δb₃ + wδM₃₂; k_s = 1e-6 rad/ppm in arcsec):
//! indistinguishable from it. The six others are not excited at all. The tracker misalignment
//! is indistinguishable from a constant attitude offset: (δθ = d, φ = −d, δb = −ω×d) is a
//! null direction (for pitch δb = 0; for roll and yaw a bias of w|d|). [`CalibrationResult`]
//! reports, besides the σ ratios, the eigenvalues of the prior-scaled information matrix and
//! the residual of each of these 12 analytic null vectors in it. A manoeuvre about an axis
//! makes the scale factor of that axis and the misalignments coupling its rate into the other
//! two gyros observable; the tracker misalignment stays unobservable without an external
//! attitude reference.
//!
//! # Contributions and the budget
//!
//! The attitude estimation error splits exactly into independent sources by propagating each
//! source alone through the run's gains (as [`crate::budget`] does): initial attitude/bias
//! uncertainty, tracker noise, angle random walk, rate random walk, and the three calibration
//! groups (each its prior plus its stability walk). Their RMS over the performance window RSS
//! to the RMS of the total. With a `calibration` section the budget's "alignment stability",
//! "scale factor stability" and "tracker alignment" rows take these values.
//!
//! # Defaults
//!
//! Report Table 3-2 gives alignment stability 0.45″ and scale-factor stability 0.9″ as a
//! "uniform change over 20 minutes": the attitude error δ·ω₀T that a parameter change δ makes
//! over T = 1200 s at the (GEO) orbit rate ω₀ = 7.2921e-5 rad/s (ω₀T = 0.0875 rad = 18 050″).
//! Hence δ_S = 0.9″/18 050″ = 49.9 ppm and δ_M = 0.45″/0.0875 = 5.14″ per 20 minutes. As a
//! random walk with that 1σ change over 20 minutes, q = δ/√(1/3 h): 86.4 ppm/√h and
//! 8.91″/√h ([`DEFAULT_SCALE_FACTOR_STABILITY`], [`DEFAULT_MISALIGNMENT_STABILITY`]; a test
//! re-derives them). Priors: 100 ppm and 20″ (a gyro package after ground calibration and
//! launch), tracker-to-body 1″ (assumed: the report carries no tracker alignment row; its
//! 0.44″ "bias" row covers the tracker's electronics). The tracker misalignment walk defaults
//! to 0: an unobservable random walk grows without bound (√t), which is a statement about the
//! run length, not about the system; set it to see that growth.
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

pub mod model;

use self::model::{
    ExtendedDynamics, IDX_MISALIGNMENT, IDX_SCALE_FACTOR, IDX_TRACKER, IntervalModel,
    ManeuverSegment, Mat18, N, STATE_NAMES, STATE_UNITS, Vec18,
};
use super::dynamics::{IDX_BIAS, IDX_THETA};
use super::measurement::MeasurementModel;
use super::{PerformanceMeasures, Schedule, validate_schedule};
use crate::error::{PadsError, ScenarioError};
use crate::scenario::ResolvedScenario;
use crate::scenario::rules::{FieldRule, check_or_default, json_number};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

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

/// `calibration.gyro_scale_factor_sigma_ppm`.
pub const SCALE_FACTOR_SIGMA: FieldRule = FieldRule::range(
    "calibration.gyro_scale_factor_sigma_ppm",
    "ppm",
    0.0,
    100_000.0,
    "100",
    "prior 1σ gyro scale-factor error, every axis",
);
/// `calibration.gyro_misalignment_sigma_arcsec`.
pub const MISALIGNMENT_SIGMA: FieldRule = FieldRule::range(
    "calibration.gyro_misalignment_sigma_arcsec",
    "arcsec",
    0.0,
    36_000.0,
    "20",
    "prior 1σ of each of the six gyro input-axis misalignments",
);
/// `calibration.tracker_misalignment_sigma_arcsec`.
pub const TRACKER_SIGMA: FieldRule = FieldRule::range(
    "calibration.tracker_misalignment_sigma_arcsec",
    "arcsec",
    0.0,
    36_000.0,
    "1",
    "prior 1σ tracker-to-body misalignment per axis",
);
/// `calibration.gyro_scale_factor_stability_ppm_per_sqrt_h`.
pub const SCALE_FACTOR_STABILITY: FieldRule = FieldRule::range(
    "calibration.gyro_scale_factor_stability_ppm_per_sqrt_h",
    "ppm/√h",
    0.0,
    100_000.0,
    "86.4",
    "scale-factor random walk (default: report Table 3-2's 0.9″ over 20 min at the orbit rate)",
);
/// `calibration.gyro_misalignment_stability_arcsec_per_sqrt_h`.
pub const MISALIGNMENT_STABILITY: FieldRule = FieldRule::range(
    "calibration.gyro_misalignment_stability_arcsec_per_sqrt_h",
    "arcsec/√h",
    0.0,
    36_000.0,
    "8.91",
    "misalignment random walk (default: report Table 3-2's 0.45″ over 20 min at the orbit rate)",
);
/// `calibration.tracker_misalignment_stability_arcsec_per_sqrt_h`.
pub const TRACKER_STABILITY: FieldRule = FieldRule::range(
    "calibration.tracker_misalignment_stability_arcsec_per_sqrt_h",
    "arcsec/√h",
    0.0,
    36_000.0,
    "0",
    "tracker misalignment random walk (unobservable: grows as √t)",
);
/// `calibration.maneuvers[].start_s`.
pub const MANEUVER_START: FieldRule = FieldRule::range(
    "calibration.maneuvers[].start_s",
    "s",
    0.0,
    864_000.0,
    "—",
    "start of a calibration manoeuvre; in time order, not overlapping, ending within filter.duration_s",
);
/// `calibration.maneuvers[].rate_deg_per_s`.
pub const MANEUVER_RATE: FieldRule = FieldRule::range(
    "calibration.maneuvers[].rate_deg_per_s",
    "deg/s",
    -10.0,
    10.0,
    "—",
    "rotation rate about the manoeuvre axis (axis: roll, pitch or yaw), either sense; |x| ≥ 0.001",
);
/// Smallest |rate| of a manoeuvre, deg/s (a whole turn then takes 4 days).
pub const MIN_MANEUVER_RATE_DEG_PER_S: f64 = 0.001;
/// `calibration.maneuvers[].turns`.
pub const MANEUVER_TURNS: FieldRule = FieldRule::range(
    "calibration.maneuvers[].turns",
    "",
    1.0,
    20.0,
    "1",
    "full rotations (the spacecraft ends at its nominal attitude)",
)
.whole();

/// The rules of the calibration section.
pub const RULES: &[&FieldRule] = &[
    &SCALE_FACTOR_SIGMA,
    &MISALIGNMENT_SIGMA,
    &TRACKER_SIGMA,
    &SCALE_FACTOR_STABILITY,
    &MISALIGNMENT_STABILITY,
    &TRACKER_STABILITY,
    &MANEUVER_START,
    &MANEUVER_RATE,
    &MANEUVER_TURNS,
];

/// A body axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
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

/// One calibration manoeuvre as written.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ManeuverInput {
    /// Start, s from the start of the run.
    pub start_s: f64,
    /// Rotation axis.
    pub axis: Axis,
    /// Rate, deg/s.
    pub rate_deg_per_s: f64,
    /// Full turns (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turns: Option<f64>,
}

/// The calibration section of a scenario.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationInput {
    /// Prior 1σ scale factor, ppm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gyro_scale_factor_sigma_ppm: Option<f64>,
    /// Prior 1σ misalignment, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gyro_misalignment_sigma_arcsec: Option<f64>,
    /// Prior 1σ tracker misalignment, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracker_misalignment_sigma_arcsec: Option<f64>,
    /// Scale-factor random walk, ppm/√h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gyro_scale_factor_stability_ppm_per_sqrt_h: Option<f64>,
    /// Misalignment random walk, arcsec/√h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gyro_misalignment_stability_arcsec_per_sqrt_h: Option<f64>,
    /// Tracker misalignment random walk, arcsec/√h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracker_misalignment_stability_arcsec_per_sqrt_h: Option<f64>,
    /// Calibration manoeuvres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub maneuvers: Option<Vec<ManeuverInput>>,
}

/// A validated manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Maneuver {
    /// Start, s.
    pub start_s: f64,
    /// End (start + 360°·turns/|rate|), s.
    pub end_s: f64,
    /// Axis.
    pub axis: Axis,
    /// Rate, deg/s (the sign is the sense of rotation about the axis).
    pub rate_deg_per_s: f64,
    /// Full turns.
    pub turns: u32,
}

/// A validated calibration section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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

impl CalibrationInput {
    /// Validates the section (manoeuvres must end within `duration_s`, the run length) and
    /// applies defaults; errors are pushed to `errors`.
    pub fn resolve(&self, duration_s: f64, errors: &mut Vec<ScenarioError>) -> CalibrationConfig {
        let d = CalibrationConfig::default();
        let mut c = CalibrationConfig {
            gyro_scale_factor_sigma_ppm: check_or_default(
                &SCALE_FACTOR_SIGMA,
                self.gyro_scale_factor_sigma_ppm,
                d.gyro_scale_factor_sigma_ppm,
                errors,
            ),
            gyro_misalignment_sigma_arcsec: check_or_default(
                &MISALIGNMENT_SIGMA,
                self.gyro_misalignment_sigma_arcsec,
                d.gyro_misalignment_sigma_arcsec,
                errors,
            ),
            tracker_misalignment_sigma_arcsec: check_or_default(
                &TRACKER_SIGMA,
                self.tracker_misalignment_sigma_arcsec,
                d.tracker_misalignment_sigma_arcsec,
                errors,
            ),
            gyro_scale_factor_stability_ppm_per_sqrt_h: check_or_default(
                &SCALE_FACTOR_STABILITY,
                self.gyro_scale_factor_stability_ppm_per_sqrt_h,
                d.gyro_scale_factor_stability_ppm_per_sqrt_h,
                errors,
            ),
            gyro_misalignment_stability_arcsec_per_sqrt_h: check_or_default(
                &MISALIGNMENT_STABILITY,
                self.gyro_misalignment_stability_arcsec_per_sqrt_h,
                d.gyro_misalignment_stability_arcsec_per_sqrt_h,
                errors,
            ),
            tracker_misalignment_stability_arcsec_per_sqrt_h: check_or_default(
                &TRACKER_STABILITY,
                self.tracker_misalignment_stability_arcsec_per_sqrt_h,
                d.tracker_misalignment_stability_arcsec_per_sqrt_h,
                errors,
            ),
            maneuvers: Vec::new(),
        };
        let list = self.maneuvers.as_deref().unwrap_or(&[]);
        if list.len() > MAX_MANEUVERS {
            errors.push(ScenarioError::new(
                "calibration.maneuvers",
                format!("{} entries", list.len()),
                format!("at most {MAX_MANEUVERS} entries"),
                "too many manoeuvres",
            ));
            return c;
        }
        let mut previous_end: Option<(usize, f64)> = None;
        for (i, m) in list.iter().enumerate() {
            let path = format!("calibration.maneuvers[{i}]");
            let start = MANEUVER_START.check_at(&format!("{path}.start_s"), m.start_s);
            let rate = MANEUVER_RATE.check_at(&format!("{path}.rate_deg_per_s"), m.rate_deg_per_s);
            let turns = MANEUVER_TURNS.check_at(&format!("{path}.turns"), m.turns.unwrap_or(1.0));
            let rate = rate.and_then(|r| {
                if r.abs() >= MIN_MANEUVER_RATE_DEG_PER_S {
                    Ok(r)
                } else {
                    Err(ScenarioError::new(
                        format!("{path}.rate_deg_per_s"),
                        json_number(r),
                        format!("{MIN_MANEUVER_RATE_DEG_PER_S} ≤ |x| ≤ 10 deg/s (either sense)",),
                        "out of range",
                    ))
                }
            });
            let (start, rate, turns) = match (start, rate, turns) {
                (Ok(s), Ok(r), Ok(t)) => (s, r, t),
                (s, r, t) => {
                    for e in [s.err(), r.err(), t.err()].into_iter().flatten() {
                        errors.push(e);
                    }
                    continue;
                }
            };
            let end = start + 360.0 * turns / rate.abs();
            if let Some((j, e)) = previous_end {
                if start < e {
                    errors.push(ScenarioError::new(
                        format!("{path}.start_s"),
                        json_number(start),
                        format!(
                            "≥ the end of calibration.maneuvers[{j}] ({})",
                            json_number(e)
                        ),
                        "manoeuvres must be in time order and not overlap",
                    ));
                }
            }
            if end > duration_s {
                errors.push(ScenarioError::new(
                    format!("{path}.start_s"),
                    json_number(start),
                    format!(
                        "a manoeuvre ending ({} s) within filter.duration_s ({})",
                        json_number(end),
                        json_number(duration_s)
                    ),
                    "manoeuvre outside the run",
                ));
            }
            previous_end = Some((i, end));
            c.maneuvers.push(Maneuver {
                start_s: start,
                end_s: end,
                axis: m.axis,
                rate_deg_per_s: rate,
                turns: turns as u32,
            });
        }
        let total: u32 = c.maneuvers.iter().map(|m| m.turns).sum();
        if total > MAX_TOTAL_TURNS {
            errors.push(ScenarioError::new(
                "calibration.maneuvers",
                format!("{total} turns in all"),
                format!("at most {MAX_TOTAL_TURNS} turns in all"),
                "too many turns",
            ));
        }
        c
    }
}

/// Options of a calibration run that are not part of the scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationOptions {
    /// κ (default physical; see [`crate::covariance::RunOptions::coupling_sign`]).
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

/// The calibration groups.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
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
    /// `best_sigma_ratio` < [`OBSERVABLE_RATIO`].
    pub observable: bool,
}

/// An analytic null direction of the constant-rate model and its residual in the information.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NullDirectionCheck {
    /// What it is.
    pub direction: String,
    /// ‖J̃ñ‖/(λ_max‖ñ‖) in prior-scaled coordinates: ~1e-15 when the direction is unobservable.
    pub relative_residual: f64,
}

/// The information the sightings carry, without process noise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InformationAnalysis {
    /// Eigenvalues of D·J·D (J = Σ Φᵀhhᵀ/r Φ from t = 0, D = diag of the prior σ, 1 where
    /// zero), largest first: information relative to the prior per direction.
    pub scaled_eigenvalues: Vec<f64>,
    /// Number of eigenvalues above [`RANK_TOLERANCE`] × the largest.
    pub rank: usize,
    /// Number of unobservable directions (18 − rank).
    pub unobservable_directions: usize,
    /// The 12 null directions of the constant-rate model and their residuals.
    pub null_checks: Vec<NullDirectionCheck>,
}

/// RMS attitude σ over the window by source, arcsec per axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
pub struct SkippedSighting {
    /// Time, s.
    pub t_s: f64,
    /// Index of the manoeuvre.
    pub maneuver_index: usize,
}

/// Result of a calibration run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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

/// Number of split sources (initial, tracker noise, ARW, RRW, scale factor, misalignment,
/// tracker misalignment).
const SOURCES: usize = 7;

/// The extended dynamics of a scenario and calibration config.
pub fn extended_dynamics(
    scenario: &ResolvedScenario,
    config: &CalibrationConfig,
    coupling_sign: f64,
) -> ExtendedDynamics {
    let per_sqrt_s = |x: f64| x / 60.0; // per √h → per √s
    ExtendedDynamics {
        sigma_v: scenario.gyro.sigma_v_arcsec_per_sqrt_s,
        sigma_u: scenario.gyro.sigma_u_arcsec_per_s3_2,
        orbit_rate_rad_s: scenario.orbit.rate_rad_s(),
        coupling_sign,
        scale_factor_walk_ppm_per_sqrt_s: per_sqrt_s(
            config.gyro_scale_factor_stability_ppm_per_sqrt_h,
        ),
        misalignment_walk_arcsec_per_sqrt_s: per_sqrt_s(
            config.gyro_misalignment_stability_arcsec_per_sqrt_h,
        ),
        tracker_walk_arcsec_per_sqrt_s: per_sqrt_s(
            config.tracker_misalignment_stability_arcsec_per_sqrt_h,
        ),
    }
}

/// Prior 1σ of each of the 18 states.
pub fn prior_sigmas(scenario: &ResolvedScenario, config: &CalibrationConfig) -> [f64; N] {
    let mut s = [0.0; N];
    for i in 0..3 {
        s[IDX_THETA[i]] = scenario.filter.initial_attitude_sigma_arcsec[i];
        s[IDX_BIAS[i]] = scenario.filter.initial_bias_sigma_deg_per_h;
        s[IDX_SCALE_FACTOR[i]] = config.gyro_scale_factor_sigma_ppm;
        s[IDX_TRACKER[i]] = config.tracker_misalignment_sigma_arcsec;
    }
    for &k in &IDX_MISALIGNMENT {
        s[k] = config.gyro_misalignment_sigma_arcsec;
    }
    s
}

/// The split source of each state's prior.
fn prior_source(k: usize) -> usize {
    match k {
        0..=5 => 0,
        6..=8 => 4,
        9..=14 => 5,
        _ => 6,
    }
}

/// The manoeuvres as propagation segments.
pub fn maneuver_segments(config: &CalibrationConfig) -> Vec<ManeuverSegment> {
    config
        .maneuvers
        .iter()
        .map(|m| ManeuverSegment {
            start_s: m.start_s,
            end_s: m.end_s,
            axis: m.axis.index(),
            rate_rad_s: m.rate_deg_per_s.to_radians(),
        })
        .collect()
}

/// The analytic null vectors of the constant-rate model (natural units), with their names.
pub fn null_vectors(d: &ExtendedDynamics) -> Vec<(String, Vec18)> {
    let w = d.reference_rate_rad_s()[1];
    let ks = model::ARCSEC_PER_S_PER_PPM_RAD_S;
    let mut out = Vec::new();
    let unit = |pairs: &[(usize, f64)]| {
        let mut v = Vec18::zeros();
        for &(i, x) in pairs {
            v[i] = x;
        }
        v
    };
    out.push((
        "pitch scale factor vs pitch bias (δS₂ = 1, δb₂ = −k_s·w)".to_string(),
        unit(&[(7, 1.0), (3, -ks * w)]),
    ));
    out.push((
        "M12 vs roll bias (δM₁₂ = 1, δb₁ = −w)".into(),
        unit(&[(9, 1.0), (1, -w)]),
    ));
    out.push((
        "M32 vs yaw bias (δM₃₂ = 1, δb₃ = −w)".into(),
        unit(&[(14, 1.0), (5, -w)]),
    ));
    for (k, name) in [
        (6, "roll scale factor (not excited)"),
        (8, "yaw scale factor (not excited)"),
        (10, "M13 (not excited)"),
        (11, "M21 (not excited)"),
        (12, "M23 (not excited)"),
        (13, "M31 (not excited)"),
    ] {
        out.push((name.into(), unit(&[(k, 1.0)])));
    }
    // (δθ = d, φ = −d, δb = −ω×d), ω = (0, w, 0): roll d = e₁ → δb₃ = w; yaw d = e₃ → δb₁ = −w.
    out.push((
        "tracker roll vs roll attitude + yaw bias (δθ₁ = 1, φ₁ = −1, δb₃ = w)".into(),
        unit(&[(0, 1.0), (15, -1.0), (5, w)]),
    ));
    out.push((
        "tracker pitch vs pitch attitude (δθ₂ = 1, φ₂ = −1)".into(),
        unit(&[(2, 1.0), (16, -1.0)]),
    ));
    out.push((
        "tracker yaw vs yaw attitude + roll bias (δθ₃ = 1, φ₃ = −1, δb₁ = −w)".into(),
        unit(&[(4, 1.0), (17, -1.0), (1, -w)]),
    ));
    out
}

/// Everything a run computes before assembly.
#[derive(Debug, Clone)]
pub struct RawCalibrationRun {
    /// Covariance at the end of the run.
    pub p_final: Mat18,
    /// Information matrix J (natural units) from t = 0.
    pub information: Mat18,
    /// Performance over the window.
    pub performance: PerformanceMeasures,
    /// Contributions.
    pub contributions: CalibrationContributions,
    /// Post-update samples (every update).
    pub samples: Vec<CalibrationSample>,
    /// Post-update σ per axis at each update and pre-update σ, arcsec (for comparisons).
    pub sigma_records: Vec<([f64; 3], [f64; 3])>,
    /// Updates processed.
    pub updates: usize,
    /// Sightings skipped.
    pub skipped: Vec<SkippedSighting>,
    /// Trace, when asked for.
    pub trace: Option<CalibrationTrace>,
}

/// Window integrals: ∫σ, ∫σ² of the total and ∫σ² per source.
#[derive(Debug, Clone, Copy, Default)]
struct Acc {
    sigma: [f64; 3],
    var: [f64; 3],
    var_src: [[f64; 3]; SOURCES],
}

/// The values integrated at one grid point: total σ, total variance, per-source variance.
#[derive(Clone, Copy)]
struct Sample {
    sigma: [f64; 3],
    var: [f64; 3],
    var_src: [[f64; 3]; SOURCES],
}

impl Sample {
    fn scaled_add(&self, acc: &mut Acc, f: f64) {
        for i in 0..3 {
            acc.sigma[i] += f * self.sigma[i];
            acc.var[i] += f * self.var[i];
            for s in 0..SOURCES {
                acc.var_src[s][i] += f * self.var_src[s][i];
            }
        }
    }

    fn lerp(a: &Sample, b: &Sample, x: f64) -> Sample {
        let l = |u: f64, v: f64| u + (v - u) * x;
        Sample {
            sigma: std::array::from_fn(|i| l(a.sigma[i], b.sigma[i])),
            var: std::array::from_fn(|i| l(a.var[i], b.var[i])),
            var_src: std::array::from_fn(|s| {
                std::array::from_fn(|i| l(a.var_src[s][i], b.var_src[s][i]))
            }),
        }
    }
}

fn sample_at(point: &model::GridPoint, p_src: &[Mat18; SOURCES]) -> Sample {
    let mut var_src = [[0.0; 3]; SOURCES];
    for s in 0..SOURCES {
        let p = p_src[s].as_slice(); // column-major, symmetric
        for i in 0..3 {
            let r = &point.phi_theta[i];
            let mut v = 0.0;
            for l in 0..N {
                if r[l] == 0.0 {
                    continue;
                }
                let col = &p[l * N..(l + 1) * N];
                let mut t = 0.0;
                for k in 0..N {
                    t += r[k] * col[k];
                }
                v += r[l] * t;
            }
            if s >= 2 {
                v += point.q_theta[s - 2][i];
            }
            var_src[s][i] = v;
        }
    }
    let var: [f64; 3] = std::array::from_fn(|i| (0..SOURCES).map(|s| var_src[s][i]).sum());
    Sample {
        sigma: var.map(|v| v.max(0.0).sqrt()),
        var,
        var_src,
    }
}

/// Integrates the interval starting at absolute `t0` over the window [w0, w1].
fn integrate_interval(
    iv: &IntervalModel,
    t0: f64,
    p_src: &[Mat18; SOURCES],
    w0: f64,
    w1: f64,
    acc: &mut Acc,
) {
    if t0 + iv.dt_s <= w0 || t0 >= w1 {
        return;
    }
    for seg in &iv.segments {
        let pts = &seg.points;
        let n = pts.len() - 1;
        let (ta, tb) = (t0 + pts[0].tau_s, t0 + pts[n].tau_s);
        if tb <= w0 || ta >= w1 {
            continue;
        }
        let samples: Vec<Sample> = pts.iter().map(|p| sample_at(p, p_src)).collect();
        if ta >= w0 && tb <= w1 && n % 2 == 0 {
            // Composite Simpson on the uniform sub-steps.
            let h = (tb - ta) / n as f64;
            for j in 0..=n {
                let wgt = if j == 0 || j == n {
                    1.0
                } else if j % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                samples[j].scaled_add(acc, wgt * h / 3.0);
            }
        } else {
            // Trapezoid on the sub-steps clipped to the window (one interval per boundary).
            for j in 0..n {
                let (t_j, t_k) = (t0 + pts[j].tau_s, t0 + pts[j + 1].tau_s);
                let (a, b) = (t_j.max(w0), t_k.min(w1));
                if b <= a {
                    continue;
                }
                let len = t_k - t_j;
                let sa = Sample::lerp(&samples[j], &samples[j + 1], (a - t_j) / len);
                let sb = Sample::lerp(&samples[j], &samples[j + 1], (b - t_j) / len);
                sa.scaled_add(acc, 0.5 * (b - a));
                sb.scaled_add(acc, 0.5 * (b - a));
            }
        }
    }
}

fn sigmas(p: &Mat18, idx: &[usize]) -> Vec<f64> {
    idx.iter().map(|&k| p[(k, k)].max(0.0).sqrt()).collect()
}

fn sample_of(t_s: f64, p: &Mat18) -> CalibrationSample {
    let a3 = |idx: &[usize; 3]| -> [f64; 3] {
        let v = sigmas(p, idx);
        [v[0], v[1], v[2]]
    };
    let m = sigmas(p, &IDX_MISALIGNMENT);
    CalibrationSample {
        t_s,
        attitude_sigma_arcsec: a3(&IDX_THETA),
        bias_sigma_deg_per_h: a3(&IDX_BIAS),
        scale_factor_sigma_ppm: a3(&IDX_SCALE_FACTOR),
        misalignment_sigma_arcsec: [m[0], m[1], m[2], m[3], m[4], m[5]],
        tracker_misalignment_sigma_arcsec: a3(&IDX_TRACKER),
    }
}

/// The extended covariance run behind [`run`].
pub fn run_raw(
    scenario: &ResolvedScenario,
    config: &CalibrationConfig,
    schedule: &Schedule,
    options: &CalibrationOptions,
) -> Result<RawCalibrationRun, PadsError> {
    validate_schedule(schedule)?;
    let duration = scenario.filter.duration_s;
    let updates_planned = schedule.updates_until(duration);
    if updates_planned > MAX_CALIBRATION_UPDATES {
        return Err(ScenarioError::new(
            "filter.duration_s",
            json_number(duration),
            format!(
                "a calibration run of at most {MAX_CALIBRATION_UPDATES} updates ({} sightings every {} s)",
                schedule.sightings.len(),
                json_number(schedule.period_s)
            ),
            format!("{updates_planned} updates: too many"),
        )
        .into());
    }
    let d = extended_dynamics(scenario, config, coupling_sign(schedule, options));
    // The scenario's tracker (gimbal angles with the encoder, or its fixed heads).
    let model = crate::covariance::tracker_model(scenario);
    let rows: Vec<Vec<(Vec18, f64)>> = schedule
        .sightings
        .iter()
        .map(|s| {
            let mut v = Vec::new();
            for row in &model.rows(s) {
                let mut h = Vec18::zeros();
                for i in 0..3 {
                    h[IDX_THETA[i]] = row.h_theta[i];
                    h[IDX_TRACKER[i]] = row.h_theta[i];
                }
                v.push((h, row.variance_arcsec2));
            }
            v
        })
        .collect();
    let segs = maneuver_segments(config);
    let prior = prior_sigmas(scenario, config);
    let mut p_src = [Mat18::zeros(); SOURCES];
    for k in 0..N {
        p_src[prior_source(k)][(k, k)] = prior[k] * prior[k];
    }
    let total = |p: &[Mat18; SOURCES]| p.iter().fold(Mat18::zeros(), |a, x| a + x);
    let mut trace = options.trace.then(|| CalibrationTrace {
        p0: total(&p_src),
        steps: Vec::new(),
        p_final: Mat18::zeros(),
    });
    let (w0, w1) = (scenario.filter.settle_s, duration);
    let mut acc = Acc::default();
    let mut cache: HashMap<u64, usize> = HashMap::new();
    let mut store: Vec<IntervalModel> = Vec::new();
    let mut phi_cum = Mat18::identity();
    let mut info = Mat18::zeros();
    let mut samples = Vec::new();
    let mut sigma_records = Vec::new();
    let mut skipped = Vec::new();
    let mut t_prev = 0.0;
    let n = schedule.sightings.len();

    let mut advance = |t_prev: f64,
                       t: f64,
                       p_src: &mut [Mat18; SOURCES],
                       acc: &mut Acc,
                       phi_cum: &mut Mat18|
     -> Option<(Mat18, Mat18)> {
        let dt = t - t_prev;
        if dt <= 0.0 {
            return None;
        }
        let overlaps = segs.iter().any(|m| m.start_s < t && m.end_s > t_prev);
        let owned;
        let iv: &IntervalModel = if overlaps {
            owned = d.interval(t_prev, t, &segs);
            &owned
        } else {
            let key = dt.to_bits();
            let idx = match cache.get(&key) {
                Some(&i) => i,
                None => {
                    store.push(d.interval(0.0, dt, &[]));
                    cache.insert(key, store.len() - 1);
                    store.len() - 1
                }
            };
            &store[idx]
        };
        integrate_interval(iv, t_prev, p_src, w0, w1, acc);
        for s in 0..SOURCES {
            let mut p = model::propagate_sparse(&p_src[s], &iv.phi_theta);
            if s >= 2 {
                p += iv.q[s - 2];
            }
            p_src[s] = (p + p.transpose()) * 0.5;
        }
        *phi_cum = model::left_multiply_sparse(phi_cum, &iv.phi_theta);
        Some((iv.phi, iv.q_total()))
    };

    let mut period = 0usize;
    'outer: loop {
        if n == 0 {
            break;
        }
        for k in 0..n {
            let t = period as f64 * schedule.period_s + schedule.sightings[k].t_s;
            if t > duration {
                break 'outer;
            }
            if let Some(mi) = segs.iter().position(|m| t >= m.start_s && t <= m.end_s) {
                skipped.push(SkippedSighting {
                    t_s: t,
                    maneuver_index: mi,
                });
                continue;
            }
            let pq = if t_prev < w0 && w0 < t {
                // Split at the window start so that both parts integrate by Simpson.
                let a = advance(t_prev, w0, &mut p_src, &mut acc, &mut phi_cum);
                let b = advance(w0, t, &mut p_src, &mut acc, &mut phi_cum);
                match (a, b) {
                    (Some((f1, q1)), Some((f2, q2))) => {
                        Some((f2 * f1, f2 * q1 * f2.transpose() + q2))
                    }
                    (x, None) | (None, x) => x,
                }
            } else {
                advance(t_prev, t, &mut p_src, &mut acc, &mut phi_cum)
            };
            let pre = sigmas(&total(&p_src), &IDX_THETA);
            let mut ups = Vec::new();
            for (h, r) in &rows[k] {
                let p = total(&p_src);
                let c = p * h;
                let s = h.dot(&c) + r;
                if s.is_nan() || s <= 0.0 {
                    continue;
                }
                let gain = c / s;
                for (src, ps) in p_src.iter_mut().enumerate() {
                    let cs = *ps * h;
                    let hph = h.dot(&cs);
                    let rs = if src == 1 { *r } else { 0.0 };
                    let mut np = *ps - gain * cs.transpose() - cs * gain.transpose()
                        + gain * gain.transpose() * (hph + rs);
                    np = (np + np.transpose()) * 0.5;
                    *ps = np;
                }
                let g = phi_cum.transpose() * h;
                info += g * g.transpose() / *r;
                ups.push(TraceUpdate {
                    h: *h,
                    r_arcsec2: *r,
                    k: gain,
                });
            }
            let p = total(&p_src);
            samples.push(sample_of(t, &p));
            let post = sigmas(&p, &IDX_THETA);
            sigma_records.push(([pre[0], pre[1], pre[2]], [post[0], post[1], post[2]]));
            if let Some(tr) = trace.as_mut() {
                let (phi, q) = pq.unwrap_or((Mat18::identity(), Mat18::zeros()));
                tr.steps.push(TraceStep {
                    t_s: t,
                    phi,
                    q,
                    updates: ups,
                    p_post: p,
                });
            }
            t_prev = t;
        }
        period += 1;
    }
    if t_prev < w0 && w0 < duration {
        advance(t_prev, w0, &mut p_src, &mut acc, &mut phi_cum);
        t_prev = w0;
    }
    advance(t_prev, duration, &mut p_src, &mut acc, &mut phi_cum);
    let p_final = total(&p_src);
    if let Some(tr) = trace.as_mut() {
        tr.p_final = p_final;
    }
    let window = w1 - w0;
    let performance = PerformanceMeasures::from_sums(&acc.sigma, &acc.var, w0, window);
    let rms = |s: usize| -> [f64; 3] {
        std::array::from_fn(|i| {
            if window > 0.0 {
                (acc.var_src[s][i] / window).max(0.0).sqrt()
            } else {
                0.0
            }
        })
    };
    let contributions = CalibrationContributions {
        initial_uncertainty_arcsec: rms(0),
        tracker_noise_arcsec: rms(1),
        gyro_angle_random_walk_arcsec: rms(2),
        gyro_rate_random_walk_arcsec: rms(3),
        gyro_scale_factor_arcsec: rms(4),
        gyro_misalignment_arcsec: rms(5),
        tracker_misalignment_arcsec: rms(6),
        total_rms_arcsec: performance.rms_sigma_arcsec,
    };
    Ok(RawCalibrationRun {
        p_final,
        information: info,
        performance,
        contributions,
        updates: samples.len(),
        samples,
        sigma_records,
        skipped,
        trace,
    })
}

/// σ of calibration state `k` (6–17) in a sample.
fn state_sigma(s: &CalibrationSample, k: usize) -> f64 {
    match k {
        6..=8 => s.scale_factor_sigma_ppm[k - 6],
        9..=14 => s.misalignment_sigma_arcsec[k - 9],
        15..=17 => s.tracker_misalignment_sigma_arcsec[k - 15],
        _ => f64::NAN,
    }
}

/// The information analysis of a run.
pub fn information_analysis(
    information: &Mat18,
    prior: &[f64; N],
    d: &ExtendedDynamics,
) -> InformationAnalysis {
    let scale: [f64; N] = std::array::from_fn(|i| if prior[i] > 0.0 { prior[i] } else { 1.0 });
    let dm = Mat18::from_diagonal(&Vec18::from_column_slice(&scale));
    let j = dm * information * dm;
    let j = (j + j.transpose()) * 0.5;
    let eig = j.symmetric_eigen();
    let mut ev: Vec<f64> = eig.eigenvalues.iter().copied().collect();
    ev.sort_by(|a, b| b.total_cmp(a));
    let max = ev.first().copied().unwrap_or(0.0).max(f64::MIN_POSITIVE);
    let rank = ev.iter().filter(|&&x| x > RANK_TOLERANCE * max).count();
    let null_checks = null_vectors(d)
        .into_iter()
        .map(|(name, n)| {
            let ns = Vec18::from_fn(|i, _| n[i] / scale[i]);
            NullDirectionCheck {
                direction: name,
                relative_residual: (j * ns).norm() / (max * ns.norm()),
            }
        })
        .collect();
    InformationAnalysis {
        scaled_eigenvalues: ev,
        rank,
        unobservable_directions: N - rank,
        null_checks,
    }
}

/// κ of a run: the options' (physical unless a test asks otherwise), for every schedule —
/// with a manoeuvre the σ depend on it even in the scan plane (the body turns at ρ + ω₀
/// physically, at ρ − ω₀ with the other sign).
fn coupling_sign(_schedule: &Schedule, options: &CalibrationOptions) -> f64 {
    options.coupling_sign
}

/// Runs the calibration analysis of `scenario` with `config` over `schedule`.
pub fn run(
    scenario: &ResolvedScenario,
    config: &CalibrationConfig,
    schedule: &Schedule,
    options: &CalibrationOptions,
) -> Result<CalibrationResult, PadsError> {
    let raw = run_raw(scenario, config, schedule, options)?;
    let d = extended_dynamics(scenario, config, coupling_sign(schedule, options));
    let prior = prior_sigmas(scenario, config);
    let walk = d.noise_densities();
    let duration = scenario.filter.duration_s;
    let states = (6..N)
        .map(|k| {
            let q: f64 = walk.iter().map(|w| w[k]).sum();
            let open = (prior[k] * prior[k] + q * duration).sqrt();
            let fin = raw.p_final[(k, k)].max(0.0).sqrt();
            let ratio = if open > 0.0 { fin / open } else { 1.0 };
            let mut best = (ratio, duration);
            for smp in &raw.samples {
                let open_t = (prior[k] * prior[k] + q * smp.t_s).sqrt();
                if open_t > 0.0 {
                    let r = state_sigma(smp, k) / open_t;
                    if r < best.0 {
                        best = (r, smp.t_s);
                    }
                }
            }
            StateObservability {
                index: k,
                state: STATE_NAMES[k].into(),
                group: match k {
                    6..=8 => CalibrationGroup::GyroScaleFactor,
                    9..=14 => CalibrationGroup::GyroMisalignment,
                    _ => CalibrationGroup::TrackerMisalignment,
                },
                unit: STATE_UNITS[k].into(),
                prior_sigma: prior[k],
                open_loop_sigma: open,
                final_sigma: fin,
                sigma_ratio: ratio,
                best_sigma_ratio: best.0,
                best_ratio_t_s: best.1,
                observable: best.0 < OBSERVABLE_RATIO,
            }
        })
        .collect();
    let information = information_analysis(&raw.information, &prior, &d);
    let stride = if options.history_points == 0 {
        usize::MAX
    } else {
        raw.samples.len().div_ceil(options.history_points).max(1)
    };
    let last = raw.samples.len().saturating_sub(1);
    let history = raw
        .samples
        .iter()
        .enumerate()
        .filter(|(i, _)| options.history_points > 0 && (i % stride == 0 || *i == last))
        .map(|(_, s)| s.clone())
        .collect();
    let mut notes = vec![
        "18-state extended filter: attitude, bias, 3 gyro scale factors, 6 gyro misalignments, \
         3 tracker misalignments; corrected arithmetic (spec §5) with numerically integrated Φ, Q"
            .to_string(),
        format!(
            "observable: σ(t) < {OBSERVABLE_RATIO} × the open-loop σ(t) (prior and stability \
             walk without sightings) at some update"
        ),
    ];
    notes.push(format!(
        "information of the sightings (no process noise): rank {} of 18; at constant orbit rate \
         the pitch scale factor and M12/M32 are indistinguishable from bias, the other six gyro \
         parameters are not excited, and the tracker misalignment is indistinguishable from an \
         attitude offset",
        information.rank
    ));
    if !config.maneuvers.is_empty() {
        notes.push(
            "whole-turn manoeuvres calibrate the scale factor of their axis; the misalignments \
             coupling the turn rate into the other gyros stay nearly unobservable (a whole turn \
             about a slightly tilted axis is still a whole turn: first-order response 2π·ω₀/ρ \
             per turn), and sightings during the turn are not modelled"
                .into(),
        );
    }
    if !raw.skipped.is_empty() {
        notes.push(format!(
            "{} sightings inside manoeuvres skipped",
            raw.skipped.len()
        ));
    }
    if scenario.fidelity == crate::scenario::Fidelity::Seed1974 {
        notes.push(
            "the scenario asks for the 1974 arithmetic; the calibration filter uses the corrected one"
                .into(),
        );
    }
    Ok(CalibrationResult {
        config: config.clone(),
        states,
        observable_ratio_threshold: OBSERVABLE_RATIO,
        information,
        performance: raw.performance,
        final_attitude_sigma_arcsec: std::array::from_fn(|i| {
            raw.p_final[(IDX_THETA[i], IDX_THETA[i])].max(0.0).sqrt()
        }),
        final_bias_sigma_deg_per_h: std::array::from_fn(|i| {
            raw.p_final[(IDX_BIAS[i], IDX_BIAS[i])].max(0.0).sqrt()
        }),
        contributions: raw.contributions,
        history,
        updates: raw.updates,
        skipped_sightings: raw.skipped,
        notes,
    })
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
        let sf =
            change_20min(DEFAULT_SCALE_FACTOR_STABILITY) * 1e-6 * w0 * t * model::ARCSEC_PER_RAD;
        let mis = change_20min(DEFAULT_MISALIGNMENT_STABILITY) * w0 * t;
        assert!((sf - 0.9).abs() < 0.005 * 0.9, "{sf}");
        assert!((mis - 0.45).abs() < 0.005 * 0.45, "{mis}");
    }

    /// Either sense of rotation is a manoeuvre; its length follows from |rate|; a rate below
    /// 0.001°/s in magnitude is refused naming the field.
    #[test]
    fn maneuver_rates_may_be_negative() {
        let input: CalibrationInput = serde_json::from_str(
            r#"{"maneuvers": [{"start_s": 100, "axis": "pitch", "rate_deg_per_s": -0.5, "turns": 2},
                {"start_s": 5000, "axis": "roll", "rate_deg_per_s": -0.0005},
                {"start_s": 6000, "axis": "roll", "rate_deg_per_s": -11}]}"#,
        )
        .unwrap();
        let mut errors = vec![];
        let c = input.resolve(86_400.0, &mut errors);
        assert_eq!(c.maneuvers[0].end_s, 100.0 + 1440.0);
        assert_eq!(c.maneuvers[0].rate_deg_per_s, -0.5);
        let fields: Vec<&str> = errors.iter().map(|e| e.field.as_str()).collect();
        assert_eq!(
            fields,
            [
                "calibration.maneuvers[1].rate_deg_per_s",
                "calibration.maneuvers[2].rate_deg_per_s"
            ],
            "{errors:?}"
        );
        assert!(errors[0].allowed.contains("|x|"), "{}", errors[0].allowed);
        assert_eq!(maneuver_segments(&c)[0].rate_rad_s, -0.5f64.to_radians());
    }

    #[test]
    fn maneuvers_are_validated() {
        let input: CalibrationInput = serde_json::from_str(
            r#"{"gyro_scale_factor_sigma_ppm": -1, "maneuvers": [
                {"start_s": 100, "axis": "roll", "rate_deg_per_s": 1},
                {"start_s": 200, "axis": "pitch", "rate_deg_per_s": 1},
                {"start_s": 1000, "axis": "yaw", "rate_deg_per_s": 20, "turns": 1.5},
                {"start_s": 80000, "axis": "yaw", "rate_deg_per_s": 0.01}]}"#,
        )
        .unwrap();
        let mut errors = vec![];
        let c = input.resolve(86_400.0, &mut errors);
        let fields: Vec<&str> = errors.iter().map(|e| e.field.as_str()).collect();
        assert_eq!(
            fields,
            [
                "calibration.gyro_scale_factor_sigma_ppm",
                "calibration.maneuvers[1].start_s",
                "calibration.maneuvers[2].rate_deg_per_s",
                "calibration.maneuvers[2].turns",
                "calibration.maneuvers[3].start_s",
            ],
            "{errors:?}"
        );
        assert_eq!(c.maneuvers[0].end_s, 460.0);
        let many: CalibrationInput = serde_json::from_str(
            r#"{"maneuvers": [{"start_s": 0, "axis": "roll", "rate_deg_per_s": 10, "turns": 20},
                {"start_s": 1000, "axis": "roll", "rate_deg_per_s": 10, "turns": 20},
                {"start_s": 2000, "axis": "roll", "rate_deg_per_s": 10, "turns": 20},
                {"start_s": 3000, "axis": "roll", "rate_deg_per_s": 10, "turns": 1}]}"#,
        )
        .unwrap();
        let mut errors = vec![];
        many.resolve(86_400.0, &mut errors);
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].field, "calibration.maneuvers");
        assert!(serde_json::from_str::<CalibrationInput>(r#"{"maneuvres": []}"#).is_err());
        assert!(
            serde_json::from_str::<CalibrationInput>(
                r#"{"maneuvers": [{"start_s": 0, "axis": "up", "rate_deg_per_s": 1}]}"#
            )
            .is_err()
        );
    }
}
