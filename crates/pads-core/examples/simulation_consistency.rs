//! The heavy version of `tests/simulation_vs_covariance.rs`: every tracker kind and the
//! calibration filter simulated with many runs at the default 10 Hz gyro rate against the
//! covariance analysis, and the wrong models (σ_v × 2, flipped coupling sign) beside the right
//! ones. Prints a Markdown table (the figures of the README's Validation rows).
//!
//! `cargo run --release -p pads-core --example simulation_consistency [runs] [gyro_rate_hz]`

use pads_core::Scenario;
use pads_core::analysis::simulation;
use pads_core::covariance::dynamics::{PHYSICAL_COUPLING_SIGN, REPORT_FRAME_COUPLING_SIGN};
use pads_core::simulation::reference::CovarianceReference;
use pads_core::simulation::{self as sim, SimulationConfig, SimulationResult};

const CASES: &[(&str, &str)] = &[
    ("single gimbal, GEO, 1 day", "{}"),
    (
        "single gimbal, passes (4° field, 9 per pass)",
        r#"{"tracker": {"cross_scan_fov_deg": 4, "measurements_per_pass": 9}}"#,
    ),
    (
        "single gimbal, as-built encoder",
        r#"{"tracker": {"encoder": "as_built"}}"#,
    ),
    (
        "two-axis gimbal, brightest",
        r#"{"tracker": {"kind": "two_axis"}}"#,
    ),
    (
        "two-axis gimbal, best conditioned",
        r#"{"tracker": {"kind": "two_axis", "two_axis": {"selection": "best_conditioned"}}}"#,
    ),
    (
        "two-axis gimbal ±60° inner",
        r#"{"tracker": {"kind": "two_axis", "two_axis": {"inner_min_deg": -60, "inner_max_deg": 60}}}"#,
    ),
    (
        "fixed heads, LEO 500 km, 6 h",
        r#"{"orbit": {"preset": "leo500"}, "tracker": {"kind": "fixed_head"}, "filter": {"duration_s": 21600, "settle_s": 5400}}"#,
    ),
    (
        "dated LEO, moon, precession, 6 h",
        r#"{"orbit": {"preset": "leo500"}, "epoch_utc": "2026-06-21T06:00:00Z", "tracker": {"boresight": "zenith", "gimbal_min_deg": -60, "gimbal_max_deg": 40, "mag_limit": 4.5, "earth_margin_deg": 5, "moon_exclusion_deg": 15}, "filter": {"duration_s": 21600, "settle_s": 5400}}"#,
    ),
    (
        "calibration, LEO 800 km, pitch turn at ω₀",
        r#"{"orbit": {"altitude_km": 800, "inclination_deg": 98.6}, "tracker": {"mag_limit": 4}, "calibration": {"maneuvers": [{"axis": "pitch", "start_s": 3000, "rate_deg_per_s": 0.0595, "turns": 1}]}, "filter": {"duration_s": 15000, "settle_s": 5000}}"#,
    ),
    (
        "calibration, GEO, pitch turn 0.005°/s, 2 days",
        r#"{"calibration": {"maneuvers": [{"axis": "pitch", "start_s": 3000, "rate_deg_per_s": 0.005, "turns": 1}]}, "filter": {"duration_s": 172800}}"#,
    ),
];

fn row(name: &str, model: &str, r: &SimulationResult) {
    let inside = |x: f64, [a, b]: [f64; 2]| if (a..=b).contains(&x) { "" } else { " ✗" };
    println!(
        "| {name} | {model} | {:.3}{} [{:.2}, {:.2}] | {} | {:.3?} | {:.3?} |",
        r.mean_nees,
        inside(r.mean_nees, r.nees_bounds_95),
        r.nees_bounds_95[0],
        r.nees_bounds_95[1],
        r.ratio
            .iter()
            .map(|&x| format!("{x:.3}{}", inside(x, r.ratio_bounds_95)))
            .collect::<Vec<_>>()
            .join(", "),
        r.error_rms_arcsec,
        r.covariance_sigma_arcsec,
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(200);
    let rate: f64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(10.0);
    let cfg = SimulationConfig {
        runs,
        seed: 1,
        gyro_rate_hz: rate,
    };
    println!("{runs} runs, gyro at {rate} Hz\n");
    println!(
        "| case | covariance model | mean NEES [95 %] | RMS error / σ (roll, pitch, yaw) | RMS error ″ | covariance σ ″ |"
    );
    println!("|---|---|---|---|---|---|");
    for (name, json) in CASES {
        let s = Scenario::from_json(json).unwrap().resolve().unwrap();
        let (schedule, inputs) = simulation::prepare_inputs(&s, None).unwrap();
        let t = std::time::Instant::now();
        let config = s.covariance_config();
        match &s.calibration {
            Some(c) => {
                for (label, kappa) in [
                    ("physical sign", PHYSICAL_COUPLING_SIGN),
                    ("sign flipped", REPORT_FRAME_COUPLING_SIGN),
                ] {
                    let r = CovarianceReference::calibration(&config, c, &schedule, kappa).unwrap();
                    row(
                        name,
                        label,
                        &sim::run(&inputs, &r, &cfg, |_, _| true).unwrap(),
                    );
                }
            }
            None => {
                let mut wrong_q = config.clone();
                wrong_q.gyro.sigma_v_arcsec_per_sqrt_s *= 2.0;
                for (label, c, kappa) in [
                    ("physical sign", &config, PHYSICAL_COUPLING_SIGN),
                    ("sign flipped", &config, REPORT_FRAME_COUPLING_SIGN),
                    ("σ_v × 2", &wrong_q, PHYSICAL_COUPLING_SIGN),
                ] {
                    let r = CovarianceReference::covariance(c, &schedule, kappa).unwrap();
                    row(
                        name,
                        label,
                        &sim::run(&inputs, &r, &cfg, |_, _| true).unwrap(),
                    );
                }
            }
        }
        eprintln!("{name}: {:?}", t.elapsed());
    }
}
