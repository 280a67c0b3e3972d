//! The API in plain Rust: scenario JSON text in, results or structured errors out. The
//! `#[wasm_bindgen]` layer in `lib.rs` only converts values; everything here is tested natively.
//!
//! [`Pads`] is the engine behind the JS class of the same name: the core's stateful
//! [`Engine`] (prepared catalogs, the user catalog, one result cache keyed by the normalised
//! scenario) plus the charts, so that a page asking for the availability result and then each
//! chart of the same scenario computes the analysis once. Instances are independent (one per
//! Web Worker).

use pads_charts::{ChartError, ChartSize};
use pads_core::analysis::trade::{TradeChunk, TradeFieldInfo, TradePlan, TradeRange, TradeStudy};
use pads_core::analysis::{
    Analysis, Engine, EngineError, FidelitySummary, KindAvailability, MAX_USER_CATALOG_BYTES,
    MonteCarloSize,
};
use pads_core::budget::BudgetResult;
use pads_core::catalog::CatalogInfo;
use pads_core::covariance::CovarianceResult;
use pads_core::encoder::{EncoderInput, EncoderResult};
use pads_core::error::{PadsError, ScenarioError, ValidationErrors};
use pads_core::gyro::{GyroPreset, GyroPresetInfo};
use pads_core::montecarlo::MonteCarloResult;
use pads_core::rules::FieldRule;
use pads_core::scenario::trade::TradeDefinition;
use pads_core::scenario::{ResolvedScenario, Scenario};
use pads_core::sweep::SweepResult;
use pads_core::tracker::kinds::TrackerKind;
use serde::Serialize;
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

impl From<EngineError> for ApiError {
    fn from(e: EngineError) -> Self {
        match e {
            EngineError::Pads(p) => Self::Pads(p),
            EngineError::Argument(a) => Self::Argument(a),
            EngineError::Cancelled { done, total } => Self::Cancelled { done, total },
        }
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

/// The input limits, as the page shows and applies them before reading a file.
#[derive(Debug, Clone, Copy, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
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
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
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
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct RuleDoc {
    /// The rule (field, unit, bounds, default, description).
    #[serde(flatten)]
    pub rule: FieldRule,
    /// The allowed range as text, e.g. `"0 < x ≤ 3600 arcsec"`.
    pub allowed: String,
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

/// The plan, points, options and size of a trade chart, from the arguments of the API's trade
/// chart methods.
fn trade_chart_inputs(
    definition_text: &str,
    points_text: &str,
    options_text: &str,
    width: f64,
    height: f64,
) -> Result<
    (
        TradePlan,
        Vec<pads_charts::trade::ChartPoint>,
        pads_charts::trade::TradeChartOptions,
        ChartSize,
    ),
    ApiError,
> {
    let size = ChartSize::new(width, height)?;
    let study = TradeStudy::new(&parse_trade(definition_text)?)?;
    let points: Vec<pads_charts::trade::ChartPoint> =
        serde_json::from_str(points_text).map_err(|e| {
            ApiError::Argument(ScenarioError::new(
                "points",
                "",
                "the points trade() returned (index, values, metrics or error)",
                e.to_string(),
            ))
        })?;
    let options: pads_charts::trade::TradeChartOptions = serde_json::from_str(options_text)
        .map_err(|e| {
            ApiError::Argument(ScenarioError::new(
                "options",
                options_text.chars().take(60).collect::<String>(),
                "{\"metric\": name, \"component\"?: \"roll\" | \"pitch\" | \"yaw\" | \"max\"}",
                e.to_string(),
            ))
        })?;
    Ok((study.plan(), points, options, size))
}

/// Parses a trade definition from JSON text, within the size and depth limits.
pub fn parse_trade(text: &str) -> Result<TradeDefinition, ApiError> {
    check_scenario_text(text)?;
    Ok(TradeDefinition::from_json(text)?)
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

/// Every gyro preset with its figures and source.
pub fn gyro_presets() -> Vec<GyroPresetInfo> {
    GyroPreset::ALL.iter().map(|p| p.info()).collect()
}

/// The engine of the JS class `Pads`: the core's [`Engine`] and the charts.
#[derive(Debug, Default)]
pub struct Pads {
    engine: Engine,
}

impl Pads {
    /// A new engine with an empty cache and no user catalog.
    pub fn new() -> Self {
        Self::default()
    }

    /// The core engine.
    pub fn engine(&self) -> &Engine {
        &self.engine
    }

    /// The analysis of a scenario (cached: the same normalised scenario is analysed once).
    pub fn analysis(&self, text: &str) -> Result<Rc<Analysis>, ApiError> {
        Ok(self.engine.analysis(&parse(text)?)?)
    }

    /// The availability of the scenario's tracker kind, as `pads availability` and the Python
    /// package print it: the single gimbal's sightings and gaps (the cached analysis), each
    /// fixed head's availability and outages, or the two-axis tracker's candidate stars at each
    /// update time.
    pub fn kind_availability(&self, text: &str) -> Result<KindAvailability, ApiError> {
        let a = self.analysis(text)?;
        Ok(match a.resolved.tracker_kinds.kind {
            TrackerKind::SingleGimbal => {
                KindAvailability::SingleGimbal(Box::new(a.availability.clone()))
            }
            _ => pads_core::analysis::kind_availability(&a.resolved, &a.prepared),
        })
    }

    /// The covariance run over the scenario's duration, with the dense σ(t) history.
    pub fn covariance(&self, text: &str) -> Result<Rc<CovarianceResult>, ApiError> {
        Ok(self.analysis(text)?.covariance()?)
    }

    /// The error budget (report Table 3-2) with pass/fail against the goal.
    pub fn budget(&self, text: &str) -> Result<Rc<BudgetResult>, ApiError> {
        Ok(self.analysis(text)?.budget()?)
    }

    /// Availability and covariance of the scenario in 1974 mode and corrected.
    pub fn fidelity_comparison(&self, text: &str) -> Result<Vec<FidelitySummary>, ApiError> {
        Ok(self.engine.fidelity_comparison(&parse(text)?)?)
    }

    /// A season sweep of `days` days (cached). `progress(done, total)` is called after each
    /// day; returning `false` cancels.
    pub fn sweep(
        &self,
        text: &str,
        days: f64,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<Rc<SweepResult>, ApiError> {
        Ok(self.engine.sweep(&parse(text)?, days, progress)?)
    }

    /// A Monte-Carlo check of the scenario's covariance run (cached).
    pub fn montecarlo(
        &self,
        text: &str,
        runs: f64,
        seed: f64,
    ) -> Result<Rc<MonteCarloResult>, ApiError> {
        self.montecarlo_with_progress(text, runs, seed, &mut |_, _| true)
    }

    /// [`Pads::montecarlo`] with `progress(runs done, runs)` before the first run and after
    /// each; returning `false` cancels.
    pub fn montecarlo_with_progress(
        &self,
        text: &str,
        runs: f64,
        seed: f64,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<Rc<MonteCarloResult>, ApiError> {
        Ok(self
            .engine
            .montecarlo_with_progress(&parse(text)?, runs, seed, progress)?)
    }

    /// Updates per run of the scenario's Monte-Carlo and the core's bounds on its size.
    pub fn montecarlo_size(&self, text: &str) -> Result<MonteCarloSize, ApiError> {
        Ok(self.engine.montecarlo_size(&parse(text)?)?)
    }

    /// The tracker kinds compared on the scenario (as `pads compare`).
    pub fn compare_trackers(
        &self,
        text: &str,
    ) -> Result<Rc<pads_core::analysis::compare::CompareResult>, ApiError> {
        Ok(self.engine.compare_trackers(&parse(text)?)?)
    }

    /// Reads a user catalog from CSV text as the catalog of `"catalog": "user"` scenarios.
    pub fn load_user_catalog(&self, csv_text: &str, name: &str) -> Result<CatalogInfo, ApiError> {
        Ok(self.engine.load_user_catalog(csv_text, name)?)
    }

    /// Forgets the user catalog.
    pub fn clear_user_catalog(&self) {
        self.engine.clear_user_catalog();
    }

    /// The loaded user catalog's summary, if any.
    pub fn user_catalog_info(&self) -> Option<CatalogInfo> {
        self.engine.user_catalog_info()
    }

    /// The gimbal encoder simulator of an encoder document (`""` or `{}` = the defaults;
    /// cached per normalised document).
    pub fn encoder(&self, text: &str) -> Result<Rc<EncoderResult>, ApiError> {
        Ok(self.engine.encoder(&EncoderInput::from_json(text)?)?)
    }

    // ---- designs compared ----

    /// The summary figures of a scenario: the trade metrics and the availability, covariance
    /// and budget summaries (what `pads batch` prints for it), from the cached analysis.
    pub fn summary(
        &self,
        text: &str,
    ) -> Result<pads_core::analysis::trade::PointAnalysis, ApiError> {
        Ok(self.engine.summary(&parse(text)?)?)
    }

    /// Two designs figure by figure (`pads diff`): baseline, current and Δ of every figure.
    pub fn diff(
        &self,
        baseline_text: &str,
        current_text: &str,
    ) -> Result<pads_core::analysis::diff::DiffResult, ApiError> {
        Ok(self
            .engine
            .diff(&parse(baseline_text)?, &parse(current_text)?)?)
    }

    // ---- trade studies ----

    /// Every input a trade study may vary (path, label, unit, rule, choices, a default range,
    /// whether the schedule depends on it) with the scenario's current value of each.
    pub fn trade_fields(&self, scenario_text: &str) -> Result<Vec<TradeFieldInfo>, ApiError> {
        Ok(self.engine.trade_fields(&parse(scenario_text)?))
    }

    /// The plan of a trade study: axes with their values, points, groups sharing a schedule.
    pub fn trade_plan(&self, definition_text: &str) -> Result<TradePlan, ApiError> {
        Ok(self.engine.trade_plan(&parse_trade(definition_text)?)?)
    }

    /// Points `range_text` (`{"start", "count"}` or `{"points": [...]}`) of a trade study.
    pub fn trade(
        &self,
        definition_text: &str,
        range_text: &str,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<TradeChunk, ApiError> {
        let definition = parse_trade(definition_text)?;
        let range: TradeRange = serde_json::from_str(range_text).map_err(|_| {
            ApiError::Argument(ScenarioError::new(
                "range",
                range_text.chars().take(60).collect::<String>(),
                "{\"start\": n, \"count\": n} or {\"points\": [i, …]}",
                "not a range of points",
            ))
        })?;
        Ok(self.engine.trade(&definition, &range, progress)?)
    }

    /// The scenario document of point `index` of a trade study.
    pub fn trade_scenario(&self, definition_text: &str, index: f64) -> Result<Scenario, ApiError> {
        let definition = parse_trade(definition_text)?;
        if !(index.is_finite() && index >= 0.0 && index.fract() == 0.0) {
            return Err(ApiError::Argument(ScenarioError::new(
                "index",
                pads_core::rules::json_number(index),
                "a whole number ≥ 0",
                "not a point index",
            )));
        }
        Ok(self
            .engine
            .trade_point_scenario(&definition, index as usize)?)
    }

    /// The chart of a trade study's points (`points_text`: the points computed so far, as
    /// `trade()` returned them, merged), `options_text` = `{"metric", "component"?}`.
    pub fn trade_chart_svg(
        &self,
        definition_text: &str,
        points_text: &str,
        options_text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let (plan, points, options, size) =
            trade_chart_inputs(definition_text, points_text, options_text, width, height)?;
        Ok(pads_charts::trade::TradeChart::new(&plan, &points, &options, size)?.svg()?)
    }

    /// The design point under the cursor at (`x_px`, `y_px`) on the chart `trade_chart_svg`
    /// draws from the same arguments: its index, inputs and every metric (or its error); `None`
    /// outside the plots.
    #[allow(clippy::too_many_arguments)]
    pub fn trade_chart_pick(
        &self,
        definition_text: &str,
        points_text: &str,
        options_text: &str,
        width: f64,
        height: f64,
        x_px: f64,
        y_px: f64,
    ) -> Result<Option<pads_charts::trade::TradeReadout>, ApiError> {
        let (plan, points, options, size) =
            trade_chart_inputs(definition_text, points_text, options_text, width, height)?;
        let chart = pads_charts::trade::TradeChart::new(&plan, &points, &options, size)?;
        Ok(chart.pick(x_px, y_px))
    }

    // ---- charts (SVG text) ----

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

    /// Sightings along the orbit and the gap histogram (report Fig. 3-1).
    pub fn gap_chart_svg(&self, text: &str, width: f64, height: f64) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let a = self.analysis(text)?;
        Ok(pads_charts::gaps::gap_chart_svg(
            &a.availability,
            &a.resolved.tracker,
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

    /// The Monte-Carlo chart (run if not cached).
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

    /// The encoder's reading histograms of the five configurations (report Fig. 2-4).
    pub fn encoder_histogram_svg(
        &self,
        text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let r = self.encoder(text)?;
        Ok(pads_charts::encoder::encoder_histogram_svg(&r, size)?)
    }

    /// The encoder's coarse error vs gimbal angle (report Figs. 2-2, 2-3).
    pub fn encoder_error_curve_svg(
        &self,
        text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let r = self.encoder(text)?;
        Ok(pads_charts::encoder::encoder_error_curve_svg(&r, size)?)
    }
}

// ---- pinned designs drawn over the charts (the page's "Pin as baseline") ----

/// Most pinned designs drawn over one chart (the page's limit).
pub const MAX_PINS: usize = pads_charts::overlay::MAX_OVERLAYS;
/// Longest label of a pinned design, characters.
pub const MAX_PIN_LABEL_CHARS: usize = 80;

/// A pinned design: its label (legend text) and its scenario document.
#[derive(Debug, Clone, serde::Deserialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
#[cfg_attr(all(test, not(target_arch = "wasm32")), ts(optional_fields))]
#[serde(deny_unknown_fields)]
pub struct PinnedDesign {
    /// The label drawn in the chart's legend.
    pub label: String,
    /// The design's scenario document.
    #[cfg_attr(all(test, not(target_arch = "wasm32")), ts(type = "Scenario"))]
    pub scenario: serde_json::Value,
}

/// Parses `pins_text` (a JSON array of `{label, scenario}`, at most [`MAX_PINS`]); empty text
/// is no pins. Errors name `pins`, `pins[i].label` or `pins[i].scenario`.
pub fn parse_pins(pins_text: &str) -> Result<Vec<PinnedDesign>, ApiError> {
    if pins_text.trim().is_empty() {
        return Ok(vec![]);
    }
    check_scenario_text(pins_text)?;
    let pins: Vec<PinnedDesign> = serde_json::from_str(pins_text).map_err(|e| {
        ApiError::Argument(ScenarioError::new(
            "pins",
            pins_text.chars().take(60).collect::<String>(),
            "[{\"label\": text, \"scenario\": a scenario document}, …]",
            e.to_string(),
        ))
    })?;
    if pins.len() > MAX_PINS {
        return Err(ApiError::Argument(ScenarioError::new(
            "pins",
            format!("{} designs", pins.len()),
            format!("at most {MAX_PINS}"),
            "too many pinned designs",
        )));
    }
    for (i, p) in pins.iter().enumerate() {
        let n = p.label.chars().count();
        if n == 0 || n > MAX_PIN_LABEL_CHARS {
            return Err(ApiError::Argument(ScenarioError::new(
                format!("pins[{i}].label"),
                format!("{n} characters"),
                format!("1 to {MAX_PIN_LABEL_CHARS} characters"),
                "label of a pinned design",
            )));
        }
    }
    Ok(pins)
}

impl Pads {
    /// The analyses of pinned designs (cached like any scenario's), with their labels. A
    /// pinned design that does not validate is an error naming `pins[i].scenario`.
    pub(crate) fn pinned(&self, pins_text: &str) -> Result<Vec<(String, Rc<Analysis>)>, ApiError> {
        parse_pins(pins_text)?
            .into_iter()
            .enumerate()
            .map(|(i, p)| {
                let a = self.analysis(&p.scenario.to_string()).map_err(|e| {
                    let first = e.field_errors().into_iter().next();
                    ApiError::Argument(ScenarioError::new(
                        format!("pins[{i}].scenario"),
                        first.as_ref().map_or(String::new(), |f| f.field.clone()),
                        "a valid scenario",
                        e.to_string(),
                    ))
                })?;
                Ok((p.label, a))
            })
            .collect()
    }

    /// The attitude-history chart with the pinned designs' RSS σ(t) dashed over it
    /// (`pins_text`: see [`parse_pins`]; no pins: [`Pads::attitude_history_svg`]).
    pub fn attitude_history_overlay_svg(
        &self,
        text: &str,
        pins_text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let a = self.analysis(text)?;
        let c = a.covariance()?;
        let overlays = self
            .pinned(pins_text)?
            .iter()
            .map(|(label, p)| {
                let pc = p.covariance()?;
                Ok(pads_charts::attitude::covariance_overlay(label, &pc)?)
            })
            .collect::<Result<Vec<_>, ApiError>>()?;
        Ok(pads_charts::attitude::covariance_history_overlay_svg(
            &a.resolved,
            &c,
            &overlays,
            size,
        )?)
    }

    /// The gap chart with the pinned designs' sightings and gap histograms over it.
    pub fn gap_chart_overlay_svg(
        &self,
        text: &str,
        pins_text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let a = self.analysis(text)?;
        let pinned = self.pinned(pins_text)?;
        let overlays: Vec<pads_charts::gaps::GapOverlay<'_>> = pinned
            .iter()
            .map(|(label, p)| pads_charts::gaps::GapOverlay {
                label,
                result: &p.availability,
            })
            .collect();
        Ok(pads_charts::gaps::gap_chart_overlay_svg(
            &a.availability,
            &a.resolved.tracker,
            &overlays,
            size,
        )?)
    }

    /// The budget total per axis against the goal as bars, the pinned designs' beside it.
    pub fn budget_chart_svg(
        &self,
        text: &str,
        pins_text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let b = self.budget(text)?;
        let pinned = self.pinned(pins_text)?;
        let totals = pinned
            .iter()
            .map(|(_, p)| Ok(p.budget()?.total_arcsec))
            .collect::<Result<Vec<_>, ApiError>>()?;
        let overlays: Vec<pads_charts::budget::BudgetOverlay<'_>> = pinned
            .iter()
            .zip(totals)
            .map(
                |((label, _), total_arcsec)| pads_charts::budget::BudgetOverlay {
                    label,
                    total_arcsec,
                },
            )
            .collect();
        Ok(pads_charts::budget::budget_chart_svg(&b, &overlays, size)?)
    }

    /// The gyro chart with the pinned designs' gyro curves dashed over it.
    pub fn gyro_curve_overlay_svg(
        &self,
        text: &str,
        pins_text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let r = parse(text)?.resolve()?;
        let pinned = self.pinned(pins_text)?;
        let overlays: Vec<pads_charts::gyro::GyroOverlay<'_>> = pinned
            .iter()
            .map(|(label, p)| pads_charts::gyro::GyroOverlay {
                label,
                model: &p.resolved.gyro,
            })
            .collect();
        Ok(pads_charts::gyro::gyro_model_overlay_svg(
            &r.gyro, &overlays, size,
        )?)
    }
}

/// Pinned designs over the charts, compared with the charts without them and with the pinned
/// designs' own analyses (exact: the same engine, the same numbers).
#[cfg(test)]
mod pin_tests {
    use super::*;

    const OTHER: &str = r#"{"tracker": {"mag_limit": 3.0}}"#;

    fn pins(n: usize) -> String {
        let one = format!(r#"{{"label": "pin B", "scenario": {OTHER}}}"#);
        format!("[{}]", vec![one; n].join(","))
    }

    /// No pins: every overlay method draws exactly the plain chart (byte-identical SVG).
    #[test]
    fn no_pins_is_the_plain_chart() {
        let e = Pads::new();
        for pins in ["", "[]"] {
            assert_eq!(
                e.attitude_history_overlay_svg("", pins, 800.0, 450.0)
                    .unwrap(),
                e.attitude_history_svg("", 800.0, 450.0).unwrap()
            );
            assert_eq!(
                e.gap_chart_overlay_svg("", pins, 800.0, 450.0).unwrap(),
                e.gap_chart_svg("", 800.0, 450.0).unwrap()
            );
            assert_eq!(
                e.gyro_curve_overlay_svg("", pins, 800.0, 450.0).unwrap(),
                e.gyro_curve_svg("", 800.0, 450.0).unwrap()
            );
        }
    }

    /// One pin: each chart names it in its legend, in the overlay colour (the gap chart with
    /// the pinned design's own sighting count and largest gap), and differs from the plain
    /// chart; the pinned design's rings on the gap chart are as many as its sightings inside
    /// the plot (at most all of them).
    #[test]
    fn one_pin_is_drawn_with_its_legend() {
        let e = Pads::new();
        let p = pins(1);
        let grey = r##"stroke="#606060""##;
        let att = e
            .attitude_history_overlay_svg("", &p, 800.0, 450.0)
            .unwrap();
        assert!(att.contains("pin B (RSS)"));
        assert!(att.matches(grey).count() > 10, "dashes drawn");
        let b = e.analysis(OTHER).unwrap();
        let legend = format!(
            "pin B: {} sightings, largest gap {:.2}°",
            b.availability.sightings.len(),
            b.availability.gaps.max_deg
        );
        let gaps = e.gap_chart_overlay_svg("", &p, 800.0, 450.0).unwrap();
        assert!(gaps.contains(&legend), "{legend}");
        // Data rings are 1 px wide (the legend's swatch ring is 2 px).
        let ring = format!(r#"fill="none" {grey} stroke-width="1"/>"#);
        let rings = gaps
            .split("<circle")
            .skip(1)
            .filter(|c| {
                c.split("/>")
                    .next()
                    .is_some_and(|e| format!("{e}/>").contains(&ring))
            })
            .count();
        assert!(
            rings >= 1 && rings <= b.availability.sightings.len(),
            "{rings} {legend}"
        );
        // Its histogram: one outlined bin per non-empty bin of the pinned design.
        let bins = b
            .availability
            .gaps
            .histogram
            .iter()
            .filter(|x| x.count > 0)
            .count();
        let outlines = gaps
            .split("<rect")
            .skip(1)
            .filter(|c| c.split("/>").next().is_some_and(|e| e.contains(grey)))
            .count();
        assert_eq!(outlines, bins);
        let bars = e.budget_chart_svg("", &p, 800.0, 400.0).unwrap();
        assert!(bars.contains("pin B"), "budget legend");
        assert!(e.budget_chart_svg("", &pins(5), 800.0, 400.0).is_err());
        let gyro = e.gyro_curve_overlay_svg("", &p, 800.0, 450.0).unwrap();
        assert!(gyro.contains(">pin B<") || gyro.contains("pin B"));
        assert_ne!(gyro, e.gyro_curve_svg("", 800.0, 450.0).unwrap());
    }

    /// Bounds and errors: a 5th pin, an empty label, an invalid pinned scenario, unreadable
    /// pins — each an error naming its field, never a panic.
    #[test]
    fn bad_pins_are_errors_naming_the_field() {
        let e = Pads::new();
        let field = |r: Result<String, ApiError>| r.unwrap_err().field_errors()[0].field.clone();
        assert_eq!(
            field(e.gyro_curve_overlay_svg("", &pins(5), 800.0, 450.0)),
            "pins"
        );
        assert!(e.gyro_curve_overlay_svg("", &pins(4), 800.0, 450.0).is_ok());
        let empty = r#"[{"label": "", "scenario": {}}]"#;
        assert_eq!(
            field(e.gap_chart_overlay_svg("", empty, 800.0, 450.0)),
            "pins[0].label"
        );
        let bad = r#"[{"label": "x", "scenario": {"tracker": {"mag_limit": -40}}}]"#;
        assert_eq!(
            field(e.attitude_history_overlay_svg("", bad, 800.0, 450.0)),
            "pins[0].scenario"
        );
        assert_eq!(
            field(e.gap_chart_overlay_svg("", "{", 800.0, 450.0)),
            "pins"
        );
    }
}

/// The rule of every field of the encoder document (as `pads encoder --rules` lists them).
pub fn encoder_rules() -> Vec<RuleDoc> {
    pads_core::encoder::RULES
        .iter()
        .map(|r| RuleDoc {
            rule: **r,
            allowed: r.allowed(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::analysis::fidelity_variant;
    use pads_core::availability;
    use pads_core::catalog::{Catalog, CatalogName};
    use pads_core::fidelity::Fidelity;
    use pads_core::montecarlo::MonteCarloConfig;
    use pads_core::scenario::OrbitPreset;

    const SEED_BASELINE: &str = r#"{"fidelity": "seed1974"}"#;

    /// The API's availability is the core's, called directly (same inputs, same numbers).
    #[test]
    fn availability_is_the_cores() {
        let e = Pads::new();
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
        let e = Pads::new();
        let a = e.analysis(SEED_BASELINE).unwrap();
        let b = e.analysis(r#"{ "fidelity" : "seed1974" }"#).unwrap();
        assert!(Rc::ptr_eq(&a, &b));
        let c = e
            .analysis(r#"{"fidelity": "seed1974", "tracker": {"gimbal_max_deg": 30}}"#)
            .unwrap();
        assert!(!Rc::ptr_eq(&a, &c));
        assert!(std::sync::Arc::ptr_eq(&a.prepared, &c.prepared));
    }

    #[test]
    fn errors_name_field_value_and_range() {
        let e = Pads::new();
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
        let e = Pads::new();
        let r = e.sweep(SEED_BASELINE, 30.0, &mut |_, _| true).unwrap();
        let s = Scenario::from_json(SEED_BASELINE)
            .unwrap()
            .resolve()
            .unwrap();
        let direct = pads_core::sweep::season_sweep(
            &s.sweep_input(),
            &Catalog::seed1974().prepare(None),
            30,
        );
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
        let e = Pads::new();
        let a = e.analysis(SEED_BASELINE).unwrap();
        let c = a.covariance().unwrap();
        let r = Scenario::from_json(SEED_BASELINE)
            .unwrap()
            .resolve()
            .unwrap();
        let schedule = pads_core::analysis::schedule(&r, &Catalog::seed1974());
        assert_eq!(
            *c,
            pads_core::covariance::run(&r.covariance_config(), &schedule).unwrap()
        );
        assert!(Rc::ptr_eq(&c, &a.covariance().unwrap()), "computed once");
        assert_eq!(
            *a.budget().unwrap(),
            pads_core::analysis::budget(&r, &schedule).unwrap()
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
        let e = Pads::new();
        let scenario = r#"{"catalog": "user", "fidelity": "seed1974"}"#;
        assert_eq!(e.analysis(scenario).unwrap_err().kind(), "no_user_catalog");
        let csv = include_str!("../../pads-core/data/seed1974.csv");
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
        let e = Pads::new();
        let s = r#"{"fidelity": "seed1974", "filter": {"duration_s": 20000}}"#;
        let r = e.montecarlo(s, 50.0, 3.0).unwrap();
        let resolved = Scenario::from_json(s).unwrap().resolve().unwrap();
        let schedule = pads_core::analysis::schedule(&resolved, &Catalog::seed1974());
        let direct = pads_core::analysis::montecarlo(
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
        let e = Pads::new();
        let r = Scenario::from_json(SEED_BASELINE)
            .unwrap()
            .resolve()
            .unwrap();
        let direct = pads_core::analysis::compare::compare(&r, &Catalog::seed1974(), 0).unwrap();
        assert_eq!(*e.compare_trackers(SEED_BASELINE).unwrap(), direct);
        let svg = e.compare_chart_svg(SEED_BASELINE, 900.0, 450.0).unwrap();
        assert!(svg.contains("two-axis gimbal"));
        assert_eq!(direct.kinds.len(), 3);
        let err = e.compare_trackers(r#"{"catalog": "user"}"#).unwrap_err();
        assert_eq!(err.kind(), "no_user_catalog");
    }

    const STUDY: &str = r#"{"scenario": {"catalog": "seed1974", "fidelity": "seed1974"},
        "vary": [{"path": "tracker.gimbal_freedom_deg", "values": [30, 45, 0]},
        {"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": [0.1, 0.2]}]}"#;

    /// The API's trade is the core's study; any split of the points over engines (the page's
    /// workers), in any order, gives the same points; the plan's groups are the core's.
    #[test]
    fn trade_is_the_cores_in_any_pieces() {
        use pads_core::analysis::trade::TradeStudy;
        let study = TradeStudy::from_json(STUDY).unwrap();
        let catalogs = |r: &ResolvedScenario| {
            Ok(std::sync::Arc::new(
                Catalog::by_name(r.catalog, None)?.prepare(r.epoch.as_ref()),
            ))
        };
        let mut context = pads_core::analysis::trade::EvalContext::new(&catalogs, 1);
        let all: Vec<usize> = (0..6).collect();
        let direct = study.run(&all, &mut context, &mut |_, _| true).unwrap();
        let e = Pads::new();
        let whole = e
            .trade(STUDY, r#"{"start": 0, "count": 6}"#, &mut |_, _| true)
            .unwrap();
        assert_eq!(whole.points, direct);
        let plan = e.trade_plan(STUDY).unwrap();
        assert_eq!(plan, study.plan());
        assert_eq!(plan.groups, [vec![0, 1], vec![2, 3], vec![4, 5]]);
        // Two workers, each a group at a time, the groups in another order.
        let (w1, w2) = (Pads::new(), Pads::new());
        let mut merged = Vec::new();
        merged.extend(
            w2.trade(STUDY, r#"{"points": [4, 5]}"#, &mut |_, _| true)
                .unwrap()
                .points,
        );
        merged.extend(
            w1.trade(STUDY, r#"{"points": [2, 3]}"#, &mut |_, _| true)
                .unwrap()
                .points,
        );
        merged.extend(
            w2.trade(STUDY, r#"{"points": [1, 0]}"#, &mut |_, _| true)
                .unwrap()
                .points,
        );
        merged.sort_by_key(|p| p.index);
        assert_eq!(merged, direct);
        // The same engine again: its schedules are kept (none computed).
        let again = e
            .trade(STUDY, r#"{"start": 2, "count": 2}"#, &mut |_, _| true)
            .unwrap();
        assert_eq!(again.schedules_computed, 0);
        assert_eq!(again.points, direct[2..4]);
        // The point's document, and the chart of what has been computed.
        let doc = e.trade_scenario(STUDY, 3.0).unwrap();
        assert_eq!(doc.tracker.as_ref().unwrap().gimbal_max_deg, Some(45.0));
        assert_eq!(
            doc.gyro.as_ref().unwrap().sigma_v_arcsec_per_sqrt_s,
            Some(0.2)
        );
        let points = serde_json::to_string(&direct[..4]).unwrap();
        let svg = e
            .trade_chart_svg(
                STUDY,
                &points,
                r#"{"metric": "budget_total_arcsec"}"#,
                800.0,
                450.0,
            )
            .unwrap();
        let chart_points: Vec<pads_charts::trade::ChartPoint> = direct[..4]
            .iter()
            .map(pads_charts::trade::ChartPoint::from)
            .collect();
        assert_eq!(
            svg,
            pads_charts::trade::trade_chart_svg(
                &plan,
                &chart_points,
                &pads_charts::trade::TradeChartOptions {
                    metric: pads_core::scenario::trade::Metric::BudgetTotalArcsec,
                    component: pads_charts::trade::Component::Max,
                },
                ChartSize::new(800.0, 450.0).unwrap()
            )
            .unwrap()
        );
        // The pick at a computed point's drawn centre is that point, metrics as computed; at a
        // point not computed yet "pending"; outside the plots null.
        let options = r#"{"metric": "budget_total_arcsec"}"#;
        let pick = |x: f64, y: f64| {
            e.trade_chart_pick(STUDY, &points, options, 800.0, 450.0, x, y)
                .unwrap()
        };
        let chart = pads_charts::trade::TradeChart::new(
            &plan,
            &chart_points,
            &serde_json::from_str(options).unwrap(),
            ChartSize::new(800.0, 450.0).unwrap(),
        )
        .unwrap();
        for i in 0..6 {
            let at = chart.readout("map-0", i);
            let r = pick(at.x_px, at.y_px).unwrap();
            assert_eq!(r.index, i);
            match chart_points.get(i) {
                Some(p) => assert_eq!(r.metrics.as_ref(), p.metrics.as_ref()),
                None => assert_eq!(r.status, "pending"),
            }
        }
        assert!(pick(1.0, 1.0).is_none());
    }

    /// Errors: a definition's (the field named), a range outside the study, a bad index, a
    /// cancel, an unknown chart metric.
    #[test]
    fn trade_errors() {
        let e = Pads::new();
        let err = e
            .trade_plan(r#"{"vary": [{"path": "tracker.gimbal", "values": "1:2:1"}]}"#)
            .unwrap_err();
        assert_eq!(err.kind(), "validation");
        assert_eq!(err.field_errors()[0].field, "vary[0].path");
        let err = e
            .trade(STUDY, r#"{"start": 4, "count": 3}"#, &mut |_, _| true)
            .unwrap_err();
        assert_eq!(
            (err.kind(), err.field_errors()[0].field.as_str()),
            ("argument", "range")
        );
        let err = e
            .trade(STUDY, r#"{"points": [9]}"#, &mut |_, _| true)
            .unwrap_err();
        assert_eq!(err.field_errors()[0].field, "range.points[0]");
        let err = e
            .trade(STUDY, r#"{"first": 1}"#, &mut |_, _| true)
            .unwrap_err();
        assert_eq!(err.field_errors()[0].field, "range");
        let err = e
            .trade(STUDY, r#"{"start": 0, "count": 6}"#, &mut |d, _| d < 2)
            .unwrap_err();
        assert_eq!(err, ApiError::Cancelled { done: 2, total: 6 });
        assert_eq!(
            e.trade_scenario(STUDY, 6.0).unwrap_err().field_errors()[0].field,
            "index"
        );
        assert_eq!(e.trade_scenario(STUDY, 1.5).unwrap_err().kind(), "argument");
        let err = e
            .trade_chart_svg(STUDY, "[]", r#"{"metric": "speed"}"#, 800.0, 450.0)
            .unwrap_err();
        assert_eq!(err.field_errors()[0].field, "options");
        let fields = e.trade_fields("").unwrap();
        let g = fields
            .iter()
            .find(|f| f.path == "tracker.gimbal_freedom_deg")
            .unwrap();
        assert_eq!(g.allowed, "0 < x ≤ 180 deg");
        assert_eq!(
            g.current,
            Some(pads_core::scenario::trade::TradeValue::Number(45.0))
        );
    }

    /// A design's summary is its trade point's metrics; the diff of a design with itself is
    /// zero everywhere.
    #[test]
    fn summary_and_diff() {
        let e = Pads::new();
        let s = r#"{"catalog": "seed1974", "fidelity": "seed1974", "tracker": {"gimbal_min_deg": -45, "gimbal_max_deg": 45},
            "gyro": {"sigma_v_arcsec_per_sqrt_s": 0.2}}"#;
        let summary = e.summary(s).unwrap();
        let point = e
            .trade(STUDY, r#"{"points": [3]}"#, &mut |_, _| true)
            .unwrap();
        let pads_core::analysis::trade::PointOutcome::Metrics(m) = &point.points[0].outcome else {
            panic!()
        };
        assert_eq!(summary.metrics, *m);
        let d = e.diff(s, s).unwrap();
        assert_eq!(d.rows.len(), 30);
        assert!(d.rows.iter().all(|r| r.delta == Some(0.0)));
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

    /// A run small enough for a debug test: 2000 readings, a 5-point phase sweep.
    const SMALL: &str = r#"{"readings": 2000, "phase_sweep_points": 5, "readings_per_phase": 200,
        "angle_deg": 3.7, "noise": {"front_end_jitter_rms_ns": 40}}"#;

    /// The API's encoder result is the core's for the same document, simulated once per
    /// normalised document (its table and both charts cost one simulation).
    #[test]
    fn encoder_is_the_cores_and_is_cached() {
        let e = Pads::new();
        let r = e.encoder(SMALL).unwrap();
        let direct = pads_core::encoder::simulate(
            &EncoderInput::from_json(SMALL).unwrap().resolve().unwrap(),
        );
        assert_eq!(*r, direct);
        assert_eq!(r.config.readings, 2000);
        // Other spacing and key order: the same document, not simulated again.
        let again = e
            .encoder(
                r#"{"angle_deg":3.7,"readings":2000,"readings_per_phase":200,
                "noise":{"front_end_jitter_rms_ns":40},"phase_sweep_points":5}"#,
            )
            .unwrap();
        assert!(Rc::ptr_eq(&r, &again));
        let svg = e.encoder_histogram_svg(SMALL, 800.0, 450.0).unwrap();
        assert_eq!(
            svg,
            pads_charts::encoder::encoder_histogram_svg(
                &direct,
                ChartSize::new(800.0, 450.0).unwrap()
            )
            .unwrap()
        );
        assert!(
            e.encoder_error_curve_svg(SMALL, 800.0, 450.0)
                .unwrap()
                .contains("capacitor fixed")
        );
        assert!(
            Rc::ptr_eq(&r, &e.encoder(SMALL).unwrap()),
            "the charts used the cached run"
        );
    }

    #[test]
    fn encoder_errors_name_field_value_and_range() {
        let e = Pads::new();
        let err = e
            .encoder(r#"{"noise": {"front_end_jitter_rms_ns": -5}}"#)
            .unwrap_err();
        assert_eq!(err.kind(), "validation");
        let f = &err.field_errors()[0];
        assert_eq!(f.field, "noise.front_end_jitter_rms_ns");
        assert_eq!(f.value, "-5.0");
        let rule = encoder_rules()
            .into_iter()
            .find(|r| r.rule.field == "noise.front_end_jitter_rms_ns")
            .unwrap();
        assert_eq!(f.allowed, rule.allowed);
        let err = e.encoder(r#"{"readings": 2000, "colour": 1}"#).unwrap_err();
        assert_eq!(err.field_errors()[0].field, "colour");
        let err = e.encoder_histogram_svg("{}", 10.0, 450.0).unwrap_err();
        assert_eq!(err.field_errors()[0].field, "chart.width_px");
        assert_eq!(encoder_rules().len(), pads_core::encoder::RULES.len());
    }
}
