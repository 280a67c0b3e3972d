//! # pads-web
//!
//! The WebAssembly API of pads: the page's engine and the embedding surface for other web tools.
//! Every function takes JSON-compatible JS values (a scenario object, or its JSON text) and
//! returns plain JS objects (serde-wasm-bindgen, maps as objects) or SVG strings. Failures are
//! thrown as JS `Error`s whose `kind`, `field`, `value`, `allowed` and `reason` properties (and
//! `errors`, every field error) come from the core's validation — never a wasm trap.
//!
//! Exported names are camelCase for JavaScript (`js_name`); the Rust functions keep snake_case.
//! The work is done in [`api`] (plain Rust, tested natively); this file only converts values.
//! TypeScript declarations of the shapes: `src/pads.d.ts`, emitted into `pads_web.d.ts`.

pub mod api;
pub mod encoder_api;
pub mod presets;

use api::{ApiError, Engine};
use serde::Serialize;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &str = include_str!("pads.d.ts");

thread_local! {
    static ENGINE: Engine = Engine::new();
    static ENCODER: encoder_api::EncoderEngine = encoder_api::EncoderEngine::new();
}

/// Installs the panic hook (once): a panic would be a bug, reported on the console with its
/// message rather than as a bare `unreachable` trap.
fn enter() {
    console_error_panic_hook::set_once();
}

/// Converts a result to JS: plain objects, `null` for `None`.
fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| js_error("internal", &format!("cannot convert the result: {e}"), &[]))
}

/// A JS `Error` with `kind` and the field errors as properties.
fn js_error(kind: &str, message: &str, fields: &[pads_core::error::ScenarioError]) -> JsValue {
    let err = js_sys::Error::new(message);
    err.set_name("PadsError");
    let set = |k: &str, v: JsValue| {
        // Setting a property on a fresh Error object cannot fail.
        let _ = js_sys::Reflect::set(&err, &JsValue::from_str(k), &v);
    };
    set("kind", JsValue::from_str(kind));
    if let Some(first) = fields.first() {
        set("field", JsValue::from_str(&first.field));
        set("value", JsValue::from_str(&first.value));
        set("allowed", JsValue::from_str(&first.allowed));
        set("reason", JsValue::from_str(&first.reason));
    }
    let all = js_sys::Array::new();
    for f in fields {
        if let Ok(v) = f.serialize(&serde_wasm_bindgen::Serializer::json_compatible()) {
            all.push(&v);
        }
    }
    set("errors", all.into());
    err.into()
}

impl From<ApiError> for JsValue {
    fn from(e: ApiError) -> Self {
        let err = js_error(e.kind(), &e.to_string(), &e.field_errors());
        // A user catalog's error: the line, column, value and what was expected there.
        if let ApiError::Pads(pads_core::error::PadsError::Catalog(c)) = &e {
            let set = |k: &str, v: JsValue| {
                let _ = js_sys::Reflect::set(&err, &JsValue::from_str(k), &v);
            };
            set("line", JsValue::from_f64(c.line as f64));
            set("column", JsValue::from_str(&c.column));
            set("value", JsValue::from_str(&c.value));
            set("expected", JsValue::from_str(&c.expected));
            set("reason", JsValue::from_str(&c.reason));
        }
        err
    }
}

/// Scenario JSON text of a JS value: a string is taken as JSON text, `undefined`/`null` as the
/// default scenario, anything else is serialised with `JSON.stringify`.
fn scenario_text(value: &JsValue) -> Result<String, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Ok(String::new());
    }
    if let Some(s) = value.as_string() {
        return Ok(s);
    }
    js_sys::JSON::stringify(value)
        .map(String::from)
        .map_err(|_| {
            js_error(
                "validation",
                "the scenario is not JSON-serialisable",
                &[pads_core::error::ScenarioError::new(
                    "(document)",
                    "",
                    "a JSON object",
                    "not JSON-serialisable",
                )],
            )
        })
}

/// The version of pads.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// The default scenario with every field written out (the report's baseline, corrected).
#[wasm_bindgen(js_name = defaultScenario, unchecked_return_type = "Scenario")]
pub fn default_scenario() -> Result<JsValue, JsValue> {
    enter();
    to_js(&api::default_scenario())
}

/// Validates a scenario: `{valid, errors, resolved}`; never throws for an invalid scenario.
#[wasm_bindgen(unchecked_return_type = "Validation")]
pub fn validate(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    to_js(&api::validate(&scenario_text(&scenario)?))
}

/// The validation rule of every numeric field (unit, bounds, default, allowed text).
#[wasm_bindgen(unchecked_return_type = "FieldRule[]")]
pub fn rules() -> Result<JsValue, JsValue> {
    enter();
    to_js(&api::rules())
}

/// Star availability over one orbit (sightings, gaps, rejections).
#[wasm_bindgen(unchecked_return_type = "AvailabilityResult")]
pub fn availability(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| {
        let a = e.analysis(&text)?;
        to_js(&a.availability)
    })
}

/// The scenario's availability in 1974 mode and in the corrected analysis.
#[wasm_bindgen(js_name = fidelityComparison, unchecked_return_type = "FidelitySummary[]")]
pub fn fidelity_comparison(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| to_js(&e.fidelity_comparison(&text)?))
}

/// Scenarios reproducing the report's cases (Table 3-1 rows, App. B.2 cases).
#[wasm_bindgen(unchecked_return_type = "Preset[]")]
pub fn presets() -> Result<JsValue, JsValue> {
    enter();
    to_js(&presets::presets())
}

/// Attitude and gyro-bias covariance over the run: per-sighting pre/post σ, the dense σ(t)
/// history, the performance measures and the final bias σ.
#[wasm_bindgen(unchecked_return_type = "CovarianceResult")]
pub fn covariance(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| to_js(&*e.analysis(&text)?.covariance()?))
}

/// The gyro presets (report fits and modern units) with their figures and sources.
#[wasm_bindgen(js_name = gyroPresets, unchecked_return_type = "GyroPresetInfo[]")]
pub fn gyro_presets() -> Result<JsValue, JsValue> {
    enter();
    to_js(&api::gyro_presets())
}

/// A season sweep: sighting count and largest gap for `days` days from the scenario's date or
/// sun longitude. `onProgress(done, total)`, if given, is called after each day; returning
/// `false` cancels (the call then throws an Error of kind "cancelled").
#[wasm_bindgen(unchecked_return_type = "SweepResult")]
pub fn sweep(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    days: f64,
    #[wasm_bindgen(js_name = onProgress, unchecked_param_type = "((done: number, total: number) => boolean | void) | undefined")]
    on_progress: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    let callback = on_progress.dyn_ref::<js_sys::Function>().cloned();
    let mut progress = |done: u32, total: u32| match &callback {
        // A callback that throws, or returns `false`, stops the sweep.
        Some(f) => f
            .call2(&JsValue::NULL, &done.into(), &total.into())
            .map(|v| v.as_bool() != Some(false))
            .unwrap_or(false),
        None => true,
    };
    ENGINE.with(|e| to_js(&*e.sweep(&text, days, &mut progress)?))
}

/// The attitude error budget (report Table 3-2) with pass/fail against the goal.
#[wasm_bindgen(unchecked_return_type = "BudgetResult")]
pub fn budget(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| to_js(&*e.analysis(&text)?.budget()?))
}

/// The sky map as SVG, `width` × `height` pixels.
#[wasm_bindgen(js_name = skyMapSvg)]
pub fn sky_map_svg(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    width: f64,
    height: f64,
) -> Result<String, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| Ok(e.sky_map_svg(&text, width, height)?))
}

/// Sightings along the orbit and the gap histogram (report Fig. 3-1) as SVG.
#[wasm_bindgen(js_name = gapChartSvg)]
pub fn gap_chart_svg(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    width: f64,
    height: f64,
) -> Result<String, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| Ok(e.gap_chart_svg(&text, width, height)?))
}

/// Attitude σ per axis and RSS over time with the update instants (report Fig. 3-5), and the
/// bias σ, as SVG.
#[wasm_bindgen(js_name = attitudeHistorySvg)]
pub fn attitude_history_svg(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    width: f64,
    height: f64,
) -> Result<String, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| Ok(e.attitude_history_svg(&text, width, height)?))
}

/// The gyro's σ_θ(t) and Allan deviation (report Fig. 3-3) as SVG.
#[wasm_bindgen(js_name = gyroCurveSvg)]
pub fn gyro_curve_svg(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    width: f64,
    height: f64,
) -> Result<String, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| Ok(e.gyro_curve_svg(&text, width, height)?))
}

/// A season sweep's count and largest gap per day as SVG (the sweep is computed if it is not the
/// last one `sweep()` returned).
#[wasm_bindgen(js_name = sweepChartSvg)]
pub fn sweep_chart_svg(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    days: f64,
    width: f64,
    height: f64,
) -> Result<String, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| Ok(e.sweep_chart_svg(&text, days, width, height)?))
}

/// The input limits the page applies to files before reading them: scenario bytes and JSON
/// nesting depth, user catalog bytes and rows.
#[wasm_bindgen(js_name = inputLimits, unchecked_return_type = "InputLimits")]
pub fn input_limits() -> Result<JsValue, JsValue> {
    enter();
    to_js(&api::input_limits())
}

/// Checks scenario JSON text against the size and nesting-depth limits before it is parsed;
/// throws an Error (kind "argument") naming the limit. Every API call applies the same check.
#[wasm_bindgen(js_name = checkScenarioText)]
pub fn check_scenario_text(text: &str) -> Result<(), JsValue> {
    enter();
    Ok(api::check_scenario_text(text)?)
}

/// Loads a user star catalog from CSV text (header line; columns `ra_deg`, `dec_deg`, one
/// magnitude column, optional `id`, `name`, proper motions…) as the catalog of scenarios with
/// `"catalog": "user"`. Returns its summary; a malformed cell throws an Error (kind "catalog")
/// with `line`, `column`, `value`, `expected` and `reason`.
#[wasm_bindgen(js_name = loadUserCatalog, unchecked_return_type = "CatalogInfo")]
pub fn load_user_catalog(csv_text: &str, name: &str) -> Result<JsValue, JsValue> {
    enter();
    ENGINE.with(|e| to_js(&e.load_user_catalog(csv_text, name)?))
}

/// Forgets the user catalog (scenarios with `"catalog": "user"` then throw "no_user_catalog").
#[wasm_bindgen(js_name = clearUserCatalog)]
pub fn clear_user_catalog() {
    enter();
    ENGINE.with(|e| e.clear_user_catalog());
}

/// The loaded user catalog's summary, or `null`.
#[wasm_bindgen(js_name = userCatalog, unchecked_return_type = "CatalogInfo | null")]
pub fn user_catalog() -> Result<JsValue, JsValue> {
    enter();
    ENGINE.with(|e| to_js(&e.user_catalog_info()))
}

/// A Monte-Carlo check of the scenario's covariance run: `runs` truth runs seeded by `seed`
/// (the same as `pads montecarlo --runs --seed`). `onProgress(done, total)`, if given, is called
/// with 0 before and `runs` after the runs (the core runs them in one call; the page cancels
/// a long one by terminating its worker).
#[wasm_bindgen(unchecked_return_type = "MonteCarloResult")]
pub fn montecarlo(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    runs: f64,
    seed: f64,
    #[wasm_bindgen(js_name = onProgress, unchecked_param_type = "((done: number, total: number) => boolean | void) | undefined")]
    on_progress: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    let callback = on_progress.dyn_ref::<js_sys::Function>().cloned();
    let report = |done: f64| -> Result<(), JsValue> {
        if let Some(f) = &callback {
            let go = f
                .call2(&JsValue::NULL, &done.into(), &runs.into())
                .map(|v| v.as_bool() != Some(false))
                .unwrap_or(false);
            if !go {
                return Err(ApiError::Cancelled {
                    done: done as u32,
                    total: runs as u32,
                }
                .into());
            }
        }
        Ok(())
    };
    ENGINE.with(|e| {
        // Validate first, so that a wrong argument is reported before any progress.
        e.montecarlo_size(&text)?;
        report(0.0)?;
        let r = e.montecarlo(&text, runs, seed)?;
        report(runs)?;
        to_js(&*r)
    })
}

/// Updates per run of the scenario's Monte-Carlo and the core's bounds on its size.
#[wasm_bindgen(js_name = montecarloSize, unchecked_return_type = "MonteCarloSize")]
pub fn montecarlo_size(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| to_js(&e.montecarlo_size(&text)?))
}

/// The Monte-Carlo chart as SVG: sample RMS against covariance σ per axis, and the NEES
/// against its 95 % interval (the Monte-Carlo is run if it is not the last one computed).
#[wasm_bindgen(js_name = montecarloChartSvg)]
pub fn montecarlo_chart_svg(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    runs: f64,
    seed: f64,
    width: f64,
    height: f64,
) -> Result<String, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| Ok(e.montecarlo_chart_svg(&text, runs, seed, width, height)?))
}

/// The single-axis gimbal, the two-axis gimbal and fixed heads on the scenario (as
/// `pads compare`): measurements per orbit, largest gap, mean σ, budget total per kind.
#[wasm_bindgen(js_name = compareTrackers, unchecked_return_type = "CompareResult")]
pub fn compare_trackers(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| to_js(&*e.compare_trackers(&text)?))
}

/// The tracker comparison's chart as SVG: mean σ per axis of each kind, the budget goal.
#[wasm_bindgen(js_name = compareChartSvg)]
pub fn compare_chart_svg(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    width: f64,
    height: f64,
) -> Result<String, JsValue> {
    enter();
    let text = scenario_text(&scenario)?;
    ENGINE.with(|e| Ok(e.compare_chart_svg(&text, width, height)?))
}

/// The gimbal encoder readout simulator (report §2.2): the five hardware configurations with
/// histograms and statistics, noise vs gate phase, the error-vs-angle curves and the report's
/// figures. `config` is an encoder document (`{}` or `undefined` = the defaults); the last
/// result is cached per document.
#[wasm_bindgen(unchecked_return_type = "EncoderResult")]
pub fn encoder(
    #[wasm_bindgen(unchecked_param_type = "EncoderDocument | string")] config: JsValue,
) -> Result<JsValue, JsValue> {
    enter();
    let text = scenario_text(&config)?;
    ENCODER.with(|e| to_js(&*e.result(&text)?))
}

/// The rule of every field of the encoder document.
#[wasm_bindgen(js_name = encoderRules, unchecked_return_type = "FieldRule[]")]
pub fn encoder_rules() -> Result<JsValue, JsValue> {
    enter();
    to_js(&encoder_api::encoder_rules())
}

/// The encoder's reading histograms of the five configurations (report Fig. 2-4) as SVG.
#[wasm_bindgen(js_name = encoderHistogramSvg)]
pub fn encoder_histogram_svg(
    #[wasm_bindgen(unchecked_param_type = "EncoderDocument | string")] config: JsValue,
    width: f64,
    height: f64,
) -> Result<String, JsValue> {
    enter();
    let text = scenario_text(&config)?;
    ENCODER.with(|e| Ok(e.histogram_svg(&text, width, height)?))
}

/// The encoder's coarse error vs gimbal angle (report Figs. 2-2, 2-3) as SVG.
#[wasm_bindgen(js_name = encoderErrorCurveSvg)]
pub fn encoder_error_curve_svg(
    #[wasm_bindgen(unchecked_param_type = "EncoderDocument | string")] config: JsValue,
    width: f64,
    height: f64,
) -> Result<String, JsValue> {
    enter();
    let text = scenario_text(&config)?;
    ENCODER.with(|e| Ok(e.error_curve_svg(&text, width, height)?))
}
