//! Covariance and Monte-Carlo throughput (BENCHMARKS.md, "Covariance analysis").
//!
//! Baseline: the report's case (1974 star list, geosynchronous orbit geo1974, boresight S ±45°,
//! mag ≤ 3.5, spring: 104 sightings per orbit), 24 hours, corrected arithmetic unless named.
//! `cargo bench -p pads-core --bench covariance`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pads_core::covariance::{self, RunOptions, Schedule};
use pads_core::fidelity::Fidelity;
use pads_core::montecarlo::{self, MonteCarloConfig};
use pads_core::scenario::ResolvedScenario;
use std::hint::black_box;
use std::time::Duration;

fn baseline(duration_s: f64, fidelity: Fidelity) -> (ResolvedScenario, Schedule) {
    let mut s = pads_core::Scenario::from_json(
        r#"{"catalog": "seed1974", "orbit": {"preset": "geo1974"}}"#,
    )
    .unwrap()
    .resolve()
    .unwrap();
    s.filter.duration_s = duration_s;
    s.fidelity = fidelity;
    let schedule = pads_core::analysis::schedule(&s, &pads_core::catalog::Catalog::seed1974());
    (s, schedule)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("covariance");
    for (name, duration, fidelity, options) in [
        (
            "24h_corrected_full",
            86_400.0,
            Fidelity::Corrected,
            RunOptions {
                dense_points: 0,
                ..Default::default()
            },
        ),
        (
            "24h_corrected_dense1000",
            86_400.0,
            Fidelity::Corrected,
            RunOptions::default(),
        ),
        (
            "24h_corrected_recursion_only",
            86_400.0,
            Fidelity::Corrected,
            RunOptions {
                dense_points: 0,
                performance_measures: false,
                ..Default::default()
            },
        ),
        (
            "24h_seed1974",
            86_400.0,
            Fidelity::Seed1974,
            RunOptions {
                dense_points: 0,
                ..Default::default()
            },
        ),
        (
            "10d_corrected_full",
            864_000.0,
            Fidelity::Corrected,
            RunOptions {
                dense_points: 0,
                ..Default::default()
            },
        ),
        (
            "10d_corrected_recursion_only",
            864_000.0,
            Fidelity::Corrected,
            RunOptions {
                dense_points: 0,
                performance_measures: false,
                ..Default::default()
            },
        ),
    ] {
        let (s, schedule) = baseline(duration, fidelity);
        let updates = schedule.updates_until(duration) as u64;
        g.throughput(Throughput::Elements(updates));
        g.bench_function(name, |b| {
            b.iter(|| {
                covariance::run_with(
                    black_box(&s.covariance_config()),
                    black_box(&schedule),
                    &options,
                )
                .unwrap()
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("montecarlo");
    let (s, schedule) = baseline(86_400.0, Fidelity::Corrected);
    g.throughput(Throughput::Elements(
        1000 * schedule.updates_until(86_400.0) as u64,
    ));
    g.bench_function("1000_runs_24h", |b| {
        b.iter(|| {
            montecarlo::run(
                black_box(&s.covariance_config()),
                black_box(&schedule),
                &MonteCarloConfig {
                    runs: 1000,
                    seed: 1,
                },
            )
            .unwrap()
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
