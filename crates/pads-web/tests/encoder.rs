//! The wasm encoder API in a browser (headless Chromium), against the native build of the same
//! core: for the default document `{}` and a small custom one (`tests/encoder/small.json`), the JSON
//! `encoder()` returns against `pads encoder` for the same document, and the SVG
//! `encoderHistogramSvg()` / `encoderErrorCurveSvg()` return against `pads chart
//! encoder-histogram|encoder-error` (written by `scripts/test-wasm.sh` into
//! `$PADS_NATIVE_REFERENCE_DIR`).
//!
//! Tolerance: integers, strings and structure exactly; floats to 1e-12 relative plus 1e-9
//! absolute. The simulation draws its random numbers from an integer generator and uses
//! `exp`/`ln`/`sin`/`cos`/`atan2`, which come from Rust's libm in wasm and from the C library
//! natively and may differ in the last bit. The readings are whole numbers of pulses, so a
//! last-bit difference could at most move an edge lying exactly on a pulse, which the exact
//! comparison of the histograms' reading counts would show. The absolute floor is set by the
//! fine channel's static error: it is the difference of two electrical angles of up to
//! 256 × 45° = 201 rad (one ulp 2.8e-14 rad), divided by the speed and expressed in mechanical
//! arcsec, so one ulp there is 2.8e-14 / 256 × 206 265 = 2.3e-11″ (observed); 1e-9″ allows ≈ 40.
//! The charts must be byte-identical (fixed text metrics, integer pixel coordinates).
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

const SMALL: &str = include_str!("encoder/small.json");

/// Chart size of the references (scripts/test-wasm.sh).
const WIDTH: f64 = 800.0;
const HEIGHT: f64 = 450.0;

const ABS_TOL: f64 = 1e-9;

fn to_json(v: &JsValue) -> Value {
    let text: String = js_sys::JSON::stringify(v).expect("result is JSON").into();
    serde_json::from_str(&text).expect("result parses")
}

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

fn object(text: &str) -> JsValue {
    js_sys::JSON::parse(text).expect("document is JSON")
}

fn assert_same_svg(name: &str, wasm: &str, native: &str) {
    // The CLI prints the SVG and a newline.
    let native = native.strip_suffix('\n').unwrap_or(native);
    if wasm != native {
        let (i, (w, n)) = wasm
            .lines()
            .zip(native.lines())
            .enumerate()
            .find(|(_, (w, n))| w != n)
            .unwrap_or((0, ("(length)", "(length)")));
        panic!("{name} differs at line {}:\nwasm   {w}\nnative {n}", i + 1);
    }
}

#[wasm_bindgen_test]
fn encoder_result_equals_the_native_core() {
    let pads = pads_web::Pads::new();
    let cases = [
        ("{}", "{}", reference!("encoder-default.json")),
        ("small", SMALL, reference!("encoder-small.json")),
    ];
    for (name, doc, native) in cases {
        let wasm = pads
            .encoder(object(doc))
            .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let native: Value = serde_json::from_str(native).expect("native reference parses");
        let configs = native["configurations"].as_array().unwrap();
        assert_eq!(configs.len(), 5, "{name}: five configurations");
        assert!(
            configs
                .iter()
                .all(|c| c["histogram"].as_array().unwrap().len() > 1),
            "{name}: a reference without spread would compare little"
        );
        assert_same(name, &to_json(&wasm), &native);
    }
    // The custom document is not the default one.
    let small = to_json(&pads.encoder(object(SMALL)).unwrap());
    assert_ne!(small["config"]["readings"], 20000);
}

#[wasm_bindgen_test]
fn encoder_charts_are_byte_identical_to_the_native_ones() {
    let pads = pads_web::Pads::new();
    let cases = [
        (
            "{}",
            "{}",
            reference!("encoder-default.histogram.svg"),
            reference!("encoder-default.error.svg"),
        ),
        (
            "small",
            SMALL,
            reference!("encoder-small.histogram.svg"),
            reference!("encoder-small.error.svg"),
        ),
    ];
    for (name, doc, histogram, error) in cases {
        let h = pads
            .encoder_histogram_svg(object(doc), WIDTH, HEIGHT)
            .unwrap();
        assert_same_svg(&format!("{name}: histogram"), &h, histogram);
        let e = pads
            .encoder_error_curve_svg(JsValue::from_str(doc), WIDTH, HEIGHT)
            .unwrap();
        assert_same_svg(&format!("{name}: error curve"), &e, error);
    }
}

fn error_property(e: &JsValue, key: &str) -> Option<String> {
    js_sys::Reflect::get(e, &JsValue::from_str(key))
        .ok()
        .and_then(|v| v.as_string())
}

#[wasm_bindgen_test]
fn encoder_errors_are_js_errors_naming_the_field() {
    let pads = pads_web::Pads::new();
    let e = pads
        .encoder(object(r#"{"noise": {"vco_period_correlation": 1.5}}"#))
        .expect_err("out of range");
    assert!(e.is_instance_of::<js_sys::Error>());
    assert_eq!(
        error_property(&e, "field").as_deref(),
        Some("noise.vco_period_correlation")
    );
    assert_eq!(error_property(&e, "value").as_deref(), Some("1.5"));
    assert_eq!(error_property(&e, "kind").as_deref(), Some("validation"));
    let rules = to_json(&pads_web::encoder_rules().unwrap());
    let rule = rules
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["field"] == "noise.vco_period_correlation")
        .expect("the rule is listed");
    assert_eq!(
        error_property(&e, "allowed").as_deref(),
        rule["allowed"].as_str()
    );
    let e = pads
        .encoder(object(r#"{"nois": {}}"#))
        .expect_err("unknown field");
    assert_eq!(error_property(&e, "field").as_deref(), Some("nois"));
    let e = pads
        .encoder_histogram_svg(object("{}"), 10.0, HEIGHT)
        .expect_err("too narrow");
    assert_eq!(
        error_property(&e, "field").as_deref(),
        Some("chart.width_px")
    );
}
