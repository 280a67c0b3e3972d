//! The TypeScript declarations (`src/pads.d.ts`, generated from the Rust types by `src/dts.rs`)
//! name every field the API returns: a check from the outputs' side.
//!
//! Compared: every object key of the JSON the API produces for a full scenario document, a
//! validation, an availability result (with sightings and pass durations), the
//! rules and the presets, against the `key:` / `key?:` declarations in the .d.ts text. A field
//! added to the core and not declared fails here.

#![cfg(not(target_arch = "wasm32"))]

use pads_web::api::{self, Pads};
use serde_json::Value;
use std::collections::BTreeSet;

fn keys(v: &Value, out: &mut BTreeSet<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                out.insert(k.clone());
                keys(x, out);
            }
        }
        Value::Array(a) => a.iter().for_each(|x| keys(x, out)),
        _ => {}
    }
}

#[test]
fn typescript_declarations_name_every_field() {
    let dts = include_str!("../src/pads.d.ts");
    let mut all = BTreeSet::new();
    keys(
        &serde_json::to_value(api::default_scenario()).unwrap(),
        &mut all,
    );
    keys(&serde_json::to_value(api::validate("")).unwrap(), &mut all);
    keys(&serde_json::to_value(api::rules()).unwrap(), &mut all);
    keys(
        &serde_json::to_value(pads_web::presets::presets()).unwrap(),
        &mut all,
    );
    let e = Pads::new();
    let scenario = r#"{"catalog": "seed1974", "epoch_utc": "2026-03-20T00:00:00Z",
        "tracker": {"cross_scan_fov_deg": 1}}"#;
    let a = e.analysis(scenario).unwrap();
    assert!(!a.availability.sightings.is_empty());
    keys(&serde_json::to_value(&a.availability).unwrap(), &mut all);
    let c = a.covariance().unwrap();
    assert!(c.dense.is_some());
    keys(&serde_json::to_value(&*c).unwrap(), &mut all);
    keys(
        &serde_json::to_value(&*a.budget().unwrap()).unwrap(),
        &mut all,
    );
    keys(
        &serde_json::to_value(api::gyro_presets()).unwrap(),
        &mut all,
    );
    // Calibration on the page: the result (with a manoeuvre) and the budget rows it feeds.
    let cal = r#"{"filter": {"duration_s": 20000}, "calibration": {"maneuvers":
        [{"start_s": 3000, "axis": "roll", "rate_deg_per_s": 1, "turns": 1}]}}"#;
    let r = e.calibration(cal, 20.0).unwrap();
    assert!(!r.history.is_empty() && !r.config.maneuvers.is_empty());
    keys(&serde_json::to_value(&r).unwrap(), &mut all);
    keys(
        &serde_json::to_value(e.calibration_budget(cal).unwrap()).unwrap(),
        &mut all,
    );
    // The encoder simulator's result and rules (a small run: every key is there at any size).
    let enc = Pads::new();
    let r = enc
        .encoder(r#"{"readings": 200, "phase_sweep_points": 2, "readings_per_phase": 20}"#)
        .unwrap();
    assert!(!r.configurations[0].phase_sweep.is_empty());
    keys(&serde_json::to_value(&*r).unwrap(), &mut all);
    keys(
        &serde_json::to_value(api::encoder_rules()).unwrap(),
        &mut all,
    );
    let doc = pads_core::encoder::EncoderInput::from_json(
        r#"{"counter": {"quantized": true, "clock_hz": 2.8e6}, "noise": {"quiet_amplifier_factor": 5},
        "static_errors": {"curve_points": 3}}"#,
    )
    .unwrap();
    keys(&serde_json::to_value(&doc).unwrap(), &mut all);
    let full = r#"{"budget": {"goal_arcsec": 3.6, "rows": [{"group": "computation", "name": "x",
        "sigma_arcsec": 1, "from_covariance": "tracker_noise", "report_arcsec": 1, "note": "n"}]},
        "gyro": {"preset": "stim300", "angle_white_noise_arcsec": 0.1, "quantization_arcsec": 0.1}}"#;
    keys(
        &serde_json::to_value(api::parse(full).unwrap()).unwrap(),
        &mut all,
    );
    let arw = r#"{"gyro": {"arw_deg_per_sqrt_h": 0.01, "rrw_deg_per_h3_2": 0.001}}"#;
    keys(
        &serde_json::to_value(api::parse(arw).unwrap()).unwrap(),
        &mut all,
    );
    let kinds = r#"{"tracker": {"kind": "two_axis", "encoder": "both_fixes",
        "cross_scan_fov_deg": 1, "measurements_per_pass": 3, "pass_interval_s": 10,
        "two_axis": {"inner_min_deg": -5, "inner_max_deg": 5, "update_period_s": 100,
            "selection": "brightest"},
        "heads": [{"boresight_body": [0, 0, -1], "fov_deg": 10, "mag_limit": 5, "min_stars": 2,
            "nea_cross_arcsec": 1, "nea_roll_arcsec": 5, "update_period_s": 5,
            "sun_exclusion_deg": 30, "earth_margin_deg": 5, "moon_exclusion_deg": 10}]},
        "epoch_utc": "2026-03-20T00:00:00Z"}"#;
    keys(
        &serde_json::to_value(api::parse(kinds).unwrap()).unwrap(),
        &mut all,
    );
    keys(
        &serde_json::to_value(api::validate(kinds)).unwrap(),
        &mut all,
    );
    let bias = r#"{"gyro": {"bias_stability_deg_per_h": 0.01}}"#;
    keys(
        &serde_json::to_value(api::parse(bias).unwrap()).unwrap(),
        &mut all,
    );
    let swept = e.sweep(scenario, 2.0, &mut |_, _| true).unwrap();
    keys(&serde_json::to_value(&*swept).unwrap(), &mut all);
    let summary = pads_core::analysis::FidelitySummary {
        fidelity: pads_core::fidelity::Fidelity::Seed1974,
        scenario: api::default_scenario(),
        catalog: "seed1974".into(),
        count: 0,
        max_gap_deg: 0.0,
        mean_gap_deg: 0.0,
        orbit_period_s: 0.0,
        mean_sigma_arcsec: [0.0; 3],
        final_bias_sigma_deg_per_h: [0.0; 3],
    };
    keys(&serde_json::to_value(summary).unwrap(), &mut all);
    keys(
        &serde_json::to_value(api::input_limits()).unwrap(),
        &mut all,
    );
    keys(
        &serde_json::to_value(&*e.compare_trackers("").unwrap()).unwrap(),
        &mut all,
    );
    let mc = r#"{"fidelity": "seed1974", "filter": {"duration_s": 3000}}"#;
    keys(
        &serde_json::to_value(&*e.montecarlo(mc, 2.0, 1.0).unwrap()).unwrap(),
        &mut all,
    );
    keys(
        &serde_json::to_value(e.montecarlo_size(mc).unwrap()).unwrap(),
        &mut all,
    );
    // Trade studies (every metric, a valid point and an invalid one) and designs compared.
    keys(
        &serde_json::to_value(e.trade_fields("").unwrap()).unwrap(),
        &mut all,
    );
    let study = r#"{"scenario": {"catalog": "seed1974"}, "vary": [
        {"path": "tracker.gimbal_freedom_deg", "values": [45, 0]}]}"#;
    keys(
        &serde_json::to_value(e.trade_plan(study).unwrap()).unwrap(),
        &mut all,
    );
    let chunk = e
        .trade(study, r#"{"start": 0, "count": 2}"#, &mut |_, _| true)
        .unwrap();
    assert!(serde_json::to_string(&chunk).unwrap().contains("\"error\""));
    keys(&serde_json::to_value(&chunk).unwrap(), &mut all);
    // The trade chart's readout of a computed point and of an invalid one.
    let points = serde_json::to_string(&chunk.points).unwrap();
    let options = r#"{"metric": "sightings_per_orbit"}"#;
    let readouts: Vec<_> = (0..80)
        .filter_map(|k| {
            e.trade_chart_pick(
                study,
                &points,
                options,
                800.0,
                450.0,
                10.0 * k as f64,
                250.0,
            )
            .unwrap()
        })
        .collect();
    assert!(readouts.iter().any(|r| r.status == "computed"));
    assert!(readouts.iter().any(|r| r.status == "invalid"));
    for r in &readouts {
        keys(&serde_json::to_value(r).unwrap(), &mut all);
    }
    keys(
        &serde_json::to_value(e.summary(r#"{"catalog": "seed1974"}"#).unwrap()).unwrap(),
        &mut all,
    );
    keys(
        &serde_json::to_value(e.diff("", r#"{"catalog": "seed1974"}"#).unwrap()).unwrap(),
        &mut all,
    );
    // The interactive charts: every chart's drawing (layout) and a readout at the middle of
    // each of its panels; a sighted star's marker on the sky (a star readout with sightings).
    let view = r#"{"width": 640, "height": 420, "days": 2, "runs": 3, "seed": 1, "gyro_rate_hz": 1,
        "simulation": {"seed": 2, "gyro_rate_hz": 1}}"#;
    let kinds_doc = r#"{"catalog": "seed1974", "filter": {"duration_s": 20000},
        "tracker": {"heads": [{}]}}"#;
    // The truth + EKF simulation (small: 2 runs at 1 Hz).
    keys(
        &serde_json::to_value(
            &*e.simulation(kinds_doc, 2.0, 1.0, 1.0, &mut |_, _| true)
                .unwrap(),
        )
        .unwrap(),
        &mut all,
    );
    for name in pads_web::charts::CHART_NAMES {
        let d = e.chart(name, kinds_doc, view).unwrap();
        keys(&serde_json::to_value(&d).unwrap(), &mut all);
        for p in &d.layout.panels {
            let (x, y) = (
                p.plot_px.left as f64 + p.plot_px.width as f64 / 2.0,
                p.plot_px.top as f64 + p.plot_px.height as f64 / 2.0,
            );
            keys(
                &serde_json::to_value(e.pick_chart(name, kinds_doc, view, x, y).unwrap()).unwrap(),
                &mut all,
            );
        }
    }
    let sky = e.chart("sky", kinds_doc, view).unwrap();
    let ka = e.analysis(kinds_doc).unwrap();
    let star = &ka.availability.sightings[0].star;
    let k = (0..ka.prepared.catalog.stars.len())
        .find(|&k| ka.prepared.star_index[k] == star.catalog_index)
        .unwrap();
    let (lon, lat) =
        pads_charts::sky::orbit_frame(&ka.resolved.orbit).lon_lat(&ka.prepared.unit(k));
    let (x, y) = sky.layout.panels[0].to_px(lon, lat);
    let r = serde_json::to_value(e.pick_chart("sky", kinds_doc, view, x, y).unwrap()).unwrap();
    assert!(r["star"]["sightings"].is_array());
    keys(&r, &mut all);
    let out = e
        .chart(
            "heads",
            r#"{"tracker": {"heads": [{"boresight_body": [0, 0, 1]}]}}"#,
            view,
        )
        .unwrap();
    let p = &out.layout.panels[0];
    let (x, y) = p.to_px(180.0, 0.5);
    let r = e
        .pick_chart(
            "heads",
            r#"{"tracker": {"heads": [{"boresight_body": [0, 0, 1]}]}}"#,
            view,
            x,
            y,
        )
        .unwrap();
    let r = serde_json::to_value(r).unwrap();
    assert_eq!(r["outage"]["cause"], "earth");
    keys(&r, &mut all);
    // The mounting map on the page: plan, directions, pick and joint figures.
    let fixed =
        r#"{"tracker": {"kind": "fixed_head", "heads": [{}, {"boresight_body": [0, 1, 0]}]}}"#;
    let opts = r#"{"resolution_deg": 30}"#;
    keys(
        &serde_json::to_value(e.mount_map_plan(fixed, opts).unwrap()).unwrap(),
        &mut all,
    );
    let dirs = e
        .mount_map_part(fixed, opts, 0.0, 20.0, &mut |_, _| true)
        .unwrap();
    keys(&serde_json::to_value(&dirs).unwrap(), &mut all);
    let text = serde_json::to_string(&dirs).unwrap();
    let pick = e
        .mount_map_pick(fixed, opts, &text, 900.0, 520.0, 450.0, 300.0)
        .unwrap();
    assert!(pick.is_some());
    keys(&serde_json::to_value(pick).unwrap(), &mut all);
    keys(
        &serde_json::to_value(e.mount_joint(fixed, opts).unwrap()).unwrap(),
        &mut all,
    );
    // The epoch's inner fields are opaque in the declarations (`epoch: unknown`).
    let epoch_keys: BTreeSet<String> = {
        let mut s = BTreeSet::new();
        keys(&serde_json::to_value(a.resolved.epoch).unwrap(), &mut s);
        s
    };
    for k in all.difference(&epoch_keys) {
        assert!(
            dts.contains(&format!("{k}:")) || dts.contains(&format!("{k}?:")),
            "field `{k}` is not declared in src/pads.d.ts"
        );
    }
}

/// The declared input of the chart overlays, `PinnedDesign {label, scenario}`, is exactly what
/// the API reads (it refuses unknown fields): a pin written with the declared names parses, one
/// with another field name is refused naming `pins`.
#[test]
fn pinned_design_declaration_matches_the_api() {
    let dts = include_str!("../src/pads.d.ts");
    let start = dts
        .find("export type PinnedDesign = {")
        .expect("PinnedDesign declared");
    let body = &dts[start..start + dts[start..].find("\n}").unwrap()];
    // Its fields: the lines at the first level of nesting, outside the doc comments.
    let fields: Vec<&str> = body
        .lines()
        .skip(1)
        .filter(|l| l.starts_with("  ") && !l.trim_start().starts_with(['/', '*']))
        .filter_map(|l| l.trim().split_once(':').map(|(k, _)| k))
        .collect();
    assert_eq!(fields, ["label", "scenario"]);
    let pins = api::parse_pins(r#"[{"label": "A", "scenario": {}}]"#).unwrap();
    assert_eq!(pins[0].label, "A");
    let e = api::parse_pins(r#"[{"name": "A", "scenario": {}}]"#).unwrap_err();
    assert_eq!(e.field_errors()[0].field, "pins");
}
