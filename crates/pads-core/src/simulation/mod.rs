//! Proof by simulation: a nonlinear truth and a real attitude estimator, compared with the
//! covariance analysis.
//!
//! The Monte-Carlo of [`crate::montecarlo`] draws its truth from the covariance's own Φ and Q,
//! so it cannot catch an error in that model. Here the truth is independent of it
//! ([`truth`]): the attitude quaternion integrated from the body rate on the real circular
//! orbit (plus calibration manoeuvres), gyro samples at a chosen rate with the scenario's
//! noises (and scale factors and misalignments with a calibration section), and tracker
//! measurements of the actual catalog star through each tracker kind's geometry (single gimbal
//! and its passes, two-axis gimbal, fixed heads; the encoder simulator's readout error when a
//! tracker encoder is chosen). A multiplicative EKF ([`ekf`]) estimates attitude and bias (and
//! the calibration states) from those samples and measurements — what would fly.
//!
//! Per run the estimation error (roll, pitch, yaw, bias) is recorded before and after every
//! update with the EKF's own σ; over N seeded runs it is compared with the covariance
//! analysis ([`reference::CovarianceReference`]):
//!
//! - NEES = eᵀP⁻¹e of the attitude-and-bias error e with the covariance analysis' P at that
//!   update (6 degrees of freedom), averaged over the runs: N·NEES̄ ~ χ²(6N) at each sample
//!   when the covariance is right. `nees_bounds_95` is that 95 % interval; `mean_nees` (the
//!   average over the samples of the performance window) is tested against it — conservative,
//!   as averaging correlated samples only narrows the spread.
//! - The RMS error per axis over runs and window samples against the RMS of the covariance σ
//!   over the same samples, and their ratio, with the 95 % interval of one sample's
//!   √(χ²(N)/N) (conservative likewise).
//!
//! Deterministic by seed (xoshiro256++, one jump-ahead stream per run), no threads, bounded
//! ([`MAX_TOTAL_GYRO_SAMPLES`], [`MAX_UPDATES`]), with a progress callback per run that can
//! cancel.

pub mod ekf;
pub mod quat;
pub mod reference;
pub mod timeline;
pub mod truth;

use self::ekf::{Ekf, EkfModel, IDX_MIS0, IDX_SF0, IDX_TRK0};
use self::quat::Quat;
use self::reference::CovarianceReference;
use self::timeline::{Target, Timeline};
use self::truth::{Truth, TruthModel, arcsec, rotation_vector};
use crate::covariance::FilterConfig;
use crate::covariance::dynamics::{IDX_BIAS, IDX_THETA, Vec6};
use crate::error::{PadsError, ScenarioError};
use crate::montecarlo::chi_square_quantile;
use crate::rules::{FieldRule, json_number};
use nalgebra::{SMatrix, Vector3};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// `simulate.runs`.
pub const RUNS: FieldRule = FieldRule::range(
    "simulate.runs",
    "",
    1.0,
    10_000.0,
    "20",
    "number of simulated runs (truth + EKF); runs × gyro samples per run ≤ 200 000 000",
)
.whole();
/// `simulate.seed`.
pub const SEED: FieldRule = FieldRule::range(
    "simulate.seed",
    "",
    0.0,
    9_007_199_254_740_991.0,
    "1",
    "seed of the random streams (same seed, same result)",
)
.whole();
/// `simulate.gyro_rate_hz`.
pub const GYRO_RATE: FieldRule = FieldRule::range(
    "simulate.gyro_rate_hz",
    "Hz",
    0.01,
    200.0,
    "10",
    "gyro sample rate of the simulation",
);

/// The rules of the simulation settings.
pub const RULES: &[&FieldRule] = &[&RUNS, &SEED, &GYRO_RATE];

/// Largest runs × gyro samples per run (about a minute natively).
pub const MAX_TOTAL_GYRO_SAMPLES: f64 = 2e8;
/// Largest number of updates of one run (memory: two 6×6 factors per update).
pub const MAX_UPDATES: usize = 50_000;
/// Default gyro sample rate, Hz.
pub const DEFAULT_GYRO_RATE_HZ: f64 = 10.0;

/// Settings of a simulation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SimulationConfig {
    /// Number of runs.
    pub runs: usize,
    /// Seed.
    pub seed: u64,
    /// Gyro sample rate, Hz.
    pub gyro_rate_hz: f64,
}

impl Default for SimulationConfig {
    fn default() -> Self {
        Self {
            runs: 20,
            seed: 1,
            gyro_rate_hz: DEFAULT_GYRO_RATE_HZ,
        }
    }
}

/// Everything a simulation needs (plain inputs; see `analysis::simulation` for a scenario's).
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationInputs {
    /// The truth's constant parameters.
    pub truth: TruthModel,
    /// The filter's model.
    pub ekf: EkfModel,
    /// Initial uncertainty, run length and performance window.
    pub filter: FilterConfig,
    /// The measurement events.
    pub timeline: Timeline,
}

/// The error history of one run, sampled just before and just after every update.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ErrorHistory {
    /// Sample times, s (each update time twice: before, then after the update).
    pub t_s: Vec<f64>,
    /// Whether the sample is after the update.
    pub post_update: Vec<bool>,
    /// Attitude estimation error (true − estimated, body frame: roll, pitch, yaw), arcsec.
    pub error_arcsec: Vec<[f64; 3]>,
    /// Gyro-bias estimation error, °/h.
    pub bias_error_deg_per_h: Vec<[f64; 3]>,
    /// The EKF's own 1σ attitude, arcsec.
    pub ekf_sigma_arcsec: Vec<[f64; 3]>,
    /// The EKF's own 1σ bias, °/h.
    pub ekf_bias_sigma_deg_per_h: Vec<[f64; 3]>,
    /// The covariance analysis' 1σ attitude at the sample, arcsec.
    pub covariance_sigma_arcsec: Vec<[f64; 3]>,
}

/// Result of a simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SimulationResult {
    /// Number of runs.
    pub runs: usize,
    /// Seed.
    pub seed: u64,
    /// Gyro sample rate, Hz.
    pub gyro_rate_hz: f64,
    /// Gyro samples (propagation steps) per run.
    pub gyro_samples_per_run: usize,
    /// Updates per run.
    pub updates_per_run: usize,
    /// Error states of the EKF (6, or 18 with calibration).
    pub ekf_states: usize,
    /// Start and end of the window the statistics cover, s.
    pub window_s: [f64; 2],
    /// Samples (before and after updates) in the window, per run.
    pub window_samples: usize,
    /// Degrees of freedom of the NEES (attitude and bias: 6).
    pub nees_dof: usize,
    /// Mean over the window samples of the run-averaged NEES against the covariance analysis.
    pub mean_nees: f64,
    /// 95 % interval of the run-averaged NEES at one sample, χ²(6N)/N.
    pub nees_bounds_95: [f64; 2],
    /// Fraction of window samples whose run-averaged NEES lies in `nees_bounds_95`.
    pub fraction_nees_inside_95: f64,
    /// Mean NEES against the EKF's own covariance (the filter's self-consistency).
    pub mean_ekf_nees: f64,
    /// RMS attitude error per axis over runs and window samples, arcsec.
    pub error_rms_arcsec: [f64; 3],
    /// RMS of the covariance analysis' σ over the window samples, arcsec.
    pub covariance_sigma_arcsec: [f64; 3],
    /// RMS of the EKF's σ over runs and window samples, arcsec.
    pub ekf_sigma_arcsec: [f64; 3],
    /// `error_rms_arcsec` / `covariance_sigma_arcsec`.
    pub ratio: [f64; 3],
    /// 95 % interval of the ratio at one sample, √(χ²(N)/N).
    pub ratio_bounds_95: [f64; 2],
    /// RMS bias error per axis, °/h.
    pub bias_error_rms_deg_per_h: [f64; 3],
    /// RMS of the covariance analysis' bias σ, °/h.
    pub covariance_bias_sigma_deg_per_h: [f64; 3],
    /// Scalar measurements the EKF's innovation gate rejected, all runs together.
    pub rejected_measurements: usize,
    /// The first run's error history.
    pub first_run: ErrorHistory,
    /// Remarks.
    pub notes: Vec<String>,
}

/// Lower-triangular Cholesky factor of a 6×6 covariance given by `p(i, j)`, packed by rows
/// (`None` if not positive definite).
fn packed_cholesky(p: impl Fn(usize, usize) -> f64) -> Option<[f64; 21]> {
    let mut l = [0.0; 21];
    let at = |i: usize, j: usize| i * (i + 1) / 2 + j;
    for i in 0..6 {
        for j in 0..=i {
            let mut v = p(i, j);
            for k in 0..j {
                v -= l[at(i, k)] * l[at(j, k)];
            }
            if i == j {
                if v.is_nan() || v <= 0.0 {
                    return None;
                }
                l[at(i, i)] = v.sqrt();
            } else {
                l[at(i, j)] = v / l[at(j, j)];
            }
        }
    }
    Some(l)
}

/// eᵀ(LLᵀ)⁻¹e = |L⁻¹e|².
fn nees_packed(l: &[f64; 21], e: &Vec6) -> f64 {
    let mut y = [0.0; 6];
    let mut k = 0;
    let mut s2 = 0.0;
    for i in 0..6 {
        let mut v = e[i];
        for yj in y.iter().take(i) {
            v -= l[k] * yj;
            k += 1;
        }
        v /= l[k];
        k += 1;
        y[i] = v;
        s2 += v * v;
    }
    s2
}

/// Sums over the runs.
struct Sums {
    nees: Vec<f64>,
    ekf_nees: f64,
    ekf_nees_count: usize,
    err2: [f64; 3],
    bias_err2: [f64; 3],
    ekf_var: [f64; 3],
}

/// The error state (6) of the EKF against the truth.
fn error6(truth: &Truth, q: &Quat, bias: &Vector3<f64>) -> Vec6 {
    let e = rotation_vector(&(q.to_unit().inverse() * truth.q.to_unit())).map(arcsec);
    let db = Vector3::from(truth.bias_arcsec_s) - bias;
    Vec6::new(e.x, db.x, e.y, db.y, e.z, db.z)
}

/// Checks the settings and the size of the work.
fn check(inputs: &SimulationInputs, config: &SimulationConfig) -> Result<usize, PadsError> {
    RUNS.check(config.runs as f64)?;
    SEED.check(config.seed as f64)?;
    GYRO_RATE.check(config.gyro_rate_hz)?;
    let updates = inputs.timeline.events.len();
    if updates > MAX_UPDATES {
        return Err(ScenarioError::new(
            "filter.duration_s",
            json_number(inputs.filter.duration_s),
            format!("a simulated run of at most {MAX_UPDATES} updates"),
            format!("{updates} updates: too many"),
        )
        .into());
    }
    let per_run = (inputs.filter.duration_s * config.gyro_rate_hz).ceil()
        + updates as f64
        + 2.0 * inputs.truth.maneuvers.len() as f64;
    if per_run * config.runs as f64 > MAX_TOTAL_GYRO_SAMPLES {
        return Err(ScenarioError::new(
            "simulate.runs",
            config.runs.to_string(),
            format!(
                "runs × gyro samples per run ≤ {MAX_TOTAL_GYRO_SAMPLES:e} (this run: {per_run} samples at {} Hz over {} s)",
                json_number(config.gyro_rate_hz),
                json_number(inputs.filter.duration_s)
            ),
            "simulation too large",
        )
        .into());
    }
    for (head, e) in inputs
        .timeline
        .events
        .iter()
        .filter_map(|e| match e.target {
            Target::Head { index } => Some((index, e)),
            Target::Star { .. } => None,
        })
    {
        if head >= inputs.ekf.heads.len() {
            return Err(ScenarioError::new(
                "sightings.head",
                head.to_string(),
                format!("0 ≤ x < {} (tracker.heads)", inputs.ekf.heads.len()),
                format!("no such head (event at {} s)", json_number(e.t_s)),
            )
            .into());
        }
    }
    Ok(updates)
}

/// Runs `config.runs` simulations of `inputs` and compares them with `reference` (the
/// covariance analysis of the same timeline). `progress(done, total)` is called before the
/// first run and after each; returning false cancels ([`PadsError::Cancelled`]).
pub fn run(
    inputs: &SimulationInputs,
    reference: &CovarianceReference,
    config: &SimulationConfig,
    mut progress: impl FnMut(usize, usize) -> bool,
) -> Result<SimulationResult, PadsError> {
    let updates = check(inputs, config)?;
    if reference.t_s.len() != updates
        || reference
            .t_s
            .iter()
            .zip(&inputs.timeline.events)
            .any(|(a, e)| (a - e.t_s).abs() > 1e-6 * a.abs().max(1.0))
    {
        return Err(ScenarioError::new(
            "simulate",
            format!("{} reference updates", reference.t_s.len()),
            format!("the {updates} updates of the simulated timeline, at the same times"),
            "the covariance run does not match the simulated measurements",
        )
        .into());
    }
    if inputs.truth.calibration.is_some() {
        run_n::<18>(inputs, reference, config, &mut progress)
    } else {
        run_n::<6>(inputs, reference, config, &mut progress)
    }
}

/// The initial covariance of the N-state filter.
fn initial_p<const N: usize>(inputs: &SimulationInputs) -> SMatrix<f64, N, N> {
    let f = &inputs.filter;
    let mut p = SMatrix::<f64, N, N>::zeros();
    for i in 0..3 {
        p[(IDX_THETA[i], IDX_THETA[i])] = f.initial_attitude_sigma_arcsec[i].powi(2);
        p[(IDX_BIAS[i], IDX_BIAS[i])] = f.initial_bias_sigma_deg_per_h.powi(2);
    }
    if let (18, Some(c)) = (N, &inputs.truth.calibration) {
        for i in 0..3 {
            p[(IDX_SF0 + i, IDX_SF0 + i)] = c.scale_factor_sigma_ppm.powi(2);
            p[(IDX_TRK0 + i, IDX_TRK0 + i)] = c.tracker_sigma_arcsec.powi(2);
        }
        for n in 0..6 {
            p[(IDX_MIS0 + n, IDX_MIS0 + n)] = c.misalignment_sigma_arcsec.powi(2);
        }
    }
    p
}

fn run_n<const N: usize>(
    inputs: &SimulationInputs,
    reference: &CovarianceReference,
    config: &SimulationConfig,
    progress: &mut impl FnMut(usize, usize) -> bool,
) -> Result<SimulationResult, PadsError> {
    let events = &inputs.timeline.events;
    let k = events.len();
    let (w0, w1) = (inputs.filter.settle_s, inputs.filter.duration_s);
    let factors: Vec<Option<[f64; 21]>> = (0..2 * k)
        .map(|s| {
            let p = if s % 2 == 0 {
                &reference.pre[s / 2]
            } else {
                &reference.post[s / 2]
            };
            packed_cholesky(|i, j| p[(i, j)])
        })
        .collect();
    let in_window = |j: usize| events[j].t_s >= w0 && events[j].t_s <= w1;
    let window_samples = 2 * (0..k).filter(|&j| in_window(j)).count();
    let mut sums = Sums {
        nees: vec![0.0; 2 * k],
        ekf_nees: 0.0,
        ekf_nees_count: 0,
        err2: [0.0; 3],
        bias_err2: [0.0; 3],
        ekf_var: [0.0; 3],
    };
    let mut first = ErrorHistory::default();
    let mut gyro_samples = 0usize;
    let mut rejected = 0usize;
    let p0 = initial_p::<N>(inputs);
    let h = 1.0 / config.gyro_rate_hz;
    let mut boundaries: Vec<f64> = inputs
        .truth
        .maneuvers
        .iter()
        .flat_map(|m| [m.start_s, m.end_s])
        .collect();
    boundaries.sort_by(f64::total_cmp);
    let mut base = Xoshiro256PlusPlus::seed_from_u64(config.seed);
    if !progress(0, config.runs) {
        return Err(PadsError::Cancelled);
    }
    for run in 0..config.runs {
        let mut rng = base.clone();
        base.jump();
        let mut truth = inputs
            .truth
            .start(inputs.filter.initial_bias_sigma_deg_per_h, &mut rng);
        let e0 = Vector3::from_fn(|i, _| {
            truth::normal(&mut rng) * inputs.filter.initial_attitude_sigma_arcsec[i]
        });
        let q0 = truth.q.to_unit() * truth::rotation_arcsec(&-e0);
        let mut ekf = Ekf::<N>::new(&inputs.ekf, q0, p0);
        let mut t = 0.0f64;
        let mut grid = 1usize;
        let mut ev = 0usize;
        let mut nb = 0usize;
        let mut samples = 0usize;
        let record = |j: usize,
                      post: bool,
                      truth: &Truth,
                      ekf: &Ekf<N>,
                      sums: &mut Sums,
                      first: &mut ErrorHistory| {
            let e = error6(truth, &ekf.q, &ekf.bias);
            let s = 2 * j + usize::from(post);
            let pe = &ekf.p.data.0;
            let ekf_sigma = [0, 2, 4].map(|i| pe[i][i].max(0.0).sqrt());
            if in_window(j) {
                if let Some(l) = &factors[s] {
                    sums.nees[s] += nees_packed(l, &e);
                }
                if let Some(l) = packed_cholesky(|a, b| pe[a][b]) {
                    sums.ekf_nees += nees_packed(&l, &e);
                    sums.ekf_nees_count += 1;
                }
                for a in 0..3 {
                    sums.err2[a] += e[IDX_THETA[a]].powi(2);
                    sums.bias_err2[a] += e[IDX_BIAS[a]].powi(2);
                    sums.ekf_var[a] += ekf_sigma[a].powi(2);
                }
            }
            if run == 0 {
                let r = if post {
                    &reference.post[j]
                } else {
                    &reference.pre[j]
                };
                first.t_s.push(events[j].t_s);
                first.post_update.push(post);
                first.error_arcsec.push([0, 2, 4].map(|i| e[i]));
                first.bias_error_deg_per_h.push([1, 3, 5].map(|i| e[i]));
                first.ekf_sigma_arcsec.push(ekf_sigma);
                first
                    .ekf_bias_sigma_deg_per_h
                    .push([1, 3, 5].map(|i| pe[i][i].max(0.0).sqrt()));
                first
                    .covariance_sigma_arcsec
                    .push(CovarianceReference::attitude_sigma(r));
            }
        };
        loop {
            while ev < k && events[ev].t_s <= t {
                ekf.flush();
                record(ev, false, &truth, &ekf, &mut sums, &mut first);
                match events[ev].target {
                    Target::Star { direction, .. } => {
                        // With apparent places the tracker sees the star moved by the orbital
                        // velocity; the estimator applies the same correction to the catalog
                        // direction from the navigation velocity.
                        let s = inputs
                            .truth
                            .apparent_direction(&Vector3::from(direction), events[ev].t_s);
                        let (eps, gamma) = truth.measure_star(&inputs.truth.tracker, &s, &mut rng);
                        ekf.update_star(&inputs.ekf, &s, eps, gamma);
                    }
                    Target::Head { index } => {
                        let head = &inputs.ekf.heads[index];
                        let mut m = truth.measure_head(head, &mut rng);
                        if inputs.truth.orbital_aberration {
                            // The head's solution against the catalog is turned by −ω (its
                            // field turned by ω = b × β); the estimator turns it back with ω
                            // from the output's own boresight (equal to 1e-10 rad).
                            let t_s = events[ev].t_s;
                            let turn = |m: &nalgebra::UnitQuaternion<f64>, sign: f64| {
                                let w = inputs.truth.field_rotation(&(m * Vector3::z()), t_s);
                                nalgebra::UnitQuaternion::from_scaled_axis(w * sign) * m
                            };
                            m = turn(&m, -1.0);
                            m = turn(&m, 1.0);
                        }
                        ekf.update_head(&inputs.ekf, head, &m);
                    }
                }
                record(ev, true, &truth, &ekf, &mut sums, &mut first);
                ev += 1;
            }
            if t >= w1 {
                break;
            }
            while nb < boundaries.len() && boundaries[nb] <= t {
                nb += 1;
            }
            let mut next = (grid as f64 * h).min(w1);
            if ev < k {
                next = next.min(events[ev].t_s);
            }
            if nb < boundaries.len() {
                next = next.min(boundaries[nb]);
            }
            let dtheta = truth.step(&inputs.truth, t, next, &mut rng);
            ekf.propagate(&dtheta, next - t);
            samples += 1;
            if next >= grid as f64 * h {
                grid += 1;
            }
            t = next;
        }
        gyro_samples = samples;
        rejected += ekf.rejected;
        if !progress(run + 1, config.runs) {
            return Err(PadsError::Cancelled);
        }
    }
    let n = config.runs as f64;
    let dof = 6.0;
    let nees_bounds = [
        chi_square_quantile(0.025, dof * n) / n,
        chi_square_quantile(0.975, dof * n) / n,
    ];
    let ratio_bounds = [
        (chi_square_quantile(0.025, n) / n).sqrt(),
        (chi_square_quantile(0.975, n) / n).sqrt(),
    ];
    let mut nees_sum = 0.0;
    let mut inside = 0usize;
    let mut cov_var = [0.0; 3];
    let mut cov_bias_var = [0.0; 3];
    for s in 0..2 * k {
        if !in_window(s / 2) {
            continue;
        }
        let v = sums.nees[s] / n;
        nees_sum += v;
        inside += usize::from((nees_bounds[0]..=nees_bounds[1]).contains(&v));
        let p = if s % 2 == 0 {
            &reference.pre[s / 2]
        } else {
            &reference.post[s / 2]
        };
        for a in 0..3 {
            cov_var[a] += p[(IDX_THETA[a], IDX_THETA[a])];
            cov_bias_var[a] += p[(IDX_BIAS[a], IDX_BIAS[a])];
        }
    }
    let ws = window_samples.max(1) as f64;
    let total = ws * n;
    let error_rms = sums.err2.map(|x| (x / total).sqrt());
    let cov_sigma = cov_var.map(|x| (x / ws).sqrt());
    let mut notes = vec![format!(
        "truth: attitude integrated from the body rate on the circular orbit, gyro samples at \
         {} Hz, tracker measurements of the catalog stars; estimator: multiplicative EKF ({N} \
         error states); statistics over the {} samples (before and after each update) from {} s \
         to {} s",
        json_number(config.gyro_rate_hz),
        window_samples,
        json_number(w0),
        json_number(w1)
    )];
    if inputs.timeline.unmatched_sightings > 0 {
        notes.push(format!(
            "{} sightings matched no catalog star and were measured on their scheduled line of sight",
            inputs.timeline.unmatched_sightings
        ));
    }
    if inputs.timeline.skipped_inside_maneuvers > 0 {
        notes.push(format!(
            "{} sightings inside manoeuvres were not measured",
            inputs.timeline.skipped_inside_maneuvers
        ));
    }
    if rejected > 0 {
        notes.push(format!(
            "{rejected} scalar measurements beyond the {}σ innovation gate were rejected (an \
             encoder reading within its noise of electrical phase zero wraps by whole cycles)",
            ekf::INNOVATION_GATE_SIGMA
        ));
    }
    if inputs.truth.gyro.angle_noise_variance_arcsec2() > 0.0 {
        notes.push(
            "the gyro's angle noise and quantisation are simulated on its output angle; the \
             estimation error includes them, the covariance σ (like the filter) treats them as \
             measurement noise"
                .into(),
        );
    }
    Ok(SimulationResult {
        runs: config.runs,
        seed: config.seed,
        gyro_rate_hz: config.gyro_rate_hz,
        gyro_samples_per_run: gyro_samples,
        updates_per_run: k,
        ekf_states: N,
        window_s: [w0, w1],
        window_samples,
        nees_dof: 6,
        mean_nees: nees_sum / ws,
        nees_bounds_95: nees_bounds,
        fraction_nees_inside_95: inside as f64 / ws,
        mean_ekf_nees: sums.ekf_nees / sums.ekf_nees_count.max(1) as f64,
        error_rms_arcsec: error_rms,
        covariance_sigma_arcsec: cov_sigma,
        ekf_sigma_arcsec: sums.ekf_var.map(|x| (x / total).sqrt()),
        ratio: std::array::from_fn(|a| error_rms[a] / cov_sigma[a]),
        ratio_bounds_95: ratio_bounds,
        bias_error_rms_deg_per_h: sums.bias_err2.map(|x| (x / total).sqrt()),
        covariance_bias_sigma_deg_per_h: cov_bias_var.map(|x| (x / ws).sqrt()),
        rejected_measurements: rejected,
        first_run: first,
        notes,
    })
}
