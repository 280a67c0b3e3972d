//! The attitude error budget (report Tables 3-2, 3-3): named error sources with their 1σ
//! contribution per axis (roll, pitch, yaw; arcsec), grouped into star tracker, gyro reference
//! and computation, root-sum-squared into subtotals and a total, against a goal (report:
//! 0.001° = 3.6″, 1σ per axis).
//!
//! Default rows are report Table 3-2 as printed (OCR lines 640–700): star tracker bias 0.44″
//! (= RSS of Table 3-3's electronic bias 0.14″, zero-crossing offset 0.4″ and phase stability
//! 0.13″), random 1.31″, noise 1.2″; gyro random drift 2″, bias uncertainty 1.2″ (0.001 °/h over
//! 20 min), alignment stability 0.45″ and scale-factor stability 0.9″ (uniform change over
//! 20 min), pulse quantisation 0.01″; computation 1.0″; total 3.29″. (The rest of Table 3-3's
//! OCR does not resolve into rows unambiguously, so it is not used.)
//!
//! The random terms come from the covariance analysis instead of the report's a-priori
//! figures: the estimation error of the filter splits exactly into independent contributions
//! of the tracker noise, the gyro angle random walk (σ_v), the rate random walk (σ_u) and the
//! initial uncertainty, by propagating each source alone through the run's gains
//! (P = Σ P_source, each P_source ← (I − khᵀ)(ΦP_sourceΦᵀ + Q_source)(I − khᵀ)ᵀ + r_source kkᵀ).
//! A row's value is the RMS over the performance window, √(time average of σ²): RMS values add
//! in quadrature, so the covariance rows RSS to the RMS of the total. The report's figures
//! are kept beside them. Users add, edit and remove rows with the scenario's `budget.rows`
//! (which replaces the default list).
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

use crate::calibration::{self, CalibrationConfig};
use crate::covariance::dynamics::Dynamics;
use crate::covariance::engine::{UpdateGains, from_mat};
use crate::covariance::integrate;
use crate::covariance::measurement::ScalarRow;
use crate::covariance::{self, CovarianceConfig, RunOptions, Schedule};
use crate::error::{PadsError, ScenarioError};
use crate::fidelity::Fidelity;
use crate::rules::json_number;
use crate::tracker::EncoderReadout;
use serde::{Deserialize, Serialize};

/// A group of error sources.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum BudgetGroup {
    /// Star tracker and its electronics.
    StarTracker,
    /// Gyro reference.
    GyroReference,
    /// Computation.
    Computation,
}

impl BudgetGroup {
    /// All groups, in report order.
    pub const ALL: [BudgetGroup; 3] = [Self::StarTracker, Self::GyroReference, Self::Computation];

    /// Display name.
    pub fn label(&self) -> &'static str {
        match self {
            Self::StarTracker => "Star tracker",
            Self::GyroReference => "Gyro reference",
            Self::Computation => "Computation",
        }
    }
}

/// A contribution taken from the covariance analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum CovarianceTerm {
    /// Estimation error due to the tracker's measurement noise.
    TrackerNoise,
    /// Due to the gyro angle random walk σ_v ("random drift").
    GyroAngleRandomWalk,
    /// Due to the gyro rate random walk σ_u ("bias uncertainty").
    GyroRateRandomWalk,
    /// What is left of the initial attitude and bias uncertainty.
    InitialUncertainty,
    /// Due to the gyro scale-factor errors (prior and stability) after in-flight calibration
    /// (needs a `calibration` section).
    GyroScaleFactor,
    /// Due to the gyro input-axis misalignments after in-flight calibration.
    GyroMisalignment,
    /// Due to the tracker-to-body misalignment after in-flight calibration.
    TrackerMisalignment,
}

impl CovarianceTerm {
    /// Whether the term comes from the calibration filter.
    pub fn needs_calibration(&self) -> bool {
        matches!(
            self,
            Self::GyroScaleFactor | Self::GyroMisalignment | Self::TrackerMisalignment
        )
    }
}

/// One value for every axis, or one per axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum AxisValues {
    /// The same on every axis.
    All(f64),
    /// Roll, pitch, yaw.
    PerAxis([f64; 3]),
}

impl AxisValues {
    /// The value of each axis (roll, pitch, yaw), arcsec.
    pub fn values(&self) -> [f64; 3] {
        match self {
            Self::All(v) => [*v; 3],
            Self::PerAxis(v) => *v,
        }
    }
}

/// One row of the budget section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct BudgetRowInput {
    /// Its group.
    pub group: BudgetGroup,
    /// Its name.
    pub name: String,
    /// Its 1σ contribution, arcsec (or `from_covariance`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub sigma_arcsec: Option<AxisValues>,
    /// Take the contribution from the covariance analysis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub from_covariance: Option<CovarianceTerm>,
    /// The report's printed value, arcsec, for reference.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub report_arcsec: Option<f64>,
    /// A remark.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub note: Option<String>,
}

/// A validated budget.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BudgetConfig {
    /// Goal, arcsec.
    pub goal_arcsec: f64,
    /// Rows.
    pub rows: Vec<BudgetRowInput>,
}

fn row(
    group: BudgetGroup,
    name: &str,
    value: Option<f64>,
    term: Option<CovarianceTerm>,
    report: Option<f64>,
    note: Option<&str>,
) -> BudgetRowInput {
    BudgetRowInput {
        group,
        name: name.into(),
        sigma_arcsec: value.map(AxisValues::All),
        from_covariance: term,
        report_arcsec: report,
        note: note.map(str::to_string),
    }
}

/// The default rows: report Table 3-2, random terms from the covariance.
pub fn default_rows() -> Vec<BudgetRowInput> {
    use BudgetGroup::*;
    use CovarianceTerm::*;
    let uniform = Some("report: uniform change over 20 minutes");
    vec![
        row(StarTracker, "bias", Some(0.44), None, Some(0.44), None),
        row(
            StarTracker,
            "random (thermal, gimbal, encoder)",
            Some(1.31),
            None,
            Some(1.31),
            None,
        ),
        row(
            StarTracker,
            "noise",
            None,
            Some(TrackerNoise),
            Some(1.2),
            None,
        ),
        row(
            GyroReference,
            "random drift",
            None,
            Some(GyroAngleRandomWalk),
            Some(2.0),
            Some("report: < 2″ over 20 minutes"),
        ),
        row(
            GyroReference,
            "bias uncertainty",
            None,
            Some(GyroRateRandomWalk),
            Some(1.2),
            Some("report: 0.001 °/h over 20 minutes"),
        ),
        row(
            GyroReference,
            "initial uncertainty (residual)",
            None,
            Some(InitialUncertainty),
            None,
            None,
        ),
        row(
            GyroReference,
            "alignment stability",
            Some(0.45),
            None,
            Some(0.45),
            uniform,
        ),
        row(
            GyroReference,
            "scale factor stability",
            Some(0.9),
            None,
            Some(0.9),
            uniform,
        ),
        row(
            GyroReference,
            "pulse quantization",
            Some(0.01),
            None,
            Some(0.01),
            None,
        ),
        row(Computation, "computation", Some(1.0), None, Some(1.0), None),
    ]
}

/// The default rows of a scenario with a `calibration` section: [`default_rows`] with the
/// "alignment stability" and "scale factor stability" rows taken from the calibration filter
/// (the report's figures kept in their report column) and a "tracker alignment" row.
pub fn default_rows_calibrated() -> Vec<BudgetRowInput> {
    let calibrated =
        Some("from the in-flight calibration filter (report: uniform change over 20 minutes)");
    let mut rows = default_rows();
    for r in &mut rows {
        let term = match r.name.as_str() {
            "alignment stability" => CovarianceTerm::GyroMisalignment,
            "scale factor stability" => CovarianceTerm::GyroScaleFactor,
            _ => continue,
        };
        r.sigma_arcsec = None;
        r.from_covariance = Some(term);
        r.note = calibrated.map(str::to_string);
    }
    let at = rows
        .iter()
        .rposition(|r| r.group == BudgetGroup::StarTracker)
        .map_or(0, |i| i + 1);
    rows.insert(
        at,
        row(
            BudgetGroup::StarTracker,
            "tracker alignment",
            None,
            Some(CovarianceTerm::TrackerMisalignment),
            None,
            Some("tracker-to-body misalignment after in-flight calibration (no report row)"),
        ),
    );
    rows
}

/// One row of a computed budget.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BudgetRow {
    /// Group.
    pub group: BudgetGroup,
    /// Name.
    pub name: String,
    /// 1σ contribution per axis, arcsec.
    pub sigma_arcsec: [f64; 3],
    /// Where it comes from: "input" or "covariance".
    pub source: String,
    /// The report's value, arcsec.
    pub report_arcsec: Option<f64>,
    /// Remark.
    pub note: Option<String>,
}

/// A group's subtotal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct GroupTotal {
    /// Group.
    pub group: BudgetGroup,
    /// RSS of its rows per axis, arcsec.
    pub rss_arcsec: [f64; 3],
}

/// The covariance contributions (RMS over the window, per axis, arcsec).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CovarianceContributions {
    /// Tracker noise.
    pub tracker_noise_arcsec: [f64; 3],
    /// Gyro angle random walk.
    pub gyro_angle_random_walk_arcsec: [f64; 3],
    /// Gyro rate random walk.
    pub gyro_rate_random_walk_arcsec: [f64; 3],
    /// Initial uncertainty.
    pub initial_uncertainty_arcsec: [f64; 3],
    /// RMS of the total σ over the window (the RSS of the four above, and of the three
    /// calibration terms when present).
    pub total_rms_arcsec: [f64; 3],
    /// Gyro scale factors (with a calibration section).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gyro_scale_factor_arcsec: Option<[f64; 3]>,
    /// Gyro misalignments (with a calibration section).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gyro_misalignment_arcsec: Option<[f64; 3]>,
    /// Tracker misalignment (with a calibration section).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub tracker_misalignment_arcsec: Option<[f64; 3]>,
}

impl CovarianceContributions {
    fn get(&self, t: CovarianceTerm) -> [f64; 3] {
        match t {
            CovarianceTerm::TrackerNoise => self.tracker_noise_arcsec,
            CovarianceTerm::GyroAngleRandomWalk => self.gyro_angle_random_walk_arcsec,
            CovarianceTerm::GyroRateRandomWalk => self.gyro_rate_random_walk_arcsec,
            CovarianceTerm::InitialUncertainty => self.initial_uncertainty_arcsec,
            CovarianceTerm::GyroScaleFactor => self.gyro_scale_factor_arcsec.unwrap_or([0.0; 3]),
            CovarianceTerm::GyroMisalignment => self.gyro_misalignment_arcsec.unwrap_or([0.0; 3]),
            CovarianceTerm::TrackerMisalignment => {
                self.tracker_misalignment_arcsec.unwrap_or([0.0; 3])
            }
        }
    }
}

/// A computed budget.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BudgetResult {
    /// Rows.
    pub rows: Vec<BudgetRow>,
    /// Subtotals per group.
    pub subtotals: Vec<GroupTotal>,
    /// Total per axis (RSS of everything), arcsec.
    pub total_arcsec: [f64; 3],
    /// Goal, arcsec.
    pub goal_arcsec: f64,
    /// Goal − total per axis, arcsec.
    pub margin_arcsec: [f64; 3],
    /// Whether each axis meets the goal.
    pub meets_goal: [bool; 3],
    /// The covariance contributions used.
    pub covariance: CovarianceContributions,
    /// Remarks.
    pub notes: Vec<String>,
}

/// Splits the corrected covariance of `covariance` over `schedule` into its sources (runs the
/// corrected filter with its replay trace, then [`contributions_from_trace`]).
pub fn contributions(
    covariance: &CovarianceConfig,
    schedule: &Schedule,
) -> Result<CovarianceContributions, PadsError> {
    let s = corrected(covariance);
    let options = split_options();
    let (_, trace) = covariance::run_traced(&s, schedule, &options)?;
    contributions_from_trace(&s, &trace)
}

/// The configuration the split uses: `covariance` in the corrected arithmetic.
fn corrected(covariance: &CovarianceConfig) -> CovarianceConfig {
    let mut s = covariance.clone();
    s.fidelity = Fidelity::Corrected;
    s
}

/// The run options of the split's own covariance run.
fn split_options() -> RunOptions {
    RunOptions {
        dense_points: 0,
        ..RunOptions::default()
    }
}

/// The source split of a corrected run of `covariance` from its replay `trace`: the initial
/// uncertainty, the tracker noise, the angle random walk and the rate random walk, each
/// propagated alone through the run's gains (module documentation), their variances
/// integrated over the performance window exactly as the run integrates its own (the four
/// together: `integrate_variances`).
pub fn contributions_from_trace(
    covariance: &CovarianceConfig,
    run: &covariance::RunTrace,
) -> Result<CovarianceContributions, PadsError> {
    contributions_from_trace_memo(covariance, run, &mut SplitMemo::transient())
}

/// The nodes of the source split's quadrature, kept between the budgets of runs over one
/// schedule (the points of a trade study that share it): a pure cache, which changes no
/// result (see [`contributions_from_trace_memo`]).
#[derive(Debug, Clone, Default)]
pub struct SplitMemo(integrate::NodeMemo);

impl SplitMemo {
    /// An empty memo.
    pub fn new() -> Self {
        Self(integrate::NodeMemo::new())
    }

    /// A memo that holds one interval at a time (a single budget).
    fn transient() -> Self {
        Self(integrate::NodeMemo::transient())
    }

    /// Forgets every node (for another schedule: a memo holds at most ≈ 30 MB).
    pub fn clear(&mut self) {
        self.0.clear();
    }
}

/// [`contributions_from_trace`] with the quadrature nodes of earlier splits over the same
/// schedule taken from `memo` (and this split's added to it). The same result, bit for bit.
pub fn contributions_from_trace_memo(
    covariance: &CovarianceConfig,
    run: &covariance::RunTrace,
    memo: &mut SplitMemo,
) -> Result<CovarianceContributions, PadsError> {
    let sign = run.coupling_sign;
    let trace = run
        .trace
        .as_ref()
        .ok_or_else(|| ScenarioError::new("budget", "", "", "no trace"))?;
    let s = covariance;
    let (w0, w1) = (s.filter.settle_s, s.filter.duration_s);
    let g = &s.gyro;
    // The sources: initial uncertainty, tracker noise, angle and rate random walk.
    let dyn_for = |arw: bool, rrw: bool| Dynamics {
        sigma_v: if arw {
            g.sigma_v_arcsec_per_sqrt_s
        } else {
            0.0
        },
        sigma_u: if rrw { g.sigma_u_arcsec_per_s3_2 } else { 0.0 },
        orbit_rate_rad_s: s.orbit_rate_rad_s,
        coupling_sign: sign,
    };
    let dyns = [
        dyn_for(false, false),
        dyn_for(false, false),
        dyn_for(true, false),
        dyn_for(false, true),
    ];
    let noise = dyns.map(|d| (d.sigma_v * d.sigma_v, d.sigma_u * d.sigma_u));
    let mut p: [[[f64; 6]; 6]; 4] = [
        from_mat(&trace.p0),
        [[0.0; 6]; 6],
        [[0.0; 6]; 6],
        [[0.0; 6]; 6],
    ];
    let mut acc = [[0.0f64; 3]; 4];
    let mut t_prev = 0.0;
    let mut step_integral =
        |p: &[[[f64; 6]; 6]; 4], t0: f64, t1: f64, slot: usize, acc: &mut [[f64; 3]; 4]| {
            if t1 > w0 && t0 < w1 {
                let v = integrate::integrate_variances(
                    &dyns[0],
                    p,
                    &noise,
                    (w0 - t0).max(0.0),
                    w1.min(t1) - t0,
                    &mut memo.0,
                    slot,
                );
                for (a, v) in acc.iter_mut().zip(&v) {
                    for i in 0..3 {
                        a[i] += v[i];
                    }
                }
            }
        };
    for (slot, step) in trace.steps.iter().enumerate() {
        let dt = trace.intervals[step.interval].dt_s;
        step_integral(&p, t_prev, step.t_s, slot, &mut acc);
        let tr = dyns[0].transition(dt);
        for (n, (pn, d)) in p.iter_mut().zip(&dyns).enumerate() {
            crate::covariance::engine::propagate(pn, &tr, &d.process_noise(dt));
            if let UpdateGains::Sequential { rows, k } = &step.update {
                for (r, kk) in rows.iter().zip(k) {
                    joseph_with_gain(pn, r, kk, n == 1);
                }
            }
        }
        t_prev = step.t_s;
    }
    step_integral(&p, t_prev, w1, trace.steps.len(), &mut acc);
    let rms: [[f64; 3]; 4] = acc.map(|a| a.map(|v| (v / (w1 - w0)).max(0.0).sqrt()));
    let total = std::array::from_fn(|i| (0..4).map(|n| rms[n][i].powi(2)).sum::<f64>().sqrt());
    Ok(CovarianceContributions {
        initial_uncertainty_arcsec: rms[0],
        tracker_noise_arcsec: rms[1],
        gyro_angle_random_walk_arcsec: rms[2],
        gyro_rate_random_walk_arcsec: rms[3],
        total_rms_arcsec: total,
        gyro_scale_factor_arcsec: None,
        gyro_misalignment_arcsec: None,
        tracker_misalignment_arcsec: None,
    })
}

/// The contributions of the 18-state calibration filter (all seven sources, each propagated
/// alone through that filter's gains).
pub fn calibration_contributions(
    covariance: &CovarianceConfig,
    config: &CalibrationConfig,
    schedule: &Schedule,
) -> Result<CovarianceContributions, PadsError> {
    let options = calibration::CalibrationOptions {
        history_points: 0,
        ..Default::default()
    };
    let c = calibration::run::run_raw(covariance, config, schedule, &options)?.contributions;
    Ok(of_calibration(&c))
}

/// The covariance rows of the calibration filter's contributions.
fn of_calibration(c: &calibration::CalibrationContributions) -> CovarianceContributions {
    CovarianceContributions {
        tracker_noise_arcsec: c.tracker_noise_arcsec,
        gyro_angle_random_walk_arcsec: c.gyro_angle_random_walk_arcsec,
        gyro_rate_random_walk_arcsec: c.gyro_rate_random_walk_arcsec,
        initial_uncertainty_arcsec: c.initial_uncertainty_arcsec,
        total_rms_arcsec: c.total_rms_arcsec,
        gyro_scale_factor_arcsec: Some(c.gyro_scale_factor_arcsec),
        gyro_misalignment_arcsec: Some(c.gyro_misalignment_arcsec),
        tracker_misalignment_arcsec: Some(c.tracker_misalignment_arcsec),
    }
}

/// P ← (I − khᵀ)P(I − khᵀ)ᵀ (+ r kkᵀ when the measurement noise belongs to this source), with
/// the run's gain k.
fn joseph_with_gain(p: &mut [[f64; 6]; 6], row: &ScalarRow, k: &[f64; 6], with_noise: bool) {
    let h = row.h_theta;
    let mut c = [0.0; 6];
    for (i, ci) in c.iter_mut().enumerate() {
        *ci = p[i][0] * h[0] + p[i][2] * h[1] + p[i][4] * h[2];
    }
    let hph = c[0] * h[0] + c[2] * h[1] + c[4] * h[2];
    let r = if with_noise {
        row.variance_arcsec2
    } else {
        0.0
    };
    for i in 0..6 {
        for j in i..6 {
            let v = p[i][j] - k[i] * c[j] - c[i] * k[j] + (hph + r) * k[i] * k[j];
            p[i][j] = v;
            p[j][i] = v;
        }
    }
}

/// What a budget is computed from besides its rows: the covariance run's configuration (the
/// budget always uses the corrected arithmetic; a 1974 request is noted), the calibration
/// filter's when there is one (it then supplies every covariance row), and the gimbal encoder
/// whose readout is in the along-scan noise (noted).
#[derive(Debug, Clone, Copy)]
pub struct BudgetSources<'a> {
    /// The covariance run's configuration.
    pub covariance: &'a CovarianceConfig,
    /// The calibration filter's configuration, when the budget takes its rows from it.
    pub calibration: Option<&'a CalibrationConfig>,
    /// The encoder readout included in the along-scan noise, if any.
    pub encoder: Option<EncoderReadout>,
}

/// Computes the budget with rows `config` over `schedule` (running the corrected filter, or
/// the calibration filter, for the covariance rows).
pub fn compute(
    sources: &BudgetSources<'_>,
    config: &BudgetConfig,
    schedule: &Schedule,
) -> Result<BudgetResult, PadsError> {
    let cov = match sources.calibration {
        Some(c) => calibration_contributions(sources.covariance, c, schedule)?,
        None => contributions(sources.covariance, schedule)?,
    };
    Ok(assemble(sources, config, cov))
}

/// [`compute`] of sources with a calibration section, its covariance rows taken from
/// `calibration`, the contributions of a run of that section's filter over the same schedule
/// with the default options ([`crate::calibration::CalibrationResult::contributions`]), instead
/// of running the filter again — the same result, bit for bit (the history kept does not
/// change the contributions).
pub fn compute_with_calibration(
    sources: &BudgetSources<'_>,
    config: &BudgetConfig,
    calibration: &calibration::CalibrationContributions,
) -> BudgetResult {
    assemble(sources, config, of_calibration(calibration))
}

/// [`compute`] with the covariance rows split from `run`, the replay trace of the run of
/// `sources.covariance` over `schedule` (`covariance::run_traced`), instead of running the
/// filter again — the same result, bit for bit. A trace that cannot be replayed (a 1974-fidelity
/// run, another coupling sign) and a calibration section fall back to [`compute`]'s own runs.
pub fn compute_with_trace(
    sources: &BudgetSources<'_>,
    config: &BudgetConfig,
    schedule: &Schedule,
    run: &covariance::RunTrace,
) -> Result<BudgetResult, PadsError> {
    compute_with_trace_memo(sources, config, schedule, run, &mut SplitMemo::transient())
}

/// [`compute_with_trace`] with the split's quadrature nodes shared through `memo` with the
/// other budgets over `schedule` ([`contributions_from_trace_memo`]).
pub fn compute_with_trace_memo(
    sources: &BudgetSources<'_>,
    config: &BudgetConfig,
    schedule: &Schedule,
    run: &covariance::RunTrace,
    memo: &mut SplitMemo,
) -> Result<BudgetResult, PadsError> {
    let replayable = sources.calibration.is_none()
        && sources.covariance.fidelity == Fidelity::Corrected
        && run.is_replayable()
        && run.coupling_sign == covariance::coupling_sign_for(schedule, &split_options());
    if !replayable {
        return compute(sources, config, schedule);
    }
    let cov = contributions_from_trace_memo(sources.covariance, run, memo)?;
    Ok(assemble(sources, config, cov))
}

/// The budget of rows `config` with the covariance contributions `cov`.
fn assemble(
    sources: &BudgetSources<'_>,
    config: &BudgetConfig,
    cov: CovarianceContributions,
) -> BudgetResult {
    let covariance = sources.covariance;
    let rows: Vec<BudgetRow> = config
        .rows
        .iter()
        .map(|r| BudgetRow {
            group: r.group,
            name: r.name.clone(),
            sigma_arcsec: match (r.from_covariance, &r.sigma_arcsec) {
                (Some(t), _) => cov.get(t),
                (None, Some(v)) => v.values(),
                (None, None) => [0.0; 3],
            },
            source: if r.from_covariance.is_some() {
                "covariance"
            } else {
                "input"
            }
            .into(),
            report_arcsec: r.report_arcsec,
            note: r.note.clone(),
        })
        .collect();
    let rss = |it: &mut dyn Iterator<Item = &BudgetRow>| {
        let mut s = [0.0f64; 3];
        for r in it {
            for i in 0..3 {
                s[i] += r.sigma_arcsec[i].powi(2);
            }
        }
        s.map(f64::sqrt)
    };
    let subtotals: Vec<GroupTotal> = BudgetGroup::ALL
        .iter()
        .filter(|g| rows.iter().any(|r| r.group == **g))
        .map(|&g| GroupTotal {
            group: g,
            rss_arcsec: rss(&mut rows.iter().filter(|r| r.group == g)),
        })
        .collect();
    let total = rss(&mut rows.iter());
    let goal = config.goal_arcsec;
    let mut notes = vec![format!(
        "covariance rows: RMS over {}–{} s of the corrected analysis, split by source through the run's gains",
        json_number(covariance.filter.settle_s),
        json_number(covariance.filter.duration_s)
    )];
    if let Some(e) = sources.encoder {
        notes.push(format!(
            "star tracker noise: the along-scan noise includes the simulated gimbal encoder \
             readout ({}: {:.2}″ 1σ noise and quantisation, report §2.2 and Table 3-3 \
             \"Noise-Quantization\") in quadrature: {:.2}″",
            e.configuration.name(),
            e.sigma_arcsec,
            covariance.tracker.gimbal.noise_along_scan_arcsec
        ));
    }
    if covariance.fidelity == Fidelity::Seed1974 {
        notes.push(
            "the scenario asks for the 1974 arithmetic; the budget uses the corrected analysis"
                .into(),
        );
    }
    if sources.calibration.is_some() {
        notes.push(
            "calibration section: every covariance row comes from the 18-state calibration \
             filter (attitude, bias, gyro scale factors and misalignments, tracker misalignment)"
                .into(),
        );
    }
    BudgetResult {
        rows,
        subtotals,
        total_arcsec: total,
        goal_arcsec: goal,
        margin_arcsec: total.map(|t| goal - t),
        meets_goal: total.map(|t| t <= goal),
        covariance: cov,
        notes,
    }
}

impl BudgetResult {
    /// The budget as a Markdown table.
    pub fn markdown(&self) -> String {
        let f = |v: &[f64; 3]| format!("{:.2} / {:.2} / {:.2}", v[0], v[1], v[2]);
        let mut s = String::from(
            "| group | error source | 1σ roll / pitch / yaw (″) | source | report (″) |\n|---|---|---|---|---|\n",
        );
        for g in &self.subtotals {
            for r in self.rows.iter().filter(|r| r.group == g.group) {
                s.push_str(&format!(
                    "| {} | {} | {} | {} | {} |\n",
                    g.group.label(),
                    r.name,
                    f(&r.sigma_arcsec),
                    r.source,
                    r.report_arcsec.map_or("—".into(), |v| format!("{v}"))
                ));
            }
            s.push_str(&format!(
                "| {} | **subtotal, RSS** | {} | | |\n",
                g.group.label(),
                f(&g.rss_arcsec)
            ));
        }
        s.push_str(&format!(
            "| | **total, RSS** | {} | | 3.29 |\n",
            f(&self.total_arcsec)
        ));
        s.push_str(&format!(
            "| | goal | {:.2} | | 3.6 |\n| | margin | {} | | |\n",
            self.goal_arcsec,
            f(&self.margin_arcsec)
        ));
        s
    }
}

#[cfg(test)]
mod tests {
    //! The default rows reproduce Table 3-2's subtotals; the source split adds up exactly.
    use super::*;

    /// The source split as it was first written: each source replayed alone through the run's
    /// gains, its variance integrated by [`integrate::integrate`] — the reference the joint
    /// replay ([`contributions_from_trace`]) must equal bit for bit.
    fn reference_split(covariance: &CovarianceConfig, schedule: &Schedule) -> [[f64; 3]; 4] {
        use crate::covariance::dynamics::Mat6;
        use crate::covariance::engine::to_mat;
        use crate::covariance::integrate::{Integrals, integrate};
        #[derive(Clone, Copy, PartialEq)]
        enum Source {
            Initial,
            Tracker,
            Arw,
            Rrw,
        }
        let mut s = covariance.clone();
        s.fidelity = Fidelity::Corrected;
        let options = split_options();
        let raw = covariance::engine::run_raw(&s, schedule, &options, true).unwrap();
        let trace = raw.trace.unwrap();
        let (w0, w1) = (s.filter.settle_s, s.filter.duration_s);
        let g = &s.gyro;
        let dyn_for = |src: Source| Dynamics {
            sigma_v: if src == Source::Arw {
                g.sigma_v_arcsec_per_sqrt_s
            } else {
                0.0
            },
            sigma_u: if src == Source::Rrw {
                g.sigma_u_arcsec_per_s3_2
            } else {
                0.0
            },
            orbit_rate_rad_s: s.orbit_rate_rad_s,
            coupling_sign: covariance::coupling_sign_for(schedule, &options),
        };
        let mut rms = [[0.0; 3]; 4];
        for (n, src) in [Source::Initial, Source::Tracker, Source::Arw, Source::Rrw]
            .into_iter()
            .enumerate()
        {
            let d = dyn_for(src);
            let mut p = if src == Source::Initial {
                trace.p0
            } else {
                Mat6::zeros()
            };
            let mut acc = Integrals::default();
            let mut t_prev = 0.0;
            let step_integral = |p: &Mat6, t0: f64, t1: f64, acc: &mut Integrals| {
                if t1 > w0 && t0 < w1 {
                    acc.add(&integrate(&d, p, (w0 - t0).max(0.0), w1.min(t1) - t0));
                }
            };
            for step in &trace.steps {
                let dt = trace.intervals[step.interval].dt_s;
                step_integral(&p, t_prev, step.t_s, &mut acc);
                let mut a = from_mat(&p);
                crate::covariance::engine::propagate(
                    &mut a,
                    &d.transition(dt),
                    &d.process_noise(dt),
                );
                if let UpdateGains::Sequential { rows, k } = &step.update {
                    for (r, kk) in rows.iter().zip(k) {
                        joseph_with_gain(&mut a, r, kk, src == Source::Tracker);
                    }
                }
                p = to_mat(&a);
                t_prev = step.t_s;
            }
            step_integral(&p, t_prev, w1, &mut acc);
            for i in 0..3 {
                rms[n][i] = (acc.variance[i] / (w1 - w0)).max(0.0).sqrt();
            }
        }
        rms
    }

    /// The joint replay of the four sources gives exactly (bit for bit) the per-source replay,
    /// on schedules of every kind: the report's list (scan plane, κ = +1), Hipparcos with
    /// tracking passes (off the plane, κ = −1), a user schedule with a double star, a gyro
    /// with only one noise term, a short run ending inside the first orbit.
    #[test]
    fn the_joint_split_is_the_per_source_split() {
        use crate::covariance::{ScheduleSource, ScheduledSighting};
        use crate::gyro::GyroModel;
        use crate::tracker::TrackerConfig;
        let base = CovarianceConfig {
            fidelity: Fidelity::Corrected,
            orbit_rate_rad_s: 7.292e-5,
            gyro: GyroModel::report_case1(),
            filter: covariance::FilterConfig::report_case1(),
            tracker: covariance::measurement::TrackerModel {
                gimbal: covariance::measurement::GimbalLos {
                    noise_cross_scan_arcsec: 3.0,
                    noise_along_scan_arcsec: 3.0,
                    extra_variance_arcsec2: 0.0,
                },
                heads: vec![],
            },
        };
        let orbit = crate::orbit::Orbit::geo();
        let cat = crate::catalog::Catalog::seed1974().prepare(None);
        let tracker = TrackerConfig {
            cross_scan_fov_deg: Some(2.0),
            ..TrackerConfig::baseline()
        };
        let found = crate::availability::compute(
            &crate::availability::AvailabilityInput {
                orbit: &orbit,
                tracker: &tracker,
                sun: nalgebra::Vector3::new(1.0, 0.0, 0.0),
                epoch: None,
            },
            &cat,
        );
        let geo = Schedule::from_availability(&found);
        assert!(geo.sightings.len() > 50);
        let passes = Schedule::from_availability(&found).with_passes(
            &found,
            &crate::tracker::kinds::PassConfig {
                measurements_per_pass: 3,
                pass_interval_s: Some(20.0),
            },
            orbit.rate_rad_s(),
        );
        assert!(passes.sightings.len() > geo.sightings.len());
        let user = Schedule {
            period_s: 5400.0,
            sightings: [
                (100.0, 10.0),
                (100.0, -30.0),
                (1900.0, 40.0),
                (4000.0, -5.0),
            ]
            .iter()
            .map(|&(t, g)| ScheduledSighting::at(t, g))
            .collect(),
            source: ScheduleSource::User,
        };
        let mut arw_only = base.clone();
        arw_only.gyro.sigma_u_arcsec_per_s3_2 = 0.0;
        let mut short = base.clone();
        short.filter.duration_s = 30_000.0;
        short.filter.settle_s = 7_500.0;
        let mut leo = base.clone();
        leo.orbit_rate_rad_s = 1.1e-3;
        for (config, schedule) in [
            (&base, &geo),
            (&base, &passes),
            (&leo, &user),
            (&arw_only, &geo),
            (&short, &geo),
        ] {
            let joint = contributions(config, schedule).unwrap();
            let reference = reference_split(config, schedule);
            assert_eq!(
                [
                    joint.initial_uncertainty_arcsec,
                    joint.tracker_noise_arcsec,
                    joint.gyro_angle_random_walk_arcsec,
                    joint.gyro_rate_random_walk_arcsec,
                ],
                reference
            );
        }
    }

    #[test]
    fn report_rows_give_the_printed_subtotals() {
        // Table 3-2: star tracker 1.83″, gyro reference 2.54″, total 3.29″ (printed RSS).
        let rows = default_rows();
        let value = |r: &BudgetRowInput| r.report_arcsec.unwrap_or(0.0);
        let rss = |g: BudgetGroup| {
            rows.iter()
                .filter(|r| r.group == g)
                .map(|r| value(r).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        assert!((rss(BudgetGroup::StarTracker) - 1.83).abs() < 0.005);
        assert!((rss(BudgetGroup::GyroReference) - 2.54).abs() < 0.005);
        let total = rows.iter().map(|r| value(r).powi(2)).sum::<f64>().sqrt();
        assert!((total - 3.29).abs() < 0.005);
        // The bias row is the RSS of Table 3-3's three bias items.
        assert!(((0.14f64.powi(2) + 0.4f64.powi(2) + 0.13f64.powi(2)).sqrt() - 0.44).abs() < 0.005);
    }
}
