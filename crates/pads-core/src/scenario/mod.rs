//! Scenario documents: the user's inputs, their defaults, and their validation.
//!
//! A [`Scenario`] is the JSON document a user writes (CLI file, page state, URL): every field is
//! optional and unknown fields are errors. It is kept exactly as written, so exports round-trip.
//! [`Scenario::resolve`] applies the defaults (the report's baseline: GEO equatorial, spring,
//! boresight S, ±45°, mag ≤ 3.5, sun 45°, gyro and filter of App. B.2 case 1), checks every field
//! against its [`rules::FieldRule`] and the cross-field rules, and returns a [`ResolvedScenario`]
//! — or every error found, each naming the field, the value and the allowed range.
//!
//! With `"fidelity": "seed1974"` the orbit and catalog default to the report's own (`geo1974`,
//! `seed1974`), so `{"fidelity": "seed1974"}` alone is the printed App. B.2 case 1.

pub mod kinds;
pub mod rules;

use crate::astro::sun::{
    LOOK1_OBLIQUITY_RAD, sun_direction, sun_direction_from_ecliptic_longitude,
    sun_ecliptic_longitude_deg,
};
use crate::astro::time::Epoch;
use crate::availability::AvailabilityInput;
use crate::covariance::{FilterConfig, FilterInput};
use crate::error::{ScenarioError, ValidationErrors};
use crate::gyro::{GyroInput, GyroModel};
use crate::orbit::{EARTH_RADIUS_KM, Orbit};
use crate::tracker::{BoresightPreset, TrackerConfig, wrap_deg};
use nalgebra::Vector3;
use rules::{FieldRule, check_or_default, json_number};
use serde::{Deserialize, Serialize};

/// Largest scenario document accepted, bytes (imported files, URL state).
pub const MAX_SCENARIO_BYTES: usize = 4 * 1024 * 1024;
/// Largest number of user-supplied sightings per repeat period.
pub const MAX_USER_SIGHTINGS: usize = 20_000;
/// Longest scenario name, characters.
pub const MAX_NAME_CHARS: usize = 200;
/// J2000 mean obliquity of the ecliptic, degrees (IAU 1976: 23°26′21.448″).
pub const J2000_OBLIQUITY_DEG: f64 = 23.439_291_111;

/// Orbit presets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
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
#[serde(deny_unknown_fields)]
pub struct OrbitInput {
    /// A named orbit; `inclination_deg` and `raan_deg` may still be given to tilt it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<OrbitPreset>,
    /// Altitude above the earth's equatorial radius, km.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitude_km: Option<f64>,
    /// Orbit radius, km (alternative to `altitude_km`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_km: Option<f64>,
    /// Inclination, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inclination_deg: Option<f64>,
    /// Right ascension of the ascending node, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub raan_deg: Option<f64>,
}

/// Which catalog a scenario uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CatalogName {
    /// The shipped Hipparcos extract (V magnitudes, every star to V = 8.0).
    Hipparcos,
    /// The report's 1974 list (S-20 magnitudes).
    Seed1974,
    /// A catalog the user loaded (CSV), supplied alongside the scenario.
    User,
}

/// Which arithmetic the covariance analysis (and LOOK1's obliquity) follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// The corrected analysis (default; spec §5).
    #[default]
    Corrected,
    /// The 1974 program's arithmetic exactly, defects included (spec §6).
    Seed1974,
}

/// The tracker section.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackerInput {
    /// A named mounting (report Table 3-1); alternative to `boresight_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boresight: Option<BoresightPreset>,
    /// Boresight as a gimbal-plane angle from zenith toward the orbit normal, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boresight_deg: Option<f64>,
    /// Lower gimbal limit relative to the boresight, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gimbal_min_deg: Option<f64>,
    /// Upper gimbal limit relative to the boresight, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gimbal_max_deg: Option<f64>,
    /// Faintest magnitude tracked, in the catalog's magnitude system.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mag_limit: Option<f64>,
    /// Sun exclusion half-angle, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sun_exclusion_deg: Option<f64>,
    /// Margin above the earth limb, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub earth_margin_deg: Option<f64>,
    /// Moon exclusion half-angle, degrees (needs `epoch_utc`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moon_exclusion_deg: Option<f64>,
    /// Cross-scan field of view, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cross_scan_fov_deg: Option<f64>,
    /// 1σ noise of both measured angles, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise_arcsec: Option<f64>,
    /// 1σ cross-scan noise, arcsec (overrides `noise_arcsec` for that angle).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise_cross_scan_arcsec: Option<f64>,
    /// 1σ along-scan (gimbal angle) noise, arcsec (overrides `noise_arcsec` for that angle).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise_along_scan_arcsec: Option<f64>,
    /// The gimbal encoder configuration (report §2.2) whose simulated 1σ readout error is added
    /// in quadrature to the along-scan noise (default: none, the noise figures alone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub encoder: Option<crate::encoder::Variant>,
    /// Which tracker the analysis uses (default `single_gimbal`; see [`kinds`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<kinds::TrackerKind>,
    /// Single gimbal: measurements per star pass through the cross-scan field.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub measurements_per_pass: Option<f64>,
    /// Single gimbal: time between the measurements of a pass, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pass_interval_s: Option<f64>,
    /// The two-axis tracker's inner gimbal and policy (outer gimbal: the fields above).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub two_axis: Option<kinds::TwoAxisInput>,
    /// The fixed heads.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heads: Option<Vec<kinds::HeadInput>>,
}

/// One user-supplied sighting (bypasses availability).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SightingInput {
    /// Time from the start of the repeat period, s.
    pub t_s: f64,
    /// Gimbal-plane angle γ of the star's LOS, degrees.
    pub gimbal_deg: f64,
}

/// A scenario document (all fields optional; see the module documentation).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// A label for the scenario (shown, never interpreted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The orbit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orbit: Option<OrbitInput>,
    /// UTC epoch of orbit angle 0 (ISO 8601); sun and moon from the date, catalog precessed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub epoch_utc: Option<String>,
    /// Sun ecliptic longitude, degrees (the report's input; frame J2000, no precession).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sun_longitude_deg: Option<f64>,
    /// The star catalog.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub catalog: Option<CatalogName>,
    /// The tracker.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracker: Option<TrackerInput>,
    /// The gyros.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gyro: Option<GyroInput>,
    /// The covariance run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub filter: Option<FilterInput>,
    /// Corrected analysis or the 1974 program's arithmetic.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fidelity: Option<Fidelity>,
    /// A user star schedule, replacing availability in the covariance analysis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sightings: Option<Vec<SightingInput>>,
    /// Period after which `sightings` repeat, s (default: the orbit period).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub repeat_period_s: Option<f64>,
    /// The error budget (default: report Table 3-2 with covariance random terms).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub budget: Option<crate::budget::BudgetInput>,
    /// In-flight calibration states (extended filter) and manoeuvres; also switches the
    /// budget's alignment and scale-factor rows to the calibration filter.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub calibration: Option<crate::covariance::calibration::CalibrationInput>,
}

/// A user star schedule, validated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UserSchedule {
    /// Sightings in time order within one period.
    pub sightings: Vec<SightingInput>,
    /// Repeat period, s.
    pub repeat_period_s: f64,
}

/// A scenario with every default applied and every field validated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResolvedScenario {
    /// The scenario's label.
    pub name: Option<String>,
    /// The orbit.
    pub orbit: Orbit,
    /// The epoch of orbit angle 0, when given.
    pub epoch: Option<Epoch>,
    /// Sun ecliptic longitude, degrees (given, or computed from the epoch).
    pub sun_longitude_deg: f64,
    /// Obliquity used with a given sun longitude, radians.
    pub obliquity_rad: f64,
    /// The catalog.
    pub catalog: CatalogName,
    /// The tracker (single gimbal; the two-axis tracker's outer gimbal).
    pub tracker: TrackerConfig,
    /// The tracker kind in use and the two-axis and fixed-head trackers.
    pub tracker_kinds: kinds::TrackerKinds,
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
    pub calibration: Option<crate::covariance::calibration::CalibrationConfig>,
}

/// Rules of the top-level, orbit, time and tracker fields.
pub mod field_rules {
    use super::FieldRule;
    use crate::orbit::EARTH_RADIUS_KM;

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
    /// `repeat_period_s`.
    pub const REPEAT_PERIOD_S: FieldRule = FieldRule::range(
        "repeat_period_s",
        "s",
        1.0,
        864_000.0,
        "orbit period",
        "period after which user sightings repeat; > every sightings[].t_s",
    );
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

    /// The rules of this module, in document order.
    pub const ALL: &[&FieldRule] = &[
        &ALTITUDE_KM,
        &RADIUS_KM,
        &INCLINATION_DEG,
        &RAAN_DEG,
        &SUN_LONGITUDE_DEG,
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
        &SIGHTING_T_S,
        &SIGHTING_GIMBAL_DEG,
        &REPEAT_PERIOD_S,
    ];
}

/// Every field rule of the scenario document, in document order (for the README table).
pub fn all_rules() -> Vec<&'static FieldRule> {
    let mut v: Vec<&'static FieldRule> = field_rules::ALL.to_vec();
    v.extend_from_slice(kinds::RULES);
    v.extend_from_slice(crate::gyro::RULES);
    v.extend_from_slice(crate::covariance::RULES);
    v.extend_from_slice(crate::budget::RULES);
    v.extend_from_slice(crate::covariance::calibration::RULES);
    v
}

/// One section of the reference of every validated field.
#[derive(Debug, Clone, Serialize)]
pub struct RuleSection {
    /// Section title.
    pub title: &'static str,
    /// Where these fields are given.
    pub context: &'static str,
    /// The rules.
    pub rules: Vec<&'static FieldRule>,
}

/// Every validated numeric input: the scenario document, the command arguments with resource
/// bounds, and the encoder configuration.
pub fn rule_sections() -> Vec<RuleSection> {
    let mut arguments: Vec<&'static FieldRule> = vec![&crate::sweep::SWEEP_DAYS];
    arguments.extend_from_slice(crate::montecarlo::RULES);
    arguments.extend_from_slice(crate::mounting::RULES);
    vec![
        RuleSection {
            title: "Scenario document",
            context: "the JSON scenario (CLI `--scenario`, the page, the wasm API)",
            rules: all_rules(),
        },
        RuleSection {
            title: "Analysis arguments",
            context: "`pads sweep --days`, `pads montecarlo --runs --seed`, `pads mount-map` / `pads place-heads` (`--resolution-deg --dates --span-days --heads --min-separation-deg --exclude`), and the same arguments of the wasm API",
            rules: arguments,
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
                rules::markdown_table(&s.rules)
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
        let scenario: Scenario = serde_path_to_error::deserialize(&mut de).map_err(path_error)?;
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
            None => check_or_default(
                &field_rules::SUN_LONGITUDE_DEG,
                self.sun_longitude_deg,
                0.0,
                &mut errors,
            ),
        };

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
        if tracker_kinds.kind != kinds::TrackerKind::SingleGimbal {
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

        if errors.is_empty() {
            Ok(ResolvedScenario {
                name: self.name.clone(),
                orbit,
                epoch,
                sun_longitude_deg,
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
            })
        } else {
            Err(ValidationErrors(errors))
        }
    }
}

/// Converts a serde error with its path into a [`ScenarioError`]: the field is the path, the
/// reason a short phrase with the position in the text, the allowed values those serde lists.
pub(crate) fn path_error(e: serde_path_to_error::Error<serde_json::Error>) -> ValidationErrors {
    let path = e.path().to_string();
    let inner = e.into_inner();
    let location = if inner.line() > 0 {
        format!(" at line {} column {}", inner.line(), inner.column())
    } else {
        String::new()
    };
    let full = inner.to_string();
    // serde_json appends " at line L column C"; strip it, the location is kept separately.
    let msg = full.split(" at line ").next().unwrap_or(&full).to_string();
    let value = msg
        .split('`')
        .nth(1)
        .map(str::to_string)
        .unwrap_or_default();
    let (value, reason, allowed) = if let Some(rest) = msg.strip_prefix("invalid type: ") {
        let (found, expected) = rest
            .split_once(", expected ")
            .unwrap_or((rest, "another type"));
        let expected = match expected {
            "f64" | "f32" => "a number",
            "u32" | "u64" | "usize" | "i32" | "i64" => "a whole number",
            other => other,
        };
        (
            found.to_string(),
            "wrong type".to_string(),
            expected.to_string(),
        )
    } else {
        let (r, a) = reason_and_allowed(&msg);
        (value, r, a)
    };
    let field = if path == "." || path.is_empty() {
        "(document)".to_string()
    } else {
        path
    };
    ScenarioError::new(field, value, allowed, format!("{reason}{location}")).into()
}

/// Splits a serde message "head, expected X" into a short reason and the allowed values.
fn reason_and_allowed(msg: &str) -> (String, String) {
    if let Some((head, expected)) = msg.split_once(", expected ") {
        let head = if head.starts_with("unknown field") {
            "unknown field"
        } else if head.starts_with("unknown variant") {
            "unknown value"
        } else {
            head
        };
        // serde lists two names as "`a` or `b`" and more as "one of `a`, `b`, `c`": one form.
        let expected = match expected.split_once("` or `") {
            Some((a, b)) if !expected.starts_with("one of") => format!("one of {a}`, `{b}"),
            _ => expected.to_string(),
        };
        (head.to_string(), expected)
    } else if let Some((head, expected)) = msg.split_once(" expected ") {
        (head.trim_end_matches(',').to_string(), expected.to_string())
    } else {
        (
            msg.to_string(),
            "valid JSON of the scenario schema".to_string(),
        )
    }
}

fn resolve_orbit(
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
                EARTH_RADIUS_KM
                    + check_or_default(&field_rules::ALTITUDE_KM, Some(a), 35_786.033, errors)
            } else {
                check_or_default(&field_rules::RADIUS_KM, input.radius_km, 42_164.17, errors)
            };
            Orbit::circular(radius, 0.0, 0.0)
        }
        None => match default_preset {
            OrbitPreset::Geo1974 => Orbit::geo1974(),
            _ => Orbit::geo(),
        },
    };
    orbit.inclination_deg = check_or_default(
        &field_rules::INCLINATION_DEG,
        input.inclination_deg,
        orbit.inclination_deg,
        errors,
    );
    orbit.raan_deg = check_or_default(
        &field_rules::RAAN_DEG,
        input.raan_deg,
        orbit.raan_deg,
        errors,
    );
    orbit
}

fn resolve_tracker(
    input: Option<&TrackerInput>,
    has_epoch: bool,
    errors: &mut Vec<ScenarioError>,
) -> TrackerConfig {
    use field_rules as fr;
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
        None => check_or_default(
            &fr::BORESIGHT_DEG,
            t.boresight_deg,
            base.boresight_deg,
            errors,
        ),
    };
    let gimbal_min_deg = check_or_default(
        &fr::GIMBAL_MIN_DEG,
        t.gimbal_min_deg,
        base.gimbal_min_deg,
        errors,
    );
    let gimbal_max_deg = check_or_default(
        &fr::GIMBAL_MAX_DEG,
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
        &fr::NOISE_ARCSEC,
        t.noise_arcsec,
        base.noise_along_scan_arcsec,
        errors,
    );
    let moon_exclusion_deg = t
        .moon_exclusion_deg
        .map(|v| check_or_default(&fr::MOON_EXCLUSION_DEG, Some(v), 0.0, errors));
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
        mag_limit: check_or_default(&fr::MAG_LIMIT, t.mag_limit, base.mag_limit, errors),
        sun_exclusion_deg: check_or_default(
            &fr::SUN_EXCLUSION_DEG,
            t.sun_exclusion_deg,
            base.sun_exclusion_deg,
            errors,
        ),
        earth_margin_deg: check_or_default(
            &fr::EARTH_MARGIN_DEG,
            t.earth_margin_deg,
            base.earth_margin_deg,
            errors,
        ),
        moon_exclusion_deg,
        cross_scan_fov_deg: t
            .cross_scan_fov_deg
            .map(|v| check_or_default(&fr::CROSS_SCAN_FOV_DEG, Some(v), 1.0, errors)),
        noise_cross_scan_arcsec: check_or_default(
            &fr::NOISE_CROSS_SCAN_ARCSEC,
            t.noise_cross_scan_arcsec,
            noise,
            errors,
        ),
        noise_along_scan_arcsec: check_or_default(
            &fr::NOISE_ALONG_SCAN_ARCSEC,
            t.noise_along_scan_arcsec,
            noise,
            errors,
        ),
        encoder: t.encoder.map(crate::tracker::EncoderReadout::new),
    }
}

fn resolve_schedule(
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
        &field_rules::REPEAT_PERIOD_S,
        s.repeat_period_s,
        orbit.period_s(),
        errors,
    );
    let mut previous = f64::NEG_INFINITY;
    for (i, si) in list.iter().enumerate() {
        let tpath = format!("sightings[{i}].t_s");
        match field_rules::SIGHTING_T_S.check_at(&tpath, si.t_s) {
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
        if let Err(e) = field_rules::SIGHTING_GIMBAL_DEG
            .check_at(&format!("sightings[{i}].gimbal_deg"), si.gimbal_deg)
        {
            errors.push(e);
        }
    }
    Some(UserSchedule {
        sightings: list.clone(),
        repeat_period_s: period,
    })
}

impl ResolvedScenario {
    /// Unit vector to the sun in the run's frame (of date with an epoch; J2000 otherwise).
    pub fn sun_direction(&self) -> Vector3<f64> {
        match &self.epoch {
            Some(e) => sun_direction(e),
            None => {
                sun_direction_from_ecliptic_longitude(self.sun_longitude_deg, self.obliquity_rad)
            }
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
