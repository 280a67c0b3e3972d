//! The 1974 PADSCO program's arithmetic, exactly (report App. B.1 listing; spec §6) — the
//! `"fidelity": "seed1974"` mode, which reproduces the printed App. B.2 rows and Table 3-5.
//!
//! What it does, in the listing's own terms (indices 1-based, state (θ₁, b₁, θ₂, b₂, θ₃, b₃)):
//! - Intervals: DT = α₁·DEGRAD/ω₀ to the first sighting, (α_k − α_{k−1})·DEGRAD/ω₀ after, and
//!   (360 − α_last + α₁)·DEGRAD/ω₀ at the wrap, DEGRAD = 3.1415927/180 (schedules without orbit
//!   angles use their time differences). The run stops before the first update with T > TF.
//! - Φ = I except Φ₁₁ = Φ₅₅ = c, Φ₁₅ = s, Φ₅₁ = −s, Φ₁₂ = Φ₃₄ = Φ₅₆ = −DT (no roll/yaw bias
//!   cross-coupling, −T bias terms).
//! - Q₃₃ = DTσ_v² + σ_u²DT³/3; Q₁₁ = Q₅₅ = DTσ_v² + T₄σ_u², T₄ = 4DT³/3 − 2DT(1 − c)/ω₀²;
//!   Q₁₂ = Q₅₆ = ((1 − c)/ω₀² − DT²)σ_u²; Q₁₆ = Q₂₅ = σ_u²(DT − s/ω₀)/ω₀; Q₂₂ = Q₄₄ = Q₆₆ =
//!   DTσ_u²; Q₃₄ = −(σ_uDT)²/2.
//! - Y = (0, sin GAM, −cos GAM) with GAM the gimbal angle *in degrees* passed to sin/cos as
//!   radians (the defect); M row 1: M₁₃ = Y₃, M₁₅ = −Y₂; row 2: M₂₁ = Y₃;
//!   R = diag((σ_n/2)², (σ_nY₃)²) (the cross-scan (σ_n/2)² is what the printed numbers need).
//! - S = ΦPΦᵀ + Q; K = SMᵀ(MSMᵀ + R)⁻¹ by the explicit 2×2 inverse; P = (I − KM)S; P ← (P + Pᵀ)/2.
//! - Performance measure: before each advance, if T ≥ TG, per axis with the current P:
//!   A = P_kk, B = σ_v² − 2P_jk, C = P_jj; SS2 += A·DT³/3 + B·DT²/2 + C·DT and SS1 += the
//!   closed-form ∫₀^DT √(At² + Bt + C) dt; T9 += DT. Mean = SS1/T9, SIGMA = √(SS2/T9 − Mean²).
//!
//! Two guards keep the arithmetic finite where the 1974 program would have divided by zero or
//! lost every digit; neither triggers for the report's cases: |Y₃| < 1e-8 uses the normalised
//! row 2 (the update is invariant to the row's scale), and the closed-form integral falls back to
//! quadrature of the same quadratic when it cancels (A·DT² small against the other terms).
//!
//! Separate cross- and along-scan noises enter as R₁₁ = (σ_cross/2)², R₂₂ = (σ_along·Y₃)²; the
//! gyro's angle noise variance σ_a² (zero in the report) is added as R₁₁ += σ_a², R₂₂ += σ_a²Y₃².
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

use super::dynamics::{Mat6, Vec6};
use super::engine::{
    IntervalModel, RawRun, Trace, TraceStep, UpdateGains, from_mat, theta_sigmas, to_mat,
};
use super::schedule::Schedule;
use super::{DenseSampler, PerformanceMeasures, UpdateRecord};
use nalgebra::{Matrix2, SMatrix};

/// The listing's DEGRAD (its own π, kept on purpose).
#[allow(clippy::approx_constant)]
pub const DEGRAD_1974: f64 = 3.141_592_7 / 180.0;

/// The 1974 program's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Program1974 {
    /// Orbit rate WO, rad/s (the listing: √(62 500/(3440 + H)³)).
    pub orbit_rate_rad_s: f64,
    /// SV, arcsec/s^½.
    pub sigma_v: f64,
    /// SU, arcsec/s^{3/2}.
    pub sigma_u: f64,
    /// SN of the cross-scan angle, arcsec (R₁₁ = (SN/2)²).
    pub noise_cross_scan_arcsec: f64,
    /// SN of the along-scan angle, arcsec (R₂₂ = (SN·Y₃)²).
    pub noise_along_scan_arcsec: f64,
    /// Gyro angle-noise variance added to the measurement noise, arcsec² (0 in the report).
    pub extra_variance_arcsec2: f64,
}

/// ∫₀^dt √(a t² + b t + c) dt, the listing's closed form where it is well conditioned.
pub fn sqrt_quadratic_integral(a: f64, b: f64, c: f64, dt: f64) -> f64 {
    if dt <= 0.0 {
        return 0.0;
    }
    let well_conditioned = a > 0.0 && c > 0.0 && a * dt * dt > 1e-6 * (b.abs() * dt + c);
    if well_conditioned {
        let rr = (4.0 * a * c - b * b) / 8.0 / a.powf(1.5);
        let l0 = (2.0 * (a * c).sqrt() + b).abs();
        let x = a * dt * dt + b * dt + c;
        let l1 = (2.0 * (a * x.max(0.0)).sqrt() + 2.0 * a * dt + b).abs();
        let cc = -b / 4.0 / a * c.sqrt() - if rr == 0.0 { 0.0 } else { rr * l0.ln() };
        let r1 = (2.0 * a * dt + b) / 4.0 / a * x.max(0.0).sqrt()
            + if rr == 0.0 { 0.0 } else { rr * l1.ln() };
        let v = r1 + cc;
        if v.is_finite() {
            return v;
        }
    }
    // The same integral by Gauss–Legendre on geometrically graded panels.
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let f = |t: f64| (a * t * t + b * t + c).max(0.0).sqrt();
    let mut sum = 0.0;
    let mut hi = dt;
    for _ in 0..60 {
        let lo = if hi < 1e-12 * dt { 0.0 } else { 0.5 * hi };
        let (m, h) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        for k in 0..4 {
            sum += h * W[k] * (f(m - h * X[k]) + f(m + h * X[k]));
        }
        if lo == 0.0 {
            break;
        }
        hi = lo;
    }
    sum
}

impl Program1974 {
    /// The listing's PHI for an interval DT.
    pub fn phi(&self, dt: f64) -> Mat6 {
        let (sb, cb) = (self.orbit_rate_rad_s * dt).sin_cos();
        let mut f = Mat6::identity();
        f[(0, 0)] = cb;
        f[(4, 4)] = cb;
        f[(0, 4)] = sb;
        f[(4, 0)] = -sb;
        f[(0, 1)] = -dt;
        f[(2, 3)] = -dt;
        f[(4, 5)] = -dt;
        f
    }

    /// The listing's Q for an interval DT.
    pub fn q(&self, dt: f64) -> Mat6 {
        let w0 = self.orbit_rate_rad_s;
        let (sb, cb) = (w0 * dt).sin_cos();
        let (sv2, su2) = (self.sigma_v * self.sigma_v, self.sigma_u * self.sigma_u);
        let t4 = 4.0 * dt.powi(3) / 3.0 - 2.0 * dt * (1.0 - cb) / (w0 * w0);
        let mut q = Mat6::zeros();
        q[(2, 2)] = dt * sv2 + su2 * dt.powi(3) / 3.0;
        q[(0, 0)] = dt * sv2 + t4 * su2;
        q[(4, 4)] = q[(0, 0)];
        let q12 = ((1.0 - cb) / (w0 * w0) - dt * dt) * su2;
        for (i, j) in [(0, 1), (1, 0), (4, 5), (5, 4)] {
            q[(i, j)] = q12;
        }
        let q16 = su2 * (dt - sb / w0) / w0;
        for (i, j) in [(0, 5), (5, 0), (1, 4), (4, 1)] {
            q[(i, j)] = q16;
        }
        for i in [1, 3, 5] {
            q[(i, i)] = dt * su2;
        }
        q[(2, 3)] = -(self.sigma_u * dt).powi(2) / 2.0;
        q[(3, 2)] = q[(2, 3)];
        q
    }

    /// The measurement rows (over θ₁, θ₂, θ₃) and R of a sighting at gimbal angle
    /// `gimbal_deg`, with the listing's degrees-as-radians defect.
    pub fn measurement(&self, gimbal_deg: f64) -> ([[f64; 3]; 2], [f64; 2]) {
        let y2 = gimbal_deg.sin(); // degrees used as radians: the 1974 defect
        let y3 = -gimbal_deg.cos();
        let ea = self.extra_variance_arcsec2;
        let r11 = (0.5 * self.noise_cross_scan_arcsec).powi(2) + ea;
        if y3.abs() < 1e-8 {
            // Guard: the normalised row (never reached by the report's cases).
            return (
                [[0.0, y3, -y2], [1.0, 0.0, 0.0]],
                [r11, self.noise_along_scan_arcsec.powi(2) + ea],
            );
        }
        (
            [[0.0, y3, -y2], [y3, 0.0, 0.0]],
            [
                r11,
                (self.noise_along_scan_arcsec * y3).powi(2) + ea * y3 * y3,
            ],
        )
    }

    /// SUBROUTINE FILTER: S = ΦPΦᵀ + Q, then the batch update; returns (S, K columns).
    fn filter(
        &self,
        p: &mut Mat6,
        phi: &Mat6,
        q: &Mat6,
        m: &[[f64; 3]; 2],
        r: &[f64; 2],
    ) -> (Mat6, [[f64; 6]; 2]) {
        let s = phi * (*p * phi.transpose()) + q;
        let mut rm = SMatrix::<f64, 2, 6>::zeros();
        for row in 0..2 {
            for (a, &idx) in [0usize, 2, 4].iter().enumerate() {
                rm[(row, idx)] = m[row][a];
            }
        }
        let b = s * rm.transpose();
        let c = Matrix2::new(r[0], 0.0, 0.0, r[1]) + rm * b;
        let del = c[(0, 0)] * c[(1, 1)] - c[(0, 1)] * c[(1, 0)];
        let d = Matrix2::new(
            c[(1, 1)] / del,
            -c[(0, 1)] / del,
            -c[(1, 0)] / del,
            c[(0, 0)] / del,
        );
        let g = b * d;
        let h = Mat6::identity() - g * rm;
        let a = h * s;
        *p = (a + a.transpose()) * 0.5;
        let mut k = [[0.0; 6]; 2];
        for (col, kc) in k.iter_mut().enumerate() {
            for (i, x) in kc.iter_mut().enumerate() {
                *x = g[(i, col)];
            }
        }
        (s, k)
    }

    /// The listing's intervals: (first, per sighting k ≥ 1, wrap to sighting 0).
    fn intervals(&self, schedule: &Schedule) -> (f64, Vec<f64>) {
        let s = &schedule.sightings;
        let n = s.len();
        let angles: Option<Vec<f64>> = s.iter().map(|x| x.orbit_angle_deg).collect();
        match angles {
            Some(al) => {
                let to_t = |deg: f64| deg * DEGRAD_1974 / self.orbit_rate_rad_s;
                let mut dts = vec![to_t(360.0 - al[n - 1] + al[0])];
                dts.extend((1..n).map(|k| to_t(al[k] - al[k - 1])));
                (to_t(al[0]), dts)
            }
            None => {
                let mut dts = vec![schedule.period_s - s[n - 1].t_s + s[0].t_s];
                dts.extend((1..n).map(|k| s[k].t_s - s[k - 1].t_s));
                (s[0].t_s, dts)
            }
        }
    }

    /// Variances of the attitude axes τ after an update leaving `p`, in the program's model.
    fn variances(&self, p: &Mat6, tau: f64) -> [f64; 3] {
        let phi = self.phi(tau);
        let s = phi * p * phi.transpose() + self.q(tau);
        [s[(0, 0)], s[(2, 2)], s[(4, 4)]]
    }

    /// Runs the program: TF = `duration_s`, TG = `settle_s`.
    pub fn run(
        &self,
        p0: &super::engine::Cov,
        schedule: &Schedule,
        duration_s: f64,
        settle_s: f64,
        dense_points: usize,
        want_trace: bool,
    ) -> RawRun {
        let mut p = to_mat(p0);
        let mut dense = DenseSampler::new(dense_points, duration_s);
        let mut records = Vec::new();
        let (mut ss1, mut ss2, mut t9) = ([0.0f64; 3], [0.0f64; 3], 0.0f64);
        let mut trace = want_trace.then(|| Trace {
            p0: p,
            intervals: Vec::new(),
            steps: Vec::new(),
        });
        let n = schedule.sightings.len();
        if n == 0 {
            // No sightings: the program would only propagate; nothing is printed.
            dense.sample_interval(0.0, duration_s, |tau| self.variances(&p, tau));
            let end = self.variances(&p, duration_s);
            dense.sample_end(&[end[0].sqrt(), end[1].sqrt(), end[2].sqrt()]);
            return RawRun {
                records,
                performance: PerformanceMeasures::from_sums(&ss1, &ss2, settle_s, 0.0),
                final_p: p,
                dense: dense.finish(),
                trace,
            };
        }
        let (first_dt, dts) = self.intervals(schedule);
        // Φ, Q and the measurement of every interval and sighting, once.
        let models: Vec<(Mat6, Mat6)> = dts.iter().map(|&dt| (self.phi(dt), self.q(dt))).collect();
        let first_model = (self.phi(first_dt), self.q(first_dt));
        let meas: Vec<([[f64; 3]; 2], [f64; 2])> = schedule
            .sightings
            .iter()
            .map(|s| self.measurement(s.gimbal_deg))
            .collect();
        if let Some(tr) = trace.as_mut() {
            tr.intervals.push(IntervalModel {
                dt_s: first_dt,
                phi: first_model.0,
                q: first_model.1,
            });
            for (k, &dt) in dts.iter().enumerate() {
                tr.intervals.push(IntervalModel {
                    dt_s: dt,
                    phi: models[k].0,
                    q: models[k].1,
                });
            }
        }
        let sv2 = self.sigma_v * self.sigma_v;
        let mut t = 0.0f64;
        let mut ir = 0usize;
        let mut first = true;
        let mut period_index = 0usize;
        loop {
            let (dt, model, interval) = if first {
                (first_dt, &first_model, 0)
            } else {
                (dts[ir], &models[ir], ir + 1)
            };
            if t >= settle_s {
                for i in 0..3 {
                    let (j, k) = (2 * i, 2 * i + 1);
                    let (a, b, c) = (p[(k, k)], sv2 - 2.0 * p[(j, k)], p[(j, j)]);
                    ss2[i] += a * dt.powi(3) / 3.0 + b * dt * dt / 2.0 + c * dt;
                    ss1[i] += sqrt_quadratic_integral(a, b, c, dt);
                }
                t9 += dt;
            }
            let t_next = t + dt;
            if dt > 0.0 {
                let pc = p;
                dense.sample_interval(t, t_next.min(duration_s), |tau| self.variances(&pc, tau));
            }
            t = t_next;
            if t > duration_s {
                break;
            }
            let (m, r) = &meas[ir];
            let (s, k) = self.filter(&mut p, &model.0, &model.1, m, r);
            let pre = [
                s[(0, 0)].max(0.0).sqrt(),
                s[(2, 2)].max(0.0).sqrt(),
                s[(4, 4)].max(0.0).sqrt(),
            ];
            let pc = from_mat(&p);
            let post = theta_sigmas(&pc);
            dense.fold_update(t, &pre, &post);
            records.push(UpdateRecord::new(
                t,
                ir,
                period_index,
                schedule.sightings[ir].gimbal_deg,
                pre,
                post,
                [
                    p[(1, 1)].max(0.0).sqrt(),
                    p[(3, 3)].max(0.0).sqrt(),
                    p[(5, 5)].max(0.0).sqrt(),
                ],
            ));
            if let Some(tr) = trace.as_mut() {
                tr.steps.push(TraceStep {
                    t_s: t,
                    interval,
                    update: UpdateGains::Batch {
                        m_theta: *m,
                        r_arcsec2: *r,
                        k,
                    },
                    p_pre: s,
                    p_post: p,
                });
            }
            first = false;
            ir += 1;
            if ir == n {
                ir = 0;
                period_index += 1;
            }
        }
        // The program prints P after the last update; the dense tail uses the same P.
        let pc = p;
        let t_last = records.last().map_or(0.0, |r| r.t_s);
        dense.sample_interval(t_last, duration_s, |tau| self.variances(&pc, tau));
        let end = self.variances(&pc, duration_s - t_last);
        dense.sample_end(&[
            end[0].max(0.0).sqrt(),
            end[1].max(0.0).sqrt(),
            end[2].max(0.0).sqrt(),
        ]);
        RawRun {
            records,
            performance: PerformanceMeasures::from_sums(&ss1, &ss2, settle_s, t9),
            final_p: p,
            dense: dense.finish(),
            trace,
        }
    }
}

/// A state vector from an array.
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // checked by the integration tests
pub fn vec6(a: &[f64; 6]) -> Vec6 {
    Vec6::from_column_slice(a)
}

#[cfg(test)]
mod tests {
    //! The closed-form performance integral against quadrature of the same quadratic.
    use super::*;

    #[test]
    fn closed_form_integral_matches_quadrature() {
        for &(a, b, c, dt) in &[
            (4e-6, 0.0132, 9.0, 800.0),
            (1e-6, 0.03, 2.0, 3000.0),
            (2.5e-7, 0.0025, 4.0, 10.0),
            (1e-4, -0.01, 1.0, 50.0),
        ] {
            let closed = sqrt_quadratic_integral(a, b, c, dt);
            // Composite Simpson with many panels as the reference.
            let n = 200_000;
            let h = dt / n as f64;
            let f = |t: f64| ((a * t + b) * t + c).max(0.0f64).sqrt();
            let mut s = f(0.0) + f(dt);
            for i in 1..n {
                s += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            let simpson = s * h / 3.0;
            assert!(
                (closed - simpson).abs() < 1e-9 * simpson,
                "{a} {b} {c} {dt}: {closed} {simpson}"
            );
        }
        assert_eq!(sqrt_quadratic_integral(1.0, 1.0, 1.0, 0.0), 0.0);
        // σ_u = 0 (A = 0) falls back to quadrature: ∫√(bt + c) = (2/3b)[(bT+c)^{3/2} − c^{3/2}].
        let v = sqrt_quadratic_integral(0.0, 0.01, 4.0, 1000.0);
        let exact = 2.0 / 3.0 / 0.01 * (14f64.powf(1.5) - 8.0);
        assert!((v - exact).abs() < 1e-10 * exact, "{v} {exact}");
    }
}
