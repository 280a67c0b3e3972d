//! The API in plain Rust: scenario JSON text in, results or structured errors out. The
//! `#[wasm_bindgen]` layer in `lib.rs` only converts values; everything here is tested natively.
//!
//! An [`Engine`] remembers the last analysed scenario (keyed by its normalised JSON) and the last
//! prepared catalog, so that a page asking for the availability result and then each chart of the
//! same scenario computes the analysis once.

use pads_charts::{ChartError, ChartSize};
use pads_core::availability::{self, AvailabilityResult};
use pads_core::budget::{self, BudgetResult};
use pads_core::catalog::{Catalog, CatalogInfo, PreparedCatalog};
use pads_core::covariance::{self, CovarianceResult, Schedule};
use pads_core::error::{PadsError, ScenarioError, ValidationErrors};
use pads_core::gyro::{GyroPreset, GyroPresetInfo};
use pads_core::montecarlo::{self, MonteCarloConfig, MonteCarloResult};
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

/// Largest scenario file the page imports, bytes (the core's own document limit).
pub const MAX_SCENARIO_FILE_BYTES: usize = pads_core::scenario::MAX_SCENARIO_BYTES;
/// Deepest nesting of arrays and objects accepted in a scenario document. The deepest valid
/// document nests 4 levels (`budget.rows[].sigma_arcsec[]`); the limit leaves room for a wrong
/// but readable document while refusing a pathological one before any parser recurses into it.
pub const MAX_JSON_DEPTH: usize = 32;
/// Largest user catalog CSV the page loads, bytes (16 MiB: about 400 000 stars of ~40 bytes).
pub const MAX_USER_CATALOG_BYTES: usize = 16 * 1024 * 1024;

/// The input limits, as the page shows and applies them before reading a file.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct InputLimits {
    /// [`MAX_SCENARIO_FILE_BYTES`].
    pub scenario_bytes: usize,
    /// [`MAX_JSON_DEPTH`].
    pub json_depth: usize,
    /// [`MAX_USER_CATALOG_BYTES`].
    pub user_catalog_bytes: usize,
    /// Largest number of data rows of a user catalog (the core's limit).
    pub user_catalog_rows: usize,
}

/// The input limits.
pub fn input_limits() -> InputLimits {
    InputLimits {
        scenario_bytes: MAX_SCENARIO_FILE_BYTES,
        json_depth: MAX_JSON_DEPTH,
        user_catalog_bytes: MAX_USER_CATALOG_BYTES,
        user_catalog_rows: pads_core::catalog::csv::MAX_CSV_ROWS,
    }
}

/// Nesting depth of JSON text (arrays and objects; brackets inside strings do not count),
/// stopping as soon as it exceeds `limit`. No parsing: a malformed text is left to the parser.
pub fn json_depth_exceeds(text: &str, limit: usize) -> Option<usize> {
    let (mut depth, mut in_string, mut escaped) = (0usize, false, false);
    for b in text.bytes() {
        if in_string {
            match (escaped, b) {
                (true, _) => escaped = false,
                (false, b'\\') => escaped = true,
                (false, b'"') => in_string = false,
                _ => {}
            }
            continue;
        }
        match b {
            b'"' => in_string = true,
            b'[' | b'{' => {
                depth += 1;
                if depth > limit {
                    return Some(depth);
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    None
}

/// Checks scenario JSON text against the size and depth limits (before any parsing): an
/// error naming the limit, or `Ok`.
pub fn check_scenario_text(text: &str) -> Result<(), ApiError> {
    if text.len() > MAX_SCENARIO_FILE_BYTES {
        return Err(ApiError::Argument(ScenarioError::new(
            "(document)",
            format!("{} bytes", text.len()),
            format!("at most {MAX_SCENARIO_FILE_BYTES} bytes"),
            "scenario file too large",
        )));
    }
    if let Some(depth) = json_depth_exceeds(text, MAX_JSON_DEPTH) {
        return Err(ApiError::Argument(ScenarioError::new(
            "(document)",
            format!("nesting depth > {}", depth - 1),
            format!("at most {MAX_JSON_DEPTH} nested arrays and objects"),
            "scenario file nested too deeply",
        )));
    }
    Ok(())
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

/// The size of a Monte-Carlo of a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct MonteCarloSize {
    /// Updates (sightings processed) per run.
    pub updates: usize,
    /// Largest runs × updates of one Monte-Carlo.
    pub max_steps: usize,
    /// Largest number of updates of one Monte-Carlo.
    pub max_updates: usize,
}

/// Key of a prepared catalog: catalog and epoch (Julian date TT bits; `None` = as printed).
type PrepKey = (CatalogName, Option<u64>);

/// How many prepared catalogs the engine keeps (the scenario's and the two of the fidelity
/// comparison, plus one for a date change).
const PREPARED_CACHE: usize = 4;

/// Longest name of a user catalog, characters.
pub const MAX_USER_CATALOG_NAME_CHARS: usize = 200;

/// The API's state: caches of the last analysis, the last sweep, the last Monte-Carlo and the
/// last prepared catalogs, and the user catalog (the scenario's `"catalog": "user"`).
///
/// A loaded user catalog lives as long as the engine's thread (it is leaked, because the
/// prepared catalogs and analyses borrow it for `'static`); loading the same catalog again
/// reuses it, so the memory held is that of each distinct catalog loaded in a page session.
#[derive(Default)]
pub struct Engine {
    last: RefCell<Option<(String, Rc<Analysis>)>>,
    last_sweep: RefCell<Option<(String, u32, Rc<SweepResult>)>>,
    last_montecarlo: RefCell<Option<(String, MonteCarloConfig, Rc<MonteCarloResult>)>>,
    last_compare: RefCell<Option<(String, Rc<pads_core::compare::CompareResult>)>>,
    /// Most recently used last.
    prepared: RefCell<Vec<(PrepKey, Rc<PreparedCatalog<'static>>)>>,
    user: RefCell<Option<&'static Catalog>>,
    /// Every distinct user catalog loaded so far.
    user_pool: RefCell<Vec<&'static Catalog>>,
}

/// Parses scenario JSON text (empty text = the default scenario), within the size and depth
/// limits ([`check_scenario_text`]).
pub fn parse(text: &str) -> Result<Scenario, ApiError> {
    if text.trim().is_empty() {
        return Ok(Scenario::default());
    }
    check_scenario_text(text)?;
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

    /// Forgets every cached result that may depend on the user catalog.
    fn drop_user_results(&self) {
        *self.last.borrow_mut() = None;
        *self.last_sweep.borrow_mut() = None;
        *self.last_montecarlo.borrow_mut() = None;
        *self.last_compare.borrow_mut() = None;
        self.prepared
            .borrow_mut()
            .retain(|((name, _), _)| *name != CatalogName::User);
    }

    /// Reads a user catalog from CSV text (columns: see `pads_core::catalog::csv`) and makes it
    /// the catalog of scenarios with `"catalog": "user"`. Errors name the line, the column and
    /// the value; a file over [`MAX_USER_CATALOG_BYTES`] is refused before parsing.
    pub fn load_user_catalog(&self, csv_text: &str, name: &str) -> Result<CatalogInfo, ApiError> {
        if csv_text.len() > MAX_USER_CATALOG_BYTES {
            return Err(ApiError::Argument(ScenarioError::new(
                "(catalog file)",
                format!("{} bytes", csv_text.len()),
                format!("at most {MAX_USER_CATALOG_BYTES} bytes"),
                "catalog file too large",
            )));
        }
        let name = name.trim();
        if name.is_empty() || name.chars().count() > MAX_USER_CATALOG_NAME_CHARS {
            return Err(ApiError::Argument(ScenarioError::new(
                "(catalog name)",
                name.chars().take(40).collect::<String>(),
                format!("1 to {MAX_USER_CATALOG_NAME_CHARS} characters"),
                "bad catalog name",
            )));
        }
        let parsed = Catalog::from_csv(csv_text, name).map_err(PadsError::Catalog)?;
        let existing = self
            .user_pool
            .borrow()
            .iter()
            .copied()
            .find(|c| **c == parsed);
        let catalog = match existing {
            Some(c) => c,
            None => {
                let c: &'static Catalog = Box::leak(Box::new(parsed));
                self.user_pool.borrow_mut().push(c);
                c
            }
        };
        self.drop_user_results();
        *self.user.borrow_mut() = Some(catalog);
        Ok(catalog.info())
    }

    /// Forgets the user catalog: scenarios with `"catalog": "user"` then fail with
    /// "no_user_catalog" until one is loaded again.
    pub fn clear_user_catalog(&self) {
        self.drop_user_results();
        *self.user.borrow_mut() = None;
    }

    /// The loaded user catalog's summary, if one is loaded.
    pub fn user_catalog_info(&self) -> Option<CatalogInfo> {
        self.user.borrow().map(|c| c.info())
    }

    /// The tracker kinds compared on the scenario (`pads_core::compare`, as `pads compare`):
    /// single gimbal, two-axis gimbal and fixed heads, with the scenario's catalog (the user
    /// catalog for `"catalog": "user"`), without dense histories.
    pub fn compare_trackers(
        &self,
        text: &str,
    ) -> Result<Rc<pads_core::compare::CompareResult>, ApiError> {
        let scenario = parse(text)?;
        let key = serde_json::to_string(&scenario).unwrap_or_default();
        if let Some((k, r)) = self.last_compare.borrow().as_ref() {
            if *k == key {
                return Ok(r.clone());
            }
        }
        let r = scenario.resolve()?;
        let user = *self.user.borrow();
        let catalog = Catalog::by_name(r.catalog, user)?;
        let result = Rc::new(pads_core::compare::compare(&r, catalog, 0)?);
        *self.last_compare.borrow_mut() = Some((key, result.clone()));
        Ok(result)
    }

    /// The tracker comparison's chart (mean σ per axis and kind, the goal).
    pub fn compare_chart_svg(
        &self,
        text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let r = self.compare_trackers(text)?;
        Ok(pads_charts::compare::compare_chart_svg(&r, size)?)
    }
    /// A Monte-Carlo check of the scenario's covariance run (`pads_core::montecarlo`; the
    /// arguments are validated by its rules `montecarlo.runs` and `montecarlo.seed`). Cached:
    /// the same scenario, runs and seed are run once.
    pub fn montecarlo(
        &self,
        text: &str,
        runs: f64,
        seed: f64,
    ) -> Result<Rc<MonteCarloResult>, ApiError> {
        let runs = montecarlo::RUNS.check(runs).map_err(ApiError::Argument)? as usize;
        let seed = montecarlo::SEED.check(seed).map_err(ApiError::Argument)? as u64;
        let config = MonteCarloConfig { runs, seed };
        let scenario = parse(text)?;
        let key = serde_json::to_string(&scenario).unwrap_or_default();
        if let Some((k, c, r)) = self.last_montecarlo.borrow().as_ref() {
            if *k == key && *c == config {
                return Ok(r.clone());
            }
        }
        let a = self.analysis(text)?;
        let r = Rc::new(montecarlo::run(&a.resolved, &a.schedule(), &config)?);
        *self.last_montecarlo.borrow_mut() = Some((key, config, r.clone()));
        Ok(r)
    }

    /// The number of updates a Monte-Carlo of the scenario processes per run, and the core's
    /// bounds (runs × updates ≤ `max_steps`, updates ≤ `max_updates`): the page's cost estimate.
    pub fn montecarlo_size(&self, text: &str) -> Result<MonteCarloSize, ApiError> {
        let a = self.analysis(text)?;
        Ok(MonteCarloSize {
            updates: a.schedule().updates_until(a.resolved.filter.duration_s),
            max_steps: montecarlo::MAX_STEPS,
            max_updates: montecarlo::MAX_UPDATES,
        })
    }

    /// The Monte-Carlo chart (sample RMS against covariance σ per axis, NEES against its 95 %
    /// interval); the Monte-Carlo is run if it is not the cached one.
    pub fn montecarlo_chart_svg(
        &self,
        text: &str,
        runs: f64,
        seed: f64,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let r = self.montecarlo(text, runs, seed)?;
        Ok(pads_charts::montecarlo::montecarlo_chart_svg(&r, size)?)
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
            CatalogName::User => match *self.user.borrow() {
                Some(c) => c,
                None => return Err(PadsError::NoUserCatalog.into()),
            },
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

    /// Oversized and deeply nested documents are refused before parsing, naming the limit; a
    /// bracket inside a string does not count as nesting.
    #[test]
    fn scenario_text_limits() {
        let deep = format!(
            "{}{}",
            "[".repeat(MAX_JSON_DEPTH + 1),
            "]".repeat(MAX_JSON_DEPTH + 1)
        );
        let e = check_scenario_text(&deep).unwrap_err();
        assert_eq!(e.kind(), "argument");
        assert_eq!(
            e.field_errors()[0].allowed,
            format!("at most {MAX_JSON_DEPTH} nested arrays and objects")
        );
        assert_eq!(
            json_depth_exceeds(&"[".repeat(MAX_JSON_DEPTH), MAX_JSON_DEPTH),
            None
        );
        let quoted = format!(r#"{{"name": "{}\"{}"}}"#, "[".repeat(100), "{".repeat(100));
        assert_eq!(json_depth_exceeds(&quoted, MAX_JSON_DEPTH), None);
        assert!(
            validate(&quoted)
                .errors
                .iter()
                .all(|e| e.field != "(document)")
        );
        // Through every entry point: `parse` applies the check.
        let nested = format!(r#"{{"name": {}1{}}}"#, "[".repeat(40), "]".repeat(40));
        let v = validate(&nested);
        assert_eq!(v.errors[0].reason, "scenario file nested too deeply");
        let big = format!(r#"{{"name": "{}"}}"#, "x".repeat(MAX_SCENARIO_FILE_BYTES));
        let e = check_scenario_text(&big).unwrap_err();
        assert_eq!(e.field_errors()[0].reason, "scenario file too large");
        assert_eq!(
            e.field_errors()[0].allowed,
            format!("at most {MAX_SCENARIO_FILE_BYTES} bytes")
        );
    }

    /// A user catalog: the analysis of a `"catalog": "user"` scenario is the core's with that
    /// catalog; errors carry line, column and value; clearing it brings back the core's
    /// "no user catalog" error; the same file loaded twice is held once.
    #[test]
    fn user_catalogs() {
        let e = Engine::new();
        let scenario = r#"{"catalog": "user", "fidelity": "seed1974"}"#;
        assert_eq!(e.analysis(scenario).unwrap_err().kind(), "no_user_catalog");
        let csv = include_str!("../../../catalog/seed1974.csv");
        let info = e.load_user_catalog(csv, "my list").unwrap();
        assert_eq!(info.name, "my list");
        assert_eq!(info.star_count, Catalog::seed1974().stars.len());
        let a = e.analysis(scenario).unwrap();
        let r = Scenario::from_json(scenario).unwrap().resolve().unwrap();
        let user = Catalog::from_csv(csv, "my list").unwrap();
        let direct =
            availability::compute(&r.availability_input(), &user.prepare(r.epoch.as_ref()));
        assert_eq!(a.availability, direct);
        assert_eq!(a.availability.catalog.name, "my list");
        // The 1974 list read as a user file gives the report's 104 sightings (App. B.2).
        assert_eq!(a.availability.sightings.len(), 104);
        e.load_user_catalog(csv, "my list").unwrap();
        assert_eq!(
            e.user_pool.borrow().len(),
            1,
            "the same catalog is held once"
        );

        let bad = "ra_deg,dec_deg,vmag\n10,20,3\n10,95,3\n";
        let err = e.load_user_catalog(bad, "bad").unwrap_err();
        assert_eq!(err.kind(), "catalog");
        let ApiError::Pads(PadsError::Catalog(c)) = &err else {
            panic!("{err:?}")
        };
        assert_eq!(
            (c.line, c.column.as_str(), c.value.as_str()),
            (3, "dec_deg", "95")
        );
        // A failed load keeps the catalog that was loaded.
        assert_eq!(e.user_catalog_info().unwrap().name, "my list");
        let huge = "x".repeat(MAX_USER_CATALOG_BYTES + 1);
        let err = e.load_user_catalog(&huge, "huge").unwrap_err();
        assert_eq!(err.field_errors()[0].reason, "catalog file too large");
        e.clear_user_catalog();
        assert!(e.user_catalog_info().is_none());
        assert_eq!(e.analysis(scenario).unwrap_err().kind(), "no_user_catalog");
    }

    /// The API's Monte-Carlo is the core's for the same schedule, runs and seed; it is cached
    /// and validates its arguments with the core's rules.
    #[test]
    fn montecarlo_is_the_cores() {
        let e = Engine::new();
        let s = r#"{"fidelity": "seed1974", "filter": {"duration_s": 20000}}"#;
        let r = e.montecarlo(s, 50.0, 3.0).unwrap();
        let resolved = Scenario::from_json(s).unwrap().resolve().unwrap();
        let schedule = Schedule::for_scenario(&resolved, Catalog::seed1974());
        let direct = montecarlo::run(
            &resolved,
            &schedule,
            &MonteCarloConfig { runs: 50, seed: 3 },
        )
        .unwrap();
        assert_eq!(*r, direct);
        assert!(!r.updates.is_empty());
        assert!(Rc::ptr_eq(&r, &e.montecarlo(s, 50.0, 3.0).unwrap()));
        let size = e.montecarlo_size(s).unwrap();
        assert_eq!(size.updates, r.updates.len());
        let err = e.montecarlo(s, 1.0, 3.0).unwrap_err();
        assert_eq!(err.field_errors()[0].field, "montecarlo.runs");
        let err = e.montecarlo(s, 10.0, -1.0).unwrap_err();
        assert_eq!(err.field_errors()[0].field, "montecarlo.seed");
        let svg = e.montecarlo_chart_svg(s, 50.0, 3.0, 900.0, 500.0).unwrap();
        assert!(svg.contains("Monte-Carlo, 50 runs (seed 3)"));
    }

    /// The comparison is the core's; a user-catalog scenario without one names the problem.
    #[test]
    fn compare_trackers_is_the_cores() {
        let e = Engine::new();
        let r = Scenario::from_json(SEED_BASELINE)
            .unwrap()
            .resolve()
            .unwrap();
        let direct = pads_core::compare::compare(&r, Catalog::seed1974(), 0).unwrap();
        assert_eq!(*e.compare_trackers(SEED_BASELINE).unwrap(), direct);
        let svg = e.compare_chart_svg(SEED_BASELINE, 900.0, 450.0).unwrap();
        assert!(svg.contains("two-axis gimbal"));
        assert_eq!(direct.kinds.len(), 3);
        let err = e.compare_trackers(r#"{"catalog": "user"}"#).unwrap_err();
        assert_eq!(err.kind(), "no_user_catalog");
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
