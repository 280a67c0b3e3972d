//! A user star schedule: `sightings` (time, gimbal angle) with `repeat_period_s`, resolved into
//! a [`UserSchedule`] that replaces availability in the covariance analysis.

use super::{MAX_USER_SIGHTINGS, Scenario};
use crate::covariance::UserSchedule;
use crate::error::ScenarioError;
use crate::orbit::Orbit;
use crate::rules::{FieldRule, check_or_default, json_number};

/// `sightings[].t_s`.
pub const SIGHTING_T_S: FieldRule = FieldRule::range(
    "sightings[].t_s",
    "s",
    0.0,
    864_000.0,
    "—",
    "time within the repeat period; non-decreasing",
);
/// `sightings[].gimbal_deg`.
pub const SIGHTING_GIMBAL_DEG: FieldRule = FieldRule::range(
    "sightings[].gimbal_deg",
    "deg",
    -180.0,
    180.0,
    "—",
    "gimbal-plane angle of the star LOS from zenith toward the orbit normal",
);
/// `repeat_period_s`.
pub const REPEAT_PERIOD_S: FieldRule = FieldRule::range(
    "repeat_period_s",
    "s",
    1.0,
    864_000.0,
    "orbit period",
    "period after which user sightings repeat; > every sightings[].t_s",
);

/// The rules of the user schedule, in document order.
pub const RULES: &[&FieldRule] = &[&SIGHTING_T_S, &SIGHTING_GIMBAL_DEG, &REPEAT_PERIOD_S];

/// Validates the user schedule of `s`, if any; errors are pushed to `errors`.
pub(crate) fn resolve_schedule(
    s: &Scenario,
    orbit: &Orbit,
    errors: &mut Vec<ScenarioError>,
) -> Option<UserSchedule> {
    let Some(list) = &s.sightings else {
        if let Some(p) = s.repeat_period_s {
            errors.push(ScenarioError::new(
                "repeat_period_s",
                json_number(p),
                "only together with sightings",
                "no sightings to repeat",
            ));
        }
        return None;
    };
    if list.len() > MAX_USER_SIGHTINGS {
        errors.push(ScenarioError::new(
            "sightings",
            format!("{} entries", list.len()),
            format!("at most {MAX_USER_SIGHTINGS} entries"),
            "too many sightings",
        ));
        return None;
    }
    let period = check_or_default(
        &REPEAT_PERIOD_S,
        s.repeat_period_s,
        orbit.period_s(),
        errors,
    );
    let mut previous = f64::NEG_INFINITY;
    for (i, si) in list.iter().enumerate() {
        let tpath = format!("sightings[{i}].t_s");
        match SIGHTING_T_S.check_at(&tpath, si.t_s) {
            Err(e) => errors.push(e),
            Ok(t) => {
                if t < previous {
                    errors.push(ScenarioError::new(
                        tpath.clone(),
                        json_number(t),
                        format!("≥ sightings[{}].t_s ({})", i - 1, json_number(previous)),
                        "sightings must be in time order",
                    ));
                } else if t >= period {
                    errors.push(ScenarioError::new(
                        tpath.clone(),
                        json_number(t),
                        format!("< repeat_period_s ({})", json_number(period)),
                        "outside the repeat period",
                    ));
                }
                previous = t;
            }
        }
        if let Err(e) =
            SIGHTING_GIMBAL_DEG.check_at(&format!("sightings[{i}].gimbal_deg"), si.gimbal_deg)
        {
            errors.push(e);
        }
    }
    Some(UserSchedule {
        sightings: list.clone(),
        repeat_period_s: period,
    })
}
