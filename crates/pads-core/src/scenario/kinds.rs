//! Tracker kinds of a scenario: the single-axis gimbal of the report (with optional tracking
//! passes), the two-axis gimbal of its reference \[1\], and body-fixed heads.
//!
//! All three are described in the one `tracker` section so that `pads compare` can run each on
//! the same scenario: the single-gimbal fields (boresight, gimbal limits, magnitude limit,
//! exclusions, noise) are also the two-axis tracker's outer gimbal; `tracker.two_axis` adds its
//! inner gimbal and policy; `tracker.heads` lists the fixed heads (default: one
//! [`HeadConfig::example`] head). `tracker.kind` selects the one the covariance analysis uses.

use crate::error::ScenarioError;
use crate::rules::{FieldRule, check_or_default, json_number};
use crate::tracker::TrackerConfig;
use crate::tracker::fixed_head::HeadConfig;
use crate::tracker::kinds::{
    MAX_HEADS, MAX_MEASUREMENTS_PER_PASS, PassConfig, TrackerKind, TrackerKinds,
};
use crate::tracker::two_axis::{SelectionPolicy, TwoAxisConfig};
use serde::{Deserialize, Serialize};

/// `tracker.measurements_per_pass`.
pub const MEASUREMENTS_PER_PASS: FieldRule = FieldRule::range(
    "tracker.measurements_per_pass",
    "—",
    1.0,
    MAX_MEASUREMENTS_PER_PASS as f64,
    "1",
    "single gimbal: measurements while a star crosses the cross-scan field (> 1 needs cross_scan_fov_deg)",
)
.whole();
/// `tracker.pass_interval_s`.
pub const PASS_INTERVAL: FieldRule = FieldRule::range(
    "tracker.pass_interval_s",
    "s",
    0.0,
    3600.0,
    "pass duration / measurements_per_pass",
    "time between the measurements of a pass (those outside the field are not taken)",
)
.exclusive_min();
/// `tracker.two_axis.inner_min_deg`.
pub const INNER_MIN: FieldRule = FieldRule::range(
    "tracker.two_axis.inner_min_deg",
    "deg",
    -60.0,
    0.0,
    "−10",
    "inner gimbal lower limit (LOS tilt toward −x_r)",
);
/// `tracker.two_axis.inner_max_deg`.
pub const INNER_MAX: FieldRule = FieldRule::range(
    "tracker.two_axis.inner_max_deg",
    "deg",
    0.0,
    60.0,
    "10",
    "inner gimbal upper limit (LOS tilt toward +x_r)",
);
/// `tracker.two_axis.update_period_s`.
pub const TWO_AXIS_PERIOD: FieldRule = FieldRule::range(
    "tracker.two_axis.update_period_s",
    "s",
    10.0,
    86_400.0,
    "300",
    "time between star acquisitions of the two-axis tracker",
);
/// `tracker.heads[].boresight_body[]`.
pub const HEAD_BORESIGHT: FieldRule = FieldRule::range(
    "tracker.heads[].boresight_body[]",
    "—",
    -1.0,
    1.0,
    "[0, −0.707, −0.707]",
    "boresight in the body frame (x_r, y_r = orbit normal, z_r = nadir); normalised, not zero",
);
/// `tracker.heads[].fov_deg`.
pub const HEAD_FOV: FieldRule = FieldRule::range(
    "tracker.heads[].fov_deg",
    "deg",
    0.0,
    60.0,
    "20",
    "full cone angle of the field of view",
)
.exclusive_min();
/// `tracker.heads[].mag_limit`.
pub const HEAD_MAG: FieldRule = FieldRule::range(
    "tracker.heads[].mag_limit",
    "mag",
    -2.0,
    20.0,
    "6",
    "faintest magnitude the head detects",
);
/// `tracker.heads[].min_stars`.
pub const HEAD_MIN_STARS: FieldRule = FieldRule::range(
    "tracker.heads[].min_stars",
    "—",
    1.0,
    20.0,
    "3",
    "fewest stars in the field for an attitude",
)
.whole();
/// `tracker.heads[].nea_cross_arcsec`.
pub const HEAD_NEA_CROSS: FieldRule = FieldRule::range(
    "tracker.heads[].nea_cross_arcsec",
    "arcsec",
    0.0,
    3600.0,
    "5",
    "1σ noise-equivalent angle about each axis across the boresight",
)
.exclusive_min();
/// `tracker.heads[].nea_roll_arcsec`.
pub const HEAD_NEA_ROLL: FieldRule = FieldRule::range(
    "tracker.heads[].nea_roll_arcsec",
    "arcsec",
    0.0,
    3600.0,
    "35",
    "1σ noise-equivalent angle about the boresight",
)
.exclusive_min();
/// `tracker.heads[].update_period_s`.
pub const HEAD_PERIOD: FieldRule = FieldRule::range(
    "tracker.heads[].update_period_s",
    "s",
    1.0,
    86_400.0,
    "10",
    "time between attitude outputs",
);
/// `tracker.heads[].sun_exclusion_deg`.
pub const HEAD_SUN: FieldRule = FieldRule::range(
    "tracker.heads[].sun_exclusion_deg",
    "deg",
    0.0,
    180.0,
    "45",
    "smallest boresight–sun angle",
);
/// `tracker.heads[].earth_margin_deg`.
pub const HEAD_EARTH: FieldRule = FieldRule::range(
    "tracker.heads[].earth_margin_deg",
    "deg",
    0.0,
    90.0,
    "15",
    "margin beyond the earth's angular radius the boresight keeps",
);
/// `tracker.heads[].moon_exclusion_deg`.
pub const HEAD_MOON: FieldRule = FieldRule::range(
    "tracker.heads[].moon_exclusion_deg",
    "deg",
    0.0,
    90.0,
    "none",
    "smallest boresight–moon angle (needs epoch_utc)",
);

/// The rules of this module, in document order.
pub const RULES: &[&FieldRule] = &[
    &MEASUREMENTS_PER_PASS,
    &PASS_INTERVAL,
    &INNER_MIN,
    &INNER_MAX,
    &TWO_AXIS_PERIOD,
    &HEAD_BORESIGHT,
    &HEAD_FOV,
    &HEAD_MAG,
    &HEAD_MIN_STARS,
    &HEAD_NEA_CROSS,
    &HEAD_NEA_ROLL,
    &HEAD_PERIOD,
    &HEAD_SUN,
    &HEAD_EARTH,
    &HEAD_MOON,
];

/// `tracker.two_axis`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct TwoAxisInput {
    /// Inner gimbal lower limit, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub inner_min_deg: Option<f64>,
    /// Inner gimbal upper limit, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub inner_max_deg: Option<f64>,
    /// Time between star acquisitions, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub update_period_s: Option<f64>,
    /// How the star is chosen.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub selection: Option<SelectionPolicy>,
}

/// One entry of `tracker.heads`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct HeadInput {
    /// Boresight in the body frame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub boresight_body: Option<[f64; 3]>,
    /// Full field of view, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub fov_deg: Option<f64>,
    /// Faintest magnitude detected.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub mag_limit: Option<f64>,
    /// Fewest stars for an attitude.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub min_stars: Option<f64>,
    /// NEA across the boresight, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub nea_cross_arcsec: Option<f64>,
    /// NEA about the boresight, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub nea_roll_arcsec: Option<f64>,
    /// Time between outputs, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub update_period_s: Option<f64>,
    /// Sun exclusion, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub sun_exclusion_deg: Option<f64>,
    /// Earth margin, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub earth_margin_deg: Option<f64>,
    /// Moon exclusion, degrees (needs `epoch_utc`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub moon_exclusion_deg: Option<f64>,
}

/// The raw kind fields of the tracker section, borrowed for resolution.
pub struct KindFields<'a> {
    /// `tracker.kind`.
    pub kind: Option<TrackerKind>,
    /// `tracker.measurements_per_pass`.
    pub measurements_per_pass: Option<f64>,
    /// `tracker.pass_interval_s`.
    pub pass_interval_s: Option<f64>,
    /// `tracker.two_axis`.
    pub two_axis: Option<&'a TwoAxisInput>,
    /// `tracker.heads`.
    pub heads: Option<&'a [HeadInput]>,
}

fn at(
    rule: &FieldRule,
    path: &str,
    v: Option<f64>,
    default: f64,
    e: &mut Vec<ScenarioError>,
) -> f64 {
    match v {
        None => default,
        Some(x) => match rule.check_at(path, x) {
            Ok(x) => x,
            Err(err) => {
                e.push(err);
                default
            }
        },
    }
}

fn resolve_head(
    i: usize,
    h: &HeadInput,
    has_epoch: bool,
    e: &mut Vec<ScenarioError>,
) -> HeadConfig {
    let d = HeadConfig::example();
    let p = |f: &str| format!("tracker.heads[{i}].{f}");
    let mut b = d.boresight_body;
    if let Some(v) = h.boresight_body {
        for (k, x) in v.iter().enumerate() {
            match HEAD_BORESIGHT.check_at(&p(&format!("boresight_body[{k}]")), *x) {
                Ok(x) => b[k] = x,
                Err(err) => e.push(err),
            }
        }
        let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if norm.is_nan() || norm < 1e-6 {
            e.push(ScenarioError::new(
                p("boresight_body"),
                format!(
                    "[{}, {}, {}]",
                    json_number(v[0]),
                    json_number(v[1]),
                    json_number(v[2])
                ),
                "a direction (length > 1e-6)",
                "the zero vector has no direction",
            ));
        } else if e.is_empty() {
            b = [v[0] / norm, v[1] / norm, v[2] / norm];
        }
    }
    let moon = h
        .moon_exclusion_deg
        .map(|m| at(&HEAD_MOON, &p("moon_exclusion_deg"), Some(m), 0.0, e));
    if let (Some(m), false) = (h.moon_exclusion_deg, has_epoch) {
        e.push(ScenarioError::new(
            p("moon_exclusion_deg"),
            json_number(m),
            "only with epoch_utc (the moon's position needs a date)",
            "needs epoch_utc",
        ));
    }
    HeadConfig {
        boresight_body: b,
        fov_deg: at(&HEAD_FOV, &p("fov_deg"), h.fov_deg, d.fov_deg, e),
        mag_limit: at(&HEAD_MAG, &p("mag_limit"), h.mag_limit, d.mag_limit, e),
        min_stars: at(
            &HEAD_MIN_STARS,
            &p("min_stars"),
            h.min_stars,
            d.min_stars as f64,
            e,
        ) as usize,
        nea_cross_arcsec: at(
            &HEAD_NEA_CROSS,
            &p("nea_cross_arcsec"),
            h.nea_cross_arcsec,
            d.nea_cross_arcsec,
            e,
        ),
        nea_roll_arcsec: at(
            &HEAD_NEA_ROLL,
            &p("nea_roll_arcsec"),
            h.nea_roll_arcsec,
            d.nea_roll_arcsec,
            e,
        ),
        update_period_s: at(
            &HEAD_PERIOD,
            &p("update_period_s"),
            h.update_period_s,
            d.update_period_s,
            e,
        ),
        sun_exclusion_deg: at(
            &HEAD_SUN,
            &p("sun_exclusion_deg"),
            h.sun_exclusion_deg,
            d.sun_exclusion_deg,
            e,
        ),
        earth_margin_deg: at(
            &HEAD_EARTH,
            &p("earth_margin_deg"),
            h.earth_margin_deg,
            d.earth_margin_deg,
            e,
        ),
        moon_exclusion_deg: moon,
    }
}

/// Validates the kind fields against the resolved single-gimbal `tracker`; errors are pushed
/// to `errors`.
pub fn resolve(
    f: &KindFields<'_>,
    tracker: &TrackerConfig,
    has_epoch: bool,
    errors: &mut Vec<ScenarioError>,
) -> TrackerKinds {
    let kind = f.kind.unwrap_or_default();
    let n = check_or_default(&MEASUREMENTS_PER_PASS, f.measurements_per_pass, 1.0, errors);
    if n > 1.0 && tracker.cross_scan_fov_deg.is_none() {
        errors.push(ScenarioError::new(
            "tracker.measurements_per_pass",
            json_number(n),
            "1 unless tracker.cross_scan_fov_deg is given (the pass lasts FOV/(ω₀ cos δ))",
            "a pass needs a cross-scan field of view",
        ));
    }
    let pass_interval_s = f
        .pass_interval_s
        .map(|v| check_or_default(&PASS_INTERVAL, Some(v), 1.0, errors));
    if f.pass_interval_s.is_some() && n <= 1.0 {
        errors.push(ScenarioError::new(
            "tracker.pass_interval_s",
            json_number(f.pass_interval_s.unwrap_or(0.0)),
            "only with tracker.measurements_per_pass > 1",
            "one measurement per pass has no interval",
        ));
    }
    let ta = f.two_axis.cloned().unwrap_or_default();
    let d = TwoAxisConfig::example();
    let inner_min_deg = check_or_default(&INNER_MIN, ta.inner_min_deg, d.inner_min_deg, errors);
    let inner_max_deg = check_or_default(&INNER_MAX, ta.inner_max_deg, d.inner_max_deg, errors);
    let two_axis = TwoAxisConfig {
        boresight_deg: tracker.boresight_deg,
        outer_min_deg: tracker.gimbal_min_deg,
        outer_max_deg: tracker.gimbal_max_deg,
        inner_min_deg,
        inner_max_deg,
        mag_limit: tracker.mag_limit,
        sun_exclusion_deg: tracker.sun_exclusion_deg,
        earth_margin_deg: tracker.earth_margin_deg,
        moon_exclusion_deg: tracker.moon_exclusion_deg,
        update_period_s: check_or_default(
            &TWO_AXIS_PERIOD,
            ta.update_period_s,
            d.update_period_s,
            errors,
        ),
        selection: ta.selection.unwrap_or_default(),
    };
    let heads = match f.heads {
        None => vec![HeadConfig::example()],
        Some(list) if list.is_empty() || list.len() > MAX_HEADS => {
            errors.push(ScenarioError::new(
                "tracker.heads",
                format!("{} entries", list.len()),
                format!("1 to {MAX_HEADS} heads"),
                "wrong number of heads",
            ));
            vec![HeadConfig::example()]
        }
        Some(list) => list
            .iter()
            .enumerate()
            .map(|(i, h)| {
                let mut e = Vec::new();
                let c = resolve_head(i, h, has_epoch, &mut e);
                errors.extend(e);
                c
            })
            .collect(),
    };
    TrackerKinds {
        kind,
        passes: PassConfig {
            measurements_per_pass: n as u32,
            pass_interval_s,
        },
        two_axis,
        heads,
    }
}

/// The kind fields that reproduce `kinds` (for a document with every field written out).
pub fn to_input(kinds: &TrackerKinds) -> (TwoAxisInput, Vec<HeadInput>) {
    let t = &kinds.two_axis;
    let ta = TwoAxisInput {
        inner_min_deg: Some(t.inner_min_deg),
        inner_max_deg: Some(t.inner_max_deg),
        update_period_s: Some(t.update_period_s),
        selection: Some(t.selection),
    };
    let heads = kinds
        .heads
        .iter()
        .map(|h| HeadInput {
            boresight_body: Some(h.boresight_body),
            fov_deg: Some(h.fov_deg),
            mag_limit: Some(h.mag_limit),
            min_stars: Some(h.min_stars as f64),
            nea_cross_arcsec: Some(h.nea_cross_arcsec),
            nea_roll_arcsec: Some(h.nea_roll_arcsec),
            update_period_s: Some(h.update_period_s),
            sun_exclusion_deg: Some(h.sun_exclusion_deg),
            earth_margin_deg: Some(h.earth_margin_deg),
            moon_exclusion_deg: h.moon_exclusion_deg,
        })
        .collect();
    (ta, heads)
}
