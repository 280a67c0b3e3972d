//! One-click scenarios that reproduce the report's cases: the rows of report Table 3-1 (star
//! availability, geosynchronous orbit; the printed rows come from
//! `pads_core::analysis::report1974::table_3_1`) and the eight App. B.2 covariance cases.
//!
//! Each preset is a scenario document in the 1974 fidelity (the report's orbit constants, its star
//! list with S-20 magnitudes, LOOK1's obliquity), with the report's printed result beside it; the
//! page shows the corrected analysis of the same case next to it. Seasons follow the report's
//! LOOK1 input: sun ecliptic longitude 0° (spring), 90° (summer), 270° (winter).

use pads_core::Scenario;
use pads_core::analysis::report1974::table_3_1::{PrintedCase, Season, printed_cases};
use serde::Serialize;

/// A named scenario with what the report printed for it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct Preset {
    /// Stable identifier (URL-safe).
    pub id: String,
    /// Group shown in the page ("Table 3-1", "App. B.2").
    pub group: &'static str,
    /// Short label.
    pub label: String,
    /// The scenario document.
    pub scenario: Scenario,
    /// The report's printed result, as printed (OCR-corrected where noted).
    pub printed: String,
}

/// An App. B.2 case: initial attitude σ (arcsec, every axis), initial bias σ (deg/h), tracker
/// noise σ_n (arcsec), σ_v (arcsec/s^½), σ_u (arcsec/s^3/2). From the printed case headers
/// (`tests/fixtures/b2-rows.json`).
const B2_CASES: &[(f64, f64, f64, f64, f64)] = &[
    (10.0, 0.05, 3.0, 0.115, 3.33e-5),
    (10.0, 0.05, 3.0, 0.05, 3.2e-5),
    (10.0, 0.05, 3.0, 0.05, 1.6e-5),
    (10.0, 0.05, 3.0, 0.015, 3.2e-5),
    (10.0, 0.05, 3.0, 0.015, 1.6e-5),
    (360.0, 0.05, 3.0, 0.05, 1.6e-5),
    (10.0, 0.1, 3.0, 0.05, 1.6e-5),
    (360.0, 0.1, 3.0, 0.05, 1.6e-5),
];

fn season_name(s: Season) -> &'static str {
    match s {
        Season::Spring => "spring",
        Season::Summer => "summer",
        Season::Winter => "winter",
    }
}

/// The printed result of a Table 3-1 case, with the core's explanation of any difference.
fn printed_text(c: &PrintedCase) -> String {
    if c.explanation.is_empty() {
        c.printed_text.to_string()
    } else {
        format!("{} — {}", c.printed_text, c.explanation)
    }
}

fn scenario(json: serde_json::Value) -> Scenario {
    // The documents below are written by this module and covered by the test that resolves
    // every preset; a malformed one would fall back to the default scenario there and fail it.
    // (Through `Scenario::from_json`: any other deserialiser would compile the scenario schema
    // into the page's module a second time.)
    Scenario::from_json(&json.to_string()).unwrap_or_default()
}

/// Every preset, Table 3-1 first.
pub fn presets() -> Vec<Preset> {
    let mut out = Vec::new();
    for c in printed_cases() {
        let (b, g, m, season) = (
            c.boresight.name(),
            c.gimbal_freedom_deg,
            c.mag_limit,
            season_name(c.season),
        );
        out.push(Preset {
            id: format!("t31-{}-{m}-{g}-{season}", b.to_lowercase()),
            group: "Table 3-1",
            label: format!("Table 3-1: {b} ±{g}°, mag {m}, {season}"),
            scenario: scenario(serde_json::json!({
                "name": format!("Report Table 3-1: boresight {b}, ±{g}°, mag {m}, {season}"),
                "fidelity": "seed1974",
                "sun_longitude_deg": c.season.sun_longitude_deg(),
                "tracker": {
                    "boresight": b,
                    "gimbal_min_deg": -g,
                    "gimbal_max_deg": g,
                    "mag_limit": m,
                }
            })),
            printed: printed_text(&c),
        });
    }
    for (i, &(att, bias, noise, sv, su)) in B2_CASES.iter().enumerate() {
        let n = i + 1;
        out.push(Preset {
            id: format!("b2-c{n}"),
            group: "App. B.2",
            label: format!("App. B.2 case {n}: σ_v {sv}, σ_u {su:e}, start {att}″, {bias}°/h"),
            scenario: scenario(serde_json::json!({
                "name": format!("Report App. B.2 case {n}"),
                "fidelity": "seed1974",
                "tracker": {"noise_arcsec": noise},
                "gyro": {"sigma_v_arcsec_per_sqrt_s": sv, "sigma_u_arcsec_per_s3_2": su},
                "filter": {
                    "initial_attitude_sigma_arcsec": [att, att, att],
                    "initial_bias_sigma_deg_per_h": bias,
                    "duration_s": 86400.0,
                    "settle_s": 21600.0
                }
            })),
            printed: "printed covariance history in App. B.2 (104 sightings per orbit)".into(),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::availability;
    use pads_core::catalog::Catalog;

    /// Every preset is a valid scenario and none is the default document by accident.
    #[test]
    fn every_preset_resolves() {
        let all = presets();
        assert_eq!(all.len(), printed_cases().len() + B2_CASES.len());
        for p in &all {
            assert!(p.scenario.name.is_some(), "{}", p.id);
            p.scenario
                .resolve()
                .unwrap_or_else(|e| panic!("{}: {e}", p.id));
        }
        let mut ids: Vec<&str> = all.iter().map(|p| p.id.as_str()).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), all.len());
    }

    /// The last Table 3-1 row is the App. B.2 geometry: the 1974 list gives the printed 104
    /// sightings (spec §6).
    #[test]
    fn baseline_row_reproduces_104_sightings() {
        let p = presets()
            .into_iter()
            .find(|p| p.id == "t31-s-3.5-45-spring")
            .unwrap();
        let r = p.scenario.resolve().unwrap();
        let a = availability::compute(
            &r.availability_input(),
            &Catalog::seed1974().prepare(r.epoch.as_ref()),
        );
        assert_eq!(a.sightings.len(), 104);
        assert!(p.printed.starts_with("104 stars"));
    }
}
