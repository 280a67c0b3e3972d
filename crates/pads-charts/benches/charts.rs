//! Chart benchmarks (numbers in BENCHMARKS.md): the SVG of the page's charts for the default
//! scenario at a desktop width (800 px) and a phone width (390 px), each sized by
//! `size_for_width`; the layout alone (`SkyChart::new`: caption and legend wrapping, ticks, the
//! drawn-star list); and a hover pick on the sky maps (nearest of ≈ 1500 drawn stars) and the
//! attitude chart (interpolation at the cursor).

use criterion::{Criterion, criterion_group, criterion_main};
use pads_charts::attitude::covariance_chart;
use pads_charts::celestial::CelestialChart;
use pads_charts::gaps::GapChart;
use pads_charts::sky::SkyChart;
use pads_charts::{ChartKind, size_for_width};
use pads_core::Scenario;
use pads_core::availability;
use pads_core::catalog::Catalog;
use pads_core::covariance::{self, Schedule};
use std::hint::black_box;

fn charts(c: &mut Criterion) {
    let s = Scenario::default().resolve().expect("default scenario");
    let prepared = Catalog::hipparcos().prepare(s.epoch.as_ref());
    let input = s.availability_input();
    let a = availability::compute(&input, &prepared);
    let cov = covariance::run(&s.covariance_config(), &Schedule::from_availability(&a))
        .expect("covariance");
    for width in [800.0, 390.0] {
        let size = |k| size_for_width(k, width).expect("size");
        c.bench_function(&format!("sky svg {width}"), |b| {
            b.iter(|| black_box(SkyChart::new(&input, &prepared, &a, size(ChartKind::Sky)).svg()))
        });
        c.bench_function(&format!("celestial svg {width}"), |b| {
            b.iter(|| {
                black_box(
                    CelestialChart::new(&input, &prepared, &a, size(ChartKind::Celestial)).svg(),
                )
            })
        });
        c.bench_function(&format!("gaps svg {width}"), |b| {
            b.iter(|| black_box(GapChart::new(&a, &s.tracker, size(ChartKind::Gaps).into()).svg()))
        });
        c.bench_function(&format!("attitude svg {width}"), |b| {
            b.iter(|| {
                black_box(
                    covariance_chart(
                        &cov,
                        Some(s.budget.goal_arcsec),
                        Some(s.filter.settle_s),
                        size(ChartKind::Attitude).into(),
                    )
                    .and_then(|ch| ch.svg()),
                )
            })
        });
    }
    let size = size_for_width(ChartKind::Sky, 800.0).expect("size");
    c.bench_function("sky layout 800", |b| {
        b.iter(|| black_box(SkyChart::new(&input, &prepared, &a, size)))
    });
    let sky = SkyChart::new(&input, &prepared, &a, size);
    let p = sky.layout().panels[0].plot_px;
    let (x, y) = ((p.left + p.width / 3) as f64, (p.top + p.height / 2) as f64);
    c.bench_function("sky pick", |b| b.iter(|| black_box(sky.pick(x, y))));
    let celestial = CelestialChart::new(&input, &prepared, &a, size);
    c.bench_function("celestial pick", |b| {
        b.iter(|| black_box(celestial.pick(x, y)))
    });
    let att = covariance_chart(
        &cov,
        Some(s.budget.goal_arcsec),
        Some(s.filter.settle_s),
        size_for_width(ChartKind::Attitude, 800.0)
            .expect("size")
            .into(),
    )
    .expect("chart");
    let p = att.layout().panels[0].plot_px;
    let (x, y) = ((p.left + p.width / 2) as f64, (p.top + p.height / 2) as f64);
    c.bench_function("attitude pick", |b| b.iter(|| black_box(att.pick(x, y))));
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30);
    targets = charts
}
criterion_main!(benches);
