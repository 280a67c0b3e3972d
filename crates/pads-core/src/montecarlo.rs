//! Monte-Carlo validation of the covariance analysis (spec §7).
//!
//! A truth simulation drives the same filter N times: the true error state (attitude, arcsec;
//! bias, arcsec/s) starts from N(0, P₀) and moves over each interval by x ← Φx + w with the
//! gyro noise w ~ N(0, Q) sampled exactly for the whole interval (Cholesky factor of Q, cached
//! per distinct interval), so the cost grows with the number of sightings, not with a gyro
//! sample rate. At each sighting the tracker measures z = Hx + n (n ~ N(0, R)); the filter's
//! estimate x̂, propagated with Φ, takes the covariance run's gains (deterministic: computed once
//! and replayed). The estimation error e = x − x̂ is compared with the covariance:
//!
//! - per update and axis, the sample mean square of e against P: N·s²/σ² ~ χ²(N) exactly for
//!   this linear Gaussian system; bounds at a family-wise level of 1 % (Bonferroni over every
//!   update and axis) are reported with the result;
//! - the normalised estimation error squared, NEES = eᵀP⁻¹e, averaged over the runs: N·NEES̄ ~
//!   χ²(6N) at each update; its 95 % interval, and the fraction of updates inside it.
//!
//! Both fidelities are supported: the truth then follows the mode's own Φ, Q and measurement
//! rows (the 1974 mode checks its arithmetic for self-consistency, not its physics). Seeded
//! (xoshiro256++, one jump-ahead stream per run), reproducible, no OS entropy.
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

use crate::covariance::dynamics::{Mat6, Vec6};
use crate::covariance::engine::UpdateGains;
use crate::covariance::{self, CovarianceConfig, RunOptions, Schedule};
use crate::error::{PadsError, ScenarioError};
use crate::fidelity::Fidelity;
use crate::rules::{FieldRule, json_number};
use rand::{Rng, SeedableRng};
use rand_distr::StandardNormal;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// `montecarlo.runs`.
pub const RUNS: FieldRule = FieldRule::range(
    "montecarlo.runs",
    "",
    2.0,
    100_000.0,
    "1000",
    "number of Monte-Carlo runs; runs × updates ≤ 20 000 000",
)
.whole();
/// `montecarlo.seed`.
pub const SEED: FieldRule = FieldRule::range(
    "montecarlo.seed",
    "",
    0.0,
    9_007_199_254_740_991.0,
    "1",
    "seed of the random streams (same seed, same result)",
)
.whole();

/// The rules of the Monte-Carlo settings.
pub const RULES: &[&FieldRule] = &[&RUNS, &SEED];

/// Largest runs × updates of one Monte-Carlo (a few seconds natively).
pub const MAX_STEPS: usize = 20_000_000;
/// Largest number of updates of one Monte-Carlo run (memory: two inverse covariances each).
pub const MAX_UPDATES: usize = 50_000;

/// Monte-Carlo settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MonteCarloConfig {
    /// Number of runs.
    pub runs: usize,
    /// Seed.
    pub seed: u64,
}

impl Default for MonteCarloConfig {
    fn default() -> Self {
        Self {
            runs: 1000,
            seed: 1,
        }
    }
}

/// Statistics at one update.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct McUpdate {
    /// Time, s.
    pub t_s: f64,
    /// Covariance σ before the update (roll, pitch, yaw), arcsec.
    pub covariance_pre_sigma_arcsec: [f64; 3],
    /// Sample RMS error before the update, arcsec.
    pub sample_pre_rms_arcsec: [f64; 3],
    /// Covariance σ after the update, arcsec.
    pub covariance_post_sigma_arcsec: [f64; 3],
    /// Sample RMS error after the update, arcsec.
    pub sample_post_rms_arcsec: [f64; 3],
    /// Covariance bias σ after the update, °/h.
    pub covariance_post_bias_sigma_deg_per_h: [f64; 3],
    /// Sample RMS bias error after the update, °/h.
    pub sample_post_bias_rms_deg_per_h: [f64; 3],
    /// Average NEES over the runs before the update (expected 6).
    pub nees_pre: f64,
    /// Average NEES over the runs after the update (expected 6).
    pub nees_post: f64,
}

/// Result of a Monte-Carlo.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MonteCarloResult {
    /// The arithmetic of the filter and truth.
    pub fidelity: Fidelity,
    /// Number of runs.
    pub runs: usize,
    /// Seed.
    pub seed: u64,
    /// One entry per update.
    pub updates: Vec<McUpdate>,
    /// Degrees of freedom of the NEES (the state dimension).
    pub nees_dof: usize,
    /// 95 % interval of the run-averaged NEES at one update.
    pub nees_interval_95: [f64; 2],
    /// Fraction of updates whose pre-update average NEES is inside the 95 % interval.
    pub fraction_pre_nees_inside_95: f64,
    /// Fraction of updates whose post-update average NEES is inside the 95 % interval.
    pub fraction_post_nees_inside_95: f64,
    /// Average NEES over all runs and updates (pre and post).
    pub mean_nees: f64,
    /// Bounds of s²/σ² (sample over covariance variance) at a family-wise level of 1 % over
    /// every update, axis and pre/post (Bonferroni).
    pub variance_ratio_bounds_99_family: [f64; 2],
    /// Whether every update's s²/σ² of every attitude axis lies within those bounds.
    pub all_variance_ratios_within_bounds: bool,
    /// Largest |s²/σ² − 1| over updates and attitude axes.
    pub max_variance_ratio_deviation: f64,
    /// Remarks.
    pub notes: Vec<String>,
}

/// The standard normal quantile Φ⁻¹(p), 0 < p < 1 (P. J. Acklam's rational approximation:
/// relative error below 1.2e-9 — ample for confidence bounds).
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    let p_low = 0.02425;
    if p < p_low {
        let q = (-2.0 * p.ln()).sqrt();
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    } else if p <= 1.0 - p_low {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    } else {
        let q = (-2.0 * (1.0 - p).ln()).sqrt();
        -(((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    }
}

/// The chi-square quantile χ²_p(k) by the Wilson–Hilferty transformation (relative error
/// below 1e-3 for k ≥ 30, below 1e-5 for k ≥ 1000 in the central 99.99 %).
pub fn chi_square_quantile(p: f64, k: f64) -> f64 {
    let z = normal_quantile(p);
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z * a.sqrt()).powi(3)
}

/// Cholesky factor L (P = LLᵀ) of a symmetric positive semi-definite matrix, with pivots that
/// rounding made slightly negative set to zero; `None` if a pivot is negative beyond rounding.
fn psd_cholesky(q: &Mat6) -> Option<Mat6> {
    let mut l = Mat6::zeros();
    let scale = (0..6).map(|i| q[(i, i)].abs()).fold(0.0, f64::max);
    for j in 0..6 {
        let mut d = q[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * l[(j, k)];
        }
        if d < -1e-9 * scale.max(q[(j, j)].abs()) - 1e-300 {
            return None;
        }
        let dj = d.max(0.0).sqrt();
        l[(j, j)] = dj;
        for i in j + 1..6 {
            let mut s = q[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = if dj > 0.0 { s / dj } else { 0.0 };
        }
    }
    Some(l)
}

fn normal6(rng: &mut Xoshiro256PlusPlus) -> Vec6 {
    Vec6::from_fn(|_, _| rng.sample::<f64, _>(StandardNormal))
}

const THETA: [usize; 3] = [0, 2, 4];

/// Runs the Monte-Carlo of the covariance run `covariance` over `schedule`.
pub fn run(
    covariance: &CovarianceConfig,
    schedule: &Schedule,
    config: &MonteCarloConfig,
) -> Result<MonteCarloResult, PadsError> {
    run_with_progress(covariance, schedule, config, |_, _| true)
}

/// [`run`] with `progress(done, total)` called before the first run and after each; returning
/// false cancels ([`PadsError::Cancelled`]).
pub fn run_with_progress(
    covariance: &CovarianceConfig,
    schedule: &Schedule,
    config: &MonteCarloConfig,
    mut progress: impl FnMut(usize, usize) -> bool,
) -> Result<MonteCarloResult, PadsError> {
    RUNS.check(config.runs as f64)?;
    SEED.check(config.seed as f64)?;
    let updates = schedule.updates_until(covariance.filter.duration_s);
    if updates > MAX_UPDATES || updates.saturating_mul(config.runs) > MAX_STEPS {
        return Err(ScenarioError::new(
            "montecarlo.runs",
            config.runs.to_string(),
            format!("runs × updates ≤ {MAX_STEPS} and updates ≤ {MAX_UPDATES} (this run: {updates} updates)"),
            "Monte-Carlo too large",
        )
        .into());
    }
    let options = RunOptions {
        dense_points: 0,
        ..RunOptions::default()
    };
    let raw = covariance::engine::run_raw(covariance, schedule, &options, true)?;
    let trace = raw
        .trace
        .ok_or_else(|| ScenarioError::new("montecarlo", "", "", "no trace"))?;
    let factors: Vec<Mat6> = trace
        .intervals
        .iter()
        .map(|iv| {
            psd_cholesky(&iv.q).ok_or_else(|| {
                PadsError::from(ScenarioError::new(
                    "fidelity",
                    json_number(iv.dt_s),
                    "an arithmetic whose Q is positive semi-definite (corrected)",
                    format!(
                        "Q of a {} s interval is not positive semi-definite",
                        json_number(iv.dt_s)
                    ),
                ))
            })
        })
        .collect::<Result<_, _>>()?;
    let p0_factor = psd_cholesky(&trace.p0).unwrap_or_else(Mat6::zeros);
    let inverse = |p: &Mat6| p.cholesky().map(|c| c.inverse());
    let inverses: Vec<(Option<Mat6>, Option<Mat6>)> = trace
        .steps
        .iter()
        .map(|s| (inverse(&s.p_pre), inverse(&s.p_post)))
        .collect();
    let k = trace.steps.len();
    let mut sum_pre = vec![[0.0f64; 3]; k];
    let mut sum_post = vec![[0.0f64; 3]; k];
    let mut sum_bias = vec![[0.0f64; 3]; k];
    let mut nees_pre = vec![0.0f64; k];
    let mut nees_post = vec![0.0f64; k];
    let mut base = Xoshiro256PlusPlus::seed_from_u64(config.seed);
    if !progress(0, config.runs) {
        return Err(PadsError::Cancelled);
    }
    for run in 0..config.runs {
        let mut rng = base.clone();
        base.jump();
        let mut x = p0_factor * normal6(&mut rng);
        let mut xh = Vec6::zeros();
        for (s, step) in trace.steps.iter().enumerate() {
            let iv = &trace.intervals[step.interval];
            if iv.dt_s > 0.0 {
                x = iv.phi * x + factors[step.interval] * normal6(&mut rng);
                xh = iv.phi * xh;
            }
            let e = x - xh;
            for (a, &i) in THETA.iter().enumerate() {
                sum_pre[s][a] += e[i] * e[i];
            }
            if let Some(inv) = &inverses[s].0 {
                nees_pre[s] += (e.transpose() * inv * e)[0];
            }
            match &step.update {
                UpdateGains::Sequential { rows, k } => {
                    for (row, kk) in rows.iter().zip(k) {
                        let h = row.h_theta;
                        let hx = h[0] * x[0] + h[1] * x[2] + h[2] * x[4];
                        let z =
                            hx + row.variance_arcsec2.sqrt() * rng.sample::<f64, _>(StandardNormal);
                        let innovation = z - (h[0] * xh[0] + h[1] * xh[2] + h[2] * xh[4]);
                        for i in 0..6 {
                            xh[i] += kk[i] * innovation;
                        }
                    }
                }
                UpdateGains::Batch {
                    m_theta,
                    r_arcsec2,
                    k,
                } => {
                    let mut innovation = [0.0; 2];
                    for j in 0..2 {
                        let m = m_theta[j];
                        let mx = m[0] * x[0] + m[1] * x[2] + m[2] * x[4];
                        let mxh = m[0] * xh[0] + m[1] * xh[2] + m[2] * xh[4];
                        let z = mx + r_arcsec2[j].sqrt() * rng.sample::<f64, _>(StandardNormal);
                        innovation[j] = z - mxh;
                    }
                    for i in 0..6 {
                        xh[i] += k[0][i] * innovation[0] + k[1][i] * innovation[1];
                    }
                }
            }
            let e = x - xh;
            for (a, &i) in THETA.iter().enumerate() {
                sum_post[s][a] += e[i] * e[i];
                sum_bias[s][a] += e[i + 1] * e[i + 1];
            }
            if let Some(inv) = &inverses[s].1 {
                nees_post[s] += (e.transpose() * inv * e)[0];
            }
        }
        if !progress(run + 1, config.runs) {
            return Err(PadsError::Cancelled);
        }
    }
    let n = config.runs as f64;
    let dof = 6usize;
    let nees_lo = chi_square_quantile(0.025, dof as f64 * n) / n;
    let nees_hi = chi_square_quantile(0.975, dof as f64 * n) / n;
    let comparisons = (6 * k).max(1) as f64;
    let alpha = 0.01 / comparisons;
    let ratio_lo = chi_square_quantile(0.5 * alpha, n) / n;
    let ratio_hi = chi_square_quantile(1.0 - 0.5 * alpha, n) / n;
    let mut all_within = true;
    let mut max_dev = 0.0f64;
    let (mut inside_pre, mut inside_post) = (0usize, 0usize);
    let mut nees_total = 0.0;
    let mut out = Vec::with_capacity(k);
    for (s, step) in trace.steps.iter().enumerate() {
        let cov = |p: &Mat6, i: usize| p[(i, i)].max(0.0).sqrt();
        let cpre = THETA.map(|i| cov(&step.p_pre, i));
        let cpost = THETA.map(|i| cov(&step.p_post, i));
        let cbias = THETA.map(|i| cov(&step.p_post, i + 1));
        let rms = |v: &[f64; 3]| v.map(|x| (x / n).sqrt());
        let (spre, spost, sbias) = (rms(&sum_pre[s]), rms(&sum_post[s]), rms(&sum_bias[s]));
        for a in 0..3 {
            for (sample, covariance) in [(spre[a], cpre[a]), (spost[a], cpost[a])] {
                if covariance > 0.0 {
                    let ratio = (sample / covariance).powi(2);
                    max_dev = max_dev.max((ratio - 1.0).abs());
                    if !(ratio_lo..=ratio_hi).contains(&ratio) {
                        all_within = false;
                    }
                }
            }
        }
        let (np, nq) = (nees_pre[s] / n, nees_post[s] / n);
        inside_pre += usize::from((nees_lo..=nees_hi).contains(&np));
        inside_post += usize::from((nees_lo..=nees_hi).contains(&nq));
        nees_total += np + nq;
        out.push(McUpdate {
            t_s: step.t_s,
            covariance_pre_sigma_arcsec: cpre,
            sample_pre_rms_arcsec: spre,
            covariance_post_sigma_arcsec: cpost,
            sample_post_rms_arcsec: spost,
            covariance_post_bias_sigma_deg_per_h: cbias,
            sample_post_bias_rms_deg_per_h: sbias,
            nees_pre: np,
            nees_post: nq,
        });
    }
    let kf = k.max(1) as f64;
    Ok(MonteCarloResult {
        fidelity: covariance.fidelity,
        runs: config.runs,
        seed: config.seed,
        updates: out,
        nees_dof: dof,
        nees_interval_95: [nees_lo, nees_hi],
        fraction_pre_nees_inside_95: inside_pre as f64 / kf,
        fraction_post_nees_inside_95: inside_post as f64 / kf,
        mean_nees: nees_total / (2.0 * kf),
        variance_ratio_bounds_99_family: [ratio_lo, ratio_hi],
        all_variance_ratios_within_bounds: all_within,
        max_variance_ratio_deviation: max_dev,
        notes: vec![
            "truth: error state from N(0, P₀), gyro noise sampled exactly per interval from \
             N(0, Q), tracker noise N(0, R); the filter replays the covariance run's gains"
                .into(),
        ],
    })
}

#[cfg(test)]
mod tests {
    //! The quantile functions against tabulated values.
    use super::*;

    #[test]
    fn normal_quantiles_match_tables() {
        // Tabulated quantiles; Acklam's bound is 1.2e-9 relative.
        assert!((normal_quantile(0.975) - 1.959_963_984_540_054).abs() < 3e-9);
        assert!((normal_quantile(0.5)).abs() < 1e-15);
        assert!((normal_quantile(1e-6) + 4.753_424_308_822_899).abs() < 1e-8);
        assert!((normal_quantile(0.999) - 3.090_232_306_167_813_5).abs() < 5e-9);
    }

    #[test]
    fn chi_square_quantiles_match_tables() {
        // χ²₀.₉₇₅(100) = 129.561, χ²₀.₀₂₅(100) = 74.222 (standard tables).
        assert!((chi_square_quantile(0.975, 100.0) - 129.561).abs() < 0.05);
        assert!((chi_square_quantile(0.025, 100.0) - 74.222).abs() < 0.05);
        // χ²₀.₉₅(1000) = 1074.679.
        assert!((chi_square_quantile(0.95, 1000.0) - 1074.679).abs() < 0.01);
    }

    #[test]
    fn psd_cholesky_handles_semidefinite_and_rejects_negative() {
        let mut q = Mat6::zeros();
        q[(0, 0)] = 4.0;
        q[(1, 1)] = 1.0;
        q[(0, 1)] = 2.0;
        q[(1, 0)] = 2.0; // rank 1 in the (0, 1) block
        let l = psd_cholesky(&q).unwrap();
        assert!((l * l.transpose() - q).abs().max() < 1e-15);
        q[(2, 2)] = -1.0;
        assert!(psd_cholesky(&q).is_none());
    }
}
