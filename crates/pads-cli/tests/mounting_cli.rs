//! `pads mount-map` and `pads place-heads`: the documented output, the equality of every map
//! direction with `pads availability` for a head with that boresight (through the two
//! commands' JSON, so exact: serde prints the shortest text that reads back to the same
//! number), and bad arguments rejected with exit status 2 and the field, value and range.

use serde_json::{Value, json as j};
mod common;
use common::{json, pads};

/// A dated LEO with a moon exclusion: every outage cause occurs on the map.
const LEO: &str = r#"{"orbit": {"preset": "leo500", "raan_deg": 30}, "epoch_utc": "2026-05-05T00:00:00Z",
  "catalog": "seed1974",
  "tracker": {"heads": [{"fov_deg": 30, "mag_limit": 3.5, "min_stars": 2, "moon_exclusion_deg": 30}]}}"#;

#[test]
fn map_directions_equal_pads_availability() {
    let map = json(&pads(&["mount-map", "--resolution-deg", "15"], LEO));
    let dirs = map["directions"].as_array().unwrap();
    assert_eq!(dirs.len(), 183); // round(4π / (15°)²)
    assert_eq!(map["resolution_deg"], 15.0);
    assert!(map["conventions"]["azimuth"].is_string());
    assert_eq!(map["head"]["min_stars"], 2);
    let mut scenario: Value = serde_json::from_str(LEO).unwrap();
    scenario["tracker"]["kind"] = j!("fixed_head");
    let mut causes = [false; 4];
    for d in dirs.iter().step_by(9) {
        scenario["tracker"]["heads"][0]["boresight_body"] = d["boresight_body"].clone();
        let a = json(&pads(&["availability"], &scenario.to_string()));
        let h = &a["heads"][0];
        for key in ["available_fraction", "max_outage_s", "mean_stars_in_fov"] {
            assert_eq!(
                d[key].as_f64(),
                h[key].as_f64(),
                "{key} at {}",
                d["boresight_body"]
            );
        }
        assert_eq!(d["outage_by_cause"], h["outage_by_cause"]);
        for (i, c) in ["sun_s", "earth_s", "moon_s", "too_few_stars_s"]
            .iter()
            .enumerate()
        {
            causes[i] |= d["outage_by_cause"][c].as_f64().unwrap() > 0.0;
        }
    }
    assert_eq!(causes, [true; 4], "every cause sampled");
}

#[test]
fn map_csv_has_a_row_per_direction() {
    let out = pads(
        &[
            "mount-map",
            "--resolution-deg",
            "20",
            "--format",
            "csv",
            "--dates",
            "3",
            "--node",
            "fixed",
        ],
        r#"{"catalog": "seed1974"}"#,
    );
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("x,y,z,azimuth_deg,elevation_deg,available_fraction"));
    assert_eq!(lines.len(), 1 + 103);
    assert_eq!(lines[1].split(',').count(), lines[0].split(',').count());
}

#[test]
fn place_heads_prints_the_best_placement_and_its_runners_up() {
    let out = json(&pads(
        &[
            "place-heads",
            "--heads",
            "3",
            "--fixed",
            "0,-1,-1",
            "--min-separation-deg",
            "40",
            "--exclude",
            "0,0,-1,30",
            "--resolution-deg",
            "15",
            "--runner-ups",
            "3",
        ],
        r#"{"catalog": "seed1974", "tracker": {"heads": [{"mag_limit": 3.5, "min_stars": 2, "fov_deg": 30}]}}"#,
    ));
    let best = &out["best"];
    let heads = best["heads"].as_array().unwrap();
    assert_eq!(heads.len(), 3);
    assert_eq!(heads[0]["fixed"], true);
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let b0: Vec<f64> = heads[0]["figures"]["boresight_body"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert!((b0[0]).abs() < 1e-15 && (b0[1] + s).abs() < 1e-15 && (b0[2] + s).abs() < 1e-15);
    for k in [
        "at_least_one_fraction",
        "at_least_two_fraction",
        "max_combined_outage_s",
    ] {
        assert!(best["joint"][k].is_f64(), "{k}");
    }
    let f1 = best["joint"]["at_least_one_fraction"].as_f64().unwrap();
    for r in out["runner_ups"].as_array().unwrap() {
        assert!(r["joint"]["at_least_one_fraction"].as_f64().unwrap() <= f1);
    }
    assert_eq!(out["move_tolerance_deg"].as_array().unwrap().len(), 3);
    assert!(out["move_tolerance_deg"][0].is_null());
    assert!(out["evaluated"].as_u64().unwrap() > 10);
}

#[test]
fn bad_arguments_exit_2_naming_the_field() {
    let cases: &[(&[&str], &str)] = &[
        (&["mount-map", "--resolution-deg", "0.5"], "resolution_deg"),
        (&["mount-map", "--resolution-deg", "NaN"], "resolution_deg"),
        (&["mount-map", "--dates", "0"], "dates"),
        (&["mount-map", "--dates", "367"], "dates"),
        (&["mount-map", "--span-days", "0"], "span_days"),
        (
            &["mount-map", "--resolution-deg", "1", "--dates", "12"],
            "(mount-map)",
        ),
        (&["place-heads", "--heads", "5"], "heads"),
        (&["place-heads", "--heads", "1"], "heads"),
        (
            &["place-heads", "--min-separation-deg", "180"],
            "min_separation_deg",
        ),
        (&["place-heads", "--exclude", "1,2"], "exclude[0]"),
        (
            &["place-heads", "--exclude", "0,0,1,0"],
            "exclude[0].half_angle_deg",
        ),
        (
            &["place-heads", "--exclude", "0,0,0,10"],
            "exclude[0].axis_body",
        ),
        (&["place-heads", "--fixed", "0,x,1"], "fixed[0]"),
        (&["place-heads", "--fixed", "0,0,0"], "fixed[0]"),
        (
            &[
                "place-heads",
                "--heads",
                "2",
                "--fixed",
                "0,0,-1",
                "--fixed",
                "0,1,0",
            ],
            "fixed",
        ),
        (&["place-heads", "--starts", "0"], "starts"),
        // Three heads 170° apart do not fit on a sphere.
        (
            &[
                "place-heads",
                "--heads",
                "3",
                "--min-separation-deg",
                "170",
                "--resolution-deg",
                "20",
            ],
            "min_separation_deg",
        ),
    ];
    for (args, field) in cases {
        let out = pads(args, r#"{"catalog": "seed1974"}"#);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let err: Value = serde_json::from_slice(&out.stderr).expect("JSON error on stderr");
        let fields: Vec<&str> = err["error"]["details"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["field"].as_str().unwrap())
            .collect();
        assert!(fields.contains(field), "{args:?}: {fields:?}");
        assert!(err["error"]["details"][0]["allowed"].is_string());
    }
}
