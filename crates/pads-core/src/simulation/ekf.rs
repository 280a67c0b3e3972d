//! A multiplicative extended Kalman filter for attitude and gyro bias (and, with a calibration
//! section, gyro scale factors, misalignments and the tracker misalignment) — the estimator that
//! would fly, driven by the simulated gyro samples and star measurements.
//!
//! **State.** The attitude estimate q̂ (body → inertial) is kept as a quaternion; the filter
//! estimates the small body-frame error δθ with q = q̂ ⊗ exp(δθ), and additive errors of the
//! other states, in the covariance analysis' order and units (N = 6: δθ₁, δb₁, δθ₂, δb₂, δθ₃,
//! δb₃ in arcsec, arcsec/s; N = 18 adds δS₁..₃ ppm, δM₁₂..δM₃₂ arcsec, φ₁..₃ arcsec).
//!
//! **Propagation.** Each gyro increment Δθ_m is corrected, ω̂h = (I − Ŝ − M̂)Δθ_m − b̂h, given a
//! two-sample coning correction, and applied: q̂ ← q̂ ⊗ exp(ω̂h). The error covariance is
//! propagated over chunks of gyro samples (up to [`CHUNK_ROTATION_RAD`] of rotation, and always
//! up to each measurement) with the chunk's mean estimated rate ω̄ held constant, for which the
//! error dynamics δθ̇ = −ω̄×δθ − δb − (δS + δM)ω̄ − v (the others random walks) have the exact
//! transition Φ = I + E·F_θ, E = ∫₀ʰ exp(−[ω̄×]s) ds (Rodrigues), and the process noise
//! Q = ∫₀ʰ Φ(s) W Φ(s)ᵀ ds evaluated in closed form except its quadratic attitude term
//! (three-point Gauss–Legendre, exact to about (ω̄h)⁴ relative). With ω̄ from the gyros the roll/yaw coupling has the physical sign
//! by construction: there is no sign to choose.
//!
//! **Update.** Each measurement is predicted from q̂ (and φ̂): a gimballed tracker's (ε, γ) of
//! the catalog star, rows h = e_ε × â and (e_γ × â)/cos ε on δθ (and on φ); a head's attitude,
//! residual = rotation vector of (predicted head attitude)⁻¹ ⊗ measured, rows the head axes. The
//! scalar residuals are processed one at a time in Joseph form (all linearised at the prior
//! estimate; a residual beyond [`INNOVATION_GATE_SIGMA`] is rejected), then the error estimate
//! is folded into q̂ and the additive states.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

use super::quat::Quat;
use super::truth::{gimbal_angles, head_mount, rotation_arcsec, rotation_vector};
use crate::calibration::model::{ARCSEC_PER_S_PER_PPM_RAD_S, MISALIGNMENT_ELEMENTS};
use crate::covariance::dynamics::{
    IDX_BIAS, IDX_THETA, one_minus_cos_over_x2, x_minus_sin_over_x3,
};
use crate::covariance::measurement::HeadFrame;
use crate::units::{ARCSEC_PER_RAD, RAD_PER_ARCSEC};
use nalgebra::{SMatrix, SVector, UnitQuaternion, Vector3};

/// Largest rotation of one covariance-propagation chunk, rad.
pub const CHUNK_ROTATION_RAD: f64 = 0.05;

/// Innovation gate: a scalar measurement whose residual exceeds this many σ of its predicted
/// spread (√(hᵀPh + r)) is rejected (a Gaussian residual does so once in 5·10⁸; an encoder
/// reading that wrapped by a whole cycle does always).
pub const INNOVATION_GATE_SIGMA: f64 = 6.0;

/// First index of the scale-factor states (18-state layout).
pub const IDX_SF0: usize = 6;
/// First index of the misalignment states.
pub const IDX_MIS0: usize = 9;
/// First index of the tracker misalignment states.
pub const IDX_TRK0: usize = 15;

/// The filter's model: noise densities, tracker noises, heads.
#[derive(Debug, Clone, PartialEq)]
pub struct EkfModel {
    /// σ_v, arcsec/√s.
    pub sigma_v: f64,
    /// σ_u, arcsec/s^{3/2}.
    pub sigma_u: f64,
    /// Scale-factor walk, ppm/√s (18 states).
    pub scale_factor_walk: f64,
    /// Misalignment walk, arcsec/√s.
    pub misalignment_walk: f64,
    /// Tracker misalignment walk, arcsec/√s.
    pub tracker_walk: f64,
    /// 1σ cross-scan noise, arcsec.
    pub noise_cross_scan_arcsec: f64,
    /// 1σ along-scan noise on the sky (sensor), arcsec.
    pub noise_along_scan_arcsec: f64,
    /// 1σ encoder readout error on the gimbal angle, arcsec (0: none).
    pub encoder_sigma_arcsec: f64,
    /// Variance added to every measured angle (gyro angle noise and quantisation), arcsec².
    pub extra_variance_arcsec2: f64,
    /// The fixed heads.
    pub heads: Vec<HeadFrame>,
}

/// (1 − 1 + x²/2 … ): (x²/2 − 1 + cos x)/x⁴, accurate for every x (→ 1/24).
fn cos_remainder_over_x4(x: f64) -> f64 {
    if x.abs() < 0.25 {
        let y = x * x;
        1.0 / 24.0 - y * (1.0 / 720.0 - y * (1.0 / 40_320.0 - y / 3_628_800.0))
    } else {
        (0.5 * x * x - 1.0 + x.cos()) / (x * x * x * x)
    }
}

/// A 3×3 matrix as rows.
pub type M3 = [[f64; 3]; 3];

fn m3_mul(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j])
    })
}

/// A·Bᵀ.
fn m3_mul_t(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| a[i][0] * b[j][0] + a[i][1] * b[j][1] + a[i][2] * b[j][2])
    })
}

/// E(h) = ∫₀ʰ exp(−[ω×]s) ds and its integral ∫₀ʰ E(s) ds (Rodrigues: with W = [ω×],
/// exp(−Ws) = I − sin(ws)/w W + (1 − cos ws)/w² W²).
pub fn rotation_integrals(omega: &[f64; 3], h: f64) -> (M3, M3) {
    let [a, b, c] = *omega;
    let w = [[0.0, -c, b], [c, 0.0, -a], [-b, a, 0.0]];
    let n2 = a * a + b * b + c * c;
    // W² = ωωᵀ − |ω|²I.
    let w2: M3 = std::array::from_fn(|i| {
        std::array::from_fn(|j| omega[i] * omega[j] - if i == j { n2 } else { 0.0 })
    });
    let x = n2.sqrt() * h;
    let (h2, h3) = (h * h, h * h * h);
    let (k1, k2) = (h2 * one_minus_cos_over_x2(x), h3 * x_minus_sin_over_x3(x));
    let (j1, j2) = (
        h3 * x_minus_sin_over_x3(x),
        h2 * h2 * cos_remainder_over_x4(x),
    );
    let e = std::array::from_fn(|i| {
        std::array::from_fn(|j| if i == j { h } else { 0.0 } - k1 * w[i][j] + k2 * w2[i][j])
    });
    let ee = std::array::from_fn(|i| {
        std::array::from_fn(|j| if i == j { 0.5 * h2 } else { 0.0 } - j1 * w[i][j] + j2 * w2[i][j])
    });
    (e, ee)
}

/// The MEKF over N error states (6, or 18 with calibration).
#[derive(Debug, Clone)]
pub struct Ekf<const N: usize> {
    /// Attitude estimate, body → inertial.
    pub q: Quat,
    /// Bias estimate, arcsec/s.
    pub bias: Vector3<f64>,
    /// Scale-factor estimates, ppm.
    pub scale_factor: Vector3<f64>,
    /// Misalignment estimates (M12, M13, M21, M23, M31, M32), arcsec.
    pub misalignment: [f64; 6],
    /// Tracker misalignment estimate, arcsec.
    pub tracker: Vector3<f64>,
    /// Error covariance.
    pub p: SMatrix<f64, N, N>,
    density: SVector<f64, N>,
    chunk_rotation: [f64; 3],
    chunk_s: f64,
    previous_increment: Option<([f64; 3], f64)>,
    /// Scalar measurements rejected by the innovation gate.
    pub rejected: usize,
}

impl<const N: usize> Ekf<N> {
    /// A filter at attitude `q` with zero bias and calibration estimates and covariance `p0`.
    pub fn new(model: &EkfModel, q: UnitQuaternion<f64>, p0: SMatrix<f64, N, N>) -> Self {
        let mut density = SVector::<f64, N>::zeros();
        for i in 0..3 {
            density[IDX_THETA[i]] = model.sigma_v * model.sigma_v;
            density[IDX_BIAS[i]] = model.sigma_u * model.sigma_u;
        }
        if N == 18 {
            for i in 0..3 {
                density[IDX_SF0 + i] = model.scale_factor_walk.powi(2);
                density[IDX_TRK0 + i] = model.tracker_walk.powi(2);
            }
            for n in 0..6 {
                density[IDX_MIS0 + n] = model.misalignment_walk.powi(2);
            }
        }
        Self {
            q: Quat::from_unit(&q),
            bias: Vector3::zeros(),
            scale_factor: Vector3::zeros(),
            misalignment: [0.0; 6],
            tracker: Vector3::zeros(),
            p: p0,
            density,
            chunk_rotation: [0.0; 3],
            chunk_s: 0.0,
            previous_increment: None,
            rejected: 0,
        }
    }

    /// Whether the calibration states are estimated.
    const CALIBRATION: bool = N == 18;

    /// (Ŝ + M̂)v with v in rad (result in rad).
    fn axis_correction(&self, v: &Vector3<f64>) -> Vector3<f64> {
        if !Self::CALIBRATION {
            return Vector3::zeros();
        }
        let s = &self.scale_factor;
        let mut c = Vector3::new(s.x * v.x, s.y * v.y, s.z * v.z)
            * (ARCSEC_PER_S_PER_PPM_RAD_S * RAD_PER_ARCSEC);
        for (n, &(i, j)) in MISALIGNMENT_ELEMENTS.iter().enumerate() {
            c[i] += self.misalignment[n] * RAD_PER_ARCSEC * v[j];
        }
        c
    }

    /// Propagates with one gyro increment `dtheta_m` (rad) over `h_s`.
    pub fn propagate(&mut self, dtheta_m: &[f64; 3], h_s: f64) {
        if h_s <= 0.0 {
            return;
        }
        let mut inc = *dtheta_m;
        if Self::CALIBRATION {
            let c = self.axis_correction(&Vector3::from(*dtheta_m));
            for i in 0..3 {
                inc[i] -= c[i];
            }
        }
        for i in 0..3 {
            inc[i] -= self.bias[i] * h_s * RAD_PER_ARCSEC;
        }
        // Two-sample coning correction, (1/12)Δθ_{k−1} × Δθ_k for equal steps, scaled for
        // unequal ones. It assumes a rate linear over the two steps: skipped after a much
        // shorter (partial) step and across a rate step (the start or end of a manoeuvre, where
        // it would add (1/12)ω₀ρh² of error).
        let mut phi = inc;
        if let Some((p, hp)) = self.previous_increment {
            let scale = h_s / hp;
            let jump = (0..3).map(|i| (inc[i] - p[i] * scale).powi(2)).sum::<f64>();
            let size = (0..3)
                .map(|i| inc[i] * inc[i])
                .sum::<f64>()
                .max((0..3).map(|i| (p[i] * scale).powi(2)).sum::<f64>());
            if hp >= 0.5 * h_s && jump <= 0.25 * size {
                let k = h_s * h_s / (6.0 * hp * (h_s + hp));
                phi[0] += k * (p[1] * inc[2] - p[2] * inc[1]);
                phi[1] += k * (p[2] * inc[0] - p[0] * inc[2]);
                phi[2] += k * (p[0] * inc[1] - p[1] * inc[0]);
            }
        }
        self.previous_increment = Some((inc, h_s));
        self.q = self.q.mul(&Quat::from_rotation_vector(&phi)).normalized();
        for i in 0..3 {
            self.chunk_rotation[i] += inc[i];
        }
        self.chunk_s += h_s;
        let c = &self.chunk_rotation;
        if c[0] * c[0] + c[1] * c[1] + c[2] * c[2] >= CHUNK_ROTATION_RAD * CHUNK_ROTATION_RAD {
            self.flush();
        }
    }

    /// The attitude rows of F at body rate ω (rad/s) over the N states.
    fn f_theta(omega: &[f64; 3]) -> [[f64; N]; 3] {
        let mut f = [[0.0; N]; 3];
        let [a, b, c] = *omega;
        // −[ω×].
        let neg = [[0.0, c, -b], [-c, 0.0, a], [b, -a, 0.0]];
        for i in 0..3 {
            for j in 0..3 {
                f[i][IDX_THETA[j]] = neg[i][j];
            }
            f[i][IDX_BIAS[i]] = -1.0;
        }
        if Self::CALIBRATION {
            for i in 0..3 {
                f[i][IDX_SF0 + i] = -ARCSEC_PER_S_PER_PPM_RAD_S * omega[i];
            }
            for (n, &(i, j)) in MISALIGNMENT_ELEMENTS.iter().enumerate() {
                f[i][IDX_MIS0 + n] = -omega[j];
            }
        }
        f
    }

    /// Φ's attitude rows and Q over `h_s` at constant rate `omega` (rad/s).
    pub fn transition(&self, omega: &[f64; 3], h_s: f64) -> ([[f64; N]; 3], SMatrix<f64, N, N>) {
        let f = Self::f_theta(omega);
        let (e, ee) = rotation_integrals(omega, h_s);
        let d = &self.density;
        let mut phi = [[0.0; N]; 3];
        // G = F_θW, X = (∫E)G, M₃ = F_θWF_θᵀ.
        let mut g = [[0.0; N]; 3];
        for i in 0..3 {
            for c in 0..N {
                phi[i][c] = e[i][0] * f[0][c] + e[i][1] * f[1][c] + e[i][2] * f[2][c];
                g[i][c] = f[i][c] * d[c];
            }
            phi[i][IDX_THETA[i]] += 1.0;
        }
        let m3: M3 = std::array::from_fn(|i| {
            std::array::from_fn(|j| (0..N).map(|c| g[i][c] * f[j][c]).sum())
        });
        // Q = W h + [θ rows: X] + [θ columns: Xᵀ] + [θθ: ∫E M₃ Eᵀ].
        let mut q = SMatrix::<f64, N, N>::zeros();
        {
            let qa = &mut q.data.0;
            for c in 0..N {
                qa[c][c] = d[c] * h_s;
            }
            for i in 0..3 {
                for c in 0..N {
                    let x = ee[i][0] * g[0][c] + ee[i][1] * g[1][c] + ee[i][2] * g[2][c];
                    qa[c][IDX_THETA[i]] += x;
                    qa[IDX_THETA[i]][c] += x;
                }
            }
            // ∫₀ʰ E(s) M₃ E(s)ᵀ ds by three-point Gauss–Legendre (exact through degree 5 in s).
            let r = 0.6f64.sqrt();
            for (x, wgt) in [(-r, 5.0 / 18.0), (0.0, 8.0 / 18.0), (r, 5.0 / 18.0)] {
                let (es, _) = rotation_integrals(omega, 0.5 * h_s * (1.0 + x));
                let t = m3_mul_t(&m3_mul(&es, &m3), &es);
                for i in 0..3 {
                    for j in 0..3 {
                        qa[IDX_THETA[j]][IDX_THETA[i]] += t[i][j] * wgt * h_s;
                    }
                }
            }
        }
        (phi, q)
    }

    /// Propagates the covariance over the samples gathered since the last flush.
    pub fn flush(&mut self) {
        if self.chunk_s <= 0.0 {
            return;
        }
        let omega = self.chunk_rotation.map(|x| x / self.chunk_s);
        let (phi, q) = self.transition(&omega, self.chunk_s);
        // P is symmetric, so its column-major storage reads as rows. B = ΦP (only the
        // attitude rows change), then BΦᵀ (only the attitude columns), symmetrised, + Q.
        let mut b = self.p.data.0;
        let mut rows = [[0.0; N]; 3];
        for i in 0..3 {
            for c in 0..N {
                rows[i][c] = (0..N).map(|k| phi[i][k] * b[k][c]).sum();
            }
        }
        for i in 0..3 {
            b[IDX_THETA[i]] = rows[i];
        }
        for r in 0..N {
            let col: [f64; 3] = std::array::from_fn(|i| (0..N).map(|k| b[r][k] * phi[i][k]).sum());
            for i in 0..3 {
                b[r][IDX_THETA[i]] = col[i];
            }
        }
        let qa = &q.data.0;
        for r in 0..N {
            for c in r..N {
                let v = 0.5 * (b[r][c] + b[c][r]) + qa[r][c];
                self.p.data.0[r][c] = v;
                self.p.data.0[c][r] = v;
            }
        }
        self.chunk_rotation = [0.0; 3];
        self.chunk_s = 0.0;
    }

    /// One scalar Joseph update with row `h` over the N states, innovation `y` (before the
    /// corrections `dx` of earlier scalars) and variance `r`; accumulates the state correction
    /// into `dx`.
    fn scalar_update(&mut self, h: &[f64; N], y: f64, r: f64, dx: &mut [f64; N]) {
        let p = &mut self.p.data.0; // symmetric: columns read as rows
        let c: [f64; N] = std::array::from_fn(|i| (0..N).map(|k| p[i][k] * h[k]).sum());
        let s = (0..N).map(|k| h[k] * c[k]).sum::<f64>() + r;
        if s.is_nan() || s <= 0.0 {
            return;
        }
        let innovation = y - (0..N).map(|k| h[k] * dx[k]).sum::<f64>();
        if innovation * innovation > INNOVATION_GATE_SIGMA * INNOVATION_GATE_SIGMA * s {
            self.rejected += 1;
            return;
        }
        let k: [f64; N] = c.map(|x| x / s);
        for i in 0..N {
            dx[i] += k[i] * innovation;
        }
        // (I − khᵀ)P(I − khᵀ)ᵀ + r kkᵀ = P − kcᵀ − ckᵀ + s kkᵀ.
        for i in 0..N {
            for j in i..N {
                let v = p[i][j] - k[i] * c[j] - c[i] * k[j] + s * k[i] * k[j];
                p[i][j] = v;
                p[j][i] = v;
            }
        }
    }

    /// The row over the N states of a tracker measurement with attitude row `h`.
    fn row(h: &Vector3<f64>) -> [f64; N] {
        let mut v = [0.0; N];
        for i in 0..3 {
            v[IDX_THETA[i]] = h[i];
            if Self::CALIBRATION {
                v[IDX_TRK0 + i] = h[i];
            }
        }
        v
    }

    /// Folds an error estimate into the state.
    fn apply(&mut self, dx: &[f64; N]) {
        let dtheta = Vector3::new(dx[IDX_THETA[0]], dx[IDX_THETA[1]], dx[IDX_THETA[2]]);
        self.q = Quat::from_unit(&(self.q.to_unit() * rotation_arcsec(&dtheta)));
        for i in 0..3 {
            self.bias[i] += dx[IDX_BIAS[i]];
        }
        if Self::CALIBRATION {
            for i in 0..3 {
                self.scale_factor[i] += dx[IDX_SF0 + i];
                self.tracker[i] += dx[IDX_TRK0 + i];
            }
            for n in 0..6 {
                self.misalignment[n] += dx[IDX_MIS0 + n];
            }
        }
    }

    /// The tracker frame → inertial estimate.
    fn tracker_frame(&self) -> UnitQuaternion<f64> {
        if Self::CALIBRATION {
            self.q.to_unit() * rotation_arcsec(&self.tracker)
        } else {
            self.q.to_unit()
        }
    }

    /// Updates with a gimballed measurement (ε, γ in rad) of the star at inertial unit `s`.
    pub fn update_star(&mut self, model: &EkfModel, s: &Vector3<f64>, eps_m: f64, gamma_m: f64) {
        self.flush();
        let a = self.tracker_frame().inverse_transform_vector(s);
        let (eps, gamma) = gimbal_angles(&a);
        let (se, ce) = eps.sin_cos();
        let (sg, cg) = gamma.sin_cos();
        let e_eps = Vector3::new(ce, -se * sg, se * cg);
        let e_gamma = Vector3::new(0.0, cg, sg);
        let h_eps = e_eps.cross(&a);
        let h_gamma = e_gamma.cross(&a) / ce;
        let y_eps = (eps_m - eps) * ARCSEC_PER_RAD;
        let d = gamma_m - gamma;
        let y_gamma =
            (d - std::f64::consts::TAU * (d / std::f64::consts::TAU).round()) * ARCSEC_PER_RAD;
        let extra = model.extra_variance_arcsec2;
        let r_eps = model.noise_cross_scan_arcsec.powi(2) + extra;
        let r_gamma = (model.noise_along_scan_arcsec.powi(2) + extra) / (ce * ce)
            + model.encoder_sigma_arcsec.powi(2);
        let mut dx = [0.0; N];
        self.scalar_update(&Self::row(&h_eps), y_eps, r_eps, &mut dx);
        self.scalar_update(&Self::row(&h_gamma), y_gamma, r_gamma, &mut dx);
        self.apply(&dx);
    }

    /// Updates with head `head`'s measured attitude (head → inertial).
    pub fn update_head(
        &mut self,
        model: &EkfModel,
        head: &HeadFrame,
        measured: &UnitQuaternion<f64>,
    ) {
        self.flush();
        let predicted = self.tracker_frame() * head_mount(head);
        let residual = rotation_vector(&(predicted.inverse() * measured)) * ARCSEC_PER_RAD;
        let sig = [
            head.nea_cross_arcsec,
            head.nea_cross_arcsec,
            head.nea_roll_arcsec,
        ];
        let mut dx = [0.0; N];
        for i in 0..3 {
            let r = sig[i] * sig[i] + model.extra_variance_arcsec2;
            self.scalar_update(&Self::row(&head.axes[i]), residual[i], r, &mut dx);
        }
        self.apply(&dx);
    }
}

#[cfg(test)]
mod tests {
    //! The filter's discretisation against independent computations: the covariance
    //! analysis' closed-form Φ, Q (κ = −1, the physical sign), a Van Loan matrix exponential
    //! at a general body rate, and noise-free propagation against the truth.
    use super::*;
    use crate::covariance::dynamics::Dynamics;
    use crate::gyro::GyroModel;
    use crate::orbit::Orbit;
    use crate::simulation::truth::{TrackerTruth, TrueManeuver, TruthModel};
    use rand::SeedableRng;

    fn model(sv: f64, su: f64, walks: f64) -> EkfModel {
        EkfModel {
            sigma_v: sv,
            sigma_u: su,
            scale_factor_walk: walks,
            misalignment_walk: 2.0 * walks,
            tracker_walk: 0.5 * walks,
            noise_cross_scan_arcsec: 3.0,
            noise_along_scan_arcsec: 3.0,
            encoder_sigma_arcsec: 0.0,
            extra_variance_arcsec2: 0.0,
            heads: vec![],
        }
    }

    /// Entry-wise on the correlation scale √(B_ii B_jj), as the covariance module's own check.
    fn close<const N: usize>(a: &SMatrix<f64, N, N>, b: &SMatrix<f64, N, N>, tol: f64) -> bool {
        (0..N).all(|i| {
            (0..N).all(|j| {
                let scale = (b[(i, i)] * b[(j, j)]).sqrt().max(1e-300);
                (a[(i, j)] - b[(i, j)]).abs() <= tol * scale
            })
        })
    }

    /// The 6-state Φ and Q at the orbit rate (0, ω₀, 0) against the covariance analysis'
    /// closed forms with the physical coupling sign κ = −1 (1e-9 on the correlation scale for
    /// rotations up to 0.044 rad, four times a propagation chunk), and different from κ = +1 — the sign follows from
    /// the gyro rate, not from a choice.
    #[test]
    fn transition_is_the_closed_form_with_the_physical_sign() {
        for (w0, t) in [(7.2921e-5, 600.0), (1.1e-3, 50.0), (1.1e-3, 5.0)] {
            let ekf = Ekf::<6>::new(
                &model(0.1, 1e-4, 0.0),
                UnitQuaternion::identity(),
                SMatrix::zeros(),
            );
            let (phi_rows, q) = ekf.transition(&[0.0, w0, 0.0], t);
            let mut phi = SMatrix::<f64, 6, 6>::identity();
            for i in 0..3 {
                for c in 0..6 {
                    phi[(IDX_THETA[i], c)] = phi_rows[i][c];
                }
            }
            for (kappa, equal) in [(-1.0, true), (1.0, false)] {
                let d = Dynamics {
                    sigma_v: 0.1,
                    sigma_u: 1e-4,
                    orbit_rate_rad_s: w0,
                    coupling_sign: kappa,
                };
                let phi_ref = d.transition(t).matrix();
                let q_ref = d.process_noise(t).matrix();
                let phi_ok = (phi - phi_ref).abs().max() < 1e-12 * phi_ref.abs().max();
                assert_eq!(phi_ok, equal, "Φ, κ = {kappa}, ω₀T = {}", w0 * t);
                if equal {
                    let worst = (0..6)
                        .flat_map(|i| (0..6).map(move |j| (i, j)))
                        .map(|(i, j)| {
                            (q[(i, j)] - q_ref[(i, j)]).abs()
                                / (q_ref[(i, i)] * q_ref[(j, j)]).sqrt()
                        })
                        .fold(0.0, f64::max);
                    assert!(worst < 1e-9, "Q at ω₀T = {}: {worst:e}", w0 * t);
                }
            }
        }
    }

    /// The 18-state Φ and Q at a general body rate (a manoeuvre about a tilted axis plus the
    /// orbit rate) against Van Loan's method, exp([[−F, W], [0, Fᵀ]]h) on the 36×36 block
    /// (nalgebra's Padé exponential): 1e-8 on the correlation scale.
    #[test]
    fn calibration_transition_matches_van_loan() {
        let omega = [0.004, -0.011, 0.007];
        let h = 3.0;
        let m = model(0.1, 1e-4, 0.05);
        let ekf = Ekf::<18>::new(&m, UnitQuaternion::identity(), SMatrix::zeros());
        let (rows, q) = ekf.transition(&omega, h);
        let f3 = Ekf::<18>::f_theta(&omega);
        let mut f = SMatrix::<f64, 18, 18>::zeros();
        for i in 0..3 {
            for c in 0..18 {
                f[(IDX_THETA[i], c)] = f3[i][c];
            }
        }
        let w = SMatrix::<f64, 18, 18>::from_diagonal(&ekf.density);
        let mut big = SMatrix::<f64, 36, 36>::zeros();
        for i in 0..18 {
            for j in 0..18 {
                big[(i, j)] = -f[(i, j)] * h;
                big[(i, j + 18)] = w[(i, j)] * h;
                big[(i + 18, j + 18)] = f[(j, i)] * h;
            }
        }
        let e = big.exp();
        let e12 = e.fixed_view::<18, 18>(0, 18).into_owned();
        let phi_ref = e.fixed_view::<18, 18>(18, 18).transpose();
        let q_ref = phi_ref * e12;
        let mut phi = SMatrix::<f64, 18, 18>::identity();
        for i in 0..3 {
            for c in 0..18 {
                phi[(IDX_THETA[i], c)] = rows[i][c];
            }
        }
        assert!((phi - phi_ref).abs().max() < 1e-10 * phi_ref.abs().max());
        assert!(close(&q, &q_ref, 1e-8));
    }

    /// Noise-free gyros through three manoeuvres (both senses, 10 Hz samples, 5000 s of LEO):
    /// the filter's propagated attitude stays on the truth to 1e-3″ (the two-sample coning
    /// correction leaves an error of order h⁴; applied across the start of the −5°/s roll it
    /// would add 0.016″, and without it a 5°/s turn leaves ~0.1″).
    #[test]
    fn noise_free_propagation_follows_the_truth() {
        let orbit = Orbit::circular(7178.0, 98.6, 30.0);
        let maneuvers = vec![
            TrueManeuver {
                start_s: 1000.0,
                end_s: 1360.0,
                axis: 1,
                rate_rad_s: 1f64.to_radians(),
            },
            TrueManeuver {
                start_s: 2000.0,
                end_s: 2072.0,
                axis: 0,
                rate_rad_s: -5f64.to_radians(),
            },
            TrueManeuver {
                start_s: 3000.0,
                end_s: 3900.0,
                axis: 2,
                rate_rad_s: 0.4f64.to_radians(),
            },
        ];
        let truth_model = TruthModel {
            orbit,
            gyro: GyroModel::new(0.0, 0.0),
            maneuvers: maneuvers.clone(),
            calibration: None,
            tracker: TrackerTruth {
                noise_cross_scan_arcsec: 0.0,
                noise_along_scan_arcsec: 0.0,
                encoder: None,
                boresight_deg: 0.0,
                heads: vec![],
            },
            orbital_aberration: false,
        };
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
        let mut truth = truth_model.start(0.0, &mut rng);
        let mut ekf = Ekf::<6>::new(&model(0.0, 0.0, 0.0), truth.q.to_unit(), SMatrix::zeros());
        let h = 0.1;
        let mut worst = 0.0f64;
        for k in 0..(5000.0 / h) as usize {
            let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
            let d = truth.step(&truth_model, t0, t1, &mut rng);
            ekf.propagate(&d, h);
            let e = rotation_vector(&(ekf.q.to_unit().inverse() * truth.q.to_unit())).norm();
            worst = worst.max(e * ARCSEC_PER_RAD);
        }
        assert!(worst < 1e-3, "{worst}″");
    }
}
