//! `pads compare`: the documented JSON shape, one entry per tracker kind, consistent with
//! `pads availability` and `pads covariance` for the single gimbal; bad kind input is exit 2.

use serde_json::Value;
use std::io::Write;
use std::process::{Command, Output, Stdio};

fn pads(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_pads"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("pads runs");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(stdin.as_bytes())
        .expect("stdin written");
    child.wait_with_output().expect("pads finishes")
}

fn json(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "exit {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

#[test]
fn compare_prints_every_kind_with_the_documented_fields() {
    let doc = json(&pads(&["compare"], "{}"));
    let kinds = doc["kinds"].as_array().expect("kinds");
    let names: Vec<&str> = kinds.iter().map(|k| k["kind"].as_str().unwrap()).collect();
    assert_eq!(names, ["single_gimbal", "two_axis", "fixed_head"]);
    for k in kinds {
        assert!(k["sightings_per_orbit"].as_u64().unwrap() > 0, "{k}");
        let gap = k["max_gap_deg"].as_f64().unwrap();
        assert!(gap > 0.0 && gap <= 360.0);
        let sigma = k["mean_sigma_arcsec"].as_array().unwrap();
        assert_eq!(sigma.len(), 3);
        assert!(sigma.iter().all(|x| x.as_f64().unwrap() > 0.0));
        assert_eq!(k["budget_total_arcsec"].as_array().unwrap().len(), 3);
    }
    // The single gimbal is the ordinary pipeline.
    let avail = json(&pads(&["availability"], "{}"));
    assert_eq!(
        kinds[0]["sightings_per_orbit"].as_u64().unwrap() as usize,
        avail["sightings"].as_array().unwrap().len()
    );
    let cov = json(&pads(&["covariance", "--dense-points", "0"], "{}"));
    assert_eq!(kinds[0]["mean_sigma_arcsec"], cov["mean_sigma_arcsec"]);
}

#[test]
fn availability_follows_the_tracker_kind() {
    let heads = json(&pads(
        &["availability"],
        r#"{"tracker": {"kind": "fixed_head"}}"#,
    ));
    let h = &heads["heads"].as_array().unwrap()[0];
    assert!(h["available_fraction"].as_f64().unwrap() > 0.0);
    assert!(h["outages"].is_array());
    let slots = json(&pads(
        &["availability"],
        r#"{"tracker": {"kind": "two_axis"}}"#,
    ));
    assert!(slots.as_array().unwrap()[0]["candidates"].is_array());
}

#[test]
fn bad_kind_input_is_exit_2_naming_the_field() {
    let out = pads(
        &["compare"],
        r#"{"tracker": {"heads": [{"nea_roll_arcsec": -1}]}}"#,
    );
    assert_eq!(out.status.code(), Some(2));
    let err: Value = serde_json::from_slice(&out.stderr).expect("JSON errors");
    assert!(
        err.to_string().contains("tracker.heads[0].nea_roll_arcsec"),
        "{err}"
    );
}
