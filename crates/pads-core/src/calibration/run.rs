//! The extended covariance run and its analysis (see the parent module for the model).

use super::config::*;
use super::model::{
    self, ExtendedDynamics, IDX_MISALIGNMENT, IDX_SCALE_FACTOR, IDX_TRACKER, IntervalModel,
    ManeuverSegment, Mat18, N, STATE_NAMES, STATE_UNITS, Vec18,
};
use super::result::*;
use crate::covariance::dynamics::{IDX_BIAS, IDX_THETA};
use crate::covariance::measurement::MeasurementModel;
use crate::covariance::{CovarianceConfig, PerformanceMeasures, Schedule, validate_schedule};
use crate::error::{PadsError, ScenarioError};
use crate::rules::json_number;
use crate::units::SQRT_SECONDS_PER_HOUR;
use std::collections::HashMap;

/// Number of split sources (initial, tracker noise, ARW, RRW, scale factor, misalignment,
/// tracker misalignment).
const SOURCES: usize = 7;

/// The extended dynamics of a covariance configuration and a calibration configuration.
pub fn extended_dynamics(
    covariance: &CovarianceConfig,
    config: &CalibrationConfig,
    coupling_sign: f64,
) -> ExtendedDynamics {
    let per_sqrt_s = |x: f64| x / SQRT_SECONDS_PER_HOUR;
    ExtendedDynamics {
        sigma_v: covariance.gyro.sigma_v_arcsec_per_sqrt_s,
        sigma_u: covariance.gyro.sigma_u_arcsec_per_s3_2,
        orbit_rate_rad_s: covariance.orbit_rate_rad_s,
        coupling_sign,
        scale_factor_walk_ppm_per_sqrt_s: per_sqrt_s(
            config.gyro_scale_factor_stability_ppm_per_sqrt_h,
        ),
        misalignment_walk_arcsec_per_sqrt_s: per_sqrt_s(
            config.gyro_misalignment_stability_arcsec_per_sqrt_h,
        ),
        tracker_walk_arcsec_per_sqrt_s: per_sqrt_s(
            config.tracker_misalignment_stability_arcsec_per_sqrt_h,
        ),
    }
}

/// Prior 1σ of each of the 18 states.
pub fn prior_sigmas(covariance: &CovarianceConfig, config: &CalibrationConfig) -> [f64; N] {
    let mut s = [0.0; N];
    for i in 0..3 {
        s[IDX_THETA[i]] = covariance.filter.initial_attitude_sigma_arcsec[i];
        s[IDX_BIAS[i]] = covariance.filter.initial_bias_sigma_deg_per_h;
        s[IDX_SCALE_FACTOR[i]] = config.gyro_scale_factor_sigma_ppm;
        s[IDX_TRACKER[i]] = config.tracker_misalignment_sigma_arcsec;
    }
    for &k in &IDX_MISALIGNMENT {
        s[k] = config.gyro_misalignment_sigma_arcsec;
    }
    s
}

/// The split source of each state's prior.
fn prior_source(k: usize) -> usize {
    match k {
        0..=5 => 0,
        6..=8 => 4,
        9..=14 => 5,
        _ => 6,
    }
}

/// The manoeuvres as propagation segments.
pub fn maneuver_segments(config: &CalibrationConfig) -> Vec<ManeuverSegment> {
    config
        .maneuvers
        .iter()
        .map(|m| ManeuverSegment {
            start_s: m.start_s,
            end_s: m.end_s,
            axis: m.axis.index(),
            rate_rad_s: m.rate_deg_per_s.to_radians(),
        })
        .collect()
}

/// The analytic null vectors of the constant-rate model (natural units), with their names.
pub fn null_vectors(d: &ExtendedDynamics) -> Vec<(String, Vec18)> {
    let w = d.reference_rate_rad_s()[1];
    let ks = model::ARCSEC_PER_S_PER_PPM_RAD_S;
    let mut out = Vec::new();
    let unit = |pairs: &[(usize, f64)]| {
        let mut v = Vec18::zeros();
        for &(i, x) in pairs {
            v[i] = x;
        }
        v
    };
    out.push((
        "pitch scale factor vs pitch bias (δS₂ = 1, δb₂ = −k_s·w)".to_string(),
        unit(&[(7, 1.0), (3, -ks * w)]),
    ));
    out.push((
        "M12 vs roll bias (δM₁₂ = 1, δb₁ = −w)".into(),
        unit(&[(9, 1.0), (1, -w)]),
    ));
    out.push((
        "M32 vs yaw bias (δM₃₂ = 1, δb₃ = −w)".into(),
        unit(&[(14, 1.0), (5, -w)]),
    ));
    for (k, name) in [
        (6, "roll scale factor (not excited)"),
        (8, "yaw scale factor (not excited)"),
        (10, "M13 (not excited)"),
        (11, "M21 (not excited)"),
        (12, "M23 (not excited)"),
        (13, "M31 (not excited)"),
    ] {
        out.push((name.into(), unit(&[(k, 1.0)])));
    }
    // (δθ = d, φ = −d, δb = −ω×d), ω = (0, w, 0): roll d = e₁ → δb₃ = w; yaw d = e₃ → δb₁ = −w.
    out.push((
        "tracker roll vs roll attitude + yaw bias (δθ₁ = 1, φ₁ = −1, δb₃ = w)".into(),
        unit(&[(0, 1.0), (15, -1.0), (5, w)]),
    ));
    out.push((
        "tracker pitch vs pitch attitude (δθ₂ = 1, φ₂ = −1)".into(),
        unit(&[(2, 1.0), (16, -1.0)]),
    ));
    out.push((
        "tracker yaw vs yaw attitude + roll bias (δθ₃ = 1, φ₃ = −1, δb₁ = −w)".into(),
        unit(&[(4, 1.0), (17, -1.0), (1, -w)]),
    ));
    out
}

/// Everything a run computes before assembly.
#[derive(Debug, Clone)]
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // checked by the integration tests
pub struct RawCalibrationRun {
    /// Covariance at the end of the run.
    pub p_final: Mat18,
    /// Information matrix J (natural units) from t = 0.
    pub information: Mat18,
    /// Performance over the window.
    pub performance: PerformanceMeasures,
    /// Contributions.
    pub contributions: CalibrationContributions,
    /// Post-update samples (every update).
    pub samples: Vec<CalibrationSample>,
    /// Post-update σ per axis at each update and pre-update σ, arcsec (for comparisons).
    pub sigma_records: Vec<([f64; 3], [f64; 3])>,
    /// Updates processed.
    pub updates: usize,
    /// Sightings skipped.
    pub skipped: Vec<SkippedSighting>,
    /// Trace, when asked for.
    pub trace: Option<CalibrationTrace>,
}

/// Window integrals: ∫σ, ∫σ² of the total and ∫σ² per source.
#[derive(Debug, Clone, Copy, Default)]
struct Acc {
    sigma: [f64; 3],
    var: [f64; 3],
    var_src: [[f64; 3]; SOURCES],
}

/// The values integrated at one grid point: total σ, total variance, per-source variance.
#[derive(Clone, Copy)]
struct Sample {
    sigma: [f64; 3],
    var: [f64; 3],
    var_src: [[f64; 3]; SOURCES],
}

impl Sample {
    fn scaled_add(&self, acc: &mut Acc, f: f64) {
        for i in 0..3 {
            acc.sigma[i] += f * self.sigma[i];
            acc.var[i] += f * self.var[i];
            for s in 0..SOURCES {
                acc.var_src[s][i] += f * self.var_src[s][i];
            }
        }
    }

    fn lerp(a: &Sample, b: &Sample, x: f64) -> Sample {
        let l = |u: f64, v: f64| u + (v - u) * x;
        Sample {
            sigma: std::array::from_fn(|i| l(a.sigma[i], b.sigma[i])),
            var: std::array::from_fn(|i| l(a.var[i], b.var[i])),
            var_src: std::array::from_fn(|s| {
                std::array::from_fn(|i| l(a.var_src[s][i], b.var_src[s][i]))
            }),
        }
    }
}

fn sample_at(point: &model::GridPoint, p_src: &[Mat18; SOURCES]) -> Sample {
    let mut var_src = [[0.0; 3]; SOURCES];
    for s in 0..SOURCES {
        let p = p_src[s].as_slice(); // column-major, symmetric
        for i in 0..3 {
            let r = &point.phi_theta[i];
            let mut v = 0.0;
            for l in 0..N {
                if r[l] == 0.0 {
                    continue;
                }
                let col = &p[l * N..(l + 1) * N];
                let mut t = 0.0;
                for k in 0..N {
                    t += r[k] * col[k];
                }
                v += r[l] * t;
            }
            if s >= 2 {
                v += point.q_theta[s - 2][i];
            }
            var_src[s][i] = v;
        }
    }
    let var: [f64; 3] = std::array::from_fn(|i| (0..SOURCES).map(|s| var_src[s][i]).sum());
    Sample {
        sigma: var.map(|v| v.max(0.0).sqrt()),
        var,
        var_src,
    }
}

/// Integrates the interval starting at absolute `t0` over the window [w0, w1].
fn integrate_interval(
    iv: &IntervalModel,
    t0: f64,
    p_src: &[Mat18; SOURCES],
    w0: f64,
    w1: f64,
    acc: &mut Acc,
) {
    if t0 + iv.dt_s <= w0 || t0 >= w1 {
        return;
    }
    for seg in &iv.segments {
        let pts = &seg.points;
        let n = pts.len() - 1;
        let (ta, tb) = (t0 + pts[0].tau_s, t0 + pts[n].tau_s);
        if tb <= w0 || ta >= w1 {
            continue;
        }
        let samples: Vec<Sample> = pts.iter().map(|p| sample_at(p, p_src)).collect();
        if ta >= w0 && tb <= w1 && n % 2 == 0 {
            // Composite Simpson on the uniform sub-steps.
            let h = (tb - ta) / n as f64;
            for j in 0..=n {
                let wgt = if j == 0 || j == n {
                    1.0
                } else if j % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                samples[j].scaled_add(acc, wgt * h / 3.0);
            }
        } else {
            // Trapezoid on the sub-steps clipped to the window (one interval per boundary).
            for j in 0..n {
                let (t_j, t_k) = (t0 + pts[j].tau_s, t0 + pts[j + 1].tau_s);
                let (a, b) = (t_j.max(w0), t_k.min(w1));
                if b <= a {
                    continue;
                }
                let len = t_k - t_j;
                let sa = Sample::lerp(&samples[j], &samples[j + 1], (a - t_j) / len);
                let sb = Sample::lerp(&samples[j], &samples[j + 1], (b - t_j) / len);
                sa.scaled_add(acc, 0.5 * (b - a));
                sb.scaled_add(acc, 0.5 * (b - a));
            }
        }
    }
}

fn sigmas(p: &Mat18, idx: &[usize]) -> Vec<f64> {
    idx.iter().map(|&k| p[(k, k)].max(0.0).sqrt()).collect()
}

fn sample_of(t_s: f64, p: &Mat18) -> CalibrationSample {
    let a3 = |idx: &[usize; 3]| -> [f64; 3] {
        let v = sigmas(p, idx);
        [v[0], v[1], v[2]]
    };
    let m = sigmas(p, &IDX_MISALIGNMENT);
    CalibrationSample {
        t_s,
        attitude_sigma_arcsec: a3(&IDX_THETA),
        bias_sigma_deg_per_h: a3(&IDX_BIAS),
        scale_factor_sigma_ppm: a3(&IDX_SCALE_FACTOR),
        misalignment_sigma_arcsec: [m[0], m[1], m[2], m[3], m[4], m[5]],
        tracker_misalignment_sigma_arcsec: a3(&IDX_TRACKER),
    }
}

/// Sightings between two progress reports of a run of `planned` sightings: about 1 % of the
/// run (at most [`PROGRESS_REPORTS`] reports besides the first and the last).
fn progress_step(planned: usize) -> usize {
    planned.div_ceil(PROGRESS_REPORTS).max(1)
}

/// Reports between the first (0 done) and the last (all done) of a run with progress.
pub const PROGRESS_REPORTS: usize = 100;

/// The extended covariance run behind [`run`].
pub fn run_raw(
    covariance: &CovarianceConfig,
    config: &CalibrationConfig,
    schedule: &Schedule,
    options: &CalibrationOptions,
) -> Result<RawCalibrationRun, PadsError> {
    run_raw_with_progress(covariance, config, schedule, options, &mut |_, _| true)
}

/// [`run_raw`] with `progress(done, planned)` — sightings reached (updated or skipped inside a
/// manoeuvre) of the `planned` ones up to the run's duration — called before the first, after
/// about every 1 % of them and at the end with (planned, planned); returning false cancels
/// ([`PadsError::Cancelled`]). The result is [`run_raw`]'s, bit for bit.
pub fn run_raw_with_progress(
    covariance: &CovarianceConfig,
    config: &CalibrationConfig,
    schedule: &Schedule,
    options: &CalibrationOptions,
    progress: &mut dyn FnMut(u32, u32) -> bool,
) -> Result<RawCalibrationRun, PadsError> {
    #[cfg(test)]
    run_counter::bump();
    validate_schedule(schedule)?;
    let duration = covariance.filter.duration_s;
    let updates_planned = schedule.updates_until(duration);
    if updates_planned > MAX_CALIBRATION_UPDATES {
        return Err(ScenarioError::new(
            "filter.duration_s",
            json_number(duration),
            format!(
                "a calibration run of at most {MAX_CALIBRATION_UPDATES} updates ({} sightings every {} s)",
                schedule.sightings.len(),
                json_number(schedule.period_s)
            ),
            format!("{updates_planned} updates: too many"),
        )
        .into());
    }
    // ≤ MAX_CALIBRATION_UPDATES: fits in u32.
    let planned = updates_planned as u32;
    let step = progress_step(updates_planned);
    if !progress(0, planned) {
        return Err(PadsError::Cancelled);
    }
    let mut reached = 0usize;
    let d = extended_dynamics(covariance, config, coupling_sign(schedule, options));
    // The tracker model (gimbal angles with the encoder, or the fixed heads).
    let model = &covariance.tracker;
    let rows: Vec<Vec<(Vec18, f64)>> = schedule
        .sightings
        .iter()
        .map(|s| {
            let mut v = Vec::new();
            for row in &model.rows(s) {
                let mut h = Vec18::zeros();
                for i in 0..3 {
                    h[IDX_THETA[i]] = row.h_theta[i];
                    h[IDX_TRACKER[i]] = row.h_theta[i];
                }
                v.push((h, row.variance_arcsec2));
            }
            v
        })
        .collect();
    let segs = maneuver_segments(config);
    let prior = prior_sigmas(covariance, config);
    let mut p_src = [Mat18::zeros(); SOURCES];
    for k in 0..N {
        p_src[prior_source(k)][(k, k)] = prior[k] * prior[k];
    }
    let total = |p: &[Mat18; SOURCES]| p.iter().fold(Mat18::zeros(), |a, x| a + x);
    let mut trace = options.trace.then(|| CalibrationTrace {
        p0: total(&p_src),
        steps: Vec::new(),
        p_final: Mat18::zeros(),
    });
    let (w0, w1) = (covariance.filter.settle_s, duration);
    let mut acc = Acc::default();
    let mut cache: HashMap<u64, usize> = HashMap::new();
    let mut store: Vec<IntervalModel> = Vec::new();
    let mut phi_cum = Mat18::identity();
    let mut info = Mat18::zeros();
    let mut samples = Vec::new();
    let mut sigma_records = Vec::new();
    let mut skipped = Vec::new();
    let mut t_prev = 0.0;
    let n = schedule.sightings.len();

    let mut advance = |t_prev: f64,
                       t: f64,
                       p_src: &mut [Mat18; SOURCES],
                       acc: &mut Acc,
                       phi_cum: &mut Mat18|
     -> Option<(Mat18, Mat18)> {
        let dt = t - t_prev;
        if dt <= 0.0 {
            return None;
        }
        let overlaps = segs.iter().any(|m| m.start_s < t && m.end_s > t_prev);
        let owned;
        let iv: &IntervalModel = if overlaps {
            owned = d.interval(t_prev, t, &segs);
            &owned
        } else {
            let key = dt.to_bits();
            let idx = match cache.get(&key) {
                Some(&i) => i,
                None => {
                    store.push(d.interval(0.0, dt, &[]));
                    cache.insert(key, store.len() - 1);
                    store.len() - 1
                }
            };
            &store[idx]
        };
        integrate_interval(iv, t_prev, p_src, w0, w1, acc);
        for s in 0..SOURCES {
            let mut p = model::propagate_sparse(&p_src[s], &iv.phi_theta);
            if s >= 2 {
                p += iv.q[s - 2];
            }
            p_src[s] = (p + p.transpose()) * 0.5;
        }
        *phi_cum = model::left_multiply_sparse(phi_cum, &iv.phi_theta);
        Some((iv.phi, iv.q_total()))
    };

    let mut period = 0usize;
    'outer: loop {
        if n == 0 {
            break;
        }
        for k in 0..n {
            let t = period as f64 * schedule.period_s + schedule.sightings[k].t_s;
            if t > duration {
                break 'outer;
            }
            // `reached` sightings are done (the report of all of them comes after the loop).
            if reached > 0
                && reached % step == 0
                && reached < updates_planned
                && !progress(reached as u32, planned)
            {
                return Err(PadsError::Cancelled);
            }
            reached += 1;
            if let Some(mi) = segs.iter().position(|m| t >= m.start_s && t <= m.end_s) {
                skipped.push(SkippedSighting {
                    t_s: t,
                    maneuver_index: mi,
                });
                continue;
            }
            let pq = if t_prev < w0 && w0 < t {
                // Split at the window start so that both parts integrate by Simpson.
                let a = advance(t_prev, w0, &mut p_src, &mut acc, &mut phi_cum);
                let b = advance(w0, t, &mut p_src, &mut acc, &mut phi_cum);
                match (a, b) {
                    (Some((f1, q1)), Some((f2, q2))) => {
                        Some((f2 * f1, f2 * q1 * f2.transpose() + q2))
                    }
                    (x, None) | (None, x) => x,
                }
            } else {
                advance(t_prev, t, &mut p_src, &mut acc, &mut phi_cum)
            };
            let pre = sigmas(&total(&p_src), &IDX_THETA);
            let mut ups = Vec::new();
            for (h, r) in &rows[k] {
                let p = total(&p_src);
                let c = p * h;
                let s = h.dot(&c) + r;
                if s.is_nan() || s <= 0.0 {
                    continue;
                }
                let gain = c / s;
                for (src, ps) in p_src.iter_mut().enumerate() {
                    let cs = *ps * h;
                    let hph = h.dot(&cs);
                    let rs = if src == 1 { *r } else { 0.0 };
                    let mut np = *ps - gain * cs.transpose() - cs * gain.transpose()
                        + gain * gain.transpose() * (hph + rs);
                    np = (np + np.transpose()) * 0.5;
                    *ps = np;
                }
                let g = phi_cum.transpose() * h;
                info += g * g.transpose() / *r;
                ups.push(TraceUpdate {
                    h: *h,
                    r_arcsec2: *r,
                    k: gain,
                });
            }
            let p = total(&p_src);
            samples.push(sample_of(t, &p));
            let post = sigmas(&p, &IDX_THETA);
            sigma_records.push(([pre[0], pre[1], pre[2]], [post[0], post[1], post[2]]));
            if let Some(tr) = trace.as_mut() {
                let (phi, q) = pq.unwrap_or((Mat18::identity(), Mat18::zeros()));
                tr.steps.push(TraceStep {
                    t_s: t,
                    phi,
                    q,
                    updates: ups,
                    p_post: p,
                });
            }
            t_prev = t;
        }
        period += 1;
    }
    if t_prev < w0 && w0 < duration {
        advance(t_prev, w0, &mut p_src, &mut acc, &mut phi_cum);
        t_prev = w0;
    }
    advance(t_prev, duration, &mut p_src, &mut acc, &mut phi_cum);
    if !progress(planned, planned) {
        return Err(PadsError::Cancelled);
    }
    let p_final = total(&p_src);
    if let Some(tr) = trace.as_mut() {
        tr.p_final = p_final;
    }
    let window = w1 - w0;
    let performance = PerformanceMeasures::from_sums(&acc.sigma, &acc.var, w0, window);
    let rms = |s: usize| -> [f64; 3] {
        std::array::from_fn(|i| {
            if window > 0.0 {
                (acc.var_src[s][i] / window).max(0.0).sqrt()
            } else {
                0.0
            }
        })
    };
    let contributions = CalibrationContributions {
        initial_uncertainty_arcsec: rms(0),
        tracker_noise_arcsec: rms(1),
        gyro_angle_random_walk_arcsec: rms(2),
        gyro_rate_random_walk_arcsec: rms(3),
        gyro_scale_factor_arcsec: rms(4),
        gyro_misalignment_arcsec: rms(5),
        tracker_misalignment_arcsec: rms(6),
        total_rms_arcsec: performance.rms_sigma_arcsec,
    };
    Ok(RawCalibrationRun {
        p_final,
        information: info,
        performance,
        contributions,
        updates: samples.len(),
        samples,
        sigma_records,
        skipped,
        trace,
    })
}

/// σ of calibration state `k` (6–17) in a sample.
fn state_sigma(s: &CalibrationSample, k: usize) -> f64 {
    match k {
        6..=8 => s.scale_factor_sigma_ppm[k - 6],
        9..=14 => s.misalignment_sigma_arcsec[k - 9],
        15..=17 => s.tracker_misalignment_sigma_arcsec[k - 15],
        _ => f64::NAN,
    }
}

/// The information analysis of a run.
pub fn information_analysis(
    information: &Mat18,
    prior: &[f64; N],
    d: &ExtendedDynamics,
) -> InformationAnalysis {
    let scale: [f64; N] = std::array::from_fn(|i| if prior[i] > 0.0 { prior[i] } else { 1.0 });
    let dm = Mat18::from_diagonal(&Vec18::from_column_slice(&scale));
    let j = dm * information * dm;
    let j = (j + j.transpose()) * 0.5;
    let eig = j.symmetric_eigen();
    let mut ev: Vec<f64> = eig.eigenvalues.iter().copied().collect();
    ev.sort_by(|a, b| b.total_cmp(a));
    let max = ev.first().copied().unwrap_or(0.0).max(f64::MIN_POSITIVE);
    let rank = ev.iter().filter(|&&x| x > RANK_TOLERANCE * max).count();
    let null_checks = null_vectors(d)
        .into_iter()
        .map(|(name, n)| {
            let ns = Vec18::from_fn(|i, _| n[i] / scale[i]);
            NullDirectionCheck {
                direction: name,
                relative_residual: (j * ns).norm() / (max * ns.norm()),
            }
        })
        .collect();
    InformationAnalysis {
        scaled_eigenvalues: ev,
        rank,
        unobservable_directions: N - rank,
        null_checks,
    }
}

/// κ of a run: the options' (physical unless a test asks otherwise), for every schedule —
/// with a manoeuvre the σ depend on it even in the scan plane (the body turns at ρ + ω₀
/// physically, at ρ − ω₀ with the other sign).
fn coupling_sign(_schedule: &Schedule, options: &CalibrationOptions) -> f64 {
    options.coupling_sign
}

/// Runs the calibration analysis of `covariance` (gyro, filter, tracker model) with `config`
/// over `schedule`.
pub fn run(
    covariance: &CovarianceConfig,
    config: &CalibrationConfig,
    schedule: &Schedule,
    options: &CalibrationOptions,
) -> Result<CalibrationResult, PadsError> {
    run_with_progress(covariance, config, schedule, options, &mut |_, _| true)
}

/// [`run`] with `progress(done, planned)` as the filter goes through the sightings: `done`
/// the sightings reached (updated, or skipped inside a manoeuvre) of the `planned` ones up to
/// the run's duration, reported before the first, after about every 1 % of them (at most
/// [`PROGRESS_REPORTS`] times) and with (planned, planned) at the end; returning false cancels
/// ([`PadsError::Cancelled`]). The result is [`run`]'s, bit for bit.
pub fn run_with_progress(
    covariance: &CovarianceConfig,
    config: &CalibrationConfig,
    schedule: &Schedule,
    options: &CalibrationOptions,
    progress: &mut dyn FnMut(u32, u32) -> bool,
) -> Result<CalibrationResult, PadsError> {
    let raw = run_raw_with_progress(covariance, config, schedule, options, progress)?;
    let d = extended_dynamics(covariance, config, coupling_sign(schedule, options));
    let prior = prior_sigmas(covariance, config);
    let walk = d.noise_densities();
    let duration = covariance.filter.duration_s;
    let states = (6..N)
        .map(|k| {
            let q: f64 = walk.iter().map(|w| w[k]).sum();
            let open = (prior[k] * prior[k] + q * duration).sqrt();
            let fin = raw.p_final[(k, k)].max(0.0).sqrt();
            let ratio = if open > 0.0 { fin / open } else { 1.0 };
            let mut best = (ratio, duration);
            for smp in &raw.samples {
                let open_t = (prior[k] * prior[k] + q * smp.t_s).sqrt();
                if open_t > 0.0 {
                    let r = state_sigma(smp, k) / open_t;
                    if r < best.0 {
                        best = (r, smp.t_s);
                    }
                }
            }
            StateObservability {
                index: k,
                state: STATE_NAMES[k].into(),
                group: match k {
                    6..=8 => CalibrationGroup::GyroScaleFactor,
                    9..=14 => CalibrationGroup::GyroMisalignment,
                    _ => CalibrationGroup::TrackerMisalignment,
                },
                unit: STATE_UNITS[k].into(),
                prior_sigma: prior[k],
                open_loop_sigma: open,
                final_sigma: fin,
                sigma_ratio: ratio,
                best_sigma_ratio: best.0,
                best_ratio_t_s: best.1,
                observable: best.0 < OBSERVABLE_RATIO,
            }
        })
        .collect();
    let information = information_analysis(&raw.information, &prior, &d);
    let stride = if options.history_points == 0 {
        usize::MAX
    } else {
        raw.samples.len().div_ceil(options.history_points).max(1)
    };
    let last = raw.samples.len().saturating_sub(1);
    let history = raw
        .samples
        .iter()
        .enumerate()
        .filter(|(i, _)| options.history_points > 0 && (i % stride == 0 || *i == last))
        .map(|(_, s)| s.clone())
        .collect();
    let mut notes = vec![
        "18-state extended filter: attitude, bias, 3 gyro scale factors, 6 gyro misalignments, \
         3 tracker misalignments; corrected arithmetic (spec §5) with numerically integrated Φ, Q"
            .to_string(),
        format!(
            "observable: σ(t) < {OBSERVABLE_RATIO} × the open-loop σ(t) (prior and stability \
             walk without sightings) at some update"
        ),
    ];
    notes.push(format!(
        "information of the sightings (no process noise): rank {} of 18; at constant orbit rate \
         the pitch scale factor and M12/M32 are indistinguishable from bias, the other six gyro \
         parameters are not excited, and the tracker misalignment is indistinguishable from an \
         attitude offset",
        information.rank
    ));
    if !config.maneuvers.is_empty() {
        notes.push(
            "whole-turn manoeuvres calibrate the scale factor of their axis; the misalignments \
             coupling the turn rate into the other gyros stay nearly unobservable (a whole turn \
             about a slightly tilted axis is still a whole turn: first-order response 2π·ω₀/ρ \
             per turn), and sightings during the turn are not modelled"
                .into(),
        );
    }
    if !raw.skipped.is_empty() {
        notes.push(format!(
            "{} sightings inside manoeuvres skipped",
            raw.skipped.len()
        ));
    }
    if covariance.fidelity == crate::fidelity::Fidelity::Seed1974 {
        notes.push(
            "the scenario asks for the 1974 arithmetic; the calibration filter uses the corrected one"
                .into(),
        );
    }
    Ok(CalibrationResult {
        config: config.clone(),
        states,
        observable_ratio_threshold: OBSERVABLE_RATIO,
        information,
        performance: raw.performance,
        final_attitude_sigma_arcsec: std::array::from_fn(|i| {
            raw.p_final[(IDX_THETA[i], IDX_THETA[i])].max(0.0).sqrt()
        }),
        final_bias_sigma_deg_per_h: std::array::from_fn(|i| {
            raw.p_final[(IDX_BIAS[i], IDX_BIAS[i])].max(0.0).sqrt()
        }),
        contributions: raw.contributions,
        history,
        updates: raw.updates,
        skipped_sightings: raw.skipped,
        notes,
    })
}

/// Counts the calibration filter runs of the calling thread (the engine's tests check that a
/// result is reused rather than computed again).
#[cfg(test)]
pub(crate) mod run_counter {
    use std::cell::Cell;
    thread_local!(static RUNS: Cell<usize> = const { Cell::new(0) });

    pub(crate) fn bump() {
        RUNS.with(|r| r.set(r.get() + 1));
    }

    /// Runs of the 18-state filter on this thread so far.
    pub(crate) fn get() -> usize {
        RUNS.with(|r| r.get())
    }
}
