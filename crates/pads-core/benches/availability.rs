//! Availability benchmarks (numbers in BENCHMARKS.md).
//!
//! - One orbit over every star of a catalog (magnitude limit above the faintest star, so each
//!   star goes through the sun and both crossing tests): the shipped Hipparcos extract and a
//!   synthetic 2.5-million-star catalog (Tycho-2 size), reported as star evaluations per second.
//! - One orbit of the default scenario, and a 365-day season sweep of it.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pads_core::Scenario;
use pads_core::availability::{self, raw_sightings};
use pads_core::catalog::{Catalog, MagnitudeSystem, Star};
use pads_core::sweep::season_sweep;
use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::hint::black_box;
use std::sync::Arc;

/// Uniformly distributed stars on the sphere, magnitudes uniform in [−1, 12].
fn synthetic_catalog(n: usize) -> Catalog {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1974);
    let stars = (0..n)
        .map(|i| {
            let z: f64 = rng.random_range(-1.0..1.0);
            let ra: f64 = rng.random_range(0.0..360.0);
            Star {
                id: i as u32,
                ra_deg: ra,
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

fn bench_full_scan(c: &mut Criterion, name: &str, catalog: &Arc<Catalog>) {
    let scenario = Scenario::from_json(r#"{"tracker": {"mag_limit": 20}}"#)
        .unwrap()
        .resolve()
        .unwrap();
    let prepared = catalog.prepare(None);
    let input = scenario.availability_input();
    let mut raw = Vec::new();
    let mut group = c.benchmark_group("availability_scan");
    group.throughput(Throughput::Elements(prepared.len() as u64));
    group.bench_function(name, |b| {
        b.iter(|| black_box(raw_sightings(&input, &prepared, &mut raw)))
    });
    group.finish();
}

fn scans(c: &mut Criterion) {
    let seed = Catalog::seed1974();
    bench_full_scan(c, "seed1974_250", &seed);
    let syn41k = Arc::new(synthetic_catalog(41_411));
    bench_full_scan(c, "synthetic_41k", &syn41k);
    let syn = Arc::new(synthetic_catalog(2_500_000));
    bench_full_scan(c, "synthetic_2.5M", &syn);
}

fn default_scenario(c: &mut Criterion) {
    let s = Scenario::default().resolve().unwrap();
    let catalog = Catalog::by_name(s.catalog, None).unwrap();
    let prepared = catalog.prepare(s.epoch.as_ref());
    c.bench_function("availability_default_one_orbit", |b| {
        b.iter(|| black_box(availability::compute(&s.availability_input(), &prepared)))
    });
    c.bench_function("sweep_default_365_days", |b| {
        b.iter(|| black_box(season_sweep(&s.sweep_input(), &prepared, 365)))
    });
    c.bench_function("prepare_default_catalog", |b| {
        b.iter(|| black_box(catalog.prepare(s.epoch.as_ref()).len()))
    });
}

criterion_group!(benches, scans, default_scenario);
criterion_main!(benches);
