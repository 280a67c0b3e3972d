//! Error dynamics of the attitude + gyro-bias state between sightings: the exact transition
//! Φ(T) and process-noise covariance Q(T) in closed form (spec §5), and a Van Loan
//! matrix-exponential evaluation of the same Q used to check it.
//!
//! State x = (δθ₁, δb₁, δθ₂, δb₂, δθ₃, δb₃) — roll, pitch, yaw attitude error (arcsec) each
//! followed by its gyro-bias error (arcsec/s) — in the report's order ([`IDX_THETA`],
//! [`IDX_BIAS`]). In the rotating orbit frame r (spec §2), δθ̇ = −ω×δθ − δb − v with the frame's
//! rate ω = (0, −κω₀, 0):
//!
//!   δθ̇₁ = κω₀δθ₃ − δb₁ − v₁,  δθ̇₂ = −δb₂ − v₂,  δθ̇₃ = −κω₀δθ₁ − δb₃ − v₃,  δḃᵢ = uᵢ,
//!
//! v and u white with densities σ_v², σ_u² per axis.
//!
//! **The sign κ (spec §5 and its erratum).** The spec's r-frame has y_r = +orbit normal h, so it
//! turns at +ω₀ about y_r: κ = [`PHYSICAL_COUPLING_SIGN`] = −1, the sign of every corrected
//! computation. The report's §3.3.1 writes κ = +1 ([`REPORT_FRAME_COUPLING_SIGN`]), which
//! belongs to its own frame with y = −h (its kinematics ω₂ = θ̇₂ − ω₀); earlier versions of the
//! spec copied it. The per-axis σ of a single gimbal in the scan plane do not depend on the sign
//! (negating θ₂, b₂, θ₃, b₃ maps κ → −κ and leaves the measurement rows of spec §5 unchanged up
//! to the sign of the cross-scan row; tested); everything else does. The 1974-fidelity mode
//! (`seed1974.rs`) keeps the report's arithmetic as printed.
//!
//! Closed forms, with x = ω₀T, c = cos x, s = sin x, p = s/ω₀, q = (1 − c)/ω₀:
//!
//! - Φ: θ₁ ← cθ₁ + κsθ₃ − p b₁ − κq b₃; θ₃ ← −κsθ₁ + cθ₃ + κq b₁ − p b₃; θ₂ ← θ₂ − T b₂.
//! - Q (derived from the same dynamics; the σ_v part is rotation-invariant):
//!   Q_θ₁θ₁ = Q_θ₃θ₃ = σ_v²T + 2σ_u²(T − s/ω₀)/ω₀², Q_θ₁θ₃ = 0,
//!   Q_θ₁b₁ = Q_θ₃b₃ = −σ_u²(1 − c)/ω₀², Q_θ₁b₃ = −κσ_u²(T − s/ω₀)/ω₀ = −Q_θ₃b₁,
//!   Q_θ₂θ₂ = σ_v²T + σ_u²T³/3, Q_θ₂b₂ = −σ_u²T²/2, Q_bᵢbᵢ = σ_u²T.
//!
//! The differences (1 − c), (x − sin x) are evaluated without cancellation (half-angle form and
//! a series for small x), so the forms hold to rounding from ω₀T = 0 to many orbits.

use nalgebra::{SMatrix, SVector};

/// The physical κ with the spec's r-frame (y_r = +orbit normal): −1, the sign of every
/// corrected computation (see the module doc).
pub const PHYSICAL_COUPLING_SIGN: f64 = -1.0;

/// The κ the report's §3.3.1 writes, +1: physical in its frame (y = −h), wrong in the spec's.
/// Kept for the tests that show what the wrong sign does.
pub const REPORT_FRAME_COUPLING_SIGN: f64 = 1.0;

/// State indices of the attitude errors δθ₁, δθ₂, δθ₃ (report order).
pub const IDX_THETA: [usize; 3] = [0, 2, 4];
/// State indices of the bias errors δb₁, δb₂, δb₃ (report order).
pub const IDX_BIAS: [usize; 3] = [1, 3, 5];

/// A 6×6 matrix over the state.
pub type Mat6 = SMatrix<f64, 6, 6>;
/// A 6-vector over the state.
pub type Vec6 = SVector<f64, 6>;

/// (1 − cos x)/x², accurate for every x (→ ½).
pub fn one_minus_cos_over_x2(x: f64) -> f64 {
    let h = 0.5 * x;
    if h.abs() < 1e-8 {
        0.5
    } else {
        let s = h.sin() / h;
        0.5 * s * s
    }
}

/// (x − sin x)/x³, accurate for every x (→ 1/6).
pub fn x_minus_sin_over_x3(x: f64) -> f64 {
    if x.abs() < 0.25 {
        // Taylor series; the first omitted term is below 1e-17 relative at |x| = 0.25.
        let y = x * x;
        1.0 / 6.0
            - y * (1.0 / 120.0
                - y * (1.0 / 5040.0
                    - y * (1.0 / 362_880.0 - y * (1.0 / 39_916_800.0 - y / 6_227_020_800.0))))
    } else {
        (x - x.sin()) / (x * x * x)
    }
}

/// sin(x)/x, accurate for every x (→ 1).
pub fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-8 { 1.0 } else { x.sin() / x }
}

/// The continuous-time model: gyro noise densities, orbit rate and coupling sign.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dynamics {
    /// σ_v, arcsec/s^½.
    pub sigma_v: f64,
    /// σ_u, arcsec/s^{3/2}.
    pub sigma_u: f64,
    /// Orbit rate ω₀, rad/s.
    pub orbit_rate_rad_s: f64,
    /// κ, ±1.
    pub coupling_sign: f64,
}

/// Φ(T) in factored form (only its non-trivial entries).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// Interval T, s.
    pub dt_s: f64,
    /// cos ω₀T.
    pub c: f64,
    /// κ sin ω₀T.
    pub ks: f64,
    /// sin(ω₀T)/ω₀, s.
    pub p: f64,
    /// κ(1 − cos ω₀T)/ω₀, s.
    pub kq: f64,
}

impl Transition {
    /// The identity (T = 0).
    pub const IDENTITY: Transition = Transition {
        dt_s: 0.0,
        c: 1.0,
        ks: 0.0,
        p: 0.0,
        kq: 0.0,
    };

    /// Φ as a dense matrix.
    pub fn matrix(&self) -> Mat6 {
        let mut f = Mat6::identity();
        f[(0, 0)] = self.c;
        f[(0, 4)] = self.ks;
        f[(0, 1)] = -self.p;
        f[(0, 5)] = -self.kq;
        f[(4, 0)] = -self.ks;
        f[(4, 4)] = self.c;
        f[(4, 1)] = self.kq;
        f[(4, 5)] = -self.p;
        f[(2, 3)] = -self.dt_s;
        f
    }

    /// Φx.
    #[inline]
    pub fn apply(&self, x: &Vec6) -> Vec6 {
        let mut y = *x;
        y[0] = self.c * x[0] + self.ks * x[4] - self.p * x[1] - self.kq * x[5];
        y[4] = -self.ks * x[0] + self.c * x[4] + self.kq * x[1] - self.p * x[5];
        y[2] = x[2] - self.dt_s * x[3];
        y
    }

    /// The attitude rows of Φ: `rows[i]` holds the coefficients of (θ₁, b₁, θ₂, b₂, θ₃, b₃)
    /// in the propagated θᵢ.
    pub fn theta_rows(&self) -> [[f64; 6]; 3] {
        [
            [self.c, -self.p, 0.0, 0.0, self.ks, -self.kq],
            [0.0, 0.0, 1.0, -self.dt_s, 0.0, 0.0],
            [-self.ks, self.kq, 0.0, 0.0, self.c, -self.p],
        ]
    }
}

/// Q(T) by its distinct entries (the rest are zero or follow by symmetry).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProcessNoise {
    /// Q_θ₁θ₁ = Q_θ₃θ₃.
    pub roll_yaw_theta: f64,
    /// Q_θ₁b₁ = Q_θ₃b₃.
    pub roll_yaw_theta_bias: f64,
    /// Q_θ₁b₃ = −Q_θ₃b₁.
    pub roll_theta_yaw_bias: f64,
    /// Q_θ₂θ₂.
    pub pitch_theta: f64,
    /// Q_θ₂b₂.
    pub pitch_theta_bias: f64,
    /// Q_bᵢbᵢ.
    pub bias: f64,
}

impl ProcessNoise {
    /// Zero noise (T = 0).
    pub const ZERO: ProcessNoise = ProcessNoise {
        roll_yaw_theta: 0.0,
        roll_yaw_theta_bias: 0.0,
        roll_theta_yaw_bias: 0.0,
        pitch_theta: 0.0,
        pitch_theta_bias: 0.0,
        bias: 0.0,
    };

    /// Q as a dense symmetric matrix.
    pub fn matrix(&self) -> Mat6 {
        let mut q = Mat6::zeros();
        q[(0, 0)] = self.roll_yaw_theta;
        q[(4, 4)] = self.roll_yaw_theta;
        q[(0, 1)] = self.roll_yaw_theta_bias;
        q[(4, 5)] = self.roll_yaw_theta_bias;
        q[(0, 5)] = self.roll_theta_yaw_bias;
        q[(1, 4)] = -self.roll_theta_yaw_bias;
        q[(2, 2)] = self.pitch_theta;
        q[(2, 3)] = self.pitch_theta_bias;
        for i in [1, 3, 5] {
            q[(i, i)] = self.bias;
        }
        for i in 0..6 {
            for j in 0..i {
                q[(i, j)] = q[(j, i)];
            }
        }
        q
    }

    /// Q_θᵢθᵢ for axis i (0 roll, 1 pitch, 2 yaw).
    #[inline]
    pub fn theta_variance(&self, axis: usize) -> f64 {
        if axis == 1 {
            self.pitch_theta
        } else {
            self.roll_yaw_theta
        }
    }
}

impl Dynamics {
    /// Φ(T).
    pub fn transition(&self, dt_s: f64) -> Transition {
        if dt_s == 0.0 {
            return Transition::IDENTITY;
        }
        let w = self.orbit_rate_rad_s;
        let x = w * dt_s;
        let k = self.coupling_sign;
        Transition {
            dt_s,
            c: x.cos(),
            ks: k * x.sin(),
            p: dt_s * sinc(x),
            kq: k * dt_s * x * one_minus_cos_over_x2(x),
        }
    }

    /// Q(T), the exact discrete process noise of the interval.
    pub fn process_noise(&self, dt_s: f64) -> ProcessNoise {
        if dt_s == 0.0 {
            return ProcessNoise::ZERO;
        }
        let (v2, u2) = (self.sigma_v * self.sigma_v, self.sigma_u * self.sigma_u);
        let t = dt_s;
        let x = self.orbit_rate_rad_s * t;
        let g = x_minus_sin_over_x3(x); // (T − s/ω₀)/(ω₀²T³)
        let h = one_minus_cos_over_x2(x); // (1 − c)/(ω₀T)²
        ProcessNoise {
            roll_yaw_theta: v2 * t + 2.0 * u2 * t * t * t * g,
            roll_yaw_theta_bias: -u2 * t * t * h,
            roll_theta_yaw_bias: -self.coupling_sign * u2 * t * t * x * g,
            pitch_theta: v2 * t + u2 * t * t * t / 3.0,
            pitch_theta_bias: -0.5 * u2 * t * t,
            bias: u2 * t,
        }
    }

    /// The continuous-time system matrix F (ẋ = Fx + Gw).
    pub fn system_matrix(&self) -> Mat6 {
        let w = self.orbit_rate_rad_s * self.coupling_sign;
        let mut f = Mat6::zeros();
        f[(0, 4)] = w;
        f[(4, 0)] = -w;
        f[(0, 1)] = -1.0;
        f[(2, 3)] = -1.0;
        f[(4, 5)] = -1.0;
        f
    }

    /// The continuous noise density G·Q_c·Gᵀ (diag σ_v² on attitude, σ_u² on bias).
    pub fn noise_density(&self) -> Mat6 {
        let mut d = Mat6::zeros();
        for i in IDX_THETA {
            d[(i, i)] = self.sigma_v * self.sigma_v;
        }
        for i in IDX_BIAS {
            d[(i, i)] = self.sigma_u * self.sigma_u;
        }
        d
    }

    /// Φ(T) and Q(T) by Van Loan's method: exp([[−F, GQ_cGᵀ], [0, Fᵀ]]·T) = [[·, E₁₂], [0, E₂₂]]
    /// gives Φ = E₂₂ᵀ and Q = E₂₂ᵀE₁₂. The states are first scaled (bias × `scale_s`, a time
    /// of the order of T) to balance the block matrix, which the matrix exponential's error
    /// bound needs; the scaling is undone exactly afterwards. For checks, not for runs.
    pub fn van_loan(&self, dt_s: f64) -> (Mat6, Mat6) {
        let scale_s = dt_s.max(1e-300);
        // y = D x with D = diag(1, T, 1, T, 1, T): ẏ = (D F D⁻¹) y + D G w.
        let mut d = Mat6::identity();
        for i in IDX_BIAS {
            d[(i, i)] = scale_s;
        }
        let mut d_inv = Mat6::identity();
        for i in IDX_BIAS {
            d_inv[(i, i)] = 1.0 / scale_s;
        }
        let fs = d * self.system_matrix() * d_inv;
        let ws = d * self.noise_density() * d;
        let mut m = SMatrix::<f64, 12, 12>::zeros();
        for i in 0..6 {
            for j in 0..6 {
                m[(i, j)] = -fs[(i, j)] * dt_s;
                m[(i, j + 6)] = ws[(i, j)] * dt_s;
                m[(i + 6, j + 6)] = fs[(j, i)] * dt_s;
            }
        }
        let e = m.exp();
        let e12 = e.fixed_view::<6, 6>(0, 6).into_owned();
        let e22 = e.fixed_view::<6, 6>(6, 6).into_owned();
        let phi_s = e22.transpose();
        let q_s = phi_s * e12;
        (d_inv * phi_s * d, d_inv * q_s * d_inv)
    }
}

#[cfg(test)]
mod tests {
    //! The closed forms against the Van Loan matrix exponential (an independent computation
    //! of the same integrals) and against their small-angle limits.
    use super::*;

    fn dyn_(sv: f64, su: f64, w: f64, k: f64) -> Dynamics {
        Dynamics {
            sigma_v: sv,
            sigma_u: su,
            orbit_rate_rad_s: w,
            coupling_sign: k,
        }
    }

    /// |A_ij − B_ij| ≤ tol·√(B_ii B_jj) for every entry: each entry is compared on the scale of
    /// its own correlation (the natural, unit-free scale of a covariance entry).
    fn assert_cov_close(a: &Mat6, b: &Mat6, tol: f64, what: &str) {
        for i in 0..6 {
            for j in 0..6 {
                let scale = (b[(i, i)] * b[(j, j)]).sqrt();
                assert!(
                    (a[(i, j)] - b[(i, j)]).abs() <= tol * scale,
                    "{what}: entry ({i},{j}) closed form {:e} vs Van Loan {:e}",
                    a[(i, j)],
                    b[(i, j)]
                );
            }
        }
    }

    #[test]
    fn series_helpers_are_continuous_at_their_switch_points() {
        for x in [0.2499999, 0.25, 0.2500001, 1e-3, 1e-9] {
            let direct = (x - f64::sin(x)) / (x * x * x);
            if x > 0.1 {
                assert!((x_minus_sin_over_x3(x) - direct).abs() < 1e-13, "{x}");
            }
        }
        assert!((one_minus_cos_over_x2(2.0) - (1.0 - 2f64.cos()) / 4.0).abs() < 1e-16);
        assert_eq!(x_minus_sin_over_x3(0.0), 1.0 / 6.0);
    }

    /// Closed-form Q and Φ vs Van Loan, relative 1e-12 on the correlation scale, over GEO and
    /// LEO rates, intervals from 1 s to a day, both coupling signs, and noise ratios over
    /// six decades. 1e-12 leaves two orders of margin over the ~1e-14 rounding of a Padé
    /// matrix exponential of a balanced 12×12 matrix.
    #[test]
    fn process_noise_matches_van_loan_to_1e_12() {
        for &(w, label) in &[(7.2921e-5, "geo"), (1.1e-3, "leo")] {
            for &t in &[1.0, 60.0, 800.0, 5000.0, 86_400.0] {
                if w * t > 20.0 {
                    continue; // beyond a few orbits the Padé exponential itself degrades
                }
                for &(sv, su) in &[(0.115, 3.33e-5), (1e-3, 1e-2), (10.0, 1e-7)] {
                    for k in [1.0, -1.0] {
                        let d = dyn_(sv, su, w, k);
                        let (phi_vl, q_vl) = d.van_loan(t);
                        let q = d.process_noise(t).matrix();
                        assert_cov_close(&q, &q_vl, 1e-12, &format!("{label} T={t} σ=({sv},{su})"));
                        let phi = d.transition(t).matrix();
                        assert!(
                            (phi - phi_vl).abs().max() <= 1e-12 * phi.abs().max(),
                            "Φ {label} T={t}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn long_intervals_match_van_loan_through_substeps() {
        // Beyond the exponential's comfortable range, compose Van Loan over sub-intervals:
        // Q(a+b) = Φ(b)Q(a)Φ(b)ᵀ + Q(b). Checks the closed forms over many orbits.
        let d = dyn_(0.05, 1.6e-5, 1.1e-3, 1.0);
        let total = 86_400.0;
        let n = 64;
        let (phi_h, q_h) = d.van_loan(total / n as f64);
        let mut q = Mat6::zeros();
        for _ in 0..n {
            q = phi_h * q * phi_h.transpose() + q_h;
        }
        assert_cov_close(&d.process_noise(total).matrix(), &q, 1e-10, "leo day");
    }

    #[test]
    fn small_angle_limits_are_the_pitch_forms() {
        // ω₀ → 0: roll/yaw decouple and take the pitch (Farrenkopf) forms.
        let d = dyn_(0.1, 1e-4, 1e-12, 1.0);
        let q = d.process_noise(1000.0);
        assert!((q.roll_yaw_theta - q.pitch_theta).abs() <= 1e-12 * q.pitch_theta);
        assert!((q.roll_yaw_theta_bias - q.pitch_theta_bias).abs() <= 1e-12 * q.bias * 1000.0);
        let f = d.transition(1000.0);
        assert!((f.p - 1000.0).abs() < 1e-9 && f.kq.abs() < 1e-6);
    }

    #[test]
    fn transition_composes_and_apply_matches_matrix() {
        let d = dyn_(0.1, 1e-4, 7.29e-5, 1.0);
        let a = d.transition(700.0).matrix();
        let b = d.transition(1300.0).matrix();
        let ab = d.transition(2000.0).matrix();
        assert!((b * a - ab).abs().max() < 1e-12 * ab.abs().max());
        let x = Vec6::new(1.0, 2e-3, -3.0, 4e-3, 5.0, -6e-3);
        let f = d.transition(700.0);
        assert!((f.apply(&x) - a * x).abs().max() < 1e-15 * 10.0);
        let rows = f.theta_rows();
        for (i, &r) in IDX_THETA.iter().enumerate() {
            for j in 0..6 {
                assert_eq!(rows[i][j], a[(r, j)]);
            }
        }
    }
}
