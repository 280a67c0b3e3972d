//! Mounting map and head placement (BENCHMARKS.md, "Mounting map"): the default head
//! (20° field, V ≤ 6, 3 stars, sun 45°, earth margin 15°) over the 2 578 directions of the
//! default 4° grid on the default scenario (GEO, Hipparcos), one orbit and 12 dates over a
//! year (J2 node drift: every date its own orbit plane, the worst case; and the plane held
//! fixed), the same on a dated sun-synchronous LEO with the moon exclusion, and a two-head
//! placement.
//! `cargo bench -p pads-core --bench mounting`

use criterion::{Criterion, criterion_group, criterion_main};
use pads_core::analysis::mounting::mount_inputs;
use pads_core::catalog::Catalog;
use pads_core::mounting::placement::{PlacementHead, PlacementSpec, place_heads};
use pads_core::mounting::{MapArgs, NodeMotion, mount_map};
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
    let mut g = c.benchmark_group("mounting");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(8));
    let leo = r#"{"orbit": {"preset": "leo500", "raan_deg": 90}, "epoch_utc": "2026-03-20T06:00:00Z",
                  "tracker": {"kind": "fixed_head", "heads": [{"moon_exclusion_deg": 20}]}}"#;
    let cases = [
        ("geo_1_date", "{}", 1, NodeMotion::J2),
        ("geo_12_dates_j2", "{}", 12, NodeMotion::J2),
        ("geo_12_dates_fixed_node", "{}", 12, NodeMotion::Fixed),
        ("leo_moon_1_date", leo, 1, NodeMotion::J2),
        ("leo_moon_12_dates_j2", leo, 12, NodeMotion::J2),
    ];
    for (name, json, dates, node) in cases {
        let s = scenario(json);
        let args = MapArgs {
            dates,
            node,
            ..MapArgs::default()
        };
        let inputs = mount_inputs(&s, &args);
        let prepared = cat.prepare(s.epoch.as_ref());
        let dirs = args.directions();
        g.bench_function(format!("map_{name}"), |b| {
            b.iter(|| black_box(mount_map(&inputs, &prepared, &dirs, &mut |_, _| true).unwrap()))
        });
    }
    // The catalog preparation the page does once per epoch, for scale.
    g.bench_function("prepare_catalog", |b| {
        b.iter(|| black_box(cat.prepare(None)))
    });
    for (name, dates) in [("place_2_heads_1_date", 1), ("place_2_heads_12_dates", 12)] {
        let s = scenario("{}");
        let args = MapArgs {
            dates,
            ..MapArgs::default()
        };
        let inputs = mount_inputs(&s, &args);
        let prepared = cat.prepare(None);
        let free = PlacementHead {
            config: inputs.head.clone(),
            fixed: false,
        };
        let mut spec = PlacementSpec::new(vec![free.clone(), free], args.directions());
        spec.min_separation_deg = 30.0;
        g.bench_function(name, |b| {
            b.iter(|| {
                black_box(place_heads(&inputs.dates, &prepared, &spec, &mut |_, _| true).unwrap())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
