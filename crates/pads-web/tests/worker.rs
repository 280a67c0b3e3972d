//! The charts in a dedicated Web Worker (no `window`, no DOM): plotters measures no text through
//! the DOM (pads-charts/src/backend.rs), so the sky map and gap chart draw there, byte-identical
//! to the page's own (compared with the same call on the main thread is not possible from a
//! worker; the native references of tests/web.rs cover identity). What is checked: the calls
//! succeed and give an SVG document of the requested size.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_dedicated_worker);

#[wasm_bindgen_test]
fn charts_draw_in_a_worker() {
    let pads = pads_web::Pads::new();
    let s = JsValue::from_str(r#"{"fidelity": "seed1974"}"#);
    let sky = pads.sky_map_svg(s.clone(), 640.0, 360.0).expect("sky map");
    assert!(
        sky.starts_with(r#"<svg width="640" height="360""#),
        "{}",
        &sky[..60]
    );
    let gaps = pads.gap_chart_svg(s, 640.0, 360.0).expect("gap chart");
    assert!(gaps.contains("104 sightings per orbit"));
}
