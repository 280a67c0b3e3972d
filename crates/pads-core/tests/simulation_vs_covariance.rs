//! The nonlinear simulation (truth + multiplicative EKF, `pads_core::simulation`) against the
//! covariance analysis, for every tracker kind — and its power to catch a wrong model.
//!
//! What is compared: the attitude-and-bias estimation errors of N seeded runs before and after
//! every update of the performance window, against the covariance analysis' P at that update.
//! If the covariance is right, N·NEES̄ ~ χ²(6N) at each sample and N·s²/σ² ~ χ²(N) per axis; the
//! tests hold the window averages (mean NEES, RMS error / RMS σ per axis) to the 95 % interval
//! of a single sample — conservative, since averaging correlated samples only narrows the
//! spread — so a consistent model passes with margin and a failure is a real inconsistency.
//! The seed is fixed: the tests are deterministic.
//!
//! A model error must show: the covariance run with a deliberately wrong Q (σ_v doubled) or
//! with the roll/yaw coupling sign flipped, on cases where the sign matters (a two-axis gimbal
//! with a wide inner gimbal; the calibration filter through a pitch manoeuvre), leaves those
//! bounds while the right model stays inside them.
//!
//! The truth is exact for any gyro step (the random walks are discretised exactly, the rates
//! are constant or integrated in closed form), so these tests sample the gyro at 0.1–0.2 Hz to
//! stay within seconds in a debug build; `simulation::tests` and `simulation_speed` cover 10 Hz.

use pads_core::Scenario;
use pads_core::analysis::simulation;
use pads_core::covariance::dynamics::{PHYSICAL_COUPLING_SIGN, REPORT_FRAME_COUPLING_SIGN};
use pads_core::scenario::ResolvedScenario;
use pads_core::simulation::reference::CovarianceReference;
use pads_core::simulation::{self as sim, SimulationConfig, SimulationResult};

fn resolve(json: &str) -> ResolvedScenario {
    Scenario::from_json(json).unwrap().resolve().unwrap()
}

fn config(runs: usize, gyro_rate_hz: f64) -> SimulationConfig {
    SimulationConfig {
        runs,
        seed: 1,
        gyro_rate_hz,
    }
}

fn inside(x: f64, [lo, hi]: [f64; 2]) -> bool {
    (lo..=hi).contains(&x)
}

/// Whether the simulation is consistent with the covariance it was compared with.
fn consistent(r: &SimulationResult) -> bool {
    inside(r.mean_nees, r.nees_bounds_95) && r.ratio.iter().all(|&x| inside(x, r.ratio_bounds_95))
}

fn describe(r: &SimulationResult) -> String {
    format!(
        "mean NEES {:.3} in {:.3?}, ratio {:.3?} in {:.3?} (RMS error {:.3?}″, covariance σ {:.3?}″, EKF σ {:.3?}″), EKF NEES {:.3}, {} rejected",
        r.mean_nees,
        r.nees_bounds_95,
        r.ratio,
        r.ratio_bounds_95,
        r.error_rms_arcsec,
        r.covariance_sigma_arcsec,
        r.ekf_sigma_arcsec,
        r.mean_ekf_nees,
        r.rejected_measurements
    )
}

/// Simulates `json` against its covariance analysis and checks consistency, the EKF's own σ
/// against the covariance σ (the same linear model reached by another discretisation: 1 %),
/// and that no measurement was rejected.
fn check_kind(name: &str, json: &str, runs: usize, rate: f64) -> SimulationResult {
    let s = resolve(json);
    let r = simulation::simulate(&s, None, &config(runs, rate), |_, _| true).unwrap();
    eprintln!(
        "{name}: {} updates/run; {}",
        r.updates_per_run,
        describe(&r)
    );
    assert!(
        r.window_samples > 20,
        "{name}: {} samples",
        r.window_samples
    );
    assert!(consistent(&r), "{name}: {}", describe(&r));
    for a in 0..3 {
        let q = r.ekf_sigma_arcsec[a] / r.covariance_sigma_arcsec[a];
        assert!(
            (q - 1.0).abs() < 0.01,
            "{name} axis {a}: EKF σ / covariance σ = {q}"
        );
    }
    r
}

#[test]
fn single_gimbal_geo_day() {
    let r = check_kind("single gimbal", "{}", 20, 0.1);
    assert_eq!(r.rejected_measurements, 0);
}

#[test]
fn single_gimbal_tracking_passes() {
    let r = check_kind(
        "passes",
        r#"{"tracker": {"cross_scan_fov_deg": 4, "measurements_per_pass": 9}}"#,
        20,
        0.1,
    );
    assert_eq!(r.rejected_measurements, 0);
}

#[test]
fn two_axis_brightest_and_best_conditioned() {
    for (name, policy) in [
        ("two-axis brightest", "brightest"),
        ("two-axis best", "best_conditioned"),
    ] {
        let json = format!(
            r#"{{"tracker": {{"kind": "two_axis", "two_axis": {{"selection": "{policy}"}}}}}}"#
        );
        let r = check_kind(name, &json, 20, 0.1);
        assert_eq!(r.rejected_measurements, 0);
    }
}

#[test]
fn fixed_heads_leo() {
    let r = check_kind(
        "fixed heads",
        r#"{"orbit": {"preset": "leo500"}, "tracker": {"kind": "fixed_head"}, "filter": {"duration_s": 12000, "settle_s": 3000}}"#,
        20,
        0.2,
    );
    assert_eq!(r.rejected_measurements, 0);
}

#[test]
fn dated_leo_with_moon_and_precession() {
    let r = check_kind(
        "dated LEO",
        r#"{"orbit": {"preset": "leo500"}, "epoch_utc": "2026-06-21T06:00:00Z",
            "tracker": {"boresight": "zenith", "gimbal_min_deg": -60, "gimbal_max_deg": 40, "mag_limit": 4.5,
                        "earth_margin_deg": 5, "moon_exclusion_deg": 15},
            "filter": {"duration_s": 21600, "settle_s": 5400}}"#,
        20,
        0.2,
    );
    assert_eq!(r.rejected_measurements, 0);
}

/// Apparent places on a dated LEO (β = 7.6 km/s / c: stars displaced by up to 5.1″ in the
/// truth, annual aberration in the catalog): the gimballed tracker and the fixed heads stay
/// consistent with the covariance analysis, the estimator correcting the orbital-velocity
/// aberration as flight software does (an uncorrected 5″ systematic error would not be).
#[test]
fn apparent_places_leo_gimbal_and_heads() {
    for (name, kind) in [
        ("apparent gimbal", "single_gimbal"),
        ("apparent heads", "fixed_head"),
    ] {
        let json = format!(
            r#"{{"orbit": {{"preset": "leo500"}}, "epoch_utc": "2026-06-21T06:00:00Z", "apparent_places": true,
                "tracker": {{"kind": "{kind}", "boresight": "zenith", "gimbal_min_deg": -60, "gimbal_max_deg": 40,
                             "mag_limit": 4.5, "earth_margin_deg": 5}},
                "filter": {{"duration_s": 12000, "settle_s": 3000}}}}"#
        );
        let r = check_kind(name, &json, 20, 0.2);
        assert_eq!(r.rejected_measurements, 0);
    }
}

/// The as-built encoder's simulated readout error on the gimbal angle: its phase-averaged
/// rms (≈ 1.26″) exceeds the 1.12″ the covariance adds, which the along-scan σ of
/// hypot(3, ·) hides (3.26″ vs 3.20″); and readings near electrical phase zero wrap and are
/// gated out.
#[test]
fn encoder_readout_error() {
    check_kind(
        "encoder as built",
        r#"{"tracker": {"encoder": "as_built"}}"#,
        20,
        0.1,
    );
}

/// σ_v doubled in the covariance (a deliberately wrong Q): its σ are 1.4–1.5 times too large,
/// the simulated errors' NEES falls below the interval (the ratios to 0.64–0.69); the right Q
/// on the same timeline stays inside.
#[test]
fn a_wrong_q_is_caught() {
    let s = resolve("{}");
    let (schedule, inputs) = simulation::prepare_inputs(&s, None).unwrap();
    let right = s.covariance_config();
    let mut wrong = right.clone();
    wrong.gyro.sigma_v_arcsec_per_sqrt_s *= 2.0;
    let cfg = config(20, 0.1);
    let run = |c| {
        let r = CovarianceReference::covariance(c, &schedule, PHYSICAL_COUPLING_SIGN).unwrap();
        sim::run(&inputs, &r, &cfg, |_, _| true).unwrap()
    };
    let good = run(&right);
    let bad = run(&wrong);
    eprintln!("right Q: {}\nσ_v × 2: {}", describe(&good), describe(&bad));
    assert!(consistent(&good), "{}", describe(&good));
    assert!(bad.mean_nees < bad.nees_bounds_95[0], "{}", describe(&bad));
    assert!(bad.ratio.iter().all(|&x| x < 0.75), "{}", describe(&bad));
}

/// The roll/yaw coupling sign flipped in the covariance of a two-axis gimbal with ±60° of
/// inner freedom (lines of sight far off the scan plane, where the σ depend on the sign):
/// the flipped model claims σ four times too small and the NEES leaves its interval by an
/// order of magnitude; the physical sign stays inside.
#[test]
fn a_flipped_coupling_sign_is_caught_on_a_two_axis_gimbal() {
    let s = resolve(
        r#"{"tracker": {"kind": "two_axis", "two_axis": {"inner_min_deg": -60, "inner_max_deg": 60}}}"#,
    );
    let (schedule, inputs) = simulation::prepare_inputs(&s, None).unwrap();
    let cfg = config(20, 0.1);
    let run = |kappa: f64| {
        let r = CovarianceReference::covariance(&s.covariance_config(), &schedule, kappa).unwrap();
        sim::run(&inputs, &r, &cfg, |_, _| true).unwrap()
    };
    let physical = run(PHYSICAL_COUPLING_SIGN);
    let flipped = run(REPORT_FRAME_COUPLING_SIGN);
    eprintln!(
        "κ = −1: {}\nκ = +1: {}",
        describe(&physical),
        describe(&flipped)
    );
    assert!(consistent(&physical), "{}", describe(&physical));
    assert!(
        flipped.mean_nees > 5.0 * flipped.nees_bounds_95[1],
        "{}",
        describe(&flipped)
    );
}

/// The calibration filter (18 states) through a pitch manoeuvre whose rate equals the orbit
/// rate, on an 800 km orbit: the body turns at ρ + ω₀ = 2ω₀ physically, at ρ − ω₀ = 0 with the
/// flipped sign. With the flipped sign the covariance's roll and yaw σ are 2.5 times too large
/// and its bias σ far too small: NEES ≈ 150 against an interval ending at 7.6. With the physical
/// sign the simulation agrees with it, and with the EKF's own σ.
#[test]
fn a_flipped_coupling_sign_is_caught_in_the_calibration_filter() {
    let s = resolve(
        r#"{"orbit": {"altitude_km": 800, "inclination_deg": 98.6}, "tracker": {"mag_limit": 4},
            "calibration": {"maneuvers": [{"axis": "pitch", "start_s": 3000, "rate_deg_per_s": 0.0595, "turns": 1}]},
            "filter": {"duration_s": 15000, "settle_s": 5000}}"#,
    );
    let (schedule, inputs) = simulation::prepare_inputs(&s, None).unwrap();
    let cal = s.calibration.as_ref().unwrap();
    let cfg = config(20, 0.2);
    let run = |kappa: f64| {
        let r = CovarianceReference::calibration(&s.covariance_config(), cal, &schedule, kappa)
            .unwrap();
        sim::run(&inputs, &r, &cfg, |_, _| true).unwrap()
    };
    let physical = run(PHYSICAL_COUPLING_SIGN);
    let flipped = run(REPORT_FRAME_COUPLING_SIGN);
    eprintln!(
        "κ = −1: {}\nκ = +1: {}",
        describe(&physical),
        describe(&flipped)
    );
    assert!(consistent(&physical), "{}", describe(&physical));
    for a in 0..3 {
        let q = physical.ekf_sigma_arcsec[a] / physical.covariance_sigma_arcsec[a];
        assert!(
            (q - 1.0).abs() < 0.01,
            "axis {a}: EKF σ / covariance σ = {q}"
        );
    }
    assert!(
        flipped.mean_nees > 5.0 * flipped.nees_bounds_95[1],
        "{}",
        describe(&flipped)
    );
    assert!(
        flipped.ratio[0] < flipped.ratio_bounds_95[0]
            && flipped.ratio[2] < flipped.ratio_bounds_95[0]
    );
}

/// Same seed, same result; the progress callback sees every run and cancels promptly; a run
/// beyond the work bound is refused naming the field.
#[test]
fn deterministic_cancellable_and_bounded() {
    let s = resolve(r#"{"filter": {"duration_s": 20000, "settle_s": 5000}}"#);
    let cfg = config(3, 0.1);
    let mut seen = Vec::new();
    let a = simulation::simulate(&s, None, &cfg, |d, n| {
        seen.push((d, n));
        true
    })
    .unwrap();
    let b = simulation::simulate(&s, None, &cfg, |_, _| true).unwrap();
    assert_eq!(a, b);
    assert_eq!(seen, [(0, 3), (1, 3), (2, 3), (3, 3)]);
    let c =
        simulation::simulate(&s, None, &SimulationConfig { seed: 2, ..cfg }, |_, _| true).unwrap();
    assert_ne!(a.first_run.error_arcsec, c.first_run.error_arcsec);
    let mut calls = 0;
    let cancelled = simulation::simulate(&s, None, &config(50, 0.1), |d, _| {
        calls += 1;
        d < 1
    });
    assert_eq!(cancelled, Err(pads_core::PadsError::Cancelled));
    assert_eq!(calls, 2);
    let too_big = simulation::simulate(&s, None, &config(10_000, 200.0), |_, _| true);
    match too_big {
        Err(pads_core::PadsError::Validation(v)) => {
            assert_eq!(v.errors()[0].field, "simulate.runs")
        }
        other => panic!("{other:?}"),
    }
    let bad_rate = simulation::simulate(&s, None, &config(2, 0.0), |_, _| true);
    match bad_rate {
        Err(pads_core::PadsError::Validation(v)) => {
            assert_eq!(v.errors()[0].field, "simulate.gyro_rate_hz")
        }
        other => panic!("{other:?}"),
    }
}

/// The calibration filter as the tool runs it (default options: the physical sign for every
/// schedule, the single gimbal included) through pitch manoeuvres of either sense on a LEO
/// and on GEO, against the simulation: consistent, and its σ equal the EKF's to 1 %.
#[test]
fn calibration_with_pitch_manoeuvres_of_either_sense_agrees_with_the_simulation() {
    check_kind(
        "calibration LEO, pitch −0.2°/s × 2",
        r#"{"orbit": {"altitude_km": 800, "inclination_deg": 98.6}, "tracker": {"mag_limit": 4},
            "calibration": {"maneuvers": [{"axis": "pitch", "start_s": 3000, "rate_deg_per_s": -0.2, "turns": 2}]},
            "filter": {"duration_s": 12000, "settle_s": 4000}}"#,
        10,
        0.2,
    );
    check_kind(
        "calibration GEO, pitch −0.01°/s",
        r#"{"calibration": {"maneuvers": [{"axis": "pitch", "start_s": 3000, "rate_deg_per_s": -0.01, "turns": 1}]}}"#,
        10,
        0.1,
    );
}
