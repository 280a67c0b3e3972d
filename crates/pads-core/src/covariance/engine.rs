//! The corrected covariance recursion (spec §5): propagate with the closed-form Φ and Q,
//! update each sighting's two angles one scalar at a time in Joseph form, integrate the
//! performance measures over the propagated variance, and sample a dense σ(t) history.
//!
//! Sequential scalar updates are exact for the diagonal R of two independent angles. The
//! Joseph form P⁺ = (I − khᵀ)P(I − khᵀ)ᵀ + r kkᵀ is evaluated on the upper triangle and mirrored,
//! so P stays exactly symmetric; propagation and update exploit the sparsity of Φ and of the
//! measurement rows (attitude columns only). Φ, Q and the measurement rows are computed once
//! per sighting of the period and reused every period (the schedule repeats).
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

use super::dynamics::{Dynamics, Mat6, ProcessNoise, Transition};
use super::integrate::{Integrals, NodeCache, integrate, theta_variances};
use super::measurement::{MAX_ROWS_PER_SIGHTING, MeasurementModel, ScalarRow, SightingRows};
use super::schedule::Schedule;
use super::{
    CovarianceConfig, DenseHistory, DenseSampler, PerformanceMeasures, RunOptions, UpdateRecord,
};
use crate::error::{PadsError, ScenarioError};
use crate::fidelity::Fidelity;

/// A symmetric 6×6 covariance, row-major.
pub type Cov = [[f64; 6]; 6];

/// Converts to a nalgebra matrix.
pub fn to_mat(p: &Cov) -> Mat6 {
    Mat6::from_fn(|i, j| p[i][j])
}

/// Converts from a nalgebra matrix.
pub fn from_mat(m: &Mat6) -> Cov {
    let mut p = [[0.0; 6]; 6];
    for (i, row) in p.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = m[(i, j)];
        }
    }
    p
}

/// (Φv)ᵢ for the sparse Φ of [`Transition`].
#[inline(always)]
fn phi_apply(tr: &Transition, v: &[f64; 6]) -> [f64; 6] {
    [
        tr.c * v[0] - tr.p * v[1] + tr.ks * v[4] - tr.kq * v[5],
        v[1],
        v[2] - tr.dt_s * v[3],
        v[3],
        -tr.ks * v[0] + tr.kq * v[1] + tr.c * v[4] - tr.p * v[5],
        v[5],
    ]
}

/// P ← ΦPΦᵀ + Q.
#[inline]
pub fn propagate(p: &mut Cov, tr: &Transition, q: &ProcessNoise) {
    if tr.dt_s == 0.0 {
        return;
    }
    // B = ΦP: rows of B are combinations of rows of P (P symmetric: row i = column i).
    let b: Cov = {
        let mut b = *p;
        for j in 0..6 {
            b[0][j] = tr.c * p[0][j] - tr.p * p[1][j] + tr.ks * p[4][j] - tr.kq * p[5][j];
            b[2][j] = p[2][j] - tr.dt_s * p[3][j];
            b[4][j] = -tr.ks * p[0][j] + tr.kq * p[1][j] + tr.c * p[4][j] - tr.p * p[5][j];
        }
        b
    };
    // S = BΦᵀ: S_ij = (Φ b_i·)_j.
    for i in 0..6 {
        let s = phi_apply(tr, &b[i]);
        p[i][i..6].copy_from_slice(&s[i..6]);
    }
    p[0][0] += q.roll_yaw_theta;
    p[4][4] += q.roll_yaw_theta;
    p[0][1] += q.roll_yaw_theta_bias;
    p[4][5] += q.roll_yaw_theta_bias;
    p[0][5] += q.roll_theta_yaw_bias;
    p[1][4] -= q.roll_theta_yaw_bias;
    p[2][2] += q.pitch_theta;
    p[2][3] += q.pitch_theta_bias;
    p[1][1] += q.bias;
    p[3][3] += q.bias;
    p[5][5] += q.bias;
    for i in 0..6 {
        for j in 0..i {
            p[i][j] = p[j][i];
        }
    }
}

/// Joseph-form update of `p` with one scalar measurement; returns the gain k.
#[inline]
pub fn joseph_update(p: &mut Cov, row: &ScalarRow) -> [f64; 6] {
    let h = row.h_theta;
    let mut c = [0.0; 6];
    for (i, ci) in c.iter_mut().enumerate() {
        *ci = p[i][0] * h[0] + p[i][2] * h[1] + p[i][4] * h[2];
    }
    let hph = c[0] * h[0] + c[2] * h[1] + c[4] * h[2];
    let s = hph + row.variance_arcsec2;
    if s.is_nan() || s <= 0.0 {
        return [0.0; 6];
    }
    let mut k = [0.0; 6];
    for i in 0..6 {
        k[i] = c[i] / s;
    }
    // (I − khᵀ)P(I − khᵀ)ᵀ + r kkᵀ = P − kcᵀ − ckᵀ + (hᵀPh + r) kkᵀ.
    for i in 0..6 {
        for j in i..6 {
            let v = p[i][j] - k[i] * c[j] - c[i] * k[j] + s * k[i] * k[j];
            p[i][j] = v;
            p[j][i] = v;
        }
    }
    k
}

/// One sighting's update as the Monte-Carlo needs it.
#[derive(Debug, Clone, PartialEq)]
pub enum UpdateGains {
    /// Scalar updates in order (corrected mode): rows and gains.
    Sequential {
        /// The measurements.
        rows: SightingRows,
        /// Their gains (the first `rows.len()` entries).
        k: [[f64; 6]; MAX_ROWS_PER_SIGHTING],
    },
    /// One batch update of two measurements (the 1974 program).
    Batch {
        /// The measurement matrix rows over the attitude (θ₁, θ₂, θ₃).
        m_theta: [[f64; 3]; 2],
        /// Noise variances of the two measurements, arcsec².
        r_arcsec2: [f64; 2],
        /// Columns of the 6×2 gain K.
        k: [[f64; 6]; 2],
    },
}

/// Φ and Q of one interval (dense).
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalModel {
    /// Length, s.
    pub dt_s: f64,
    /// Φ.
    pub phi: Mat6,
    /// Q.
    pub q: Mat6,
}

/// One step of a run: propagate over `interval`, then update.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceStep {
    /// Time of the update, s.
    pub t_s: f64,
    /// Index into [`Trace::intervals`].
    pub interval: usize,
    /// The update.
    pub update: UpdateGains,
    /// Covariance before the update.
    pub p_pre: Mat6,
    /// Covariance after the update.
    pub p_post: Mat6,
}

/// Everything a Monte-Carlo needs to replay a run: the initial covariance, the distinct
/// intervals, and every step's gains and covariances.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// P₀.
    pub p0: Mat6,
    /// Distinct intervals.
    pub intervals: Vec<IntervalModel>,
    /// One per update, in order.
    pub steps: Vec<TraceStep>,
}

/// What one engine run produces (before assembly into a result).
#[derive(Debug, Clone)]
pub struct RawRun {
    /// One record per update.
    pub records: Vec<UpdateRecord>,
    /// Performance measures.
    pub performance: PerformanceMeasures,
    /// Covariance at the end of the run.
    pub final_p: Mat6,
    /// Dense history, when asked for.
    pub dense: Option<DenseHistory>,
    /// Replay data, when asked for.
    pub trace: Option<Trace>,
}

/// σ of the attitude axes of `p`.
#[inline]
pub fn theta_sigmas(p: &Cov) -> [f64; 3] {
    [
        p[0][0].max(0.0).sqrt(),
        p[2][2].max(0.0).sqrt(),
        p[4][4].max(0.0).sqrt(),
    ]
}

/// σ of the bias axes of `p`.
#[inline]
pub fn bias_sigmas(p: &Cov) -> [f64; 3] {
    [
        p[1][1].max(0.0).sqrt(),
        p[3][3].max(0.0).sqrt(),
        p[5][5].max(0.0).sqrt(),
    ]
}

/// Inputs of a corrected run.
#[derive(Debug, Clone, Copy)]
pub struct CorrectedInputs<'a, M: MeasurementModel> {
    /// The continuous model.
    pub dynamics: Dynamics,
    /// The tracker.
    pub model: &'a M,
    /// P₀.
    pub p0: Cov,
    /// Run length, s.
    pub duration_s: f64,
    /// Start of the performance window, s.
    pub settle_s: f64,
}

/// Runs the corrected recursion over `schedule`.
pub fn run_corrected<M: MeasurementModel>(
    inp: &CorrectedInputs<'_, M>,
    schedule: &Schedule,
    dense_points: usize,
    want_trace: bool,
) -> RawRun {
    let d = &inp.dynamics;
    let n = schedule.sightings.len();
    let period = schedule.period_s;
    let rows: Vec<SightingRows> = schedule
        .sightings
        .iter()
        .map(|s| inp.model.rows(s))
        .collect();
    // Interval k ends at sighting k: k ≥ 1 from sighting k − 1; k = 0 wraps from the last
    // sighting of the previous period. The first interval of the run starts at t = 0.
    let dts: Vec<f64> = (0..n)
        .map(|k| {
            if k == 0 {
                period - schedule.sightings[n - 1].t_s + schedule.sightings[0].t_s
            } else {
                schedule.sightings[k].t_s - schedule.sightings[k - 1].t_s
            }
        })
        .collect();
    let models: Vec<(Transition, ProcessNoise)> = dts
        .iter()
        .map(|&dt| (d.transition(dt), d.process_noise(dt)))
        .collect();
    let mut caches: Vec<NodeCache> = dts.iter().map(|&dt| NodeCache::new(dt)).collect();
    let first = schedule
        .sightings
        .first()
        .map(|s| (s.t_s, d.transition(s.t_s), d.process_noise(s.t_s)));

    let mut p = inp.p0;
    let mut t_prev = 0.0;
    let mut records = Vec::with_capacity(schedule.updates_until(inp.duration_s));
    let mut integrals = Integrals::default();
    let mut dense = DenseSampler::new(dense_points, inp.duration_s);
    let (w0, w1) = (inp.settle_s, inp.duration_s);
    let mut trace = want_trace.then(|| Trace {
        p0: to_mat(&inp.p0),
        intervals: Vec::new(),
        steps: Vec::new(),
    });
    if let Some(tr) = trace.as_mut() {
        if let Some((dt, _, _)) = first {
            tr.intervals.push(interval_model(d, dt));
        }
        for &dt in &dts {
            tr.intervals.push(interval_model(d, dt));
        }
    }

    let mut period_index = 0usize;
    'outer: loop {
        if n == 0 {
            break;
        }
        for k in 0..n {
            let t = period_index as f64 * period + schedule.sightings[k].t_s;
            if t > inp.duration_s {
                break 'outer;
            }
            let (dt, tr, q) = if period_index == 0 && k == 0 {
                first.unwrap_or((0.0, Transition::IDENTITY, ProcessNoise::ZERO))
            } else {
                (dts[k], models[k].0, models[k].1)
            };
            // Between updates: performance integral and dense samples (from the post-update P).
            let p_post = p;
            propagate(&mut p, &tr, &q);
            if dt > 0.0 {
                if t > w0 && t_prev < w1 {
                    let whole = t_prev >= w0 && t <= w1 && !(period_index == 0 && k == 0);
                    let fast = if whole {
                        caches[k].integrate(d, &p_post, &[p[0][0], p[2][2], p[4][4]])
                    } else {
                        None
                    };
                    match fast {
                        Some(i) => integrals.add(&i),
                        None => {
                            let pm = to_mat(&p_post);
                            let a = (w0 - t_prev).max(0.0);
                            let b = (w1 - t_prev).min(dt);
                            integrals.add(&integrate(d, &pm, a, b));
                        }
                    }
                }
                dense.sample_interval(t_prev, t, |tau| variances_after(d, &p_post, tau));
            }
            let pre = theta_sigmas(&p);
            let p_pre = trace.as_ref().map(|_| to_mat(&p));
            let mut gains = [[0.0; 6]; MAX_ROWS_PER_SIGHTING];
            for (g, row) in gains.iter_mut().zip(&rows[k]) {
                *g = joseph_update(&mut p, row);
            }
            let post = theta_sigmas(&p);
            dense.fold_update(t, &pre, &post);
            records.push(UpdateRecord::new(
                t,
                k,
                period_index,
                schedule.sightings[k].gimbal_deg,
                pre,
                post,
                bias_sigmas(&p),
            ));
            if let (Some(tr), Some(p_pre)) = (trace.as_mut(), p_pre) {
                let interval = if period_index == 0 && k == 0 {
                    0
                } else {
                    k + usize::from(first.is_some())
                };
                tr.steps.push(TraceStep {
                    t_s: t,
                    interval,
                    update: UpdateGains::Sequential {
                        rows: rows[k],
                        k: gains,
                    },
                    p_pre,
                    p_post: to_mat(&p),
                });
            }
            t_prev = t;
        }
        period_index += 1;
    }
    // The last interval, to the end of the run.
    let tail = inp.duration_s - t_prev;
    if tail > 0.0 {
        if t_prev < w1 {
            let pm = to_mat(&p);
            integrals.add(&integrate(d, &pm, (w0 - t_prev).max(0.0), tail));
        }
        dense.sample_interval(t_prev, inp.duration_s, |tau| variances_after(d, &p, tau));
        propagate(&mut p, &d.transition(tail), &d.process_noise(tail));
    }
    dense.sample_end(&theta_sigmas(&p));
    RawRun {
        records,
        performance: PerformanceMeasures::from_integrals(&integrals, w0, w1),
        final_p: to_mat(&p),
        dense: dense.finish(),
        trace,
    }
}

fn interval_model(d: &Dynamics, dt: f64) -> IntervalModel {
    IntervalModel {
        dt_s: dt,
        phi: d.transition(dt).matrix(),
        q: d.process_noise(dt).matrix(),
    }
}

/// Attitude variances at τ after covariance `p` (array form), for the dense sampler.
pub fn variances_after(d: &Dynamics, p: &Cov, tau_s: f64) -> [f64; 3] {
    theta_variances(d, &to_mat(p), tau_s)
}
/// The engine run behind [`super::run_with`]: the corrected recursion or the 1974 program,
/// with the replay trace when `trace` is set.
pub fn run_raw(
    config: &CovarianceConfig,
    schedule: &Schedule,
    options: &RunOptions,
    trace: bool,
) -> Result<RawRun, PadsError> {
    super::validate_schedule(schedule)?;
    super::check_size(config, schedule, options)?;
    let heads = config.tracker.heads.len();
    if let Some((i, s)) = schedule
        .sightings
        .iter()
        .enumerate()
        .find(|(_, s)| s.head.is_some_and(|h| h as usize >= heads))
    {
        return Err(ScenarioError::new(
            format!("sightings[{i}].head"),
            s.head.unwrap_or(0).to_string(),
            format!("0 ≤ x < {heads} (tracker.heads)"),
            "no such head",
        )
        .into());
    }
    if config.fidelity == Fidelity::Seed1974 && !super::is_scan_plane_schedule(schedule) {
        return Err(ScenarioError::new(
            "fidelity",
            "\"seed1974\"",
            "\"corrected\" for schedules off the scan plane (two-axis, passes, fixed heads)",
            "the 1974 program models only single-gimbal sightings in the scan plane",
        )
        .into());
    }
    let f = &config.filter;
    let g = &config.gyro;
    let t = &config.tracker.gimbal;
    let p0 = super::initial_covariance(f);
    Ok(match config.fidelity {
        Fidelity::Corrected => {
            let inputs = CorrectedInputs {
                dynamics: super::dynamics_of(config, super::coupling_sign_for(schedule, options)),
                model: &config.tracker,
                p0,
                duration_s: f.duration_s,
                settle_s: if options.performance_measures {
                    f.settle_s
                } else {
                    f.duration_s
                },
            };
            run_corrected(&inputs, schedule, options.dense_points, trace)
        }
        Fidelity::Seed1974 => {
            let program = super::seed1974::Program1974 {
                orbit_rate_rad_s: config.orbit_rate_rad_s,
                sigma_v: g.sigma_v_arcsec_per_sqrt_s,
                sigma_u: g.sigma_u_arcsec_per_s3_2,
                noise_cross_scan_arcsec: t.noise_cross_scan_arcsec,
                noise_along_scan_arcsec: t.noise_along_scan_arcsec,
                extra_variance_arcsec2: t.extra_variance_arcsec2,
            };
            program.run(
                &p0,
                schedule,
                f.duration_s,
                f.settle_s,
                options.dense_points,
                trace,
            )
        }
    })
}

