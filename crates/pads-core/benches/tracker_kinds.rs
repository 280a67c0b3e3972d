//! Tracker kinds (BENCHMARKS.md, "Tracker kinds"): the schedule of each kind over one orbit and
//! its 24-hour corrected covariance, and the whole `pads compare`, on the default scenario
//! (Hipparcos, GEO, boresight S ±45°, mag ≤ 3.5, two-axis ±10° inner every 300 s, one fixed
//! head with 10 s outputs).
//! `cargo bench -p pads-core --bench tracker_kinds`

use criterion::{Criterion, criterion_group, criterion_main};
use pads_core::analysis::compare;
use pads_core::catalog::Catalog;
use pads_core::covariance::RunOptions;
use std::hint::black_box;
use std::time::Duration;

fn scenario(json: &str) -> pads_core::ResolvedScenario {
    pads_core::Scenario::from_json(json)
        .unwrap()
        .resolve()
        .unwrap()
}

fn bench(c: &mut Criterion) {
    let cat = Catalog::hipparcos();
    let mut g = c.benchmark_group("tracker_kinds");
    g.measurement_time(Duration::from_secs(4));
    let cases = [
        ("single_gimbal", r#"{}"#),
        (
            "single_gimbal_passes5",
            r#"{"tracker": {"cross_scan_fov_deg": 2, "measurements_per_pass": 5}}"#,
        ),
        ("two_axis_brightest", r#"{"tracker": {"kind": "two_axis"}}"#),
        (
            "two_axis_best_conditioned",
            r#"{"tracker": {"kind": "two_axis", "two_axis": {"selection": "best_conditioned"}}}"#,
        ),
        ("fixed_head", r#"{"tracker": {"kind": "fixed_head"}}"#),
    ];
    let options = RunOptions {
        dense_points: 0,
        ..Default::default()
    };
    for (name, json) in cases {
        let s = scenario(json);
        g.bench_function(format!("schedule_{name}"), |b| {
            b.iter(|| black_box(pads_core::analysis::schedule(&s, &cat)))
        });
        let schedule = pads_core::analysis::schedule(&s, &cat);
        let updates = pads_core::analysis::covariance(&s, &schedule, &options)
            .unwrap()
            .updates;
        eprintln!(
            "{name}: {} measurements per orbit, {updates} updates in 24 h",
            schedule.sightings.len()
        );
        g.bench_function(format!("covariance_24h_{name}"), |b| {
            b.iter(|| black_box(pads_core::analysis::covariance(&s, &schedule, &options).unwrap()))
        });
    }
    let s = scenario("{}");
    g.bench_function("compare_all_kinds", |b| {
        b.iter(|| black_box(compare::compare(&s, &cat, 0).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
