//! The `calibration` section: priors, stabilities and manoeuvres of the in-flight calibration
//! filter, resolved into a [`CalibrationConfig`].

use crate::calibration::{Axis, CalibrationConfig, MAX_MANEUVERS, MAX_TOTAL_TURNS, Maneuver};
use crate::error::ScenarioError;
use crate::rules::{FieldRule, check_or_default, json_number};
use serde::{Deserialize, Serialize};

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
    crate::covariance::MAX_DURATION_S,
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

/// One calibration manoeuvre as written.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
    #[cfg_attr(feature = "ts", ts(optional))]
    pub turns: Option<f64>,
}

/// The calibration section of a scenario.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct CalibrationInput {
    /// Prior 1σ scale factor, ppm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gyro_scale_factor_sigma_ppm: Option<f64>,
    /// Prior 1σ misalignment, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gyro_misalignment_sigma_arcsec: Option<f64>,
    /// Prior 1σ tracker misalignment, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub tracker_misalignment_sigma_arcsec: Option<f64>,
    /// Scale-factor random walk, ppm/√h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gyro_scale_factor_stability_ppm_per_sqrt_h: Option<f64>,
    /// Misalignment random walk, arcsec/√h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gyro_misalignment_stability_arcsec_per_sqrt_h: Option<f64>,
    /// Tracker misalignment random walk, arcsec/√h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub tracker_misalignment_stability_arcsec_per_sqrt_h: Option<f64>,
    /// Calibration manoeuvres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub maneuvers: Option<Vec<ManeuverInput>>,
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
                        format!("{MIN_MANEUVER_RATE_DEG_PER_S} ≤ |x| ≤ 10 deg/s (either sense)"),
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

#[cfg(test)]
mod tests {
    use super::*;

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
        assert_eq!(
            crate::calibration::run::maneuver_segments(&c)[0].rate_rad_s,
            -0.5f64.to_radians()
        );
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
