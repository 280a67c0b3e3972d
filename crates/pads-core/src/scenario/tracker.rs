//! The `tracker` section's single-gimbal fields (boresight, gimbal limits, magnitude limit,
//! exclusions, noise, encoder), resolved into a [`TrackerConfig`]; the other kinds' fields are
//! in [`super::kinds`].

use super::kinds::{HeadInput, TwoAxisInput};
use crate::error::ScenarioError;
use crate::rules::{FieldRule, check_or_default, json_number};
use crate::tracker::kinds::TrackerKind;
use crate::tracker::{BoresightPreset, TrackerConfig, wrap_deg};
use serde::{Deserialize, Serialize};

/// `tracker.boresight_deg`.
pub const BORESIGHT_DEG: FieldRule = FieldRule::range(
    "tracker.boresight_deg",
    "deg",
    -180.0,
    180.0,
    "-90 (S)",
    "boresight from zenith toward the orbit normal; or tracker.boresight: zenith|45N|N|45S|S, not both",
);
/// `tracker.gimbal_min_deg`.
pub const GIMBAL_MIN_DEG: FieldRule = FieldRule::range(
    "tracker.gimbal_min_deg",
    "deg",
    -180.0,
    180.0,
    "-45",
    "lower gimbal limit relative to the boresight; < gimbal_max_deg",
);
/// `tracker.gimbal_max_deg`.
pub const GIMBAL_MAX_DEG: FieldRule = FieldRule::range(
    "tracker.gimbal_max_deg",
    "deg",
    -180.0,
    180.0,
    "45",
    "upper gimbal limit relative to the boresight; > gimbal_min_deg",
);
/// `tracker.mag_limit`.
pub const MAG_LIMIT: FieldRule = FieldRule::range(
    "tracker.mag_limit",
    "mag",
    -2.0,
    20.0,
    "3.5",
    "faintest magnitude tracked, in the catalog's magnitude system",
);
/// `tracker.sun_exclusion_deg`.
pub const SUN_EXCLUSION_DEG: FieldRule = FieldRule::range(
    "tracker.sun_exclusion_deg",
    "deg",
    0.0,
    180.0,
    "45",
    "smallest LOS–sun angle",
)
.exclusive_max();
/// `tracker.earth_margin_deg`.
pub const EARTH_MARGIN_DEG: FieldRule = FieldRule::range(
    "tracker.earth_margin_deg",
    "deg",
    0.0,
    90.0,
    "0",
    "margin beyond the earth's angular radius the LOS keeps from nadir",
);
/// `tracker.moon_exclusion_deg`.
pub const MOON_EXCLUSION_DEG: FieldRule = FieldRule::range(
    "tracker.moon_exclusion_deg",
    "deg",
    0.0,
    180.0,
    "none",
    "smallest LOS–moon angle; needs epoch_utc",
)
.exclusive_max();
/// `tracker.cross_scan_fov_deg`.
pub const CROSS_SCAN_FOV_DEG: FieldRule = FieldRule::range(
    "tracker.cross_scan_fov_deg",
    "deg",
    0.0,
    30.0,
    "none",
    "cross-scan field of view (gives each sighting's pass duration)",
)
.exclusive_min();
/// `tracker.noise_arcsec`.
pub const NOISE_ARCSEC: FieldRule = FieldRule::range(
    "tracker.noise_arcsec",
    "arcsec",
    0.0,
    3600.0,
    "3",
    "1σ noise of both measured angles",
)
.exclusive_min();
/// `tracker.noise_cross_scan_arcsec`.
pub const NOISE_CROSS_SCAN_ARCSEC: FieldRule = FieldRule::range(
    "tracker.noise_cross_scan_arcsec",
    "arcsec",
    0.0,
    3600.0,
    "noise_arcsec",
    "1σ cross-scan noise",
)
.exclusive_min();
/// `tracker.noise_along_scan_arcsec`.
pub const NOISE_ALONG_SCAN_ARCSEC: FieldRule = FieldRule::range(
    "tracker.noise_along_scan_arcsec",
    "arcsec",
    0.0,
    3600.0,
    "noise_arcsec",
    "1σ along-scan (gimbal angle) noise",
)
.exclusive_min();

/// The rules of the single-gimbal tracker fields, in document order.
pub const RULES: &[&FieldRule] = &[
    &BORESIGHT_DEG,
    &GIMBAL_MIN_DEG,
    &GIMBAL_MAX_DEG,
    &MAG_LIMIT,
    &SUN_EXCLUSION_DEG,
    &EARTH_MARGIN_DEG,
    &MOON_EXCLUSION_DEG,
    &CROSS_SCAN_FOV_DEG,
    &NOISE_ARCSEC,
    &NOISE_CROSS_SCAN_ARCSEC,
    &NOISE_ALONG_SCAN_ARCSEC,
];

/// The tracker section.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct TrackerInput {
    /// A named mounting (report Table 3-1); alternative to `boresight_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub boresight: Option<BoresightPreset>,
    /// Boresight as a gimbal-plane angle from zenith toward the orbit normal, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub boresight_deg: Option<f64>,
    /// Lower gimbal limit relative to the boresight, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gimbal_min_deg: Option<f64>,
    /// Upper gimbal limit relative to the boresight, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gimbal_max_deg: Option<f64>,
    /// Faintest magnitude tracked, in the catalog's magnitude system.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub mag_limit: Option<f64>,
    /// Sun exclusion half-angle, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub sun_exclusion_deg: Option<f64>,
    /// Margin above the earth limb, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub earth_margin_deg: Option<f64>,
    /// Moon exclusion half-angle, degrees (needs `epoch_utc`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub moon_exclusion_deg: Option<f64>,
    /// Cross-scan field of view, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub cross_scan_fov_deg: Option<f64>,
    /// 1σ noise of both measured angles, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub noise_arcsec: Option<f64>,
    /// 1σ cross-scan noise, arcsec (overrides `noise_arcsec` for that angle).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub noise_cross_scan_arcsec: Option<f64>,
    /// 1σ along-scan (gimbal angle) noise, arcsec (overrides `noise_arcsec` for that angle).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub noise_along_scan_arcsec: Option<f64>,
    /// The gimbal encoder configuration (report §2.2) whose simulated 1σ readout error is added
    /// in quadrature to the along-scan noise (default: none, the noise figures alone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub encoder: Option<crate::encoder::Variant>,
    /// Which tracker the analysis uses (default `single_gimbal`; see [`super::kinds`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub kind: Option<TrackerKind>,
    /// Single gimbal: measurements per star pass through the cross-scan field.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub measurements_per_pass: Option<f64>,
    /// Single gimbal: time between the measurements of a pass, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub pass_interval_s: Option<f64>,
    /// The two-axis tracker's inner gimbal and policy (outer gimbal: the fields above).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub two_axis: Option<TwoAxisInput>,
    /// The fixed heads.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub heads: Option<Vec<HeadInput>>,
}

/// Validates the single-gimbal fields and applies the defaults (report Table 3-1's baseline);
/// errors are pushed to `errors`.
pub(crate) fn resolve_tracker(
    input: Option<&TrackerInput>,
    has_epoch: bool,
    errors: &mut Vec<ScenarioError>,
) -> TrackerConfig {
    let base = TrackerConfig::baseline();
    let empty = TrackerInput::default();
    let t = input.unwrap_or(&empty);
    if let (Some(p), Some(b)) = (t.boresight, t.boresight_deg) {
        errors.push(ScenarioError::new(
            "tracker.boresight_deg",
            json_number(b),
            format!("absent when tracker.boresight is given ({})", p.name()),
            "conflicts with tracker.boresight",
        ));
    }
    let boresight_deg = match t.boresight {
        Some(p) => p.boresight_deg(),
        None => check_or_default(&BORESIGHT_DEG, t.boresight_deg, base.boresight_deg, errors),
    };
    let gimbal_min_deg = check_or_default(
        &GIMBAL_MIN_DEG,
        t.gimbal_min_deg,
        base.gimbal_min_deg,
        errors,
    );
    let gimbal_max_deg = check_or_default(
        &GIMBAL_MAX_DEG,
        t.gimbal_max_deg,
        base.gimbal_max_deg,
        errors,
    );
    if gimbal_min_deg >= gimbal_max_deg {
        let (field, v) = if t.gimbal_max_deg.is_some() {
            ("tracker.gimbal_max_deg", gimbal_max_deg)
        } else {
            ("tracker.gimbal_min_deg", gimbal_min_deg)
        };
        errors.push(ScenarioError::new(
            field,
            json_number(v),
            format!(
                "tracker.gimbal_min_deg ({}) < tracker.gimbal_max_deg ({})",
                json_number(gimbal_min_deg),
                json_number(gimbal_max_deg)
            ),
            "gimbal_min_deg must be below gimbal_max_deg",
        ));
    }
    let noise = check_or_default(
        &NOISE_ARCSEC,
        t.noise_arcsec,
        base.noise_along_scan_arcsec,
        errors,
    );
    let moon_exclusion_deg = t
        .moon_exclusion_deg
        .map(|v| check_or_default(&MOON_EXCLUSION_DEG, Some(v), 0.0, errors));
    if let (Some(v), false) = (t.moon_exclusion_deg, has_epoch) {
        errors.push(ScenarioError::new(
            "tracker.moon_exclusion_deg",
            json_number(v),
            "only with epoch_utc (the moon's position needs a date)",
            "needs epoch_utc",
        ));
    }
    TrackerConfig {
        boresight_deg: wrap_deg(boresight_deg),
        gimbal_min_deg,
        gimbal_max_deg,
        mag_limit: check_or_default(&MAG_LIMIT, t.mag_limit, base.mag_limit, errors),
        sun_exclusion_deg: check_or_default(
            &SUN_EXCLUSION_DEG,
            t.sun_exclusion_deg,
            base.sun_exclusion_deg,
            errors,
        ),
        earth_margin_deg: check_or_default(
            &EARTH_MARGIN_DEG,
            t.earth_margin_deg,
            base.earth_margin_deg,
            errors,
        ),
        moon_exclusion_deg,
        cross_scan_fov_deg: t
            .cross_scan_fov_deg
            .map(|v| check_or_default(&CROSS_SCAN_FOV_DEG, Some(v), 1.0, errors)),
        noise_cross_scan_arcsec: check_or_default(
            &NOISE_CROSS_SCAN_ARCSEC,
            t.noise_cross_scan_arcsec,
            noise,
            errors,
        ),
        noise_along_scan_arcsec: check_or_default(
            &NOISE_ALONG_SCAN_ARCSEC,
            t.noise_along_scan_arcsec,
            noise,
            errors,
        ),
        encoder: t.encoder.map(crate::tracker::EncoderReadout::new),
    }
}
