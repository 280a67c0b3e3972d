//! Monte-Carlo (2000 seeded runs) against the covariance analysis (spec §7).
//!
//! Truth: error state from N(0, P₀), gyro noise sampled exactly per interval from N(0, Q),
//! tracker noise N(0, R), through the covariance run's gains. For this linear Gaussian system
//! N·s²/σ² ~ χ²(N) exactly, so every update's sample variance of every attitude axis, before and
//! after the update, must lie within the χ² bounds at a family-wise level of 1 % (Bonferroni over
//! all 2 × 3 × K comparisons; the seed is fixed, so the test is deterministic and a failure is a
//! real inconsistency at that level). The run-averaged NEES at each update must lie within its
//! Bonferroni-corrected χ²(6N)/N bounds too, and its average over all updates within the 95 %
//! interval of a single update (conservative: averaging correlated updates only narrows it).

use pads_core::covariance::Schedule;
use pads_core::fidelity::Fidelity;
use pads_core::montecarlo::{MonteCarloConfig, chi_square_quantile};
use pads_core::scenario::ResolvedScenario;

fn baseline(fidelity: Fidelity) -> (ResolvedScenario, Schedule) {
    let schedule = pads_core::analysis::report1974::b2::seed_schedule().unwrap();
    let mut s = pads_core::Scenario::from_json(r#"{"fidelity": "seed1974"}"#)
        .unwrap()
        .resolve()
        .unwrap();
    s.fidelity = fidelity;
    (s, schedule)
}

fn check(fidelity: Fidelity, seed: u64) {
    let (s, schedule) = baseline(fidelity);
    let runs = 2000;
    let r =
        pads_core::analysis::montecarlo(&s, &schedule, &MonteCarloConfig { runs, seed }).unwrap();
    let k = r.updates.len();
    assert!(k >= 100, "{k} updates");
    let [lo, hi] = r.variance_ratio_bounds_99_family;
    for (j, u) in r.updates.iter().enumerate() {
        for a in 0..3 {
            for (what, sample, cov) in [
                (
                    "pre",
                    u.sample_pre_rms_arcsec[a],
                    u.covariance_pre_sigma_arcsec[a],
                ),
                (
                    "post",
                    u.sample_post_rms_arcsec[a],
                    u.covariance_post_sigma_arcsec[a],
                ),
            ] {
                let ratio = (sample / cov).powi(2);
                assert!(
                    (lo..=hi).contains(&ratio),
                    "{fidelity:?} update {j} (t = {} s) axis {a} {what}: s²/σ² = {ratio:.4} outside [{lo:.4}, {hi:.4}]",
                    u.t_s
                );
            }
        }
    }
    let n = runs as f64;
    let alpha = 0.01 / (2.0 * k as f64);
    let (nlo, nhi) = (
        chi_square_quantile(0.5 * alpha, 6.0 * n) / n,
        chi_square_quantile(1.0 - 0.5 * alpha, 6.0 * n) / n,
    );
    for (j, u) in r.updates.iter().enumerate() {
        assert!(
            (nlo..=nhi).contains(&u.nees_pre),
            "update {j}: NEES pre {:.4} outside [{nlo:.4}, {nhi:.4}]",
            u.nees_pre
        );
        assert!(
            (nlo..=nhi).contains(&u.nees_post),
            "update {j}: NEES post {:.4} outside [{nlo:.4}, {nhi:.4}]",
            u.nees_post
        );
    }
    let [a, b] = r.nees_interval_95;
    assert!(
        (a..=b).contains(&r.mean_nees),
        "mean NEES {} outside [{a}, {b}]",
        r.mean_nees
    );
    eprintln!(
        "{fidelity:?}: {k} updates, mean NEES {:.4} in [{a:.4}, {b:.4}], per-update inside 95 %: {:.1} % pre, {:.1} % post, max |s²/σ² − 1| = {:.3}",
        r.mean_nees,
        100.0 * r.fraction_pre_nees_inside_95,
        100.0 * r.fraction_post_nees_inside_95,
        r.max_variance_ratio_deviation
    );
    assert!(r.all_variance_ratios_within_bounds);
}

#[test]
fn corrected_mode_agrees_with_2000_runs() {
    check(Fidelity::Corrected, 20_260_101);
}

#[test]
fn seed1974_mode_is_self_consistent_over_2000_runs() {
    check(Fidelity::Seed1974, 7);
}

#[test]
fn same_seed_same_result_and_limits_are_errors() {
    let (s, schedule) = baseline(Fidelity::Corrected);
    let a = pads_core::analysis::montecarlo(&s, &schedule, &MonteCarloConfig { runs: 10, seed: 3 })
        .unwrap();
    let b = pads_core::analysis::montecarlo(&s, &schedule, &MonteCarloConfig { runs: 10, seed: 3 })
        .unwrap();
    assert_eq!(a, b);
    let c = pads_core::analysis::montecarlo(&s, &schedule, &MonteCarloConfig { runs: 10, seed: 4 })
        .unwrap();
    assert_ne!(
        a.updates[5].sample_post_rms_arcsec,
        c.updates[5].sample_post_rms_arcsec
    );
    let e = pads_core::analysis::montecarlo(&s, &schedule, &MonteCarloConfig { runs: 1, seed: 3 })
        .unwrap_err();
    assert!(e.to_string().contains("montecarlo.runs"), "{e}");
    let e = pads_core::analysis::montecarlo(
        &s,
        &schedule,
        &MonteCarloConfig {
            runs: 100_001,
            seed: 3,
        },
    )
    .err();
    assert!(e.is_some_and(|e| e.to_string().contains("montecarlo.runs")));
    // runs × updates beyond the bound: 10 days of 104 sightings × 100 000 runs.
    let mut long = s.clone();
    long.filter.duration_s = 864_000.0;
    let e = pads_core::analysis::montecarlo(
        &long,
        &schedule,
        &MonteCarloConfig {
            runs: 100_000,
            seed: 3,
        },
    )
    .err();
    assert!(e.is_some_and(|e| e.to_string().contains("runs × updates")));
}

/// The progress callback sees 0 and then every run; returning false stops after that run.
#[test]
fn progress_is_reported_per_run_and_cancels() {
    let (s, schedule) = baseline(Fidelity::Corrected);
    let c = s.covariance_config();
    let config = MonteCarloConfig { runs: 4, seed: 1 };
    let mut seen = Vec::new();
    let r = pads_core::montecarlo::run_with_progress(&c, &schedule, &config, |d, n| {
        seen.push((d, n));
        true
    })
    .unwrap();
    assert_eq!(seen, [(0, 4), (1, 4), (2, 4), (3, 4), (4, 4)]);
    assert_eq!(
        r,
        pads_core::montecarlo::run(&c, &schedule, &config).unwrap()
    );
    let mut calls = 0;
    let cancelled = pads_core::montecarlo::run_with_progress(&c, &schedule, &config, |d, _| {
        calls += 1;
        d < 2
    });
    assert_eq!(cancelled, Err(pads_core::PadsError::Cancelled));
    assert_eq!(calls, 3);
}
