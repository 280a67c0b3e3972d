//! The API in plain Rust: scenario JSON text in, results or structured errors out. The
//! `#[wasm_bindgen]` layer in `lib.rs` only converts values; everything here is tested natively.
//!
//! An [`Engine`] remembers the last analysed scenario (keyed by its normalised JSON) and the last
//! prepared catalog, so that a page asking for the availability result and then each chart of the
//! same scenario computes the analysis once.

use pads_charts::{ChartError, ChartSize};
use pads_core::availability::{self, AvailabilityResult};
use pads_core::budget::{self, BudgetResult};
use pads_core::catalog::{Catalog, PreparedCatalog};
use pads_core::covariance::{self, CovarianceResult, Schedule};
use pads_core::error::{PadsError, ScenarioError, ValidationErrors};
use pads_core::gyro::{GyroPreset, GyroPresetInfo};
use pads_core::scenario::rules::FieldRule;
use pads_core::scenario::{CatalogName, Fidelity, OrbitPreset, ResolvedScenario, Scenario};
use pads_core::sweep::{self, SweepResult};
use serde::Serialize;
use std::cell::RefCell;
use std::rc::Rc;

/// Any failure of an API call.
#[derive(Debug, Clone, PartialEq)]
pub enum ApiError {
    /// The scenario (or a user catalog) is invalid.
    Pads(PadsError),
    /// A chart request is invalid.
    Chart(ChartError),
    /// An argument other than the scenario is invalid.
    Argument(ScenarioError),
    /// A long analysis was cancelled by its progress callback.
    Cancelled {
        /// Steps done.
        done: u32,
        /// Steps requested.
        total: u32,
    },
}

impl std::fmt::Display for ApiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Pads(e) => write!(f, "{e}"),
            Self::Chart(e) => write!(f, "{e}"),
            Self::Argument(e) => write!(f, "{e}"),
            Self::Cancelled { done, total } => write!(f, "cancelled after {done} of {total}"),
        }
    }
}

impl ApiError {
    /// A short machine-readable kind: "validation", "catalog", "no_user_catalog", "chart",
    /// "argument", "cancelled".
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Pads(PadsError::Validation(_)) => "validation",
            Self::Pads(PadsError::Catalog(_)) => "catalog",
            Self::Pads(PadsError::NoUserCatalog) => "no_user_catalog",
            Self::Pads(_) => "pads",
            Self::Chart(_) => "chart",
            Self::Argument(_) => "argument",
            Self::Cancelled { .. } => "cancelled",
        }
    }

    /// Every field error carried (first one first); empty for other kinds.
    pub fn field_errors(&self) -> Vec<ScenarioError> {
        match self {
            Self::Pads(PadsError::Validation(v)) => v.errors().to_vec(),
            Self::Chart(c) => c.field_error().cloned().into_iter().collect(),
            Self::Argument(e) => vec![e.clone()],
            _ => vec![],
        }
    }
}

impl From<ValidationErrors> for ApiError {
    fn from(e: ValidationErrors) -> Self {
        Self::Pads(PadsError::Validation(e))
    }
}

impl From<PadsError> for ApiError {
    fn from(e: PadsError) -> Self {
        Self::Pads(e)
    }
}

impl From<ChartError> for ApiError {
    fn from(e: ChartError) -> Self {
        Self::Chart(e)
    }
}

/// The outcome of `validate`: never an error, the errors are the data.
#[derive(Debug, Clone, Serialize)]
pub struct Validation {
    /// Whether the scenario is valid.
    pub valid: bool,
    /// Every invalid field (document order).
    pub errors: Vec<ScenarioError>,
    /// The scenario with every default applied, when valid.
    pub resolved: Option<ResolvedScenario>,
}

/// One field rule, as the page shows it next to its control.
#[derive(Debug, Clone, Serialize)]
pub struct RuleDoc {
    /// The rule (field, unit, bounds, default, description).
    #[serde(flatten)]
    pub rule: FieldRule,
    /// The allowed range as text, e.g. `"0 < x ≤ 3600 arcsec"`.
    pub allowed: String,
}

/// An analysis of one scenario: availability at once, the covariance run and the error budget
/// when first asked for.
#[derive(Debug)]
pub struct Analysis {
    /// The scenario, resolved.
    pub resolved: ResolvedScenario,
    /// The catalog, prepared for the scenario's epoch.
    pub prepared: Rc<PreparedCatalog<'static>>,
    /// Star availability over one orbit.
    pub availability: AvailabilityResult,
    schedule: std::cell::OnceCell<Rc<Schedule>>,
    covariance: std::cell::OnceCell<Result<Rc<CovarianceResult>, ApiError>>,
    budget: std::cell::OnceCell<Result<Rc<BudgetResult>, ApiError>>,
}

impl Analysis {
    /// The covariance run's star schedule: the user's, or the availability of the scenario's
    /// tracker kind (the single gimbal's with its tracking passes, the two-axis tracker's
    /// choices, the fixed heads' outputs), repeated.
    pub fn schedule(&self) -> Rc<Schedule> {
        self.schedule
            .get_or_init(|| {
                Rc::new(match &self.resolved.schedule {
                    Some(user) => Schedule::from_user(user),
                    None => Schedule::for_kind_prepared(
                        &self.resolved,
                        self.resolved.tracker_kinds.kind,
                        &self.prepared,
                        Some(&self.availability),
                    ),
                })
            })
            .clone()
    }

    /// The covariance run over the scenario's duration, with the dense σ(t) history.
    pub fn covariance(&self) -> Result<Rc<CovarianceResult>, ApiError> {
        self.covariance
            .get_or_init(|| {
                covariance::run(&self.resolved, &self.schedule())
                    .map(Rc::new)
                    .map_err(ApiError::from)
            })
            .clone()
    }

    /// The error budget (report Table 3-2) with its covariance contributions.
    pub fn budget(&self) -> Result<Rc<BudgetResult>, ApiError> {
        self.budget
            .get_or_init(|| {
                budget::compute(&self.resolved, &self.resolved.budget, &self.schedule())
                    .map(Rc::new)
                    .map_err(ApiError::from)
            })
            .clone()
    }
}

/// Availability figures of one fidelity, for the 1974-vs-corrected comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FidelitySummary {
    /// "seed1974" or "corrected".
    pub fidelity: Fidelity,
    /// The variant scenario that was run.
    pub scenario: Scenario,
    /// Catalog used.
    pub catalog: String,
    /// Sightings per orbit.
    pub count: usize,
    /// Largest gap, degrees.
    pub max_gap_deg: f64,
    /// Mean gap, degrees.
    pub mean_gap_deg: f64,
    /// Orbit period, s.
    pub orbit_period_s: f64,
    /// Covariance run of the variant: time-averaged σ per axis after settling, arcsec.
    pub mean_sigma_arcsec: [f64; 3],
    /// Covariance run of the variant: final bias σ per axis, °/h.
    pub final_bias_sigma_deg_per_h: [f64; 3],
}

/// Key of a prepared catalog: catalog and epoch (Julian date TT bits; `None` = as printed).
type PrepKey = (CatalogName, Option<u64>);

/// How many prepared catalogs the engine keeps (the scenario's and the two of the fidelity
/// comparison, plus one for a date change).
const PREPARED_CACHE: usize = 4;

/// The API's state: caches of the last analysis, the last sweep and the last prepared catalogs.
#[derive(Default)]
pub struct Engine {
    last: RefCell<Option<(String, Rc<Analysis>)>>,
    last_sweep: RefCell<Option<(String, u32, Rc<SweepResult>)>>,
    /// Most recently used last.
    prepared: RefCell<Vec<(PrepKey, Rc<PreparedCatalog<'static>>)>>,
}

/// Parses scenario JSON text (empty text = the default scenario).
pub fn parse(text: &str) -> Result<Scenario, ApiError> {
    if text.trim().is_empty() {
        return Ok(Scenario::default());
    }
    Ok(Scenario::from_json(text)?)
}

/// The default scenario with every field written out.
pub fn default_scenario() -> Scenario {
    Scenario::default_document()
}

/// Every field rule.
pub fn rules() -> Vec<RuleDoc> {
    pads_core::scenario::all_rules()
        .into_iter()
        .map(|r| RuleDoc {
            rule: *r,
            allowed: r.allowed(),
        })
        .collect()
}

/// Validates a scenario and returns every error found.
pub fn validate(text: &str) -> Validation {
    match parse(text).and_then(|s| s.resolve().map_err(ApiError::from)) {
        Ok(r) => Validation {
            valid: true,
            errors: vec![],
            resolved: Some(r),
        },
        Err(e) => Validation {
            valid: false,
            errors: e.field_errors(),
            resolved: None,
        },
    }
}

impl Engine {
    /// A new engine with empty caches.
    pub fn new() -> Self {
        Self::default()
    }

    fn prepared(&self, r: &ResolvedScenario) -> Result<Rc<PreparedCatalog<'static>>, ApiError> {
        let key: PrepKey = (r.catalog, r.epoch.map(|e| e.jd_tt().to_bits()));
        {
            let mut cache = self.prepared.borrow_mut();
            if let Some(i) = cache.iter().position(|(k, _)| *k == key) {
                let hit = cache.remove(i);
                let p = hit.1.clone();
                cache.push(hit);
                return Ok(p);
            }
        }
        let catalog: &'static Catalog = match r.catalog {
            CatalogName::Hipparcos => Catalog::hipparcos(),
            CatalogName::Seed1974 => Catalog::seed1974(),
            CatalogName::User => return Err(PadsError::NoUserCatalog.into()),
        };
        let p = Rc::new(catalog.prepare(r.epoch.as_ref()));
        let mut cache = self.prepared.borrow_mut();
        if cache.len() >= PREPARED_CACHE {
            cache.remove(0);
        }
        cache.push((key, p.clone()));
        Ok(p)
    }

    /// The analysis of a scenario (cached: the same scenario is analysed once).
    pub fn analysis(&self, text: &str) -> Result<Rc<Analysis>, ApiError> {
        let scenario = parse(text)?;
        let key = serde_json::to_string(&scenario).unwrap_or_default();
        if let Some((k, a)) = self.last.borrow().as_ref() {
            if *k == key {
                return Ok(a.clone());
            }
        }
        let resolved = scenario.resolve()?;
        let prepared = self.prepared(&resolved)?;
        let availability = availability::compute(&resolved.availability_input(), &prepared);
        let a = Rc::new(Analysis {
            resolved,
            prepared,
            availability,
            schedule: Default::default(),
            covariance: Default::default(),
            budget: Default::default(),
        });
        *self.last.borrow_mut() = Some((key, a.clone()));
        Ok(a)
    }

    /// A season sweep of `days` days (cached: the same scenario and days are swept once).
    /// `progress(done, total)` is called after each day; returning `false` cancels.
    pub fn sweep(
        &self,
        text: &str,
        days: f64,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<Rc<SweepResult>, ApiError> {
        let days = sweep::SWEEP_DAYS.check(days).map_err(ApiError::Argument)? as u32;
        let scenario = parse(text)?;
        let key = serde_json::to_string(&scenario).unwrap_or_default();
        if let Some((k, d, r)) = self.last_sweep.borrow().as_ref() {
            if *k == key && *d == days {
                return Ok(r.clone());
            }
        }
        let resolved = scenario.resolve()?;
        let prepared = self.prepared(&resolved)?;
        let r = sweep::season_sweep_with_progress(&resolved, &prepared, days, progress).map_err(
            |c| ApiError::Cancelled {
                done: c.done,
                total: c.total,
            },
        )?;
        let r = Rc::new(r);
        *self.last_sweep.borrow_mut() = Some((key, days, r.clone()));
        Ok(r)
    }

    /// The chart of a season sweep (swept if not cached).
    pub fn sweep_chart_svg(
        &self,
        text: &str,
        days: f64,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let r = self.sweep(text, days, &mut |_, _| true)?;
        let points: Vec<pads_charts::sweep::SweepDay> = r
            .days
            .iter()
            .map(|d| pads_charts::sweep::SweepDay {
                day: d.day as f64,
                count: d.count,
                max_gap_deg: d.max_gap_deg,
            })
            .collect();
        Ok(pads_charts::sweep::sweep_chart_svg(
            &points,
            &format!("Season sweep, {} days", r.days.len()),
            size,
        )?)
    }

    /// The attitude-history chart of a scenario (report Fig. 3-5).
    pub fn attitude_history_svg(
        &self,
        text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let a = self.analysis(text)?;
        let c = a.covariance()?;
        Ok(pads_charts::attitude::covariance_history_svg(
            &a.resolved,
            &c,
            size,
        )?)
    }

    /// The gyro chart of a scenario: σ_θ(t) and the Allan deviation of its gyro model.
    pub fn gyro_curve_svg(&self, text: &str, width: f64, height: f64) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let r = parse(text)?.resolve()?;
        Ok(pads_charts::gyro::gyro_model_svg(&r.gyro, size)?)
    }

    /// The sky map of a scenario.
    pub fn sky_map_svg(&self, text: &str, width: f64, height: f64) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let a = self.analysis(text)?;
        Ok(pads_charts::sky::sky_map_svg(
            &a.resolved,
            &a.prepared,
            &a.availability,
            size,
        )?)
    }

    /// The gap chart of a scenario.
    pub fn gap_chart_svg(&self, text: &str, width: f64, height: f64) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let a = self.analysis(text)?;
        Ok(pads_charts::gaps::gap_chart_svg(
            &a.availability,
            &a.resolved.tracker,
            size,
        )?)
    }

    /// Availability and covariance of the scenario in the 1974 program's arithmetic and data
    /// (`seed1974` fidelity, the 1974 list, the report's orbit constants) and in the corrected
    /// analysis (Hipparcos, WGS 84 constants) — everything else as given.
    pub fn fidelity_comparison(&self, text: &str) -> Result<Vec<FidelitySummary>, ApiError> {
        let base = parse(text)?;
        base.resolve()?;
        let mut out = Vec::new();
        for fidelity in [Fidelity::Seed1974, Fidelity::Corrected] {
            let s = fidelity_variant(&base, fidelity);
            let r = s.resolve()?;
            let prepared = self.prepared(&r)?;
            let a = availability::compute(&r.availability_input(), &prepared);
            let schedule = match &r.schedule {
                Some(user) => Schedule::from_user(user),
                None => Schedule::from_availability(&a),
            };
            let options = covariance::RunOptions {
                dense_points: 0,
                ..Default::default()
            };
            let c = covariance::run_with(&r, &schedule, &options)?;
            out.push(FidelitySummary {
                fidelity,
                scenario: s,
                catalog: a.catalog.name.clone(),
                count: a.sightings.len(),
                max_gap_deg: a.gaps.max_deg,
                mean_gap_deg: a.gaps.mean_deg,
                orbit_period_s: a.orbit_period_s,
                mean_sigma_arcsec: c.performance.mean_sigma_arcsec,
                final_bias_sigma_deg_per_h: c.final_bias_sigma_deg_per_h,
            });
        }
        Ok(out)
    }
}

/// The scenario in the given fidelity: its catalog and (for the GEO presets) orbit constants
/// switched to that fidelity's own; a user catalog is kept.
pub fn fidelity_variant(base: &Scenario, fidelity: Fidelity) -> Scenario {
    let mut s = base.clone();
    s.fidelity = Some(fidelity);
    if s.catalog != Some(CatalogName::User) {
        s.catalog = Some(match fidelity {
            Fidelity::Seed1974 => CatalogName::Seed1974,
            Fidelity::Corrected => CatalogName::Hipparcos,
        });
    }
    if let Some(o) = s.orbit.as_mut() {
        o.preset = match (o.preset, fidelity) {
            (Some(OrbitPreset::Geo), Fidelity::Seed1974) => Some(OrbitPreset::Geo1974),
            (Some(OrbitPreset::Geo1974), Fidelity::Corrected) => Some(OrbitPreset::Geo),
            (p, _) => p,
        };
    }
    s
}

/// Every gyro preset with its figures and source.
pub fn gyro_presets() -> Vec<GyroPresetInfo> {
    GyroPreset::ALL.iter().map(|p| p.info()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const SEED_BASELINE: &str = r#"{"fidelity": "seed1974"}"#;

    /// The API's availability is the core's, called directly (same inputs, same numbers).
    #[test]
    fn availability_is_the_cores() {
        let e = Engine::new();
        let a = e.analysis(SEED_BASELINE).unwrap();
        let r = Scenario::from_json(SEED_BASELINE)
            .unwrap()
            .resolve()
            .unwrap();
        let direct = availability::compute(
            &r.availability_input(),
            &Catalog::seed1974().prepare(r.epoch.as_ref()),
        );
        assert_eq!(a.availability, direct);
        assert_eq!(a.availability.sightings.len(), 104);
    }

    #[test]
    fn analyses_are_cached_by_normalised_scenario() {
        let e = Engine::new();
        let a = e.analysis(SEED_BASELINE).unwrap();
        let b = e.analysis(r#"{ "fidelity" : "seed1974" }"#).unwrap();
        assert!(Rc::ptr_eq(&a, &b));
        let c = e
            .analysis(r#"{"fidelity": "seed1974", "tracker": {"gimbal_max_deg": 30}}"#)
            .unwrap();
        assert!(!Rc::ptr_eq(&a, &c));
        assert!(Rc::ptr_eq(&a.prepared, &c.prepared));
    }

    #[test]
    fn errors_name_field_value_and_range() {
        let e = Engine::new();
        let err = e
            .analysis(r#"{"catalog": "seed1974", "tracker": {"gimbal_max_deg": 500}}"#)
            .unwrap_err();
        assert_eq!(err.kind(), "validation");
        let f = &err.field_errors()[0];
        assert_eq!(f.field, "tracker.gimbal_max_deg");
        assert_eq!(f.value, "500.0");
        assert_eq!(f.allowed, "−180 ≤ x ≤ 180 deg");
        let err = e.sky_map_svg(SEED_BASELINE, 10.0, 400.0).unwrap_err();
        assert_eq!(err.field_errors()[0].field, "chart.width_px");
        let v = validate(r#"{"tracker": {"mag_limit": "bright"}}"#);
        assert!(!v.valid);
        assert_eq!(v.errors[0].field, "tracker.mag_limit");
        assert!(validate("").valid);
    }

    /// The 1974-mode variant of the corrected baseline is the report's App. B.2 case: 104
    /// sightings (report Table 3-1 row "S, 3.5, 45, Spring").
    #[test]
    fn fidelity_variants() {
        let base = Scenario::from_json(r#"{"orbit": {"preset": "geo"}}"#).unwrap();
        let v = fidelity_variant(&base, Fidelity::Seed1974);
        assert_eq!(v.catalog, Some(CatalogName::Seed1974));
        assert_eq!(v.orbit.as_ref().unwrap().preset, Some(OrbitPreset::Geo1974));
        let r = v.resolve().unwrap();
        let a = availability::compute(
            &r.availability_input(),
            &Catalog::seed1974().prepare(r.epoch.as_ref()),
        );
        assert_eq!(a.sightings.len(), 104);
        let back = fidelity_variant(&v, Fidelity::Corrected);
        assert_eq!(back.orbit.as_ref().unwrap().preset, Some(OrbitPreset::Geo));
        assert_eq!(back.catalog, Some(CatalogName::Hipparcos));
    }

    /// The API's sweep is the core's; it is cached, validates `days` and can be cancelled.
    #[test]
    fn sweeps() {
        let e = Engine::new();
        let r = e.sweep(SEED_BASELINE, 30.0, &mut |_, _| true).unwrap();
        let s = Scenario::from_json(SEED_BASELINE)
            .unwrap()
            .resolve()
            .unwrap();
        let direct = sweep::season_sweep(&s, &Catalog::seed1974().prepare(None), 30);
        assert_eq!(*r, direct);
        assert_eq!(r.days[0].count, 104);
        let again = e
            .sweep(SEED_BASELINE, 30.0, &mut |_, _| panic!("cached"))
            .unwrap();
        assert!(Rc::ptr_eq(&r, &again));
        let err = e.sweep(SEED_BASELINE, 0.5, &mut |_, _| true).unwrap_err();
        assert_eq!(err.field_errors()[0].field, "days");
        let err = e
            .sweep(SEED_BASELINE, 20.0, &mut |done, _| done < 5)
            .unwrap_err();
        assert_eq!(err, ApiError::Cancelled { done: 5, total: 20 });
        let svg = e
            .sweep_chart_svg(SEED_BASELINE, 30.0, 800.0, 400.0)
            .unwrap();
        assert!(svg.contains("Season sweep, 30 days"));
    }

    /// The API's covariance run and budget are the core's for the same schedule.
    #[test]
    fn covariance_and_budget_are_the_cores() {
        let e = Engine::new();
        let a = e.analysis(SEED_BASELINE).unwrap();
        let c = a.covariance().unwrap();
        let r = Scenario::from_json(SEED_BASELINE)
            .unwrap()
            .resolve()
            .unwrap();
        let schedule = Schedule::for_scenario(&r, Catalog::seed1974());
        assert_eq!(*c, covariance::run(&r, &schedule).unwrap());
        assert!(Rc::ptr_eq(&c, &a.covariance().unwrap()), "computed once");
        assert_eq!(
            *a.budget().unwrap(),
            budget::compute(&r, &r.budget, &schedule).unwrap()
        );
        // The comparison's 1974 row of a 1974 scenario is the scenario's own run (its dense
        // history switched off, which changes no measure).
        let cmp = e.fidelity_comparison(SEED_BASELINE).unwrap();
        assert_eq!(cmp[0].fidelity, Fidelity::Seed1974);
        assert_eq!(cmp[0].mean_sigma_arcsec, c.performance.mean_sigma_arcsec);
        assert_eq!(
            cmp[0].final_bias_sigma_deg_per_h,
            c.final_bias_sigma_deg_per_h
        );
        let svg = e.attitude_history_svg(SEED_BASELINE, 900.0, 500.0).unwrap();
        assert!(svg.contains("1974 arithmetic"));
        let svg = e.gyro_curve_svg(SEED_BASELINE, 900.0, 400.0).unwrap();
        assert!(svg.contains("σ_v 0.115"));
        assert_eq!(gyro_presets().len(), GyroPreset::ALL.len());
    }

    #[test]
    fn rules_carry_their_allowed_text() {
        let r = rules();
        let g = r
            .iter()
            .find(|r| r.rule.field == "tracker.gimbal_max_deg")
            .unwrap();
        assert_eq!(g.allowed, "−180 ≤ x ≤ 180 deg");
        assert_eq!(r.len(), pads_core::scenario::all_rules().len());
    }
}
