//! The error budget's covariance rows (spec §5, report Table 3-2).
//!
//! Compared: the RSS of the per-source contributions (initial uncertainty, tracker noise, gyro
//! ARW, gyro RRW — each propagated alone through the run's gains) with the RMS σ of the full
//! covariance run over the same window. The split is exact by linearity, so they must agree to
//! rounding (1e-9 relative allows for the quadrature of five separate runs). A source switched
//! off in the scenario must contribute nothing.

use pads_core::budget;
use pads_core::covariance::RunOptions;
use pads_core::fidelity::Fidelity;

#[test]
fn source_contributions_add_up_to_the_covariance() {
    let schedule = pads_core::analysis::report1974::b2::seed_schedule().unwrap();
    let mut s = pads_core::Scenario::from_json(r#"{"fidelity": "seed1974"}"#)
        .unwrap()
        .resolve()
        .unwrap();
    s.fidelity = Fidelity::Corrected;
    let c = budget::contributions(&s.covariance_config(), &schedule).unwrap();
    let r = pads_core::analysis::covariance(
        &s,
        &schedule,
        &RunOptions {
            dense_points: 0,
            ..Default::default()
        },
    )
    .unwrap();
    for i in 0..3 {
        let rms = r.performance.rms_sigma_arcsec[i];
        assert!(
            (c.total_rms_arcsec[i] - rms).abs() <= 1e-9 * rms,
            "axis {i}: {} vs {rms}",
            c.total_rms_arcsec[i]
        );
        assert!(c.tracker_noise_arcsec[i] > 0.5 && c.gyro_angle_random_walk_arcsec[i] > 0.5);
        assert!(
            c.initial_uncertainty_arcsec[i] < 1e-2 * rms,
            "initial residual {:?}",
            c.initial_uncertainty_arcsec
        );
    }
    // σ_u = 0: no rate-random-walk contribution.
    s.gyro.sigma_u_arcsec_per_s3_2 = 0.0;
    let c = budget::contributions(&s.covariance_config(), &schedule).unwrap();
    assert_eq!(c.gyro_rate_random_walk_arcsec, [0.0; 3]);
}

#[test]
fn default_budget_and_user_rows() {
    let schedule = pads_core::analysis::report1974::b2::seed_schedule().unwrap();
    let s = pads_core::Scenario::from_json(r#"{"fidelity": "seed1974"}"#)
        .unwrap()
        .resolve()
        .unwrap();
    let b = pads_core::analysis::budget(&s, &schedule).unwrap();
    assert_eq!(b.rows.len(), budget::default_rows().len());
    assert_eq!(b.goal_arcsec, 3.6);
    let total2: f64 = b.rows.iter().map(|r| r.sigma_arcsec[1].powi(2)).sum();
    assert!((b.total_arcsec[1] - total2.sqrt()).abs() < 1e-12);
    assert!(b.markdown().contains("total, RSS"));
    // A user list replaces the default: one fixed row and one covariance row.
    let s = pads_core::Scenario::from_json(
        r#"{"fidelity": "seed1974", "budget": {"goal_arcsec": 10, "rows": [
            {"group": "computation", "name": "flight software", "sigma_arcsec": [1, 2, 3]},
            {"group": "star_tracker", "name": "noise", "from_covariance": "tracker_noise"}]}}"#,
    )
    .unwrap()
    .resolve()
    .unwrap();
    let b = pads_core::analysis::budget(&s, &schedule).unwrap();
    assert_eq!(b.rows.len(), 2);
    assert_eq!(b.rows[0].sigma_arcsec, [1.0, 2.0, 3.0]);
    assert_eq!(b.rows[1].sigma_arcsec, b.covariance.tracker_noise_arcsec);
    assert!(b.meets_goal.iter().all(|&m| m));
}

/// Regression: the source split of every gyro preset finishes (a source whose variance is zero
/// up to rounding once made the quadrature bisect without end for σ_u ≳ 1e-4″/s^{3/2}: LN-200S,
/// STIM300, Astrix 120) and its rows RSS to the covariance's total RMS (1e-9 relative: the
/// split is exact up to the rounding of the replays).
#[test]
fn every_gyro_preset_budget_finishes_and_adds_up() {
    use pads_core::gyro::GyroPreset;
    let cat = pads_core::catalog::Catalog::hipparcos();
    for preset in GyroPreset::ALL {
        let text = format!(
            r#"{{"gyro": {{"preset": {}}}}}"#,
            serde_json::to_string(&preset).unwrap()
        );
        let s = pads_core::Scenario::from_json(&text)
            .unwrap()
            .resolve()
            .unwrap();
        let schedule = pads_core::analysis::schedule(&s, &cat);
        let b = pads_core::analysis::budget(&s, &schedule).unwrap();
        let c = &b.covariance;
        for i in 0..3 {
            let rss = [
                c.tracker_noise_arcsec[i],
                c.gyro_angle_random_walk_arcsec[i],
                c.gyro_rate_random_walk_arcsec[i],
                c.initial_uncertainty_arcsec[i],
            ]
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
            assert!(
                (rss - c.total_rms_arcsec[i]).abs() <= 1e-9 * c.total_rms_arcsec[i],
                "{preset:?} axis {i}: {rss} vs {}",
                c.total_rms_arcsec[i]
            );
        }
    }
}
