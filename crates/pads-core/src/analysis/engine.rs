//! A stateful engine for interactive callers (the page's `Pads` class, one per Web Worker):
//! scenario JSON text in, shared results out, computed once per distinct request.
//!
//! The engine owns the catalogs it uses (shared [`Arc`]s: a replaced user catalog is freed as
//! soon as no cached result refers to it) and one small most-recently-used [`ResultCache`] of
//! results of any type — analyses, prepared catalogs, sweeps, Monte-Carlos, comparisons,
//! encoder simulations — keyed by the request's kind, its normalised scenario JSON and its
//! arguments. An [`Analysis`] computes availability at once and its schedule, covariance run
//! and budget when first asked for. Engines are independent: several may coexist.

use super::{compare, fidelity_variant, kind_schedule, schedule_prepared, trade};
use crate::availability::{self, AvailabilityResult};
use crate::budget::BudgetResult;
use crate::calibration::{CalibrationContributions, CalibrationOptions, CalibrationResult};
use crate::catalog::{Catalog, CatalogInfo, PreparedCatalog};
use crate::covariance::{CovarianceResult, RunOptions, RunTrace, Schedule};
use crate::encoder::{EncoderInput, EncoderResult};
use crate::error::{PadsError, ScenarioError, ValidationErrors};
use crate::fidelity::Fidelity;
use crate::montecarlo::{self, MonteCarloConfig, MonteCarloResult};
use crate::scenario::{ResolvedScenario, Scenario};
use crate::sweep::{self, SweepResult};
use serde::Serialize;
use std::any::Any;
use std::cell::{OnceCell, RefCell};
use std::rc::Rc;
use std::sync::Arc;

/// Any failure of an engine call.
#[derive(Debug, Clone, PartialEq)]
pub enum EngineError {
    /// The scenario (or a user catalog) is invalid, or an analysis refused it.
    Pads(PadsError),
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

impl std::fmt::Display for EngineError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Pads(e) => write!(f, "{e}"),
            Self::Argument(e) => write!(f, "{e}"),
            Self::Cancelled { done, total } => write!(f, "cancelled after {done} of {total}"),
        }
    }
}

impl std::error::Error for EngineError {}

impl From<PadsError> for EngineError {
    fn from(e: PadsError) -> Self {
        Self::Pads(e)
    }
}

impl From<ValidationErrors> for EngineError {
    fn from(e: ValidationErrors) -> Self {
        Self::Pads(PadsError::Validation(e))
    }
}

/// A small most-recently-used cache of shared results of any type, keyed by text.
#[derive(Debug)]
pub struct ResultCache {
    capacity: usize,
    /// Most recently used last.
    entries: RefCell<Vec<(String, Rc<dyn Any>)>>,
}

impl ResultCache {
    /// An empty cache holding at most `capacity` results.
    pub fn new(capacity: usize) -> Self {
        Self {
            capacity: capacity.max(1),
            entries: RefCell::new(Vec::new()),
        }
    }

    /// The cached result of `key`, or `compute()`'s, cached when it succeeds.
    pub fn get_or_try<T: 'static, E>(
        &self,
        key: String,
        compute: impl FnOnce() -> Result<T, E>,
    ) -> Result<Rc<T>, E> {
        if let Some(hit) = self.take(&key) {
            if let Ok(v) = hit.clone().downcast::<T>() {
                self.entries.borrow_mut().push((key, hit));
                return Ok(v);
            }
        }
        // Computed without holding the borrow: `compute` may use the cache itself.
        let value = Rc::new(compute()?);
        let mut entries = self.entries.borrow_mut();
        entries.retain(|(k, _)| *k != key);
        if entries.len() >= self.capacity {
            entries.remove(0);
        }
        entries.push((key, value.clone() as Rc<dyn Any>));
        Ok(value)
    }

    fn take(&self, key: &str) -> Option<Rc<dyn Any>> {
        let mut entries = self.entries.borrow_mut();
        let i = entries.iter().position(|(k, _)| k == key)?;
        Some(entries.remove(i).1)
    }

    /// Forgets every result.
    pub fn clear(&self) {
        self.entries.borrow_mut().clear();
    }

    /// Number of results held.
    pub fn len(&self) -> usize {
        self.entries.borrow().len()
    }

    /// Whether no result is held.
    pub fn is_empty(&self) -> bool {
        self.entries.borrow().is_empty()
    }
}

/// Results the engine keeps (a few analyses of recent edits, their prepared catalogs, the last
/// sweep, Monte-Carlo, comparison and encoder simulations).
pub const CACHE_ENTRIES: usize = 24;

/// Longest name of a user catalog, characters.
pub const MAX_USER_CATALOG_NAME_CHARS: usize = 200;
/// Largest user catalog CSV accepted, bytes (16 MiB: about 400 000 stars of ~40 bytes).
pub const MAX_USER_CATALOG_BYTES: usize = 16 * 1024 * 1024;

/// An analysis of one scenario: availability at once, the schedule, the covariance run and the
/// error budget when first asked for.
#[derive(Debug)]
pub struct Analysis {
    /// The scenario, resolved.
    pub resolved: ResolvedScenario,
    /// The catalog, prepared for the scenario's epoch.
    pub prepared: Arc<PreparedCatalog>,
    /// Star availability of the single gimbal over one orbit.
    pub availability: AvailabilityResult,
    schedule: OnceCell<Rc<Schedule>>,
    covariance: OnceCell<Result<Rc<CovarianceResult>, EngineError>>,
    /// The covariance run's replay trace, until the budget has used it.
    trace: RefCell<Option<RunTrace>>,
    /// The calibration filter's contributions (of a run of the scenario's calibration section
    /// by [`Engine::calibration`]), until the budget has used them.
    calibration: RefCell<Option<CalibrationContributions>>,
    budget: OnceCell<Result<Rc<BudgetResult>, EngineError>>,
}

impl Analysis {
    /// The analysis of `resolved` with `prepared` (the catalog prepared for its epoch).
    pub fn new(resolved: ResolvedScenario, prepared: Arc<PreparedCatalog>) -> Self {
        let availability = availability::compute(&resolved.availability_input(), &prepared);
        Self {
            resolved,
            prepared,
            availability,
            schedule: OnceCell::new(),
            covariance: OnceCell::new(),
            trace: RefCell::new(None),
            calibration: RefCell::new(None),
            budget: OnceCell::new(),
        }
    }

    /// The covariance run's star schedule: the user's, or the availability of the scenario's
    /// tracker kind (the single gimbal's with its tracking passes, the two-axis tracker's
    /// choices, the fixed heads' outputs), repeated.
    pub fn schedule(&self) -> Rc<Schedule> {
        self.schedule
            .get_or_init(|| {
                Rc::new(schedule_prepared(
                    &self.resolved,
                    &self.prepared,
                    Some(&self.availability),
                ))
            })
            .clone()
    }

    /// The covariance run over the scenario's duration, with the dense σ(t) history (its
    /// replay trace kept for [`Self::budget`]).
    pub fn covariance(&self) -> Result<Rc<CovarianceResult>, EngineError> {
        self.covariance
            .get_or_init(|| {
                let (c, trace) = super::covariance_traced(
                    &self.resolved,
                    &self.schedule(),
                    &RunOptions::default(),
                )?;
                // (A budget with a calibration section never replays the covariance run.)
                if self.budget.get().is_none() && self.resolved.calibration.is_none() {
                    *self.trace.borrow_mut() = Some(trace);
                }
                Ok(Rc::new(c))
            })
            .clone()
    }

    /// The error budget (report Table 3-2) with its covariance contributions, split from the
    /// covariance run's trace (the run is not repeated; the result is [`super::budget()`]'s).
    /// With a calibration section the covariance rows come from the calibration filter: from
    /// the run [`Engine::calibration`] did, if it did one, else from a run of its own.
    pub fn budget(&self) -> Result<Rc<BudgetResult>, EngineError> {
        self.budget
            .get_or_init(|| {
                let schedule = self.schedule();
                if self.resolved.calibration.is_some() {
                    let b = match self.calibration.borrow_mut().take() {
                        Some(c) => Ok(super::budget_from_calibration(&self.resolved, &c)),
                        None => super::budget(&self.resolved, &schedule),
                    };
                    return b.map(Rc::new).map_err(EngineError::from);
                }
                // A failed covariance run leaves no trace: the budget then runs its own filter
                // (and reports its own error, as `pads budget` would).
                let _ = self.covariance();
                let trace = self.trace.borrow_mut().take();
                let b = match trace {
                    Some(t) => super::budget_from_trace(&self.resolved, &schedule, &t),
                    None => super::budget(&self.resolved, &schedule),
                };
                b.map(Rc::new).map_err(EngineError::from)
            })
            .clone()
    }
}

/// Availability figures of one fidelity, for the 1974-vs-corrected comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MonteCarloSize {
    /// Updates (sightings processed) per run.
    pub updates: usize,
    /// Largest runs × updates of one Monte-Carlo.
    pub max_steps: usize,
    /// Largest number of updates of one Monte-Carlo.
    pub max_updates: usize,
}

/// The engine: catalogs, the user catalog and the result cache.
#[derive(Debug)]
pub struct Engine {
    cache: ResultCache,
    user: RefCell<Option<Arc<Catalog>>>,
    /// Trade studies' schedules and quadrature nodes, kept between the pieces of a study.
    trade: RefCell<trade::TradeCache>,
}

impl Default for Engine {
    fn default() -> Self {
        Self::new()
    }
}

/// The cache key of a parsed document: its normalised JSON.
fn normalised(scenario: &Scenario) -> String {
    serde_json::to_string(scenario).unwrap_or_default()
}

/// Runs a long analysis `run` with `progress`, recording the last report: the core's
/// [`PadsError::Cancelled`] becomes [`EngineError::Cancelled`] with how far it got.
fn reporting<T>(
    progress: &mut dyn FnMut(u32, u32) -> bool,
    run: impl FnOnce(&mut dyn FnMut(u32, u32) -> bool) -> Result<T, PadsError>,
) -> Result<T, EngineError> {
    let mut last = (0, 0);
    run(&mut |done, total| {
        last = (done, total);
        progress(done, total)
    })
    .map_err(|e| match e {
        PadsError::Cancelled => EngineError::Cancelled {
            done: last.0,
            total: last.1,
        },
        e => EngineError::Pads(e),
    })
}

impl Engine {
    /// A new engine with an empty cache and no user catalog.
    pub fn new() -> Self {
        Self {
            cache: ResultCache::new(CACHE_ENTRIES),
            user: RefCell::new(None),
            trade: RefCell::new(trade::TradeCache::new()),
        }
    }

    /// The result cache (for tests and for callers caching their own derived results).
    pub fn cache(&self) -> &ResultCache {
        &self.cache
    }

    /// Reads a user catalog from CSV text (columns: see [`crate::catalog::csv`]) and makes it
    /// the catalog of scenarios with `"catalog": "user"`, replacing (and, once no result refers
    /// to it, freeing) the previous one. Errors name the line, the column and the value; a file
    /// over [`MAX_USER_CATALOG_BYTES`] is refused before parsing.
    pub fn load_user_catalog(
        &self,
        csv_text: &str,
        name: &str,
    ) -> Result<CatalogInfo, EngineError> {
        if csv_text.len() > MAX_USER_CATALOG_BYTES {
            return Err(EngineError::Argument(ScenarioError::new(
                "(catalog file)",
                format!("{} bytes", csv_text.len()),
                format!("at most {MAX_USER_CATALOG_BYTES} bytes"),
                "catalog file too large",
            )));
        }
        let name = name.trim();
        if name.is_empty() || name.chars().count() > MAX_USER_CATALOG_NAME_CHARS {
            return Err(EngineError::Argument(ScenarioError::new(
                "(catalog name)",
                name.chars().take(40).collect::<String>(),
                format!("1 to {MAX_USER_CATALOG_NAME_CHARS} characters"),
                "bad catalog name",
            )));
        }
        let parsed = Catalog::from_csv(csv_text, name).map_err(PadsError::Catalog)?;
        let info = parsed.info();
        let same = self.user.borrow().as_ref().is_some_and(|c| **c == *parsed);
        if !same {
            // Every cached result may refer to the old catalog: drop them all.
            self.cache.clear();
            self.trade.borrow_mut().clear();
            *self.user.borrow_mut() = Some(parsed);
        }
        Ok(info)
    }

    /// Forgets the user catalog: scenarios with `"catalog": "user"` then fail with
    /// [`PadsError::NoUserCatalog`] until one is loaded again.
    pub fn clear_user_catalog(&self) {
        if self.user.borrow_mut().take().is_some() {
            self.cache.clear();
            self.trade.borrow_mut().clear();
        }
    }

    /// The loaded user catalog, if any.
    pub fn user_catalog(&self) -> Option<Arc<Catalog>> {
        self.user.borrow().clone()
    }

    /// The loaded user catalog's summary, if one is loaded.
    pub fn user_catalog_info(&self) -> Option<CatalogInfo> {
        self.user.borrow().as_ref().map(|c| c.info())
    }

    /// The catalog of `r`, prepared for its epoch (cached).
    pub fn prepared(&self, r: &ResolvedScenario) -> Result<Rc<Arc<PreparedCatalog>>, EngineError> {
        let key = format!(
            "prepared\0{:?}\0{:?}\0{}",
            r.catalog,
            r.epoch.map(|e| e.jd_tt().to_bits()),
            r.apparent_places
        );
        self.cache.get_or_try(key, || {
            let user = self.user.borrow().clone();
            let catalog = Catalog::by_name(r.catalog, user.as_ref())?;
            Ok(Arc::new(r.prepare_catalog(&catalog)))
        })
    }

    /// The analysis of a scenario (cached: the same normalised scenario is analysed once).
    pub fn analysis(&self, scenario: &Scenario) -> Result<Rc<Analysis>, EngineError> {
        self.cache
            .get_or_try(format!("analysis\0{}", normalised(scenario)), || {
                let resolved = scenario.resolve()?;
                let prepared = self.prepared(&resolved)?;
                Ok(Analysis::new(resolved, Arc::clone(&prepared)))
            })
    }

    /// A season sweep of `days` days (cached). `progress(done, total)` is called after each
    /// day; returning `false` cancels.
    pub fn sweep(
        &self,
        scenario: &Scenario,
        days: f64,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<Rc<SweepResult>, EngineError> {
        let days = sweep::SWEEP_DAYS
            .check(days)
            .map_err(EngineError::Argument)? as u32;
        let key = format!("sweep\0{}\0{days}", normalised(scenario));
        self.cache.get_or_try(key, || {
            let resolved = scenario.resolve()?;
            let prepared = self.prepared(&resolved)?;
            super::season_sweep(&resolved, &prepared, days, progress).map_err(|c| {
                EngineError::Cancelled {
                    done: c.done,
                    total: c.total,
                }
            })
        })
    }

    /// A Monte-Carlo check of the scenario's covariance run (arguments validated by the rules
    /// `montecarlo.runs` and `montecarlo.seed`; cached).
    pub fn montecarlo(
        &self,
        scenario: &Scenario,
        runs: f64,
        seed: f64,
    ) -> Result<Rc<MonteCarloResult>, EngineError> {
        self.montecarlo_with_progress(scenario, runs, seed, &mut |_, _| true)
    }

    /// [`Engine::montecarlo`] with `progress(runs done, runs)` before the first run and after
    /// each ([`super::montecarlo_with_progress`]); returning `false` cancels (not cached).
    pub fn montecarlo_with_progress(
        &self,
        scenario: &Scenario,
        runs: f64,
        seed: f64,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<Rc<MonteCarloResult>, EngineError> {
        let runs = montecarlo::RUNS
            .check(runs)
            .map_err(EngineError::Argument)? as usize;
        let seed = montecarlo::SEED
            .check(seed)
            .map_err(EngineError::Argument)? as u64;
        let config = MonteCarloConfig { runs, seed };
        let key = format!("montecarlo\0{}\0{runs}\0{seed}", normalised(scenario));
        self.cache.get_or_try(key, || {
            let a = self.analysis(scenario)?;
            reporting(progress, |p| {
                super::montecarlo_with_progress(&a.resolved, &a.schedule(), &config, p)
            })
        })
    }

    /// The calibration analysis of the scenario (its `calibration` section, or the default one)
    /// over its schedule, with a σ(t) history of at most `history_points` samples and the
    /// default options (cached). `progress(done, planned)` as the filter goes through the
    /// sightings ([`super::calibration_with_progress`]); returning `false` cancels. The
    /// scenario's budget ([`Analysis::budget`]) then takes its calibration rows from this run.
    pub fn calibration(
        &self,
        scenario: &Scenario,
        history_points: usize,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<Rc<CalibrationResult>, EngineError> {
        let a = self.analysis(scenario)?;
        let key = format!("calibration\0{}\0{history_points}", normalised(scenario));
        let r = self.cache.get_or_try(key, || {
            let config = a.resolved.calibration.clone().unwrap_or_default();
            let options = CalibrationOptions {
                history_points,
                ..Default::default()
            };
            reporting(progress, |p| {
                super::calibration_with_progress(&a.resolved, &config, &a.schedule(), &options, p)
            })
        })?;
        // The budget of the scenario runs the same filter (the default options; the history
        // does not change the contributions): it uses this run's instead.
        if a.resolved.calibration.is_some() && a.budget.get().is_none() {
            *a.calibration.borrow_mut() = Some(r.contributions);
        }
        Ok(r)
    }

    /// The updates per run of the scenario's Monte-Carlo and the core's bounds on its size.
    pub fn montecarlo_size(&self, scenario: &Scenario) -> Result<MonteCarloSize, EngineError> {
        let a = self.analysis(scenario)?;
        Ok(MonteCarloSize {
            updates: a.schedule().updates_until(a.resolved.filter.duration_s),
            max_steps: montecarlo::MAX_STEPS,
            max_updates: montecarlo::MAX_UPDATES,
        })
    }

    /// The summary figures of a scenario — the trade metrics and the availability, covariance
    /// and budget summaries, as `pads batch` prints them — from its cached analysis.
    pub fn summary(&self, scenario: &Scenario) -> Result<trade::PointAnalysis, EngineError> {
        let a = self.analysis(scenario)?;
        let schedule = a.schedule();
        let r = &a.resolved;
        let single = r.tracker_kinds.kind == crate::tracker::kinds::TrackerKind::SingleGimbal
            && r.schedule.is_none();
        let av = trade::availability_summary(single.then_some(&a.availability), &schedule);
        let cov = a.covariance()?;
        let bud = a.budget()?;
        Ok(trade::PointAnalysis::of(
            &crate::scenario::trade::Metric::ALL,
            &av,
            &super::compare::kind_hardware(r, r.tracker_kinds.kind),
            Some(&cov),
            Some(&bud),
        ))
    }

    /// Two designs figure by figure: baseline, current and current − baseline.
    pub fn diff(
        &self,
        baseline: &Scenario,
        current: &Scenario,
    ) -> Result<super::diff::DiffResult, EngineError> {
        Ok(super::diff::diff(
            &self.summary(baseline)?,
            &self.summary(current)?,
        ))
    }

    /// The inputs a trade study may vary, with `scenario`'s value of each
    /// ([`trade::field_infos`]).
    pub fn trade_fields(&self, scenario: &Scenario) -> Vec<trade::TradeFieldInfo> {
        trade::field_infos(scenario)
    }

    /// The plan of a trade study: its axes, its points and the groups of points that share a
    /// schedule (definition errors name `vary[i]`, `metrics`, `trade.points`).
    pub fn trade_plan(
        &self,
        definition: &crate::scenario::trade::TradeDefinition,
    ) -> Result<trade::TradePlan, EngineError> {
        Ok(trade::TradeStudy::new(definition)?.plan())
    }

    /// The scenario document of point `index` of a study (to load a design into the controls).
    pub fn trade_point_scenario(
        &self,
        definition: &crate::scenario::trade::TradeDefinition,
        index: usize,
    ) -> Result<Scenario, EngineError> {
        let study = trade::TradeStudy::new(definition)?;
        if index >= study.points() {
            return Err(EngineError::Argument(ScenarioError::new(
                "index",
                index.to_string(),
                format!("0 ≤ x < {} (the study's points)", study.points()),
                "outside the study",
            )));
        }
        Ok(study.point_scenario(index)?)
    }

    /// Points `range` of a trade study, each with its metrics or its error (a point's result
    /// is the same whichever engine computes it, and with whatever else). The prepared
    /// catalogs come from the engine's cache; the schedules of the last groups and the split's
    /// quadrature nodes are kept for the next piece. `progress(done, total)` after each point;
    /// `false` cancels.
    pub fn trade(
        &self,
        definition: &crate::scenario::trade::TradeDefinition,
        range: &trade::TradeRange,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<trade::TradeChunk, EngineError> {
        let study = trade::TradeStudy::new(definition)?;
        let indices = range
            .indices(study.points())
            .map_err(EngineError::Argument)?;
        let catalogs = |r: &ResolvedScenario| -> Result<Arc<PreparedCatalog>, PadsError> {
            self.prepared(r)
                .map(|p| Arc::clone(&p))
                .map_err(|e| match e {
                    EngineError::Pads(p) => p,
                    other => {
                        PadsError::from(ScenarioError::new("catalog", "", "", other.to_string()))
                    }
                })
        };
        let cache = std::mem::take(&mut *self.trade.borrow_mut());
        let before = cache.schedules_computed;
        let mut context = trade::EvalContext::with_cache(&catalogs, 1, cache);
        let result = study.run(&indices, &mut context, &mut |done, total| {
            progress(done as u32, total as u32)
        });
        let computed = context.cache.schedules_computed - before;
        *self.trade.borrow_mut() = context.cache;
        let points = result.map_err(|c| EngineError::Cancelled {
            done: c.done as u32,
            total: c.total as u32,
        })?;
        Ok(trade::TradeChunk {
            points,
            schedules_computed: computed,
        })
    }

    /// The tracker kinds compared on the scenario ([`compare`], as `pads compare`), without
    /// dense histories (cached).
    pub fn compare_trackers(
        &self,
        scenario: &Scenario,
    ) -> Result<Rc<compare::CompareResult>, EngineError> {
        let key = format!("compare\0{}", normalised(scenario));
        self.cache.get_or_try(key, || {
            let r = scenario.resolve()?;
            let prepared = self.prepared(&r)?;
            Ok(compare::compare_prepared(&r, &prepared, 0)?)
        })
    }

    /// Availability and covariance of the scenario in the 1974 program's arithmetic and data
    /// and in the corrected analysis ([`fidelity_variant`]), everything else as given.
    pub fn fidelity_comparison(
        &self,
        scenario: &Scenario,
    ) -> Result<Vec<FidelitySummary>, EngineError> {
        scenario.resolve()?;
        let mut out = Vec::new();
        for fidelity in [Fidelity::Seed1974, Fidelity::Corrected] {
            let s = fidelity_variant(scenario, fidelity);
            let r = s.resolve()?;
            let prepared = self.prepared(&r)?;
            let a = availability::compute(&r.availability_input(), &prepared);
            let schedule = match &r.schedule {
                Some(user) => Schedule::from_user(user),
                None => Schedule::from_availability(&a),
            };
            let options = RunOptions {
                dense_points: 0,
                ..Default::default()
            };
            let c = super::covariance(&r, &schedule, &options)?;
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

    /// The schedule of tracker `kind` on the scenario (its availability views).
    pub fn kind_schedule(
        &self,
        scenario: &Scenario,
        kind: crate::tracker::kinds::TrackerKind,
    ) -> Result<Rc<Schedule>, EngineError> {
        let key = format!("kind_schedule\0{}\0{}", normalised(scenario), kind.name());
        self.cache.get_or_try(key, || {
            let a = self.analysis(scenario)?;
            Ok(kind_schedule(
                &a.resolved,
                kind,
                &a.prepared,
                Some(&a.availability),
            ))
        })
    }

    /// The gimbal encoder simulator's result for an encoder document (cached by the
    /// normalised document: a recent document is not simulated again).
    pub fn encoder(&self, input: &EncoderInput) -> Result<Rc<EncoderResult>, EngineError> {
        let key = format!(
            "encoder\0{}",
            serde_json::to_string(input).unwrap_or_default()
        );
        self.cache.get_or_try(key, || {
            let config = input.resolve()?;
            Ok(crate::encoder::simulate(&config))
        })
    }
}

#[cfg(test)]
mod tests {
    //! The engine's caching and ownership; its numbers are the analyses' (tested where the
    //! analyses are, and through the wasm API against the CLI).
    use super::*;

    fn doc(text: &str) -> Scenario {
        Scenario::from_json(text).unwrap()
    }

    #[test]
    fn results_are_cached_by_normalised_scenario_and_shared() {
        let e = Engine::new();
        let a = e.analysis(&doc(r#"{"fidelity": "seed1974"}"#)).unwrap();
        let b = e.analysis(&doc(r#"{ "fidelity" : "seed1974" }"#)).unwrap();
        assert!(Rc::ptr_eq(&a, &b));
        let c = e
            .analysis(&doc(
                r#"{"fidelity": "seed1974", "tracker": {"gimbal_max_deg": 30}}"#,
            ))
            .unwrap();
        assert!(!Rc::ptr_eq(&a, &c));
        assert!(
            Arc::ptr_eq(&a.prepared, &c.prepared),
            "one prepared catalog"
        );
        assert!(Rc::ptr_eq(
            &a.covariance().unwrap(),
            &a.covariance().unwrap()
        ));
    }

    #[test]
    fn the_cache_is_bounded_and_keeps_the_most_recent() {
        let cache = ResultCache::new(2);
        let one = cache.get_or_try::<_, ()>("a".into(), || Ok(1)).unwrap();
        cache.get_or_try::<_, ()>("b".into(), || Ok(2)).unwrap();
        // Using "a" makes "b" the least recently used: "c" evicts it.
        assert!(Rc::ptr_eq(
            &one,
            &cache.get_or_try::<i32, ()>("a".into(), || Ok(9)).unwrap()
        ));
        cache.get_or_try::<_, ()>("c".into(), || Ok(3)).unwrap();
        assert_eq!(cache.len(), 2);
        assert_eq!(
            *cache.get_or_try::<i32, ()>("b".into(), || Ok(20)).unwrap(),
            20
        );
        // A failure is not cached.
        assert!(
            cache
                .get_or_try::<i32, &str>("d".into(), || Err("no"))
                .is_err()
        );
        assert_eq!(
            *cache.get_or_try::<i32, &str>("d".into(), || Ok(4)).unwrap(),
            4
        );
    }

    /// A replaced user catalog is freed: no cached result keeps it alive.
    #[test]
    fn a_replaced_user_catalog_is_freed() {
        let e = Engine::new();
        let csv = include_str!("../../data/seed1974.csv");
        e.load_user_catalog(csv, "first").unwrap();
        let first = Arc::downgrade(&e.user_catalog().unwrap());
        let s = doc(r#"{"catalog": "user", "fidelity": "seed1974"}"#);
        let a = e.analysis(&s).unwrap();
        assert_eq!(a.availability.sightings.len(), 104);
        drop(a);
        assert!(first.upgrade().is_some(), "in use while loaded");
        let second = "ra_deg,dec_deg,vmag\n10,20,3\n200,-30,2\n";
        e.load_user_catalog(second, "second").unwrap();
        assert!(first.upgrade().is_none(), "the replaced catalog is freed");
        assert_eq!(e.analysis(&s).unwrap().availability.catalog.name, "second");
        let second_weak = Arc::downgrade(&e.user_catalog().unwrap());
        e.clear_user_catalog();
        assert!(
            second_weak.upgrade().is_none(),
            "a cleared catalog is freed"
        );
        assert!(matches!(
            e.analysis(&s).unwrap_err(),
            EngineError::Pads(PadsError::NoUserCatalog)
        ));
    }

    #[test]
    fn engines_are_independent() {
        let (a, b) = (Engine::new(), Engine::new());
        a.load_user_catalog("ra_deg,dec_deg,vmag\n10,20,3\n", "mine")
            .unwrap();
        assert!(b.user_catalog_info().is_none());
        assert!(b.analysis(&doc(r#"{"catalog": "user"}"#)).is_err());
        assert!(a.analysis(&doc(r#"{"catalog": "user"}"#)).is_ok());
    }

    /// The engine's calibration: progress over the sightings, cached, a cancelled run is an
    /// [`EngineError::Cancelled`] and is not cached; the budget of the scenario then takes its
    /// calibration rows from that run (no second run of the filter), equal to the budget's own.
    #[test]
    fn calibration_progress_cache_and_budget_reuse() {
        use crate::calibration::run::run_counter;
        let text = r#"{"catalog": "seed1974", "filter": {"duration_s": 20000},
            "calibration": {"maneuvers": [{"start_s": 3000, "axis": "roll", "rate_deg_per_s": 0.5}]}}"#;
        let e = Engine::new();
        let s = doc(text);
        let a = e.analysis(&s).unwrap();
        let planned = a.schedule().updates_until(20000.0) as u32;
        let err = e
            .calibration(&s, 10, &mut |done, _| done < planned / 2)
            .unwrap_err();
        assert!(
            matches!(err, EngineError::Cancelled { done, total } if done >= planned / 2 && total == planned),
            "{err:?}"
        );
        let runs = run_counter::get();
        let mut calls = Vec::new();
        let r = e
            .calibration(&s, 10, &mut |d, t| {
                calls.push((d, t));
                true
            })
            .unwrap();
        assert_eq!(
            run_counter::get(),
            runs + 1,
            "the cancelled run was not cached"
        );
        assert_eq!(calls.first(), Some(&(0, planned)));
        assert_eq!(calls.last(), Some(&(planned, planned)));
        let again = e.calibration(&s, 10, &mut |_, _| panic!("cached")).unwrap();
        assert!(Rc::ptr_eq(&r, &again));
        // The budget uses that run's contributions: no run of the filter, the same budget.
        let b = a.budget().unwrap();
        assert_eq!(
            run_counter::get(),
            runs + 1,
            "the budget ran the filter again"
        );
        let own = super::super::budget(&a.resolved, &a.schedule()).unwrap();
        assert_eq!(run_counter::get(), runs + 2);
        assert_eq!(format!("{:?}", *b), format!("{own:?}"));
        // Without a calibration run first, the budget runs the filter itself.
        let other = Engine::new();
        let b2 = other.analysis(&s).unwrap().budget().unwrap();
        assert_eq!(run_counter::get(), runs + 3);
        assert_eq!(*b2, *b);
    }

    #[test]
    fn sweep_arguments_and_cancel() {
        let e = Engine::new();
        let s = doc(r#"{"fidelity": "seed1974"}"#);
        let err = e.sweep(&s, 0.5, &mut |_, _| true).unwrap_err();
        assert!(matches!(err, EngineError::Argument(ref f) if f.field == "days"));
        let err = e.sweep(&s, 20.0, &mut |done, _| done < 5).unwrap_err();
        assert_eq!(err, EngineError::Cancelled { done: 5, total: 20 });
        let r = e.sweep(&s, 3.0, &mut |_, _| true).unwrap();
        let again = e.sweep(&s, 3.0, &mut |_, _| panic!("cached")).unwrap();
        assert!(Rc::ptr_eq(&r, &again));
    }

    /// The Monte-Carlo reports every run (0, 1, …, runs of runs), a false return cancels with how
    /// far it got (not cached), and the result is the plain run's.
    #[test]
    fn montecarlo_progress_per_run_and_cancel() {
        let e = Engine::new();
        let s = doc(r#"{"fidelity": "seed1974", "filter": {"duration_s": 3000}}"#);
        let err = e
            .montecarlo_with_progress(&s, 12.0, 4.0, &mut |done, _| done < 5)
            .unwrap_err();
        assert_eq!(err, EngineError::Cancelled { done: 5, total: 12 });
        let mut calls = Vec::new();
        let r = e
            .montecarlo_with_progress(&s, 12.0, 4.0, &mut |d, t| {
                calls.push((d, t));
                true
            })
            .unwrap();
        assert_eq!(calls, (0..=12).map(|k| (k, 12)).collect::<Vec<_>>());
        let again = e.montecarlo(&s, 12.0, 4.0).unwrap();
        assert!(Rc::ptr_eq(&r, &again), "the completed run is cached");
        let plain = Engine::new().montecarlo(&s, 12.0, 4.0).unwrap();
        assert_eq!(*r, *plain);
    }
}
