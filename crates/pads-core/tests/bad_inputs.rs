//! Every validated field rejects its bad values with an error naming the field: for each rule
//! of the scenario document and of the encoder configuration (the reference tables of
//! docs/SCENARIO-RULES.md), a value just outside each finite bound (the bound itself when it is
//! exclusive), a fraction for whole-number fields, a string and an object in place of the
//! number — each in a document that is otherwise valid. The count of bad inputs tried is
//! printed (`-- --nocapture`) and quoted in the README's reliability section.

use pads_core::Scenario;
use pads_core::encoder::config::EncoderInput;
use pads_core::rules::{Bound, FieldRule};
use pads_core::scenario::rule_sections;
use serde_json::{Value, json};

/// The bad values of a rule, as JSON.
fn bad_values(r: &FieldRule) -> Vec<Value> {
    let mut v = Vec::new();
    if r.min.is_finite() {
        v.push(json!(if r.min_bound == Bound::Exclusive {
            r.min
        } else {
            r.min - r.min.abs().max(1.0) * 0.5
        }));
    }
    if r.max.is_finite() {
        v.push(json!(if r.max_bound == Bound::Exclusive {
            r.max
        } else {
            r.max + r.max.abs().max(1.0) * 0.5
        }));
    }
    if r.integer {
        let lo = if r.min.is_finite() { r.min } else { 0.0 };
        v.push(json!(lo + 0.5));
    }
    v.push(json!("3"));
    v.push(json!({"value": 3}));
    v
}

/// Sets `value` at the dotted `path` (`[]` = element 0) in `doc`, creating objects and arrays.
fn set(doc: &mut Value, path: &str, value: Value) {
    let mut cur = doc;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        let last = i + 1 == parts.len();
        let (name, arrays) = match part.find("[]") {
            Some(k) => (&part[..k], part[k..].matches("[]").count()),
            None => (*part, 0),
        };
        if cur.get(name).is_none() {
            cur[name] = if arrays > 0 { json!([{}]) } else { json!({}) };
        }
        cur = &mut cur[name];
        for a in 0..arrays {
            if cur.as_array().is_none_or(|x| x.is_empty()) {
                *cur = json!([{}]);
            }
            cur = &mut cur[0];
            if last && a + 1 == arrays {
                *cur = value.clone();
                return;
            }
        }
        if last && arrays == 0 {
            *cur = value.clone();
            return;
        }
    }
}

/// A valid document around the field `path` (what the field needs to be read at all).
fn context(path: &str) -> Value {
    let mut doc = json!({});
    if path.starts_with("sightings") || path == "repeat_period_s" {
        doc["sightings"] = json!([{"t_s": 0, "gimbal_deg": 0}]);
    }
    if path.starts_with("budget.rows") {
        doc["budget"] = json!({"rows": [{"group": "computation", "name": "x", "sigma_arcsec": 1}]});
    }
    if path.starts_with("calibration") {
        doc["calibration"] = json!({});
        if path.starts_with("calibration.maneuvers") {
            doc["calibration"]["maneuvers"] =
                json!([{"start_s": 1000, "axis": "pitch", "rate_deg_per_s": 0.5, "turns": 1}]);
        }
    }
    if path.contains("moon_exclusion_deg") {
        doc["epoch_utc"] = json!("2026-03-20T12:00:00Z");
    }
    if path == "tracker.pass_interval_s" {
        doc["tracker"] = json!({"cross_scan_fov_deg": 2, "measurements_per_pass": 3});
    }
    if path == "filter.initial_attitude_sigma_arcsec[]" {
        doc["filter"] = json!({"initial_attitude_sigma_arcsec": [10, 10, 10]});
    }
    if path.starts_with("hardware.single_gimbal") {
        doc["hardware"] =
            json!({"single_gimbal": [{"name": "x", "mass_kg": 1, "envelope_mm": [1, 1, 1]}]});
    }
    if path == "tracker.heads[].boresight_body[]" {
        doc["tracker"] = json!({"heads": [{"boresight_body": [0, 0, 1]}]});
    }
    doc
}

fn errors_of(section: &str, text: &str) -> Vec<String> {
    let fields = |e: pads_core::ValidationErrors| -> Vec<String> {
        e.errors().iter().map(|x| x.field.clone()).collect()
    };
    match section {
        "Scenario document" => match Scenario::from_json(text).and_then(|s| s.resolve()) {
            Ok(_) => vec![],
            Err(e) => fields(e),
        },
        _ => match EncoderInput::from_json(text).and_then(|s| s.resolve()) {
            Ok(_) => vec![],
            Err(e) => fields(e),
        },
    }
}

#[test]
fn every_rule_rejects_its_bad_values_naming_the_field() {
    let mut tried = 0;
    for section in rule_sections() {
        if section.title == "Analysis arguments" || section.title == "Trade studies" {
            // Command arguments, tested by the CLI and the API; the trade inputs by the trade
            // definition's tests (`scenario::trade`).
            continue;
        }
        // The context documents are valid.
        for r in &section.rules {
            let doc = context(r.field);
            assert_eq!(
                errors_of(section.title, &doc.to_string()),
                Vec::<String>::new(),
                "{doc}"
            );
        }
        for r in &section.rules {
            let want = r.field.replace("[]", "[0]");
            for bad in bad_values(r) {
                let mut doc = context(r.field);
                set(&mut doc, r.field, bad.clone());
                let text = doc.to_string();
                let fields = errors_of(section.title, &text);
                assert!(
                    fields.iter().any(|f| *f == want || f.starts_with(&want)),
                    "{}: {bad} gave errors {fields:?} for {text}",
                    r.field
                );
                tried += 1;
            }
        }
    }
    println!("bad inputs tried: {tried}");
    assert!(tried > 300, "{tried}");
}
