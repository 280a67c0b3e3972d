//! How well the filter knows the attitude, and what that buys against the goal: the 24 h
//! covariance run and the error budget of a scenario (as `pads covariance` and `pads budget`),
//! through the cached [`Engine`](pads_core::analysis::Engine) an interactive program uses.
//!
//! `cargo run -p pads-core --example covariance_budget [SCENARIO_JSON]`, e.g.
//! `'{"gyro": {"preset": "stim300"}}'`.

use pads_core::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = std::env::args().nth(1).unwrap_or_else(|| "{}".into());
    let engine = Engine::new();
    let a = engine.analysis(&Scenario::from_json(&text)?)?;
    let cov = a.covariance()?;
    println!(
        "mean σ after settling (roll, pitch, yaw): {:.2} / {:.2} / {:.2}″, {} updates",
        cov.mean_sigma_arcsec[0], cov.mean_sigma_arcsec[1], cov.mean_sigma_arcsec[2], cov.updates
    );
    let b = a.budget()?;
    println!(
        "{:<40} {:>7} {:>7} {:>7}",
        "error source", "roll″", "pitch″", "yaw″"
    );
    for r in &b.rows {
        let [x, y, z] = r.sigma_arcsec;
        println!("{:<40} {x:7.2} {y:7.2} {z:7.2}", r.name);
    }
    let [x, y, z] = b.total_arcsec;
    println!("{:<40} {x:7.2} {y:7.2} {z:7.2}", "total, RSS");
    for (axis, ok) in ["roll", "pitch", "yaw"].iter().zip(b.meets_goal) {
        let verdict = if ok { "pass" } else { "fail" };
        println!("{axis}: {verdict} against the {:.2}″ goal", b.goal_arcsec);
    }
    Ok(())
}
