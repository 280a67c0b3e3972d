//! The `filter` section: the covariance run's prior and window ([`FilterConfig`]).

use crate::covariance::FilterConfig;
use crate::error::ScenarioError;
use crate::rules::{FieldRule, check_or_default, json_number};
use serde::{Deserialize, Serialize};

/// `filter.initial_attitude_sigma_arcsec[]`.
pub const INITIAL_ATTITUDE_SIGMA: FieldRule = FieldRule::range(
    "filter.initial_attitude_sigma_arcsec[]",
    "arcsec",
    0.0,
    36_000.0,
    "[10, 10, 10]",
    "initial 1σ attitude uncertainty per axis (roll, pitch, yaw)",
)
.exclusive_min();
/// `filter.initial_bias_sigma_deg_per_h`.
pub const INITIAL_BIAS_SIGMA: FieldRule = FieldRule::range(
    "filter.initial_bias_sigma_deg_per_h",
    "deg/h",
    0.0,
    100.0,
    "0.05",
    "initial 1σ gyro bias uncertainty, every axis",
)
.exclusive_min();
/// `filter.duration_s`.
pub const DURATION: FieldRule = FieldRule::range(
    "filter.duration_s",
    "s",
    0.0,
    crate::covariance::MAX_DURATION_S,
    "86400",
    "length of the covariance run (up to 30 days; with epoch_utc the sky moves during it)",
)
.exclusive_min();
/// `filter.settle_s`.
pub const SETTLE: FieldRule = FieldRule::range(
    "filter.settle_s",
    "s",
    0.0,
    crate::covariance::MAX_DURATION_S,
    "21600 (¼ of duration_s if shorter)",
    "start of the performance-measure window; < duration_s",
);

/// The rules of the filter section.
pub const RULES: &[&FieldRule] = &[
    &INITIAL_ATTITUDE_SIGMA,
    &INITIAL_BIAS_SIGMA,
    &DURATION,
    &SETTLE,
];

/// The filter section of a scenario.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct FilterInput {
    /// Initial 1σ attitude uncertainty (roll, pitch, yaw), arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub initial_attitude_sigma_arcsec: Option<[f64; 3]>,
    /// Initial 1σ bias uncertainty, deg/h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub initial_bias_sigma_deg_per_h: Option<f64>,
    /// Run length, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub duration_s: Option<f64>,
    /// Start of the performance-measure window, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub settle_s: Option<f64>,
}

impl FilterInput {
    /// Validates the section and applies defaults; errors are pushed to `errors`.
    pub fn resolve(&self, errors: &mut Vec<ScenarioError>) -> FilterConfig {
        let d = FilterConfig::report_case1();
        let mut att = d.initial_attitude_sigma_arcsec;
        if let Some(v) = self.initial_attitude_sigma_arcsec {
            for (i, x) in v.iter().enumerate() {
                match INITIAL_ATTITUDE_SIGMA
                    .check_at(&format!("filter.initial_attitude_sigma_arcsec[{i}]"), *x)
                {
                    Ok(x) => att[i] = x,
                    Err(e) => errors.push(e),
                }
            }
        }
        let duration_s = check_or_default(&DURATION, self.duration_s, d.duration_s, errors);
        // The report's 6 h settling, or a quarter of a shorter run.
        let default_settle = if duration_s > d.settle_s {
            d.settle_s
        } else {
            0.25 * duration_s
        };
        let settle_s = check_or_default(&SETTLE, self.settle_s, default_settle, errors);
        if settle_s >= duration_s {
            errors.push(ScenarioError::new(
                "filter.settle_s",
                json_number(settle_s),
                format!("< filter.duration_s ({})", json_number(duration_s)),
                "settling time must end before the run does",
            ));
        }
        FilterConfig {
            initial_attitude_sigma_arcsec: att,
            initial_bias_sigma_deg_per_h: check_or_default(
                &INITIAL_BIAS_SIGMA,
                self.initial_bias_sigma_deg_per_h,
                d.initial_bias_sigma_deg_per_h,
                errors,
            ),
            duration_s,
            settle_s,
        }
    }

    /// The section that reproduces `config` with every field written out.
    pub fn from_config(config: &FilterConfig) -> Self {
        Self {
            initial_attitude_sigma_arcsec: Some(config.initial_attitude_sigma_arcsec),
            initial_bias_sigma_deg_per_h: Some(config.initial_bias_sigma_deg_per_h),
            duration_s: Some(config.duration_s),
            settle_s: Some(config.settle_s),
        }
    }
}
