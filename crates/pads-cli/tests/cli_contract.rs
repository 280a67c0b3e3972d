//! The CLI's documented contract: JSON shapes on standard output, JSON errors on standard
//! error with exit status 2 for bad input, the scenario on a file or on standard input.

use serde_json::Value;
mod common;
use common::{json, pads};

#[test]
fn default_scenario_round_trips_through_validate() {
    let doc = json(&pads(&["scenario", "--default"], ""));
    assert_eq!(doc["orbit"]["preset"], "geo");
    assert_eq!(doc["tracker"]["gimbal_max_deg"], 45.0);
    let resolved = json(&pads(&["validate"], &doc.to_string()));
    assert_eq!(resolved["tracker"]["boresight_deg"], -90.0);
}

#[test]
fn availability_prints_the_documented_fields() {
    let doc = json(&pads(&["availability"], r#"{"fidelity": "seed1974"}"#));
    assert!(doc["orbit_period_s"].as_f64().unwrap() > 86_000.0);
    let s = &doc["sightings"].as_array().unwrap();
    assert_eq!(s.len(), 104);
    for key in ["t_s", "orbit_angle_deg", "gimbal_deg"] {
        assert!(s[0][key].is_f64(), "{key}");
    }
    assert!(s[0]["star"]["id"].is_u64());
    assert!(s[0]["star"]["name"].is_string());
    assert!(s[0]["star"]["mag"].is_f64());
    assert_eq!(doc["catalog"]["magnitude_system"], "s20");
    assert_eq!(doc["gaps"]["count"], 104);
    assert!(doc["gaps"]["max_deg"].is_f64() && doc["gaps"]["mean_deg"].is_f64());
}

#[test]
fn scenario_from_a_file_equals_scenario_on_stdin() {
    let dir = std::env::temp_dir().join(format!("pads-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("s.json");
    std::fs::write(
        &file,
        r#"{"catalog": "seed1974", "tracker": {"gimbal_max_deg": 30}}"#,
    )
    .unwrap();
    let a = json(&pads(
        &["availability", "--scenario", file.to_str().unwrap()],
        "",
    ));
    let b = json(&pads(
        &["availability"],
        r#"{"catalog": "seed1974", "tracker": {"gimbal_max_deg": 30}}"#,
    ));
    assert_eq!(a, b);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sweep_prints_per_day_rows() {
    let doc = json(&pads(
        &["sweep", "--days", "3"],
        r#"{"fidelity": "seed1974"}"#,
    ));
    let days = doc.as_array().unwrap();
    assert_eq!(days.len(), 3);
    for (i, d) in days.iter().enumerate() {
        assert_eq!(d["day"], i as u64);
        assert!(d["sun_longitude_deg"].is_f64());
        assert!(d["count"].is_u64());
        assert!(d["max_gap_deg"].is_f64());
    }
}

#[test]
fn bad_input_exits_2_with_field_value_and_range() {
    let cases = [
        (
            vec!["availability"],
            r#"{"tracker": {"gimbal_max_deg": 400}}"#,
            "tracker.gimbal_max_deg",
        ),
        (
            vec!["availability"],
            r#"{"tracker": {"gimbal_maximum": 40}}"#,
            "tracker.gimbal_maximum",
        ),
        (vec!["availability"], r#"{"orbit": "#, "orbit"), // where parsing stopped
        (vec!["sweep", "--days", "0"], "{}", "days"),
        (
            vec!["availability", "--catalog-csv", "/nonexistent/x.csv"],
            r#"{"catalog": "user"}"#,
            "",
        ),
    ];
    for (args, input, field) in cases {
        let out = pads(&args, input);
        if field.is_empty() {
            // An unreadable file is an I/O failure (1), not bad scenario input.
            assert_eq!(out.status.code(), Some(1), "{args:?}");
            continue;
        }
        assert_eq!(out.status.code(), Some(2), "{args:?} {input}");
        let err: Value = serde_json::from_slice(&out.stderr).expect("JSON error on stderr");
        let first = &err["error"]["details"][0];
        assert_eq!(first["field"], field, "{err}");
        assert!(first["allowed"].is_string() && first["value"].is_string());
    }
}

#[test]
fn user_catalog_errors_name_line_and_column() {
    let dir = std::env::temp_dir().join(format!("pads-cli-cat-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.csv");
    std::fs::write(&file, "ra_deg,dec_deg,vmag\n10,20,1\n10,-95,1\n").unwrap();
    let out = pads(
        &["availability", "--catalog-csv", file.to_str().unwrap()],
        r#"{"catalog": "user"}"#,
    );
    assert_eq!(out.status.code(), Some(2));
    let err: Value = serde_json::from_slice(&out.stderr).unwrap();
    assert_eq!(err["error"]["kind"], "catalog");
    assert_eq!(err["error"]["details"]["line"], 3);
    assert_eq!(err["error"]["details"]["column"], "dec_deg");
    // A user catalog selected but not given.
    let out = pads(&["availability"], r#"{"catalog": "user"}"#);
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn table_3_1_lists_every_printed_case() {
    let out = pads(&["table31", "--format", "json"], "");
    let rows = json(&out);
    assert_eq!(rows.as_array().unwrap().len(), 15);
}

#[test]
fn covariance_prints_one_history_entry_per_sighting() {
    let doc = json(&pads(&["covariance"], r#"{"fidelity": "seed1974"}"#));
    let h = doc["history"].as_array().unwrap();
    // One orbit of the report's orbit (86 181 s) is within the 86 400 s run: 104 updates.
    assert_eq!(h.len(), 104);
    assert_eq!(doc["updates"], 104);
    for e in h {
        assert!(e["t_s"].is_f64());
        assert_eq!(e["pre_sigma_arcsec"].as_array().unwrap().len(), 3);
        assert_eq!(e["post_sigma_arcsec"].as_array().unwrap().len(), 3);
    }
    for key in [
        "mean_sigma_arcsec",
        "rms_spread_arcsec",
        "final_bias_sigma_deg_per_h",
    ] {
        assert_eq!(doc[key].as_array().unwrap().len(), 3, "{key}");
    }
    // Report Table 3-5 row 4 (B.2 case 1), 1974 mode: printed 5.0/6.4/6.5; this run's values
    // are checked to 0.01″ against the library by the core tests; here only the shape and a
    // loose sanity band.
    let m = doc["mean_sigma_arcsec"][0].as_f64().unwrap();
    assert!((4.0..6.0).contains(&m), "{m}");
}

#[test]
fn seed_report_is_a_markdown_comparison() {
    let out = pads(&["seed-report"], "");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("Table 3-5"));
    assert!(text.contains("App. B.2 case 8"));
    assert!(text.contains("| 1 | 2 | 0.115 | 3.33e-5 |"));
}

#[test]
fn montecarlo_is_seeded_and_bounded() {
    let a = json(&pads(&["montecarlo", "--runs", "50", "--seed", "7"], "{}"));
    let b = json(&pads(&["montecarlo", "--runs", "50", "--seed", "7"], "{}"));
    assert_eq!(a, b, "same seed, same result");
    assert_eq!(a["runs"], 50);
    assert!(a["mean_nees"].is_f64());
    let out = pads(&["montecarlo", "--runs", "0"], "{}");
    assert_eq!(out.status.code(), Some(2));
}

/// `pads simulate` for every tracker kind: the documented fields, per axis where documented,
/// the first run's error history (before and after each update), seeded, and bad arguments
/// refused with exit status 2 naming the field.
#[test]
fn simulate_prints_the_documented_fields_for_every_tracker_kind() {
    for kind in ["single_gimbal", "two_axis", "fixed_head"] {
        let doc = format!(
            r#"{{"tracker": {{"kind": "{kind}"}}, "filter": {{"duration_s": 8000, "settle_s": 2000}}}}"#
        );
        let args = [
            "simulate",
            "--runs",
            "3",
            "--seed",
            "5",
            "--gyro-rate-hz",
            "0.2",
        ];
        let a = json(&pads(&args, &doc));
        assert_eq!(
            a,
            json(&pads(&args, &doc)),
            "{kind}: same seed, same result"
        );
        assert_eq!(a["runs"], 3);
        assert!(a["mean_nees"].is_f64(), "{kind}");
        assert_eq!(a["nees_bounds_95"].as_array().unwrap().len(), 2);
        for key in ["error_rms_arcsec", "covariance_sigma_arcsec", "ratio"] {
            let v = a[key].as_array().unwrap();
            assert_eq!(v.len(), 3, "{kind} {key}");
            assert!(v.iter().all(|x| x.as_f64().unwrap() > 0.0), "{kind} {key}");
        }
        let h = &a["first_run"];
        let n = h["t_s"].as_array().unwrap().len();
        assert_eq!(
            n,
            2 * a["updates_per_run"].as_u64().unwrap() as usize,
            "{kind}"
        );
        assert_eq!(h["error_arcsec"].as_array().unwrap().len(), n);
        assert_eq!(h["ekf_sigma_arcsec"].as_array().unwrap().len(), n);
    }
    let out = pads(&["simulate", "--gyro-rate-hz", "0"], "{}");
    assert_eq!(out.status.code(), Some(2));
    let err: Value = serde_json::from_slice(&out.stderr).unwrap();
    assert!(err.to_string().contains("simulate.gyro_rate_hz"), "{err}");
}

#[test]
fn budget_has_groups_subtotals_and_the_goal() {
    let doc = json(&pads(&["budget"], "{}"));
    let groups: Vec<&str> = doc["subtotals"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| g["group"].as_str().unwrap())
        .collect();
    assert_eq!(groups, ["star_tracker", "gyro_reference", "computation"]);
    assert_eq!(doc["goal_arcsec"], 3.6);
    // Total = RSS of the subtotals, per axis.
    for axis in 0..3 {
        let rss: f64 = doc["subtotals"]
            .as_array()
            .unwrap()
            .iter()
            .map(|g| g["rss_arcsec"][axis].as_f64().unwrap().powi(2))
            .sum::<f64>()
            .sqrt();
        let total = doc["total_arcsec"][axis].as_f64().unwrap();
        assert!((rss - total).abs() < 1e-9, "{rss} {total}");
    }
    let md = pads(&["budget", "--markdown"], "{}");
    assert!(
        String::from_utf8(md.stdout)
            .unwrap()
            .contains("Gyro reference")
    );
}

/// A reader that stops early (`pads rules | head -1`) ends the output quietly: no panic, exit 0.
#[test]
fn a_closed_output_pipe_is_not_an_error() {
    for args in [
        &["rules", "--markdown"][..],
        &["catalog", "--name", "hipparcos"][..],
    ] {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_pads"))
            .args(args)
            .stdin(std::process::Stdio::null())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("pads runs");
        drop(child.stdout.take()); // the reader goes away before pads writes
        let out = child.wait_with_output().expect("pads finishes");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{args:?}: {:?} {err}", out.status);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}
