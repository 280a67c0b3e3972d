//! The corrected covariance analysis (spec §5) against analytic solutions and independent
//! dense-matrix computations, and its numerical robustness (spec §7).

use nalgebra::{Matrix6, SymmetricEigen};
use pads_core::Scenario;
use pads_core::covariance::dynamics::Dynamics;
use pads_core::covariance::farrenkopf::steady_state;
use pads_core::covariance::{self, RunOptions, Schedule};
use pads_core::scenario::ResolvedScenario;

fn scenario(json: &str) -> ResolvedScenario {
    Scenario::from_json(json).unwrap().resolve().unwrap()
}

fn user_schedule(s: &ResolvedScenario) -> Schedule {
    Schedule::from_user(s.schedule.as_ref().expect("scenario with sightings"))
}

/// Pitch channel vs Farrenkopf's steady state (spec §7), relative 1e-9.
///
/// A zenith star (γ = 0, a = (0, 0, −1)) every T: the cross-scan angle measures pitch alone
/// and the along-scan angle roll alone, so pitch is exactly the single-axis filter of spec §7
/// (Φ, Q and P₀ are block-diagonal). After enough updates the recursion has converged to
/// rounding; 1e-9 leaves a wide margin over the ~1e-13 rounding of both computations.
#[test]
fn pitch_channel_converges_to_the_farrenkopf_steady_state() {
    for &(sn, sv, su, t) in &[
        (3.0, 0.115, 3.33e-5, 600.0),
        (1.0, 0.5, 1e-3, 100.0),
        (0.1, 0.01, 1e-6, 60.0),
        (30.0, 2.0, 1e-2, 900.0),
    ] {
        let s = scenario(&format!(
            r#"{{"sightings": [{{"t_s": {}, "gimbal_deg": 0}}], "repeat_period_s": {t},
                "tracker": {{"noise_arcsec": {sn}}},
                "gyro": {{"sigma_v_arcsec_per_sqrt_s": {sv}, "sigma_u_arcsec_per_s3_2": {su}}},
                "filter": {{"duration_s": 864000}}}}"#,
            0.5 * t
        ));
        let r = pads_core::analysis::covariance(
            &s,
            &user_schedule(&s),
            &RunOptions {
                dense_points: 0,
                ..Default::default()
            },
        )
        .unwrap();
        let last = r.history.last().unwrap();
        let ss = steady_state(sn, sv, su, t);
        let rel = |a: f64, b: f64| (a - b).abs() / b;
        assert!(
            rel(last.pre_sigma_arcsec[1], ss.pre_attitude_sigma_arcsec) < 1e-9,
            "pre {sn} {sv} {su} {t}: {} vs {}",
            last.pre_sigma_arcsec[1],
            ss.pre_attitude_sigma_arcsec
        );
        assert!(
            rel(last.post_sigma_arcsec[1], ss.post_attitude_sigma_arcsec) < 1e-9,
            "post {sn} {sv} {su} {t}"
        );
        assert!(
            rel(
                last.post_bias_sigma_deg_per_h[1],
                ss.post_bias_sigma_arcsec_per_s
            ) < 1e-9,
            "bias {sn} {sv} {su} {t}: {} vs {}",
            last.post_bias_sigma_deg_per_h[1],
            ss.post_bias_sigma_arcsec_per_s
        );
    }
}

/// Checks that P is exactly symmetric and positive semi-definite on the correlation scale:
/// D⁻¹PD⁻¹ (D = √diag P) has eigenvalues ≥ −1e-9 and |ρ| ≤ 1 + 1e-9. The correlation scale makes
/// the test independent of units (arcsec vs arcsec/s over twelve decades); 1e-9 allows the
/// rounding of covariance updates whose prior exceeds the posterior by up to ~1e7 in σ.
fn assert_psd(p: &Matrix6<f64>, what: &str) {
    assert_eq!(*p, p.transpose(), "{what}: not symmetric");
    let d: Vec<f64> = (0..6).map(|i| p[(i, i)].sqrt()).collect();
    assert!(
        d.iter().all(|x| x.is_finite() && *x > 0.0),
        "{what}: diagonal {d:?}"
    );
    let c = Matrix6::from_fn(|i, j| p[(i, j)] / (d[i] * d[j]));
    for i in 0..6 {
        for j in 0..6 {
            assert!(
                c[(i, j)].abs() <= 1.0 + 1e-9,
                "{what}: correlation ({i},{j}) = {}",
                c[(i, j)]
            );
        }
    }
    let min = SymmetricEigen::new(c).eigenvalues.min();
    assert!(min >= -1e-9, "{what}: eigenvalue {min:e}");
}

/// P stays symmetric PSD for σ_n from 0.01″ to 3600″, σ_v over 1e-4–1e2, σ_u over 1e-8–1e-2
/// (six decades each), gaps up to a day, and a star exactly on the orbit normal (a₃ = 0).
/// (σ_u stops at 1e-2: over a day it already gives a 1σ prior of ~40°, far outside the
/// small-angle error model; at 1e-1 with σ_n = 0.01″ the prior/posterior ratio exceeds what a
/// covariance in double precision can hold.)
#[test]
fn covariance_stays_symmetric_psd_over_extreme_parameters() {
    let schedules = [
        // A day-long gap, a star on the orbit normal (γ = −90°: a₃ = 0) and a zenith star.
        (
            r#"[{"t_s": 100, "gimbal_deg": -90}, {"t_s": 200, "gimbal_deg": 0}]"#,
            86_400.0 + 300.0,
            259_200.0,
        ),
        // Dense sightings, one exactly on the orbit normal.
        (
            r#"[{"t_s": 0, "gimbal_deg": 90}, {"t_s": 10, "gimbal_deg": -135}, {"t_s": 10, "gimbal_deg": -45}]"#,
            30.0,
            7_200.0,
        ),
    ];
    for (list, period, duration) in schedules {
        for sn in [0.01, 3.0, 3600.0] {
            for sv in [1e-4, 1e-1, 1e2] {
                for su in [1e-8, 1e-5, 1e-2] {
                    let s = scenario(&format!(
                        r#"{{"sightings": {list}, "repeat_period_s": {period},
                            "tracker": {{"noise_arcsec": {sn}}},
                            "gyro": {{"sigma_v_arcsec_per_sqrt_s": {sv}, "sigma_u_arcsec_per_s3_2": {su}}},
                            "filter": {{"duration_s": {duration}, "settle_s": 0, "initial_attitude_sigma_arcsec": [3600, 3600, 3600],
                                        "initial_bias_sigma_deg_per_h": 10}}}}"#
                    ));
                    let raw = covariance::engine::run_raw(
                        &s.covariance_config(),
                        &user_schedule(&s),
                        &RunOptions {
                            dense_points: 0,
                            ..Default::default()
                        },
                        true,
                    )
                    .unwrap();
                    let trace = raw.trace.unwrap();
                    assert!(!trace.steps.is_empty());
                    for (k, step) in trace.steps.iter().enumerate() {
                        let what = format!("σ_n={sn} σ_v={sv} σ_u={su} period={period} step {k}");
                        assert_psd(&step.p_pre, &format!("{what} pre"));
                        assert_psd(&step.p_post, &format!("{what} post"));
                    }
                }
            }
        }
    }
}

/// Per-axis σ do not depend on the roll/yaw coupling sign κ for the single gimbal (negating
/// θ₂, b₂, θ₃, b₃ maps κ → −κ and keeps the measurement rows up to sign; see the frame remark in
/// `covariance::dynamics`). Relative 1e-12: the two runs differ only by rounding.
#[test]
fn per_axis_sigma_is_invariant_under_the_coupling_sign() {
    let schedule = pads_core::analysis::report1974::b2::seed_schedule().unwrap();
    let s = scenario(r#"{"fidelity": "seed1974"}"#);
    let mut s = s.clone();
    s.fidelity = pads_core::fidelity::Fidelity::Corrected;
    let plus = pads_core::analysis::covariance(
        &s,
        &schedule,
        &RunOptions {
            coupling_sign: 1.0,
            ..Default::default()
        },
    )
    .unwrap();
    let minus = pads_core::analysis::covariance(
        &s,
        &schedule,
        &RunOptions {
            coupling_sign: -1.0,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(plus.history.len(), minus.history.len());
    for (a, b) in plus.history.iter().zip(&minus.history) {
        for i in 0..3 {
            assert!(
                (a.pre_sigma_arcsec[i] - b.pre_sigma_arcsec[i]).abs()
                    <= 1e-12 * a.pre_sigma_arcsec[i]
            );
            assert!(
                (a.post_sigma_arcsec[i] - b.post_sigma_arcsec[i]).abs()
                    <= 1e-12 * a.post_sigma_arcsec[i]
            );
        }
    }
    for i in 0..3 {
        assert!(
            (plus.mean_sigma_arcsec[i] - minus.mean_sigma_arcsec[i]).abs()
                <= 1e-12 * plus.mean_sigma_arcsec[i]
        );
    }
}

/// The sparse recursion and the performance integrals against a dense, independent
/// computation from the replay trace: each pre-update P = ΦP⁺Φᵀ + Q with dense nalgebra
/// matrices (relative 1e-12 on the correlation scale), and the mean σ and RMS spread from
/// composite Simpson integration of √[Φ(τ)P⁺Φ(τ)ᵀ + Q(τ)]ᵢᵢ (400 panels per interval; the
/// integrand is smooth between updates, Simpson's error there is below 1e-9 relative).
#[test]
fn sparse_recursion_and_performance_integrals_match_dense_computation() {
    let schedule = pads_core::analysis::report1974::b2::seed_schedule().unwrap();
    let mut s = scenario(
        r#"{"fidelity": "seed1974", "filter": {"duration_s": 172800, "settle_s": 30000}}"#,
    );
    s.fidelity = pads_core::fidelity::Fidelity::Corrected;
    let opts = RunOptions {
        dense_points: 0,
        ..Default::default()
    };
    let raw = covariance::engine::run_raw(&s.covariance_config(), &schedule, &opts, true).unwrap();
    let res = pads_core::analysis::covariance(&s, &schedule, &opts).unwrap();
    let trace = raw.trace.unwrap();
    let d = Dynamics {
        sigma_v: s.gyro.sigma_v_arcsec_per_sqrt_s,
        sigma_u: s.gyro.sigma_u_arcsec_per_s3_2,
        orbit_rate_rad_s: s.orbit.rate_rad_s(),
        coupling_sign: pads_core::covariance::dynamics::PHYSICAL_COUPLING_SIGN,
    };
    let mut prev = trace.p0;
    let mut t_prev = 0.0;
    let (w0, w1) = (s.filter.settle_s, s.filter.duration_s);
    let mut sum = [0.0f64; 3];
    let mut sum2 = [0.0f64; 3];
    let mut integrate = |p: &Matrix6<f64>, t0: f64, t1: f64| {
        let (a, b) = (w0.max(t0), w1.min(t1));
        if b <= a {
            return;
        }
        let n = 400;
        let h = (b - a) / n as f64;
        for k in 0..=n {
            let tau = a + k as f64 * h - t0;
            let f = d.transition(tau).matrix();
            let v = f * p * f.transpose() + d.process_noise(tau).matrix();
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            } * h
                / 3.0;
            for (i, &j) in [0usize, 2, 4].iter().enumerate() {
                sum[i] += w * v[(j, j)].sqrt();
                sum2[i] += w * v[(j, j)];
            }
        }
    };
    for step in &trace.steps {
        let iv = &trace.intervals[step.interval];
        let expect = iv.phi * prev * iv.phi.transpose() + iv.q;
        for i in 0..6 {
            for j in 0..6 {
                let scale = (expect[(i, i)] * expect[(j, j)]).sqrt();
                assert!(
                    (step.p_pre[(i, j)] - expect[(i, j)]).abs() <= 1e-12 * scale,
                    "t={} ({i},{j})",
                    step.t_s
                );
            }
        }
        integrate(&prev, t_prev, step.t_s);
        prev = step.p_post;
        t_prev = step.t_s;
    }
    integrate(&prev, t_prev, w1);
    let window = w1 - w0;
    for i in 0..3 {
        let mean = sum[i] / window;
        let spread = (sum2[i] / window - mean * mean).sqrt();
        assert!(
            (res.mean_sigma_arcsec[i] - mean).abs() <= 1e-9 * mean,
            "axis {i}: {} vs {mean}",
            res.mean_sigma_arcsec[i]
        );
        assert!(
            (res.rms_spread_arcsec[i] - spread).abs() <= 1e-6 * spread,
            "axis {i}: {} vs {spread}",
            res.rms_spread_arcsec[i]
        );
    }
}

/// The history has exactly one entry per processed sighting, in time order; the dense history
/// agrees with the update records (its envelope contains each update's pre and post σ, and a
/// grid sample just after an update equals the post-update σ to first order).
#[test]
fn history_and_dense_history_are_consistent() {
    let schedule = pads_core::analysis::report1974::b2::seed_schedule().unwrap();
    let mut s = scenario(r#"{"fidelity": "seed1974", "filter": {"duration_s": 259200}}"#);
    s.fidelity = pads_core::fidelity::Fidelity::Corrected;
    let r = pads_core::analysis::covariance(
        &s,
        &schedule,
        &RunOptions {
            dense_points: 5001,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(r.history.len(), schedule.updates_until(259_200.0));
    assert!(r.history.windows(2).all(|w| w[0].t_s <= w[1].t_s));
    let dense = r.dense.as_ref().unwrap();
    assert_eq!(dense.t_s.len(), 5001);
    let step = dense.t_s[1];
    for rec in &r.history {
        let j = (rec.t_s / step).round() as usize;
        for i in 0..3 {
            assert!(dense.max_sigma_arcsec[j][i] >= rec.pre_sigma_arcsec[i]);
            assert!(dense.min_sigma_arcsec[j][i] <= rec.post_sigma_arcsec[i]);
        }
    }
    for j in 0..dense.t_s.len() {
        for i in 0..3 {
            let v = dense.sigma_arcsec[j][i];
            assert!(
                v.is_finite()
                    && dense.min_sigma_arcsec[j][i] <= v
                    && v <= dense.max_sigma_arcsec[j][i]
            );
        }
    }
    // Before the first update σ grows from the initial 10″ as σ_θ(t) of the gyro model with the
    // initial bias uncertainty (pitch: exactly 100 + σ_v²t + σ_b²t² + σ_u²t³/3).
    let t = dense.t_s[1];
    assert!(t < r.history[0].t_s);
    let g = s.gyro;
    let expect = (100.0
        + g.sigma_v_arcsec_per_sqrt_s.powi(2) * t
        + (0.05 * t).powi(2)
        + g.sigma_u_arcsec_per_s3_2.powi(2) * t.powi(3) / 3.0)
        .sqrt();
    assert!((dense.sigma_arcsec[1][1] - expect).abs() < 1e-12 * expect);
}

#[test]
fn resource_bounds_are_validation_errors() {
    let s = scenario(
        r#"{"sightings": [{"t_s": 0, "gimbal_deg": 0}], "repeat_period_s": 1, "filter": {"duration_s": 864000}}"#,
    );
    let e = pads_core::covariance::run(&s.covariance_config(), &user_schedule(&s)).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("filter.duration_s"), "{text}");
    let s = scenario(r#"{"sightings": [{"t_s": 0, "gimbal_deg": 0}], "repeat_period_s": 100}"#);
    let e = pads_core::analysis::covariance(
        &s,
        &user_schedule(&s),
        &RunOptions {
            dense_points: 1,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("dense_points"));
    // A hand-built schedule out of order is rejected with the sighting's path.
    let mut bad = user_schedule(&s);
    bad.sightings
        .push(pads_core::covariance::ScheduledSighting::at(-1.0, 0.0));
    let e = pads_core::covariance::run(&s.covariance_config(), &bad).unwrap_err();
    assert!(e.to_string().contains("sightings[1].t_s"), "{e}");
}

#[test]
fn no_sightings_propagates_the_whole_run() {
    let s = scenario(
        r#"{"sightings": [], "repeat_period_s": 1000, "filter": {"duration_s": 10000, "settle_s": 0}}"#,
    );
    let r = pads_core::covariance::run(&s.covariance_config(), &user_schedule(&s)).unwrap();
    assert!(r.history.is_empty());
    let g = s.gyro;
    let t = 10_000.0;
    let pitch = (100.0
        + g.sigma_v_arcsec_per_sqrt_s.powi(2) * t
        + (0.05 * t).powi(2)
        + g.sigma_u_arcsec_per_s3_2.powi(2) * t.powi(3) / 3.0)
        .sqrt();
    assert!((r.final_attitude_sigma_arcsec[1] - pitch).abs() < 1e-12 * pitch);
    let bias = (0.05f64.powi(2) + g.sigma_u_arcsec_per_s3_2.powi(2) * t).sqrt();
    assert!((r.final_bias_sigma_deg_per_h[1] - bias).abs() < 1e-14);
}
