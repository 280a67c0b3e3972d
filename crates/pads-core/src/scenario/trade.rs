//! Trade-study definitions: a fixed scenario document, 1 to [`MAX_TRADE_AXES`] varied inputs
//! by document path, and the metrics wanted; the inputs a study may vary ([`trade_fields`]:
//! labels, units, rules, default ranges); and the scenario document of each design point.
//!
//! A varied input is a scalar numeric field of the document (`tracker.mag_limit`,
//! `gyro.sigma_v_arcsec_per_sqrt_s`, …), the derived `tracker.gimbal_freedom_deg` (sets
//! `gimbal_min_deg` = −v and `gimbal_max_deg` = +v), or a choice field (`gyro.preset`,
//! `tracker.kind`, `orbit.preset`, `catalog`, `fidelity`, …) with a list of names. Values are
//! `"start:stop:step"` (stop included when the steps reach it), a comma list `"a,b,c"`, or a
//! JSON list. Points are the grid of every combination, in row-major order (the last input
//! varies fastest).
//!
//! Setting a field replaces its alternatives, as a user editing the document would: a size
//! replaces `orbit.preset` (and the other size), `tracker.boresight_deg` replaces
//! `tracker.boresight`, `gyro.sigma_v_arcsec_per_sqrt_s` replaces `gyro.arw_deg_per_sqrt_h`
//! (and so on for each alternative group), `sun_longitude_deg` replaces `epoch_utc`; a preset
//! (`gyro.preset`, `orbit.preset`) replaces its whole section, before the other inputs are set.
//!
//! The definition is checked as a whole (unknown path, a range for a choice field, an empty
//! range, more than [`MAX_TRADE_POINTS`] points: errors naming `vary[i]`); each point's document
//! is checked by the scenario's own rules when it is analysed, so an invalid combination is
//! that point's error, not the study's.

use super::{ResolvedScenario, Scenario};
use crate::error::{ScenarioError, ValidationErrors};
use crate::rules::{FieldRule, json_number};
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// Most varied inputs of one study.
pub const MAX_TRADE_AXES: usize = 3;
/// Most design points of one study (100 000: under a minute on two cores for the default
/// scenario's full analysis; larger studies are split with `pads batch` or several ranges).
pub const MAX_TRADE_POINTS: usize = 100_000;

/// `tracker.gimbal_freedom_deg`: the derived symmetric gimbal freedom ±v.
pub const GIMBAL_FREEDOM_DEG: FieldRule = FieldRule::range(
    "tracker.gimbal_freedom_deg",
    "deg",
    0.0,
    180.0,
    "—",
    "trade input: symmetric gimbal freedom ±v (sets tracker.gimbal_min_deg = −v, tracker.gimbal_max_deg = v)",
)
.exclusive_min();

/// The number of points of a trade study (the product of its inputs' value counts).
pub const TRADE_POINTS: FieldRule = FieldRule::range(
    "trade.points",
    "",
    1.0,
    MAX_TRADE_POINTS as f64,
    "—",
    "design points of a study (1 to 3 varied inputs: every combination)",
)
.whole();

/// The rules of a trade definition (the reference tables of `pads rules`).
pub const RULES: &[&FieldRule] = &[&GIMBAL_FREEDOM_DEG, &TRADE_POINTS];

/// A figure of merit of a design point. Per-axis metrics are [roll, pitch, yaw].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "TradeMetric"))]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Sightings per orbit (`pads availability`'s count; measurements per orbit for the two-axis
    /// tracker, fixed heads and a user schedule, as `pads compare` counts them).
    SightingsPerOrbit,
    /// Largest gap between sightings, degrees of orbit angle.
    MaxGapDeg,
    /// Mean gap, degrees (360 / sightings).
    MeanGapDeg,
    /// Time-averaged attitude σ over the performance window, arcsec, per axis.
    MeanSigmaArcsec,
    /// √(Σ mean σ²) over the three axes, arcsec.
    RssMeanSigmaArcsec,
    /// Largest pre-update σ after the settling time, arcsec, per axis.
    WorstSigmaArcsec,
    /// Gyro-bias σ at the end of the run, °/h, per axis.
    FinalBiasSigmaDegPerH,
    /// Error-budget total (RSS of every row), arcsec, per axis.
    BudgetTotalArcsec,
    /// Whether the budget total is within the goal on every axis.
    Pass,
    /// Goal − budget total, arcsec, per axis.
    MarginArcsec,
    /// Total mass of the point's tracker kind's hardware (the scenario's `hardware`), kg.
    MassKg,
    /// Total power of the point's tracker kind's hardware, W.
    PowerW,
}

/// What a metric needs computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum MetricNeeds {
    /// The star schedule only.
    Availability,
    /// The covariance run.
    Covariance,
    /// The error budget (its source split).
    Budget,
}

impl Metric {
    /// Every metric, in the order results list them.
    pub const ALL: [Metric; 12] = [
        Self::SightingsPerOrbit,
        Self::MaxGapDeg,
        Self::MeanGapDeg,
        Self::MeanSigmaArcsec,
        Self::RssMeanSigmaArcsec,
        Self::WorstSigmaArcsec,
        Self::FinalBiasSigmaDegPerH,
        Self::BudgetTotalArcsec,
        Self::Pass,
        Self::MarginArcsec,
        Self::MassKg,
        Self::PowerW,
    ];

    /// The metric's name in documents and results.
    pub fn name(self) -> &'static str {
        match self {
            Self::SightingsPerOrbit => "sightings_per_orbit",
            Self::MaxGapDeg => "max_gap_deg",
            Self::MeanGapDeg => "mean_gap_deg",
            Self::MeanSigmaArcsec => "mean_sigma_arcsec",
            Self::RssMeanSigmaArcsec => "rss_mean_sigma_arcsec",
            Self::WorstSigmaArcsec => "worst_sigma_arcsec",
            Self::FinalBiasSigmaDegPerH => "final_bias_sigma_deg_per_h",
            Self::BudgetTotalArcsec => "budget_total_arcsec",
            Self::Pass => "pass",
            Self::MarginArcsec => "margin_arcsec",
            Self::MassKg => "mass_kg",
            Self::PowerW => "power_w",
        }
    }

    /// The metric of a name.
    pub fn from_name(name: &str) -> Option<Metric> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// A label for tables and charts.
    pub fn label(self) -> &'static str {
        match self {
            Self::SightingsPerOrbit => "Sightings per orbit",
            Self::MaxGapDeg => "Largest gap (deg)",
            Self::MeanGapDeg => "Mean gap (deg)",
            Self::MeanSigmaArcsec => "Mean attitude σ (arcsec)",
            Self::RssMeanSigmaArcsec => "RSS of mean σ (arcsec)",
            Self::WorstSigmaArcsec => "Worst pre-update σ (arcsec)",
            Self::FinalBiasSigmaDegPerH => "Final bias σ (deg/h)",
            Self::BudgetTotalArcsec => "Budget total (arcsec)",
            Self::Pass => "Meets the goal",
            Self::MarginArcsec => "Margin to the goal (arcsec)",
            Self::MassKg => "Hardware mass (kg)",
            Self::PowerW => "Hardware power (W)",
        }
    }

    /// Whether the metric has one value per axis (roll, pitch, yaw).
    pub fn per_axis(self) -> bool {
        matches!(
            self,
            Self::MeanSigmaArcsec
                | Self::WorstSigmaArcsec
                | Self::FinalBiasSigmaDegPerH
                | Self::BudgetTotalArcsec
                | Self::MarginArcsec
        )
    }

    /// What it needs computed.
    pub fn needs(self) -> MetricNeeds {
        match self {
            // The hardware totals need only the document: the least the evaluation does.
            Self::SightingsPerOrbit
            | Self::MaxGapDeg
            | Self::MeanGapDeg
            | Self::MassKg
            | Self::PowerW => MetricNeeds::Availability,
            Self::MeanSigmaArcsec
            | Self::RssMeanSigmaArcsec
            | Self::WorstSigmaArcsec
            | Self::FinalBiasSigmaDegPerH => MetricNeeds::Covariance,
            Self::BudgetTotalArcsec | Self::Pass | Self::MarginArcsec => MetricNeeds::Budget,
        }
    }
}

/// One value of a varied input: a number, or a name of a choice field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum TradeValue {
    /// A number.
    Number(f64),
    /// A name.
    Name(String),
}

impl TradeValue {
    /// The value as text (numbers as JSON writes them, names as they are).
    pub fn text(&self) -> String {
        match self {
            Self::Number(v) => json_number(*v),
            Self::Name(s) => s.clone(),
        }
    }

    /// The number, if it is one.
    pub fn number(&self) -> Option<f64> {
        match self {
            Self::Number(v) => Some(*v),
            Self::Name(_) => None,
        }
    }

    fn json(&self) -> Value {
        match self {
            Self::Number(v) => serde_json::json!(v),
            Self::Name(s) => Value::String(s.clone()),
        }
    }
}

/// The values of a varied input as written: a text spec or a JSON list.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum ValuesInput {
    /// `"start:stop:step"`, `"a,b,c"` or a single value.
    Spec(String),
    /// Numbers (numeric fields) or names (choice fields).
    List(Vec<TradeValue>),
}

/// One varied input of a definition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct VaryInput {
    /// Document path of the field (see [`trade_fields`]).
    pub path: String,
    /// Its values.
    pub values: ValuesInput,
}

/// A trade-study definition: the fixed scenario, the varied inputs and the metrics.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct TradeDefinition {
    /// The fixed inputs (a scenario document; absent: the default scenario).
    #[serde(default)]
    pub scenario: Scenario,
    /// 1 to [`MAX_TRADE_AXES`] varied inputs.
    pub vary: Vec<VaryInput>,
    /// The metrics to compute (absent: every metric). Only what they need is computed: the
    /// availability metrics alone need no covariance run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub metrics: Option<Vec<Metric>>,
}

/// Whether a field takes numbers or names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum FieldKind {
    /// A number with a [`FieldRule`].
    Number,
    /// One of a list of names.
    Choice,
}

/// An input a trade study may vary.
#[derive(Debug, Clone, Copy)]
pub struct TradeField {
    /// Document path.
    pub path: &'static str,
    /// A label for controls and charts.
    pub label: &'static str,
    /// Numbers or names.
    pub kind: FieldKind,
    /// The rule of a numeric field.
    pub rule: Option<&'static FieldRule>,
    /// The names of a choice field.
    pub choices: &'static [&'static str],
    /// A sensible default range (`"start:stop:step"`) or list.
    pub default_values: &'static str,
    /// Whether the star schedule can depend on the field (points that differ only in fields
    /// where this is false share one schedule).
    pub schedule: bool,
    /// Document paths the field replaces (its alternatives); `*` at the end: the whole section.
    pub replaces: &'static [&'static str],
    /// The field's value in a resolved scenario (and its document).
    current: fn(&Scenario, &ResolvedScenario) -> Option<TradeValue>,
}

impl TradeField {
    /// The field's value in `scenario` (resolved as `resolved`), when it has one.
    pub fn current(&self, scenario: &Scenario, resolved: &ResolvedScenario) -> Option<TradeValue> {
        (self.current)(scenario, resolved)
    }

    /// The unit of a numeric field ("" for choices).
    pub fn unit(&self) -> &'static str {
        self.rule.map_or("", |r| r.unit)
    }

    /// The default values, parsed.
    pub fn default_list(&self) -> Vec<TradeValue> {
        parse_values(self, &ValuesInput::Spec(self.default_values.into()), "").unwrap_or_default()
    }
}

fn num(v: f64) -> Option<TradeValue> {
    Some(TradeValue::Number(v))
}

fn name_of<T: Serialize>(v: &T) -> Option<TradeValue> {
    match serde_json::to_value(v) {
        Ok(Value::String(s)) => Some(TradeValue::Name(s)),
        _ => None,
    }
}

macro_rules! number_field {
    ($path:literal, $label:literal, $rule:expr, $default:literal, $schedule:expr, $replaces:expr, $current:expr) => {
        TradeField {
            path: $path,
            label: $label,
            kind: FieldKind::Number,
            rule: Some(&$rule),
            choices: &[],
            default_values: $default,
            schedule: $schedule,
            replaces: $replaces,
            current: $current,
        }
    };
}

macro_rules! choice_field {
    ($path:literal, $label:literal, $choices:expr, $default:literal, $replaces:expr, $current:expr) => {
        TradeField {
            path: $path,
            label: $label,
            kind: FieldKind::Choice,
            rule: None,
            choices: $choices,
            default_values: $default,
            schedule: true,
            replaces: $replaces,
            current: $current,
        }
    };
}

use super::budget as b;
use super::calibration as cal;
use super::filter as f;
use super::gyro as g;
use super::hardware as hw;
use super::kinds as k;
use super::orbit as o;
use super::tracker as t;

/// Every input a trade study may vary, in document order.
pub static TRADE_FIELDS: &[TradeField] = &[
    number_field!(
        "orbit.altitude_km",
        "Orbit altitude",
        o::ALTITUDE_KM,
        "1000:36000:5000",
        true,
        &["orbit.preset", "orbit.radius_km"],
        |_, r| num(r.orbit.altitude_km())
    ),
    number_field!(
        "orbit.radius_km",
        "Orbit radius",
        o::RADIUS_KM,
        "7000:42000:5000",
        true,
        &["orbit.preset", "orbit.altitude_km"],
        |_, r| num(r.orbit.radius_km)
    ),
    number_field!(
        "orbit.inclination_deg",
        "Orbit inclination",
        o::INCLINATION_DEG,
        "0:90:15",
        true,
        &[],
        |_, r| num(r.orbit.inclination_deg)
    ),
    number_field!(
        "orbit.raan_deg",
        "Orbit node (RAAN)",
        o::RAAN_DEG,
        "0:330:30",
        true,
        &[],
        |_, r| num(r.orbit.raan_deg)
    ),
    number_field!(
        "sun_longitude_deg",
        "Season (sun longitude)",
        super::SUN_LONGITUDE_DEG,
        "0:330:30",
        true,
        &["epoch_utc", "apparent_places"],
        |_, r| num(r.sun_longitude_deg)
    ),
    number_field!(
        "sky_update_orbits",
        "Orbits between sky updates",
        super::SKY_UPDATE_ORBITS,
        "0:5:1",
        true,
        &[],
        |_, r| num(r.sky_update_orbits as f64)
    ),
    number_field!(
        "tracker.boresight_deg",
        "Boresight from zenith",
        t::BORESIGHT_DEG,
        "-90:90:15",
        true,
        &["tracker.boresight"],
        |_, r| num(r.tracker.boresight_deg)
    ),
    number_field!(
        "tracker.gimbal_freedom_deg",
        "Gimbal freedom ±",
        GIMBAL_FREEDOM_DEG,
        "20:90:10",
        true,
        &["tracker.gimbal_min_deg", "tracker.gimbal_max_deg"],
        |_, r| {
            (r.tracker.gimbal_min_deg == -r.tracker.gimbal_max_deg)
                .then_some(TradeValue::Number(r.tracker.gimbal_max_deg))
        }
    ),
    number_field!(
        "tracker.gimbal_min_deg",
        "Lower gimbal limit",
        t::GIMBAL_MIN_DEG,
        "-90:-10:10",
        true,
        &[],
        |_, r| num(r.tracker.gimbal_min_deg)
    ),
    number_field!(
        "tracker.gimbal_max_deg",
        "Upper gimbal limit",
        t::GIMBAL_MAX_DEG,
        "10:90:10",
        true,
        &[],
        |_, r| num(r.tracker.gimbal_max_deg)
    ),
    number_field!(
        "tracker.mag_limit",
        "Magnitude limit",
        t::MAG_LIMIT,
        "2:6:0.5",
        true,
        &[],
        |_, r| num(r.tracker.mag_limit)
    ),
    number_field!(
        "tracker.sun_exclusion_deg",
        "Sun exclusion",
        t::SUN_EXCLUSION_DEG,
        "20:90:10",
        true,
        &[],
        |_, r| num(r.tracker.sun_exclusion_deg)
    ),
    number_field!(
        "tracker.earth_margin_deg",
        "Earth-limb margin",
        t::EARTH_MARGIN_DEG,
        "0:30:5",
        true,
        &[],
        |_, r| num(r.tracker.earth_margin_deg)
    ),
    number_field!(
        "tracker.moon_exclusion_deg",
        "Moon exclusion",
        t::MOON_EXCLUSION_DEG,
        "0:40:5",
        true,
        &[],
        |_, r| r.tracker.moon_exclusion_deg.and_then(num)
    ),
    number_field!(
        "tracker.cross_scan_fov_deg",
        "Cross-scan field of view",
        t::CROSS_SCAN_FOV_DEG,
        "0.5:5:0.5",
        true,
        &[],
        |_, r| r.tracker.cross_scan_fov_deg.and_then(num)
    ),
    number_field!(
        "tracker.noise_arcsec",
        "Tracker noise",
        t::NOISE_ARCSEC,
        "0.5:6:0.5",
        false,
        &[],
        |_, r| {
            let t = &r.tracker;
            (t.noise_cross_scan_arcsec == t.noise_along_scan_arcsec && t.encoder.is_none())
                .then_some(TradeValue::Number(t.noise_cross_scan_arcsec))
        }
    ),
    number_field!(
        "tracker.noise_cross_scan_arcsec",
        "Cross-scan noise",
        t::NOISE_CROSS_SCAN_ARCSEC,
        "0.5:6:0.5",
        false,
        &[],
        |_, r| num(r.tracker.noise_cross_scan_arcsec)
    ),
    number_field!(
        "tracker.noise_along_scan_arcsec",
        "Along-scan noise",
        t::NOISE_ALONG_SCAN_ARCSEC,
        "0.5:6:0.5",
        false,
        &[],
        |_, r| {
            r.tracker
                .encoder
                .is_none()
                .then_some(TradeValue::Number(r.tracker.noise_along_scan_arcsec))
        }
    ),
    number_field!(
        "repeat_period_s",
        "Repeat period of the sightings list",
        super::sightings::REPEAT_PERIOD_S,
        "3600:86400:3600",
        true,
        &[],
        |_, r| r.schedule.as_ref().and_then(|s| num(s.repeat_period_s))
    ),
    number_field!(
        "tracker.measurements_per_pass",
        "Measurements per pass",
        k::MEASUREMENTS_PER_PASS,
        "1:9:2",
        true,
        &[],
        |_, r| num(r.tracker_kinds.passes.measurements_per_pass as f64)
    ),
    number_field!(
        "tracker.pass_interval_s",
        "Time between pass measurements",
        k::PASS_INTERVAL,
        "5:60:5",
        true,
        &[],
        |_, r| r.tracker_kinds.passes.pass_interval_s.and_then(num)
    ),
    number_field!(
        "tracker.two_axis.inner_min_deg",
        "Two-axis inner gimbal lower limit",
        k::INNER_MIN,
        "-30:0:5",
        true,
        &[],
        |_, r| num(r.tracker_kinds.two_axis.inner_min_deg)
    ),
    number_field!(
        "tracker.two_axis.inner_max_deg",
        "Two-axis inner gimbal upper limit",
        k::INNER_MAX,
        "0:30:5",
        true,
        &[],
        |_, r| num(r.tracker_kinds.two_axis.inner_max_deg)
    ),
    number_field!(
        "tracker.two_axis.update_period_s",
        "Two-axis time between acquisitions",
        k::TWO_AXIS_PERIOD,
        "60:600:60",
        true,
        &[],
        |_, r| num(r.tracker_kinds.two_axis.update_period_s)
    ),
    number_field!(
        "gyro.sigma_v_arcsec_per_sqrt_s",
        "Gyro angle random walk σ_v",
        g::SIGMA_V,
        "0.02:0.5:0.04",
        false,
        &["gyro.arw_deg_per_sqrt_h"],
        |_, r| num(r.gyro.sigma_v_arcsec_per_sqrt_s)
    ),
    number_field!(
        "gyro.sigma_u_arcsec_per_s3_2",
        "Gyro rate random walk σ_u",
        g::SIGMA_U,
        "0.00001:0.0001:0.00001",
        false,
        &["gyro.rrw_deg_per_h3_2", "gyro.bias_stability_deg_per_h"],
        |_, r| num(r.gyro.sigma_u_arcsec_per_s3_2)
    ),
    number_field!(
        "gyro.arw_deg_per_sqrt_h",
        "Gyro ARW",
        g::ARW,
        "0.0005:0.01:0.0005",
        false,
        &["gyro.sigma_v_arcsec_per_sqrt_s"],
        |_, r| num(r.gyro.arw_deg_per_sqrt_h())
    ),
    number_field!(
        "gyro.rrw_deg_per_h3_2",
        "Gyro RRW",
        g::RRW,
        "0.0005:0.006:0.0005",
        false,
        &[
            "gyro.sigma_u_arcsec_per_s3_2",
            "gyro.bias_stability_deg_per_h"
        ],
        |_, r| num(r.gyro.rrw_deg_per_h3_2())
    ),
    number_field!(
        "gyro.bias_stability_deg_per_h",
        "Gyro bias stability",
        g::BIAS_STABILITY,
        "0.0005:0.006:0.0005",
        false,
        &["gyro.sigma_u_arcsec_per_s3_2", "gyro.rrw_deg_per_h3_2"],
        |s, _| {
            s.gyro
                .as_ref()
                .and_then(|g| g.bias_stability_deg_per_h)
                .and_then(num)
        }
    ),
    number_field!(
        "gyro.angle_white_noise_arcsec",
        "Gyro angle white noise",
        g::ANGLE_WHITE_NOISE,
        "0:1:0.1",
        false,
        &[],
        |_, r| num(r.gyro.angle_white_noise_arcsec)
    ),
    number_field!(
        "gyro.quantization_arcsec",
        "Gyro output quantum",
        g::QUANTIZATION,
        "0:1:0.1",
        false,
        &[],
        |_, r| num(r.gyro.quantization_arcsec)
    ),
    number_field!(
        "filter.initial_bias_sigma_deg_per_h",
        "Initial bias σ",
        f::INITIAL_BIAS_SIGMA,
        "0.01:0.1:0.01",
        false,
        &[],
        |_, r| num(r.filter.initial_bias_sigma_deg_per_h)
    ),
    number_field!(
        "filter.duration_s",
        "Run length",
        f::DURATION,
        "43200:259200:43200",
        false,
        &[],
        |_, r| num(r.filter.duration_s)
    ),
    number_field!(
        "filter.settle_s",
        "Settling time",
        f::SETTLE,
        "0:43200:3600",
        false,
        &[],
        |_, r| num(r.filter.settle_s)
    ),
    number_field!(
        "budget.goal_arcsec",
        "Attitude goal",
        b::GOAL,
        "1:6:0.5",
        false,
        &[],
        |_, r| num(r.budget.goal_arcsec)
    ),
    number_field!(
        "calibration.gyro_scale_factor_sigma_ppm",
        "Gyro scale-factor σ (prior)",
        cal::SCALE_FACTOR_SIGMA,
        "10:100:10",
        false,
        &[],
        |_, r| r
            .calibration
            .as_ref()
            .and_then(|c| num(c.gyro_scale_factor_sigma_ppm))
    ),
    number_field!(
        "calibration.gyro_misalignment_sigma_arcsec",
        "Gyro misalignment σ (prior)",
        cal::MISALIGNMENT_SIGMA,
        "5:50:5",
        false,
        &[],
        |_, r| r
            .calibration
            .as_ref()
            .and_then(|c| num(c.gyro_misalignment_sigma_arcsec))
    ),
    number_field!(
        "calibration.tracker_misalignment_sigma_arcsec",
        "Tracker misalignment σ (prior)",
        cal::TRACKER_SIGMA,
        "5:50:5",
        false,
        &[],
        |_, r| r
            .calibration
            .as_ref()
            .and_then(|c| num(c.tracker_misalignment_sigma_arcsec))
    ),
    number_field!(
        "calibration.gyro_scale_factor_stability_ppm_per_sqrt_h",
        "Gyro scale-factor stability",
        cal::SCALE_FACTOR_STABILITY,
        "0:5:1",
        false,
        &[],
        |_, r| {
            r.calibration
                .as_ref()
                .and_then(|c| num(c.gyro_scale_factor_stability_ppm_per_sqrt_h))
        }
    ),
    number_field!(
        "calibration.gyro_misalignment_stability_arcsec_per_sqrt_h",
        "Gyro misalignment stability",
        cal::MISALIGNMENT_STABILITY,
        "0:2:0.5",
        false,
        &[],
        |_, r| {
            r.calibration
                .as_ref()
                .and_then(|c| num(c.gyro_misalignment_stability_arcsec_per_sqrt_h))
        }
    ),
    number_field!(
        "calibration.tracker_misalignment_stability_arcsec_per_sqrt_h",
        "Tracker misalignment stability",
        cal::TRACKER_STABILITY,
        "0:2:0.5",
        false,
        &[],
        |_, r| {
            r.calibration
                .as_ref()
                .and_then(|c| num(c.tracker_misalignment_stability_arcsec_per_sqrt_h))
        }
    ),
    choice_field!(
        "orbit.preset",
        "Orbit",
        &["geo", "geo1974", "leo500"],
        "geo,leo500",
        &["orbit.*"],
        |s, _| s
            .orbit
            .as_ref()
            .and_then(|o| o.preset)
            .and_then(|p| name_of(&p))
    ),
    choice_field!(
        "catalog",
        "Star catalog",
        &["hipparcos", "seed1974", "user"],
        "hipparcos,seed1974",
        &[],
        |_, r| name_of(&r.catalog)
    ),
    choice_field!(
        "fidelity",
        "Arithmetic",
        &["corrected", "seed1974"],
        "corrected,seed1974",
        &[],
        |_, r| name_of(&r.fidelity)
    ),
    choice_field!(
        "tracker.boresight",
        "Boresight mounting",
        &["zenith", "45N", "N", "45S", "S"],
        "zenith,45N,N,45S,S",
        &["tracker.boresight_deg"],
        |_, r| {
            crate::tracker::BoresightPreset::ALL
                .iter()
                .find(|p| p.boresight_deg() == r.tracker.boresight_deg)
                .map(|p| TradeValue::Name(p.name().to_string()))
        }
    ),
    choice_field!(
        "tracker.kind",
        "Tracker kind",
        &["single_gimbal", "two_axis", "fixed_head"],
        "single_gimbal,two_axis,fixed_head",
        &[],
        |_, r| name_of(&r.tracker_kinds.kind)
    ),
    choice_field!(
        "tracker.two_axis.selection",
        "Two-axis star selection",
        &["brightest", "best_conditioned"],
        "brightest,best_conditioned",
        &[],
        |_, r| name_of(&r.tracker_kinds.two_axis.selection)
    ),
    choice_field!(
        "tracker.encoder",
        "Gimbal encoder",
        &[
            "as_built",
            "passive_phase_shifter",
            "quiet_amplifiers",
            "crystal_vco",
            "both_fixes"
        ],
        "as_built,both_fixes",
        &[],
        |_, r| r.tracker.encoder.and_then(|e| name_of(&e.configuration))
    ),
    choice_field!(
        "gyro.preset",
        "Gyro",
        &[
            "report_case1",
            "report_case2",
            "k7g_gg334",
            "report_case4",
            "bendix64_pm_rig",
            "astrix120",
            "astrix200",
            "ln200s",
            "stim300"
        ],
        "report_case1,astrix200,ln200s,stim300",
        &["gyro.*"],
        |s, _| s
            .gyro
            .as_ref()
            .and_then(|g| g.preset)
            .and_then(|p| name_of(&p))
    ),
];

/// Every input a trade study may vary.
pub fn trade_fields() -> &'static [TradeField] {
    TRADE_FIELDS
}

/// The field at a document path (a hardware assembly's `hardware.<kind>[<i>].mass_kg` or
/// `.power_w`: [`HARDWARE_MASS_KG`], [`HARDWARE_POWER_W`]).
pub fn trade_field(path: &str) -> Option<&'static TradeField> {
    TRADE_FIELDS
        .iter()
        .find(|f| f.path == path)
        .or_else(|| hardware_path(path).map(|h| h.field))
}

/// The mass of one hardware assembly, `hardware.<kind>[<i>].mass_kg` (kind `single_gimbal`,
/// `two_axis` or `fixed_head`; `i` its place in the kind's list, the default list when the
/// scenario has none — report Table 2-1 for the single gimbal). Varying it moves the point's
/// `mass_kg`, not its accuracy: vary it with an accuracy input to draw the accuracy–mass trade.
pub static HARDWARE_MASS_KG: TradeField = TradeField {
    path: "hardware.<kind>[<i>].mass_kg",
    label: "Assembly mass",
    kind: FieldKind::Number,
    rule: Some(&hw::MASS_KG),
    choices: &[],
    default_values: "1:20:1",
    schedule: false,
    replaces: &[],
    current: |_, _| None,
};

/// The power of one hardware assembly, `hardware.<kind>[<i>].power_w` (see [`HARDWARE_MASS_KG`]).
pub static HARDWARE_POWER_W: TradeField = TradeField {
    path: "hardware.<kind>[<i>].power_w",
    label: "Assembly power",
    kind: FieldKind::Number,
    rule: Some(&hw::POWER_W),
    choices: &[],
    default_values: "0:50:5",
    schedule: false,
    replaces: &[],
    current: |_, _| None,
};

/// A hardware assembly's field at `path`: `hardware.<kind>[<i>].mass_kg | power_w`.
#[derive(Debug, Clone, Copy)]
pub struct HardwarePath {
    /// The tracker kind's list (`single_gimbal`, `two_axis`, `fixed_head`).
    pub kind: &'static str,
    /// The assembly's place in the list.
    pub index: usize,
    /// `mass_kg` or `power_w`.
    pub quantity: &'static str,
    /// [`HARDWARE_MASS_KG`] or [`HARDWARE_POWER_W`].
    pub field: &'static TradeField,
}

/// Reads `hardware.<kind>[<i>].mass_kg | power_w` (none for any other path).
pub fn hardware_path(path: &str) -> Option<HardwarePath> {
    let rest = path.strip_prefix("hardware.")?;
    let (kind, rest) = rest.split_once('[')?;
    let kind = ["single_gimbal", "two_axis", "fixed_head"]
        .into_iter()
        .find(|k| *k == kind)?;
    let (index, quantity) = rest.split_once("].")?;
    if index.is_empty() || !index.bytes().all(|b| b.is_ascii_digit()) || index.len() > 3 {
        return None;
    }
    let (quantity, field) = match quantity {
        "mass_kg" => ("mass_kg", &HARDWARE_MASS_KG),
        "power_w" => ("power_w", &HARDWARE_POWER_W),
        _ => return None,
    };
    Some(HardwarePath {
        kind,
        index: index.parse().ok()?,
        quantity,
        field,
    })
}

/// The assemblies of `kind` in a resolved hardware configuration.
pub(crate) fn assemblies<'a>(
    h: &'a crate::hardware::HardwareConfig,
    kind: &str,
) -> &'a [crate::hardware::Assembly] {
    match kind {
        "single_gimbal" => &h.single_gimbal,
        "two_axis" => &h.two_axis,
        _ => &h.fixed_head,
    }
}

/// Decimal places of a number as written (`None` in exponent form).
fn decimals(text: &str) -> Option<usize> {
    let t = text.trim();
    if t.contains(['e', 'E']) {
        return None;
    }
    Some(t.split_once('.').map_or(0, |(_, d)| d.len()))
}

fn definition_error(
    at: &str,
    value: impl Into<String>,
    allowed: impl Into<String>,
    reason: &str,
) -> ScenarioError {
    ScenarioError::new(at, value, allowed, reason)
}

/// Parses the values of `field` (errors name `at`).
fn parse_values(
    field: &TradeField,
    values: &ValuesInput,
    at: &str,
) -> Result<Vec<TradeValue>, ScenarioError> {
    let choice = field.kind == FieldKind::Choice;
    let allowed = || {
        if choice {
            format!("a list of {}", field.choices.join(", "))
        } else {
            "start:stop:step, a comma list of numbers, or a JSON list of numbers".to_string()
        }
    };
    let list = match values {
        ValuesInput::List(list) => list.clone(),
        ValuesInput::Spec(text) => {
            let text = text.trim();
            let parts: Vec<&str> = text.split(':').collect();
            if parts.len() == 3 {
                if choice {
                    return Err(definition_error(
                        at,
                        text,
                        allowed(),
                        "a range for a field of names",
                    ));
                }
                return range_values(text, &parts, at);
            }
            if parts.len() != 1 {
                return Err(definition_error(
                    at,
                    text,
                    allowed(),
                    "a range is start:stop:step",
                ));
            }
            text.split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .map(|s| match (choice, s.parse::<f64>()) {
                    (false, Ok(v)) => TradeValue::Number(v),
                    _ => TradeValue::Name(s.to_string()),
                })
                .collect()
        }
    };
    if list.is_empty() {
        return Err(definition_error(at, "[]", allowed(), "no values"));
    }
    if list.len() > MAX_TRADE_POINTS {
        return Err(definition_error(
            at,
            format!("{} values", list.len()),
            format!("at most {MAX_TRADE_POINTS}"),
            "too many values",
        ));
    }
    for v in &list {
        match (choice, v) {
            (false, TradeValue::Number(x)) if x.is_finite() => {}
            (false, v) => {
                return Err(definition_error(at, v.text(), allowed(), "not a number"));
            }
            (true, TradeValue::Name(n)) if field.choices.contains(&n.as_str()) => {}
            (true, v) => {
                return Err(definition_error(
                    at,
                    v.text(),
                    format!("one of {}", field.choices.join(", ")),
                    "unknown value",
                ));
            }
        }
    }
    Ok(list)
}

/// The values of `start:stop:step`: start + i·step up to stop (included when reached within
/// 1e-9 of a step), each rounded to the decimals written, so that `0.1:0.5:0.1` gives 0.1, 0.2,
/// 0.3, 0.4, 0.5 exactly as typed.
fn range_values(text: &str, parts: &[&str], at: &str) -> Result<Vec<TradeValue>, ScenarioError> {
    let allowed = "start:stop:step with finite numbers, step ≠ 0 toward stop";
    let nums: Vec<f64> = parts
        .iter()
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| definition_error(at, text, allowed, "cannot read the range"))?;
    let (start, stop, step) = (nums[0], nums[1], nums[2]);
    if !(start.is_finite() && stop.is_finite() && step.is_finite()) || step == 0.0 {
        return Err(definition_error(at, text, allowed, "not a range"));
    }
    let steps = (stop - start) / step;
    if steps < -1e-9 || !steps.is_finite() {
        return Err(definition_error(at, text, allowed, "empty range"));
    }
    let count = (steps + 1e-9).floor() + 1.0;
    if count > MAX_TRADE_POINTS as f64 {
        return Err(definition_error(
            at,
            text,
            format!("at most {MAX_TRADE_POINTS} values"),
            "too many values",
        ));
    }
    let places = parts
        .iter()
        .map(|p| decimals(p))
        .collect::<Option<Vec<_>>>();
    let round = |v: f64| match &places {
        Some(p) => {
            let d = p.iter().copied().max().unwrap_or(0).min(15);
            format!("{v:.d$}").parse::<f64>().unwrap_or(v)
        }
        None => v,
    };
    Ok((0..count as usize)
        .map(|i| TradeValue::Number(round(start + i as f64 * step)))
        .collect())
}

/// One varied input, checked: its field and values.
#[derive(Debug, Clone)]
pub struct TradeAxis {
    /// The field.
    pub field: &'static TradeField,
    /// The document path varied (the field's path, or a hardware assembly's indexed path).
    pub path: String,
    /// Its values, in order.
    pub values: Vec<TradeValue>,
}

impl TradeAxis {
    /// The axis' value in `scenario` (resolved as `resolved`), when it has one.
    pub fn current(&self, scenario: &Scenario, resolved: &ResolvedScenario) -> Option<TradeValue> {
        match hardware_path(&self.path) {
            Some(h) => assemblies(&resolved.hardware, h.kind)
                .get(h.index)
                .map(|a| {
                    TradeValue::Number(if h.quantity == "mass_kg" {
                        a.mass_kg
                    } else {
                        a.power_w
                    })
                }),
            None => self.field.current(scenario, resolved),
        }
    }
}

/// A definition checked as a whole: the base document, the axes and the metrics.
#[derive(Debug, Clone)]
pub struct CheckedDefinition {
    /// The fixed inputs as a JSON document.
    pub base: Value,
    /// The fixed inputs.
    pub scenario: Scenario,
    /// The varied inputs.
    pub axes: Vec<TradeAxis>,
    /// The metrics, in [`Metric::ALL`] order.
    pub metrics: Vec<Metric>,
    /// Number of points (the product of the axes' value counts).
    pub points: usize,
}

impl TradeDefinition {
    /// Parses a definition from JSON text (errors name the offending path).
    pub fn from_json(text: &str) -> Result<TradeDefinition, ValidationErrors> {
        if text.len() > super::MAX_SCENARIO_BYTES {
            return Err(ScenarioError::new(
                "(trade)",
                format!("{} bytes", text.len()),
                format!("at most {} bytes", super::MAX_SCENARIO_BYTES),
                "definition too large",
            )
            .into());
        }
        if !text.trim_start().starts_with('{') {
            return Err(ScenarioError::new(
                "(trade)",
                text.trim_start().chars().take(20).collect::<String>(),
                "a JSON object ({\"scenario\": …, \"vary\": […]})",
                "not a JSON object",
            )
            .into());
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let d: TradeDefinition =
            serde_path_to_error::deserialize(&mut de).map_err(crate::rules::path_error)?;
        de.end()
            .map_err(|e| ScenarioError::new("(trade)", "", "one JSON object", e.to_string()))?;
        Ok(d)
    }

    /// Checks the definition as a whole: 1 to [`MAX_TRADE_AXES`] inputs, each a known field
    /// given once with values of its kind, at most [`MAX_TRADE_POINTS`] points. (Each point's
    /// values are checked by the scenario's rules when it is analysed.)
    pub fn check(&self) -> Result<CheckedDefinition, ValidationErrors> {
        let mut errors = Vec::new();
        if self.vary.is_empty() || self.vary.len() > MAX_TRADE_AXES {
            errors.push(ScenarioError::new(
                "vary",
                format!("{} inputs", self.vary.len()),
                format!("1 to {MAX_TRADE_AXES} varied inputs"),
                "wrong number of varied inputs",
            ));
        }
        let mut axes: Vec<TradeAxis> = Vec::new();
        let base_hardware = self.scenario.resolve().ok().map(|r| r.hardware);
        for (i, v) in self.vary.iter().enumerate() {
            let path = v.path.trim();
            if let (Some(h), Some(hw)) = (hardware_path(path), &base_hardware) {
                let n = assemblies(hw, h.kind).len();
                if h.index >= n {
                    errors.push(ScenarioError::new(
                        format!("vary[{i}].path"),
                        json_string(&v.path),
                        format!(
                            "hardware.{}[i] with 0 ≤ i < {n} (the kind's assemblies)",
                            h.kind
                        ),
                        "no such assembly",
                    ));
                    continue;
                }
            }
            let Some(field) = trade_field(path) else {
                errors.push(ScenarioError::new(
                    format!("vary[{i}].path"),
                    json_string(&v.path),
                    "a scalar numeric or choice field of the scenario (`pads trade --fields`), or tracker.gimbal_freedom_deg",
                    "unknown field",
                ));
                continue;
            };
            let conflict = axes.iter().find(|a| {
                a.path == path
                    || a.field.replaces.contains(&field.path)
                    || field.replaces.contains(&a.field.path)
            });
            if let Some(a) = conflict {
                errors.push(ScenarioError::new(
                    format!("vary[{i}].path"),
                    json_string(&v.path),
                    format!("a field other than {} (already varied)", a.path),
                    "the same quantity twice",
                ));
                continue;
            }
            match parse_values(field, &v.values, &format!("vary[{i}].values")) {
                Ok(values) => axes.push(TradeAxis {
                    field,
                    path: path.to_string(),
                    values,
                }),
                Err(e) => errors.push(e),
            }
        }
        let points = axes
            .iter()
            .try_fold(1usize, |n, a| n.checked_mul(a.values.len()))
            .unwrap_or(usize::MAX);
        if errors.is_empty() && points > MAX_TRADE_POINTS {
            errors.push(
                TRADE_POINTS
                    .check(points as f64)
                    .err()
                    .unwrap_or_else(|| ScenarioError::new("trade.points", "", "", "")),
            );
        }
        let metrics = match &self.metrics {
            None => Metric::ALL.to_vec(),
            Some(m) if m.is_empty() => {
                errors.push(ScenarioError::new(
                    "metrics",
                    "[]",
                    "at least one metric",
                    "no metrics",
                ));
                vec![]
            }
            Some(m) => Metric::ALL.into_iter().filter(|x| m.contains(x)).collect(),
        };
        let base = serde_json::to_value(&self.scenario).map_err(|e| {
            ValidationErrors::from(ScenarioError::new(
                "scenario",
                "",
                "a scenario document",
                e.to_string(),
            ))
        })?;
        if !errors.is_empty() {
            return Err(ValidationErrors(errors));
        }
        Ok(CheckedDefinition {
            base,
            scenario: self.scenario.clone(),
            axes,
            metrics,
            points,
        })
    }
}

fn json_string(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| s.to_string())
}

/// Removes the value at a dotted path (`section.*`: the whole section).
fn remove_path(doc: &mut Value, path: &str) {
    let (parent, last) = match path.rsplit_once('.') {
        Some((p, l)) => (Some(p), l),
        None => (None, path),
    };
    if last == "*" {
        if let (Some(p), Some(map)) = (parent, doc.as_object_mut()) {
            map.remove(p);
        }
        return;
    }
    let mut cur = doc;
    if let Some(parent) = parent {
        for part in parent.split('.') {
            match cur.get_mut(part) {
                Some(next) => cur = next,
                None => return,
            }
        }
    }
    if let Some(map) = cur.as_object_mut() {
        map.remove(last);
    }
}

/// Sets the value at a dotted path, creating the objects on the way.
fn set_path(doc: &mut Value, path: &str, value: Value) {
    let mut cur = doc;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        if !cur.is_object() {
            *cur = Value::Object(Default::default());
        }
        let map = cur.as_object_mut().expect("an object (set above)");
        if i + 1 == parts.len() {
            map.insert(part.to_string(), value);
            return;
        }
        cur = map
            .entry(part.to_string())
            .or_insert_with(|| Value::Object(Default::default()));
    }
}

/// Sets a hardware assembly's mass or power in `doc`, writing the kind's resolved list first
/// when the document has none (so that the other assemblies keep their defaults).
fn set_assembly(
    doc: &mut Value,
    scenario: &Scenario,
    h: HardwarePath,
    value: Value,
) -> Result<(), ValidationErrors> {
    let has_list = doc
        .get("hardware")
        .and_then(|x| x.get(h.kind))
        .is_some_and(Value::is_array);
    if !has_list {
        let resolved = scenario.resolve()?;
        let list = serde_json::to_value(assemblies(&resolved.hardware, h.kind))
            .unwrap_or_else(|_| Value::Array(Vec::new()));
        set_path(doc, &format!("hardware.{}", h.kind), list);
    }
    let item = doc
        .get_mut("hardware")
        .and_then(|x| x.get_mut(h.kind))
        .and_then(|x| x.get_mut(h.index))
        .and_then(Value::as_object_mut)
        .ok_or_else(|| {
            ScenarioError::new(
                format!("hardware.{}", h.kind),
                format!("[{}]", h.index),
                "an assembly of the kind's list",
                "no such assembly",
            )
        })?;
    item.insert(h.quantity.to_string(), value);
    Ok(())
}

impl CheckedDefinition {
    /// The number of values of each axis.
    pub fn shape(&self) -> Vec<usize> {
        self.axes.iter().map(|a| a.values.len()).collect()
    }

    /// The axis indices of point `index` (row-major: the last axis varies fastest).
    pub fn indices(&self, index: usize) -> Vec<usize> {
        let mut rest = index;
        let mut out = vec![0; self.axes.len()];
        for (k, a) in self.axes.iter().enumerate().rev() {
            out[k] = rest % a.values.len();
            rest /= a.values.len();
        }
        out
    }

    /// The values of point `index`.
    pub fn values(&self, index: usize) -> Vec<TradeValue> {
        self.indices(index)
            .iter()
            .zip(&self.axes)
            .map(|(&i, a)| a.values[i].clone())
            .collect()
    }

    /// The scenario document of point `index`: the base with each input set (a preset's
    /// section replaced first; each field's alternatives removed), or the error of a value
    /// the derived gimbal freedom refuses. The document's own rules are checked by
    /// [`Scenario::resolve`].
    pub fn point_scenario(&self, index: usize) -> Result<Scenario, ValidationErrors> {
        let values = self.values(index);
        let mut doc = self.base.clone();
        let order = (0..self.axes.len())
            .filter(|&k| {
                self.axes[k]
                    .field
                    .replaces
                    .iter()
                    .any(|r| r.ends_with(".*"))
            })
            .chain((0..self.axes.len()).filter(|&k| {
                !self.axes[k]
                    .field
                    .replaces
                    .iter()
                    .any(|r| r.ends_with(".*"))
            }));
        for k in order {
            let field = self.axes[k].field;
            let v = &values[k];
            for r in field.replaces {
                remove_path(&mut doc, r);
            }
            if let Some(h) = hardware_path(&self.axes[k].path) {
                set_assembly(&mut doc, &self.scenario, h, v.json())?;
            } else if field.path == GIMBAL_FREEDOM_DEG.field {
                let g = GIMBAL_FREEDOM_DEG.check(v.number().unwrap_or(f64::NAN))?;
                set_path(&mut doc, "tracker.gimbal_min_deg", serde_json::json!(-g));
                set_path(&mut doc, "tracker.gimbal_max_deg", serde_json::json!(g));
            } else {
                set_path(&mut doc, field.path, v.json());
            }
        }
        // Read from text, as a user's document is: deserialising from a `Value` would compile
        // the whole scenario schema a second time (≈ 200 KB of the page's module).
        let text = doc.to_string();
        let mut de = serde_json::Deserializer::from_str(&text);
        let scenario: Scenario = serde_path_to_error::deserialize(&mut de)
            .map_err(crate::rules::path_error_unlocated)?;
        Ok(scenario)
    }
}

#[cfg(test)]
mod tests {
    //! Definitions: parsing of value specs, the definition's errors, point documents; the
    //! field table against the scenario's own rules and choice lists.
    use super::*;

    fn def(json: &str) -> Result<CheckedDefinition, ValidationErrors> {
        TradeDefinition::from_json(json)?.check()
    }

    fn numbers(c: &CheckedDefinition, axis: usize) -> Vec<f64> {
        c.axes[axis]
            .values
            .iter()
            .map(|v| v.number().unwrap())
            .collect()
    }

    #[test]
    fn ranges_lists_and_rounding() {
        let c =
            def(r#"{"vary": [{"path": "tracker.mag_limit", "values": "0.1:0.5:0.1"}]}"#).unwrap();
        assert_eq!(numbers(&c, 0), [0.1, 0.2, 0.3, 0.4, 0.5]);
        let c = def(r#"{"vary": [{"path": "tracker.mag_limit", "values": "5:3:-0.5"}]}"#).unwrap();
        assert_eq!(numbers(&c, 0), [5.0, 4.5, 4.0, 3.5, 3.0]);
        // Stop not reached exactly: the last step below it.
        let c = def(r#"{"vary": [{"path": "tracker.mag_limit", "values": "1:2:0.3"}]}"#).unwrap();
        assert_eq!(numbers(&c, 0), [1.0, 1.3, 1.6, 1.9]);
        let c = def(r#"{"vary": [{"path": "tracker.mag_limit", "values": "4, 3.5,5"}]}"#).unwrap();
        assert_eq!(numbers(&c, 0), [4.0, 3.5, 5.0]);
        let c = def(
            r#"{"vary": [{"path": "tracker.mag_limit", "values": [4, 2]},
            {"path": "gyro.preset", "values": "stim300,ln200s"}]}"#,
        )
        .unwrap();
        assert_eq!(c.points, 4);
        assert_eq!(
            c.values(1),
            [TradeValue::Number(4.0), TradeValue::Name("ln200s".into())]
        );
        assert_eq!(c.values(2)[0], TradeValue::Number(2.0));
        assert_eq!(c.indices(3), [1, 1]);
        // Exponent form is not rounded.
        let c = def(
            r#"{"vary": [{"path": "gyro.sigma_u_arcsec_per_s3_2", "values": "1e-5:3e-5:1e-5"}]}"#,
        )
        .unwrap();
        assert_eq!(c.points, 3);
    }

    /// Each error of a definition, naming where it is.
    #[test]
    fn definition_errors() {
        let first = |json: &str| def(json).unwrap_err().errors()[0].clone();
        let e = first(r#"{"vary": [{"path": "tracker.magnitude", "values": "1:2:1"}]}"#);
        assert_eq!(
            (e.field.as_str(), e.reason.as_str()),
            ("vary[0].path", "unknown field")
        );
        let e = first(r#"{"vary": [{"path": "gyro.preset", "values": "1:3:1"}]}"#);
        assert_eq!(e.reason, "a range for a field of names");
        let e = first(r#"{"vary": [{"path": "tracker.mag_limit", "values": "5:3:1"}]}"#);
        assert_eq!(
            (e.field.as_str(), e.reason.as_str()),
            ("vary[0].values", "empty range")
        );
        let e = first(r#"{"vary": [{"path": "tracker.mag_limit", "values": "3:5:0"}]}"#);
        assert_eq!(e.reason, "not a range");
        let e = first(r#"{"vary": [{"path": "tracker.mag_limit", "values": []}]}"#);
        assert_eq!(e.reason, "no values");
        let e = first(r#"{"vary": [{"path": "tracker.mag_limit", "values": ["bright"]}]}"#);
        assert_eq!(e.reason, "not a number");
        let e = first(r#"{"vary": [{"path": "gyro.preset", "values": ["stim301"]}]}"#);
        assert_eq!(e.reason, "unknown value");
        assert!(e.allowed.contains("stim300"));
        let e = first(r#"{"vary": [{"path": "tracker.mag_limit", "values": "0:1e9:1"}]}"#);
        assert_eq!(e.reason, "too many values");
        let e = first(
            r#"{"vary": [{"path": "tracker.mag_limit", "values": "0:99:1"},
            {"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": "0:99:1"},
            {"path": "tracker.noise_arcsec", "values": "0:99:1"}]}"#,
        );
        assert_eq!(e.field, "trade.points");
        assert_eq!(e.value, "1000000.0");
        let e = first(r#"{"vary": []}"#);
        assert_eq!(e.field, "vary");
        let e = first(
            r#"{"vary": [{"path": "tracker.gimbal_freedom_deg", "values": "1"},
            {"path": "tracker.gimbal_max_deg", "values": "2"}]}"#,
        );
        assert_eq!(
            (e.field.as_str(), e.reason.as_str()),
            ("vary[1].path", "the same quantity twice")
        );
        let e = first(r#"{"vary": [{"path": "tracker.mag_limit", "values": "1"}], "metrics": []}"#);
        assert_eq!(e.field, "metrics");
        let e = TradeDefinition::from_json(r#"{"vary": [], "metrics": ["speed"]}"#).unwrap_err();
        assert!(e.errors()[0].field.starts_with("metrics"), "{e:?}");
        assert!(e.errors()[0].allowed.contains("mean_sigma_arcsec"));
        assert!(TradeDefinition::from_json("[]").is_err());
        let e = TradeDefinition::from_json(r#"{"vary": [], "scenario": {"tracker": {"x": 1}}}"#)
            .unwrap_err();
        assert!(e.errors()[0].field.starts_with("scenario.tracker"), "{e:?}");
    }

    /// A point's document: the inputs set, their alternatives removed, a preset's section
    /// replaced before the other inputs are set; the derived gimbal freedom's own rule.
    #[test]
    fn point_documents() {
        let c = def(
            r#"{"scenario": {"orbit": {"preset": "geo", "inclination_deg": 5},
                "gyro": {"sigma_v_arcsec_per_sqrt_s": 0.2, "arw_deg_per_sqrt_h": null},
                "tracker": {"boresight": "S"}},
                "vary": [{"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": "0.3"},
                {"path": "gyro.preset", "values": "stim300"},
                {"path": "tracker.gimbal_freedom_deg", "values": "30,0"}]}"#,
        )
        .unwrap();
        let s = c.point_scenario(0).unwrap();
        let g = s.gyro.as_ref().unwrap();
        assert_eq!(g.preset, Some(crate::gyro::GyroPreset::Stim300));
        assert_eq!(g.sigma_v_arcsec_per_sqrt_s, Some(0.3));
        let t = s.tracker.as_ref().unwrap();
        assert_eq!(
            (t.gimbal_min_deg, t.gimbal_max_deg),
            (Some(-30.0), Some(30.0))
        );
        assert_eq!(t.boresight, Some(crate::tracker::BoresightPreset::South));
        assert!(s.resolve().is_ok());
        let e = c.point_scenario(1).unwrap_err();
        assert_eq!(e.errors()[0].field, "tracker.gimbal_freedom_deg");
        assert_eq!(e.errors()[0].allowed, "0 < x ≤ 180 deg");
        // A size replaces the orbit preset; the preset's section replaces the tilt.
        let c = def(
            r#"{"scenario": {"orbit": {"preset": "geo", "inclination_deg": 5}},
            "vary": [{"path": "orbit.altitude_km", "values": "700"}]}"#,
        )
        .unwrap();
        let o = c.point_scenario(0).unwrap().orbit.unwrap();
        assert_eq!(
            (o.preset, o.altitude_km, o.inclination_deg),
            (None, Some(700.0), Some(5.0))
        );
        let c = def(
            r#"{"scenario": {"orbit": {"altitude_km": 700, "inclination_deg": 5}},
            "vary": [{"path": "orbit.preset", "values": "leo500"}]}"#,
        )
        .unwrap();
        let o = c.point_scenario(0).unwrap().orbit.unwrap();
        assert_eq!((o.altitude_km, o.inclination_deg), (None, None));
        // An out-of-range value is left to the scenario's rules (the point's error).
        let c = def(r#"{"vary": [{"path": "tracker.mag_limit", "values": "25"}]}"#).unwrap();
        let e = c.point_scenario(0).unwrap().resolve().unwrap_err();
        assert_eq!(e.errors()[0].field, "tracker.mag_limit");
    }

    /// The table covers every scalar numeric rule of the document; each numeric field's default range
    /// lies within its rule with 2 to 30 values; each choice list is exactly the document's
    /// (the names serde accepts, in its order); the alternatives named exist.
    #[test]
    fn the_field_table_matches_the_document() {
        // Boolean flags (`apparent_places`) are not trade inputs: a study compares them by
        // two runs (or `pads diff`).
        let scalar: Vec<&str> = super::super::all_rules()
            .into_iter()
            .filter(|r| !r.boolean)
            .map(|r| r.field)
            .filter(|f| !f.contains("[]"))
            .collect();
        for f in &scalar {
            assert!(trade_field(f).is_some(), "{f} is not a trade field");
        }
        let base = Scenario::default().resolve().unwrap();
        for f in TRADE_FIELDS {
            let values = f.default_list();
            assert!((2..=30).contains(&values.len()), "{}: {values:?}", f.path);
            if let Some(rule) = f.rule {
                assert_eq!(rule.field, f.path);
                for v in &values {
                    rule.check(v.number().unwrap()).unwrap();
                }
            } else {
                // What serde lists for an unknown name.
                let mut doc = Value::Object(Default::default());
                set_path(&mut doc, f.path, Value::String("no-such-value".into()));
                let e = Scenario::from_json(&doc.to_string()).unwrap_err();
                let listed: Vec<String> = e.errors()[0]
                    .allowed
                    .trim_start_matches("one of ")
                    .split(", ")
                    .map(|v| v.trim_matches('`').to_string())
                    .collect();
                assert_eq!(listed, f.choices, "{}", f.path);
            }
            for r in f.replaces {
                let p = r.trim_end_matches(".*");
                assert!(
                    trade_field(p).is_some()
                        || ["epoch_utc", "apparent_places", "orbit", "gyro"].contains(&p),
                    "{}: {r}",
                    f.path
                );
            }
            // The default scenario has a current value for every field it sets.
            if !f.path.starts_with("calibration")
                && !matches!(
                    f.path,
                    "tracker.moon_exclusion_deg"
                        | "tracker.cross_scan_fov_deg"
                        | "repeat_period_s"
                        | "tracker.pass_interval_s"
                        | "gyro.bias_stability_deg_per_h"
                        | "gyro.preset"
                        | "orbit.preset"
                        | "tracker.encoder"
                )
            {
                assert!(
                    f.current(&Scenario::default(), &base).is_some(),
                    "{}",
                    f.path
                );
            }
        }
        let g = trade_field("tracker.gimbal_freedom_deg").unwrap();
        assert_eq!(
            g.current(&Scenario::default(), &base),
            Some(TradeValue::Number(45.0))
        );
    }
}
