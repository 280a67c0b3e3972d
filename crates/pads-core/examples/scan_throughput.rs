//! Star-evaluation throughput of the availability kernel, as the fastest of repeated runs —
//! the figure least affected by other load on the machine (the criterion bench
//! `cargo bench -p pads-core --bench availability` gives medians).
//!
//! `cargo run --release -p pads-core --example scan_throughput`

use pads_core::Scenario;
use pads_core::availability::raw_sightings;
use pads_core::catalog::{Catalog, MagnitudeSystem, Star};
use rand::{Rng, SeedableRng};

/// Uniformly distributed stars on the sphere, magnitudes uniform in [−1, 12] (as the bench).
fn synthetic(n: usize) -> Catalog {
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1974);
    let stars = (0..n)
        .map(|i| {
            let z: f64 = rng.random_range(-1.0..1.0);
            Star {
                id: i as u32,
                ra_deg: rng.random_range(0.0..360.0),
                dec_deg: z.asin().to_degrees(),
                pm_ra_mas_per_yr: 0.0,
                pm_dec_mas_per_yr: 0.0,
                mag: rng.random_range(-1.0..12.0),
                bv: None,
                name: None,
                hd: None,
            }
        })
        .collect();
    Catalog {
        name: "synthetic".into(),
        description: "uniform random stars".into(),
        id_prefix: String::new(),
        magnitude_system: MagnitudeSystem::Unspecified,
        position_epoch_jd_tt: 2_451_545.0,
        equinox_jd_tt: 2_451_545.0,
        stars,
    }
}

fn main() {
    // Magnitude limit above every star: each goes through the sun and both crossing tests.
    let s = Scenario::from_json(r#"{"tracker": {"mag_limit": 20}}"#)
        .expect("valid")
        .resolve()
        .expect("valid");
    for n in [250usize, 41_411, 2_500_000] {
        let catalog = std::sync::Arc::new(synthetic(n));
        let prepared = catalog.prepare(None);
        let input = s.availability_input();
        let mut raw = Vec::new();
        let reps = if n > 1_000_000 { 15 } else { 300 };
        let mut best = f64::INFINITY;
        for _ in 0..reps {
            let t = std::time::Instant::now();
            raw_sightings(&input, &prepared, &mut raw);
            best = best.min(t.elapsed().as_secs_f64());
        }
        println!(
            "{n:>9} stars: best of {reps}: {:.3} ms, {:.1} M star evaluations/s, {} sightings",
            best * 1e3,
            n as f64 / best / 1e6,
            raw.len()
        );
    }
}
