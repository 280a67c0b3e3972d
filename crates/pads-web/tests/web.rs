//! The wasm API in a browser (headless Chromium), against the native build of the same core.
//!
//! What is compared with what: for three scenarios (the default baseline with Hipparcos, the
//! report's App. B.2 case in 1974 fidelity, and a dated LEO run with precession, moon exclusion,
//! earth margin and a cross-scan field of view) the JSON the wasm `availability()` and
//! `covariance()` return, and the SVG `skyMapSvg()` / `gapChartSvg()` return, against the native
//! `pads availability` / `pads covariance` / `pads chart` output for the same file (written by `scripts/test-wasm.sh` into
//! `$PADS_NATIVE_REFERENCE_DIR` before this suite is compiled). Integers, strings and structure
//! must match exactly; floating-point values to 1e-12 relative plus 1e-11 absolute (the wasm
//! build's sin/cos/atan2
//! come from Rust's libm, the native one's from the C library: they may differ in the last
//! bit, and a value here passes through at most a few such calls). The charts must be
//! byte-identical: the fixed text metrics make layout independent of the platform, and pixel
//! coordinates are integers.
//!
//! The Monte-Carlo (`montecarlo()`, 50 runs, seed 3, of `tests/montecarlo/scenario.json`) against
//! `pads montecarlo` with the same runs and seed, to the same tolerance, and its chart against
//! the same API built natively (byte-identical); a scenario on a user catalog
//! (`tests/user-catalog/`, loaded with `loadUserCatalog()`) against `pads availability
//! --catalog-csv`; the tracker comparison (`compareTrackers()`) of the baseline against `pads
//! compare`, and its chart against the API built natively; a trade study
//! (`tests/trade/study.json`: gimbal freedom × gyro preset on the baseline, one invalid point)
//! — every point of `trade()`, split in two pieces as the page's worker pool splits it, against
//! `pads trade --definition` (metrics to the tolerance above, the invalid point's error exactly),
//! its chart against `pads chart trade` (byte-identical) and the chart's pick at each point.
//!
//! Errors: every invalid input throws a JS `Error` (not a trap) whose `field`, `value` and
//! `allowed` properties name the offending field.
#![cfg(target_arch = "wasm32")]

use serde_json::Value;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

macro_rules! reference {
    ($file:literal) => {
        include_str!(concat!(env!("PADS_NATIVE_REFERENCE_DIR"), "/", $file))
    };
}

const SCENARIOS: [(&str, &str, &str, &str, &str); 3] = [
    (
        "baseline",
        include_str!("scenarios/baseline.json"),
        reference!("baseline.availability.json"),
        reference!("baseline.sky.svg"),
        reference!("baseline.gaps.svg"),
    ),
    (
        "report-b2",
        include_str!("scenarios/report-b2.json"),
        reference!("report-b2.availability.json"),
        reference!("report-b2.sky.svg"),
        reference!("report-b2.gaps.svg"),
    ),
    (
        "leo-dated",
        include_str!("scenarios/leo-dated.json"),
        reference!("leo-dated.availability.json"),
        reference!("leo-dated.sky.svg"),
        reference!("leo-dated.gaps.svg"),
    ),
];

/// Absolute floor of the float tolerance: angles (≤ 360°) and their differences (gaps) carry an
/// absolute error of a few ulps of 360 (5.7e-14 each) when a libm result differs in the last bit.
const ABS_TOL: f64 = 1e-11;

/// Chart size used for the references (scripts/test-wasm.sh).
const WIDTH: f64 = 800.0;
const HEIGHT: f64 = 450.0;

fn scenario_object(text: &str) -> JsValue {
    js_sys::JSON::parse(text).expect("scenario file is JSON")
}

fn to_json(v: &JsValue) -> Value {
    let text: String = js_sys::JSON::stringify(v).expect("result is JSON").into();
    serde_json::from_str(&text).expect("result parses")
}

/// Compares two JSON documents; floats to 1e-12 relative (see the header).
fn assert_same(path: &str, wasm: &Value, native: &Value) {
    match (wasm, native) {
        (Value::Number(a), Value::Number(b)) => {
            if let (Some(a), Some(b)) = (a.as_i64(), b.as_i64()) {
                assert_eq!(a, b, "{path}");
                return;
            }
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            let tol = 1e-12 * a.abs().max(b.abs()) + ABS_TOL;
            assert!((a - b).abs() <= tol, "{path}: wasm {a} vs native {b}");
        }
        (Value::Object(a), Value::Object(b)) => {
            let ka: Vec<&String> = a.keys().collect();
            let kb: Vec<&String> = b.keys().collect();
            assert_eq!(ka, kb, "{path}: keys");
            for (k, v) in a {
                assert_same(&format!("{path}.{k}"), v, &b[k]);
            }
        }
        (Value::Array(a), Value::Array(b)) => {
            assert_eq!(a.len(), b.len(), "{path}: length");
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                assert_same(&format!("{path}[{i}]"), x, y);
            }
        }
        _ => assert_eq!(wasm, native, "{path}"),
    }
}

/// Where the largest gap starts may legitimately differ when two gaps tie to the last bits (the
/// 1974 list's sightings give exact ties): the wasm's choice must be one of the native run's
/// largest gaps. The two fields are then removed from the exact comparison.
fn check_largest_gap(name: &str, wasm: &mut Value, native: &mut Value) {
    let w = wasm["gaps"]["max_start_deg"]
        .as_f64()
        .expect("a largest gap");
    let max = native["gaps"]["max_deg"].as_f64().expect("a largest gap");
    let tied = native["sightings"].as_array().unwrap().iter().any(|s| {
        let a = s["orbit_angle_deg"].as_f64().unwrap();
        let g = s["gap_after_deg"].as_f64().unwrap();
        (a - w).abs() <= 1e-12 * a.abs() + ABS_TOL && (g - max).abs() <= 1e-12 * max + ABS_TOL
    });
    assert!(
        tied,
        "{name}: the wasm's largest gap starts at {w}°, not a largest native gap"
    );
    for doc in [wasm, native] {
        let gaps = doc["gaps"].as_object_mut().unwrap();
        gaps.remove("max_start_deg");
        gaps.remove("max_end_deg");
    }
}

#[wasm_bindgen_test]
fn availability_equals_the_native_core() {
    let pads = pads_web::Pads::new();
    for (name, scenario, native, _, _) in SCENARIOS {
        let wasm = pads
            .availability(scenario_object(scenario))
            .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let mut native: Value = serde_json::from_str(native).expect("native reference parses");
        let mut wasm = to_json(&wasm);
        check_largest_gap(name, &mut wasm, &mut native);
        assert!(
            !native["sightings"].as_array().unwrap().is_empty(),
            "{name}: a reference without sightings would compare nothing"
        );
        assert_same(name, &wasm, &native);
    }
}

/// `kindAvailability` is `pads availability` for every tracker kind: the single gimbal's result
/// (as `availability`), each fixed head's availability and outages, the two-axis update slots.
#[wasm_bindgen_test]
fn kind_availability_equals_the_cli() {
    let pads = pads_web::Pads::new();
    let (name, scenario, native, _, _) = SCENARIOS[0];
    let mut wasm = to_json(&pads.kind_availability(scenario_object(scenario)).unwrap());
    let mut native: Value = serde_json::from_str(native).unwrap();
    check_largest_gap(name, &mut wasm, &mut native);
    assert_same(name, &wasm, &native);
    let kinds = [
        (
            "fixed-head",
            include_str!("kinds/fixed-head.json"),
            reference!("kind-fixed-head.availability.json"),
        ),
        (
            "two-axis",
            include_str!("kinds/two-axis.json"),
            reference!("kind-two-axis.availability.json"),
        ),
    ];
    for (name, scenario, native) in kinds {
        let wasm = pads
            .kind_availability(JsValue::from_str(scenario))
            .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let native: Value = serde_json::from_str(native).expect("native reference parses");
        assert!(
            native.get("sightings").is_none(),
            "{name}: the kind's own result, not the single gimbal's"
        );
        assert_ne!(native.to_string().len(), 2, "{name}: an empty reference");
        assert_same(name, &to_json(&wasm), &native);
    }
}

/// The 24 h covariance run (per-update σ, dense history, performance measures, final bias σ).
#[wasm_bindgen_test]
fn covariance_equals_the_native_core() {
    let pads = pads_web::Pads::new();
    let references = [
        reference!("baseline.covariance.json"),
        reference!("report-b2.covariance.json"),
        reference!("leo-dated.covariance.json"),
    ];
    for ((name, scenario, _, _, _), native) in SCENARIOS.iter().zip(references) {
        let wasm = pads
            .covariance(scenario_object(scenario))
            .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let native: Value = serde_json::from_str(native).expect("native reference parses");
        assert!(
            native["updates"].as_u64().unwrap() > 0,
            "{name}: a run without updates"
        );
        assert_same(name, &to_json(&wasm), &native);
    }
}

#[wasm_bindgen_test]
fn scenario_text_and_object_give_the_same_result() {
    let pads = pads_web::Pads::new();
    let (_, scenario, _, _, _) = SCENARIOS[1];
    let a = pads.availability(JsValue::from_str(scenario)).unwrap();
    let b = pads.availability(scenario_object(scenario)).unwrap();
    assert_eq!(to_json(&a), to_json(&b));
}

#[wasm_bindgen_test]
fn charts_are_byte_identical_to_the_native_ones() {
    let pads = pads_web::Pads::new();
    for (name, scenario, _, sky, gaps) in SCENARIOS {
        let s = scenario_object(scenario);
        let wasm_sky = pads.sky_map_svg(s.clone(), WIDTH, HEIGHT).unwrap();
        assert_same_svg(name, "sky map", &wasm_sky, sky);
        let wasm_gaps = pads.gap_chart_svg(s, WIDTH, HEIGHT).unwrap();
        assert_same_svg(name, "gap chart", &wasm_gaps, gaps);
    }
    // The covariance and gyro charts draw many more floats (log axes, σ(t) samples).
    let more = [
        (
            0,
            reference!("baseline.attitude.svg"),
            reference!("baseline.gyro.svg"),
        ),
        (
            1,
            reference!("report-b2.attitude.svg"),
            reference!("report-b2.gyro.svg"),
        ),
        (
            2,
            reference!("leo-dated.attitude.svg"),
            reference!("leo-dated.gyro.svg"),
        ),
    ];
    for (i, attitude, gyro) in more {
        let (name, scenario, _, _, _) = SCENARIOS[i];
        let s = scenario_object(scenario);
        let wasm = pads.attitude_history_svg(s.clone(), WIDTH, HEIGHT).unwrap();
        assert_same_svg(name, "attitude chart", &wasm, attitude);
        let wasm = pads.gyro_curve_svg(s, WIDTH, HEIGHT).unwrap();
        assert_same_svg(name, "gyro chart", &wasm, gyro);
    }
}

fn assert_same_svg(name: &str, chart: &str, wasm: &str, native: &str) {
    // The CLI prints the SVG and a newline.
    let native = native.strip_suffix('\n').unwrap_or(native);
    if wasm != native {
        let (i, (w, n)) = wasm
            .lines()
            .zip(native.lines())
            .enumerate()
            .find(|(_, (w, n))| w != n)
            .unwrap_or((0, ("(length)", "(length)")));
        panic!(
            "{name}: {chart} differs at line {}:\nwasm   {w}\nnative {n}",
            i + 1
        );
    }
}

fn error_property(e: &JsValue, key: &str) -> Option<String> {
    js_sys::Reflect::get(e, &JsValue::from_str(key))
        .ok()
        .and_then(|v| v.as_string())
}

fn expect_js_error(result: Result<JsValue, JsValue>, field: &str) -> JsValue {
    let e = result.expect_err("invalid input must throw");
    assert!(e.is_instance_of::<js_sys::Error>(), "a JS Error, not {e:?}");
    assert_eq!(error_property(&e, "field").as_deref(), Some(field));
    assert!(error_property(&e, "allowed").is_some_and(|a| !a.is_empty()));
    assert!(error_property(&e, "value").is_some());
    let message: String = e.unchecked_ref::<js_sys::Error>().message().into();
    assert!(message.contains(field), "{message}");
    e
}

#[wasm_bindgen_test]
fn errors_are_js_errors_naming_the_field() {
    let pads = pads_web::Pads::new();
    let bad_range = scenario_object(r#"{"tracker": {"gimbal_max_deg": 500}}"#);
    let e = expect_js_error(pads.availability(bad_range), "tracker.gimbal_max_deg");
    assert_eq!(error_property(&e, "value").as_deref(), Some("500.0"));
    assert_eq!(
        error_property(&e, "allowed").as_deref(),
        Some("−180 ≤ x ≤ 180 deg")
    );
    assert_eq!(error_property(&e, "kind").as_deref(), Some("validation"));

    let unknown = scenario_object(r#"{"tracker": {"gimbal_maximum_deg": 30}}"#);
    expect_js_error(pads.availability(unknown), "tracker.gimbal_maximum_deg");

    let wrong_type = scenario_object(r#"{"orbit": {"inclination_deg": "steep"}}"#);
    expect_js_error(pads.availability(wrong_type), "orbit.inclination_deg");

    let size = pads
        .sky_map_svg(scenario_object("{}"), 10.0, 400.0)
        .map(JsValue::from);
    expect_js_error(size, "chart.width_px");

    let v = pads_web::validate(scenario_object(r#"{"tracker": {"mag_limit": 99}}"#)).unwrap();
    let v = to_json(&v);
    assert_eq!(v["valid"], Value::Bool(false));
    assert_eq!(v["errors"][0]["field"], "tracker.mag_limit");
}

#[wasm_bindgen_test]
fn the_default_document_round_trips() {
    let pads = pads_web::Pads::new();
    let d = pads_web::default_scenario().unwrap();
    let v = to_json(&pads_web::validate(d.clone()).unwrap());
    assert_eq!(v["valid"], Value::Bool(true));
    let a = to_json(&pads.availability(d).unwrap());
    let b = to_json(&pads.availability(JsValue::UNDEFINED).unwrap());
    assert_eq!(a, b, "the default document is the default scenario");
}

/// Calibration on the page (`calibration()` of `tests/calibration/scenario.json`: a roll and a
/// negative-rate pitch manoeuvre) against `pads calibration --format json`: every number to the
/// tolerance above, except the information's eigenvalues, compared on the scale of the largest
/// (those of the null space are its round-off by design), and the time of the best σ ratio of a
/// barely determined state (ratio > 0.99, flat over the run); the chart from that result draws.
#[wasm_bindgen_test]
fn calibration_equals_the_native_cli() {
    let pads = pads_web::Pads::new();
    let scenario = scenario_object(include_str!("calibration/scenario.json"));
    let mut native: Value =
        serde_json::from_str(reference!("calibration.json")).expect("native reference parses");
    let calls = std::rc::Rc::new(std::cell::RefCell::new(Vec::new()));
    let seen = calls.clone();
    let progress = wasm_bindgen::closure::Closure::<dyn FnMut(f64, f64)>::new(move |d, t| {
        seen.borrow_mut().push((d, t));
    });
    let r = pads
        .calibration(
            scenario.clone(),
            JsValue::UNDEFINED,
            progress.as_ref().clone(),
        )
        .unwrap_or_else(|e| panic!("{e:?}"));
    let mut wasm = to_json(&r);
    // Progress over the run's sightings (updated or skipped inside a manoeuvre): from 0 to
    // all of them, never backwards, with fractions on the way.
    {
        let calls = calls.borrow();
        let planned = wasm["updates"].as_f64().unwrap()
            + wasm["skipped_sightings"].as_array().unwrap().len() as f64;
        assert_eq!(calls.first(), Some(&(0.0, planned)), "{calls:?}");
        assert_eq!(calls.last(), Some(&(planned, planned)), "{calls:?}");
        assert!(calls.windows(2).all(|w| w[0].0 < w[1].0), "{calls:?}");
        assert!(
            calls.len() > 2 && calls.len() <= 102,
            "{} calls",
            calls.len()
        );
    }
    // A progress callback returning false cancels (another history size: not the cached one).
    let stop = wasm_bindgen::closure::Closure::<dyn FnMut(f64, f64) -> bool>::new(|d, _| d == 0.0);
    let e = pads
        .calibration(scenario, JsValue::from_f64(10.0), stop.as_ref().clone())
        .unwrap_err();
    assert_eq!(error_property(&e, "kind").as_deref(), Some("cancelled"));
    assert_eq!(native["config"]["maneuvers"].as_array().unwrap().len(), 2);
    let eig = |v: &mut Value| -> Vec<f64> {
        let e = v["information"]["scaled_eigenvalues"].take();
        e.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (we, ne) = (eig(&mut wasm), eig(&mut native));
    // A barely determined state's σ ratio is flat to 1 % over the run: the time of its
    // smallest value is decided by round-off (its value is compared).
    for v in [&mut wasm, &mut native] {
        for s in v["states"].as_array_mut().unwrap() {
            if s["best_sigma_ratio"].as_f64().unwrap() > 0.99 {
                s.as_object_mut().unwrap().remove("best_ratio_t_s");
            }
        }
    }
    assert_eq!(we.len(), 18);
    let largest = ne.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (i, (a, b)) in we.iter().zip(&ne).enumerate() {
        assert!(
            (a - b).abs() <= 1e-12 * largest + ABS_TOL,
            "eigenvalue {i}: wasm {a} vs native {b}"
        );
    }
    assert_same("calibration", &wasm, &native);
    let svg = pads
        .calibration_chart_svg(r, WIDTH, HEIGHT)
        .unwrap_or_else(|e| panic!("{e:?}"));
    assert!(
        svg.contains("2 manoeuvre(s)"),
        "{}",
        &svg[..200.min(svg.len())]
    );
}

#[wasm_bindgen_test]
fn montecarlo_equals_the_native_core() {
    let pads = pads_web::Pads::new();
    let scenario = scenario_object(include_str!("montecarlo/scenario.json"));
    let native: Value =
        serde_json::from_str(reference!("montecarlo.json")).expect("native reference parses");
    assert!(
        !native["updates"].as_array().unwrap().is_empty(),
        "a Monte-Carlo without updates would compare nothing"
    );
    let calls = std::rc::Rc::new(std::cell::RefCell::new(Vec::new()));
    let seen = calls.clone();
    let progress = wasm_bindgen::closure::Closure::<dyn FnMut(f64, f64)>::new(move |d, t| {
        seen.borrow_mut().push((d, t));
    });
    let wasm = pads
        .montecarlo(scenario.clone(), 50.0, 3.0, progress.as_ref().clone())
        .unwrap_or_else(|e| panic!("{e:?}"));
    assert_same("montecarlo", &to_json(&wasm), &native);
    // Every run is reported (the worker thins them to one message per 50 ms).
    let every_run: Vec<(f64, f64)> = (0..=50).map(|k| (k as f64, 50.0)).collect();
    assert_eq!(*calls.borrow(), every_run);
    let svg = pads
        .montecarlo_chart_svg(scenario.clone(), 50.0, 3.0, WIDTH, HEIGHT)
        .unwrap();
    assert_same_svg(
        "montecarlo",
        "Monte-Carlo chart",
        &svg,
        reference!("montecarlo.svg"),
    );
    // A progress callback returning false cancels; bad arguments name the rule.
    let stop = wasm_bindgen::closure::Closure::<dyn FnMut(f64, f64) -> bool>::new(|_, _| false);
    let e = pads
        .montecarlo(scenario.clone(), 60.0, 3.0, stop.as_ref().clone())
        .unwrap_err();
    assert_eq!(error_property(&e, "kind").as_deref(), Some("cancelled"));
    expect_js_error(
        pads.montecarlo(scenario, 1.0, 3.0, JsValue::UNDEFINED),
        "montecarlo.runs",
    );
}

#[wasm_bindgen_test]
fn a_user_catalog_gives_the_native_result() {
    let pads = pads_web::Pads::new();
    let scenario = scenario_object(include_str!("user-catalog/scenario.json"));
    let e = pads.availability(scenario.clone()).unwrap_err();
    assert_eq!(
        error_property(&e, "kind").as_deref(),
        Some("no_user_catalog")
    );
    let info = pads
        .load_user_catalog(include_str!("user-catalog/stars.csv"), "stars")
        .unwrap_or_else(|e| panic!("{e:?}"));
    assert_eq!(to_json(&info)["star_count"], 250);
    let mut native: Value =
        serde_json::from_str(reference!("user-catalog.availability.json")).expect("parses");
    let mut wasm = to_json(&pads.availability(scenario.clone()).unwrap());
    assert!(!native["sightings"].as_array().unwrap().is_empty());
    check_largest_gap("user-catalog", &mut wasm, &mut native);
    assert_same("user-catalog", &wasm, &native);
    // A bad cell: line, column and value on the Error.
    let e = pads
        .load_user_catalog("ra_deg,dec_deg,vmag\n1,2,3\n1,-91,3\n", "bad")
        .unwrap_err();
    assert_eq!(error_property(&e, "kind").as_deref(), Some("catalog"));
    assert_eq!(error_property(&e, "column").as_deref(), Some("dec_deg"));
    assert_eq!(error_property(&e, "value").as_deref(), Some("-91"));
    let line = js_sys::Reflect::get(&e, &JsValue::from_str("line")).unwrap();
    assert_eq!(line.as_f64(), Some(3.0));
    pads.clear_user_catalog();
    assert!(pads.user_catalog().unwrap().is_null());
    let e = pads.availability(scenario).unwrap_err();
    assert_eq!(
        error_property(&e, "kind").as_deref(),
        Some("no_user_catalog")
    );
}

#[wasm_bindgen_test]
fn oversized_and_deeply_nested_text_is_refused() {
    let pads = pads_web::Pads::new();
    let deep = format!("{{\"name\": {}1{}}}", "[".repeat(40), "]".repeat(40));
    let e = pads_web::check_scenario_text(&deep).unwrap_err();
    let message: String = e.unchecked_ref::<js_sys::Error>().message().into();
    assert!(message.contains("at most 32 nested"), "{message}");
    let e = pads.availability(JsValue::from_str(&deep)).unwrap_err();
    assert_eq!(
        error_property(&e, "reason").as_deref(),
        Some("scenario file nested too deeply")
    );
    let limits = to_json(&pads_web::input_limits().unwrap());
    assert_eq!(limits["json_depth"], 32);
}

#[wasm_bindgen_test]
fn compare_trackers_equals_the_native_core() {
    let pads = pads_web::Pads::new();
    let (_, scenario, _, _, _) = SCENARIOS[0];
    let s = scenario_object(scenario);
    let native: Value = serde_json::from_str(reference!("compare.json")).expect("parses");
    assert_eq!(native["kinds"].as_array().unwrap().len(), 3);
    let wasm = pads
        .compare_trackers(s.clone())
        .unwrap_or_else(|e| panic!("{e:?}"));
    assert_same("compare", &to_json(&wasm), &native);
    let svg = pads.compare_chart_svg(s, WIDTH, HEIGHT).unwrap();
    assert_same_svg(
        "baseline",
        "comparison chart",
        &svg,
        reference!("compare.svg"),
    );
}

#[wasm_bindgen_test]
fn trade_points_equal_the_native_core() {
    let pads = pads_web::Pads::new();
    let study = JsValue::from_str(include_str!("trade/study.json"));
    let native: Value = serde_json::from_str(reference!("trade.json")).expect("parses");
    let native_points = native["points"].as_array().unwrap();
    assert_eq!(native_points.len(), 6);
    assert!(native_points.iter().any(|p| p.get("error").is_some()));
    assert!(native_points.iter().any(|p| p.get("metrics").is_some()));
    // Two pieces, the second first (as two workers of the pool may finish).
    let range = |text: &str| js_sys::JSON::parse(text).unwrap();
    let b = pads
        .trade(
            study.clone(),
            range(r#"{"points": [3, 4, 5]}"#),
            JsValue::UNDEFINED,
        )
        .unwrap();
    let a = pads
        .trade(
            study.clone(),
            range(r#"{"start": 0, "count": 3}"#),
            JsValue::UNDEFINED,
        )
        .unwrap();
    let mut points: Vec<Value> = Vec::new();
    for chunk in [to_json(&a), to_json(&b)] {
        points.extend(chunk["points"].as_array().unwrap().iter().cloned());
    }
    assert_same(
        "trade",
        &Value::Array(points.clone()),
        &Value::Array(native_points.clone()),
    );
    let points_text = serde_json::to_string(&points).unwrap();
    let options = JsValue::from_str(r#"{"metric": "budget_total_arcsec"}"#);
    let svg = pads
        .trade_chart_svg(
            study.clone(),
            JsValue::from_str(&points_text),
            options.clone(),
            WIDTH,
            HEIGHT,
        )
        .unwrap();
    assert_same_svg("trade", "trade chart", &svg, reference!("trade.svg"));
    // The pick: scanning the chart finds every point, each with the native point's metrics.
    let mut seen = std::collections::BTreeSet::new();
    for k in 0..80 {
        for y in [150.0, 250.0, 350.0] {
            let r = pads
                .trade_chart_pick(
                    study.clone(),
                    JsValue::from_str(&points_text),
                    options.clone(),
                    WIDTH,
                    HEIGHT,
                    10.0 * k as f64,
                    y,
                )
                .unwrap();
            if r.is_null() {
                continue;
            }
            let r = to_json(&r);
            let i = r["index"].as_u64().unwrap() as usize;
            seen.insert(i);
            match native_points[i].get("metrics") {
                Some(m) => assert_same("pick", &r["metrics"], m),
                None => assert_eq!(r["error"]["field"], native_points[i]["error"]["field"]),
            }
        }
    }
    assert_eq!(seen.len(), 6, "{seen:?}");
}

/// The interactive charts: `chart()` of every chart gives the SVG (byte-identical), layout and
/// `pickChart()` readouts (at 3 × 3 points per panel, to the float tolerance above) of the API
/// built natively (`examples/native_pick.rs`).
#[wasm_bindgen_test]
fn interactive_charts_equal_the_native_ones() {
    let pads = pads_web::Pads::new();
    let (_, scenario, _, _, _) = SCENARIOS[0];
    let s = scenario_object(scenario);
    let native: Value = serde_json::from_str(reference!("charts.json")).expect("parses");
    let view = JsValue::from_str(
        r#"{"width": 800, "height": 450, "days": 3, "runs": 10, "seed": 3, "gyro_rate_hz": 2}"#,
    );
    // The simulation chart is left out: its figures differ from the native build's by up to
    // ~1e-10 relative (libm's last bits carried through the EKF), more than this check's 1e-12;
    // tests/e2e/simulation.test.mjs compares them (and the attitude chart's trace) with the CLI
    // to 1e-9.
    for name in pads_web::charts::CHART_NAMES
        .into_iter()
        .filter(|n| *n != "simulation")
    {
        let n = &native[name];
        let d = to_json(
            &pads
                .chart(name, s.clone(), view.clone())
                .unwrap_or_else(|e| panic!("{name}: {e:?}")),
        );
        assert_same_svg(
            "baseline",
            name,
            d["svg"].as_str().unwrap(),
            // (assert_same_svg drops the newline the CLI prints after the SVG.)
            &format!("{}\n", n["svg"].as_str().unwrap()),
        );
        assert_same(&format!("{name}.layout"), &d["layout"], &n["layout"]);
        let plots: Vec<[f64; 4]> = d["layout"]["panels"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                let r = &p["plot_px"];
                ["left", "top", "width", "height"].map(|k| r[k].as_f64().unwrap())
            })
            .collect();
        let points = pads_web::charts::pick_points(&plots);
        assert_eq!(points.len(), n["picks"].as_array().unwrap().len(), "{name}");
        for (i, (x, y)) in points.into_iter().enumerate() {
            let r = to_json(
                &pads
                    .pick_chart(name, s.clone(), view.clone(), x, y)
                    .unwrap(),
            );
            assert_same(&format!("{name}.picks[{i}]"), &r, &n["picks"][i]);
        }
    }
}
