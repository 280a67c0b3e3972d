//! `pads._pads`: the extension module of the Python package `pads`.
//!
//! Every function takes the scenario (or trade definition) as JSON text and returns its result
//! as JSON text, the same document the `pads` command prints for the same input (the Python
//! layer, `python/pads/__init__.py`, converts dicts to JSON and the results' number lists to
//! numpy arrays). The analyses run with the GIL released ([`Python::detach`]), so Python
//! threads run analyses in parallel. Bad input raises [`InputError`] whose single argument is
//! the JSON of a [`PointError`] (`kind`, `field`, `value`, `allowed`, `reason`, `errors`) with
//! the `message` added; the Python layer turns it into `pads.PadsError`.

use pads_core::analysis::trade::{PointError, TradeRange};
use pads_core::analysis::{self, Engine, EngineError, simulation};
use pads_core::catalog::Catalog;
use pads_core::covariance::RunOptions;
use pads_core::error::{PadsError, ScenarioError};
use pads_core::scenario::trade::TradeDefinition;
use pads_core::scenario::{ResolvedScenario, Scenario};
use pads_core::simulation::SimulationConfig;
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use serde::Serialize;
use std::sync::Arc;

create_exception!(
    _pads,
    InputError,
    PyValueError,
    "Invalid input: the argument is the JSON of the error (kind, field, value, allowed, reason, errors, message)."
);

/// What a call can fail with: bad input, or a result that cannot be written as JSON.
enum Failure {
    Input(PadsError),
    Internal(String),
}

impl From<PadsError> for Failure {
    fn from(e: PadsError) -> Self {
        Self::Input(e)
    }
}

impl From<EngineError> for Failure {
    fn from(e: EngineError) -> Self {
        match e {
            EngineError::Pads(p) => Self::Input(p),
            EngineError::Argument(a) => Self::Input(a.into()),
            EngineError::Cancelled { .. } => Self::Input(PadsError::Cancelled),
        }
    }
}

impl From<Failure> for PyErr {
    fn from(f: Failure) -> Self {
        match f {
            Failure::Input(e) => {
                let message = e.to_string();
                let mut doc = serde_json::to_value(PointError::from(e)).unwrap_or_default();
                doc["message"] = serde_json::Value::String(message.clone());
                InputError::new_err(serde_json::to_string(&doc).unwrap_or(message))
            }
            Failure::Internal(msg) => pyo3::exceptions::PyRuntimeError::new_err(msg),
        }
    }
}

type Outcome = Result<String, Failure>;

fn to_json<T: Serialize>(value: &T) -> Outcome {
    serde_json::to_string(value)
        .map_err(|e| Failure::Internal(format!("cannot serialise the result: {e}")))
}

/// Parses a scenario document as `pads` reads one (empty text: the default scenario).
fn parse(text: &str) -> Result<Scenario, PadsError> {
    if text.trim().is_empty() {
        return Ok(Scenario::default());
    }
    Ok(Scenario::from_json(text)?)
}

fn resolve(text: &str) -> Result<ResolvedScenario, PadsError> {
    Ok(parse(text)?.resolve()?)
}

/// The user catalog from CSV text (`--catalog-csv` of the CLI).
fn user_catalog(csv: Option<&str>) -> Result<Option<Arc<Catalog>>, PadsError> {
    csv.map(|text| Catalog::from_csv(text, "user").map_err(PadsError::from))
        .transpose()
}

/// `pads availability`: the availability of the scenario's tracker kind over one orbit.
#[pyfunction]
#[pyo3(signature = (scenario, catalog_csv=None))]
fn availability(py: Python<'_>, scenario: &str, catalog_csv: Option<&str>) -> PyResult<String> {
    Ok(py.detach(|| -> Outcome {
        let r = resolve(scenario)?;
        let user = user_catalog(catalog_csv)?;
        let catalog = Catalog::by_name(r.catalog, user.as_ref())?;
        to_json(&analysis::kind_availability(
            &r,
            &catalog.prepare(r.epoch.as_ref()),
        ))
    })?)
}

/// `pads covariance --dense-points N`: the covariance run over the scenario's duration.
#[pyfunction]
#[pyo3(signature = (scenario, dense_points, catalog_csv=None))]
fn covariance(
    py: Python<'_>,
    scenario: &str,
    dense_points: usize,
    catalog_csv: Option<&str>,
) -> PyResult<String> {
    Ok(py.detach(|| -> Outcome {
        let r = resolve(scenario)?;
        let user = user_catalog(catalog_csv)?;
        let schedule = analysis::schedule_by_name(&r, user.as_ref())?;
        let options = RunOptions {
            dense_points,
            ..RunOptions::default()
        };
        to_json(&analysis::covariance(&r, &schedule, &options)?)
    })?)
}

/// `pads budget`: the attitude error budget with pass/fail against the goal.
#[pyfunction]
#[pyo3(signature = (scenario, catalog_csv=None))]
fn budget(py: Python<'_>, scenario: &str, catalog_csv: Option<&str>) -> PyResult<String> {
    Ok(py.detach(|| -> Outcome {
        let r = resolve(scenario)?;
        let user = user_catalog(catalog_csv)?;
        let schedule = analysis::schedule_by_name(&r, user.as_ref())?;
        to_json(&analysis::budget(&r, &schedule)?)
    })?)
}

/// `pads compare --dense-points N`: the three tracker kinds on the scenario.
#[pyfunction]
#[pyo3(signature = (scenario, dense_points, catalog_csv=None))]
fn compare(
    py: Python<'_>,
    scenario: &str,
    dense_points: usize,
    catalog_csv: Option<&str>,
) -> PyResult<String> {
    Ok(py.detach(|| -> Outcome {
        let r = resolve(scenario)?;
        let user = user_catalog(catalog_csv)?;
        let catalog = Catalog::by_name(r.catalog, user.as_ref())?;
        to_json(&analysis::compare::compare(&r, &catalog, dense_points)?)
    })?)
}

/// `pads simulate --runs --seed --gyro-rate-hz`: nonlinear truth + EKF runs against the
/// covariance analysis.
#[pyfunction]
#[pyo3(signature = (scenario, runs, seed, gyro_rate_hz, catalog_csv=None))]
fn simulate(
    py: Python<'_>,
    scenario: &str,
    runs: usize,
    seed: u64,
    gyro_rate_hz: f64,
    catalog_csv: Option<&str>,
) -> PyResult<String> {
    Ok(py.detach(|| -> Outcome {
        let r = resolve(scenario)?;
        let user = user_catalog(catalog_csv)?;
        let config = SimulationConfig {
            runs,
            seed,
            gyro_rate_hz,
        };
        to_json(&simulation::simulate(
            &r,
            user.as_ref(),
            &config,
            |_, _| true,
        )?)
    })?)
}

/// A study's result: `pads trade`'s JSON without its timing.
#[derive(Serialize)]
struct TradeOutput<'a> {
    axes: Vec<pads_core::analysis::trade::ResultAxis<'a>>,
    metrics: Vec<&'static str>,
    shape: &'a [usize],
    points: &'a [pads_core::analysis::trade::TradePoint],
}

/// `pads trade --definition FILE --range START:COUNT`: points `range` (JSON `{"start",
/// "count"}` or `{"points": [...]}`; absent: every point) of the trade study `definition`
/// (JSON `{"scenario", "vary": [{"path", "values"}], "metrics"}`), serially on this thread.
#[pyfunction]
#[pyo3(signature = (definition, range=None, catalog_csv=None))]
fn trade(
    py: Python<'_>,
    definition: &str,
    range: Option<&str>,
    catalog_csv: Option<&str>,
) -> PyResult<String> {
    Ok(py.detach(|| -> Outcome {
        let definition = TradeDefinition::from_json(definition).map_err(PadsError::from)?;
        let engine = Engine::new();
        if let Some(csv) = catalog_csv {
            engine.load_user_catalog(csv, "user")?;
        }
        let plan = engine.trade_plan(&definition)?;
        let range = match range {
            None => TradeRange::Span {
                start: 0,
                count: plan.points,
            },
            Some(text) => serde_json::from_str(text).map_err(|_| {
                PadsError::from(ScenarioError::new(
                    "range",
                    text.chars().take(60).collect::<String>(),
                    "{\"start\": n, \"count\": n} or {\"points\": [i, …]}",
                    "not a range of points",
                ))
            })?,
        };
        let chunk = engine.trade(&definition, &range, &mut |_, _| true)?;
        to_json(&TradeOutput {
            axes: plan.result_axes(),
            metrics: plan.metric_names(),
            shape: &plan.shape,
            points: &chunk.points,
        })
    })?)
}

/// `pads trade --fields`: every input a study may vary, with the scenario's current value.
#[pyfunction]
fn trade_fields(py: Python<'_>, scenario: &str) -> PyResult<String> {
    Ok(py.detach(|| -> Outcome { to_json(&Engine::new().trade_fields(&parse(scenario)?)) })?)
}

/// The package version (the workspace's).
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// The extension module.
#[pymodule]
fn _pads(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("InputError", m.py().get_type::<InputError>())?;
    m.add_function(wrap_pyfunction!(availability, m)?)?;
    m.add_function(wrap_pyfunction!(covariance, m)?)?;
    m.add_function(wrap_pyfunction!(budget, m)?)?;
    m.add_function(wrap_pyfunction!(compare, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(trade, m)?)?;
    m.add_function(wrap_pyfunction!(trade_fields, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    Ok(())
}
