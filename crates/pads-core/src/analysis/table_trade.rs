//! Trade tables over star availability (report Table 3-1 generalised): every combination of
//! boresights × symmetric gimbal freedoms × magnitude limits × seasons (sun longitudes), each
//! value checked like the scenario field it replaces. Availability kernel only (counts and
//! gaps).

use crate::astro::sun::sun_direction_from_ecliptic_longitude;
use crate::availability::{AvailabilityInput, count_and_max_gap_deg, raw_sightings};
use crate::catalog::PreparedCatalog;
use crate::error::ScenarioError;
use crate::rules::FieldRule;
use crate::scenario::ResolvedScenario;
use crate::tracker::TrackerConfig;
use serde::{Deserialize, Serialize};

/// Largest number of combinations in one trade table.
pub const MAX_TRADE_CASES: usize = 10_000;

/// The axes of a trade table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TradeSpec {
    /// Boresights β, degrees.
    pub boresights_deg: Vec<f64>,
    /// Symmetric gimbal freedoms ±G, degrees.
    pub gimbal_freedoms_deg: Vec<f64>,
    /// Magnitude limits.
    pub mag_limits: Vec<f64>,
    /// Seasons as sun ecliptic longitudes, degrees.
    pub sun_longitudes_deg: Vec<f64>,
}

/// One row of a trade table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TradeRow {
    /// Boresight β, degrees.
    pub boresight_deg: f64,
    /// Gimbal freedom ±G, degrees.
    pub gimbal_freedom_deg: f64,
    /// Magnitude limit.
    pub mag_limit: f64,
    /// Sun ecliptic longitude, degrees.
    pub sun_longitude_deg: f64,
    /// Sightings per orbit.
    pub count: usize,
    /// Largest gap, degrees.
    pub max_gap_deg: f64,
}

/// Rules of the trade-table axes (each value is checked like the scenario field it replaces).
fn trade_rules() -> [(&'static str, &'static FieldRule); 4] {
    use crate::scenario::tracker as fr;
    [
        ("boresights_deg", &fr::BORESIGHT_DEG),
        ("gimbal_freedoms_deg", &fr::GIMBAL_MAX_DEG),
        ("mag_limits", &fr::MAG_LIMIT),
        ("sun_longitudes_deg", &crate::scenario::SUN_LONGITUDE_DEG),
    ]
}

impl TradeSpec {
    /// Checks every value of every axis and the number of combinations.
    pub fn validate(&self) -> Result<(), Vec<ScenarioError>> {
        let mut errors = Vec::new();
        let axes: [&Vec<f64>; 4] = [
            &self.boresights_deg,
            &self.gimbal_freedoms_deg,
            &self.mag_limits,
            &self.sun_longitudes_deg,
        ];
        for ((name, rule), values) in trade_rules().into_iter().zip(axes) {
            if values.is_empty() {
                errors.push(ScenarioError::new(
                    name,
                    "[]",
                    "at least one value",
                    "empty list",
                ));
            }
            for (i, v) in values.iter().enumerate() {
                if let Err(e) = rule.check_at(&format!("{name}[{i}]"), *v) {
                    errors.push(e);
                } else if name == "gimbal_freedoms_deg" && *v <= 0.0 {
                    errors.push(ScenarioError::new(
                        format!("{name}[{i}]"),
                        crate::rules::json_number(*v),
                        "0 < x ≤ 180 deg",
                        "out of range",
                    ));
                }
            }
        }
        let cases = axes.iter().map(|a| a.len()).product::<usize>();
        if cases > MAX_TRADE_CASES {
            errors.push(ScenarioError::new(
                "(trade)",
                format!("{cases} combinations"),
                format!("at most {MAX_TRADE_CASES}"),
                "too many combinations",
            ));
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }
}

/// Evaluates a trade table (validate the spec first). Orbit, other tracker settings and the
/// obliquity come from `scenario`; the epoch is not used (seasons are sun longitudes).
pub fn trade(
    scenario: &ResolvedScenario,
    catalog: &PreparedCatalog,
    spec: &TradeSpec,
) -> Vec<TradeRow> {
    let mut rows = Vec::new();
    let mut raw = Vec::new();
    for &b in &spec.boresights_deg {
        for &g in &spec.gimbal_freedoms_deg {
            for &m in &spec.mag_limits {
                for &l in &spec.sun_longitudes_deg {
                    let tracker = TrackerConfig {
                        boresight_deg: b,
                        gimbal_min_deg: -g,
                        gimbal_max_deg: g,
                        mag_limit: m,
                        moon_exclusion_deg: None,
                        ..scenario.tracker.clone()
                    };
                    let input = AvailabilityInput {
                        orbit: &scenario.orbit,
                        tracker: &tracker,
                        sun: sun_direction_from_ecliptic_longitude(l, scenario.obliquity_rad),
                        epoch: None,
                    };
                    raw_sightings(&input, catalog, &mut raw);
                    let (count, max_gap_deg) = count_and_max_gap_deg(&raw);
                    rows.push(TradeRow {
                        boresight_deg: b,
                        gimbal_freedom_deg: g,
                        mag_limit: m,
                        sun_longitude_deg: l,
                        count,
                        max_gap_deg,
                    });
                }
            }
        }
    }
    rows
}
