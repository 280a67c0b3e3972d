//! Every chart at the widths of a small phone (320 px), a phone (390 px), a laptop window
//! (800 px) and a desktop (1440 px), sized by `size_for_width`: the SVG renders, and — from the
//! chart's own layout, not by eye — no legend box intersects the caption, a plot or another
//! legend, the caption does not reach into a plot, everything lies inside the chart, and no plot
//! is cramped (at least 90 px high; the gap scatter at least 150 px, and on a phone never
//! flatter than a third of its width).
//!
//! Data: the default scenario's availability, covariance and gyro (the real results the page
//! shows); small synthetic results for the sweep, Monte-Carlo, comparison and trade studies (1, 2 and 3
//! inputs) (these charts draw
//! numbers they are given; their captions and legends are the real formats); a small encoder
//! run.
//!
//! With `PADS_CHART_DIR=dir` the SVGs are written there (`<chart>-<width>.svg`) to be looked at.

use pads_charts::layout::{ChartLayout, RectPx};
use pads_charts::trade::ChartPoint;
use pads_charts::{ChartKind, ChartSize, size_for_width};
use pads_core::Scenario;
use pads_core::analysis::compare::{CompareResult, KindSummary};
use pads_core::analysis::trade::{PlanAxis, PointMetrics, TradePlan};
use pads_core::availability;
use pads_core::catalog::Catalog;
use pads_core::covariance::{self, Schedule};
use pads_core::fidelity::Fidelity;
use pads_core::montecarlo::{McUpdate, MonteCarloResult};
use pads_core::scenario::trade::{FieldKind, Metric, TradeValue};
use pads_core::tracker::kinds::TrackerKind;

const WIDTHS: [u32; 4] = [320, 390, 800, 1440];

fn check_layout(name: &str, l: &ChartLayout) {
    let chart = RectPx {
        left: 0,
        top: 0,
        width: l.width_px as i32,
        height: l.height_px as i32,
    };
    let inside = |r: &RectPx| {
        r.left >= chart.left
            && r.top >= chart.top
            && r.right() <= chart.right()
            && r.bottom() <= chart.bottom()
    };
    let caption = l.caption_px.expect("every chart has a caption");
    assert!(inside(&caption), "{name}: caption {caption:?} outside");
    for (i, g) in l.legends_px.iter().enumerate() {
        assert!(inside(g), "{name}: legend {g:?} outside");
        assert!(
            !g.intersects(&caption),
            "{name}: legend {g:?} on caption {caption:?}"
        );
        for p in &l.panels {
            assert!(
                !g.intersects(&p.plot_px),
                "{name}: legend {g:?} on plot {} {:?}",
                p.id,
                p.plot_px
            );
        }
        for h in &l.legends_px[i + 1..] {
            assert!(!g.intersects(h), "{name}: legends {g:?} {h:?}");
        }
    }
    for p in &l.panels {
        assert!(
            inside(&p.plot_px),
            "{name}: plot {} {:?} outside",
            p.id,
            p.plot_px
        );
        assert!(
            !caption.intersects(&p.plot_px),
            "{name}: caption on plot {}",
            p.id
        );
        assert!(
            p.plot_px.height >= 90,
            "{name}: plot {} {:?} cramped",
            p.id,
            p.plot_px
        );
        assert!(
            p.plot_px.width >= 200,
            "{name}: plot {} {:?} narrow",
            p.id,
            p.plot_px
        );
        if p.id == "sightings" {
            let phone = l.width_px < 640;
            assert!(
                p.plot_px.height >= 150 && (!phone || p.plot_px.height * 3 >= p.plot_px.width),
                "{name}: gap scatter {:?} squashed",
                p.plot_px
            );
        }
    }
    for (i, a) in l.panels.iter().enumerate() {
        for b in &l.panels[i + 1..] {
            assert!(!a.plot_px.intersects(&b.plot_px), "{name}: plots overlap");
        }
    }
}

fn emit(name: &str, width: u32, svg: &str) {
    assert!(svg.starts_with("<svg"), "{name}");
    assert!(svg.contains(&format!(r#"width="{width}""#)), "{name}");
    if let Ok(dir) = std::env::var("PADS_CHART_DIR") {
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(format!("{dir}/{name}.svg"), svg).unwrap();
    }
}

fn kind(kind: TrackerKind, sigma: [f64; 3]) -> KindSummary {
    KindSummary {
        kind,
        sightings_per_orbit: 104,
        max_gap_deg: 12.5,
        max_gap_s: 3000.0,
        mean_sigma_arcsec: sigma,
        rms_sigma_arcsec: sigma,
        max_pre_sigma_after_settle_arcsec: sigma,
        final_bias_sigma_deg_per_h: [0.001; 3],
        budget_total_arcsec: sigma,
        meets_goal: [true; 3],
        dense: None,
        rss_mean_sigma_arcsec: sigma.iter().map(|x| x * x).sum::<f64>().sqrt(),
        hardware: pads_core::hardware::totals(&[], 0),
        on_mass_frontier: true,
        on_power_frontier: true,
        notes: vec![],
    }
}

fn montecarlo() -> MonteCarloResult {
    let updates = (0..60)
        .map(|k| {
            let s = 2.0 + 10.0 / (1.0 + k as f64);
            McUpdate {
                t_s: k as f64 * 1400.0,
                covariance_pre_sigma_arcsec: [s * 1.1; 3],
                sample_pre_rms_arcsec: [s * 1.1; 3],
                covariance_post_sigma_arcsec: [s, s * 1.3, s * 0.8],
                sample_post_rms_arcsec: [s * 1.02, s * 1.25, s * 0.85],
                covariance_post_bias_sigma_deg_per_h: [0.01; 3],
                sample_post_bias_rms_deg_per_h: [0.01; 3],
                nees_pre: 6.1 + 0.3 * (k as f64).sin(),
                nees_post: 5.9 + 0.3 * (k as f64).cos(),
            }
        })
        .collect();
    MonteCarloResult {
        fidelity: Fidelity::Corrected,
        runs: 200,
        seed: 7,
        updates,
        nees_dof: 6,
        nees_interval_95: [5.25, 6.81],
        fraction_pre_nees_inside_95: 0.9,
        fraction_post_nees_inside_95: 0.95,
        mean_nees: 6.02,
        variance_ratio_bounds_99_family: [0.7, 1.4],
        all_variance_ratios_within_bounds: true,
        max_variance_ratio_deviation: 0.2,
        notes: vec![],
    }
}

fn trade_options() -> pads_charts::trade::TradeChartOptions {
    pads_charts::trade::TradeChartOptions {
        metric: Metric::BudgetTotalArcsec,
        component: pads_charts::trade::Component::Max,
    }
}

/// Synthetic studies with one, two and three inputs (real labels and units; budget totals that
/// cross the goal, one invalid point, the current design on the grid).
fn trade_studies() -> Vec<(TradePlan, Vec<ChartPoint>)> {
    let axis =
        |path: &str, label: &str, unit: &str, values: Vec<TradeValue>, current: f64| PlanAxis {
            path: path.into(),
            label: label.into(),
            unit: unit.into(),
            kind: FieldKind::Number,
            values,
            schedule: true,
            current: Some(TradeValue::Number(current)),
        };
    let nums = |v: Vec<f64>| v.into_iter().map(TradeValue::Number).collect::<Vec<_>>();
    let freedom = || {
        axis(
            "tracker.gimbal_freedom_deg",
            "Gimbal freedom ±",
            "deg",
            nums((2..=9).map(|k| k as f64 * 10.0).collect()),
            45.0,
        )
    };
    let sigma_v = || {
        axis(
            "gyro.sigma_v_arcsec_per_sqrt_s",
            "Gyro angle white noise σ_v",
            "arcsec/√s",
            nums(vec![0.02, 0.05, 0.1, 0.2, 0.4]),
            0.1,
        )
    };
    let mag = || {
        axis(
            "tracker.mag_limit",
            "Magnitude limit",
            "mag",
            nums(vec![4.0, 5.0, 6.0]),
            5.0,
        )
    };
    let mut out = Vec::new();
    for axes in [
        vec![freedom()],
        vec![freedom(), sigma_v()],
        vec![freedom(), sigma_v(), mag()],
    ] {
        let shape: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
        let n: usize = shape.iter().product();
        let points = (0..n)
            .map(|i| ChartPoint {
                index: i,
                metrics: (i != 3).then(|| {
                    let t = 1.0 + 6.0 / (1.0 + (i % 17) as f64);
                    PointMetrics {
                        budget_total_arcsec: Some([t, t * 1.1, t * 0.9]),
                        ..PointMetrics::default()
                    }
                }),
                error: None,
            })
            .collect();
        out.push((
            TradePlan {
                points: n,
                shape,
                axes,
                metrics: vec![Metric::BudgetTotalArcsec],
                groups: vec![],
                goal_arcsec: Some(3.6),
                max_points: 100_000,
            },
            points,
        ));
    }
    out
}

#[test]
fn every_chart_at_phone_and_desktop_widths() {
    let s = Scenario::default().resolve().unwrap();
    let prepared = Catalog::hipparcos().prepare(s.epoch.as_ref());
    let input = s.availability_input();
    let a = availability::compute(&input, &prepared);
    let c = covariance::run(&s.covariance_config(), &Schedule::from_availability(&a)).unwrap();
    let days: Vec<pads_charts::sweep::SweepDay> = (0..365)
        .map(|d| pads_charts::sweep::SweepDay {
            day: d as f64,
            count: 100 + (d % 29),
            max_gap_deg: 12.0 + (d % 17) as f64,
        })
        .collect();
    let compare = CompareResult {
        kinds: vec![
            kind(TrackerKind::SingleGimbal, [4.7, 8.5, 6.6]),
            kind(TrackerKind::TwoAxis, [1.5, 1.6, 1.7]),
            kind(TrackerKind::FixedHead, [0.8, 0.9, 1.0]),
        ],
        goal_arcsec: 3.6,
        notes: vec![],
    };
    let mc = montecarlo();
    let encoder = pads_core::encoder::simulate(
        &pads_core::encoder::EncoderInput::from_json(
            r#"{"readings": 2000, "phase_sweep_points": 3, "readings_per_phase": 200,
                "static_errors": {"curve_points": 181}}"#,
        )
        .unwrap()
        .resolve()
        .unwrap(),
    );
    // The other tracker kinds on three fixed heads and the default two-axis gimbal.
    let fixed = Scenario::from_json(
        r#"{"tracker": {"kind": "fixed_head", "heads": [{}, {"boresight_body": [0, 0.707, -0.707]}, {"boresight_body": [1, 0, 0]}]}}"#,
    )
    .unwrap()
    .resolve()
    .unwrap();
    let heads = &fixed.tracker_kinds.heads;
    let fh = pads_core::tracker::fixed_head::availability(
        &fixed.orbit,
        heads,
        &fixed.sun_direction(),
        None,
        &prepared,
    );
    let fh_stars = pads_charts::kinds::stars_in_field(&fixed.orbit, heads, &prepared);
    let ta = &s.tracker_kinds.two_axis;
    let slots = pads_core::tracker::two_axis::update_slots(
        &s.orbit,
        ta,
        &s.sun_direction(),
        None,
        &prepared,
    );
    let mut two = s.clone();
    two.tracker_kinds.kind = TrackerKind::TwoAxis;
    let schedule = pads_core::analysis::schedule_prepared(&two, &prepared, None);
    let updates = pads_charts::kinds::two_axis_updates(&s.orbit, &slots, &schedule, &prepared);
    let map_args = pads_core::mounting::MapArgs {
        resolution_deg: 10.0,
        ..Default::default()
    };
    let mount = pads_core::mounting::mount_map(
        &pads_core::analysis::mounting::mount_inputs(&s, &map_args),
        &prepared,
        &map_args.directions(),
        &mut |_, _| true,
    )
    .unwrap();
    for width in WIDTHS {
        for k in ChartKind::ALL {
            let size: ChartSize = size_for_width(k, width as f64).unwrap();
            let name = format!("{}-{width}", k.name());
            let (layout, svg) = match k {
                ChartKind::MountMap => {
                    let ch =
                        pads_charts::mount::MountMapChart::new(&mount, &[[0.0, 0.0, -1.0]], size)
                            .unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Sky => {
                    let ch = pads_charts::sky::SkyChart::new(&input, &prepared, &a, size);
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Celestial => {
                    let ch =
                        pads_charts::celestial::CelestialChart::new(&input, &prepared, &a, size);
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Gaps => {
                    let ch = pads_charts::gaps::GapChart::new(&a, &s.tracker, size.into());
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Attitude => {
                    let ch = pads_charts::attitude::covariance_chart(
                        &c,
                        Some(s.budget.goal_arcsec),
                        Some(s.filter.settle_s),
                        size.into(),
                    )
                    .unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Gyro => {
                    let ch = pads_charts::gyro::gyro_model_chart(&s.gyro, size).unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Sweep => {
                    let ch = pads_charts::sweep::SweepChart::new(
                        &days,
                        "Season sweep, 365 days",
                        size.into(),
                    )
                    .unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Compare => {
                    let ch = pads_charts::compare::CompareChart::new(&compare, size).unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Montecarlo => {
                    let ch = pads_charts::montecarlo::MonteCarloChart::new(&mc, size).unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::EncoderHistogram => {
                    let ch = pads_charts::encoder::encoder_histogram_chart(&encoder, size).unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::EncoderError => {
                    let ch =
                        pads_charts::encoder::encoder_error_curve_chart(&encoder, size).unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Trade => {
                    // One input and three (small multiples) checked here; two returned.
                    for (i, (plan, points)) in trade_studies().iter().enumerate() {
                        let ch = pads_charts::trade::TradeChart::new(
                            plan,
                            points,
                            &trade_options(),
                            size,
                        )
                        .unwrap();
                        if i != 1 {
                            check_layout(&format!("{name}-{}d", i + 1), ch.layout());
                            emit(&format!("{name}-{}d", i + 1), width, &ch.svg().unwrap());
                        }
                    }
                    let (plan, points) = &trade_studies()[1];
                    let ch =
                        pads_charts::trade::TradeChart::new(plan, points, &trade_options(), size)
                            .unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Budget => {
                    let ch = pads_charts::budget::BudgetChart::new(3.6, [4.7, 8.5, 6.6], &[], size)
                        .unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::Heads => {
                    let ch = pads_charts::kinds::HeadsChart::new(
                        &fh,
                        heads,
                        fh_stars.clone(),
                        size.into(),
                    )
                    .unwrap();
                    (ch.layout().clone(), ch.svg().unwrap())
                }
                ChartKind::TwoAxis => {
                    let ch = pads_charts::kinds::TwoAxisChart::new(
                        &updates,
                        (
                            ta.boresight_deg + ta.outer_min_deg,
                            ta.boresight_deg + ta.outer_max_deg,
                        ),
                        (ta.inner_min_deg, ta.inner_max_deg),
                        "brightest",
                        size.into(),
                    );
                    (ch.layout().clone(), ch.svg().unwrap())
                }
            };
            assert_eq!(
                (layout.width_px, layout.height_px),
                (size.width_px, size.height_px)
            );
            check_layout(&name, &layout);
            emit(&name, width, &svg);
        }
    }
}

/// The smallest and largest sizes the engine accepts still draw every chart (cramped, not an
/// error): 320 × 120, 4000 × 120 and 320 × 4000.
#[test]
fn extreme_sizes_render() {
    let s = Scenario::default().resolve().unwrap();
    let prepared = Catalog::seed1974().prepare(s.epoch.as_ref());
    let input = s.availability_input();
    let a = availability::compute(&input, &prepared);
    for (w, h) in [(320.0, 120.0), (4000.0, 120.0), (320.0, 4000.0)] {
        let size = ChartSize::new(w, h).unwrap();
        for svg in [
            pads_charts::sky::SkyChart::new(&input, &prepared, &a, size).svg(),
            pads_charts::celestial::CelestialChart::new(&input, &prepared, &a, size).svg(),
            pads_charts::gaps::gap_chart_svg(&a, &s.tracker, size),
            pads_charts::gyro::gyro_model_svg(&s.gyro, size),
        ] {
            assert!(svg.unwrap().starts_with("<svg"));
        }
    }
}

/// The charts that take pinned designs (attitude, gaps, gyro) with the most overlays (4, with
/// page-style labels "Design A (baseline)" …) at every width, sized by
/// `size_for_width_with_overlays`: the
/// same layout checks as without overlays (the legend rows grow; no box overlaps, no plot is
/// cramped).
#[test]
fn charts_with_four_overlays_at_every_width() {
    let s = Scenario::default().resolve().unwrap();
    let prepared = Catalog::hipparcos().prepare(s.epoch.as_ref());
    let input = s.availability_input();
    let a = availability::compute(&input, &prepared);
    let c = covariance::run(&s.covariance_config(), &Schedule::from_availability(&a)).unwrap();
    let labels = [
        "Design A (baseline)",
        "Design B",
        "gimbal ±30°, mag 4.5",
        "Design D",
    ];
    let series: Vec<_> = labels
        .iter()
        .map(|l| pads_charts::attitude::covariance_overlay(l, &c).unwrap())
        .collect();
    let gaps: Vec<_> = labels
        .iter()
        .map(|l| pads_charts::gaps::GapOverlay {
            label: l,
            result: &a,
        })
        .collect();
    let gyros: Vec<_> = labels
        .iter()
        .map(|l| pads_charts::gyro::GyroOverlay {
            label: l,
            model: &s.gyro,
        })
        .collect();
    for width in WIDTHS {
        let size = |k| pads_charts::size_for_width_with_overlays(k, width as f64, 4).unwrap();
        let att = pads_charts::attitude::covariance_chart_with_overlays(
            &c,
            Some(s.budget.goal_arcsec),
            Some(s.filter.settle_s),
            size(ChartKind::Attitude).into(),
            &series,
        )
        .unwrap();
        check_layout(&format!("attitude-pins-{width}"), att.layout());
        emit(
            &format!("attitude-pins-{width}"),
            width,
            &att.svg().unwrap(),
        );
        let g = pads_charts::gaps::GapChart::with_overlays(
            &a,
            &s.tracker,
            size(ChartKind::Gaps).into(),
            &gaps,
        )
        .unwrap();
        check_layout(&format!("gaps-pins-{width}"), g.layout());
        emit(&format!("gaps-pins-{width}"), width, &g.svg().unwrap());
        let y = pads_charts::gyro::gyro_model_chart_with_overlays(
            &s.gyro,
            &gyros,
            size(ChartKind::Gyro),
        )
        .unwrap();
        check_layout(&format!("gyro-pins-{width}"), y.layout());
        emit(&format!("gyro-pins-{width}"), width, &y.svg().unwrap());
    }
}
