//! The page's work per control change, natively, for the wasm/native ratio in BENCHMARKS.md:
//! `cargo bench -p pads-web --bench api`.
//!
//! Each iteration alternates between two scenarios (the default baseline with ±45° and ±44°), so
//! the engine's cache never answers, as when a control changes.

use criterion::{Criterion, criterion_group, criterion_main};
use pads_web::api::{self, Pads};
use std::hint::black_box;

const A: &str = "{}";
const B: &str = r#"{"tracker": {"gimbal_min_deg": -44, "gimbal_max_deg": 44}}"#;

fn bench(c: &mut Criterion) {
    let e = Pads::new();
    // Decode the catalog once, as the page does at start.
    e.analysis(A).expect("baseline");
    let mut flip = false;
    c.bench_function("availability (analysis + JSON value of the result)", |b| {
        b.iter(|| {
            flip = !flip;
            let a = e.analysis(if flip { A } else { B }).expect("valid");
            black_box(serde_json::to_value(&a.availability).expect("serialisable"))
        })
    });
    c.bench_function(
        "page engine phase (validate, availability, 24 h covariance, budget, 4 charts, comparison)",
        |b| {
            b.iter(|| {
                flip = !flip;
                let s = if flip { A } else { B };
                black_box(api::validate(s));
                let a = e.analysis(s).expect("valid");
                black_box(serde_json::to_value(&a.availability).expect("serialisable"));
                black_box(e.sky_map_svg(s, 880.0, 460.0).expect("chart"));
                black_box(e.gap_chart_svg(s, 880.0, 480.0).expect("chart"));
                black_box(e.attitude_history_svg(s, 880.0, 480.0).expect("chart"));
                black_box(e.gyro_curve_svg(s, 880.0, 370.0).expect("chart"));
                black_box(serde_json::to_value(&*a.covariance().expect("run")).expect("json"));
                black_box(serde_json::to_value(&*a.budget().expect("budget")).expect("json"));
                black_box(e.fidelity_comparison(s).expect("comparison"))
            })
        },
    );
    let r = pads_core::Scenario::default().resolve().expect("valid");
    let a = e.analysis(A).expect("valid");
    let schedule = a.schedule();
    c.bench_function("covariance::run, 24 h, 1000-point dense history", |b| {
        b.iter(|| {
            black_box(pads_core::covariance::run(&r.covariance_config(), &schedule).expect("run"))
        })
    });
    c.bench_function("budget::compute", |b| {
        b.iter(|| black_box(pads_core::analysis::budget(&r, &schedule).expect("budget")))
    });
    c.bench_function(
        "fidelity comparison (two availability + covariance runs)",
        |b| b.iter(|| black_box(e.fidelity_comparison(A).expect("comparison"))),
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
