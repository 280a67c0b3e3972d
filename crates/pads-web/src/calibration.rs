//! Calibration on the page: the 18-state in-flight calibration filter of a scenario (as
//! `pads calibration --format json`), the budget rows it feeds, and its chart (σ of the
//! calibration states over time).
//!
//! A scenario without a `calibration` section is analysed with the default one, as the CLI
//! does. The plain-Rust methods (tested natively) are on [`api::Pads`]; the JS methods of
//! `Pads` convert values only.

use crate::api::{self, ApiError};
use crate::{Pads, call, call_plain, progress_of, scenario_text};
use pads_charts::ChartSize;
use pads_core::budget::BudgetRow;
use pads_core::calibration::{CalibrationResult, DEFAULT_HISTORY_POINTS};
use pads_core::error::ScenarioError;
use pads_core::rules::FieldRule;
use pads_core::scenario::calibration::CalibrationInput;
use serde::Serialize;
use std::rc::Rc;
use wasm_bindgen::prelude::*;

/// The `historyPoints` argument: samples of the σ(t) history (0: none).
pub const HISTORY_POINTS: FieldRule = FieldRule::range(
    "calibration.history_points",
    "",
    0.0,
    100_000.0,
    "1000",
    "largest number of samples of the calibration σ(t) history (0: none)",
)
.whole();

/// The budget rows the calibration filter feeds, with the budget's total and goal.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct CalibrationBudget {
    /// The rows taken from the calibration filter ("alignment stability", "scale factor
    /// stability", "tracker alignment" by default), in the budget's order.
    pub rows: Vec<BudgetRow>,
    /// Total per axis (RSS of every row of the budget), arcsec.
    pub total_arcsec: [f64; 3],
    /// Goal, arcsec.
    pub goal_arcsec: f64,
    /// Whether each axis meets the goal.
    pub meets_goal: [bool; 3],
}

/// The scenario text with its `calibration` section (the default one when missing).
fn with_calibration(text: &str) -> Result<String, ApiError> {
    let mut doc = api::parse(text)?;
    if doc.calibration.is_none() {
        doc.calibration = Some(CalibrationInput::default());
    }
    serde_json::to_string(&doc).map_err(|e| {
        ApiError::Argument(ScenarioError::new(
            "(document)",
            "",
            "a serialisable scenario",
            e.to_string(),
        ))
    })
}

impl api::Pads {
    /// The calibration analysis of the scenario (its `calibration` section or the default), as
    /// `pads calibration --format json --history-points N`.
    pub fn calibration(
        &self,
        text: &str,
        history_points: f64,
    ) -> Result<CalibrationResult, ApiError> {
        let r = self.calibration_with_progress(text, history_points, &mut |_, _| true)?;
        Ok(Rc::unwrap_or_clone(r))
    }

    /// [`Self::calibration`], cached by the engine, with `progress(done, planned)` as the
    /// filter goes through the run's sightings (before the first, about every 1 % and at the
    /// end); returning false cancels. The scenario's [`Self::calibration_budget`] then reuses
    /// this run.
    pub fn calibration_with_progress(
        &self,
        text: &str,
        history_points: f64,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<Rc<CalibrationResult>, ApiError> {
        let history_points = HISTORY_POINTS
            .check(history_points)
            .map_err(ApiError::Argument)? as usize;
        let doc = api::parse(&with_calibration(text)?)?;
        Ok(self.engine().calibration(&doc, history_points, progress)?)
    }

    /// The budget of the scenario with its calibration section (the default when missing):
    /// the rows fed by the calibration filter (from the run of [`Self::calibration`] when it
    /// did one), the total and the goal.
    pub fn calibration_budget(&self, text: &str) -> Result<CalibrationBudget, ApiError> {
        let a = self.analysis(&with_calibration(text)?)?;
        let b = a.budget()?;
        let rows = a
            .resolved
            .budget
            .rows
            .iter()
            .zip(&b.rows)
            .filter(|(input, _)| input.from_covariance.is_some_and(|t| t.needs_calibration()))
            .map(|(_, row)| row.clone())
            .collect();
        Ok(CalibrationBudget {
            rows,
            total_arcsec: b.total_arcsec,
            goal_arcsec: b.goal_arcsec,
            meets_goal: b.meets_goal,
        })
    }
}

/// The calibration chart of a result (as `calibration` returns it, JSON text), `width` ×
/// `height` pixels.
pub fn calibration_chart_svg(
    result_text: &str,
    width: f64,
    height: f64,
) -> Result<String, ApiError> {
    let r: CalibrationResult = serde_json::from_str(result_text).map_err(|e| {
        ApiError::Argument(ScenarioError::new(
            "result",
            "",
            "a calibration result (Pads.calibration)",
            e.to_string(),
        ))
    })?;
    let size = ChartSize::new(width, height)?;
    Ok(pads_charts::calibration::calibration_chart_svg(&r, size)?)
}

// ---------- the JS methods ----------

#[wasm_bindgen]
impl Pads {
    /// The in-flight calibration filter of the scenario (its `calibration` section, or the
    /// default one): the observability of the 12 calibration states, the information rank and
    /// null directions, the attitude error by source and the σ(t) history of at most
    /// `historyPoints` samples (default 1000) — the JSON of `pads calibration --format json`.
    /// `onProgress(done, total)`, if given, is called as the filter goes through the run's
    /// sightings: (0, total) before the first, after about every 1 % of them and (total,
    /// total) at the end; returning `false` cancels (the call then throws an Error of kind
    /// "cancelled"). The result is cached, and `calibrationBudget` of the same scenario reuses
    /// its run of the filter.
    #[wasm_bindgen(unchecked_return_type = "CalibrationResult")]
    pub fn calibration(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(js_name = historyPoints, unchecked_param_type = "number | undefined")]
        history_points: JsValue,
        #[wasm_bindgen(js_name = onProgress, unchecked_param_type = "((done: number, total: number) => boolean | void) | undefined")]
        on_progress: JsValue,
    ) -> Result<JsValue, JsValue> {
        let mut progress = progress_of(&on_progress);
        call(|| {
            let text = scenario_text(&scenario)?;
            let points = history_points
                .as_f64()
                .unwrap_or(DEFAULT_HISTORY_POINTS as f64);
            Ok(self
                .inner
                .calibration_with_progress(&text, points, &mut progress)?)
        })
    }

    /// The budget rows the calibration filter feeds (budget of the scenario with its
    /// calibration section, the default when missing), the budget's total and goal.
    #[wasm_bindgen(js_name = calibrationBudget, unchecked_return_type = "CalibrationBudget")]
    pub fn calibration_budget(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        call(|| {
            Ok(Box::new(
                self.inner.calibration_budget(&scenario_text(&scenario)?)?,
            ))
        })
    }

    /// The calibration chart of a result of `calibration` as SVG: σ of the gyro scale
    /// factors, the gyro misalignments and the tracker misalignment over time, with the
    /// manoeuvres marked.
    #[wasm_bindgen(js_name = calibrationChartSvg)]
    pub fn calibration_chart_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "CalibrationResult | string")] result: JsValue,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let text = scenario_text(&result)?;
        call_plain(|| calibration_chart_svg(&text, width, height))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::calibration::CalibrationOptions;

    /// The API's result is the core's, run as `pads calibration` runs it (default section
    /// added, the scenario's schedule), field for field; the budget rows are the budget's
    /// calibration rows; bad arguments name their field.
    #[test]
    fn calibration_is_the_cores() {
        let e = api::Pads::new();
        let text = r#"{"filter": {"duration_s": 20000},
            "calibration": {"maneuvers": [{"start_s": 3000, "axis": "roll", "rate_deg_per_s": -0.5}]}}"#;
        let r = e.calibration(text, 50.0).unwrap();
        let mut doc = pads_core::Scenario::from_json(text).unwrap();
        let s = doc.clone().resolve().unwrap();
        let schedule = pads_core::analysis::schedule_by_name(&s, None).unwrap();
        let direct = pads_core::analysis::calibration(
            &s,
            s.calibration.as_ref().unwrap(),
            &schedule,
            &CalibrationOptions {
                history_points: 50,
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(r, direct);
        assert_eq!(r.config.maneuvers[0].rate_deg_per_s, -0.5);
        // Without a section: the default one.
        doc.calibration = None;
        let plain = serde_json::to_string(&doc).unwrap();
        let d = e.calibration(&plain, 50.0).unwrap();
        assert_eq!(
            d.config,
            pads_core::calibration::CalibrationConfig::default()
        );
        let b = e.calibration_budget(&plain).unwrap();
        let mut names: Vec<&str> = b.rows.iter().map(|r| r.name.as_str()).collect();
        names.sort_unstable();
        assert_eq!(
            names,
            [
                "alignment stability",
                "scale factor stability",
                "tracker alignment"
            ]
        );
        let full = e.budget(&with_calibration(&plain).unwrap()).unwrap();
        for row in &b.rows {
            assert!(full.rows.contains(row), "{row:?}");
        }
        assert_eq!(b.total_arcsec, full.total_arcsec);
        let err = e.calibration(text, -1.0).unwrap_err();
        assert_eq!(err.field_errors()[0].field, "calibration.history_points");
        let bad = r#"{"calibration": {"maneuvers": [{"start_s": 0, "axis": "roll", "rate_deg_per_s": 20}]}}"#;
        let err = e.calibration(bad, 10.0).unwrap_err();
        assert_eq!(
            err.field_errors()[0].field,
            "calibration.maneuvers[0].rate_deg_per_s"
        );
        let svg = calibration_chart_svg(&serde_json::to_string(&r).unwrap(), 800.0, 600.0).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..80]);
        for text in [
            "1 manoeuvre(s), information rank",
            "σ, ppm",
            "misalignment M32",
            "tracker yaw",
            "manoeuvre start",
        ] {
            assert!(svg.contains(text), "{text}");
        }
        assert!(calibration_chart_svg("{}", 800.0, 600.0).is_err());
    }

    /// Progress over the run's sightings, cancel, the cache, and the budget after the run:
    /// the budget's own (the rows from that run's contributions).
    #[test]
    fn calibration_progress_cancel_and_budget() {
        let e = api::Pads::new();
        let text = r#"{"catalog": "seed1974", "filter": {"duration_s": 20000},
            "calibration": {"maneuvers": [{"start_s": 3000, "axis": "roll", "rate_deg_per_s": 0.5}]}}"#;
        let err = e
            .calibration_with_progress(text, 50.0, &mut |d, t| d < t / 3)
            .unwrap_err();
        assert!(
            matches!(err, ApiError::Cancelled { done, total } if done >= total / 3 && done < total),
            "{err:?}"
        );
        assert_eq!(err.kind(), "cancelled");
        let mut calls = Vec::new();
        let r = e
            .calibration_with_progress(text, 50.0, &mut |d, t| {
                calls.push((d, t));
                true
            })
            .unwrap();
        let total = (r.updates + r.skipped_sightings.len()) as u32;
        assert_eq!(calls.first(), Some(&(0, total)));
        assert_eq!(calls.last(), Some(&(total, total)));
        assert!(calls.iter().any(|&(d, _)| d > 0 && d < total));
        assert_eq!(*r, e.calibration(text, 50.0).unwrap());
        let b = e.calibration_budget(text).unwrap();
        let fresh = api::Pads::new().calibration_budget(text).unwrap();
        assert_eq!(b, fresh);
    }
}
