//! Where the tracker finds stars over one orbit: sightings and gaps of a scenario (as
//! `pads availability`).
//!
//! `cargo run -p pads-core --example availability [SCENARIO_JSON]`, e.g.
//! `'{"tracker": {"gimbal_min_deg": -30, "gimbal_max_deg": 30, "mag_limit": 4}}'`.

use pads_core::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = std::env::args().nth(1).unwrap_or_else(|| "{}".into());
    // Every field is validated: an error names the field, the value and the allowed range.
    let scenario = Scenario::from_json(&text)?.resolve()?;
    let catalog = Catalog::hipparcos().prepare(scenario.epoch.as_ref());
    let found = availability::compute(&scenario.availability_input(), &catalog);
    println!(
        "{} sightings per orbit; largest gap {:.2}° ({:.1} min), mean gap {:.2}°",
        found.sightings.len(),
        found.gaps.max_deg,
        found.gaps.max_s / 60.0,
        found.gaps.mean_deg
    );
    println!("first sightings (time, orbit angle, gimbal angle, star, magnitude):");
    for s in found.sightings.iter().take(5) {
        println!(
            "  {:8.1} s  {:7.2}°  {:+7.2}°  {:<16} {:.2}",
            s.t_s, s.orbit_angle_deg, s.gimbal_relative_deg, s.star.name, s.star.mag
        );
    }
    Ok(())
}
