//! The in-flight calibration filter (18 states) against the 6-state analysis, the closed-form
//! transition, the analytic null directions of the constant-rate model, and a Monte-Carlo of
//! the actual Kalman filter estimates.

use nalgebra::SymmetricEigen;
use pads_core::Scenario;
use pads_core::calibration::model::{
    ARCSEC_PER_S_PER_PPM_RAD_S, ExtendedDynamics, IDX_MISALIGNMENT, IDX_SCALE_FACTOR, IDX_TRACKER,
    ManeuverSegment, Mat18, N, Vec18,
};
use pads_core::calibration::run::{extended_dynamics, null_vectors, prior_sigmas};
use pads_core::calibration::{self, CalibrationConfig, CalibrationOptions};
use pads_core::catalog::Catalog;
use pads_core::covariance::dynamics::{Dynamics, IDX_BIAS, IDX_THETA};
use pads_core::covariance::{self, Schedule};
use pads_core::scenario::ResolvedScenario;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::Xoshiro256PlusPlus;

/// The report's GEO case with the 1974 list (104 sightings per orbit), `hours` long.
fn baseline(hours: f64, extra: &str) -> (ResolvedScenario, Schedule) {
    let s = Scenario::from_json(&format!(
        r#"{{"catalog": "seed1974", "orbit": {{"preset": "geo1974"}},
            "filter": {{"duration_s": {}, "settle_s": {}}}{extra}}}"#,
        hours * 3600.0,
        hours * 900.0
    ))
    .unwrap()
    .resolve()
    .unwrap();
    let schedule = pads_core::analysis::schedule(&s, &Catalog::seed1974());
    (s, schedule)
}

fn zero_calibration() -> CalibrationConfig {
    CalibrationConfig {
        gyro_scale_factor_sigma_ppm: 0.0,
        gyro_misalignment_sigma_arcsec: 0.0,
        tracker_misalignment_sigma_arcsec: 0.0,
        gyro_scale_factor_stability_ppm_per_sqrt_h: 0.0,
        gyro_misalignment_stability_arcsec_per_sqrt_h: 0.0,
        tracker_misalignment_stability_arcsec_per_sqrt_h: 0.0,
        maneuvers: vec![],
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// (1) With zero calibration priors and walks the 18-state filter is the 6-state corrected
/// run: every pre- and post-update σ and the final 6×6 covariance to 1e-9 relative (the RK4
/// transition agrees with the closed form to ~1e-12 per interval, test 2; 1e-9 leaves margin
/// for the accumulation over the run). The performance measures agree to 1e-6: the 6-state
/// run integrates σ(t) by adaptive Gauss–Legendre, the 18-state one by Simpson on ≥ 8
/// sub-steps per interval (error ~h⁴, measured ~1e-8 here).
#[test]
fn zero_calibration_is_the_six_state_run() {
    let (s, schedule) = baseline(12.0, "");
    let six = pads_core::covariance::run(&s.covariance_config(), &schedule).unwrap();
    let six_raw = covariance::engine::run_raw(
        &s.covariance_config(),
        &schedule,
        &Default::default(),
        false,
    )
    .unwrap();
    let cal = zero_calibration();
    let raw = calibration::run::run_raw(
        &s.covariance_config(),
        &cal,
        &schedule,
        &CalibrationOptions::default(),
    )
    .unwrap();
    assert_eq!(raw.updates, six.history.len());
    assert!(raw.updates > 40);
    for (r, (pre, post)) in six.history.iter().zip(&raw.sigma_records) {
        for i in 0..3 {
            assert!(
                rel(pre[i], r.pre_sigma_arcsec[i]) < 1e-9,
                "pre {i} at {}",
                r.t_s
            );
            assert!(
                rel(post[i], r.post_sigma_arcsec[i]) < 1e-9,
                "post {i} at {}",
                r.t_s
            );
        }
    }
    for i in 0..6 {
        for j in 0..6 {
            let scale = (six_raw.final_p[(i, i)] * six_raw.final_p[(j, j)]).sqrt();
            assert!(
                (raw.p_final[(i, j)] - six_raw.final_p[(i, j)]).abs() < 1e-9 * scale,
                "P[{i}][{j}]"
            );
        }
    }
    for k in 6..N {
        assert_eq!(raw.p_final[(k, k)], 0.0);
    }
    for i in 0..3 {
        assert!(
            rel(
                raw.performance.mean_sigma_arcsec[i],
                six.performance.mean_sigma_arcsec[i]
            ) < 1e-6
        );
        assert!(
            rel(
                raw.performance.rms_sigma_arcsec[i],
                six.performance.rms_sigma_arcsec[i]
            ) < 1e-6
        );
    }
    // The source split of the 18-state filter equals the budget's split of the 6-state one.
    let b = pads_core::budget::contributions(&s.covariance_config(), &schedule).unwrap();
    for i in 0..3 {
        assert!(
            rel(
                raw.contributions.tracker_noise_arcsec[i],
                b.tracker_noise_arcsec[i]
            ) < 1e-6
        );
        assert!(
            rel(
                raw.contributions.gyro_rate_random_walk_arcsec[i],
                b.gyro_rate_random_walk_arcsec[i]
            ) < 1e-6
        );
        assert_eq!(raw.contributions.gyro_scale_factor_arcsec[i], 0.0);
    }
}

fn dynamics(w0: f64, kappa: f64, walks: bool) -> ExtendedDynamics {
    ExtendedDynamics {
        sigma_v: 0.05,
        sigma_u: 1.6e-5,
        orbit_rate_rad_s: w0,
        coupling_sign: kappa,
        scale_factor_walk_ppm_per_sqrt_s: if walks { 1.4 } else { 0.0 },
        misalignment_walk_arcsec_per_sqrt_s: if walks { 0.15 } else { 0.0 },
        tracker_walk_arcsec_per_sqrt_s: if walks { 0.01 } else { 0.0 },
    }
}

/// Entry-wise on the correlation scale of the reference: |A − B| ≤ tol·√(B_ii B_jj).
fn assert_cov6_close(a: &Mat18, b: &nalgebra::Matrix6<f64>, tol: f64, what: &str) {
    for i in 0..6 {
        for j in 0..6 {
            let scale = (b[(i, i)] * b[(j, j)]).sqrt();
            assert!(
                (a[(i, j)] - b[(i, j)]).abs() <= tol * scale,
                "{what} ({i},{j}): {:e} vs {:e}",
                a[(i, j)],
                b[(i, j)]
            );
        }
    }
}

/// (2) RK4 Φ and Q vs the closed form of dynamics.rs, 1e-10 (RK4 with ≤ 0.004 rad per step:
/// local error ~(0.004)⁵/120 ≈ 1e-14, the polynomial (bias) part exact). Both coupling signs,
/// GEO and LEO, intervals from 60 s to 3 h. The gyro-parameter columns are Φ_θb·G (they act
/// as a constant bias G·c), checked against the closed form too. A pitch manoeuvre is a
/// constant pitch rate: closed form at the total rate.
#[test]
fn numerical_transition_matches_the_closed_form() {
    for &(w0, label) in &[(7.2921e-5, "geo"), (1.1e-3, "leo")] {
        for kappa in [1.0, -1.0] {
            for &t in &[60.0, 800.0, 5400.0] {
                let d = dynamics(w0, kappa, true);
                let iv = d.interval(0.0, t, &[]);
                let c = Dynamics {
                    sigma_v: d.sigma_v,
                    sigma_u: d.sigma_u,
                    orbit_rate_rad_s: w0,
                    coupling_sign: kappa,
                };
                let phi6 = c.transition(t).matrix();
                let q6 = c.process_noise(t).matrix();
                let q_gyro = iv.q[0] + iv.q[1];
                assert_cov6_close(&q_gyro, &q6, 1e-10, &format!("Q {label} κ={kappa} T={t}"));
                for i in 0..6 {
                    for j in 0..6 {
                        assert!(
                            (iv.phi[(i, j)] - phi6[(i, j)]).abs() <= 1e-10 * t.max(1.0),
                            "Φ {label} ({i},{j})"
                        );
                    }
                }
                // Φ_θc = Φ_θb·G with G the bias-equivalent of each parameter at ω = (0, w, 0).
                let w = -kappa * w0;
                let g = |k: usize| -> [f64; 3] {
                    match k {
                        7 => [0.0, ARCSEC_PER_S_PER_PPM_RAD_S * w, 0.0],
                        9 => [w, 0.0, 0.0],
                        14 => [0.0, 0.0, w],
                        _ => [0.0; 3],
                    }
                };
                for k in IDX_SCALE_FACTOR.iter().chain(&IDX_MISALIGNMENT) {
                    for i in IDX_THETA {
                        let want: f64 = (0..3).map(|a| phi6[(i, IDX_BIAS[a])] * g(*k)[a]).sum();
                        assert!(
                            (iv.phi[(i, *k)] - want).abs() <= 1e-10 * t,
                            "Φ_θc {label} ({i},{k}): {} vs {want}",
                            iv.phi[(i, *k)]
                        );
                    }
                }
            }
        }
    }
    // Pitch manoeuvre: 2 turns at 0.5°/s from t = 100 s.
    let d = dynamics(7.2921e-5, 1.0, false);
    let rho = 0.5f64.to_radians();
    let m = ManeuverSegment {
        start_s: 100.0,
        end_s: 100.0 + 1440.0,
        axis: 1,
        rate_rad_s: rho,
    };
    let iv = d.interval(100.0, 1540.0, &[m]);
    let total = d.reference_rate_rad_s()[1] + rho;
    let c = Dynamics {
        sigma_v: d.sigma_v,
        sigma_u: d.sigma_u,
        orbit_rate_rad_s: total.abs(),
        coupling_sign: -total.signum(),
    };
    assert_cov6_close(
        &(iv.q[0] + iv.q[1]),
        &c.process_noise(1440.0).matrix(),
        1e-10,
        "Q pitch manoeuvre",
    );
    let phi6 = c.transition(1440.0).matrix();
    for i in 0..6 {
        for j in 0..6 {
            assert!(
                (iv.phi[(i, j)] - phi6[(i, j)]).abs() <= 1e-10 * 1440.0,
                "Φ manoeuvre ({i},{j})"
            );
        }
    }
}

/// (3) At constant rate the 12 analytic null vectors (tracker misalignment vs attitude offset
/// with bias, pitch scale factor vs pitch bias, M12/M32 vs roll/yaw bias, six unexcited
/// parameters) are in the null space of the sightings' information (relative residual below
/// 1e-10; rounding ~1e-15) and the information has rank 6. No calibration state is observable
/// with the default walks, and with priors only every calibration σ stays at its prior
/// (ratio > 0.99). Without process noise, the information of the posterior along each null
/// vector n equals the prior's exactly: P_T·(P_open⁻¹n) = n, P_open = ΦP₀Φᵀ (to 1e-8 of |n|
/// in prior-scaled units; the solve with P_open conditions at ~1e6).
#[test]
fn constant_rate_null_directions() {
    let (s, schedule) = baseline(24.0, "");
    let cal = CalibrationConfig::default();
    let r = calibration::run(
        &s.covariance_config(),
        &cal,
        &schedule,
        &CalibrationOptions::default(),
    )
    .unwrap();
    assert_eq!(r.information.null_checks.len(), 12);
    for c in &r.information.null_checks {
        assert!(
            c.relative_residual < 1e-10,
            "{}: {:e}",
            c.direction,
            c.relative_residual
        );
    }
    assert_eq!(
        r.information.rank, 6,
        "{:?}",
        r.information.scaled_eigenvalues
    );
    for st in &r.states {
        assert!(!st.observable, "{}: {}", st.state, st.best_sigma_ratio);
    }
    // With priors only (no walks) the σ of every calibration state stays at its prior
    // (ratio > 0.99: the 1″ tracker prior against the 10″ attitude prior gives 0.995).
    let priors_only = CalibrationConfig {
        gyro_scale_factor_stability_ppm_per_sqrt_h: 0.0,
        gyro_misalignment_stability_arcsec_per_sqrt_h: 0.0,
        ..Default::default()
    };
    let r = calibration::run(
        &s.covariance_config(),
        &priors_only,
        &schedule,
        &CalibrationOptions::default(),
    )
    .unwrap();
    for st in &r.states {
        assert!(
            st.best_sigma_ratio > 0.99,
            "{}: {}",
            st.state,
            st.best_sigma_ratio
        );
    }

    // Without process noise: exact statement about the posterior.
    let (mut s0, schedule) = baseline(6.0, "");
    s0.gyro.sigma_v_arcsec_per_sqrt_s = 0.0;
    s0.gyro.sigma_u_arcsec_per_s3_2 = 0.0;
    let cal0 = CalibrationConfig {
        gyro_scale_factor_stability_ppm_per_sqrt_h: 0.0,
        gyro_misalignment_stability_arcsec_per_sqrt_h: 0.0,
        ..Default::default()
    };
    let raw = calibration::run::run_raw(
        &s0.covariance_config(),
        &cal0,
        &schedule,
        &CalibrationOptions::default(),
    )
    .unwrap();
    let d = extended_dynamics(
        &s0.covariance_config(),
        &cal0,
        pads_core::covariance::dynamics::PHYSICAL_COUPLING_SIGN,
    );
    let phi = d.interval(0.0, s0.filter.duration_s, &[]).phi;
    let prior = prior_sigmas(&s0.covariance_config(), &cal0);
    let dm = Mat18::from_diagonal(&Vec18::from_column_slice(&prior));
    let dinv = dm.try_inverse().unwrap();
    let p_open = dinv * phi * dm * dm * phi.transpose() * dinv; // scaled
    let p_post = dinv * raw.p_final * dinv;
    let chol = p_open.cholesky().expect("P_open positive definite");
    for (name, n) in null_vectors(&d) {
        let ns = dinv * n;
        let y = chol.solve(&ns);
        let back = p_post * y;
        assert!(
            (back - ns).norm() < 1e-8 * ns.norm(),
            "{name}: {:e}",
            (back - ns).norm() / ns.norm()
        );
    }
}

/// (4) Manoeuvres make the scale factor of their axis and the misalignments coupling its
/// rate into the other gyros observable (σ well below the open-loop σ), the tracker
/// misalignment stays unobservable, and the sightings inside the manoeuvres are skipped.
#[test]
fn maneuvers_make_scale_factor_and_misalignment_observable() {
    let (s, schedule) = baseline(
        12.0,
        r#", "calibration": {"gyro_scale_factor_stability_ppm_per_sqrt_h": 1,
            "gyro_misalignment_stability_arcsec_per_sqrt_h": 0.1, "maneuvers": [
            {"start_s": 7200, "axis": "pitch", "rate_deg_per_s": 0.5, "turns": 1},
            {"start_s": 14400, "axis": "roll", "rate_deg_per_s": 0.5, "turns": 1}]}"#,
    );
    let cal = s.calibration.clone().unwrap();
    let r = calibration::run(
        &s.covariance_config(),
        &cal,
        &schedule,
        &CalibrationOptions::default(),
    )
    .unwrap();
    let ratio = |k: usize| r.states.iter().find(|x| x.index == k).unwrap().sigma_ratio;
    // Pitch manoeuvre: δS₂; roll manoeuvre: δS₁.
    for k in [7, 6] {
        assert!(ratio(k) < 0.2, "state {k}: {}", ratio(k));
    }
    // The misalignments that couple the manoeuvre rate into the other gyros (M12, M32 for
    // pitch; M21, M31 for roll) stay nearly unobservable: a whole turn about a slightly
    // tilted axis is still a whole turn (first-order response 2π·w/ρ ≈ 5 % of the
    // scale-factor's per unit, test above).
    for k in [9, 14, 11, 13] {
        assert!(ratio(k) > 0.8, "state {k}: {}", ratio(k));
    }
    for k in IDX_TRACKER {
        assert!(ratio(k) > 0.5, "tracker {k}: {}", ratio(k));
    }
    // Yaw-axis parameters (δS₃, δM₁₃, δM₂₃) need a yaw manoeuvre.
    for k in [8, 10, 12] {
        assert!(ratio(k) > 0.5, "state {k}: {}", ratio(k));
    }
    assert!(r.information.rank > 6);
    let in_maneuvers = schedule
        .sightings
        .iter()
        .filter(|x| {
            let t = x.t_s;
            (7200.0..=7920.0).contains(&t) || (14400.0..=15120.0).contains(&t)
        })
        .count();
    assert_eq!(r.skipped_sightings.len(), in_maneuvers);
    assert!(in_maneuvers > 0);

    // With the default (report-derived) walks the manoeuvre still calibrates (best ratio
    // low), but the knowledge decays again at 86 ppm/√h: by the end the ratio is back near 1.
    let mut cal = cal;
    cal.gyro_scale_factor_stability_ppm_per_sqrt_h = calibration::DEFAULT_SCALE_FACTOR_STABILITY;
    cal.gyro_misalignment_stability_arcsec_per_sqrt_h = calibration::DEFAULT_MISALIGNMENT_STABILITY;
    let r = calibration::run(
        &s.covariance_config(),
        &cal,
        &schedule,
        &CalibrationOptions::default(),
    )
    .unwrap();
    let st = |k: usize| r.states.iter().find(|x| x.index == k).unwrap().clone();
    for k in [7, 6] {
        assert!(
            st(k).observable && st(k).best_sigma_ratio < 0.3,
            "{:?}",
            st(k)
        );
        assert!(st(k).sigma_ratio > 0.7, "{:?}", st(k));
    }
}

fn psd_sqrt(m: &Mat18) -> Mat18 {
    let e = SymmetricEigen::new(*m);
    let mut d = Mat18::zeros();
    for i in 0..N {
        d[(i, i)] = e.eigenvalues[i].max(0.0).sqrt();
    }
    e.eigenvectors * d
}

/// Wilson–Hilferty χ² quantile for k degrees of freedom at standard-normal quantile z.
fn chi2_quantile(k: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z * a.sqrt()).powi(3)
}

/// (5) Monte-Carlo: 200 truths (calibration parameters, bias and attitude drawn from the prior;
/// gyro noise and parameter walks sampled exactly from each interval's Q; tracker noise from
/// R) and the Kalman filter's own estimates x̂ (propagated with Φ, updated with the run's
/// gains on the simulated measurements). At the end, Σ eᵀP⁻¹e over the runs ~ χ²(18·200):
/// inside its 99.9 % interval (z = ±3.29); the sample variance of each observable
/// parameter's error ~ σ²χ²(200)/200 inside its 99.9 % interval; and those errors are far
/// below the prior (RMS < 0.3 × open-loop σ).
#[test]
fn montecarlo_estimates_converge_to_truth() {
    let (s, schedule) = baseline(
        8.0,
        r#", "calibration": {"gyro_scale_factor_stability_ppm_per_sqrt_h": 1,
            "gyro_misalignment_stability_arcsec_per_sqrt_h": 0.1, "maneuvers": [
            {"start_s": 3600, "axis": "pitch", "rate_deg_per_s": 0.5},
            {"start_s": 10800, "axis": "roll", "rate_deg_per_s": 0.5}]}"#,
    );
    let cal = s.calibration.clone().unwrap();
    let options = CalibrationOptions {
        trace: true,
        ..Default::default()
    };
    let raw = calibration::run::run_raw(&s.covariance_config(), &cal, &schedule, &options).unwrap();
    let trace = raw.trace.unwrap();
    let p0_sqrt = psd_sqrt(&trace.p0);
    let q_sqrt: Vec<Mat18> = trace.steps.iter().map(|st| psd_sqrt(&st.q)).collect();
    let runs = 200;
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
    let normal = |rng: &mut Xoshiro256PlusPlus| -> Vec18 {
        Vec18::from_fn(|_, _| StandardNormal.sample(rng))
    };
    let last = trace.steps.last().unwrap();
    let p = last.p_post;
    let scale = Vec18::from_fn(|i, _| p[(i, i)].sqrt());
    let ds = Mat18::from_diagonal(&scale).try_inverse().unwrap();
    let ps_chol = (ds * p * ds).cholesky().expect("P positive definite");
    let mut nees_sum = 0.0;
    let observable = [7usize, 6];
    let mut sq = [0.0; 2];
    for _ in 0..runs {
        let mut x = p0_sqrt * normal(&mut rng);
        let mut xh = Vec18::zeros();
        for (st, qs) in trace.steps.iter().zip(&q_sqrt) {
            x = st.phi * x + qs * normal(&mut rng);
            xh = st.phi * xh;
            for u in &st.updates {
                let n: f64 = StandardNormal.sample(&mut rng);
                let z = u.h.dot(&x) + u.r_arcsec2.sqrt() * n;
                xh += u.k * (z - u.h.dot(&xh));
            }
        }
        let e = x - xh;
        let es = ds * e;
        nees_sum += es.dot(&ps_chol.solve(&es));
        for (j, &k) in observable.iter().enumerate() {
            sq[j] += e[k] * e[k];
        }
    }
    let dof = (N * runs) as f64;
    let (lo, hi) = (chi2_quantile(dof, -3.29), chi2_quantile(dof, 3.29));
    eprintln!(
        "mean NEES {:.3} (18 expected; 99.9 % interval [{:.3}, {:.3}])",
        nees_sum / runs as f64,
        lo / runs as f64,
        hi / runs as f64
    );
    assert!(
        nees_sum > lo && nees_sum < hi,
        "NEES sum {nees_sum} outside [{lo}, {hi}]"
    );
    let prior = prior_sigmas(&s.covariance_config(), &cal);
    let r = runs as f64;
    for (j, &k) in observable.iter().enumerate() {
        let ratio = sq[j] / p[(k, k)];
        let (lo, hi) = (chi2_quantile(r, -3.29), chi2_quantile(r, 3.29));
        assert!(ratio > lo && ratio < hi, "state {k}: N s²/σ² = {ratio}");
        let rms = (sq[j] / r).sqrt();
        eprintln!(
            "state {k}: RMS error {rms:.3}, filter σ {:.3}, prior {}",
            p[(k, k)].sqrt(),
            prior[k]
        );
        assert!(
            rms < 0.3 * prior[k],
            "state {k}: RMS error {rms} vs prior {}",
            prior[k]
        );
    }
}

/// With a calibration section the budget's covariance rows are the calibration filter's
/// split: they RSS to the filter's RMS total (the split is exact, so to rounding: 1e-9), and
/// the alignment, scale-factor and tracker rows carry the calibration groups.
#[test]
fn budget_takes_the_calibration_rows() {
    let (s, schedule) = baseline(6.0, r#", "calibration": {}"#);
    let b = pads_core::analysis::budget(&s, &schedule).unwrap();
    let cal = s.calibration.clone().unwrap();
    let raw = calibration::run::run_raw(
        &s.covariance_config(),
        &cal,
        &schedule,
        &CalibrationOptions::default(),
    )
    .unwrap();
    let find = |n: &str| b.rows.iter().find(|r| r.name == n).unwrap();
    assert_eq!(
        find("alignment stability").sigma_arcsec,
        raw.contributions.gyro_misalignment_arcsec
    );
    assert_eq!(
        find("scale factor stability").sigma_arcsec,
        raw.contributions.gyro_scale_factor_arcsec
    );
    assert_eq!(
        find("tracker alignment").sigma_arcsec,
        raw.contributions.tracker_misalignment_arcsec
    );
    assert_eq!(find("alignment stability").report_arcsec, Some(0.45));
    for i in 0..3 {
        let rss: f64 = b
            .rows
            .iter()
            .filter(|r| r.source == "covariance")
            .map(|r| r.sigma_arcsec[i].powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            rel(rss, raw.contributions.total_rms_arcsec[i]) < 1e-9,
            "{rss}"
        );
    }
}

/// The run with progress (one with a manoeuvre, so that some sightings are skipped): its
/// result is the plain run's exactly (the `Debug` text of a float is its value to the last
/// bit); `progress(done, planned)` goes from (0, planned) to (planned, planned), planned the
/// schedule's sightings up to the duration, never backwards, in about 1 % steps (at most
/// `PROGRESS_REPORTS` + 1 calls besides the first), with a fraction strictly between 0 and 1
/// on the way; a callback returning false stops the run with `PadsError::Cancelled`, at the
/// first call, half way and at the last.
#[test]
fn progress_is_reported_and_cancels() {
    // Two days: ~208 sightings, reported every 3.
    let (s, schedule) = baseline(
        48.0,
        r#", "calibration": {"maneuvers": [
            {"start_s": 7200, "axis": "pitch", "rate_deg_per_s": 0.5, "turns": 1}]}"#,
    );
    let cal = s.calibration.clone().unwrap();
    let cov = s.covariance_config();
    let options = CalibrationOptions::default();
    let planned = schedule.updates_until(cov.filter.duration_s) as u32;
    assert!(
        planned > 2 * calibration::PROGRESS_REPORTS as u32,
        "{planned}"
    );
    let plain = calibration::run(&cov, &cal, &schedule, &options).unwrap();
    assert!(!plain.skipped_sightings.is_empty());
    assert_eq!(
        plain.updates + plain.skipped_sightings.len(),
        planned as usize
    );
    let mut calls: Vec<(u32, u32)> = Vec::new();
    let with = calibration::run_with_progress(&cov, &cal, &schedule, &options, &mut |d, t| {
        calls.push((d, t));
        true
    })
    .unwrap();
    assert_eq!(format!("{with:?}"), format!("{plain:?}"));
    assert_eq!(with, plain);
    assert_eq!(calls.first(), Some(&(0, planned)));
    assert_eq!(calls.last(), Some(&(planned, planned)));
    assert!(calls.iter().all(|&(_, t)| t == planned));
    assert!(
        calls.windows(2).all(|w| w[0].0 < w[1].0),
        "strictly increasing: {calls:?}"
    );
    assert!(
        calls.len() <= calibration::PROGRESS_REPORTS + 2 && calls.len() >= 50,
        "{} calls",
        calls.len()
    );
    let step = planned.div_ceil(calibration::PROGRESS_REPORTS as u32);
    assert!(calls.windows(2).all(|w| w[1].0 - w[0].0 <= step));
    // The raw run too (the budget's).
    let raw = calibration::run::run_raw(&cov, &cal, &schedule, &options).unwrap();
    let mut n = 0;
    let raw_with =
        calibration::run::run_raw_with_progress(&cov, &cal, &schedule, &options, &mut |_, _| {
            n += 1;
            true
        })
        .unwrap();
    assert_eq!(format!("{raw_with:?}"), format!("{raw:?}"));
    assert_eq!(n, calls.len());

    // Cancelled at the first call, half way, at the last.
    for stop_at in [0, planned / 2, planned] {
        let mut seen = Vec::new();
        let err = calibration::run_with_progress(&cov, &cal, &schedule, &options, &mut |d, _| {
            seen.push(d);
            d < stop_at
        })
        .unwrap_err();
        assert_eq!(err, pads_core::PadsError::Cancelled, "stop at {stop_at}");
        assert!(*seen.last().unwrap() >= stop_at, "{stop_at}: {seen:?}");
        assert_eq!(seen.iter().filter(|&&d| d >= stop_at).count(), 1);
    }
    // The analysis' entry point reports and cancels the same way.
    let mut seen = 0;
    let err = pads_core::analysis::calibration_with_progress(
        &s,
        &cal,
        &schedule,
        &options,
        &mut |_, _| {
            seen += 1;
            seen < 3
        },
    )
    .unwrap_err();
    assert_eq!(err, pads_core::PadsError::Cancelled);
    assert_eq!(seen, 3);
}

/// A run without sightings reports (0, 0) once before and once at the end.
#[test]
fn progress_of_an_empty_run() {
    let (s, _) = baseline(1.0, "");
    let schedule = Schedule {
        sightings: vec![],
        ..pads_core::analysis::schedule(&s, &Catalog::seed1974())
    };
    let mut calls = Vec::new();
    let r = calibration::run_with_progress(
        &s.covariance_config(),
        &CalibrationConfig::default(),
        &schedule,
        &CalibrationOptions::default(),
        &mut |d, t| {
            calls.push((d, t));
            true
        },
    )
    .unwrap();
    assert_eq!(r.updates, 0);
    assert_eq!(calls, [(0, 0), (0, 0)]);
}
