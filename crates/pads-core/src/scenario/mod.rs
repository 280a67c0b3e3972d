//! Scenario documents: the user's inputs, their defaults, and their validation.
//!
//! A [`Scenario`] is the JSON document a user writes (CLI file, page state, URL): every field is
//! optional and unknown fields are errors. It is kept exactly as written, so exports round-trip.
//! [`Scenario::resolve`] applies the defaults (the report's baseline: GEO equatorial, spring,
//! boresight S, ±45°, mag ≤ 3.5, sun 45°, gyro and filter of App. B.2 case 1), checks every field
//! against its [`FieldRule`] and the cross-field rules, and returns a [`ResolvedScenario`]
//! — or every error found, each naming the field, the value and the allowed range.
//!
//! With `"fidelity": "seed1974"` the orbit and catalog default to the report's own (`geo1974`,
//! `seed1974`), so `{"fidelity": "seed1974"}` alone is the printed App. B.2 case 1.

pub mod budget;
pub mod calibration;
pub mod filter;
pub mod gyro;
pub mod hardware;
pub mod kinds;
pub mod orbit;
mod sightings;
pub mod tracker;
pub mod trade;

use crate::astro::sun::{
    LOOK1_OBLIQUITY_RAD, sun_direction, sun_direction_from_ecliptic_longitude,
    sun_ecliptic_longitude_deg,
};
use crate::astro::time::Epoch;
use crate::availability::AvailabilityInput;
use crate::catalog::CatalogName;
use crate::covariance::{CovarianceConfig, FilterConfig, UserSchedule, UserSighting, measurement};
use crate::error::{ScenarioError, ValidationErrors};
use crate::fidelity::Fidelity;
use crate::gyro::GyroModel;
use crate::orbit::Orbit;
use crate::rules::{FieldRule, check_or_default, json_number};
use crate::tracker::TrackerConfig;
use crate::tracker::kinds::{TrackerKind, TrackerKinds};
use filter::FilterInput;
use gyro::GyroInput;
use nalgebra::Vector3;
use orbit::resolve_orbit;
pub use orbit::{OrbitInput, OrbitPreset};
use serde::{Deserialize, Serialize};
use sightings::resolve_schedule;
pub use tracker::TrackerInput;
use tracker::resolve_tracker;

/// Largest scenario document accepted, bytes (imported files, URL state).
pub const MAX_SCENARIO_BYTES: usize = 4 * 1024 * 1024;
/// Largest number of user-supplied sightings per repeat period.
pub const MAX_USER_SIGHTINGS: usize = 20_000;
/// Longest scenario name, characters.
pub const MAX_NAME_CHARS: usize = 200;
/// J2000 mean obliquity of the ecliptic, degrees (IAU 1976: 23°26′21.448″).
pub const J2000_OBLIQUITY_DEG: f64 = 23.439_291_111;

/// A scenario document (all fields optional; see the module documentation).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// A label for the scenario (shown, never interpreted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub name: Option<String>,
    /// The orbit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub orbit: Option<OrbitInput>,
    /// UTC epoch of orbit angle 0 (ISO 8601); sun and moon from the date, catalog precessed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub epoch_utc: Option<String>,
    /// Sun ecliptic longitude, degrees (the report's input; frame J2000, no precession).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub sun_longitude_deg: Option<f64>,
    /// With `epoch_utc`: orbits between rebuilds of the star schedule from the date (default 1;
    /// 0: the first orbit's schedule repeats).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub sky_update_orbits: Option<f64>,
    /// With `epoch_utc`: apparent places — the catalog directions moved by the annual
    /// aberration of the date, and in the simulation's truth by the spacecraft's orbital
    /// velocity too (spec §3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub apparent_places: Option<bool>,
    /// The star catalog.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub catalog: Option<CatalogName>,
    /// The tracker.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub tracker: Option<TrackerInput>,
    /// The gyros.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gyro: Option<GyroInput>,
    /// The covariance run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub filter: Option<FilterInput>,
    /// Corrected analysis or the 1974 program's arithmetic.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub fidelity: Option<Fidelity>,
    /// A user star schedule, replacing availability in the covariance analysis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub sightings: Option<Vec<UserSighting>>,
    /// Period after which `sightings` repeat, s (default: the orbit period).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub repeat_period_s: Option<f64>,
    /// The error budget (default: report Table 3-2 with covariance random terms).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub budget: Option<budget::BudgetInput>,
    /// In-flight calibration states (extended filter) and manoeuvres; also switches the
    /// budget's alignment and scale-factor rows to the calibration filter.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub calibration: Option<calibration::CalibrationInput>,
    /// Mass, power and envelope of each tracker kind's assemblies (default: report Table 2-1
    /// for the single gimbal, estimates and datasheets for the others).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub hardware: Option<hardware::HardwareInput>,
}

/// A scenario with every default applied and every field validated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ResolvedScenario {
    /// The scenario's label.
    pub name: Option<String>,
    /// The orbit.
    pub orbit: Orbit,
    /// The epoch of orbit angle 0, when given.
    pub epoch: Option<Epoch>,
    /// Sun ecliptic longitude, degrees (given, or computed from the epoch).
    pub sun_longitude_deg: f64,
    /// With an epoch: orbits between rebuilds of the star schedule from the date (0: never).
    #[serde(
        default = "default_sky_update_orbits",
        skip_serializing_if = "is_default_sky_update_orbits"
    )]
    pub sky_update_orbits: u32,
    /// With an epoch: apparent places (annual aberration in the catalog; orbital-velocity
    /// aberration in the simulation's truth).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub apparent_places: bool,
    /// Obliquity used with a given sun longitude, radians.
    pub obliquity_rad: f64,
    /// The catalog.
    pub catalog: CatalogName,
    /// The tracker (single gimbal; the two-axis tracker's outer gimbal).
    pub tracker: TrackerConfig,
    /// The tracker kind in use and the two-axis and fixed-head trackers.
    pub tracker_kinds: TrackerKinds,
    /// The gyros.
    pub gyro: GyroModel,
    /// The covariance run.
    pub filter: FilterConfig,
    /// The arithmetic.
    pub fidelity: Fidelity,
    /// A user star schedule, when given.
    pub schedule: Option<UserSchedule>,
    /// The error budget.
    pub budget: crate::budget::BudgetConfig,
    /// The calibration section, when given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub calibration: Option<crate::calibration::CalibrationConfig>,
    /// The hardware of each tracker kind.
    pub hardware: crate::hardware::HardwareConfig,
}

fn default_sky_update_orbits() -> u32 {
    DEFAULT_SKY_UPDATE_ORBITS
}

fn is_default_sky_update_orbits(n: &u32) -> bool {
    *n == DEFAULT_SKY_UPDATE_ORBITS
}

/// Default orbits between schedule rebuilds with an epoch.
pub const DEFAULT_SKY_UPDATE_ORBITS: u32 = 1;

/// `sky_update_orbits`.
pub const SKY_UPDATE_ORBITS: FieldRule = FieldRule::range(
    "sky_update_orbits",
    "orbits",
    0.0,
    1000.0,
    "1",
    "with epoch_utc: the star schedule is rebuilt from the date every this many orbits (sun, moon, exclusions move); 0: the first orbit repeats",
)
.whole();

/// `apparent_places`.
pub const APPARENT_PLACES: FieldRule = FieldRule::flag(
    "apparent_places",
    "false",
    "only with epoch_utc: star directions with the annual aberration of the date (up to 20.5″), and in the simulation's truth the spacecraft's orbital-velocity aberration (≤ 5″)",
);

/// `sun_longitude_deg`.
pub const SUN_LONGITUDE_DEG: FieldRule = FieldRule::range(
    "sun_longitude_deg",
    "deg",
    0.0,
    360.0,
    "0 (spring)",
    "sun ecliptic longitude (spring 0, summer 90, autumn 180, winter 270); not with epoch_utc",
)
.exclusive_max();

/// Every field rule of the scenario document, in document order (for the README table).
pub fn all_rules() -> Vec<&'static FieldRule> {
    let mut v: Vec<&'static FieldRule> = orbit::RULES.to_vec();
    v.push(&SUN_LONGITUDE_DEG);
    v.push(&SKY_UPDATE_ORBITS);
    v.push(&APPARENT_PLACES);
    v.extend_from_slice(tracker::RULES);
    v.extend_from_slice(sightings::RULES);
    v.extend_from_slice(kinds::RULES);
    v.extend_from_slice(gyro::RULES);
    v.extend_from_slice(filter::RULES);
    v.extend_from_slice(budget::RULES);
    v.extend_from_slice(calibration::RULES);
    v.extend_from_slice(hardware::RULES);
    v
}

/// One section of the reference of every validated field.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct RuleSection {
    /// Section title.
    pub title: &'static str,
    /// Where these fields are given.
    pub context: &'static str,
    /// The rules.
    pub rules: Vec<&'static FieldRule>,
}

/// Every validated numeric input: the scenario document, the command arguments with resource
/// bounds, the trade-study inputs, and the encoder configuration.
pub fn rule_sections() -> Vec<RuleSection> {
    let mut arguments: Vec<&'static FieldRule> = vec![&crate::sweep::SWEEP_DAYS];
    arguments.extend_from_slice(crate::montecarlo::RULES);
    arguments.extend_from_slice(crate::simulation::RULES);
    arguments.extend_from_slice(crate::mounting::RULES);
    vec![
        RuleSection {
            title: "Scenario document",
            context: "the JSON scenario (CLI `--scenario`, the page, the wasm API)",
            rules: all_rules(),
        },
        RuleSection {
            title: "Analysis arguments",
            context: "`pads sweep --days`, `pads montecarlo --runs --seed`, `pads simulate --runs --seed --gyro-rate-hz`, `pads mount-map` / `pads place-heads` (`--resolution-deg --dates --span-days --heads --min-separation-deg --exclude`), and the same arguments of the wasm API",
            rules: arguments,
        },
        RuleSection {
            title: "Trade studies",
            context: "`pads trade --vary`, `pads chart trade` and the wasm API's `tradePlan` and `trade`",
            rules: trade::RULES.to_vec(),
        },
        RuleSection {
            title: "Encoder configuration",
            context: "`pads encoder --config` and the page's Encoder tab",
            rules: crate::encoder::RULES.to_vec(),
        },
    ]
}

/// [`rule_sections`] as Markdown: a heading, a sentence and a table per section.
pub fn rules_reference_markdown() -> String {
    rule_sections()
        .iter()
        .map(|s| {
            format!(
                "### {}\n\nGiven in {}.\n\n{}",
                s.title,
                s.context,
                crate::rules::markdown_table(&s.rules)
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn json_string(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| s.to_string())
}

impl Scenario {
    /// Parses a scenario document from JSON text. Syntax errors, wrong types and unknown fields
    /// are reported with the path of the offending field.
    pub fn from_json(text: &str) -> Result<Scenario, ValidationErrors> {
        if text.len() > MAX_SCENARIO_BYTES {
            return Err(ScenarioError::new(
                "(document)",
                format!("{} bytes", text.len()),
                format!("at most {MAX_SCENARIO_BYTES} bytes"),
                "document too large",
            )
            .into());
        }
        // serde would also read a struct from a JSON array (by position): only an object is a
        // scenario document.
        if !text.trim_start().starts_with('{') {
            let head: String = text.trim_start().chars().take(20).collect();
            return Err(ScenarioError::new(
                "(document)",
                head,
                "a JSON object ({ ... })",
                "not a JSON object",
            )
            .into());
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let scenario: Scenario =
            serde_path_to_error::deserialize(&mut de).map_err(crate::rules::path_error)?;
        de.end()
            .map_err(|e| ScenarioError::new("(document)", "", "one JSON object", e.to_string()))?;
        Ok(scenario)
    }

    /// The default scenario with every field written out (what `pads scenario --default`
    /// prints).
    pub fn default_document() -> Scenario {
        let r = Scenario::default()
            .resolve()
            .expect("the default scenario is valid (tested)");
        Scenario {
            name: None,
            orbit: Some(OrbitInput {
                preset: Some(OrbitPreset::Geo),
                altitude_km: None,
                radius_km: None,
                inclination_deg: Some(r.orbit.inclination_deg),
                raan_deg: Some(r.orbit.raan_deg),
            }),
            epoch_utc: None,
            sun_longitude_deg: Some(r.sun_longitude_deg),
            sky_update_orbits: None,
            apparent_places: None,
            catalog: Some(r.catalog),
            tracker: Some(TrackerInput {
                boresight: None,
                boresight_deg: Some(r.tracker.boresight_deg),
                gimbal_min_deg: Some(r.tracker.gimbal_min_deg),
                gimbal_max_deg: Some(r.tracker.gimbal_max_deg),
                mag_limit: Some(r.tracker.mag_limit),
                sun_exclusion_deg: Some(r.tracker.sun_exclusion_deg),
                earth_margin_deg: Some(r.tracker.earth_margin_deg),
                moon_exclusion_deg: None,
                cross_scan_fov_deg: None,
                noise_arcsec: Some(r.tracker.noise_along_scan_arcsec),
                noise_cross_scan_arcsec: None,
                noise_along_scan_arcsec: None,
                kind: Some(r.tracker_kinds.kind),
                ..TrackerInput::default()
            }),
            gyro: Some(GyroInput::from_model(&r.gyro)),
            filter: Some(FilterInput::from_config(&r.filter)),
            fidelity: Some(r.fidelity),
            sightings: None,
            repeat_period_s: None,
            budget: None,
            calibration: None,
            hardware: None,
        }
    }

    /// Applies the defaults and validates every field (see the module documentation).
    pub fn resolve(&self) -> Result<ResolvedScenario, ValidationErrors> {
        let mut errors = Vec::new();
        let fidelity = self.fidelity.unwrap_or_default();

        if let Some(name) = &self.name {
            if name.chars().count() > MAX_NAME_CHARS {
                errors.push(ScenarioError::new(
                    "name",
                    json_string(&name.chars().take(40).collect::<String>()) + "…",
                    format!("at most {MAX_NAME_CHARS} characters"),
                    "too long",
                ));
            }
        }

        let orbit = resolve_orbit(self.orbit.as_ref(), fidelity, &mut errors);

        // Time: an epoch, or a sun longitude, not both.
        let epoch = match &self.epoch_utc {
            Some(text) => match Epoch::parse_iso8601(text) {
                Ok(e) => Some(e),
                Err(e) => {
                    errors.push(ScenarioError::new(
                        "epoch_utc",
                        json_string(text),
                        "ISO 8601 UTC date-time, years 1600–2500, e.g. \"2026-03-20T12:00:00Z\"",
                        e.0,
                    ));
                    None
                }
            },
            None => None,
        };
        if self.epoch_utc.is_some() && self.sun_longitude_deg.is_some() {
            errors.push(ScenarioError::new(
                "sun_longitude_deg",
                json_number(self.sun_longitude_deg.unwrap_or(0.0)),
                "absent when epoch_utc is given (the sun then follows from the date)",
                "conflicts with epoch_utc",
            ));
        }
        let obliquity_rad = match fidelity {
            Fidelity::Seed1974 => LOOK1_OBLIQUITY_RAD,
            Fidelity::Corrected => J2000_OBLIQUITY_DEG.to_radians(),
        };
        let sun_longitude_deg = match epoch {
            Some(e) => sun_ecliptic_longitude_deg(&e),
            None => check_or_default(&SUN_LONGITUDE_DEG, self.sun_longitude_deg, 0.0, &mut errors),
        };

        let needs_epoch = |field: &str, value: String, errors: &mut Vec<ScenarioError>| {
            errors.push(ScenarioError::new(
                field,
                value,
                "only with epoch_utc (it follows the date)",
                "needs epoch_utc",
            ))
        };
        let sky_update_orbits = check_or_default(
            &SKY_UPDATE_ORBITS,
            self.sky_update_orbits,
            f64::from(DEFAULT_SKY_UPDATE_ORBITS),
            &mut errors,
        ) as u32;
        if let (Some(v), None) = (self.sky_update_orbits, &self.epoch_utc) {
            needs_epoch("sky_update_orbits", json_number(v), &mut errors);
        }
        if let (Some(v), None) = (self.apparent_places, &self.epoch_utc) {
            needs_epoch("apparent_places", v.to_string(), &mut errors);
        }
        let apparent_places = self.apparent_places.unwrap_or(false);

        let catalog = self.catalog.unwrap_or(match fidelity {
            Fidelity::Seed1974 => CatalogName::Seed1974,
            Fidelity::Corrected => CatalogName::Hipparcos,
        });

        let has_epoch = epoch.is_some() || self.epoch_utc.is_some();
        let tracker = resolve_tracker(self.tracker.as_ref(), has_epoch, &mut errors);
        let tracker_kinds = {
            let t = self.tracker.as_ref();
            let fields = kinds::KindFields {
                kind: t.and_then(|t| t.kind),
                measurements_per_pass: t.and_then(|t| t.measurements_per_pass),
                pass_interval_s: t.and_then(|t| t.pass_interval_s),
                two_axis: t.and_then(|t| t.two_axis.as_ref()),
                heads: t.and_then(|t| t.heads.as_deref()),
            };
            kinds::resolve(&fields, &tracker, has_epoch, &mut errors)
        };
        if tracker_kinds.kind != TrackerKind::SingleGimbal {
            if fidelity == Fidelity::Seed1974 {
                errors.push(ScenarioError::new(
                    "tracker.kind",
                    json_string(tracker_kinds.kind.name()),
                    "single_gimbal with \"fidelity\": \"seed1974\"",
                    "the 1974 program models only the single gimbal",
                ));
            }
            if self.sightings.is_some() {
                errors.push(ScenarioError::new(
                    "tracker.kind",
                    json_string(tracker_kinds.kind.name()),
                    "single_gimbal when sightings are given",
                    "a user sighting list is a single-gimbal schedule",
                ));
            }
        }

        let gyro = match &self.gyro {
            Some(g) => g.resolve(&mut errors),
            None => GyroInput::default().resolve(&mut errors),
        };
        let filter = match &self.filter {
            Some(f) => f.resolve(&mut errors),
            None => FilterInput::default().resolve(&mut errors),
        };

        let schedule = resolve_schedule(self, &orbit, &mut errors);
        let calibration = self
            .calibration
            .as_ref()
            .map(|c| c.resolve(filter.duration_s, &mut errors));
        let budget = self
            .budget
            .clone()
            .unwrap_or_default()
            .resolve_with(calibration.is_some(), &mut errors);
        let hardware = self
            .hardware
            .clone()
            .unwrap_or_default()
            .resolve(&mut errors);

        if errors.is_empty() {
            Ok(ResolvedScenario {
                name: self.name.clone(),
                orbit,
                epoch,
                sun_longitude_deg,
                sky_update_orbits,
                apparent_places,
                obliquity_rad,
                catalog,
                tracker,
                tracker_kinds,
                gyro,
                filter,
                fidelity,
                schedule,
                budget,
                calibration,
                hardware,
            })
        } else {
            Err(ValidationErrors(errors))
        }
    }
}

impl ResolvedScenario {
    /// `catalog` prepared for this scenario: at its epoch, with apparent places when chosen
    /// ([`Catalog::prepare_apparent`](crate::catalog::Catalog::prepare_apparent)).
    pub fn prepare_catalog(
        &self,
        catalog: &std::sync::Arc<crate::catalog::Catalog>,
    ) -> crate::catalog::PreparedCatalog {
        catalog.prepare_apparent(self.epoch.as_ref(), self.apparent_places)
    }

    /// Unit vector to the sun in the run's frame (of date with an epoch; J2000 otherwise).
    pub fn sun_direction(&self) -> Vector3<f64> {
        match &self.epoch {
            Some(e) => sun_direction(e),
            None => {
                sun_direction_from_ecliptic_longitude(self.sun_longitude_deg, self.obliquity_rad)
            }
        }
    }

    /// The measurement model of the scenario's tracker (gimbal angles with their noise, the
    /// encoder readout and the gyro angle noise, and its fixed heads' frames).
    pub fn tracker_model(&self) -> measurement::TrackerModel {
        let t = &self.tracker;
        measurement::TrackerModel {
            gimbal: measurement::GimbalLos {
                noise_cross_scan_arcsec: t.noise_cross_scan_arcsec,
                noise_along_scan_arcsec: t.along_scan_sigma_arcsec(),
                extra_variance_arcsec2: self.gyro.angle_noise_variance_arcsec2(),
            },
            heads: self
                .tracker_kinds
                .heads
                .iter()
                .map(|h| {
                    measurement::HeadFrame::new(
                        &h.boresight(),
                        h.nea_cross_arcsec,
                        h.nea_roll_arcsec,
                    )
                })
                .collect(),
        }
    }

    /// The covariance run's configuration of this scenario.
    pub fn covariance_config(&self) -> CovarianceConfig {
        CovarianceConfig {
            fidelity: self.fidelity,
            orbit_rate_rad_s: self.orbit.rate_rad_s(),
            gyro: self.gyro,
            filter: self.filter.clone(),
            tracker: self.tracker_model(),
        }
    }

    /// The season sweep's inputs of this scenario (day 0 = its epoch or sun longitude).
    pub fn sweep_input(&self) -> crate::sweep::SweepInput<'_> {
        crate::sweep::SweepInput {
            orbit: &self.orbit,
            tracker: &self.tracker,
            epoch: self.epoch,
            sun_longitude_deg: self.sun_longitude_deg,
            obliquity_rad: self.obliquity_rad,
        }
    }

    /// The availability inputs of this scenario.
    pub fn availability_input(&self) -> AvailabilityInput<'_> {
        AvailabilityInput {
            orbit: &self.orbit,
            tracker: &self.tracker,
            sun: self.sun_direction(),
            epoch: self.epoch,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scenario_is_the_report_baseline() {
        let r = Scenario::default().resolve().unwrap();
        assert_eq!(r.orbit, Orbit::geo());
        assert_eq!(r.tracker, TrackerConfig::baseline());
        assert_eq!(r.sun_longitude_deg, 0.0);
        assert_eq!(r.catalog, CatalogName::Hipparcos);
        assert_eq!(r.fidelity, Fidelity::Corrected);
        assert!(r.schedule.is_none());
    }

    #[test]
    fn default_document_round_trips_and_resolves_identically() {
        let doc = Scenario::default_document();
        let text = serde_json::to_string_pretty(&doc).unwrap();
        let back = Scenario::from_json(&text).unwrap();
        assert_eq!(back, doc);
        assert_eq!(
            back.resolve().unwrap(),
            Scenario::default().resolve().unwrap()
        );
    }

    #[test]
    fn seed1974_fidelity_defaults_to_the_reports_orbit_and_catalog() {
        let s = Scenario::from_json(r#"{"fidelity": "seed1974"}"#).unwrap();
        let r = s.resolve().unwrap();
        assert_eq!(r.orbit, Orbit::geo1974());
        assert_eq!(r.catalog, CatalogName::Seed1974);
        assert_eq!(r.obliquity_rad, LOOK1_OBLIQUITY_RAD);
    }

    #[test]
    fn unknown_fields_are_errors_with_their_path() {
        let e = Scenario::from_json(r#"{"tracker": {"gimbal_maximum_deg": 30}}"#).unwrap_err();
        let e = &e.errors()[0];
        assert!(e.field.starts_with("tracker"), "{e:?}");
        assert!(e.reason.contains("unknown field"), "{e:?}");
        assert!(e.allowed.contains("gimbal_max_deg"), "{e:?}");
    }

    #[test]
    fn wrong_types_name_the_field() {
        let e = Scenario::from_json(r#"{"tracker": {"gimbal_max_deg": "wide"}}"#).unwrap_err();
        assert_eq!(e.errors()[0].field, "tracker.gimbal_max_deg");
        let e = Scenario::from_json(r#"{"orbit": {"preset": "meo"}}"#).unwrap_err();
        assert_eq!(e.errors()[0].field, "orbit.preset");
        assert!(e.errors()[0].allowed.contains("geo1974"));
        assert!(Scenario::from_json("{} {}").is_err());
        assert!(Scenario::from_json("[1]").is_err());
        assert!(Scenario::from_json("[]").is_err());
        assert!(Scenario::from_json("  \n {}").is_ok());
    }

    #[test]
    fn every_error_is_reported() {
        let s = Scenario::from_json(
            r#"{"tracker": {"gimbal_min_deg": 50, "gimbal_max_deg": 40, "mag_limit": 99,
                "noise_arcsec": 0}, "orbit": {"inclination_deg": -1}}"#,
        )
        .unwrap();
        let e = s.resolve().unwrap_err();
        let fields: Vec<&str> = e.errors().iter().map(|e| e.field.as_str()).collect();
        assert!(fields.contains(&"orbit.inclination_deg"), "{fields:?}");
        assert!(fields.contains(&"tracker.gimbal_max_deg"), "{fields:?}");
        assert!(fields.contains(&"tracker.mag_limit"), "{fields:?}");
        assert!(fields.contains(&"tracker.noise_arcsec"), "{fields:?}");
        let mag = e
            .errors()
            .iter()
            .find(|e| e.field == "tracker.mag_limit")
            .unwrap();
        assert_eq!(mag.value, "99.0");
        assert_eq!(mag.allowed, "−2 ≤ x ≤ 20 mag");
    }

    #[test]
    fn cross_field_rules() {
        let bad = [
            r#"{"epoch_utc": "2026-03-20T00:00:00Z", "sun_longitude_deg": 10}"#,
            r#"{"tracker": {"moon_exclusion_deg": 10}}"#,
            r#"{"tracker": {"boresight": "S", "boresight_deg": -90}}"#,
            r#"{"orbit": {"preset": "geo", "altitude_km": 500}}"#,
            r#"{"repeat_period_s": 100}"#,
            r#"{"sightings": [{"t_s": 10, "gimbal_deg": 0}, {"t_s": 5, "gimbal_deg": 0}]}"#,
            r#"{"sightings": [{"t_s": 10, "gimbal_deg": 0}], "repeat_period_s": 10}"#,
            r#"{"epoch_utc": "2026-13-01T00:00:00Z"}"#,
        ];
        for text in bad {
            let s = Scenario::from_json(text).unwrap();
            assert!(s.resolve().is_err(), "{text} should be rejected");
        }
        let ok = Scenario::from_json(
            r#"{"epoch_utc": "2026-03-20T00:00:00Z", "tracker": {"moon_exclusion_deg": 10,
                "boresight": "45N"}, "orbit": {"altitude_km": 500, "inclination_deg": 51.6}}"#,
        )
        .unwrap()
        .resolve()
        .unwrap();
        assert_eq!(ok.tracker.boresight_deg, 45.0);
        assert!((ok.orbit.altitude_km() - 500.0).abs() < 1e-9);
    }
}
