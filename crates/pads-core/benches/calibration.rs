//! The 18-state in-flight calibration filter (BENCHMARKS.md, "Calibration filter").
//!
//! Baseline: the report's case (1974 star list, geo1974, boresight S ±45°, mag ≤ 3.5, spring:
//! 104 sightings per orbit), 24 h, default calibration section; with and without three
//! one-turn manoeuvres at 0.5°/s (pitch, roll, yaw).
//! `cargo bench -p pads-core --bench calibration`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pads_core::calibration::{self, CalibrationOptions};
use pads_core::covariance::Schedule;
use std::hint::black_box;
use std::time::Duration;

fn scenario(calibration: &str) -> (pads_core::scenario::ResolvedScenario, Schedule) {
    let s = pads_core::Scenario::from_json(&format!(
        r#"{{"catalog": "seed1974", "orbit": {{"preset": "geo1974"}}, "calibration": {calibration}}}"#
    ))
    .unwrap()
    .resolve()
    .unwrap();
    let schedule = pads_core::analysis::schedule(&s, &pads_core::catalog::Catalog::seed1974());
    (s, schedule)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("calibration");
    g.measurement_time(Duration::from_secs(5));
    g.sample_size(20);
    for (name, cal) in [
        ("24h_no_maneuver", "{}"),
        (
            "24h_three_maneuvers",
            r#"{"maneuvers": [{"start_s": 20000, "axis": "pitch", "rate_deg_per_s": 0.5},
                {"start_s": 40000, "axis": "roll", "rate_deg_per_s": 0.5},
                {"start_s": 60000, "axis": "yaw", "rate_deg_per_s": 0.5}]}"#,
        ),
    ] {
        let (s, schedule) = scenario(cal);
        let config = s.calibration.clone().unwrap();
        let options = CalibrationOptions::default();
        let updates = calibration::run(&s.covariance_config(), &config, &schedule, &options)
            .unwrap()
            .updates;
        g.throughput(Throughput::Elements(updates as u64));
        g.bench_function(name, |b| {
            b.iter(|| {
                calibration::run(
                    black_box(&s.covariance_config()),
                    &config,
                    &schedule,
                    &options,
                )
                .unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
