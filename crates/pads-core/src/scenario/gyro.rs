//! The `gyro` section: a preset and/or the noise terms in either unit, resolved into a
//! [`GyroModel`] (spec §4; unit identities in [`crate::gyro`]).

use crate::error::ScenarioError;
use crate::gyro::{
    GyroModel, GyroPreset, sigma_u_from_bias_stability, sigma_u_from_rrw, sigma_v_from_arw,
};
use crate::rules::{FieldRule, check_or_default, json_number};
use serde::{Deserialize, Serialize};

/// `gyro.sigma_v_arcsec_per_sqrt_s`.
pub const SIGMA_V: FieldRule = FieldRule::range(
    "gyro.sigma_v_arcsec_per_sqrt_s",
    "arcsec/s^½",
    0.0,
    100.0,
    "0.115",
    "angle random walk σ_v (60 × ARW in °/√h); or arw_deg_per_sqrt_h, not both",
);
/// `gyro.sigma_u_arcsec_per_s3_2`.
pub const SIGMA_U: FieldRule = FieldRule::range(
    "gyro.sigma_u_arcsec_per_s3_2",
    "arcsec/s^3/2",
    0.0,
    1.0,
    "3.33e-5",
    "rate random walk σ_u (RRW in °/h^3/2 ÷ 60); or rrw_deg_per_h3_2 or bias_stability_deg_per_h, only one",
);
/// `gyro.arw_deg_per_sqrt_h`.
pub const ARW: FieldRule = FieldRule::range(
    "gyro.arw_deg_per_sqrt_h",
    "deg/h^½",
    0.0,
    100.0 / 60.0,
    "0.115/60",
    "angle random walk (datasheet unit); σ_v = 60 × ARW",
);
/// `gyro.rrw_deg_per_h3_2`.
pub const RRW: FieldRule = FieldRule::range(
    "gyro.rrw_deg_per_h3_2",
    "deg/h^3/2",
    0.0,
    60.0,
    "0.002",
    "rate random walk (datasheet unit); σ_u = RRW ÷ 60",
);
/// `gyro.bias_stability_deg_per_h`.
pub const BIAS_STABILITY: FieldRule = FieldRule::range(
    "gyro.bias_stability_deg_per_h",
    "deg/h",
    0.0,
    60.0,
    "—",
    "datasheet bias stability, read as the 1σ bias change over one hour: σ_u = value ÷ 60",
);
/// `gyro.angle_white_noise_arcsec`.
pub const ANGLE_WHITE_NOISE: FieldRule = FieldRule::range(
    "gyro.angle_white_noise_arcsec",
    "arcsec",
    0.0,
    3600.0,
    "0",
    "1σ white noise of the integrated angle (signal-generator noise, report Table 3-4)",
);
/// `gyro.quantization_arcsec`.
pub const QUANTIZATION: FieldRule = FieldRule::range(
    "gyro.quantization_arcsec",
    "arcsec",
    0.0,
    3600.0,
    "0",
    "angle quantum of the gyro output (pulse weight); adds q²/12 to the angle noise",
);

/// The rules of the gyro section.
pub const RULES: &[&FieldRule] = &[
    &SIGMA_V,
    &SIGMA_U,
    &ARW,
    &RRW,
    &BIAS_STABILITY,
    &ANGLE_WHITE_NOISE,
    &QUANTIZATION,
];

/// The gyro section of a scenario.
///
/// A `preset` gives every parameter; each field given beside it overrides that parameter. The
/// angle random walk is `sigma_v_arcsec_per_sqrt_s` or `arw_deg_per_sqrt_h`; the rate random
/// walk is `sigma_u_arcsec_per_s3_2`, `rrw_deg_per_h3_2` or `bias_stability_deg_per_h` (at
/// most one of each group).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct GyroInput {
    /// A named gyro (report fit or modern unit).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub preset: Option<GyroPreset>,
    /// Angle random walk σ_v, arcsec/s^½.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub sigma_v_arcsec_per_sqrt_s: Option<f64>,
    /// Rate random walk σ_u, arcsec/s^{3/2}.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub sigma_u_arcsec_per_s3_2: Option<f64>,
    /// Angle random walk, °/√h (alternative to `sigma_v_arcsec_per_sqrt_s`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub arw_deg_per_sqrt_h: Option<f64>,
    /// Rate random walk, °/h^{3/2} (alternative to `sigma_u_arcsec_per_s3_2`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub rrw_deg_per_h3_2: Option<f64>,
    /// Datasheet bias stability, °/h (alternative to `sigma_u_arcsec_per_s3_2`; see the module
    /// documentation for the mapping).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub bias_stability_deg_per_h: Option<f64>,
    /// 1σ angle white noise of the integrated gyro angle, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub angle_white_noise_arcsec: Option<f64>,
    /// Output angle quantum, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub quantization_arcsec: Option<f64>,
}

/// Reports every given field of one alternative group but the first as a conflict.
fn conflicts(group: &[(&str, Option<f64>)], errors: &mut Vec<ScenarioError>) {
    let given: Vec<&(&str, Option<f64>)> = group.iter().filter(|(_, v)| v.is_some()).collect();
    if let Some(((first, _), rest)) = given.split_first().map(|(f, r)| (**f, r)) {
        for (name, v) in rest {
            errors.push(ScenarioError::new(
                format!("gyro.{name}"),
                json_number(v.unwrap_or(f64::NAN)),
                format!("absent when gyro.{first} is given"),
                format!("conflicts with gyro.{first}"),
            ));
        }
    }
}

impl GyroInput {
    /// Validates the section and applies defaults; errors are pushed to `errors`.
    pub fn resolve(&self, errors: &mut Vec<ScenarioError>) -> GyroModel {
        conflicts(
            &[
                ("sigma_v_arcsec_per_sqrt_s", self.sigma_v_arcsec_per_sqrt_s),
                ("arw_deg_per_sqrt_h", self.arw_deg_per_sqrt_h),
            ],
            errors,
        );
        conflicts(
            &[
                ("sigma_u_arcsec_per_s3_2", self.sigma_u_arcsec_per_s3_2),
                ("rrw_deg_per_h3_2", self.rrw_deg_per_h3_2),
                ("bias_stability_deg_per_h", self.bias_stability_deg_per_h),
            ],
            errors,
        );
        let base = self
            .preset
            .map(|p| p.model())
            .unwrap_or_else(GyroModel::report_case1);
        let sigma_v = match (self.sigma_v_arcsec_per_sqrt_s, self.arw_deg_per_sqrt_h) {
            (Some(v), _) => {
                check_or_default(&SIGMA_V, Some(v), base.sigma_v_arcsec_per_sqrt_s, errors)
            }
            (None, Some(a)) => sigma_v_from_arw(check_or_default(
                &ARW,
                Some(a),
                base.arw_deg_per_sqrt_h(),
                errors,
            )),
            (None, None) => base.sigma_v_arcsec_per_sqrt_s,
        };
        let sigma_u = match (
            self.sigma_u_arcsec_per_s3_2,
            self.rrw_deg_per_h3_2,
            self.bias_stability_deg_per_h,
        ) {
            (Some(u), _, _) => {
                check_or_default(&SIGMA_U, Some(u), base.sigma_u_arcsec_per_s3_2, errors)
            }
            (None, Some(r), _) => sigma_u_from_rrw(check_or_default(
                &RRW,
                Some(r),
                base.rrw_deg_per_h3_2(),
                errors,
            )),
            (None, None, Some(b)) => sigma_u_from_bias_stability(check_or_default(
                &BIAS_STABILITY,
                Some(b),
                60.0 * base.sigma_u_arcsec_per_s3_2,
                errors,
            )),
            (None, None, None) => base.sigma_u_arcsec_per_s3_2,
        };
        GyroModel {
            sigma_v_arcsec_per_sqrt_s: sigma_v,
            sigma_u_arcsec_per_s3_2: sigma_u,
            angle_white_noise_arcsec: check_or_default(
                &ANGLE_WHITE_NOISE,
                self.angle_white_noise_arcsec,
                base.angle_white_noise_arcsec,
                errors,
            ),
            quantization_arcsec: check_or_default(
                &QUANTIZATION,
                self.quantization_arcsec,
                base.quantization_arcsec,
                errors,
            ),
        }
    }

    /// The section that reproduces `model` with every field written out.
    pub fn from_model(model: &GyroModel) -> Self {
        Self {
            sigma_v_arcsec_per_sqrt_s: Some(model.sigma_v_arcsec_per_sqrt_s),
            sigma_u_arcsec_per_s3_2: Some(model.sigma_u_arcsec_per_s3_2),
            angle_white_noise_arcsec: Some(model.angle_white_noise_arcsec),
            quantization_arcsec: Some(model.quantization_arcsec),
            ..Self::default()
        }
    }
}

#[cfg(test)]
mod tests {
    //! Resolution of the gyro section: alternatives, overrides, conflicts and the presets.
    use super::*;

    fn resolve(json: &str) -> Result<GyroModel, Vec<ScenarioError>> {
        let input: GyroInput = serde_json::from_str(json).unwrap();
        let mut errors = vec![];
        let m = input.resolve(&mut errors);
        if errors.is_empty() {
            Ok(m)
        } else {
            Err(errors)
        }
    }

    #[test]
    fn every_preset_is_itself_a_valid_input() {
        for p in GyroPreset::ALL {
            let m = resolve(&format!(
                r#"{{"preset": {}}}"#,
                serde_json::to_string(&p).unwrap()
            ))
            .unwrap();
            assert_eq!(m, p.info().model);
        }
    }

    #[test]
    fn input_alternatives_overrides_and_conflicts() {
        assert_eq!(resolve("{}").unwrap(), GyroModel::report_case1());
        let m = resolve(r#"{"arw_deg_per_sqrt_h": 0.002, "rrw_deg_per_h3_2": 0.003}"#).unwrap();
        assert!((m.sigma_v_arcsec_per_sqrt_s - 0.12).abs() < 1e-15);
        assert!((m.sigma_u_arcsec_per_s3_2 - 5e-5).abs() < 1e-18);
        let m = resolve(r#"{"preset": "stim300", "sigma_v_arcsec_per_sqrt_s": 1}"#).unwrap();
        assert_eq!(m.sigma_v_arcsec_per_sqrt_s, 1.0);
        assert_eq!(
            m.sigma_u_arcsec_per_s3_2,
            GyroPreset::Stim300.model().sigma_u_arcsec_per_s3_2
        );
        let m = resolve(r#"{"bias_stability_deg_per_h": 0.6}"#).unwrap();
        assert!((m.sigma_u_arcsec_per_s3_2 - 0.01).abs() < 1e-17);
        let e = resolve(r#"{"sigma_v_arcsec_per_sqrt_s": 0.1, "arw_deg_per_sqrt_h": 0.1}"#)
            .unwrap_err();
        assert_eq!(e[0].field, "gyro.arw_deg_per_sqrt_h");
        let e =
            resolve(r#"{"rrw_deg_per_h3_2": 0.1, "bias_stability_deg_per_h": 0.1}"#).unwrap_err();
        assert_eq!(e[0].field, "gyro.bias_stability_deg_per_h");
        let e = resolve(r#"{"sigma_u_arcsec_per_s3_2": 2}"#).unwrap_err();
        assert_eq!(e[0].field, "gyro.sigma_u_arcsec_per_s3_2");
        assert_eq!(e[0].allowed, "0 ≤ x ≤ 1 arcsec/s^3/2");
        let e = resolve(r#"{"quantization_arcsec": -1}"#).unwrap_err();
        assert_eq!(e[0].field, "gyro.quantization_arcsec");
        // from_model round-trips.
        let m = GyroModel {
            angle_white_noise_arcsec: 0.2,
            quantization_arcsec: 0.05,
            ..GyroPreset::Astrix200.model()
        };
        let text = serde_json::to_string(&GyroInput::from_model(&m)).unwrap();
        assert_eq!(resolve(&text).unwrap(), m);
    }
}
