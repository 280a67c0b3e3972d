//! The page's "Reproduce the report" guide and the 1974 mode's account of its inputs.
//!
//! - [`guide_steps`]: the report's cases in order — Table 3-1 rows, App. B.2 cases, Table 3-5
//!   rows — each a scenario document with the values the report printed for it (from
//!   `pads_core::analysis::report1974`: the transcribed tables and `tests/fixtures/b2-rows.json`).
//! - [`api::Pads::guide_compare`]: a step's printed values beside the values computed for a
//!   document (normally the step's own), with the differences and the core's explanation.
//! - [`report_inputs`]: which inputs the report used, whether the document uses them, and the
//!   document with the report's catalog, orbit and season (the page's one-click).
//!
//! Tolerances follow the printed precision: counts exactly, Table 3-1 gaps to 1° (whole degrees
//! printed), App. B.2 σ to 0.05″ (printed to 0.1″), Table 3-5 to half a unit of each value's
//! last printed digit plus half a unit of the program's printed digit (F5.2, E10.3), as the
//! core's Table 3-5 tests.

use crate::Pads;
use crate::api::{self, ApiError};
use crate::presets::presets;
use pads_core::Scenario;
use pads_core::analysis::report1974::{b2, table_3_1, table_3_5};
use pads_core::catalog::CatalogName;
use pads_core::covariance::UpdateRecord;
use pads_core::orbit::Orbit;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// A printed value (one number, or one per axis).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct PrintedValue {
    /// What it is ("sightings per orbit", "σ after update at t = 394.3 s (sighting 1)").
    pub quantity: String,
    /// Unit ("", "deg", "arcsec", "deg/h").
    pub unit: &'static str,
    /// As printed.
    pub text: String,
    /// The printed numbers (one, or roll/pitch/yaw).
    pub values: Vec<f64>,
    /// Agreement tolerance (the printed precision).
    pub tolerance: f64,
    /// Whether the printed reading is confirmed (App. B.2: its RSS columns agree).
    pub validated: bool,
}

/// One step of the guide: a report case.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct GuideStep {
    /// Stable identifier (a preset id for Table 3-1 and App. B.2; `t35-r{n}` for Table 3-5).
    pub id: String,
    /// "Table 3-1", "App. B.2" or "Table 3-5".
    pub group: &'static str,
    /// Short title.
    pub title: String,
    /// What the step shows and where in the report it is.
    pub description: String,
    /// The scenario document of the case.
    pub scenario: Scenario,
    /// The printed text of the case (Table 3-1's comment), if any.
    pub printed_text: String,
    /// The printed values.
    pub printed: Vec<PrintedValue>,
    /// The core's explanation of the differences, where the recomputation differs.
    pub explanation: String,
    /// The App. B.2 case whose printed σ the attitude chart overlays (`"C1"` …), if any.
    pub b2_case: Option<String>,
}

/// A printed value beside the computed one.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct GuideRow {
    /// The printed value.
    pub printed: PrintedValue,
    /// Computed for the document (same shape as `printed.values`; `null` when not found).
    pub computed: Vec<Option<f64>>,
    /// computed − printed.
    pub difference: Vec<Option<f64>>,
    /// Every |difference| within the printed precision.
    pub agrees: bool,
}

/// A step's comparison for one document.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct GuideComparison {
    /// The step.
    pub step: String,
    /// Printed beside computed.
    pub rows: Vec<GuideRow>,
    /// Rows within the printed precision.
    pub agreeing: usize,
    /// The core's explanation where they differ ("" when every row agrees).
    pub explanation: String,
}

fn printed(
    quantity: String,
    unit: &'static str,
    text: String,
    values: Vec<f64>,
    tolerance: f64,
) -> PrintedValue {
    PrintedValue {
        quantity,
        unit,
        text,
        values,
        tolerance,
        validated: true,
    }
}

/// The Table 3-1 printed values of a case.
fn table_3_1_values(c: &table_3_1::PrintedCase) -> Vec<PrintedValue> {
    let mut v = Vec::new();
    if let Some(n) = c.printed_count {
        v.push(printed(
            "sightings per orbit".into(),
            "",
            n.to_string(),
            vec![n as f64],
            0.0,
        ));
    }
    if let Some(g) = c.printed_max_gap_deg {
        v.push(printed(
            "largest gap".into(),
            "deg",
            format!("{g}"),
            vec![g],
            1.0,
        ));
    }
    v
}

/// Text of a Table 3-5 row's agreement (as `pads seed-report` prints it).
fn table_3_5_note(row: &table_3_5::Table35Row) -> &'static str {
    if row.reproduced_exactly {
        ""
    } else {
        "1974 mode ~0.1–0.25″ low; cause unknown (no printout of this run exists)"
    }
}

/// A Table 3-5 row's scenario: App. B.2's case document with the row's noise and gyro and the
/// report's steady-state initial conditions (10″, 0.05 °/h; §3.3.2).
fn table_3_5_scenario(row: &table_3_5::Table35Row) -> Scenario {
    let p = row.params();
    let doc = serde_json::json!({
        "name": format!("Report Table 3-5 row {}", row.row),
        "fidelity": "seed1974",
        "tracker": {"noise_arcsec": p.SN},
        "gyro": {"sigma_v_arcsec_per_sqrt_s": p.SV, "sigma_u_arcsec_per_s3_2": p.SU},
        "filter": {
            "initial_attitude_sigma_arcsec": [p.T1, p.T2, p.T3],
            "initial_bias_sigma_deg_per_h": p.Wb,
            "duration_s": 86400.0,
            "settle_s": 21600.0
        }
    });
    // Written here and resolved by this module's tests.
    // (Through `Scenario::from_json`, as every document: one copy of the schema in the module.)
    Scenario::from_json(&doc.to_string()).unwrap_or_default()
}

/// Every step, in the report's order of presentation.
pub fn guide_steps() -> Vec<GuideStep> {
    let all = presets();
    let preset = |i: usize| all.get(i).cloned();
    let mut steps = Vec::new();
    let cases = table_3_1::printed_cases();
    let n31 = cases.len();
    for (i, c) in cases.iter().enumerate() {
        let Some(p) = preset(i) else { continue };
        steps.push(GuideStep {
            id: p.id,
            group: "Table 3-1",
            title: p.label,
            description: format!(
                "Report §3.1, Table 3-1 (star availability, geosynchronous orbit), row {} of {n31}: \
                 the report's star list (S-20 magnitudes), orbit constants and season; sightings \
                 per orbit and the largest gap in orbit angle.",
                i + 1
            ),
            scenario: p.scenario,
            printed_text: c.printed_text.into(),
            printed: table_3_1_values(c),
            explanation: c.explanation.into(),
            b2_case: None,
        });
    }
    for (j, case) in b2::cases().iter().enumerate() {
        let Some(p) = preset(n31 + j) else { continue };
        let rows = case
            .rows
            .iter()
            .filter_map(|r| {
                let post = r.post()?;
                Some(PrintedValue {
                    quantity: format!(
                        "σ after update at t = {} s{}",
                        r.t,
                        r.idx.map_or(String::new(), |i| format!(" (sighting {i})"))
                    ),
                    unit: "arcsec",
                    text: format!("{:.1} / {:.1} / {:.1}", post[0], post[1], post[2]),
                    values: post.to_vec(),
                    tolerance: 0.05,
                    validated: r.T_validated,
                })
            })
            .collect();
        steps.push(GuideStep {
            id: p.id,
            group: "App. B.2",
            title: p.label,
            description: format!(
                "Report App. B.2, PADSCO printout of case {}: 1σ attitude error per axis after each \
                 star update (roll / pitch / yaw), drawn as rings on the attitude chart.",
                case.case
            ),
            scenario: p.scenario,
            printed_text: String::new(),
            printed: rows,
            explanation: "Printed to 0.1″: the 1974 mode agrees within 0.05″ on the validated rows; \
                an unvalidated row is an OCR reading whose printed RSS columns disagree with its \
                components."
                .into(),
            b2_case: Some(case.case.clone()),
        });
    }
    for row in &table_3_5::ROWS {
        // The table rounds the program's printout (F5.2 means, E10.3 biases) again: half a
        // unit of the last printed digit plus half a unit of the program's digit.
        let pv =
            |quantity: &str, unit, texts: [&'static str; 3], program_digit: &dyn Fn(f64) -> f64| {
                let parsed = texts.map(table_3_5::parse_printed);
                printed(
                    quantity.into(),
                    unit,
                    texts.join(" / "),
                    parsed.iter().map(|p| p.0).collect(),
                    parsed
                        .iter()
                        .map(|p| p.1 + program_digit(p.0))
                        .fold(0.0, f64::max),
                )
            };
        steps.push(GuideStep {
            id: format!("t35-r{}", row.row),
            group: "Table 3-5",
            title: format!(
                "Table 3-5 row {}: σ_n {}″, σ_v {}, σ_u {:e}",
                row.row, row.sigma_n_arcsec, row.sigma_v, row.sigma_u
            ),
            description: "Report §3.3, Table 3-5 (performance results): the mean attitude σ \
                after settling (6–24 h) and the final gyro-bias σ per axis."
                .into(),
            scenario: table_3_5_scenario(row),
            printed_text: String::new(),
            printed: vec![
                pv(
                    "mean attitude σ after settling",
                    "arcsec",
                    row.attitude_printed,
                    &|_| 0.005,
                ),
                pv(
                    "final gyro-bias σ",
                    "deg/h",
                    row.bias_printed,
                    &|v: f64| 0.5 * 10f64.powi(v.abs().log10().floor() as i32 - 2),
                ),
            ],
            explanation: table_3_5_note(row).into(),
            b2_case: None,
        });
    }
    steps
}

/// The update record of a printed App. B.2 row: same time (printed to 0.1 s) and sequence
/// index; without an index (a double star), the one at that time nearest the printed values.
fn record_of<'a>(
    history: &'a [UpdateRecord],
    t_s: f64,
    idx: Option<usize>,
    post: &[f64],
) -> Option<&'a UpdateRecord> {
    let distance = |r: &UpdateRecord| {
        (0..3)
            .map(|i| (r.post_sigma_arcsec[i] - post[i]).abs())
            .fold(0.0, f64::max)
    };
    history
        .iter()
        .filter(|r| (r.t_s - t_s).abs() <= 0.06 && idx.is_none_or(|i| r.sighting_index + 1 == i))
        .min_by(|a, b| distance(a).total_cmp(&distance(b)))
}

fn row(printed: PrintedValue, computed: Vec<Option<f64>>) -> GuideRow {
    let difference: Vec<Option<f64>> = computed
        .iter()
        .zip(&printed.values)
        .map(|(c, p)| c.map(|c| c - p))
        .collect();
    let agrees = difference
        .iter()
        .all(|d| d.is_some_and(|d| d.abs() <= printed.tolerance + 1e-9));
    GuideRow {
        printed,
        computed,
        difference,
        agrees,
    }
}

impl api::Pads {
    /// Step `step_id`'s printed values beside those computed for the scenario `text`.
    pub fn guide_compare(&self, step_id: &str, text: &str) -> Result<GuideComparison, ApiError> {
        let steps = guide_steps();
        let step = steps.iter().find(|s| s.id == step_id).ok_or_else(|| {
            ApiError::Argument(pads_core::error::ScenarioError::new(
                "step",
                step_id,
                "a step id of guideSteps()",
                "unknown guide step",
            ))
        })?;
        let a = self.analysis(text)?;
        let rows: Vec<GuideRow> = match step.group {
            "Table 3-1" => step
                .printed
                .iter()
                .map(|p| {
                    let v = if p.unit == "deg" {
                        a.availability.gaps.max_deg
                    } else {
                        a.availability.sightings.len() as f64
                    };
                    row(p.clone(), vec![Some(v)])
                })
                .collect(),
            "App. B.2" => {
                let c = a.covariance()?;
                let case = b2::cases()
                    .iter()
                    .find(|c| Some(&c.case) == step.b2_case.as_ref());
                let printed_rows = case.map(|c| c.rows.iter().filter(|r| r.post().is_some()));
                printed_rows
                    .into_iter()
                    .flatten()
                    .zip(&step.printed)
                    .map(|(r, p)| {
                        let rec = record_of(&c.history, r.t, r.idx, &p.values);
                        row(
                            p.clone(),
                            (0..3)
                                .map(|i| rec.map(|x| x.post_sigma_arcsec[i]))
                                .collect(),
                        )
                    })
                    .collect()
            }
            _ => {
                let c = a.covariance()?;
                step.printed
                    .iter()
                    .map(|p| {
                        let v = if p.unit == "deg/h" {
                            c.final_bias_sigma_deg_per_h
                        } else {
                            c.performance.mean_sigma_arcsec
                        };
                        row(p.clone(), v.iter().map(|x| Some(*x)).collect())
                    })
                    .collect()
            }
        };
        let agreeing = rows.iter().filter(|r| r.agrees).count();
        let explanation = if agreeing == rows.len() {
            String::new()
        } else {
            step.explanation.clone()
        };
        Ok(GuideComparison {
            step: step.id.clone(),
            rows,
            agreeing,
            explanation,
        })
    }
}

/// One input of the report's cases beside the document's.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct ReportInput {
    /// The input ("star catalog", "orbit", …).
    pub input: &'static str,
    /// Document path of the control.
    pub path: &'static str,
    /// What the report used.
    pub report: String,
    /// What the document uses (resolved).
    pub current: String,
    /// Whether they are the same.
    pub same: bool,
    /// Set by "use the report's catalog, orbit and season".
    pub one_click: bool,
}

/// The report's inputs beside the document's, and the document with the report's catalog,
/// orbit and season.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct ReportInputs {
    /// Every input the report's App. B.2 / Table 3-5 baseline fixes.
    pub inputs: Vec<ReportInput>,
    /// The document with the 1974 fidelity, the report's star list, its GEO constants and its
    /// season (spring, or the document's own when it is one of Table 3-1's seasons).
    pub document: Scenario,
}

fn deg(v: f64) -> String {
    format!("{v}°")
}

/// The report's inputs beside the scenario `text`'s (resolved) values.
pub fn report_inputs(text: &str) -> Result<ReportInputs, ApiError> {
    let scenario = api::parse(text)?;
    let r = scenario.resolve()?;
    let t = &r.tracker;
    let geo = Orbit::geo1974();
    let season = r.epoch.is_none() && [0.0, 90.0, 270.0].contains(&r.sun_longitude_deg);
    let mut inputs = vec![
        ReportInput {
            input: "star catalog",
            path: "catalog",
            report: "the report's own list (S-20 magnitudes)".into(),
            current: serde_json::to_value(r.catalog)
                .ok()
                .and_then(|v| v.as_str().map(String::from))
                .unwrap_or_default(),
            same: r.catalog == CatalogName::Seed1974,
            one_click: true,
        },
        ReportInput {
            input: "orbit",
            path: "orbit.preset",
            report: format!(
                "geosynchronous, equatorial, 1974 constants (radius {:.1} km)",
                geo.radius_km
            ),
            current: format!(
                "radius {:.1} km, inclination {}",
                r.orbit.radius_km,
                deg(r.orbit.inclination_deg)
            ),
            same: r.orbit == geo,
            one_click: true,
        },
        ReportInput {
            input: "season",
            path: "sun_longitude_deg",
            report: "sun ecliptic longitude 0° (spring; Table 3-1 also 90°, 270°), no date".into(),
            current: match &r.epoch {
                Some(_) => "a date (sun, moon, precession)".into(),
                None => format!("sun longitude {}", deg(r.sun_longitude_deg)),
            },
            same: season,
            one_click: true,
        },
    ];
    let rep = |input, path, report: String, current: String| ReportInput {
        same: report == current,
        input,
        path,
        report,
        current,
        one_click: false,
    };
    inputs.push(rep(
        "boresight",
        "tracker.boresight",
        deg(-90.0),
        deg(t.boresight_deg),
    ));
    inputs.push(rep(
        "gimbal limits",
        "tracker.gimbal_max_deg",
        format!("{} … {}", deg(-45.0), deg(45.0)),
        format!("{} … {}", deg(t.gimbal_min_deg), deg(t.gimbal_max_deg)),
    ));
    inputs.push(rep(
        "magnitude limit",
        "tracker.mag_limit",
        "3.5".into(),
        format!("{}", t.mag_limit),
    ));
    inputs.push(rep(
        "tracker noise",
        "tracker.noise_arcsec",
        "3″".into(),
        format!("{}″", t.noise_along_scan_arcsec),
    ));
    let mut doc = serde_json::to_value(&scenario).map_err(|e| {
        ApiError::Argument(pads_core::error::ScenarioError::new(
            "scenario",
            "",
            "a scenario",
            e.to_string(),
        ))
    })?;
    if let Some(m) = doc.as_object_mut() {
        m.insert("fidelity".into(), "seed1974".into());
        m.insert("catalog".into(), "seed1974".into());
        m.insert("orbit".into(), serde_json::json!({"preset": "geo1974"}));
        m.remove("epoch_utc");
        if !season {
            m.insert("sun_longitude_deg".into(), 0.0.into());
        }
        if let Some(tr) = m.get_mut("tracker").and_then(|t| t.as_object_mut()) {
            tr.remove("moon_exclusion_deg");
        }
    }
    Ok(ReportInputs {
        inputs,
        document: api::parse(&doc.to_string())?,
    })
}

#[wasm_bindgen]
impl Pads {
    /// The "Reproduce the report" guide: Table 3-1 rows, App. B.2 cases, Table 3-5 rows, each
    /// a scenario with its printed values.
    #[wasm_bindgen(js_name = guideSteps, unchecked_return_type = "GuideStep[]")]
    pub fn guide_steps(&self) -> Result<JsValue, JsValue> {
        crate::call(|| Ok(Box::new(guide_steps())))
    }

    /// A guide step's printed values beside those computed for `scenario` (normally the
    /// step's own document), with the differences and the core's explanation.
    #[wasm_bindgen(js_name = guideCompare, unchecked_return_type = "GuideComparison")]
    pub fn guide_compare(
        &self,
        step: &str,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        crate::call(|| {
            Ok(Box::new(
                self.inner
                    .guide_compare(step, &crate::scenario_text(&scenario)?)?,
            ))
        })
    }

    /// Which inputs the report used beside the scenario's, and the scenario with the report's
    /// catalog, orbit and season (the 1974 mode's one-click).
    #[wasm_bindgen(js_name = reportInputs, unchecked_return_type = "ReportInputs")]
    pub fn report_inputs(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
    ) -> Result<JsValue, JsValue> {
        crate::call(|| Ok(Box::new(report_inputs(&crate::scenario_text(&scenario)?)?)))
    }
}

#[cfg(test)]
mod tests {
    //! Compared: each step's printed values with the core's transcription (Table 3-1 rows,
    //! the B.2 fixture, Table 3-5), and the guide's computed values with the core's own
    //! recomputation of the same cases, at the printed precision.
    use super::*;

    #[test]
    fn steps_cover_every_printed_case_and_resolve() {
        let s = guide_steps();
        let count = |g: &str| s.iter().filter(|x| x.group == g).count();
        assert_eq!(count("Table 3-1"), table_3_1::printed_cases().len());
        assert_eq!(count("App. B.2"), b2::cases().len());
        assert_eq!(count("Table 3-5"), table_3_5::ROWS.len());
        for x in &s {
            x.scenario
                .resolve()
                .unwrap_or_else(|e| panic!("{}: {e}", x.id));
        }
        // The B.2 steps' printed values are the fixture's post-update rows, in order.
        for (step, case) in s.iter().filter(|x| x.group == "App. B.2").zip(b2::cases()) {
            let fixture: Vec<Vec<f64>> = case
                .rows
                .iter()
                .filter_map(|r| r.post())
                .map(|p| p.to_vec())
                .collect();
            let printed: Vec<Vec<f64>> = step.printed.iter().map(|p| p.values.clone()).collect();
            assert_eq!(printed, fixture, "{}", step.id);
        }
    }

    /// The last Table 3-1 row (S ±45°, 3.5, spring) and Table 3-5 row 8 agree with the printed
    /// values (the core's tests say these are reproduced exactly).
    #[test]
    fn reproduced_rows_agree() {
        let pads = api::Pads::new();
        let steps = guide_steps();
        for id in ["t31-s-3.5-45-spring", "t35-r8"] {
            let step = steps.iter().find(|s| s.id == id).unwrap();
            let text = serde_json::to_string(&step.scenario).unwrap();
            let c = pads.guide_compare(id, &text).unwrap();
            assert_eq!(c.agreeing, c.rows.len(), "{id}: {c:?}");
            assert!(c.explanation.is_empty());
        }
    }

    /// The one-click on a 1974-mode document with Hipparcos and a date gives the report's
    /// catalog, orbit and spring, and the printed 104 sightings.
    #[test]
    fn one_click_gives_the_reports_inputs() {
        let text = r#"{"fidelity": "seed1974", "catalog": "hipparcos", "orbit": {"preset": "geo"},
            "epoch_utc": "2026-06-01T00:00:00Z"}"#;
        let before = report_inputs(text).unwrap();
        assert!(
            before
                .inputs
                .iter()
                .filter(|i| i.one_click)
                .all(|i| !i.same)
        );
        let doc = serde_json::to_string(&before.document).unwrap();
        let after = report_inputs(&doc).unwrap();
        assert!(after.inputs.iter().all(|i| i.same), "{:?}", after.inputs);
        let a = api::Pads::new().analysis(&doc).unwrap();
        assert_eq!(a.availability.sightings.len(), 104);
    }
}
