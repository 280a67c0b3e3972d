//! `pads calibration` and the calibration rows of `pads budget`: the documented JSON shape,
//! the table, and bad input (exit 2, the field named on standard error).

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
    if let Err(e) = child
        .stdin
        .take()
        .expect("stdin")
        .write_all(stdin.as_bytes())
    {
        assert_eq!(e.kind(), std::io::ErrorKind::BrokenPipe, "{e}");
    }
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

/// A short run of the report's case keeps the debug-build test quick.
const SHORT: &str = r#""catalog": "seed1974", "orbit": {"preset": "geo1974"},
    "filter": {"duration_s": 21600, "settle_s": 5400}"#;

#[test]
fn calibration_json_has_the_documented_fields() {
    let doc = json(&pads(
        &["calibration", "--format", "json"],
        &format!("{{{SHORT}}}"),
    ));
    let states = doc["states"].as_array().unwrap();
    assert_eq!(states.len(), 12);
    for key in [
        "prior_sigma",
        "open_loop_sigma",
        "final_sigma",
        "sigma_ratio",
        "best_sigma_ratio",
    ] {
        assert!(states[0][key].is_f64(), "{key}");
    }
    assert!(states[0]["observable"].is_boolean());
    assert_eq!(states[0]["unit"], "ppm");
    assert_eq!(doc["information"]["rank"], 6);
    assert_eq!(
        doc["information"]["null_checks"].as_array().unwrap().len(),
        12
    );
    for key in [
        "gyro_scale_factor_arcsec",
        "gyro_misalignment_arcsec",
        "tracker_misalignment_arcsec",
        "total_rms_arcsec",
    ] {
        assert_eq!(
            doc["contributions"][key].as_array().unwrap().len(),
            3,
            "{key}"
        );
    }
    assert!(doc["performance"]["mean_sigma_arcsec"].is_array());
    assert!(!doc["history"].as_array().unwrap().is_empty());
    assert_eq!(doc["observable_ratio_threshold"], 0.5);
}

#[test]
fn calibration_table_and_maneuvers() {
    let out = pads(
        &["calibration"],
        &format!(
            r#"{{{SHORT}, "calibration": {{"maneuvers": [
                {{"start_s": 3600, "axis": "pitch", "rate_deg_per_s": 0.5}}]}}}}"#
        ),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("gyro scale factor, pitch"), "{text}");
    assert!(text.contains("1 manoeuvre(s)"), "{text}");
    // The pitch scale factor is observable after the pitch turn.
    let line = text
        .lines()
        .find(|l| l.starts_with("gyro scale factor, pitch"))
        .unwrap();
    assert!(line.trim_end().ends_with("yes"), "{line}");
}

#[test]
fn bad_calibration_input_names_the_field() {
    let out = pads(
        &["calibration"],
        r#"{"calibration": {"maneuvers": [{"start_s": -5, "axis": "roll", "rate_deg_per_s": 1}]}}"#,
    );
    assert_eq!(out.status.code(), Some(2));
    let err: Value = serde_json::from_slice(&out.stderr).unwrap();
    assert_eq!(
        err["error"]["details"][0]["field"],
        "calibration.maneuvers[0].start_s"
    );
    let out = pads(&["calibration"], r#"{"calibration": {"scale": 1}}"#);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn budget_rows_come_from_the_calibration_filter_with_a_calibration_section() {
    let with = json(&pads(
        &["budget"],
        &format!(r#"{{{SHORT}, "calibration": {{}}}}"#),
    ));
    let row = |doc: &Value, name: &str| {
        doc["rows"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["name"] == name)
            .cloned()
    };
    for name in [
        "alignment stability",
        "scale factor stability",
        "tracker alignment",
    ] {
        let r = row(&with, name).unwrap_or_else(|| panic!("{name}"));
        assert_eq!(r["source"], "covariance", "{name}");
    }
    assert_eq!(
        row(&with, "alignment stability").unwrap()["report_arcsec"],
        0.45
    );
    assert_eq!(
        row(&with, "scale factor stability").unwrap()["report_arcsec"],
        0.9
    );
    let without = json(&pads(&["budget"], &format!("{{{SHORT}}}")));
    assert_eq!(
        row(&without, "alignment stability").unwrap()["source"],
        "input"
    );
    assert!(row(&without, "tracker alignment").is_none());
}
