//! The `orbit` section: a preset or a size, tilted by an inclination and a node, resolved into
//! an [`Orbit`].

use crate::error::ScenarioError;
use crate::fidelity::Fidelity;
use crate::orbit::{EARTH_RADIUS_KM, Orbit};
use crate::rules::{FieldRule, check_or_default, json_number};
use serde::{Deserialize, Serialize};

/// `orbit.altitude_km`.
pub const ALTITUDE_KM: FieldRule = FieldRule::range(
    "orbit.altitude_km",
    "km",
    150.0,
    400_000.0,
    "35786 (geo)",
    "altitude above the 6378.137 km equatorial radius (150 km to beyond lunar distance); give altitude_km or radius_km, not both",
);
/// `orbit.radius_km`.
pub const RADIUS_KM: FieldRule = FieldRule::range(
    "orbit.radius_km",
    "km",
    EARTH_RADIUS_KM + 150.0,
    EARTH_RADIUS_KM + 400_000.0,
    "42164.17 (geo)",
    "orbit radius; alternative to altitude_km",
);
/// `orbit.inclination_deg`.
pub const INCLINATION_DEG: FieldRule = FieldRule::range(
    "orbit.inclination_deg",
    "deg",
    0.0,
    180.0,
    "0 (geo), 97.4 (leo500)",
    "inclination; > 90 is retrograde",
);
/// `orbit.raan_deg`.
pub const RAAN_DEG: FieldRule = FieldRule::range(
    "orbit.raan_deg",
    "deg",
    0.0,
    360.0,
    "0",
    "right ascension of the ascending node (orbit angle 0)",
)
.exclusive_max();

/// The rules of the orbit section, in document order.
pub const RULES: &[&FieldRule] = &[&ALTITUDE_KM, &RADIUS_KM, &INCLINATION_DEG, &RAAN_DEG];

/// Orbit presets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum OrbitPreset {
    /// Geostationary, corrected constants (a = 42 164.17 km, WGS 84 μ), equatorial.
    Geo,
    /// The report's geosynchronous orbit and constants (H = 19 300 nmi, μ = 62 500 nmi³/s²).
    Geo1974,
    /// 500 km circular, sun-synchronous inclination 97.4°, Ω = 0.
    Leo500,
}

/// The orbit section.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct OrbitInput {
    /// A named orbit; `inclination_deg` and `raan_deg` may still be given to tilt it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub preset: Option<OrbitPreset>,
    /// Altitude above the earth's equatorial radius, km.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub altitude_km: Option<f64>,
    /// Orbit radius, km (alternative to `altitude_km`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub radius_km: Option<f64>,
    /// Inclination, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub inclination_deg: Option<f64>,
    /// Right ascension of the ascending node, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub raan_deg: Option<f64>,
}

/// Validates the orbit section and applies the defaults (the report's GEO, or its 1974
/// constants with `fidelity`); errors are pushed to `errors`.
pub(crate) fn resolve_orbit(
    input: Option<&OrbitInput>,
    fidelity: Fidelity,
    errors: &mut Vec<ScenarioError>,
) -> Orbit {
    let default_preset = match fidelity {
        Fidelity::Seed1974 => OrbitPreset::Geo1974,
        Fidelity::Corrected => OrbitPreset::Geo,
    };
    let empty = OrbitInput::default();
    let input = input.unwrap_or(&empty);
    let has_size = input.altitude_km.is_some() || input.radius_km.is_some();
    if input.preset.is_some() && has_size {
        let (field, v) = match (input.altitude_km, input.radius_km) {
            (Some(a), _) => ("orbit.altitude_km", a),
            (None, Some(r)) => ("orbit.radius_km", r),
            _ => unreachable!(),
        };
        errors.push(ScenarioError::new(
            field,
            json_number(v),
            "absent when orbit.preset is given (a preset fixes the size)",
            "conflicts with orbit.preset",
        ));
    }
    if let (Some(_), Some(r)) = (input.altitude_km, input.radius_km) {
        errors.push(ScenarioError::new(
            "orbit.radius_km",
            json_number(r),
            "absent when orbit.altitude_km is given",
            "conflicts with orbit.altitude_km",
        ));
    }
    let mut orbit = match input.preset {
        Some(OrbitPreset::Geo) => Orbit::geo(),
        Some(OrbitPreset::Geo1974) => Orbit::geo1974(),
        Some(OrbitPreset::Leo500) => Orbit::circular(EARTH_RADIUS_KM + 500.0, 97.4, 0.0),
        None if has_size => {
            let radius = if let Some(a) = input.altitude_km {
                EARTH_RADIUS_KM + check_or_default(&ALTITUDE_KM, Some(a), 35_786.033, errors)
            } else {
                check_or_default(&RADIUS_KM, input.radius_km, 42_164.17, errors)
            };
            Orbit::circular(radius, 0.0, 0.0)
        }
        None => match default_preset {
            OrbitPreset::Geo1974 => Orbit::geo1974(),
            _ => Orbit::geo(),
        },
    };
    orbit.inclination_deg = check_or_default(
        &INCLINATION_DEG,
        input.inclination_deg,
        orbit.inclination_deg,
        errors,
    );
    orbit.raan_deg = check_or_default(&RAAN_DEG, input.raan_deg, orbit.raan_deg, errors);
    orbit
}
