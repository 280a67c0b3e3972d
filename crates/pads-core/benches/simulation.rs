//! The nonlinear simulation: truth + multiplicative EKF (BENCHMARKS.md, "Simulation").
//!
//! One run of 24 h at the default 10 Hz gyro rate (864 000 gyro samples): the default GEO
//! single gimbal (114 updates), the two-axis gimbal (289), fixed heads on a 500 km LEO (8 641
//! updates of three scalars), and the calibration filter (18 states) with a pitch manoeuvre.
//! Throughput is in gyro samples; runs/s is its inverse time. The covariance reference and the
//! schedule are prepared once, outside the timing.
//! `cargo bench -p pads-core --bench simulation`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pads_core::analysis::simulation;
use pads_core::simulation::{self as sim, SimulationConfig};
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("simulation");
    g.measurement_time(Duration::from_secs(10));
    g.sample_size(10);
    for (name, json) in [
        ("geo_single_gimbal_24h_10hz", "{}"),
        (
            "geo_two_axis_24h_10hz",
            r#"{"tracker": {"kind": "two_axis"}}"#,
        ),
        (
            "leo_fixed_heads_24h_10hz",
            r#"{"orbit": {"preset": "leo500"}, "tracker": {"kind": "fixed_head"}}"#,
        ),
        (
            "geo_calibration_pitch_turn_24h_10hz",
            r#"{"calibration": {"maneuvers": [{"axis": "pitch", "start_s": 20000, "rate_deg_per_s": 0.5}]}}"#,
        ),
    ] {
        let s = pads_core::Scenario::from_json(json)
            .unwrap()
            .resolve()
            .unwrap();
        let p = simulation::prepare(&s, None).unwrap();
        let config = SimulationConfig {
            runs: 1,
            seed: 1,
            gyro_rate_hz: 10.0,
        };
        let samples = sim::run(&p.inputs, &p.reference, &config, |_, _| true)
            .unwrap()
            .gyro_samples_per_run;
        g.throughput(Throughput::Elements(samples as u64));
        g.bench_function(name, |b| {
            b.iter(|| sim::run(black_box(&p.inputs), &p.reference, &config, |_, _| true).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
