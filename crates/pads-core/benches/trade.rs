//! Trade-study throughput (BENCHMARKS.md, "Trade studies"): the issue's grid — the default
//! scenario (GEO, Hipparcos, the report's baseline) over gimbal freedom ±10…86° × gyro σ_v
//! 0.02…0.40″/√s, 20 × 20 = 400 design points, every metric (availability, the 24 h covariance
//! run, the budget with its source split) — evaluated by the trade engine on 1 and 2 threads,
//! beside the naive loop: one full independent analysis per point, as the single-point commands
//! run it (resolve, prepare the catalog, schedule, covariance, budget with its own filter runs).
//! `cargo bench -p pads-core --bench trade`

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pads_core::analysis::{self, trade::EvalContext, trade::TradeStudy};
use pads_core::catalog::{Catalog, PreparedCatalog};
use pads_core::covariance::RunOptions;
use pads_core::error::PadsError;
use pads_core::scenario::ResolvedScenario;
use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

const GRID: &str = r#"{"vary": [
    {"path": "tracker.gimbal_freedom_deg", "values": "10:86:4"},
    {"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": "0.02:0.4:0.02"}]}"#;

fn bench(c: &mut Criterion) {
    let study = TradeStudy::from_json(GRID).unwrap();
    let all: Vec<usize> = (0..study.points()).collect();
    assert_eq!(all.len(), 400);
    let base = pads_core::Scenario::default().resolve().unwrap();
    let prepared = Arc::new(Catalog::hipparcos().prepare(base.epoch.as_ref()));
    let catalogs = move |_r: &ResolvedScenario| -> Result<Arc<PreparedCatalog>, PadsError> {
        Ok(prepared.clone())
    };
    let mut g = c.benchmark_group("trade");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(10));
    g.throughput(Throughput::Elements(all.len() as u64));
    for jobs in [1, 2] {
        g.bench_function(format!("engine_400_points_jobs_{jobs}"), |b| {
            b.iter(|| {
                let mut ctx = EvalContext::new(&catalogs, jobs);
                black_box(study.run(&all, &mut ctx, &mut |_, _| true).unwrap())
            })
        });
    }
    // The naive loop on a 40-point slice (every 10th point: it is ~100× slower).
    let slice: Vec<usize> = all.iter().copied().step_by(10).collect();
    g.throughput(Throughput::Elements(slice.len() as u64));
    g.bench_function("naive_loop_40_points", |b| {
        b.iter(|| {
            for &i in &slice {
                let r = study.point_scenario(i).unwrap().resolve().unwrap();
                let schedule = analysis::schedule(&r, &Catalog::hipparcos());
                let cov = analysis::covariance(&r, &schedule, &RunOptions::default()).unwrap();
                let bud = analysis::budget(&r, &schedule).unwrap();
                black_box((cov, bud));
            }
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
