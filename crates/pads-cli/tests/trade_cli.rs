//! `pads trade --vary`, `pads batch` and `pads diff` against the single-point commands.
//!
//! Compared: a point of `pads trade` with `pads availability`, `pads covariance` and
//! `pads budget` on that point's scenario (the same numbers in the JSON output, exactly); the
//! JSON shape of the issue (`axes`, `metrics`, `points` with `values` and `metrics` or `error`,
//! `timing`); `--jobs 1` and `--jobs 2` give the same points; CSV has a column per metric axis;
//! `pads batch` answers each line in order with the line's summary or its error and exits 2
//! when a line was bad; `pads diff` gives baseline, current and their difference.

use serde_json::Value;
mod common;
use common::{json, pads};

const VARY: [&str; 4] = [
    "--vary",
    "tracker.gimbal_freedom_deg=30,60",
    "--vary",
    "gyro.sigma_v_arcsec_per_sqrt_s=0.05:0.1:0.05",
];

fn trade(extra: &[&str]) -> Value {
    let mut args = vec!["trade"];
    args.extend(VARY);
    args.extend(extra);
    json(&pads(&args, r#"{"catalog": "seed1974"}"#))
}

#[test]
fn a_point_equals_the_single_point_commands() {
    let doc = trade(&["--jobs", "1"]);
    assert_eq!(doc["axes"][0]["path"], "tracker.gimbal_freedom_deg");
    assert_eq!(doc["axes"][1]["values"], serde_json::json!([0.05, 0.1]));
    assert_eq!(doc["axes"][0]["current"], 45.0);
    assert_eq!(doc["metrics"].as_array().unwrap().len(), 12);
    let points = doc["points"].as_array().unwrap();
    assert_eq!(points.len(), 4);
    assert!(doc["timing"]["seconds"].is_f64() && doc["timing"]["points"] == 4);
    assert_eq!(
        doc["timing"]["schedules"], 2,
        "one schedule per gimbal freedom"
    );
    // Point 3: ±60°, σ_v 0.1.
    let p = &points[3];
    assert_eq!(p["values"], serde_json::json!([60.0, 0.1]));
    let scenario = r#"{"catalog": "seed1974", "tracker": {"gimbal_min_deg": -60, "gimbal_max_deg": 60},
        "gyro": {"sigma_v_arcsec_per_sqrt_s": 0.1}}"#;
    let a = json(&pads(&["availability"], scenario));
    let c = json(&pads(&["covariance"], scenario));
    let b = json(&pads(&["budget"], scenario));
    let m = &p["metrics"];
    assert_eq!(
        m["sightings_per_orbit"],
        a["sightings"].as_array().unwrap().len()
    );
    assert_eq!(m["max_gap_deg"], a["gaps"]["max_deg"]);
    assert_eq!(m["mean_gap_deg"], a["gaps"]["mean_deg"]);
    assert_eq!(m["mean_sigma_arcsec"], c["mean_sigma_arcsec"]);
    assert_eq!(
        m["worst_sigma_arcsec"],
        c["max_pre_sigma_after_settle_arcsec"]
    );
    assert_eq!(
        m["final_bias_sigma_deg_per_h"],
        c["final_bias_sigma_deg_per_h"]
    );
    assert_eq!(m["budget_total_arcsec"], b["total_arcsec"]);
    assert_eq!(m["margin_arcsec"], b["margin_arcsec"]);
    let all = b["meets_goal"]
        .as_array()
        .unwrap()
        .iter()
        .all(|x| x == true);
    assert_eq!(m["pass"], all);
    // The single gimbal's hardware, as `pads compare` totals it.
    let k = json(&pads(&["compare"], scenario));
    let single = &k["kinds"][0];
    assert_eq!(single["kind"], "single_gimbal");
    assert_eq!(m["mass_kg"], single["hardware"]["mass_kg"]);
    assert_eq!(m["power_w"], single["hardware"]["power_w"]);
    // Two threads: the same points.
    let parallel = trade(&["--jobs", "2"]);
    assert_eq!(parallel["points"], doc["points"]);
}

#[test]
fn csv_markdown_metrics_errors_and_ranges() {
    let out = pads(
        &[
            "trade",
            "--vary",
            "tracker.mag_limit=3.5,25",
            "--metrics",
            "sightings_per_orbit,mean_sigma_arcsec",
            "--format",
            "csv",
        ],
        r#"{"catalog": "seed1974"}"#,
    );
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "tracker.mag_limit,sightings_per_orbit,mean_sigma_arcsec.roll,mean_sigma_arcsec.pitch,mean_sigma_arcsec.yaw,error"
    );
    assert!(lines[1].starts_with("3.5,104,"), "{}", lines[1]);
    assert!(
        lines[2].starts_with("25.0,,,,,tracker.mag_limit = 25.0: out of range"),
        "{}",
        lines[2]
    );
    // A range of the points only.
    let doc = json(&pads(
        &[
            "trade",
            "--vary",
            "tracker.mag_limit=2:5:1",
            "--range",
            "1:2",
            "--metrics",
            "pass",
        ],
        r#"{"catalog": "seed1974"}"#,
    ));
    let idx: Vec<u64> = doc["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["index"].as_u64().unwrap())
        .collect();
    assert_eq!(idx, [1, 2]);
    // Definition errors: exit 2, the field named.
    for (args, field) in [
        (
            vec!["trade", "--vary", "tracker.magnitude=1:2:1"],
            "vary[0].path",
        ),
        (
            vec!["trade", "--vary", "gyro.preset=1:3:1"],
            "vary[0].values",
        ),
        (vec!["trade", "--vary", "tracker.mag_limit"], "--vary[0]"),
        (
            vec![
                "trade",
                "--vary",
                "tracker.mag_limit=3",
                "--metrics",
                "speed",
            ],
            "--metrics",
        ),
        (
            vec![
                "trade",
                "--vary",
                "tracker.mag_limit=1:9:1",
                "--range",
                "5:9",
            ],
            "--range",
        ),
        (
            vec!["trade", "--vary", "tracker.mag_limit=3", "--gimbals", "30"],
            "--vary",
        ),
    ] {
        let out = pads(&args, "{}");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err: Value = serde_json::from_slice(&out.stderr).unwrap();
        assert_eq!(err["error"]["details"][0]["field"], field, "{args:?}");
    }
}

/// The Table 3-1 form, a `--definition` file, and the field list.
#[test]
fn table_3_1_form_definitions_and_fields() {
    let rows = json(&pads(
        &[
            "trade",
            "--gimbals",
            "30",
            "--mags",
            "3.5",
            "--seasons",
            "spring",
        ],
        "",
    ));
    assert_eq!(
        rows.as_array().unwrap().len(),
        5,
        "five boresights by default"
    );
    let dir = std::env::temp_dir().join(format!("pads-trade-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("study.json");
    std::fs::write(
        &file,
        r#"{"scenario": {"catalog": "seed1974"}, "vary": [{"path": "tracker.boresight", "values": ["S", "zenith"]}],
            "metrics": ["sightings_per_orbit"]}"#,
    )
    .unwrap();
    let doc = json(&pads(
        &["trade", "--definition", file.to_str().unwrap()],
        "",
    ));
    assert_eq!(doc["points"][0]["metrics"]["sightings_per_orbit"], 104);
    assert_eq!(doc["points"][1]["values"][0], "zenith");
    std::fs::remove_dir_all(&dir).ok();
    let fields = json(&pads(&["trade", "--fields"], ""));
    let paths: Vec<&str> = fields
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["path"].as_str().unwrap())
        .collect();
    assert!(paths.contains(&"tracker.gimbal_freedom_deg") && paths.contains(&"gyro.preset"));
}

#[test]
fn batch_answers_each_line_in_order() {
    let input = [
        r#"{"name": "first", "catalog": "seed1974"}"#,
        r#"{"catalog": "seed1974", "tracker": {"mag_limit": 99}}"#,
        "",
        "not json",
        r#"{"catalog": "seed1974", "tracker": {"gimbal_min_deg": -60, "gimbal_max_deg": 60}}"#,
        r#"{"name": "first again", "catalog": "seed1974"}"#,
    ]
    .join("\n");
    let out = pads(&["batch", "--jobs", "2"], &input);
    assert_eq!(out.status.code(), Some(2), "a bad line: exit 2 at the end");
    let lines: Vec<Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 6);
    for (i, l) in lines.iter().enumerate() {
        assert_eq!(l["line"], i + 1);
    }
    assert_eq!(lines[0]["name"], "first");
    assert_eq!(lines[1]["error"]["field"], "tracker.mag_limit");
    assert_eq!(lines[1]["error"]["allowed"], "−2 ≤ x ≤ 20 mag");
    assert_eq!(lines[2]["error"]["reason"], "empty line");
    assert_eq!(lines[3]["error"]["field"], "(document)");
    // Each good line is the single-point commands' result.
    let b = json(&pads(&["budget"], r#"{"catalog": "seed1974"}"#));
    assert_eq!(lines[0]["budget"]["total_arcsec"], b["total_arcsec"]);
    assert_eq!(
        lines[0]["metrics"]["budget_total_arcsec"],
        b["total_arcsec"]
    );
    let c = json(&pads(&["covariance"], r#"{"catalog": "seed1974"}"#));
    assert_eq!(
        lines[0]["covariance"]["mean_sigma_arcsec"],
        c["mean_sigma_arcsec"]
    );
    assert_eq!(lines[0]["covariance"]["updates"], c["updates"]);
    assert_eq!(lines[0]["metrics"], lines[5]["metrics"]);
    assert_ne!(lines[0]["metrics"], lines[4]["metrics"]);
    assert!(
        lines[4]["availability"]["sightings_per_orbit"]
            .as_u64()
            .unwrap()
            > 104
    );
    // All good lines: exit 0; an empty input: no output.
    let out = pads(&["batch"], r#"{"catalog": "seed1974"}"#);
    assert!(out.status.success());
    let out = pads(&["batch"], "");
    assert!(out.status.success() && out.stdout.is_empty());
}

#[test]
fn diff_gives_baseline_current_and_delta() {
    let dir = std::env::temp_dir().join(format!("pads-diff-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (a, b) = (dir.join("a.json"), dir.join("b.json"));
    std::fs::write(&a, r#"{"name": "baseline", "catalog": "seed1974"}"#).unwrap();
    std::fs::write(
        &b,
        r#"{"catalog": "seed1974", "tracker": {"gimbal_min_deg": -60, "gimbal_max_deg": 60}}"#,
    )
    .unwrap();
    let (a, b) = (a.to_str().unwrap(), b.to_str().unwrap());
    let doc = json(&pads(&["diff", "--scenario", a, "--scenario", b], ""));
    assert_eq!(doc["baseline"]["name"], "baseline");
    let rows = doc["rows"].as_array().unwrap();
    let row = |f: &str| rows.iter().find(|r| r["figure"] == f).unwrap().clone();
    let count = row("sightings_per_orbit");
    assert_eq!(count["baseline"], 104.0);
    let (cb, cc) = (
        count["baseline"].as_f64().unwrap(),
        count["current"].as_f64().unwrap(),
    );
    assert_eq!(count["delta"].as_f64().unwrap(), cc - cb);
    let budget = json(&pads(&["budget"], r#"{"catalog": "seed1974"}"#));
    assert_eq!(
        row("budget_total_arcsec.pitch")["baseline"],
        budget["total_arcsec"][1]
    );
    let md = pads(
        &[
            "diff",
            "--scenario",
            a,
            "--scenario",
            b,
            "--format",
            "markdown",
        ],
        "",
    );
    assert!(
        String::from_utf8(md.stdout)
            .unwrap()
            .contains("| mean σ, pitch | arcsec |")
    );
    let out = pads(&["diff", "--scenario", a], "");
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn trade_chart() {
    let out = pads(
        &[
            "chart",
            "trade",
            "--vary",
            "tracker.gimbal_freedom_deg=30,60",
            "--vary",
            "gyro.preset=report_case1,astrix200",
            "--metric",
            "pass",
        ],
        r#"{"catalog": "seed1974"}"#,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = String::from_utf8(out.stdout).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("Meets the goal"));
    let out = pads(
        &[
            "chart",
            "trade",
            "--vary",
            "tracker.mag_limit=3,4",
            "--metric",
            "nope",
        ],
        "{}",
    );
    assert_eq!(out.status.code(), Some(2));
}
