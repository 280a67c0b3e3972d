//! Trade studies against the single-point analyses.
//!
//! Compared: every point of small grids (gimbal freedom × gyro σ_v on the default GEO Hipparcos
//! scenario; fidelity × magnitude limit; tracker kind × noise) with the analyses the
//! single-point commands run on that point's scenario document — `pads availability`'s count
//! and gaps (or `pads compare`'s for the other tracker kinds), `pads covariance` with its
//! default 1000-point history, `pads budget` with its own filter run. Equality is exact: the
//! study shares work (one prepared catalog, one schedule per group, the budget split from the
//! covariance run's trace, quadrature nodes kept between points) but must not change a bit.
//! Also: the parallel evaluation equals the serial one bit for bit and in order; an invalid
//! combination is that point's error naming the field, the value and the allowed range; the
//! plan's groups are the points that share a schedule.

use pads_core::analysis::trade::{
    EvalContext, PointMetrics, PointOutcome, TradePoint, TradeStudy, evaluate, needs_of,
};
use pads_core::analysis::{self, compare};
use pads_core::availability;
use pads_core::catalog::{Catalog, PreparedCatalog};
use pads_core::covariance::RunOptions;
use pads_core::error::PadsError;
use pads_core::scenario::ResolvedScenario;
use pads_core::scenario::trade::{Metric, TradeValue};
use pads_core::tracker::kinds::TrackerKind;
use std::sync::Arc;

fn prepared(r: &ResolvedScenario) -> Result<Arc<PreparedCatalog>, PadsError> {
    Ok(Arc::new(
        Catalog::by_name(r.catalog, None)?.prepare(r.epoch.as_ref()),
    ))
}

fn run(study: &TradeStudy, jobs: usize) -> Vec<TradePoint> {
    let catalogs = prepared;
    let mut context = EvalContext::new(&catalogs, jobs);
    let all: Vec<usize> = (0..study.points()).collect();
    study.run(&all, &mut context, &mut |_, _| true).unwrap()
}

/// The metrics of a scenario from the single-point analyses, as the commands run them.
fn single_point(r: &ResolvedScenario, metrics: &[Metric]) -> PointMetrics {
    let catalog = Catalog::by_name(r.catalog, None).unwrap();
    let schedule = analysis::schedule_by_name(r, None).unwrap();
    let (count, max_gap, mean_gap) = if r.tracker_kinds.kind == TrackerKind::SingleGimbal
        && r.schedule.is_none()
    {
        let a = availability::compute(&r.availability_input(), &catalog.prepare(r.epoch.as_ref()));
        (a.sightings.len(), a.gaps.max_deg, a.gaps.mean_deg)
    } else if r.schedule.is_some() {
        // A user list: its own count and largest interval (as `pads compare` measures one).
        let n = schedule.sightings.len();
        let gap = compare::max_gap_s(&schedule);
        (n, 360.0 * gap / schedule.period_s, 360.0 / n as f64)
    } else {
        let k = compare::summarise(
            r,
            r.tracker_kinds.kind,
            &catalog.prepare(r.epoch.as_ref()),
            0,
        )
        .unwrap();
        let n = k.sightings_per_orbit;
        let mean = if n == 0 { 360.0 } else { 360.0 / n as f64 };
        (n, k.max_gap_deg, mean)
    };
    let cov = analysis::covariance(r, &schedule, &RunOptions::default()).unwrap();
    let bud = analysis::budget(r, &schedule).unwrap();
    let s = cov.mean_sigma_arcsec;
    // The hardware of the point's kind, from the scenario's section as `pads compare` sums it.
    let (assemblies, heads) = match r.tracker_kinds.kind {
        TrackerKind::SingleGimbal => (&r.hardware.single_gimbal, 0),
        TrackerKind::TwoAxis => (&r.hardware.two_axis, 0),
        TrackerKind::FixedHead => (&r.hardware.fixed_head, r.tracker_kinds.heads.len()),
    };
    let hw = pads_core::hardware::totals(assemblies, heads);
    let all = PointMetrics {
        sightings_per_orbit: Some(count),
        max_gap_deg: Some(max_gap),
        mean_gap_deg: Some(mean_gap),
        mean_sigma_arcsec: Some(cov.mean_sigma_arcsec),
        rss_mean_sigma_arcsec: Some((s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt()),
        worst_sigma_arcsec: Some(cov.max_pre_sigma_after_settle_arcsec),
        final_bias_sigma_deg_per_h: Some(cov.final_bias_sigma_deg_per_h),
        budget_total_arcsec: Some(bud.total_arcsec),
        pass: Some(bud.meets_goal.iter().all(|&x| x)),
        margin_arcsec: Some(bud.margin_arcsec),
        mass_kg: Some(hw.mass_kg),
        power_w: Some(hw.power_w),
    };
    let mut m = PointMetrics::default();
    for x in metrics {
        match x {
            Metric::SightingsPerOrbit => m.sightings_per_orbit = all.sightings_per_orbit,
            Metric::MaxGapDeg => m.max_gap_deg = all.max_gap_deg,
            Metric::MeanGapDeg => m.mean_gap_deg = all.mean_gap_deg,
            Metric::MeanSigmaArcsec => m.mean_sigma_arcsec = all.mean_sigma_arcsec,
            Metric::RssMeanSigmaArcsec => m.rss_mean_sigma_arcsec = all.rss_mean_sigma_arcsec,
            Metric::WorstSigmaArcsec => m.worst_sigma_arcsec = all.worst_sigma_arcsec,
            Metric::FinalBiasSigmaDegPerH => {
                m.final_bias_sigma_deg_per_h = all.final_bias_sigma_deg_per_h
            }
            Metric::BudgetTotalArcsec => m.budget_total_arcsec = all.budget_total_arcsec,
            Metric::Pass => m.pass = all.pass,
            Metric::MarginArcsec => m.margin_arcsec = all.margin_arcsec,
            Metric::MassKg => m.mass_kg = all.mass_kg,
            Metric::PowerW => m.power_w = all.power_w,
        }
    }
    m
}

/// Every point of `study` equals the single-point analyses of its scenario; returns the points.
fn check_every_point(study: &TradeStudy) -> Vec<TradePoint> {
    let points = run(study, 1);
    assert_eq!(points.len(), study.points());
    for p in &points {
        let resolved = study.point_scenario(p.index).and_then(|doc| doc.resolve());
        match (&p.outcome, resolved) {
            (PointOutcome::Metrics(m), Ok(r)) => {
                assert_eq!(*m, single_point(&r, study.metrics()), "point {}", p.index)
            }
            (PointOutcome::Error(e), Err(v)) => assert_eq!(e.errors, v.errors()),
            (o, r) => panic!("point {}: {o:?} vs {r:?}", p.index),
        }
    }
    points
}

#[test]
fn every_point_equals_the_single_point_analysis() {
    let study = TradeStudy::from_json(
        r#"{"vary": [{"path": "tracker.gimbal_freedom_deg", "values": "30,60"},
            {"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": [0.05, 0.2]}]}"#,
    )
    .unwrap();
    let points = check_every_point(&study);
    // Sanity: the inputs matter (a wider gimbal sees more stars; a noisier gyro does worse).
    let m = |i: usize| match &points[i].outcome {
        PointOutcome::Metrics(m) => m.clone(),
        o => panic!("{o:?}"),
    };
    assert!(m(2).sightings_per_orbit > m(0).sightings_per_orbit);
    assert_eq!(m(0).sightings_per_orbit, m(1).sightings_per_orbit);
    assert!(m(1).budget_total_arcsec.unwrap()[1] > m(0).budget_total_arcsec.unwrap()[1]);
    // The 1974 arithmetic (its own covariance run, a corrected one for the budget) and a
    // subset of the metrics.
    let study = TradeStudy::from_json(
        r#"{"vary": [{"path": "fidelity", "values": "corrected,seed1974"},
            {"path": "tracker.mag_limit", "values": "3.5:4:0.5"}],
            "metrics": ["max_gap_deg", "worst_sigma_arcsec", "pass"]}"#,
    )
    .unwrap();
    let points = check_every_point(&study);
    let PointOutcome::Metrics(m) = &points[0].outcome else {
        panic!()
    };
    assert!(m.mean_sigma_arcsec.is_none() && m.pass.is_some() && m.max_gap_deg.is_some());
}

/// The other tracker kinds (their schedule shared by the noise values) and a user schedule.
#[test]
fn tracker_kinds_and_user_schedules_equal_the_single_point_analysis() {
    let study = TradeStudy::from_json(
        r#"{"scenario": {"catalog": "seed1974", "filter": {"duration_s": 20000}},
            "vary": [{"path": "tracker.kind", "values": ["two_axis", "fixed_head"]},
            {"path": "tracker.noise_arcsec", "values": [2, 4]}]}"#,
    )
    .unwrap();
    check_every_point(&study);
    let study = TradeStudy::from_json(
        r#"{"scenario": {"sightings": [{"t_s": 0, "gimbal_deg": 10}, {"t_s": 900, "gimbal_deg": -40},
            {"t_s": 2000, "gimbal_deg": 70}], "repeat_period_s": 5400},
            "vary": [{"path": "gyro.preset", "values": ["astrix200", "stim300"]}]}"#,
    )
    .unwrap();
    check_every_point(&study);
}

#[test]
fn parallel_equals_serial() {
    let study = TradeStudy::from_json(
        r#"{"vary": [{"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": "0.05:0.25:0.1"},
            {"path": "tracker.gimbal_freedom_deg", "values": "30,45,0"}]}"#,
    )
    .unwrap();
    let serial = run(&study, 1);
    let parallel = run(&study, 2);
    assert_eq!(serial, parallel);
    assert_eq!(
        serde_json::to_string(&serial).unwrap(),
        serde_json::to_string(&parallel).unwrap()
    );
    assert!(serial.iter().enumerate().all(|(i, p)| p.index == i));
    // Any piece, in any order, gives the same points.
    let catalogs = prepared;
    let mut context = EvalContext::new(&catalogs, 1);
    let piece = study
        .run(&[7, 2, 5], &mut context, &mut |_, _| true)
        .unwrap();
    assert_eq!(
        piece,
        [serial[7].clone(), serial[2].clone(), serial[5].clone()]
    );
}

/// An invalid combination is that point's error (field, value, allowed range); the others run.
#[test]
fn invalid_cells_carry_their_error() {
    let study = TradeStudy::from_json(
        r#"{"vary": [{"path": "tracker.mag_limit", "values": [3.5, 25]},
            {"path": "tracker.gimbal_freedom_deg", "values": [40, 0]}],
            "metrics": ["sightings_per_orbit"]}"#,
    )
    .unwrap();
    let points = check_every_point(&study);
    assert!(matches!(points[0].outcome, PointOutcome::Metrics(_)));
    let PointOutcome::Error(e) = &points[1].outcome else {
        panic!("{:?}", points[1])
    };
    assert_eq!(
        (
            e.first.field.as_str(),
            e.first.value.as_str(),
            e.first.allowed.as_str()
        ),
        ("tracker.gimbal_freedom_deg", "0.0", "0 < x ≤ 180 deg")
    );
    let PointOutcome::Error(e) = &points[2].outcome else {
        panic!("{:?}", points[2])
    };
    assert_eq!(
        (
            e.kind.as_str(),
            e.first.field.as_str(),
            e.first.value.as_str()
        ),
        ("validation", "tracker.mag_limit", "25.0")
    );
    assert_eq!(e.first.allowed, "−2 ≤ x ≤ 20 mag");
    assert_eq!(
        points[1].values,
        [TradeValue::Number(3.5), TradeValue::Number(0.0)]
    );
    // A user catalog that is not loaded: every point says so.
    let study = TradeStudy::from_json(
        r#"{"scenario": {"catalog": "user"}, "vary": [{"path": "tracker.mag_limit", "values": [3, 4]}]}"#,
    )
    .unwrap();
    for p in run(&study, 1) {
        let PointOutcome::Error(e) = &p.outcome else {
            panic!()
        };
        assert_eq!(e.kind, "no_user_catalog");
    }
}

/// The plan: axes with the current design, points, and the groups sharing a schedule — whole
/// rows when the schedule input is first, strided when it is last; no sharing across an input
/// the schedule depends on.
#[test]
fn plans_and_groups() {
    let study = TradeStudy::from_json(
        r#"{"scenario": {"tracker": {"gimbal_min_deg": -50, "gimbal_max_deg": 50}},
            "vary": [{"path": "tracker.gimbal_freedom_deg", "values": "20:40:10"},
            {"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": [0.1, 0.2]}]}"#,
    )
    .unwrap();
    let plan = study.plan();
    assert_eq!(plan.points, 6);
    assert_eq!(plan.shape, [3, 2]);
    assert_eq!(plan.groups, [vec![0, 1], vec![2, 3], vec![4, 5]]);
    assert_eq!(plan.axes[0].current, Some(TradeValue::Number(50.0)));
    assert!(plan.axes[0].schedule && !plan.axes[1].schedule);
    assert_eq!(plan.axes[1].current, Some(TradeValue::Number(0.115)));
    assert_eq!(plan.goal_arcsec, Some(3.6));
    let study = TradeStudy::from_json(
        r#"{"vary": [{"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": [0.1, 0.2]},
            {"path": "tracker.mag_limit", "values": [3, 4, 5]}]}"#,
    )
    .unwrap();
    assert_eq!(study.plan().groups, [vec![0, 3], vec![1, 4], vec![2, 5]]);
    // Points of one group have equal schedule inputs; of two groups, different ones.
    let r = |i: usize| study.point_scenario(i).unwrap().resolve().unwrap();
    assert_eq!(
        analysis::schedule_inputs(&r(0)),
        analysis::schedule_inputs(&r(3))
    );
    assert_ne!(
        analysis::schedule_inputs(&r(0)),
        analysis::schedule_inputs(&r(1))
    );
    // The best-conditioned two-axis choice reads the gyro: no sharing then.
    let study = TradeStudy::from_json(
        r#"{"scenario": {"tracker": {"kind": "two_axis", "two_axis": {"selection": "best_conditioned"}}},
            "vary": [{"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": [0.1, 0.2]}]}"#,
    )
    .unwrap();
    assert_eq!(study.plan().groups.len(), 2);
}

/// Availability metrics alone: no covariance is run (a study of thousands of points of
/// availability costs what the Table 3-1 trade does).
#[test]
fn availability_only_studies() {
    let study = TradeStudy::from_json(
        r#"{"vary": [{"path": "tracker.boresight", "values": "zenith,S"},
            {"path": "tracker.mag_limit", "values": "3:5:0.5"}],
            "metrics": ["sightings_per_orbit", "max_gap_deg", "mean_gap_deg"]}"#,
    )
    .unwrap();
    assert_eq!(
        needs_of(study.metrics()),
        pads_core::scenario::trade::MetricNeeds::Availability
    );
    let points = check_every_point(&study);
    let catalogs = prepared;
    let mut context = EvalContext::new(&catalogs, 1);
    let jobs = study.jobs(&[0, 1]);
    let out = evaluate(
        jobs,
        needs_of(study.metrics()),
        &mut context,
        &mut |_, _| true,
    )
    .unwrap();
    assert!(out.iter().all(|o| o.as_ref().unwrap().covariance.is_none()));
    assert_eq!(points.len(), 10);
}

/// Cancelling stops the evaluation with how far it got.
#[test]
fn cancel() {
    let study = TradeStudy::from_json(
        r#"{"vary": [{"path": "tracker.mag_limit", "values": "3:5:0.5"}],
            "metrics": ["sightings_per_orbit"]}"#,
    )
    .unwrap();
    let catalogs = prepared;
    let mut context = EvalContext::new(&catalogs, 1);
    let all: Vec<usize> = (0..5).collect();
    let e = study
        .run(&all, &mut context, &mut |done, _| done < 2)
        .unwrap_err();
    assert_eq!((e.done, e.total), (2, 5));
}

/// The hardware metrics over the tracker kinds equal `pads compare`'s hardware totals of each
/// kind, and the single gimbal's are report Table 2-1's totals: 70 lb, 52 W (exact to the
/// conversion's rounding, 1e-9).
#[test]
fn hardware_metrics_are_the_comparisons() {
    let study = TradeStudy::from_json(
        r#"{"scenario": {"catalog": "seed1974"},
            "vary": [{"path": "tracker.kind", "values": ["single_gimbal", "two_axis", "fixed_head"]}],
            "metrics": ["mass_kg", "power_w", "rss_mean_sigma_arcsec"]}"#,
    )
    .unwrap();
    let points = run(&study, 1);
    let base = study.point_scenario(0).unwrap().resolve().unwrap();
    let cmp = compare::compare(&base, &Catalog::seed1974(), 0).unwrap();
    for (p, k) in points.iter().zip(&cmp.kinds) {
        let PointOutcome::Metrics(m) = &p.outcome else {
            panic!("point {}: {:?}", p.index, p.outcome)
        };
        assert_eq!(m.mass_kg, Some(k.hardware.mass_kg), "{:?}", k.kind);
        assert_eq!(m.power_w, Some(k.hardware.power_w), "{:?}", k.kind);
        assert_eq!(
            m.rss_mean_sigma_arcsec,
            Some(k.rss_mean_sigma_arcsec),
            "{:?}",
            k.kind
        );
    }
    let PointOutcome::Metrics(m) = &points[0].outcome else {
        unreachable!()
    };
    assert!((m.mass_kg.unwrap() - 70.0 * 0.453_592_37).abs() < 1e-9);
    assert!((m.power_w.unwrap() - 52.0).abs() < 1e-9);
}
