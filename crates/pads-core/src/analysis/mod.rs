//! The composition layer: the analyses of a resolved scenario.
//!
//! The analyses ([`crate::availability`], [`crate::sweep`], [`crate::covariance`],
//! [`crate::montecarlo`], [`crate::calibration`], [`crate::budget`]) take plain configurations
//! and know nothing of the scenario document; [`crate::scenario`] turns a document into those
//! configurations ([`ResolvedScenario::covariance_config`], …). This module runs them for a
//! [`ResolvedScenario`]: it builds the star schedule of the scenario's tracker kind (or its
//! user list), feeds each analysis its configuration, and maps the analyses' errors, which name
//! their own quantities (`duration_s`), to the document's paths (`filter.duration_s`).
//!
//! - [`compare`]: the three tracker kinds on one scenario.
//! - [`report1974`]: the report's printed cases recomputed.
//! - [`simulation`]: the nonlinear truth + EKF simulation of a scenario against its covariance.
//! - [`table_trade`]: report Table 3-1 style trade tables of availability.
//! - [`mounting`]: the mounting map and head placement of a scenario.
//! - [`trade`]: trade studies over 1–3 inputs (every metric of every design point, the work
//!   points share done once, natively on every core); [`diff`]: two designs figure by figure.
//! - [`Engine`]: a stateful engine (prepared catalogs, a user catalog, a result cache) for
//!   interactive callers — the page's `Pads` class.

pub mod compare;
pub mod diff;
mod engine;
pub mod mounting;
pub mod report1974;
pub mod simulation;
pub mod table_trade;
pub mod trade;

pub use engine::{
    Analysis, CACHE_ENTRIES, Engine, EngineError, FidelitySummary, MAX_USER_CATALOG_BYTES,
    MAX_USER_CATALOG_NAME_CHARS, MonteCarloSize, ResultCache,
};

use crate::availability::{self, AvailabilityResult};
use crate::budget::{self, BudgetResult, BudgetSources};
use crate::calibration::{self, CalibrationConfig, CalibrationOptions, CalibrationResult};
use crate::catalog::{Catalog, CatalogName, PreparedCatalog};
use crate::covariance::{self, CovarianceResult, RunOptions, Schedule};
use crate::error::{PadsError, ScenarioError, ValidationErrors};
use crate::fidelity::Fidelity;
use crate::montecarlo::{self, MonteCarloConfig, MonteCarloResult};
use crate::scenario::{OrbitPreset, ResolvedScenario, Scenario};
use crate::sweep::{self, Cancelled, SweepResult};
use crate::tracker::kinds::TrackerKind;
use crate::tracker::{fixed_head, two_axis};
use std::sync::Arc;

/// The document path of an analysis quantity named in an analysis error (its own name when the
/// document uses the same one).
fn document_path(field: &str) -> String {
    match field {
        "duration_s" => "filter.duration_s".into(),
        "settle_s" => "filter.settle_s".into(),
        other => other.into(),
    }
}

/// An analysis error with its fields named by their document paths.
pub fn in_document(e: PadsError) -> PadsError {
    match e {
        PadsError::Validation(ValidationErrors(errors)) => PadsError::Validation(ValidationErrors(
            errors
                .into_iter()
                .map(|e| ScenarioError {
                    field: document_path(&e.field),
                    ..e
                })
                .collect(),
        )),
        other => other,
    }
}

/// The scenario in the given fidelity: its catalog and (for the GEO presets) orbit constants
/// switched to that fidelity's own; a user catalog is kept. (The 1974-vs-corrected comparison:
/// the report's numbers come from its own list and orbit constants, not from the arithmetic
/// alone.)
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

/// The availability of a scenario's tracker kind over one orbit, as `pads availability`
/// prints it: the single gimbal's sightings and gaps, each fixed head's availability and
/// outages, or the two-axis tracker's candidate stars at each update time.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum KindAvailability {
    /// `"tracker": {"kind": "single_gimbal"}` (the default).
    SingleGimbal(Box<AvailabilityResult>),
    /// `"fixed_head"`.
    FixedHead(Box<fixed_head::FixedHeadAvailability>),
    /// `"two_axis"`: the update slots.
    TwoAxis(Vec<two_axis::UpdateSlot>),
}

/// The availability of `scenario`'s tracker kind ([`KindAvailability`]) over `prepared`.
pub fn kind_availability(
    scenario: &ResolvedScenario,
    prepared: &PreparedCatalog,
) -> KindAvailability {
    let k = &scenario.tracker_kinds;
    let sun = scenario.sun_direction();
    let epoch = scenario.epoch.as_ref();
    match k.kind {
        TrackerKind::SingleGimbal => KindAvailability::SingleGimbal(Box::new(
            availability::compute(&scenario.availability_input(), prepared),
        )),
        TrackerKind::FixedHead => KindAvailability::FixedHead(Box::new(fixed_head::availability(
            &scenario.orbit,
            &k.heads,
            &sun,
            epoch,
            prepared,
        ))),
        TrackerKind::TwoAxis => KindAvailability::TwoAxis(two_axis::update_slots(
            &scenario.orbit,
            &k.two_axis,
            &sun,
            epoch,
            prepared,
        )),
    }
}

/// The availability schedule of tracker `kind` on `scenario` (ignoring any user list), with the
/// catalog prepared for the scenario's epoch and the single gimbal's availability when already
/// computed: the single gimbal's sightings with its tracking passes, the two-axis tracker's
/// choices, or the fixed heads' attitude outputs.
///
/// Without an epoch (the report's fixed `sun_longitude_deg`), or for a run no longer than one
/// rebuild interval, it is one orbit, repeated. With an epoch the sky moves during a run (the
/// sun by about 1° a day, the moon by 13°): every `sky_update_orbits` orbits the schedule is
/// rebuilt from the date of that orbit's ascending node (sun, moon, exclusions; the catalog's
/// frame stays the run's), so exclusions open and close over a multi-day run, and the result
/// is one run-long list ([`moving_sky_schedule`]).
pub fn kind_schedule(
    scenario: &ResolvedScenario,
    kind: TrackerKind,
    prepared: &PreparedCatalog,
    single_gimbal: Option<&AvailabilityResult>,
) -> Schedule {
    let first = orbit_schedule(scenario, kind, prepared, single_gimbal);
    match moving_sky_orbits(scenario) {
        Some(n) => moving_sky_schedule(scenario, kind, prepared, first, n),
        None => first,
    }
}

/// Orbits between schedule rebuilds when the sky moves during `scenario`'s run (an epoch,
/// `sky_update_orbits` > 0 and a run longer than that many orbits).
pub fn moving_sky_orbits(scenario: &ResolvedScenario) -> Option<u32> {
    let n = scenario.sky_update_orbits;
    (scenario.epoch.is_some()
        && n > 0
        && scenario.filter.duration_s > f64::from(n) * scenario.orbit.period_s())
    .then_some(n)
}

/// The run-long schedule of a moving sky: `first` (the schedule at the epoch) for the first
/// `orbits` orbits, then the schedule rebuilt at the ascending node of every `orbits`-th orbit
/// from its date, each repeated until the next rebuild; sightings up to the end of the run,
/// as one period that does not repeat within it. Building stops past the covariance's update
/// bound (the run is then refused by its size check).
pub fn moving_sky_schedule(
    scenario: &ResolvedScenario,
    kind: TrackerKind,
    prepared: &PreparedCatalog,
    first: Schedule,
    orbits: u32,
) -> Schedule {
    let period = scenario.orbit.period_s();
    let duration = scenario.filter.duration_s;
    let epoch = scenario.epoch;
    let mut sightings = Vec::new();
    let mut segment = 0u32;
    'run: loop {
        let first_orbit = segment * orbits;
        let t0 = f64::from(first_orbit) * period;
        if t0 > duration {
            break;
        }
        let rebuilt;
        let orbit_schedule_ref = if segment == 0 {
            &first
        } else {
            let mut shifted = scenario.clone();
            shifted.epoch = epoch.map(|e| e.plus_seconds(t0));
            rebuilt = orbit_schedule(&shifted, kind, prepared, None);
            &rebuilt
        };
        for j in 0..orbits {
            let start = t0 + f64::from(j) * period;
            for s in &orbit_schedule_ref.sightings {
                let t = start + s.t_s;
                if t > duration {
                    break 'run;
                }
                if sightings.len() > covariance::MAX_TOTAL_UPDATES {
                    break 'run;
                }
                sightings.push(covariance::ScheduledSighting {
                    t_s: t,
                    ..s.clone()
                });
            }
        }
        segment += 1;
    }
    Schedule {
        period_s: duration + 1.0,
        sightings,
        source: first.source,
    }
}

/// One orbit of tracker `kind`'s schedule on `scenario` at its epoch.
fn orbit_schedule(
    scenario: &ResolvedScenario,
    kind: TrackerKind,
    prepared: &PreparedCatalog,
    single_gimbal: Option<&AvailabilityResult>,
) -> Schedule {
    let kinds = &scenario.tracker_kinds;
    match kind {
        TrackerKind::SingleGimbal => {
            let computed;
            let result = match single_gimbal {
                Some(r) => r,
                None => {
                    computed = availability::compute(&scenario.availability_input(), prepared);
                    &computed
                }
            };
            Schedule::from_availability(result).with_passes(
                result,
                &kinds.passes,
                scenario.orbit.rate_rad_s(),
            )
        }
        TrackerKind::TwoAxis => {
            let slots = two_axis::update_slots(
                &scenario.orbit,
                &kinds.two_axis,
                &scenario.sun_direction(),
                scenario.epoch.as_ref(),
                prepared,
            );
            Schedule::from_two_axis_slots(
                &scenario.orbit,
                kinds.two_axis.selection,
                &scenario.covariance_config(),
                &slots,
                prepared,
            )
        }
        TrackerKind::FixedHead => {
            let a = fixed_head::availability(
                &scenario.orbit,
                &kinds.heads,
                &scenario.sun_direction(),
                scenario.epoch.as_ref(),
                prepared,
            );
            Schedule::from_fixed_heads(&a)
        }
    }
}

/// What the star schedule of `scenario` ([`schedule_prepared`]) depends on, as a resolved
/// scenario with every other field set to a fixed value: two scenarios with equal inputs have
/// the same schedule (and the same prepared catalog and single-gimbal availability). Kept in
/// step with [`kind_schedule`]: the gyro, the filter, the tracker noise and encoder, the
/// fidelity, the budget and the calibration section matter only to the two-axis tracker's
/// `best_conditioned` choice (through the covariance configuration); a user list makes the
/// rest irrelevant.
pub fn schedule_inputs(scenario: &ResolvedScenario) -> ResolvedScenario {
    let mut k = scenario.clone();
    k.name = None;
    k.budget = crate::budget::BudgetConfig {
        goal_arcsec: 0.0,
        rows: vec![],
    };
    k.calibration = None;
    if let Some(user) = &scenario.schedule {
        // Nothing but the list matters; a fixed scenario around it.
        let mut fixed = Scenario::default()
            .resolve()
            .expect("the default scenario is valid (tested)");
        fixed.name = None;
        fixed.budget = k.budget;
        fixed.schedule = Some(user.clone());
        return fixed;
    }
    let kinds = &mut k.tracker_kinds;
    let best_conditioned = kinds.kind == TrackerKind::TwoAxis
        && kinds.two_axis.selection == two_axis::SelectionPolicy::BestConditioned;
    let reference = Scenario::default()
        .resolve()
        .expect("the default scenario is valid (tested)");
    match kinds.kind {
        TrackerKind::SingleGimbal => {
            kinds.two_axis = reference.tracker_kinds.two_axis.clone();
            kinds.heads = vec![];
        }
        TrackerKind::TwoAxis => {
            kinds.passes = reference.tracker_kinds.passes;
            kinds.heads = vec![];
        }
        TrackerKind::FixedHead => {
            kinds.passes = reference.tracker_kinds.passes;
            kinds.two_axis = reference.tracker_kinds.two_axis.clone();
        }
    }
    if !best_conditioned {
        k.gyro = reference.gyro;
        k.filter = reference.filter;
        k.fidelity = reference.fidelity;
        k.tracker.noise_cross_scan_arcsec = reference.tracker.noise_cross_scan_arcsec;
        k.tracker.noise_along_scan_arcsec = reference.tracker.noise_along_scan_arcsec;
        k.tracker.encoder = None;
    }
    k
}

/// The scenario's schedule: its user list, or the availability of its tracker kind with
/// `prepared` (the catalog prepared for its epoch; `single_gimbal` its availability, if known).
pub fn schedule_prepared(
    scenario: &ResolvedScenario,
    prepared: &PreparedCatalog,
    single_gimbal: Option<&AvailabilityResult>,
) -> Schedule {
    match &scenario.schedule {
        Some(user) => Schedule::from_user(user),
        None => kind_schedule(
            scenario,
            scenario.tracker_kinds.kind,
            prepared,
            single_gimbal,
        ),
    }
}

/// The scenario's schedule with `catalog` (prepared here when the schedule needs stars).
pub fn schedule(scenario: &ResolvedScenario, catalog: &Arc<Catalog>) -> Schedule {
    match &scenario.schedule {
        Some(user) => Schedule::from_user(user),
        None => {
            let prepared = scenario.prepare_catalog(catalog);
            kind_schedule(scenario, scenario.tracker_kinds.kind, &prepared, None)
        }
    }
}

/// The scenario's schedule, its catalog looked up by name (`user`: a loaded user catalog).
/// Only availability schedules need a catalog.
pub fn schedule_by_name(
    scenario: &ResolvedScenario,
    user: Option<&Arc<Catalog>>,
) -> Result<Schedule, PadsError> {
    match &scenario.schedule {
        Some(s) => Ok(Schedule::from_user(s)),
        None => Ok(schedule(
            scenario,
            &Catalog::by_name(scenario.catalog, user)?,
        )),
    }
}

/// The covariance run of `scenario` over `schedule`.
pub fn covariance(
    scenario: &ResolvedScenario,
    schedule: &Schedule,
    options: &RunOptions,
) -> Result<CovarianceResult, PadsError> {
    covariance::run_with(&scenario.covariance_config(), schedule, options).map_err(in_document)
}

/// The covariance run of `scenario` over `schedule` with its replay trace (for
/// [`budget_from_trace`]); the run is exactly [`covariance()`]'s.
pub fn covariance_traced(
    scenario: &ResolvedScenario,
    schedule: &Schedule,
    options: &RunOptions,
) -> Result<(CovarianceResult, covariance::RunTrace), PadsError> {
    covariance::run_traced(&scenario.covariance_config(), schedule, options).map_err(in_document)
}

/// The error budget of `scenario` over `schedule` with its covariance rows split from `trace`,
/// the trace of the scenario's covariance run ([`covariance_traced`]) — exactly [`budget()`]'s
/// result, without running the filter again (a 1974-fidelity run's trace cannot be replayed:
/// the budget then runs its own corrected filter, as [`budget()`] does).
pub fn budget_from_trace(
    scenario: &ResolvedScenario,
    schedule: &Schedule,
    trace: &covariance::RunTrace,
) -> Result<BudgetResult, PadsError> {
    let config = scenario.covariance_config();
    budget::compute_with_trace(
        &budget_sources(scenario, &config),
        &scenario.budget,
        schedule,
        trace,
    )
    .map_err(in_document)
}

/// The covariance run of `scenario` over `schedule` and its error budget, from one run of the
/// filter: the budget's source split replays that run's trace. Both are exactly what
/// [`covariance()`] and [`budget()`] give.
pub fn covariance_and_budget(
    scenario: &ResolvedScenario,
    schedule: &Schedule,
    options: &RunOptions,
) -> Result<(CovarianceResult, BudgetResult), PadsError> {
    let (cov, trace) = covariance_traced(scenario, schedule, options)?;
    let b = budget_from_trace(scenario, schedule, &trace)?;
    Ok((cov, b))
}

/// The budget sources of `scenario`: its covariance configuration, its calibration section and
/// its encoder.
pub(crate) fn budget_sources<'a>(
    scenario: &'a ResolvedScenario,
    covariance: &'a covariance::CovarianceConfig,
) -> BudgetSources<'a> {
    BudgetSources {
        covariance,
        calibration: scenario.calibration.as_ref(),
        encoder: scenario.tracker.encoder,
    }
}

/// The error budget of `scenario` (its `budget` section or the default) over `schedule`.
pub fn budget(scenario: &ResolvedScenario, schedule: &Schedule) -> Result<BudgetResult, PadsError> {
    let config = scenario.covariance_config();
    budget::compute(
        &budget_sources(scenario, &config),
        &scenario.budget,
        schedule,
    )
    .map_err(in_document)
}

/// The Monte-Carlo check of the covariance run of `scenario` over `schedule`.
pub fn montecarlo(
    scenario: &ResolvedScenario,
    schedule: &Schedule,
    config: &MonteCarloConfig,
) -> Result<MonteCarloResult, PadsError> {
    montecarlo_with_progress(scenario, schedule, config, &mut |_, _| true)
}

/// [`montecarlo()`] with `progress(runs done, runs)` called before the first run and after each;
/// returning false cancels ([`PadsError::Cancelled`]). The result is [`montecarlo()`]'s.
pub fn montecarlo_with_progress(
    scenario: &ResolvedScenario,
    schedule: &Schedule,
    config: &MonteCarloConfig,
    progress: &mut dyn FnMut(u32, u32) -> bool,
) -> Result<MonteCarloResult, PadsError> {
    // Runs ≤ montecarlo::RUNS' maximum: they fit in u32.
    montecarlo::run_with_progress(&scenario.covariance_config(), schedule, config, |d, t| {
        progress(d as u32, t as u32)
    })
    .map_err(in_document)
}

/// The calibration analysis of `scenario` with `config` (its `calibration` section, or the
/// default one) over `schedule`.
pub fn calibration(
    scenario: &ResolvedScenario,
    config: &CalibrationConfig,
    schedule: &Schedule,
    options: &CalibrationOptions,
) -> Result<CalibrationResult, PadsError> {
    calibration_with_progress(scenario, config, schedule, options, &mut |_, _| true)
}

/// [`calibration()`] with `progress(done, planned)` over the sightings of the run
/// ([`calibration::run_with_progress`]); returning false cancels ([`PadsError::Cancelled`]).
pub fn calibration_with_progress(
    scenario: &ResolvedScenario,
    config: &CalibrationConfig,
    schedule: &Schedule,
    options: &CalibrationOptions,
    progress: &mut dyn FnMut(u32, u32) -> bool,
) -> Result<CalibrationResult, PadsError> {
    calibration::run_with_progress(
        &scenario.covariance_config(),
        config,
        schedule,
        options,
        progress,
    )
    .map_err(in_document)
}

/// The error budget of `scenario`, which has a `calibration` section, with `contributions`:
/// those of a run of that section's filter over the budget's schedule with the default options
/// (the contributions of a [`calibration()`] result). The same as [`budget()`] over that
/// schedule, bit for bit, without running the filter again.
pub fn budget_from_calibration(
    scenario: &ResolvedScenario,
    contributions: &calibration::CalibrationContributions,
) -> BudgetResult {
    let config = scenario.covariance_config();
    budget::compute_with_calibration(
        &budget_sources(scenario, &config),
        &scenario.budget,
        contributions,
    )
}

/// A season sweep of `days` days from the scenario's epoch or sun longitude, with `prepared`;
/// `progress(done, total)` after each day, `false` cancels.
pub fn season_sweep(
    scenario: &ResolvedScenario,
    prepared: &PreparedCatalog,
    days: u32,
    progress: &mut dyn FnMut(u32, u32) -> bool,
) -> Result<SweepResult, Cancelled> {
    sweep::season_sweep_with_progress(&scenario.sweep_input(), prepared, days, progress)
}
