//! # pads-web
//!
//! The WebAssembly API of pads: the page's engine and the embedding surface for other web tools.
//!
//! The class [`Pads`] is the engine (`await init(); const pads = new Pads();`): it owns its
//! prepared catalogs, its user catalog and its result cache, so that several instances (one per
//! Web Worker) are independent. Its methods take JSON-compatible JS values (a scenario object,
//! or its JSON text) and return plain JS objects (serde-wasm-bindgen, maps as objects) or SVG
//! strings; stateless helpers (rules, presets, the default scenario, validation) are free
//! functions. Failures are thrown as JS `Error`s whose `kind`, `field`, `value`, `allowed` and
//! `reason` properties (and `errors`, every field error) come from the core's validation —
//! never a wasm trap.
//!
//! Exported names are camelCase for JavaScript (`js_name`); the Rust functions keep snake_case.
//! The work is done in [`api`] (plain Rust, tested natively); every export here is one call
//! through `call`, the one conversion path (panic hook, result to JS, error to a JS `Error`).
//! TypeScript declarations of the shapes: `src/pads.d.ts`, generated from the Rust types (ts-rs,
//! `src/dts.rs`), and of the thrown error, `src/pads-error.d.ts`; both are emitted into `pads_web.d.ts`.

pub mod api;
pub mod calibration;
pub mod charts;
pub mod guide;
pub mod mount;
pub mod presets;
pub mod simulation;

#[cfg(all(test, not(target_arch = "wasm32")))]
mod dts;

use api::ApiError;
use serde::Serialize;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

// The declarations of the shapes, generated from the Rust types (src/dts.rs), and of the thrown
// error (hand-written: it is not a Rust type).
#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &str = include_str!("pads.d.ts");
#[wasm_bindgen(typescript_custom_section)]
const TS_ERROR: &str = include_str!("pads-error.d.ts");

/// Converts a result to JS: plain objects, `null` for `None`.
fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| js_error("internal", &format!("cannot convert the result: {e}"), &[]))
}

/// The one conversion path of every export: installs the panic hook (once: a panic would be a
/// bug, reported on the console with its message rather than as a bare `unreachable` trap),
/// runs `f`, and converts its result to JS (an object, or a thrown `Error`).
fn call<T: Serialize + ?Sized, R: std::ops::Deref<Target = T>>(
    f: impl FnOnce() -> Result<R, JsValue>,
) -> Result<JsValue, JsValue> {
    console_error_panic_hook::set_once();
    to_js(&*f()?)
}

/// [`call`] for exports that return text (SVG) or nothing.
fn call_plain<T>(f: impl FnOnce() -> Result<T, ApiError>) -> Result<T, JsValue> {
    console_error_panic_hook::set_once();
    Ok(f()?)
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

/// A progress callback `onProgress(done, total)` as a Rust closure: a missing callback never
/// cancels; one that throws, or returns `false`, does.
fn progress_of(on_progress: &JsValue) -> impl FnMut(u32, u32) -> bool {
    let callback = on_progress.dyn_ref::<js_sys::Function>().cloned();
    move |done: u32, total: u32| match &callback {
        Some(f) => f
            .call2(&JsValue::NULL, &done.into(), &total.into())
            .map(|v| v.as_bool() != Some(false))
            .unwrap_or(false),
        None => true,
    }
}

// ---------- stateless helpers ----------

/// The version of pads.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// The default scenario with every field written out (the report's baseline, corrected).
#[wasm_bindgen(js_name = defaultScenario, unchecked_return_type = "Scenario")]
pub fn default_scenario() -> Result<JsValue, JsValue> {
    call(|| Ok(Box::new(api::default_scenario())))
}

/// Validates a scenario: `{valid, errors, resolved}`; never throws for an invalid scenario.
#[wasm_bindgen(unchecked_return_type = "Validation")]
pub fn validate(
    #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    call(|| Ok(Box::new(api::validate(&scenario_text(&scenario)?))))
}

/// The validation rule of every numeric field (unit, bounds, default, allowed text).
#[wasm_bindgen(unchecked_return_type = "RuleDoc[]")]
pub fn rules() -> Result<JsValue, JsValue> {
    call(|| Ok(Box::new(api::rules())))
}

/// Scenarios reproducing the report's cases (Table 3-1 rows, App. B.2 cases).
#[wasm_bindgen(unchecked_return_type = "Preset[]")]
pub fn presets() -> Result<JsValue, JsValue> {
    call(|| Ok(Box::new(presets::presets())))
}

/// The gyro presets (report fits and modern units) with their figures and sources.
#[wasm_bindgen(js_name = gyroPresets, unchecked_return_type = "GyroPresetInfo[]")]
pub fn gyro_presets() -> Result<JsValue, JsValue> {
    call(|| Ok(Box::new(api::gyro_presets())))
}

/// The input limits the page applies to files before reading them: scenario bytes and JSON
/// nesting depth, user catalog bytes and rows.
#[wasm_bindgen(js_name = inputLimits, unchecked_return_type = "InputLimits")]
pub fn input_limits() -> Result<JsValue, JsValue> {
    call(|| Ok(Box::new(api::input_limits())))
}

/// Checks scenario JSON text against the size and nesting-depth limits before it is parsed;
/// throws an Error (kind "argument") naming the limit. Every API call applies the same check.
#[wasm_bindgen(js_name = checkScenarioText)]
pub fn check_scenario_text(text: &str) -> Result<(), JsValue> {
    call_plain(|| api::check_scenario_text(text))
}

/// The rule of every field of the encoder document.
#[wasm_bindgen(js_name = encoderRules, unchecked_return_type = "RuleDoc[]")]
pub fn encoder_rules() -> Result<JsValue, JsValue> {
    call(|| Ok(Box::new(api::encoder_rules())))
}

// ---------- the engine ----------

/// The pads engine: `await init(); const pads = new Pads();`. Each instance owns its prepared
/// catalogs, user catalog and result cache (one per Web Worker).
#[wasm_bindgen]
#[derive(Default)]
pub struct Pads {
    inner: api::Pads,
}

#[wasm_bindgen]
impl Pads {
    /// A new engine.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Pads {
        console_error_panic_hook::set_once();
        Pads::default()
    }

    /// Star availability over one orbit (sightings, gaps, rejections).
    #[wasm_bindgen(unchecked_return_type = "AvailabilityResult")]
    pub fn availability(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            let a = self.inner.analysis(&scenario_text(&scenario)?)?;
            Ok(Box::new(a.availability.clone()))
        })
    }

    /// The availability of the scenario's tracker kind, as `pads availability` prints it: the
    /// single gimbal's sightings, each fixed head's availability and outages, or the two-axis
    /// tracker's candidate stars at each update time.
    #[wasm_bindgen(js_name = kindAvailability, unchecked_return_type = "KindAvailability")]
    pub fn kind_availability(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            Ok(Box::new(
                self.inner.kind_availability(&scenario_text(&scenario)?)?,
            ))
        })
    }

    /// The scenario's availability in 1974 mode and in the corrected analysis.
    #[wasm_bindgen(js_name = fidelityComparison, unchecked_return_type = "FidelitySummary[]")]
    pub fn fidelity_comparison(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            Ok(Box::new(
                self.inner.fidelity_comparison(&scenario_text(&scenario)?)?,
            ))
        })
    }

    /// Attitude and gyro-bias covariance over the run: per-sighting pre/post σ, the dense σ(t)
    /// history, the performance measures and the final bias σ.
    #[wasm_bindgen(unchecked_return_type = "CovarianceResult")]
    pub fn covariance(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| Ok(self.inner.covariance(&scenario_text(&scenario)?)?))
    }

    /// The attitude error budget (report Table 3-2) with pass/fail against the goal.
    #[wasm_bindgen(unchecked_return_type = "BudgetResult")]
    pub fn budget(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| Ok(self.inner.budget(&scenario_text(&scenario)?)?))
    }

    /// A season sweep: sighting count and largest gap for `days` days from the scenario's date
    /// or sun longitude. `onProgress(done, total)`, if given, is called after each day;
    /// returning `false` cancels (the call then throws an Error of kind "cancelled").
    #[wasm_bindgen(unchecked_return_type = "SweepResult")]
    pub fn sweep(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        days: f64,
        #[wasm_bindgen(js_name = onProgress, unchecked_param_type = "((done: number, total: number) => boolean | void) | undefined")]
        on_progress: JsValue,
    ) -> Result<JsValue, JsValue> {
        let mut progress = progress_of(&on_progress);
        call(|| {
            Ok(self
                .inner
                .sweep(&scenario_text(&scenario)?, days, &mut progress)?)
        })
    }

    /// A Monte-Carlo check of the scenario's covariance run: `runs` truth runs seeded by
    /// `seed` (the same as `pads montecarlo --runs --seed`). `onProgress(done, total)`, if
    /// given, is called with 0 before and `runs` after the runs.
    #[wasm_bindgen(unchecked_return_type = "MonteCarloResult")]
    pub fn montecarlo(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        runs: f64,
        seed: f64,
        #[wasm_bindgen(js_name = onProgress, unchecked_param_type = "((done: number, total: number) => boolean | void) | undefined")]
        on_progress: JsValue,
    ) -> Result<JsValue, JsValue> {
        let mut progress = progress_of(&on_progress);
        call(|| {
            let text = scenario_text(&scenario)?;
            Ok(self
                .inner
                .montecarlo_with_progress(&text, runs, seed, &mut progress)?)
        })
    }

    /// Updates per run of the scenario's Monte-Carlo and the core's bounds on its size.
    #[wasm_bindgen(js_name = montecarloSize, unchecked_return_type = "MonteCarloSize")]
    pub fn montecarlo_size(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            Ok(Box::new(
                self.inner.montecarlo_size(&scenario_text(&scenario)?)?,
            ))
        })
    }

    /// The single-axis gimbal, the two-axis gimbal and fixed heads on the scenario (as
    /// `pads compare`): measurements per orbit, largest gap, mean σ, budget total per kind.
    #[wasm_bindgen(js_name = compareTrackers, unchecked_return_type = "CompareResult")]
    pub fn compare_trackers(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| Ok(self.inner.compare_trackers(&scenario_text(&scenario)?)?))
    }

    /// Loads a user star catalog from CSV text (header line; columns `ra_deg`, `dec_deg`, one
    /// magnitude column, optional `id`, `name`, proper motions…) as the catalog of scenarios
    /// with `"catalog": "user"`, replacing (and freeing) the previous one. Returns its summary;
    /// a malformed cell throws an Error (kind "catalog") with `line`, `column`, `value`,
    /// `expected` and `reason`.
    #[wasm_bindgen(js_name = loadUserCatalog, unchecked_return_type = "CatalogInfo")]
    pub fn load_user_catalog(&self, csv_text: &str, name: &str) -> Result<JsValue, JsValue> {
        call(|| Ok(Box::new(self.inner.load_user_catalog(csv_text, name)?)))
    }

    /// Forgets the user catalog (scenarios with `"catalog": "user"` then throw
    /// "no_user_catalog").
    #[wasm_bindgen(js_name = clearUserCatalog)]
    pub fn clear_user_catalog(&self) {
        self.inner.clear_user_catalog();
    }

    /// The loaded user catalog's summary, or `null`.
    #[wasm_bindgen(js_name = userCatalog, unchecked_return_type = "CatalogInfo | null")]
    pub fn user_catalog(&self) -> Result<JsValue, JsValue> {
        call(|| Ok(Box::new(self.inner.user_catalog_info())))
    }

    /// The gimbal encoder readout simulator (report §2.2): the five hardware configurations
    /// with histograms and statistics, noise vs gate phase, the error-vs-angle curves and the
    /// report's figures. `config` is an encoder document (`{}` or `undefined` = the defaults).
    #[wasm_bindgen(unchecked_return_type = "EncoderResult")]
    pub fn encoder(
        &self,
        #[wasm_bindgen(unchecked_param_type = "EncoderInput | string")] config: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| Ok(self.inner.encoder(&scenario_text(&config)?)?))
    }

    /// The summary figures of a scenario — the trade metrics and the availability, covariance
    /// and budget summaries (as `pads batch` prints them) — from its cached analysis.
    #[wasm_bindgen(unchecked_return_type = "PointAnalysis")]
    pub fn summary(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| Ok(Box::new(self.inner.summary(&scenario_text(&scenario)?)?)))
    }

    /// Two designs figure by figure (as `pads diff`): `{rows: [{figure, label, unit, baseline,
    /// current, delta}]}` for every summary figure (the pinned baseline against the current
    /// design).
    #[wasm_bindgen(unchecked_return_type = "DiffResult")]
    pub fn diff(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] baseline: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] current: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            let (b, c) = (scenario_text(&baseline)?, scenario_text(&current)?);
            Ok(Box::new(self.inner.diff(&b, &c)?))
        })
    }

    /// Every input a trade study may vary — document path, label, unit, rule (allowed range),
    /// choices, a default range, whether the star schedule depends on it — with the scenario's
    /// current value of each.
    #[wasm_bindgen(js_name = tradeFields, unchecked_return_type = "TradeFieldInfo[]")]
    pub fn trade_fields(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string | undefined")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            Ok(Box::new(
                self.inner.trade_fields(&scenario_text(&scenario)?)?,
            ))
        })
    }

    /// Checks a trade definition and returns its plan: the axes with their values and the
    /// current design's, the number of points (grid order: row-major, the last input fastest)
    /// and the groups of points that share a star schedule (split a pool of workers along
    /// them). A definition error throws (kind "validation", field `vary[i].path`, …).
    #[wasm_bindgen(js_name = tradePlan, unchecked_return_type = "TradePlan")]
    pub fn trade_plan(
        &self,
        #[wasm_bindgen(unchecked_param_type = "TradeDefinition | string")] definition: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            Ok(Box::new(
                self.inner.trade_plan(&scenario_text(&definition)?)?,
            ))
        })
    }

    /// Points of a trade study: `range` = `{start, count}` (grid order) or `{points: [i, …]}`
    /// (a plan's group), each with its metrics or its error (field, value, allowed). A point's
    /// result is the same whichever engine computes it. `onProgress(done, total)` after each
    /// point; returning `false` cancels (the call then throws an Error of kind "cancelled").
    #[wasm_bindgen(unchecked_return_type = "TradeChunk")]
    pub fn trade(
        &self,
        #[wasm_bindgen(unchecked_param_type = "TradeDefinition | string")] definition: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TradeRange")] range: JsValue,
        #[wasm_bindgen(js_name = onProgress, unchecked_param_type = "((done: number, total: number) => boolean | void) | undefined")]
        on_progress: JsValue,
    ) -> Result<JsValue, JsValue> {
        let mut progress = progress_of(&on_progress);
        call(|| {
            let (d, r) = (scenario_text(&definition)?, scenario_text(&range)?);
            Ok(Box::new(self.inner.trade(&d, &r, &mut progress)?))
        })
    }

    /// The scenario document of point `index` of a trade study (to load it into the controls).
    #[wasm_bindgen(js_name = tradeScenario, unchecked_return_type = "Scenario")]
    pub fn trade_scenario(
        &self,
        #[wasm_bindgen(unchecked_param_type = "TradeDefinition | string")] definition: JsValue,
        index: f64,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            Ok(Box::new(
                self.inner
                    .trade_scenario(&scenario_text(&definition)?, index)?,
            ))
        })
    }

    /// The chart of a trade study's points (those computed so far: `points` as `trade()`
    /// returned them, merged) as SVG — the same as `pads chart trade`. `options` =
    /// `{metric, component?: "max" | "roll" | "pitch" | "yaw"}`.
    #[wasm_bindgen(js_name = tradeChartSvg)]
    pub fn trade_chart_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "TradeDefinition | string")] definition: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TradePoint[] | string")] points: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TradeChartOptions | string")] options: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let d = scenario_text(&definition)?;
        let p = scenario_text(&points)?;
        let o = scenario_text(&options)?;
        call_plain(|| self.inner.trade_chart_svg(&d, &p, &o, width, height))
    }

    /// The design point under the cursor at (`x`, `y`) pixels of the chart `tradeChartSvg`
    /// draws from the same arguments: `{panel, index, inputs, status, metrics, error, x_px,
    /// y_px}` (every metric of the point, or its error), or `null` outside the plots.
    #[allow(clippy::too_many_arguments)]
    #[wasm_bindgen(js_name = tradeChartPick, unchecked_return_type = "TradeReadout | null")]
    pub fn trade_chart_pick(
        &self,
        #[wasm_bindgen(unchecked_param_type = "TradeDefinition | string")] definition: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TradePoint[] | string")] points: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TradeChartOptions | string")] options: JsValue,
        width: f64,
        height: f64,
        x: f64,
        y: f64,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            let d = scenario_text(&definition)?;
            let p = scenario_text(&points)?;
            let o = scenario_text(&options)?;
            Ok(Box::new(
                self.inner
                    .trade_chart_pick(&d, &p, &o, width, height, x, y)?,
            ))
        })
    }

    /// The chart `name` ("sky", "celestial", "gaps", "attitude", "gyro", "sweep", "compare",
    /// "montecarlo", "heads", "two-axis") of a scenario in a view `{width, height, x_min?,
    /// x_max?, days?, runs?, seed?}` (an x range zooms attitude, gaps, sweep, heads and
    /// two-axis): `{svg, layout}`, the layout giving each plot's rectangle and axis mappings.
    #[wasm_bindgen(unchecked_return_type = "ChartDrawing")]
    pub fn chart(
        &self,
        name: &str,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ChartViewSpec | string")] view: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            let (s, v) = (scenario_text(&scenario)?, scenario_text(&view)?);
            Ok(Box::new(self.inner.chart(name, &s, &v)?))
        })
    }

    /// What the chart `name` in `view` shows at pixel (`x_px`, `y_px`) of the chart (its
    /// `pick`): the readout object of that chart, or `null` outside its plots.
    #[wasm_bindgen(js_name = pickChart, unchecked_return_type = "ChartReadout | null")]
    pub fn pick_chart(
        &self,
        name: &str,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "ChartViewSpec | string")] view: JsValue,
        x_px: f64,
        y_px: f64,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            let (s, v) = (scenario_text(&scenario)?, scenario_text(&view)?);
            Ok(Box::new(self.inner.pick_chart(name, &s, &v, x_px, y_px)?))
        })
    }

    /// The sky map as SVG, `width` × `height` pixels.
    #[wasm_bindgen(js_name = skyMapSvg)]
    pub fn sky_map_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&scenario)?;
        call_plain(|| self.inner.sky_map_svg(&text, width, height))
    }

    /// Sightings along the orbit and the gap histogram (report Fig. 3-1) as SVG.
    #[wasm_bindgen(js_name = gapChartSvg)]
    pub fn gap_chart_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&scenario)?;
        call_plain(|| self.inner.gap_chart_svg(&text, width, height))
    }

    /// Attitude σ per axis and RSS over time with the update instants (report Fig. 3-5), and
    /// the bias σ, as SVG.
    #[wasm_bindgen(js_name = attitudeHistorySvg)]
    pub fn attitude_history_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&scenario)?;
        call_plain(|| self.inner.attitude_history_svg(&text, width, height))
    }

    /// The gyro's σ_θ(t) and Allan deviation (report Fig. 3-3) as SVG.
    #[wasm_bindgen(js_name = gyroCurveSvg)]
    pub fn gyro_curve_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&scenario)?;
        call_plain(|| self.inner.gyro_curve_svg(&text, width, height))
    }

    /// A season sweep's count and largest gap per day as SVG (swept if not cached).
    #[wasm_bindgen(js_name = sweepChartSvg)]
    pub fn sweep_chart_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        days: f64,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&scenario)?;
        call_plain(|| self.inner.sweep_chart_svg(&text, days, width, height))
    }

    /// The Monte-Carlo chart as SVG: sample RMS against covariance σ per axis, and the NEES
    /// against its 95 % interval (run if not cached).
    #[wasm_bindgen(js_name = montecarloChartSvg)]
    pub fn montecarlo_chart_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        runs: f64,
        seed: f64,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&scenario)?;
        call_plain(|| {
            self.inner
                .montecarlo_chart_svg(&text, runs, seed, width, height)
        })
    }

    /// The tracker comparison's chart as SVG: mean σ per axis of each kind, the budget goal.
    #[wasm_bindgen(js_name = compareChartSvg)]
    pub fn compare_chart_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&scenario)?;
        call_plain(|| self.inner.compare_chart_svg(&text, width, height))
    }

    /// The encoder's reading histograms of the five configurations (report Fig. 2-4) as SVG.
    #[wasm_bindgen(js_name = encoderHistogramSvg)]
    pub fn encoder_histogram_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "EncoderInput | string")] config: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&config)?;
        call_plain(|| self.inner.encoder_histogram_svg(&text, width, height))
    }

    /// The encoder's coarse error vs gimbal angle (report Figs. 2-2, 2-3) as SVG.
    #[wasm_bindgen(js_name = encoderErrorCurveSvg)]
    pub fn encoder_error_curve_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "EncoderInput | string")] config: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&config)?;
        call_plain(|| self.inner.encoder_error_curve_svg(&text, width, height))
    }
}

// ---------- pinned designs drawn over the charts (the page's "Pin as baseline") ----------

#[wasm_bindgen]
impl Pads {
    /// The attitude-history chart (as `attitudeHistorySvg`) with the pinned designs' RSS σ(t)
    /// dashed over it, one legend entry each. `pins` = `[{label, scenario}]`, at most 4; `[]`
    /// draws exactly `attitudeHistorySvg`'s chart.
    #[wasm_bindgen(js_name = attitudeHistoryOverlaySvg)]
    pub fn attitude_history_overlay_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "PinnedDesign[] | string")] pins: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let (text, p) = (scenario_text(&scenario)?, scenario_text(&pins)?);
        call_plain(|| {
            self.inner
                .attitude_history_overlay_svg(&text, &p, width, height)
        })
    }

    /// The gap chart (as `gapChartSvg`) with the pinned designs' sightings (rings) and gap
    /// histograms (bin outlines) over it.
    #[wasm_bindgen(js_name = gapChartOverlaySvg)]
    pub fn gap_chart_overlay_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "PinnedDesign[] | string")] pins: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let (text, p) = (scenario_text(&scenario)?, scenario_text(&pins)?);
        call_plain(|| self.inner.gap_chart_overlay_svg(&text, &p, width, height))
    }

    /// The error budget's total per axis against the goal as bars (the current design in
    /// blue), the pinned designs' totals beside it (`pins`: as `attitudeHistoryOverlaySvg`).
    #[wasm_bindgen(js_name = budgetChartSvg)]
    pub fn budget_chart_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "PinnedDesign[] | string")] pins: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let (text, p) = (scenario_text(&scenario)?, scenario_text(&pins)?);
        call_plain(|| self.inner.budget_chart_svg(&text, &p, width, height))
    }

    /// The gyro chart (as `gyroCurveSvg`) with the pinned designs' gyro curves dashed over it.
    #[wasm_bindgen(js_name = gyroCurveOverlaySvg)]
    pub fn gyro_curve_overlay_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "PinnedDesign[] | string")] pins: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let (text, p) = (scenario_text(&scenario)?, scenario_text(&pins)?);
        call_plain(|| self.inner.gyro_curve_overlay_svg(&text, &p, width, height))
    }
}
