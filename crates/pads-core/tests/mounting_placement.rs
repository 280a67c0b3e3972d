//! The placement search and joint availability against independent computations.
//!
//! - Joint availability of given heads equals `fixed_head::availability`'s combined figures
//!   (`any_available_fraction`, `max_combined_outage_s`) exactly, and its at-least-two
//!   fraction a dense sampling of the heads' available sets (to the sampling step).
//! - With one free head the search is exhaustive: its best equals the best of every feasible
//!   candidate evaluated independently with `joint_availability`.
//! - Property (random orbits, suns, heads, grids, separations, exclusions): the search never
//!   returns a placement worse than one it evaluated; the best and the runners-up are
//!   evaluated placements, ranked, distinct, feasible, and their figures are
//!   `joint_availability`'s for their boresights.

use pads_core::analysis::mounting::mount_inputs;
use pads_core::catalog::Catalog;
use pads_core::mounting::grid::{self, angle_between_deg};
use pads_core::mounting::placement::{
    ExclusionCone, JointFigures, Objective, PlacementError, PlacementHead, PlacementSpec,
    joint_availability, place_heads, place_heads_observed,
};
use pads_core::mounting::{MapArgs, MountDate};
use pads_core::tracker::arcs::ArcSet;
use pads_core::tracker::fixed_head::{self, HeadConfig};
use pads_core::{ResolvedScenario, Scenario};
use proptest::prelude::*;

fn scenario(json: &str) -> ResolvedScenario {
    Scenario::from_json(json).unwrap().resolve().unwrap()
}

fn head(b: [f64; 3], base: &HeadConfig) -> HeadConfig {
    HeadConfig {
        boresight_body: b,
        ..base.clone()
    }
}

#[test]
fn joint_availability_equals_the_fixed_head_analysis() {
    let s = scenario(
        r#"{"orbit": {"preset": "leo500"}, "epoch_utc": "2026-09-01T00:00:00Z",
            "tracker": {"heads": [{"moon_exclusion_deg": 15, "fov_deg": 14}]}}"#,
    );
    let inputs = mount_inputs(&s, &MapArgs::default());
    let prepared = Catalog::hipparcos().prepare(s.epoch.as_ref());
    let dirs = grid::fibonacci_directions(60);
    let date = &inputs.dates[0];
    let mut partial = 0;
    for k in 0..20 {
        let heads: Vec<HeadConfig> = (0..2 + k % 3)
            .map(|j| head(dirs[(7 * k + 13 * j) % 60], &inputs.head))
            .collect();
        let joint = joint_availability(&inputs.dates, &prepared, &heads);
        let fh = fixed_head::availability(
            &date.orbit,
            &heads,
            &nalgebra::Vector3::from(date.sun),
            date.epoch.as_ref(),
            &prepared,
        );
        assert_eq!(joint.at_least_one_fraction, fh.any_available_fraction);
        assert_eq!(joint.worst_at_least_one_fraction, fh.any_available_fraction);
        assert_eq!(joint.max_combined_outage_s, fh.max_combined_outage_s);
        // At least two: sample the heads' own available sets.
        let sets: Vec<ArcSet> = heads
            .iter()
            .map(|h| {
                fixed_head::head_availability(
                    &date.orbit,
                    h,
                    0,
                    &nalgebra::Vector3::from(date.sun),
                    date.epoch.as_ref(),
                    &prepared,
                )
                .1
            })
            .collect();
        let steps = 20_000;
        let two = (0..steps)
            .filter(|i| {
                let a = (*i as f64 + 0.5) * std::f64::consts::TAU / steps as f64;
                sets.iter().filter(|s| s.contains(a)).count() >= 2
            })
            .count() as f64
            / steps as f64;
        let arcs: usize = sets.iter().map(|s| s.arcs().len()).sum();
        assert!(
            (joint.at_least_two_fraction - two).abs() <= 2.0 * arcs as f64 / steps as f64,
            "{} vs {two}",
            joint.at_least_two_fraction
        );
        if joint.at_least_two_fraction > 0.0 && joint.at_least_two_fraction < 1.0 {
            partial += 1;
        }
    }
    assert!(partial >= 3, "{partial}");
}

#[test]
fn one_free_head_is_placed_at_the_best_feasible_candidate() {
    let s = scenario(
        r#"{"catalog": "seed1974", "tracker": {"heads": [{"mag_limit": 3.5, "min_stars": 3, "fov_deg": 12}]}}"#,
    );
    let inputs = mount_inputs(&s, &MapArgs::default());
    let prepared = Catalog::seed1974().prepare(None);
    let candidates = grid::fibonacci_directions(120);
    let fixed = grid::normalised([0.3, -0.6, -0.7]);
    let mut spec = PlacementSpec::new(
        vec![
            PlacementHead {
                config: head(fixed, &inputs.head),
                fixed: true,
            },
            PlacementHead {
                config: inputs.head.clone(),
                fixed: false,
            },
        ],
        candidates.clone(),
    );
    spec.min_separation_deg = 50.0;
    spec.exclusions = vec![ExclusionCone {
        axis_body: [0.0, 1.0, 0.0],
        half_angle_deg: 40.0,
    }];
    let r = place_heads(&inputs.dates, &prepared, &spec, &mut |_, _| true).unwrap();
    let mut best: Option<(JointFigures, [f64; 3])> = None;
    let mut feasible = 0;
    for &c in &candidates {
        if angle_between_deg(c, fixed) < 50.0 || angle_between_deg(c, [0.0, 1.0, 0.0]) <= 40.0 {
            continue;
        }
        feasible += 1;
        let j = joint_availability(
            &inputs.dates,
            &prepared,
            &[head(fixed, &inputs.head), head(c, &inputs.head)],
        );
        let better = best.as_ref().is_none_or(|(b, _)| {
            (
                j.at_least_one_fraction,
                j.at_least_two_fraction,
                -j.max_combined_outage_s,
            ) > (
                b.at_least_one_fraction,
                b.at_least_two_fraction,
                -b.max_combined_outage_s,
            )
        });
        if better {
            best = Some((j, c));
        }
    }
    assert_eq!(r.evaluated, feasible);
    let (bj, _) = best.unwrap();
    assert_eq!(r.best.joint, bj);
    assert!(
        r.best.joint.at_least_one_fraction < 1.0,
        "the case must discriminate"
    );
    assert_eq!(r.best.heads[0].figures.boresight_body, fixed);
}

fn key(f: &JointFigures, o: Objective) -> (f64, f64, f64) {
    match o {
        Objective::AtLeastOne => (
            f.at_least_one_fraction,
            f.at_least_two_fraction,
            -f.max_combined_outage_s,
        ),
        Objective::AtLeastTwo => (
            f.at_least_two_fraction,
            f.at_least_one_fraction,
            -f.max_combined_outage_s,
        ),
    }
}

#[derive(Debug, Clone)]
struct Case {
    radius_km: f64,
    inclination_deg: f64,
    raan_deg: f64,
    sun_longitude_deg: f64,
    fov_deg: f64,
    min_stars: usize,
    grid: usize,
    heads: usize,
    fixed: usize,
    fixed_dirs: Vec<[f64; 3]>,
    separation_deg: f64,
    exclusions: Vec<ExclusionCone>,
    two: bool,
    dates: usize,
    starts: usize,
}

fn unit() -> impl Strategy<Value = [f64; 3]> {
    (-1.0f64..1.0, 0.0f64..std::f64::consts::TAU).prop_map(|(y, lon)| {
        let r = (1.0 - y * y).sqrt();
        [r * lon.cos(), y, r * lon.sin()]
    })
}

fn case() -> impl Strategy<Value = Case> {
    (
        (
            6_700.0f64..45_000.0,
            0.0f64..180.0,
            0.0f64..360.0,
            0.0f64..360.0,
        ),
        (10.0f64..50.0, 1usize..4, 20usize..70),
        (2usize..5, 0usize..2, prop::collection::vec(unit(), 2)),
        (
            prop_oneof![Just(0.0), 10.0f64..80.0],
            prop::collection::vec((unit(), 5.0f64..60.0), 0..3),
        ),
        (any::<bool>(), 1usize..3, 1usize..4),
    )
        .prop_map(
            |((r, i, o, l), (fov, k, g), (h, f, fd), (sep, ex), (two, d, st))| Case {
                radius_km: r,
                inclination_deg: i,
                raan_deg: o,
                sun_longitude_deg: l,
                fov_deg: fov,
                min_stars: k,
                grid: g,
                heads: h,
                fixed: f.min(h - 1),
                fixed_dirs: fd,
                separation_deg: sep,
                exclusions: ex
                    .into_iter()
                    .map(|(a, half)| ExclusionCone {
                        axis_body: a,
                        half_angle_deg: half,
                    })
                    .collect(),
                two,
                dates: d,
                starts: st,
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    #[test]
    fn the_search_never_returns_a_placement_worse_than_one_it_evaluated(c in case()) {
        let s = scenario(&format!(
            r#"{{"catalog": "seed1974", "sun_longitude_deg": {},
                "orbit": {{"radius_km": {}, "inclination_deg": {}, "raan_deg": {}}},
                "tracker": {{"heads": [{{"fov_deg": {}, "min_stars": {}, "mag_limit": 4}}]}}}}"#,
            c.sun_longitude_deg, c.radius_km, c.inclination_deg, c.raan_deg, c.fov_deg, c.min_stars
        ));
        let args = MapArgs { dates: c.dates, span_days: 180.0, ..MapArgs::default() };
        let inputs = mount_inputs(&s, &args);
        let dates: &[MountDate] = &inputs.dates;
        let prepared = Catalog::seed1974().prepare(None);
        let heads: Vec<PlacementHead> = (0..c.heads)
            .map(|h| PlacementHead {
                config: head(if h < c.fixed { c.fixed_dirs[h] } else { [0.0, 0.0, -1.0] }, &inputs.head),
                fixed: h < c.fixed,
            })
            .collect();
        let mut spec = PlacementSpec::new(heads, grid::fibonacci_directions(c.grid));
        spec.min_separation_deg = c.separation_deg;
        spec.exclusions = c.exclusions.clone();
        spec.objective = if c.two { Objective::AtLeastTwo } else { Objective::AtLeastOne };
        spec.starts = c.starts;
        spec.runner_ups = 3;
        let mut log: Vec<(Vec<[f64; 3]>, JointFigures)> = Vec::new();
        let result = place_heads_observed(dates, &prepared, &spec, &mut |_, _| true, &mut |d, f| {
            log.push((d.to_vec(), *f));
        });
        let r = match result {
            Err(PlacementError::Infeasible) => {
                prop_assert!(log.is_empty());
                return Ok(());
            }
            other => other.unwrap(),
        };
        prop_assert_eq!(r.evaluated, log.len());
        let o = spec.objective;
        let best_key = key(&r.best.joint, o);
        for (_, f) in &log {
            prop_assert!(key(f, o) <= best_key, "evaluated {:?} beats returned {:?}", f, r.best.joint);
        }
        let dirs = |p: &pads_core::mounting::placement::Placement| -> Vec<[f64; 3]> {
            p.heads.iter().map(|h| h.figures.boresight_body).collect()
        };
        let mut previous = best_key;
        let mut seen: Vec<Vec<[f64; 3]>> = Vec::new();
        for p in std::iter::once(&r.best).chain(&r.runner_ups) {
            let d = dirs(p);
            // Evaluated, with these very figures.
            prop_assert!(log.iter().any(|(ld, lf)| *ld == d && *lf == p.joint));
            prop_assert!(key(&p.joint, o) <= previous);
            previous = key(&p.joint, o);
            // Distinct (as sets of directions: identical heads are interchangeable).
            let mut sorted = d.clone();
            sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
            prop_assert!(!seen.contains(&sorted));
            seen.push(sorted);
            // Feasible.
            for (i, a) in d.iter().enumerate() {
                for b in &d[i + 1..] {
                    prop_assert!(angle_between_deg(*a, *b) >= c.separation_deg);
                }
                if !p.heads[i].fixed {
                    prop_assert!(spec.candidates.contains(a));
                    for e in &c.exclusions {
                        let ax = grid::normalised(e.axis_body);
                        prop_assert!(angle_between_deg(*a, ax) > e.half_angle_deg);
                    }
                }
            }
            // The figures are joint_availability's for these boresights.
            let configs: Vec<HeadConfig> = d.iter().map(|&b| head(b, &inputs.head)).collect();
            prop_assert_eq!(joint_availability(dates, &prepared, &configs), p.joint);
        }
    }
}

#[test]
fn placement_specs_are_validated() {
    let base = HeadConfig::example();
    let free = PlacementHead {
        config: base.clone(),
        fixed: false,
    };
    let cands = grid::fibonacci_directions(30);
    let fields = |spec: &PlacementSpec| -> Vec<String> {
        spec.validate(1)
            .unwrap_err()
            .into_iter()
            .map(|e| e.field)
            .collect()
    };
    let mut one = PlacementSpec::new(vec![free.clone()], cands.clone());
    assert!(fields(&one).contains(&"heads".to_string()));
    one.heads = vec![free.clone(); 5];
    assert!(fields(&one).contains(&"heads".to_string()));
    let mut s = PlacementSpec::new(vec![free.clone(), free.clone()], cands.clone());
    assert!(s.validate(1).is_ok());
    s.min_separation_deg = -1.0;
    s.exclusions = vec![ExclusionCone {
        axis_body: [0.0, 0.0, 0.0],
        half_angle_deg: 200.0,
    }];
    s.starts = 0;
    s.tolerance_loss = 2.0;
    let f = fields(&s);
    for want in [
        "min_separation_deg",
        "exclude[0].half_angle_deg",
        "exclude[0].axis_body",
        "starts",
        "tolerance_loss",
    ] {
        assert!(f.contains(&want.to_string()), "{want}: {f:?}");
    }
    let all_fixed = PlacementSpec::new(
        vec![
            PlacementHead {
                config: base.clone(),
                fixed: true,
            };
            2
        ],
        cands.clone(),
    );
    assert!(fields(&all_fixed).contains(&"heads".to_string()));
    // The work bound.
    let big = PlacementSpec::new(vec![free.clone(); 4], grid::fibonacci_directions(40_000));
    assert!(
        big.validate(12).unwrap_err()[0]
            .field
            .starts_with("(placement)")
    );
}
