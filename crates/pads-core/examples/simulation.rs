//! Proof by simulation: seeded runs of the nonlinear truth (quaternion attitude, gyro samples,
//! star measurements through the tracker's geometry) with a multiplicative EKF, against the
//! covariance analysis of the same scenario (as `pads simulate`).
//!
//! `cargo run --release -p pads-core --example simulation [RUNS] [SCENARIO_JSON]`

use pads_core::analysis::simulation;
use pads_core::prelude::*;
use pads_core::simulation::SimulationConfig;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let runs: usize = args.next().map_or(Ok(5), |s| s.parse())?;
    let text = args.next().unwrap_or_else(|| "{}".into());
    let scenario = Scenario::from_json(&text)?.resolve()?;
    let config = SimulationConfig {
        runs,
        ..SimulationConfig::default()
    };
    let r = simulation::simulate(&scenario, None, &config, |done, total| {
        eprintln!("run {done} of {total}");
        true
    })?;
    println!(
        "{} runs: mean NEES {:.2} (95 % bounds {:.2}–{:.2})",
        r.runs, r.mean_nees, r.nees_bounds_95[0], r.nees_bounds_95[1]
    );
    for (k, axis) in ["roll", "pitch", "yaw"].iter().enumerate() {
        println!(
            "{axis}: RMS error {:.2}″, covariance σ {:.2}″, ratio {:.2}",
            r.error_rms_arcsec[k],
            r.covariance_sigma_arcsec[k],
            r.error_rms_arcsec[k] / r.covariance_sigma_arcsec[k]
        );
    }
    Ok(())
}
