//! `pads chart encoder-histogram|encoder-error`: the SVG printed is the chart function's for the
//! same document (the page's engine calls the same function, so the page and the CLI draw the
//! same bytes), the document comes from `--config` or standard input, and bad input exits with
//! status 2 and the field named.

use pads_charts::ChartSize;
use pads_core::encoder::{self, EncoderInput};
mod common;
use common::pads;

const SMALL: &str = r#"{"readings": 1000, "phase_sweep_points": 3, "readings_per_phase": 200,
                        "angle_deg": 7.5, "static_errors": {"curve_points": 201}}"#;

#[test]
fn encoder_charts_are_the_chart_functions() {
    let r = encoder::simulate(&EncoderInput::from_json(SMALL).unwrap().resolve().unwrap());
    let size = ChartSize::new(700.0, 400.0).unwrap();
    let dir = std::env::temp_dir().join(format!("pads-encoder-chart-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("small.json");
    std::fs::write(&file, SMALL).unwrap();
    let cases = [
        (
            "encoder-histogram",
            pads_charts::encoder::encoder_histogram_svg(&r, size).unwrap(),
        ),
        (
            "encoder-error",
            pads_charts::encoder::encoder_error_curve_svg(&r, size).unwrap(),
        ),
    ];
    for (kind, expected) in cases {
        let size_args = ["--width", "700", "--height", "400"];
        let from_stdin = pads(&[&["chart", kind][..], &size_args].concat(), SMALL);
        assert!(
            from_stdin.status.success(),
            "{}",
            String::from_utf8_lossy(&from_stdin.stderr)
        );
        assert_eq!(
            String::from_utf8(from_stdin.stdout).unwrap(),
            format!("{expected}\n")
        );
        let path = file.to_str().unwrap();
        let from_file = pads(
            &[&["chart", kind, "--config", path][..], &size_args].concat(),
            "",
        );
        assert_eq!(
            String::from_utf8(from_file.stdout).unwrap(),
            format!("{expected}\n")
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_encoder_documents_are_refused_with_the_field() {
    let out = pads(
        &["chart", "encoder-histogram"],
        r#"{"noise": {"vco_period_correlation": 2}}"#,
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("noise.vco_period_correlation"), "{err}");
    let out = pads(&["chart", "encoder-error", "--width", "50"], "{}");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("chart.width_px"));
}
