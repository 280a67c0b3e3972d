//! Covariance analysis of the attitude + gyro-bias Kalman filter — the report's PADSCO
//! (App. B), corrected and generalised (spec §5–7).
//!
//! State x = (δθ₁, δb₁, δθ₂, δb₂, δθ₃, δb₃) in the report's order: roll, pitch, yaw attitude
//! error (arcsec) about the orbit frame r (spec §2), each followed by its gyro-bias error
//! (arcsec/s = °/h). The run starts at t = 0 (the ascending node) with P₀ = diag(σθ₀², σb₀², …),
//! propagates to each sighting of the [`Schedule`] (repeated every period), updates, and ends at
//! `filter.duration_s`.
//!
//! Two arithmetics ([`Fidelity`]):
//! - **corrected** (default): exact closed-form Φ and Q ([`dynamics`], checked against Van Loan),
//!   the [`measurement`] rows of the single gimbal with the normalised along-scan row, the
//!   tracker's cross- and along-scan noises (gyro angle noise and quantisation added), Joseph-
//!   form scalar updates (`engine.rs`), and performance measures integrated over the exact
//!   propagated variance between updates (`integrate.rs`);
//! - **seed1974**: the original program's arithmetic, defects included (`seed1974.rs`, spec §6).
//!
//! Entry points: [`run`] / [`run_with`] on a [`CovarianceConfig`] and a [`Schedule`] (built from
//! availability, a tracker kind's choices or a user's list). Results are
//! serde-serialisable with unit-named fields; [`RunOptions::dense_points`] sets the size of the
//! plotting history. [`farrenkopf`] is the analytic single-axis steady state (spec §7).
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

pub mod dynamics;
internal_mod!(engine);
pub mod farrenkopf;
internal_mod!(integrate);
pub mod measurement;
pub mod schedule;
internal_mod!(seed1974);

pub use schedule::{Schedule, ScheduleSource, ScheduledSighting, UserSchedule, UserSighting};

use crate::error::{PadsError, ScenarioError, ValidationErrors};
use crate::fidelity::Fidelity;
use crate::gyro::GyroModel;
use crate::rules::json_number;
use serde::{Deserialize, Serialize};

/// The filter of a covariance run: its prior and its time window.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct FilterConfig {
    /// Initial 1σ attitude uncertainty per axis, arcsec.
    pub initial_attitude_sigma_arcsec: [f64; 3],
    /// Initial 1σ bias uncertainty, deg/h (= arcsec/s).
    pub initial_bias_sigma_deg_per_h: f64,
    /// Run length, s.
    pub duration_s: f64,
    /// Start of the performance-measure window, s.
    pub settle_s: f64,
}

impl FilterConfig {
    /// Report App. B.2 case 1: 10″ per axis, 0.05 °/h, 86 400 s, performance from 21 600 s.
    pub fn report_case1() -> Self {
        Self {
            initial_attitude_sigma_arcsec: [10.0; 3],
            initial_bias_sigma_deg_per_h: 0.05,
            duration_s: 86_400.0,
            settle_s: 21_600.0,
        }
    }
}

/// Everything a covariance run needs besides its schedule: the arithmetic, the error dynamics'
/// inputs (orbit rate, gyro noise), the filter's prior and window, and the tracker's measurement
/// model (gimbal angles with their noise, the fixed heads' frames).
#[derive(Debug, Clone, PartialEq)]
pub struct CovarianceConfig {
    /// Corrected arithmetic or the 1974 program's.
    pub fidelity: Fidelity,
    /// Orbit rate ω₀ of the local-vertical frame, rad/s.
    pub orbit_rate_rad_s: f64,
    /// The gyros.
    pub gyro: GyroModel,
    /// The filter's prior and window.
    pub filter: FilterConfig,
    /// The tracker's measurement model.
    pub tracker: measurement::TrackerModel,
}

/// Largest number of updates of one covariance run (keeps a browser responsive: ~0.1 s of
/// computation, ~30 MB of history).
pub const MAX_TOTAL_UPDATES: usize = 200_000;
/// Largest number of samples of the dense σ(t) history.
pub const MAX_DENSE_POINTS: usize = 100_000;
/// Default number of samples of the dense σ(t) history.
pub const DEFAULT_DENSE_POINTS: usize = 1000;

/// Options of a run that are not part of the scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Samples of the dense σ(t) history over [0, duration] (0: none; else 2 ..=
    /// [`MAX_DENSE_POINTS`]).
    pub dense_points: usize,
    /// The roll/yaw coupling sign κ of the corrected dynamics (default
    /// [`dynamics::PHYSICAL_COUPLING_SIGN`]; see the sign remark there). Another value is for
    /// showing what a wrong sign does.
    pub coupling_sign: f64,
    /// Whether to integrate the performance measures (default true; when false, the corrected
    /// mode's `mean_sigma_arcsec` and `rms_spread_arcsec` are zero — for timing the bare
    /// recursion).
    pub performance_measures: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            dense_points: DEFAULT_DENSE_POINTS,
            coupling_sign: dynamics::PHYSICAL_COUPLING_SIGN,
            performance_measures: true,
        }
    }
}

/// One processed sighting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct UpdateRecord {
    /// Time of the update from the start of the run, s.
    pub t_s: f64,
    /// Index of the sighting within its period (0-based; the report's B.2 `idx` is this + 1).
    pub sighting_index: usize,
    /// Period (orbit) number, from 0.
    pub period_index: usize,
    /// Gimbal angle γ of the sighting, degrees.
    pub gimbal_deg: f64,
    /// 1σ attitude error (roll, pitch, yaw) just before the update, arcsec (report S1..S3).
    pub pre_sigma_arcsec: [f64; 3],
    /// 1σ attitude error just after the update, arcsec (report T1..T3).
    pub post_sigma_arcsec: [f64; 3],
    /// RSS of the three pre-update σ, arcsec (report RS).
    pub pre_rss_arcsec: f64,
    /// RSS of the three post-update σ, arcsec (report RT).
    pub post_rss_arcsec: f64,
    /// RSS of the roll and pitch pre-update σ, arcsec (report PS).
    pub pre_roll_pitch_rss_arcsec: f64,
    /// RSS of the roll and pitch post-update σ, arcsec (report PT).
    pub post_roll_pitch_rss_arcsec: f64,
    /// 1σ gyro-bias error just after the update, °/h.
    pub post_bias_sigma_deg_per_h: [f64; 3],
}

fn rss(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

impl UpdateRecord {
    /// A record with its RSS columns computed.
    pub fn new(
        t_s: f64,
        sighting_index: usize,
        period_index: usize,
        gimbal_deg: f64,
        pre: [f64; 3],
        post: [f64; 3],
        post_bias: [f64; 3],
    ) -> Self {
        Self {
            t_s,
            sighting_index,
            period_index,
            gimbal_deg,
            pre_sigma_arcsec: pre,
            post_sigma_arcsec: post,
            pre_rss_arcsec: rss(&pre),
            post_rss_arcsec: rss(&post),
            pre_roll_pitch_rss_arcsec: rss(&pre[..2]),
            post_roll_pitch_rss_arcsec: rss(&post[..2]),
            post_bias_sigma_deg_per_h: post_bias,
        }
    }
}

/// The report's performance measures (B.1) over the window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PerformanceMeasures {
    /// Start of the window, s.
    pub window_start_s: f64,
    /// Length of the window, s.
    pub window_s: f64,
    /// Time average of σᵢ(t) per axis, arcsec (report "MEAN", Table 3-5 attitude).
    pub mean_sigma_arcsec: [f64; 3],
    /// RMS spread of σᵢ(t) about its mean, arcsec (report "SIGMA").
    pub rms_spread_arcsec: [f64; 3],
    /// √(time average of σᵢ²(t)), arcsec (what adds in an error budget).
    pub rms_sigma_arcsec: [f64; 3],
}

impl PerformanceMeasures {
    /// From ∫σ and ∫σ² over a window `[start, end]`.
    pub fn from_integrals(i: &integrate::Integrals, start_s: f64, end_s: f64) -> Self {
        Self::from_sums(&i.sigma, &i.variance, start_s, end_s - start_s)
    }

    /// From ∫σ and ∫σ² over a window of length `window_s` starting at `start_s`.
    pub fn from_sums(
        sum_sigma: &[f64; 3],
        sum_var: &[f64; 3],
        start_s: f64,
        window_s: f64,
    ) -> Self {
        let mut m = Self {
            window_start_s: start_s,
            window_s,
            mean_sigma_arcsec: [0.0; 3],
            rms_spread_arcsec: [0.0; 3],
            rms_sigma_arcsec: [0.0; 3],
        };
        if window_s > 0.0 {
            for i in 0..3 {
                let mean = sum_sigma[i] / window_s;
                let ms = sum_var[i] / window_s;
                m.mean_sigma_arcsec[i] = mean;
                m.rms_sigma_arcsec[i] = ms.max(0.0).sqrt();
                m.rms_spread_arcsec[i] = (ms - mean * mean).max(0.0).sqrt();
            }
        }
        m
    }
}

/// σ(t) sampled on a uniform grid over the run, for plotting, with the envelope of the exact
/// curve around each sample (so that sawtooth peaks between samples are not lost).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct DenseHistory {
    /// Sample times, s (uniform over [0, duration]).
    pub t_s: Vec<f64>,
    /// σ per axis at each sample time, arcsec (propagated; after any update at that time).
    pub sigma_arcsec: Vec<[f64; 3]>,
    /// Smallest σ per axis within half a step of each sample (post-update values), arcsec.
    pub min_sigma_arcsec: Vec<[f64; 3]>,
    /// Largest σ per axis within half a step of each sample (pre-update values), arcsec.
    pub max_sigma_arcsec: Vec<[f64; 3]>,
}

/// Builds a [`DenseHistory`] while a run proceeds.
#[derive(Debug, Clone)]
pub struct DenseSampler {
    step_s: f64,
    next: usize,
    h: Option<DenseHistory>,
}

impl DenseSampler {
    /// A sampler of `points` samples over [0, `duration_s`] (`points` < 2: none).
    pub fn new(points: usize, duration_s: f64) -> Self {
        if points < 2 {
            return Self {
                step_s: 1.0,
                next: 0,
                h: None,
            };
        }
        let step_s = duration_s / (points - 1) as f64;
        let t_s = (0..points).map(|j| j as f64 * step_s).collect();
        Self {
            step_s,
            next: 0,
            h: Some(DenseHistory {
                t_s,
                sigma_arcsec: vec![[f64::NAN; 3]; points],
                min_sigma_arcsec: vec![[f64::INFINITY; 3]; points],
                max_sigma_arcsec: vec![[f64::NEG_INFINITY; 3]; points],
            }),
        }
    }

    fn fold(h: &mut DenseHistory, j: usize, s: &[f64; 3]) {
        for i in 0..3 {
            h.min_sigma_arcsec[j][i] = h.min_sigma_arcsec[j][i].min(s[i]);
            h.max_sigma_arcsec[j][i] = h.max_sigma_arcsec[j][i].max(s[i]);
        }
    }

    /// Samples the grid points in [t0, t1) with the variances `var_at(τ = t − t0)`.
    pub fn sample_interval(&mut self, t0: f64, t1: f64, var_at: impl Fn(f64) -> [f64; 3]) {
        let Some(h) = self.h.as_mut() else { return };
        while self.next < h.t_s.len() && h.t_s[self.next] < t1 {
            let g = h.t_s[self.next];
            let v = var_at((g - t0).max(0.0));
            let s = [
                v[0].max(0.0).sqrt(),
                v[1].max(0.0).sqrt(),
                v[2].max(0.0).sqrt(),
            ];
            h.sigma_arcsec[self.next] = s;
            Self::fold(h, self.next, &s);
            self.next += 1;
        }
    }

    /// Folds an update's pre- and post-update σ into the envelope.
    pub fn fold_update(&mut self, t_s: f64, pre: &[f64; 3], post: &[f64; 3]) {
        let step = self.step_s;
        let Some(h) = self.h.as_mut() else { return };
        let j = ((t_s / step).round() as usize).min(h.t_s.len() - 1);
        Self::fold(h, j, pre);
        Self::fold(h, j, post);
    }

    /// Samples the remaining grid points (at the end of the run) with the final σ.
    pub fn sample_end(&mut self, sigma: &[f64; 3]) {
        let Some(h) = self.h.as_mut() else { return };
        while self.next < h.t_s.len() {
            h.sigma_arcsec[self.next] = *sigma;
            Self::fold(h, self.next, sigma);
            self.next += 1;
        }
    }

    /// The finished history.
    pub fn finish(self) -> Option<DenseHistory> {
        self.h
    }
}

/// Result of a covariance run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CovarianceResult {
    /// The arithmetic used.
    pub fidelity: Fidelity,
    /// One entry per processed sighting, in order.
    pub history: Vec<UpdateRecord>,
    /// Time-averaged σ per axis over the window, arcsec.
    pub mean_sigma_arcsec: [f64; 3],
    /// RMS spread of σ per axis over the window, arcsec.
    pub rms_spread_arcsec: [f64; 3],
    /// The performance measures with their window.
    pub performance: PerformanceMeasures,
    /// 1σ gyro-bias error per axis at the end of the run, °/h.
    pub final_bias_sigma_deg_per_h: [f64; 3],
    /// 1σ attitude error per axis at the end of the run, arcsec.
    pub final_attitude_sigma_arcsec: [f64; 3],
    /// Largest pre-update σ per axis after the settling time, arcsec.
    pub max_pre_sigma_after_settle_arcsec: [f64; 3],
    /// Number of updates.
    pub updates: usize,
    /// Sightings per period of the schedule.
    pub sightings_per_period: usize,
    /// Repeat period of the schedule, s.
    pub period_s: f64,
    /// Where the schedule came from.
    pub schedule_source: ScheduleSource,
    /// σ(t) for plotting (see [`RunOptions::dense_points`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub dense: Option<DenseHistory>,
    /// Remarks on how the numbers were computed.
    pub notes: Vec<String>,
}

/// Longest run, s (30 days).
pub const MAX_DURATION_S: f64 = 2_592_000.0;
/// Longest schedule period, s: a run-long schedule of a moving sky spans the run and one orbit
/// more (a GEO orbit is a day).
pub const MAX_SCHEDULE_PERIOD_S: f64 = MAX_DURATION_S + 86_400.0;

/// Checks a schedule handed to [`run`] (user code may build one without a scenario).
pub fn validate_schedule(schedule: &Schedule) -> Result<(), ValidationErrors> {
    let mut errors = Vec::new();
    let p = schedule.period_s;
    if !(p.is_finite() && p > 0.0 && p <= MAX_SCHEDULE_PERIOD_S) {
        errors.push(ScenarioError::new(
            "repeat_period_s",
            json_number(p),
            format!("0 < x ≤ {} s", json_number(MAX_SCHEDULE_PERIOD_S)),
            "invalid schedule period",
        ));
    }
    let mut previous = 0.0;
    for (i, s) in schedule.sightings.iter().enumerate() {
        if !(s.t_s.is_finite() && s.t_s >= previous && s.t_s < p) {
            errors.push(ScenarioError::new(
                format!("sightings[{i}].t_s"),
                json_number(s.t_s),
                format!(
                    "{} ≤ x < {} s (time order within the period)",
                    json_number(previous),
                    json_number(p)
                ),
                "invalid sighting time",
            ));
        } else {
            previous = s.t_s;
        }
        if let Some(e) = s.inner_deg {
            if !(e.is_finite() && e.abs() <= 90.0) {
                errors.push(ScenarioError::new(
                    format!("sightings[{i}].inner_deg"),
                    json_number(e),
                    "−90 ≤ x ≤ 90 deg",
                    "invalid inner gimbal angle",
                ));
            }
        }
        if !(s.gimbal_deg.is_finite() && s.gimbal_deg.abs() <= 360.0) {
            errors.push(ScenarioError::new(
                format!("sightings[{i}].gimbal_deg"),
                json_number(s.gimbal_deg),
                "−360 ≤ x ≤ 360 deg",
                "invalid gimbal angle",
            ));
        }
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(ValidationErrors(errors))
    }
}

/// The initial covariance P₀ of a filter configuration.
pub fn initial_covariance(f: &FilterConfig) -> engine::Cov {
    let mut p = [[0.0; 6]; 6];
    for i in 0..3 {
        p[2 * i][2 * i] = f.initial_attitude_sigma_arcsec[i].powi(2);
        p[2 * i + 1][2 * i + 1] = f.initial_bias_sigma_deg_per_h.powi(2);
    }
    p
}

/// Checks the run's size against the resource bounds.
pub(crate) fn check_size(
    config: &CovarianceConfig,
    schedule: &Schedule,
    options: &RunOptions,
) -> Result<usize, PadsError> {
    let updates = schedule.updates_until(config.filter.duration_s);
    if updates > MAX_TOTAL_UPDATES {
        return Err(ScenarioError::new(
            "filter.duration_s",
            json_number(config.filter.duration_s),
            format!(
                "a run of at most {MAX_TOTAL_UPDATES} updates ({} sightings every {} s)",
                schedule.sightings.len(),
                json_number(schedule.period_s)
            ),
            format!("{updates} updates: too many"),
        )
        .into());
    }
    if options.dense_points == 1 || options.dense_points > MAX_DENSE_POINTS {
        return Err(ScenarioError::new(
            "dense_points",
            options.dense_points.to_string(),
            format!("0, or 2 ≤ x ≤ {MAX_DENSE_POINTS}"),
            "out of range",
        )
        .into());
    }
    Ok(updates)
}

/// The error dynamics of `config` with roll/yaw coupling sign `coupling_sign`.
pub fn dynamics_of(config: &CovarianceConfig, coupling_sign: f64) -> dynamics::Dynamics {
    dynamics::Dynamics {
        sigma_v: config.gyro.sigma_v_arcsec_per_sqrt_s,
        sigma_u: config.gyro.sigma_u_arcsec_per_s3_2,
        orbit_rate_rad_s: config.orbit_rate_rad_s,
        coupling_sign,
    }
}

/// Whether a schedule stays in the scan plane (single gimbal, no passes): then the per-axis σ
/// do not depend on the coupling sign (see [`dynamics`]).
pub fn is_scan_plane_schedule(schedule: &Schedule) -> bool {
    schedule
        .sightings
        .iter()
        .all(|s| s.head.is_none() && s.inner_deg.is_none_or(|e| e == 0.0))
}

/// The coupling sign a corrected run uses: the options' (physical unless a test asks
/// otherwise), for every schedule.
pub fn coupling_sign_for(_schedule: &Schedule, options: &RunOptions) -> f64 {
    options.coupling_sign
}

/// Runs the covariance analysis of `scenario` over `schedule` with default options.
pub fn run(config: &CovarianceConfig, schedule: &Schedule) -> Result<CovarianceResult, PadsError> {
    run_with(config, schedule, &RunOptions::default())
}

/// Runs the covariance analysis of `config` over `schedule`.
pub fn run_with(
    config: &CovarianceConfig,
    schedule: &Schedule,
    options: &RunOptions,
) -> Result<CovarianceResult, PadsError> {
    let raw = engine::run_raw(config, schedule, options, false)?;
    Ok(assemble(config, schedule, raw))
}

/// The replay data of one corrected covariance run (opaque): every step's measurement rows,
/// gains and covariances, which the error budget's source split replays instead of running the
/// filter again ([`crate::budget::compute_with_trace`]). Empty for a 1974-fidelity run (the
/// budget always splits the corrected filter).
#[derive(Debug, Clone)]
pub struct RunTrace {
    pub(crate) trace: Option<engine::Trace>,
    /// The roll/yaw coupling sign the run used.
    pub(crate) coupling_sign: f64,
}

impl RunTrace {
    /// Whether the trace holds a corrected run's replay data.
    pub fn is_replayable(&self) -> bool {
        self.trace.is_some()
    }
}

/// [`run_with`], keeping the run's replay data when its arithmetic is the corrected one. The
/// result is the same as [`run_with`]'s, bit for bit (the trace only copies what the recursion
/// computes).
pub fn run_traced(
    config: &CovarianceConfig,
    schedule: &Schedule,
    options: &RunOptions,
) -> Result<(CovarianceResult, RunTrace), PadsError> {
    let corrected = config.fidelity == Fidelity::Corrected;
    let mut raw = engine::run_raw(config, schedule, options, corrected)?;
    let trace = RunTrace {
        trace: raw.trace.take(),
        coupling_sign: coupling_sign_for(schedule, options),
    };
    Ok((assemble(config, schedule, raw), trace))
}

/// The result of an engine run: the largest pre-update σ after settling, the final σ and the
/// notes added to the engine's records and measures.
fn assemble(
    config: &CovarianceConfig,
    schedule: &Schedule,
    raw: engine::RawRun,
) -> CovarianceResult {
    let settle = config.filter.settle_s;
    let mut max_pre = [0.0f64; 3];
    for r in raw.records.iter().filter(|r| r.t_s >= settle) {
        for i in 0..3 {
            max_pre[i] = max_pre[i].max(r.pre_sigma_arcsec[i]);
        }
    }
    let fp = engine::from_mat(&raw.final_p);
    let mut notes = Vec::new();
    match config.fidelity {
        Fidelity::Corrected => notes.push(
            "corrected arithmetic (spec §5): exact Φ and Q, normalised along-scan row, Joseph-form \
             scalar updates, performance measures integrated over the exact propagated variance"
                .to_string(),
        ),
        Fidelity::Seed1974 => notes.push(
            "1974-fidelity arithmetic (spec §6): the PADSCO listing's Φ, Q, measurement rows, \
             R = diag((σ_n/2)², (σ_n a₃)²), gimbal angle in degrees used as radians, and its \
             performance-measure integral; not physically correct"
                .to_string(),
        ),
    }
    if config.gyro.angle_noise_variance_arcsec2() > 0.0 {
        notes.push(
            "gyro angle noise and quantisation are added to both measurement variances; the \
             attitude σ reported are of the smoothed gyro attitude (add σ_a in quadrature for \
             a single gyro reading)"
                .to_string(),
        );
    }
    CovarianceResult {
        fidelity: config.fidelity,
        updates: raw.records.len(),
        history: raw.records,
        mean_sigma_arcsec: raw.performance.mean_sigma_arcsec,
        rms_spread_arcsec: raw.performance.rms_spread_arcsec,
        performance: raw.performance,
        final_bias_sigma_deg_per_h: engine::bias_sigmas(&fp),
        final_attitude_sigma_arcsec: engine::theta_sigmas(&fp),
        max_pre_sigma_after_settle_arcsec: max_pre,
        sightings_per_period: schedule.sightings.len(),
        period_s: schedule.period_s,
        schedule_source: schedule.source,
        dense: raw.dense,
        notes,
    }
}
