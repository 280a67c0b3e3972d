//! Trade studies: the metrics of every design point of a grid over 1–3 inputs
//! ([`crate::scenario::trade`]), each exactly what the single-point analyses give for that
//! point's scenario, with the work points have in common done once.
//!
//! - **Plan** ([`TradeStudy::plan`]): the axes' values, the number of points, and the groups
//!   of points that share a star schedule — points that differ only in inputs the schedule does
//!   not depend on (gyro, noise, filter, budget, calibration). A pool of workers splits the grid
//!   along the groups.
//! - **Evaluation** ([`evaluate`]): per group, the catalog prepared for the epoch (once per
//!   catalog and epoch), the availability and the schedule; per point, one covariance run with
//!   its replay trace, from which the error budget's source split is taken (no second run), the
//!   split's quadrature nodes shared by the points of the group. Each point is checked by the
//!   scenario's rules: an invalid combination is that point's error (field, value, allowed),
//!   never the study's. With the `parallel` feature (native only) the groups and points run on
//!   every core; the results are the same, bit for bit, in the same order.
//!
//! A point's metrics are those of `pads availability` (the single gimbal's sightings and gaps;
//! `pads compare`'s measurements and largest gap for the other kinds and a user schedule),
//! `pads covariance` (mean σ, largest pre-update σ after settling, final bias σ) and
//! `pads budget` (total, margin, pass) for the point's scenario — equal, not close (tested).

use super::{budget_sources, compare, in_document, schedule_inputs, schedule_prepared};
use crate::availability::{self, AvailabilityResult};
use crate::budget::{self, BudgetResult, SplitMemo};
use crate::catalog::PreparedCatalog;
use crate::covariance::{self, CovarianceResult, RunOptions, Schedule};
use crate::error::{PadsError, ScenarioError, ValidationErrors};
use crate::fidelity::Fidelity;
use crate::hardware::HardwareTotals;
use crate::scenario::ResolvedScenario;
use crate::scenario::trade::{
    CheckedDefinition, FieldKind, Metric, MetricNeeds, TradeDefinition, TradeValue,
};
use crate::tracker::kinds::TrackerKind;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

pub use crate::scenario::trade::{MAX_TRADE_AXES, MAX_TRADE_POINTS};

/// The metrics of one design point (those the study asked for).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PointMetrics {
    /// Sightings per orbit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub sightings_per_orbit: Option<usize>,
    /// Largest gap, degrees of orbit angle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub max_gap_deg: Option<f64>,
    /// Mean gap, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub mean_gap_deg: Option<f64>,
    /// Time-averaged σ per axis over the performance window, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub mean_sigma_arcsec: Option<[f64; 3]>,
    /// √(Σ mean σ²), arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub rss_mean_sigma_arcsec: Option<f64>,
    /// Largest pre-update σ per axis after settling, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub worst_sigma_arcsec: Option<[f64; 3]>,
    /// Gyro-bias σ per axis at the end of the run, °/h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub final_bias_sigma_deg_per_h: Option<[f64; 3]>,
    /// Budget total per axis, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub budget_total_arcsec: Option<[f64; 3]>,
    /// Whether every axis meets the goal.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub pass: Option<bool>,
    /// Goal − total per axis, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub margin_arcsec: Option<[f64; 3]>,
    /// Hardware mass of the point's tracker kind, kg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub mass_kg: Option<f64>,
    /// Hardware power of the point's tracker kind, W.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub power_w: Option<f64>,
}

impl PointMetrics {
    /// The value of metric `m` as JSON (absent: `null`).
    pub fn value(&self, m: Metric) -> serde_json::Value {
        use serde_json::json;
        let v = match m {
            Metric::SightingsPerOrbit => self.sightings_per_orbit.map(|v| json!(v)),
            Metric::MaxGapDeg => self.max_gap_deg.map(|v| json!(v)),
            Metric::MeanGapDeg => self.mean_gap_deg.map(|v| json!(v)),
            Metric::MeanSigmaArcsec => self.mean_sigma_arcsec.map(|v| json!(v)),
            Metric::RssMeanSigmaArcsec => self.rss_mean_sigma_arcsec.map(|v| json!(v)),
            Metric::WorstSigmaArcsec => self.worst_sigma_arcsec.map(|v| json!(v)),
            Metric::FinalBiasSigmaDegPerH => self.final_bias_sigma_deg_per_h.map(|v| json!(v)),
            Metric::BudgetTotalArcsec => self.budget_total_arcsec.map(|v| json!(v)),
            Metric::Pass => self.pass.map(|v| json!(v)),
            Metric::MarginArcsec => self.margin_arcsec.map(|v| json!(v)),
            Metric::MassKg => self.mass_kg.map(|v| json!(v)),
            Metric::PowerW => self.power_w.map(|v| json!(v)),
        };
        v.unwrap_or(serde_json::Value::Null)
    }

    /// The numbers of metric `m` (one, or roll, pitch, yaw; `pass` as 1 or 0).
    pub fn numbers(&self, m: Metric) -> Option<Vec<f64>> {
        match m {
            Metric::SightingsPerOrbit => self.sightings_per_orbit.map(|v| vec![v as f64]),
            Metric::MaxGapDeg => self.max_gap_deg.map(|v| vec![v]),
            Metric::MeanGapDeg => self.mean_gap_deg.map(|v| vec![v]),
            Metric::RssMeanSigmaArcsec => self.rss_mean_sigma_arcsec.map(|v| vec![v]),
            Metric::Pass => self.pass.map(|v| vec![if v { 1.0 } else { 0.0 }]),
            Metric::MeanSigmaArcsec => self.mean_sigma_arcsec.map(|v| v.to_vec()),
            Metric::WorstSigmaArcsec => self.worst_sigma_arcsec.map(|v| v.to_vec()),
            Metric::FinalBiasSigmaDegPerH => self.final_bias_sigma_deg_per_h.map(|v| v.to_vec()),
            Metric::BudgetTotalArcsec => self.budget_total_arcsec.map(|v| v.to_vec()),
            Metric::MarginArcsec => self.margin_arcsec.map(|v| v.to_vec()),
            Metric::MassKg => self.mass_kg.map(|v| vec![v]),
            Metric::PowerW => self.power_w.map(|v| vec![v]),
        }
    }
}

/// Why a point (or a batch line) has no result: the first field error (field, value, allowed,
/// reason) flattened, and all.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PointError {
    /// "validation", "no_user_catalog" or "catalog".
    pub kind: String,
    /// The first field error.
    #[serde(flatten)]
    pub first: Box<ScenarioError>,
    /// Every field error (the first is the one above).
    pub errors: Vec<ScenarioError>,
}

impl PointError {
    fn from_errors(kind: &str, errors: Vec<ScenarioError>) -> Self {
        let first = errors
            .first()
            .cloned()
            .unwrap_or_else(|| ScenarioError::new("(document)", "", "", "invalid"));
        Self {
            kind: kind.into(),
            first: Box::new(first),
            errors,
        }
    }
}

impl From<PadsError> for PointError {
    fn from(e: PadsError) -> Self {
        match e {
            PadsError::Validation(v) => Self::from_errors("validation", v.0),
            PadsError::NoUserCatalog => Self::from_errors(
                "no_user_catalog",
                vec![ScenarioError::new(
                    "catalog",
                    "\"user\"",
                    "a loaded user catalog (--catalog-csv, loadUserCatalog)",
                    "no user catalog was loaded",
                )],
            ),
            PadsError::Catalog(c) => Self::from_errors(
                "catalog",
                vec![ScenarioError::new(
                    format!("(catalog line {}).{}", c.line, c.column),
                    c.value,
                    c.expected,
                    c.reason,
                )],
            ),
            PadsError::Cancelled => Self::from_errors(
                "cancelled",
                vec![ScenarioError::new(
                    "(analysis)",
                    "",
                    "an analysis run to its end",
                    "cancelled",
                )],
            ),
        }
    }
}

impl From<ValidationErrors> for PointError {
    fn from(e: ValidationErrors) -> Self {
        Self::from_errors("validation", e.0)
    }
}

/// The availability of a point: its figures of merit and the orbit's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct AvailabilitySummary {
    /// Sightings (measurements) per orbit.
    pub sightings_per_orbit: usize,
    /// Largest gap, degrees of orbit angle.
    pub max_gap_deg: f64,
    /// Largest gap, s.
    pub max_gap_s: f64,
    /// Mean gap, degrees.
    pub mean_gap_deg: f64,
    /// Repeat period of the schedule (the orbit period for availability), s.
    pub period_s: f64,
}

/// The covariance run of a point, without its histories.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CovarianceSummary {
    /// The arithmetic used.
    pub fidelity: Fidelity,
    /// Time-averaged σ per axis, arcsec.
    pub mean_sigma_arcsec: [f64; 3],
    /// √(time average of σ²) per axis, arcsec.
    pub rms_sigma_arcsec: [f64; 3],
    /// RMS spread of σ about its mean, arcsec.
    pub rms_spread_arcsec: [f64; 3],
    /// Largest pre-update σ after settling, arcsec.
    pub max_pre_sigma_after_settle_arcsec: [f64; 3],
    /// σ at the end of the run, arcsec.
    pub final_attitude_sigma_arcsec: [f64; 3],
    /// Bias σ at the end of the run, °/h.
    pub final_bias_sigma_deg_per_h: [f64; 3],
    /// Updates in the run.
    pub updates: usize,
}

impl CovarianceSummary {
    fn of(c: &CovarianceResult) -> Self {
        Self {
            fidelity: c.fidelity,
            mean_sigma_arcsec: c.mean_sigma_arcsec,
            rms_sigma_arcsec: c.performance.rms_sigma_arcsec,
            rms_spread_arcsec: c.rms_spread_arcsec,
            max_pre_sigma_after_settle_arcsec: c.max_pre_sigma_after_settle_arcsec,
            final_attitude_sigma_arcsec: c.final_attitude_sigma_arcsec,
            final_bias_sigma_deg_per_h: c.final_bias_sigma_deg_per_h,
            updates: c.updates,
        }
    }
}

/// The budget of a point: its total against the goal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BudgetSummary {
    /// Total per axis, arcsec.
    pub total_arcsec: [f64; 3],
    /// Goal, arcsec.
    pub goal_arcsec: f64,
    /// Goal − total per axis, arcsec.
    pub margin_arcsec: [f64; 3],
    /// Whether each axis meets the goal.
    pub meets_goal: [bool; 3],
}

/// Everything computed for one point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PointAnalysis {
    /// The requested metrics.
    pub metrics: PointMetrics,
    /// Availability figures.
    pub availability: AvailabilitySummary,
    /// The covariance run, when a metric needed it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub covariance: Option<CovarianceSummary>,
    /// The budget, when a metric needed it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub budget: Option<BudgetSummary>,
}

/// One evaluated point: its metrics, or its error.
// Most points of a study have metrics: boxing them would add an allocation per point to save
// space only on the (rare) error points.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum PointOutcome {
    /// The point's metrics.
    Metrics(PointMetrics),
    /// Why it has none.
    Error(PointError),
}

/// One design point of a study.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TradePoint {
    /// Its index in grid order.
    pub index: usize,
    /// Its value of each varied input.
    pub values: Vec<TradeValue>,
    /// `"metrics": {…}` or `"error": {…}`.
    #[serde(flatten)]
    pub outcome: PointOutcome,
}

/// One varied input of a plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "TradePlanAxis"))]
pub struct PlanAxis {
    /// Document path.
    pub path: String,
    /// Label.
    pub label: String,
    /// Unit ("" for choices and dimensionless fields).
    pub unit: String,
    /// Numbers or names.
    pub kind: FieldKind,
    /// The values, in order.
    pub values: Vec<TradeValue>,
    /// Whether the star schedule depends on the input.
    pub schedule: bool,
    /// The fixed scenario's own value of the input (the current design), when it has one.
    pub current: Option<TradeValue>,
}

/// What a study will compute: its axes, its size and how its points share work.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TradePlan {
    /// The varied inputs.
    pub axes: Vec<PlanAxis>,
    /// Values per axis.
    pub shape: Vec<usize>,
    /// Number of points (grid order: row-major, the last axis fastest).
    pub points: usize,
    /// The metrics computed.
    pub metrics: Vec<Metric>,
    /// The points that share a star schedule (and prepared catalog), each group in grid
    /// order, groups in order of their first point.
    pub groups: Vec<Vec<usize>>,
    /// The fixed scenario's budget goal, arcsec (when the scenario is valid).
    pub goal_arcsec: Option<f64>,
    /// [`MAX_TRADE_POINTS`].
    pub max_points: usize,
}

/// One varied input as a study's result shows it (`pads trade`'s JSON, the Python package):
/// the plan's axis without its kind and schedule.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResultAxis<'a> {
    /// Document path.
    pub path: &'a str,
    /// Label.
    pub label: &'a str,
    /// Unit ("" for choices and dimensionless fields).
    pub unit: &'a str,
    /// The values, in order.
    pub values: &'a [TradeValue],
    /// The fixed scenario's own value of the input, when it has one.
    pub current: &'a Option<TradeValue>,
}

impl TradePlan {
    /// The varied inputs as a result shows them.
    pub fn result_axes(&self) -> Vec<ResultAxis<'_>> {
        self.axes
            .iter()
            .map(|a| ResultAxis {
                path: &a.path,
                label: &a.label,
                unit: &a.unit,
                values: &a.values,
                current: &a.current,
            })
            .collect()
    }

    /// The names of the metrics computed, in order.
    pub fn metric_names(&self) -> Vec<&'static str> {
        self.metrics.iter().map(|m| m.name()).collect()
    }
}

/// An input a study may vary, as a control shows it (`tradeFields()`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TradeFieldInfo {
    /// Document path.
    pub path: String,
    /// Label.
    pub label: String,
    /// Numbers or names.
    pub kind: FieldKind,
    /// Unit ("" for choices and dimensionless fields).
    pub unit: String,
    /// The rule of a numeric field: bounds, whole numbers, the allowed range as text.
    pub rule: Option<crate::rules::FieldRule>,
    /// The allowed values as text ("0 < x ≤ 180 deg", or the names).
    pub allowed: String,
    /// The names of a choice field.
    pub choices: Vec<String>,
    /// A sensible default: `"start:stop:step"` or a comma list.
    pub default_spec: String,
    /// That default's values.
    pub default_values: Vec<TradeValue>,
    /// Whether the star schedule depends on the field.
    pub schedule: bool,
    /// The scenario's own value, when it has one (and is valid).
    pub current: Option<TradeValue>,
}

/// Every input a study may vary, with `scenario`'s value of each.
pub fn field_infos(scenario: &crate::Scenario) -> Vec<TradeFieldInfo> {
    let resolved = scenario.resolve().ok();
    crate::scenario::trade::trade_fields()
        .iter()
        .map(|f| TradeFieldInfo {
            path: f.path.into(),
            label: f.label.into(),
            kind: f.kind,
            unit: f.unit().into(),
            rule: f.rule.copied(),
            allowed: match f.rule {
                Some(r) => r.allowed(),
                None => format!("one of {}", f.choices.join(", ")),
            },
            choices: f.choices.iter().map(|c| c.to_string()).collect(),
            default_spec: f.default_values.into(),
            default_values: f.default_list(),
            schedule: f.schedule,
            current: resolved.as_ref().and_then(|r| f.current(scenario, r)),
        })
        .chain(resolved.iter().flat_map(hardware_infos))
        .collect()
}

/// The mass and power of each assembly of the scenario's tracker kind, as trade inputs
/// (`hardware.<kind>[<i>].mass_kg`, `.power_w`), labelled by the assembly's name.
fn hardware_infos(r: &ResolvedScenario) -> Vec<TradeFieldInfo> {
    use crate::scenario::trade::{HARDWARE_MASS_KG, HARDWARE_POWER_W, assemblies};
    let kind = r.tracker_kinds.kind.name();
    let mut out = Vec::new();
    for (i, a) in assemblies(&r.hardware, kind).iter().enumerate() {
        for (field, quantity, what, value) in [
            (&HARDWARE_MASS_KG, "mass_kg", "mass", a.mass_kg),
            (&HARDWARE_POWER_W, "power_w", "power", a.power_w),
        ] {
            let rule = field.rule.copied();
            out.push(TradeFieldInfo {
                path: format!("hardware.{kind}[{i}].{quantity}"),
                label: format!("{} {what}", a.name),
                kind: field.kind,
                unit: field.unit().into(),
                allowed: rule.map(|r| r.allowed()).unwrap_or_default(),
                rule,
                choices: Vec::new(),
                default_spec: field.default_values.into(),
                default_values: field.default_list(),
                schedule: false,
                current: Some(TradeValue::Number(value)),
            });
        }
    }
    out
}

/// Which points of a study to evaluate: `{start, count}` in grid order, or a list of indices
/// (a group of the plan).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged, deny_unknown_fields)]
pub enum TradeRange {
    /// Points start, start + 1, …, start + count − 1.
    Span {
        /// First point.
        start: usize,
        /// Number of points.
        count: usize,
    },
    /// These points, in this order.
    Points {
        /// Point indices.
        points: Vec<usize>,
    },
}

impl TradeRange {
    /// The point indices, each checked against a study of `points` points.
    pub fn indices(&self, points: usize) -> Result<Vec<usize>, ScenarioError> {
        match self {
            Self::Span { start, count } => {
                let end = start
                    .checked_add(*count)
                    .filter(|&e| e <= points)
                    .ok_or_else(|| {
                        ScenarioError::new(
                            "range",
                            format!("start {start}, count {count}"),
                            format!("start + count ≤ {points} (the study's points)"),
                            "outside the study",
                        )
                    })?;
                Ok((*start..end).collect())
            }
            Self::Points { points: list } => {
                if list.len() > MAX_TRADE_POINTS {
                    return Err(ScenarioError::new(
                        "range.points",
                        format!("{} points", list.len()),
                        format!("at most {MAX_TRADE_POINTS}"),
                        "too many points",
                    ));
                }
                if let Some((i, &p)) = list.iter().enumerate().find(|(_, p)| **p >= points) {
                    return Err(ScenarioError::new(
                        format!("range.points[{i}]"),
                        p.to_string(),
                        format!("0 ≤ x < {points} (the study's points)"),
                        "outside the study",
                    ));
                }
                Ok(list.clone())
            }
        }
    }
}

/// Evaluated points of a study (`trade()`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TradeChunk {
    /// The points asked for, in that order.
    pub points: Vec<TradePoint>,
    /// Star schedules computed for them (the others came from earlier calls).
    pub schedules_computed: usize,
}

/// A checked study: the definition, its grid and its groups.
#[derive(Debug, Clone)]
pub struct TradeStudy {
    checked: CheckedDefinition,
    /// Whether each axis can change the schedule.
    schedule_axes: Vec<bool>,
    base: Option<ResolvedScenario>,
}

impl TradeStudy {
    /// Checks `definition` ([`TradeDefinition::check`]).
    pub fn new(definition: &TradeDefinition) -> Result<Self, ValidationErrors> {
        let checked = definition.check()?;
        let base = checked.scenario.resolve().ok();
        // The two-axis tracker's best-conditioned choice reads the covariance configuration:
        // then the gyro, filter and noise shape the schedule too.
        let best_conditioned = base.as_ref().is_some_and(|r| {
            r.tracker_kinds.kind == TrackerKind::TwoAxis
                && r.tracker_kinds.two_axis.selection
                    == crate::tracker::two_axis::SelectionPolicy::BestConditioned
        }) || checked
            .axes
            .iter()
            .any(|a| matches!(a.field.path, "tracker.kind" | "tracker.two_axis.selection"));
        let schedule_axes = checked
            .axes
            .iter()
            .map(|a| {
                a.field.schedule
                    || (best_conditioned
                        && !a.field.path.starts_with("budget.")
                        && !a.field.path.starts_with("calibration."))
            })
            .collect();
        Ok(Self {
            checked,
            schedule_axes,
            base,
        })
    }

    /// Parses and checks a definition from JSON text.
    pub fn from_json(text: &str) -> Result<Self, ValidationErrors> {
        Self::new(&TradeDefinition::from_json(text)?)
    }

    /// The checked definition.
    pub fn definition(&self) -> &CheckedDefinition {
        &self.checked
    }

    /// Number of points.
    pub fn points(&self) -> usize {
        self.checked.points
    }

    /// The metrics computed.
    pub fn metrics(&self) -> &[Metric] {
        &self.checked.metrics
    }

    /// The values of point `index`.
    pub fn values(&self, index: usize) -> Vec<TradeValue> {
        self.checked.values(index)
    }

    /// The scenario document of point `index` (what the single-point commands would read).
    pub fn point_scenario(&self, index: usize) -> Result<crate::Scenario, ValidationErrors> {
        self.checked.point_scenario(index)
    }

    /// The group (shared schedule) of point `index`: the row-major index over the inputs the
    /// schedule depends on.
    pub fn group_of(&self, index: usize) -> usize {
        let idx = self.checked.indices(index);
        let mut g = 0;
        for (k, a) in self.checked.axes.iter().enumerate() {
            if self.schedule_axes[k] {
                g = g * a.values.len() + idx[k];
            }
        }
        g
    }

    /// The plan: axes, size, groups.
    pub fn plan(&self) -> TradePlan {
        let mut groups: Vec<Vec<usize>> = Vec::new();
        let mut slot: Vec<usize> = Vec::new();
        for i in 0..self.checked.points {
            let g = self.group_of(i);
            if slot.len() <= g {
                slot.resize(g + 1, usize::MAX);
            }
            if slot[g] == usize::MAX {
                slot[g] = groups.len();
                groups.push(Vec::new());
            }
            groups[slot[g]].push(i);
        }
        TradePlan {
            axes: self
                .checked
                .axes
                .iter()
                .zip(&self.schedule_axes)
                .map(|(a, &schedule)| PlanAxis {
                    path: a.path.clone(),
                    label: a.field.label.into(),
                    unit: a.field.unit().into(),
                    kind: a.field.kind,
                    values: a.values.clone(),
                    schedule,
                    current: self
                        .base
                        .as_ref()
                        .and_then(|r| a.current(&self.checked.scenario, r)),
                })
                .collect(),
            shape: self.checked.shape(),
            points: self.checked.points,
            metrics: self.checked.metrics.clone(),
            groups,
            goal_arcsec: self.base.as_ref().map(|r| r.budget.goal_arcsec),
            max_points: MAX_TRADE_POINTS,
        }
    }

    /// What the study's metrics need computed.
    pub fn needs(&self) -> MetricNeeds {
        needs_of(&self.checked.metrics)
    }

    /// The jobs of points `indices`: each point's resolved scenario (or its error) and group.
    pub fn jobs(&self, indices: &[usize]) -> Vec<PointJob> {
        indices
            .iter()
            .map(|&i| PointJob {
                resolved: self
                    .checked
                    .point_scenario(i)
                    .and_then(|s| s.resolve())
                    .map_err(PointError::from),
                group: self.group_of(i),
            })
            .collect()
    }

    /// Evaluates points `indices` (each < [`Self::points`]), in that order.
    pub fn run(
        &self,
        indices: &[usize],
        context: &mut EvalContext<'_>,
        progress: &mut dyn FnMut(usize, usize) -> bool,
    ) -> Result<Vec<TradePoint>, Cancelled> {
        let outcomes = evaluate_metrics(self.jobs(indices), self.metrics(), context, progress)?;
        Ok(indices
            .iter()
            .zip(outcomes)
            .map(|(&index, o)| TradePoint {
                index,
                values: self.values(index),
                outcome: match o {
                    Ok(a) => PointOutcome::Metrics(a.metrics),
                    Err(e) => PointOutcome::Error(e),
                },
            })
            .collect())
    }
}

/// The most a set of metrics needs.
pub fn needs_of(metrics: &[Metric]) -> MetricNeeds {
    metrics
        .iter()
        .map(|m| m.needs())
        .max()
        .unwrap_or(MetricNeeds::Availability)
}

/// A point to evaluate: its resolved scenario (or why it has none) and a group hint (points
/// with the same hint usually share a schedule; sharing is decided by [`schedule_inputs`]).
#[derive(Debug, Clone)]
pub struct PointJob {
    /// The resolved scenario.
    pub resolved: Result<ResolvedScenario, PointError>,
    /// The group hint.
    pub group: usize,
}

/// An evaluation was cancelled by its progress callback.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cancelled {
    /// Points done.
    pub done: usize,
    /// Points asked for.
    pub total: usize,
}

/// The catalog of a scenario, prepared for its epoch.
pub type CatalogProvider<'a> =
    dyn Fn(&ResolvedScenario) -> Result<Arc<PreparedCatalog>, PadsError> + 'a;

/// What points of one schedule share.
#[derive(Debug)]
pub struct GroupWork {
    key: ResolvedScenario,
    schedule: Schedule,
    availability: AvailabilitySummary,
}

/// Largest number of group results a [`TradeCache`] keeps between calls.
const CACHE_GROUPS: usize = 32;

/// Work kept between evaluations (a page worker asks for a study in pieces): the schedules of
/// the last groups and the source split's quadrature nodes of the last one. A pure cache.
#[derive(Debug, Default)]
pub struct TradeCache {
    groups: Vec<Arc<GroupWork>>,
    memo: (Option<Arc<GroupWork>>, SplitMemo),
    /// Schedules computed so far.
    pub schedules_computed: usize,
}

impl TradeCache {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// Forgets everything (a catalog the schedules came from was replaced).
    pub fn clear(&mut self) {
        *self = Self {
            schedules_computed: self.schedules_computed,
            ..Self::default()
        };
    }

    fn cached(&self, key: &ResolvedScenario) -> Option<Arc<GroupWork>> {
        self.groups.iter().find(|g| g.key == *key).cloned()
    }

    fn keep(&mut self, g: Arc<GroupWork>) {
        if self.groups.len() >= CACHE_GROUPS {
            self.groups.remove(0);
        }
        self.groups.push(g);
    }
}

/// How an evaluation runs: where prepared catalogs come from, on how many threads, and the
/// work kept between calls.
pub struct EvalContext<'a> {
    catalogs: &'a CatalogProvider<'a>,
    jobs: usize,
    /// The work kept between calls.
    pub cache: TradeCache,
}

impl std::fmt::Debug for EvalContext<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EvalContext")
            .field("jobs", &self.jobs)
            .field("cache", &self.cache)
            .finish()
    }
}

impl<'a> EvalContext<'a> {
    /// A context taking prepared catalogs from `catalogs`, on `jobs` threads (1: this thread;
    /// 0: every core; more than 1 needs the `parallel` feature, else runs on this thread).
    pub fn new(catalogs: &'a CatalogProvider<'a>, jobs: usize) -> Self {
        Self::with_cache(catalogs, jobs, TradeCache::new())
    }

    /// [`Self::new`] with the work kept from earlier calls.
    pub fn with_cache(catalogs: &'a CatalogProvider<'a>, jobs: usize, cache: TradeCache) -> Self {
        Self {
            catalogs,
            jobs,
            cache,
        }
    }

    /// The number of threads evaluations use.
    pub fn threads(&self) -> usize {
        #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
        {
            if self.jobs == 0 {
                return rayon::current_num_threads().max(1);
            }
            self.jobs
        }
        #[cfg(not(all(feature = "parallel", not(target_arch = "wasm32"))))]
        1
    }
}

/// The group work of `r` (its schedule inputs `key`) with its catalog prepared.
fn group_work(
    r: &ResolvedScenario,
    key: ResolvedScenario,
    prepared: Option<&PreparedCatalog>,
) -> GroupWork {
    let (schedule, availability) = match (&r.schedule, prepared) {
        (None, Some(p)) if r.tracker_kinds.kind == TrackerKind::SingleGimbal => {
            let a = availability::compute(&r.availability_input(), p);
            (schedule_prepared(r, p, Some(&a)), Some(a))
        }
        (None, Some(p)) => (schedule_prepared(r, p, None), None),
        _ => (schedule_prepared_user(r), None),
    };
    let availability = availability_summary(availability.as_ref(), &schedule);
    GroupWork {
        key,
        schedule,
        availability,
    }
}

fn schedule_prepared_user(r: &ResolvedScenario) -> Schedule {
    match &r.schedule {
        Some(user) => Schedule::from_user(user),
        // Unreachable: a scenario without a user list has its catalog prepared.
        None => Schedule {
            period_s: r.orbit.period_s(),
            sightings: vec![],
            source: covariance::ScheduleSource::Availability,
        },
    }
}

/// The availability figures: the single gimbal's (`pads availability`), or the schedule's
/// measurements and largest interval (`pads compare`).
pub fn availability_summary(
    a: Option<&AvailabilityResult>,
    schedule: &Schedule,
) -> AvailabilitySummary {
    match a {
        Some(a) => AvailabilitySummary {
            sightings_per_orbit: a.sightings.len(),
            max_gap_deg: a.gaps.max_deg,
            max_gap_s: a.gaps.max_s,
            mean_gap_deg: a.gaps.mean_deg,
            period_s: a.orbit_period_s,
        },
        None => {
            let n = schedule.sightings.len();
            let gap = compare::max_gap_s(schedule);
            AvailabilitySummary {
                sightings_per_orbit: n,
                max_gap_deg: 360.0 * gap / schedule.period_s,
                max_gap_s: gap,
                mean_gap_deg: if n == 0 { 360.0 } else { 360.0 / n as f64 },
                period_s: schedule.period_s,
            }
        }
    }
}

/// The analysis of one point `r` over the group's schedule, with what `needs` asks for.
fn analyse_point(
    r: &ResolvedScenario,
    g: &GroupWork,
    metrics: &[Metric],
    memo: &mut SplitMemo,
) -> Result<PointAnalysis, PadsError> {
    let needs = needs_of(metrics);
    let want_cov = metrics.iter().any(|m| m.needs() == MetricNeeds::Covariance);
    let want_budget = needs == MetricNeeds::Budget;
    let schedule = &g.schedule;
    let mut cov: Option<CovarianceResult> = None;
    let mut bud: Option<BudgetResult> = None;
    if needs >= MetricNeeds::Covariance {
        let config = r.covariance_config();
        let options = RunOptions {
            dense_points: 0,
            ..RunOptions::default()
        };
        let sources = budget_sources(r, &config);
        if want_budget && config.fidelity == Fidelity::Corrected {
            // One run: its trace gives the budget's covariance rows.
            let (c, trace) =
                covariance::run_traced(&config, schedule, &options).map_err(in_document)?;
            let b = budget::compute_with_trace_memo(&sources, &r.budget, schedule, &trace, memo)
                .map_err(in_document)?;
            cov = Some(c);
            bud = Some(b);
        } else {
            if want_cov {
                cov = Some(covariance::run_with(&config, schedule, &options).map_err(in_document)?);
            }
            if want_budget {
                bud = Some(budget::compute(&sources, &r.budget, schedule).map_err(in_document)?);
            }
        }
    }
    Ok(PointAnalysis::of(
        metrics,
        &g.availability,
        &compare::kind_hardware(r, r.tracker_kinds.kind),
        cov.as_ref(),
        bud.as_ref(),
    ))
}

impl PointAnalysis {
    /// The analysis of a point from its parts: `metrics` from the availability figures, the
    /// covariance run and the budget (what a metric needs and is absent stays absent).
    pub fn of(
        metrics: &[Metric],
        availability: &AvailabilitySummary,
        hardware: &HardwareTotals,
        cov: Option<&CovarianceResult>,
        bud: Option<&BudgetResult>,
    ) -> Self {
        let a = availability;
        let mut m = PointMetrics::default();
        for metric in metrics {
            match metric {
                Metric::SightingsPerOrbit => m.sightings_per_orbit = Some(a.sightings_per_orbit),
                Metric::MaxGapDeg => m.max_gap_deg = Some(a.max_gap_deg),
                Metric::MeanGapDeg => m.mean_gap_deg = Some(a.mean_gap_deg),
                Metric::MeanSigmaArcsec => m.mean_sigma_arcsec = cov.map(|c| c.mean_sigma_arcsec),
                Metric::RssMeanSigmaArcsec => {
                    m.rss_mean_sigma_arcsec = cov.map(|c| {
                        let s = c.mean_sigma_arcsec;
                        (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt()
                    })
                }
                Metric::WorstSigmaArcsec => {
                    m.worst_sigma_arcsec = cov.map(|c| c.max_pre_sigma_after_settle_arcsec)
                }
                Metric::FinalBiasSigmaDegPerH => {
                    m.final_bias_sigma_deg_per_h = cov.map(|c| c.final_bias_sigma_deg_per_h)
                }
                Metric::BudgetTotalArcsec => m.budget_total_arcsec = bud.map(|b| b.total_arcsec),
                Metric::Pass => m.pass = bud.map(|b| b.meets_goal.iter().all(|&x| x)),
                Metric::MarginArcsec => m.margin_arcsec = bud.map(|b| b.margin_arcsec),
                Metric::MassKg => m.mass_kg = Some(hardware.mass_kg),
                Metric::PowerW => m.power_w = Some(hardware.power_w),
            }
        }
        Self {
            metrics: m,
            availability: a.clone(),
            covariance: cov.map(CovarianceSummary::of),
            budget: bud.map(|b| BudgetSummary {
                total_arcsec: b.total_arcsec,
                goal_arcsec: b.goal_arcsec,
                margin_arcsec: b.margin_arcsec,
                meets_goal: b.meets_goal,
            }),
        }
    }
}

/// The full analysis of one scenario (every metric), as a batch line gets it.
pub fn analyse(
    resolved: ResolvedScenario,
    catalogs: &CatalogProvider<'_>,
) -> Result<PointAnalysis, PointError> {
    let mut context = EvalContext::new(catalogs, 1);
    let job = PointJob {
        resolved: Ok(resolved),
        group: 0,
    };
    evaluate(vec![job], MetricNeeds::Budget, &mut context, &mut |_, _| {
        true
    })
    .map_err(|_| PointError::from(PadsError::NoUserCatalog))?
    .pop()
    .expect("one job, one result")
}

/// The metrics a [`MetricNeeds`] level computes (every metric up to it).
fn metrics_for(needs: MetricNeeds) -> Vec<Metric> {
    Metric::ALL
        .into_iter()
        .filter(|m| m.needs() <= needs)
        .collect()
}

/// One piece of work: points with the same schedule inputs.
struct Unit {
    /// Position (in the job list) of the point whose key is the unit's.
    first: usize,
    /// Positions in the job list.
    jobs: Vec<usize>,
}

/// Largest number of points of one unit of work (a group larger than this is split, so that a
/// study of one schedule still runs on every core).
const UNIT_POINTS: usize = 32;
/// Points evaluated between two progress reports of a parallel evaluation (and the most whose
/// groups are held at once).
const BATCH_POINTS: usize = 2048;

/// Evaluates `jobs` with every metric up to `needs` (a trade study passes its own metrics
/// through [`TradeStudy::run`]). Results are in job order. `progress(done, total)` is called
/// after each point (after each batch of points when running on several threads); returning
/// `false` cancels.
pub fn evaluate(
    jobs: Vec<PointJob>,
    needs: MetricNeeds,
    context: &mut EvalContext<'_>,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<Vec<Result<PointAnalysis, PointError>>, Cancelled> {
    evaluate_metrics(jobs, &metrics_for(needs), context, progress)
}

/// [`evaluate`] computing `metrics` only.
pub fn evaluate_metrics(
    jobs: Vec<PointJob>,
    metrics: &[Metric],
    context: &mut EvalContext<'_>,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<Vec<Result<PointAnalysis, PointError>>, Cancelled> {
    let total = jobs.len();
    let mut out: Vec<Option<Result<PointAnalysis, PointError>>> = vec![None; total];
    // Points of one group hint together (in order of first appearance), in batches.
    let mut order: Vec<usize> = (0..total).collect();
    order.sort_by_key(|&i| jobs[i].group);
    let threads = context.threads();
    let mut done = 0;
    for batch in order.chunks(BATCH_POINTS) {
        // Units: consecutive points with equal schedule inputs (the hint only orders them); an
        // invalid point is a unit of its own (its result is its error).
        let mut keys: Vec<Option<ResolvedScenario>> = Vec::new();
        let mut units: Vec<Unit> = Vec::new();
        for &i in batch {
            let key = jobs[i].resolved.as_ref().ok().map(schedule_inputs);
            let same = key.is_some()
                && units.last().is_some_and(|u| u.jobs.len() < UNIT_POINTS)
                && keys.last().is_some_and(|k| *k == key);
            if same {
                units.last_mut().expect("a unit").jobs.push(i);
            } else {
                units.push(Unit {
                    first: i,
                    jobs: vec![i],
                });
                keys.push(key);
            }
        }
        let works = group_works(&jobs, &units, &keys, context);
        if threads > 1 {
            #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
            for (i, r) in parallel_units(&jobs, &units, &works, metrics, threads) {
                out[i] = Some(r);
            }
            done += batch.len();
            if !progress(done, total) {
                return Err(Cancelled { done, total });
            }
            continue;
        }
        for (u, work) in units.iter().zip(&works) {
            let shared = work.as_ref().ok();
            if shared.is_some()
                && !context
                    .cache
                    .memo
                    .0
                    .as_ref()
                    .zip(shared)
                    .is_some_and(|(a, b)| Arc::ptr_eq(a, b))
            {
                context.cache.memo = (shared.cloned(), SplitMemo::new());
            }
            for &i in &u.jobs {
                out[i] = Some(point(&jobs[i], work, metrics, &mut context.cache.memo.1));
                done += 1;
                if !progress(done, total) {
                    return Err(Cancelled { done, total });
                }
            }
        }
    }
    Ok(out
        .into_iter()
        .map(|o| o.expect("every job was evaluated"))
        .collect())
}

/// One point over its unit's work (or the unit's catalog error).
fn point(
    job: &PointJob,
    work: &Result<Arc<GroupWork>, PadsError>,
    metrics: &[Metric],
    memo: &mut SplitMemo,
) -> Result<PointAnalysis, PointError> {
    let r = job.resolved.as_ref().map_err(Clone::clone)?;
    let work = work.as_ref().map_err(|e| PointError::from(e.clone()))?;
    analyse_point(r, work, metrics, memo).map_err(PointError::from)
}

/// The work of each unit (`keys`: its schedule inputs; none for an invalid point): from the
/// context's cache, or computed with its prepared catalog (in parallel when running on several
/// threads). A catalog that cannot be had (no user catalog loaded) is the error of the unit's
/// points.
fn group_works(
    jobs: &[PointJob],
    units: &[Unit],
    keys: &[Option<ResolvedScenario>],
    context: &mut EvalContext<'_>,
) -> Vec<Result<Arc<GroupWork>, PadsError>> {
    let mut todo: Vec<(usize, ResolvedScenario, Option<Arc<PreparedCatalog>>)> = Vec::new();
    let mut failed: Vec<(ResolvedScenario, PadsError)> = Vec::new();
    for (u, key) in units.iter().zip(keys) {
        let Some(key) = key else { continue };
        if context.cache.cached(key).is_some()
            || todo.iter().any(|(_, k, _)| k == key)
            || failed.iter().any(|(k, _)| k == key)
        {
            continue;
        }
        let r = jobs[u.first]
            .resolved
            .as_ref()
            .expect("a unit with a key is valid");
        if r.schedule.is_some() {
            todo.push((u.first, key.clone(), None));
            continue;
        }
        match (context.catalogs)(r) {
            Ok(p) => todo.push((u.first, key.clone(), Some(p))),
            Err(e) => failed.push((key.clone(), e)),
        }
    }
    let computed: Vec<Arc<GroupWork>> = compute_groups(jobs, todo, context.threads())
        .into_iter()
        .map(Arc::new)
        .collect();
    context.cache.schedules_computed += computed.len();
    let works: Vec<Result<Arc<GroupWork>, PadsError>> = keys
        .iter()
        .map(|key| {
            // An invalid point's unit: never used (the point's own error is its result).
            let Some(key) = key else {
                return Err(PadsError::NoUserCatalog);
            };
            if let Some(g) = computed.iter().find(|g| g.key == *key) {
                return Ok(g.clone());
            }
            if let Some((_, e)) = failed.iter().find(|(k, _)| k == key) {
                return Err(e.clone());
            }
            Ok(context.cache.cached(key).expect("cached or computed above"))
        })
        .collect();
    for g in computed {
        context.cache.keep(g);
    }
    works
}

fn compute_groups(
    jobs: &[PointJob],
    todo: Vec<(usize, ResolvedScenario, Option<Arc<PreparedCatalog>>)>,
    threads: usize,
) -> Vec<GroupWork> {
    let one = |(i, key, p): (usize, ResolvedScenario, Option<Arc<PreparedCatalog>>)| {
        let r = jobs[i].resolved.as_ref().expect("a unit's point is valid");
        group_work(r, key, p.as_deref())
    };
    #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
    if threads > 1 && todo.len() > 1 {
        use rayon::prelude::*;
        return pool(threads).install(|| todo.into_par_iter().map(one).collect());
    }
    let _ = threads;
    todo.into_iter().map(one).collect()
}

#[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
}

#[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
fn parallel_units(
    jobs: &[PointJob],
    units: &[Unit],
    works: &[Result<Arc<GroupWork>, PadsError>],
    metrics: &[Metric],
    threads: usize,
) -> Vec<(usize, Result<PointAnalysis, PointError>)> {
    use rayon::prelude::*;
    pool(threads).install(|| {
        units
            .par_iter()
            .zip(works)
            .flat_map_iter(|(u, work)| {
                let mut memo = SplitMemo::new();
                u.jobs
                    .iter()
                    .map(|&i| (i, point(&jobs[i], work, metrics, &mut memo)))
                    .collect::<Vec<_>>()
            })
            .collect()
    })
}
