//! `pads encoder` end to end: the defaults from `{}` on standard input and from `--config`,
//! the output's required shape (five named configurations with std, peak-to-peak, arcsec and a
//! histogram), and bad input rejected with exit status 2 and errors naming the field.
//! Exact comparisons: the run is seeded, so the same document gives the same bytes.

mod common;
use common::pads;

const SMALL: &str = r#"{"readings": 1000, "readings_per_phase": 200,
                        "static_errors": {"curve_points": 201}}"#;

#[test]
fn defaults_from_stdin_have_the_required_shape() {
    let out = pads(&["encoder", "--compact"], "{}");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let configs = v["configurations"].as_array().expect("configurations");
    let names: Vec<&str> = configs.iter().filter_map(|c| c["name"].as_str()).collect();
    assert_eq!(
        names,
        [
            "as_built",
            "passive_phase_shifter",
            "quiet_amplifiers",
            "crystal_vco",
            "both_fixes"
        ]
    );
    for c in configs {
        for key in ["std_counts", "peak_to_peak_counts", "std_arcsec"] {
            assert!(c[key].as_f64().is_some_and(|x| x > 0.0), "{key}");
        }
        let h = c["histogram"].as_array().expect("histogram");
        assert!(!h.is_empty());
        assert!(h[0]["offset_arcsec"].is_number() && h[0]["readings"].is_number());
    }
    // --compact drops the bulky series.
    assert!(
        v["static_errors"][0]["samples"]
            .as_array()
            .expect("samples")
            .is_empty()
    );
}

#[test]
fn config_file_and_stdin_give_the_same_result() {
    let path = std::env::temp_dir().join(format!("pads-encoder-{}.json", std::process::id()));
    std::fs::write(&path, SMALL).expect("write config");
    let from_file = pads(
        &["encoder", "--config", path.to_str().expect("utf-8 path")],
        "",
    );
    let from_stdin = pads(&["encoder"], SMALL);
    let _ = std::fs::remove_file(&path);
    assert!(from_file.status.success());
    assert_eq!(from_file.stdout, from_stdin.stdout);
    let v: serde_json::Value = serde_json::from_slice(&from_file.stdout).expect("JSON");
    assert_eq!(
        v["static_errors"][0]["samples"].as_array().map(Vec::len),
        Some(201)
    );
}

#[test]
fn bad_config_exits_2_naming_the_field() {
    let out = pads(&["encoder"], r#"{"noise": {"vco_period_correlation": 2}}"#);
    assert_eq!(out.status.code(), Some(2));
    let v: serde_json::Value = serde_json::from_slice(&out.stderr).expect("JSON errors");
    let e = &v["error"]["details"][0];
    assert_eq!(e["field"], "noise.vco_period_correlation");
    assert_eq!(e["value"], "2.0");
    assert_eq!(e["allowed"], "0 ≤ x < 1");
    assert!(out.stdout.is_empty());

    let out = pads(&["encoder"], r#"{"counter": {"bits": 12}}"#);
    assert_eq!(out.status.code(), Some(2));
    let v: serde_json::Value = serde_json::from_slice(&out.stderr).expect("JSON errors");
    assert_eq!(v["error"]["details"][0]["field"], "counter.bits");
}

#[test]
fn rules_table_lists_every_field() {
    let out = pads(&["encoder", "--rules"], "");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf-8");
    for field in [
        "counter.clock_hz",
        "noise.front_end_jitter_rms_ns",
        "static_errors.multi_speed",
    ] {
        assert!(text.contains(&format!("`{field}`")), "{field}");
    }
}
