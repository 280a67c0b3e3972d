//! The 18-state error model of the calibration filter: state layout, the continuous system
//! matrix F(t) at a body rate ω(t), the noise densities, and the numerical transition Φ and
//! process noise Q over an interval (RK4 on sub-steps), with the attitude rows of Φ(τ) and the
//! attitude variances of Q(τ) on the sub-step grid for the performance integrals.
//!
//! See the parent module for the model and its conventions.
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

use crate::covariance::dynamics::{IDX_BIAS, IDX_THETA};
use crate::units::{ARCSEC_PER_RAD, PER_PPM};
use nalgebra::{SMatrix, SVector};

/// Number of states.
pub const N: usize = 18;
/// An 18×18 matrix over the state.
pub type Mat18 = SMatrix<f64, N, N>;
/// An 18-vector over the state.
pub type Vec18 = SVector<f64, N>;

/// Indices of the gyro scale-factor errors δS₁, δS₂, δS₃ (ppm).
pub const IDX_SCALE_FACTOR: [usize; 3] = [6, 7, 8];
/// Indices of the gyro misalignments δM₁₂, δM₁₃, δM₂₁, δM₂₃, δM₃₁, δM₃₂ (arcsec).
pub const IDX_MISALIGNMENT: [usize; 6] = [9, 10, 11, 12, 13, 14];
/// (i, j) of each misalignment state, in [`IDX_MISALIGNMENT`] order: δMᵢⱼ puts rate about
/// axis j into the gyro of axis i (0 roll, 1 pitch, 2 yaw).
pub const MISALIGNMENT_ELEMENTS: [(usize, usize); 6] =
    [(0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)];
/// Indices of the tracker misalignment angles φ₁, φ₂, φ₃ (arcsec).
pub const IDX_TRACKER: [usize; 3] = [15, 16, 17];

/// Rate error in arcsec/s of a 1 ppm scale-factor error at 1 rad/s.
pub const ARCSEC_PER_S_PER_PPM_RAD_S: f64 = PER_PPM * ARCSEC_PER_RAD;

/// Display names of the 18 states.
pub const STATE_NAMES: [&str; N] = [
    "roll attitude",
    "roll gyro bias",
    "pitch attitude",
    "pitch gyro bias",
    "yaw attitude",
    "yaw gyro bias",
    "gyro scale factor, roll",
    "gyro scale factor, pitch",
    "gyro scale factor, yaw",
    "gyro misalignment M12 (pitch rate into roll gyro)",
    "gyro misalignment M13 (yaw rate into roll gyro)",
    "gyro misalignment M21 (roll rate into pitch gyro)",
    "gyro misalignment M23 (yaw rate into pitch gyro)",
    "gyro misalignment M31 (roll rate into yaw gyro)",
    "gyro misalignment M32 (pitch rate into yaw gyro)",
    "tracker misalignment, roll",
    "tracker misalignment, pitch",
    "tracker misalignment, yaw",
];

/// Unit of each state.
pub const STATE_UNITS: [&str; N] = [
    "arcsec", "arcsec/s", "arcsec", "arcsec/s", "arcsec", "arcsec/s", "ppm", "ppm", "ppm",
    "arcsec", "arcsec", "arcsec", "arcsec", "arcsec", "arcsec", "arcsec", "arcsec", "arcsec",
];

/// The independent process-noise sources, in [`ExtendedDynamics::noise_densities`] order.
pub const NOISE_SOURCES: usize = 5;

/// The continuous model of the calibration filter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtendedDynamics {
    /// Angle random walk σ_v, arcsec/s^½.
    pub sigma_v: f64,
    /// Rate random walk σ_u, arcsec/s^{3/2}.
    pub sigma_u: f64,
    /// Orbit rate ω₀, rad/s.
    pub orbit_rate_rad_s: f64,
    /// The roll/yaw coupling sign κ of [`crate::covariance::dynamics`].
    pub coupling_sign: f64,
    /// Scale-factor random walk, ppm/s^½.
    pub scale_factor_walk_ppm_per_sqrt_s: f64,
    /// Misalignment random walk, arcsec/s^½.
    pub misalignment_walk_arcsec_per_sqrt_s: f64,
    /// Tracker misalignment random walk, arcsec/s^½.
    pub tracker_walk_arcsec_per_sqrt_s: f64,
}

/// The axis unit vector (0 roll, 1 pitch, 2 yaw).
pub fn axis_vector(axis: usize) -> [f64; 3] {
    let mut a = [0.0; 3];
    a[axis] = 1.0;
    a
}

/// A rotation manoeuvre about a body axis, as the propagation needs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManeuverSegment {
    /// Start, s from the start of the run.
    pub start_s: f64,
    /// End, s.
    pub end_s: f64,
    /// Body axis (0 roll, 1 pitch, 2 yaw).
    pub axis: usize,
    /// Rate relative to the reference frame, rad/s.
    pub rate_rad_s: f64,
}

impl ExtendedDynamics {
    /// Body rate of the earth-pointing spacecraft in body (= r) components, rad/s:
    /// (0, −κω₀, 0): with the physical κ = −1, +ω₀ about y_r = +h (spec §2); κ = +1 is the
    /// report's pitch rate −ω₀ about its y axis (y = −h). It is the rate whose −ω×δθ term
    /// gives the κω₀ coupling of the 6-state dynamics.
    pub fn reference_rate_rad_s(&self) -> [f64; 3] {
        [0.0, -self.coupling_sign * self.orbit_rate_rad_s, 0.0]
    }

    /// Body rate at absolute time `t_s` during manoeuvre `m` (or the reference rate): the
    /// manoeuvre rate about its axis plus the reference rate seen in the rotated body,
    /// ω_b = ρa + C(φ)ω_r with C(φ) = cos φ I + (1 − cos φ)aaᵀ − sin φ[a×], φ = ρ(t − t₀).
    pub fn body_rate_rad_s(&self, maneuver: Option<&ManeuverSegment>, t_s: f64) -> [f64; 3] {
        let w = self.reference_rate_rad_s();
        let Some(m) = maneuver else { return w };
        let a = axis_vector(m.axis);
        let phi = m.rate_rad_s * (t_s - m.start_s);
        let (s, c) = phi.sin_cos();
        let adotw = a[0] * w[0] + a[1] * w[1] + a[2] * w[2];
        let axw = [
            a[1] * w[2] - a[2] * w[1],
            a[2] * w[0] - a[0] * w[2],
            a[0] * w[1] - a[1] * w[0],
        ];
        std::array::from_fn(|i| {
            m.rate_rad_s * a[i] + c * w[i] + (1.0 - c) * adotw * a[i] - s * axw[i]
        })
    }

    /// The attitude rows of F at body rate ω (the other rows are zero):
    /// δθ̇ = −ω×δθ − δb − (δS + δM)ω, as coefficients over the 18 states.
    pub fn theta_rows(omega: &[f64; 3]) -> [[f64; N]; 3] {
        let mut f = [[0.0; N]; 3];
        // −[ω×] = [[0, ω₃, −ω₂], [−ω₃, 0, ω₁], [ω₂, −ω₁, 0]].
        let neg_cross = [
            [0.0, omega[2], -omega[1]],
            [-omega[2], 0.0, omega[0]],
            [omega[1], -omega[0], 0.0],
        ];
        for i in 0..3 {
            for j in 0..3 {
                f[i][IDX_THETA[j]] = neg_cross[i][j];
            }
            f[i][IDX_BIAS[i]] = -1.0;
            f[i][IDX_SCALE_FACTOR[i]] = -ARCSEC_PER_S_PER_PPM_RAD_S * omega[i];
        }
        for (n, &(i, j)) in MISALIGNMENT_ELEMENTS.iter().enumerate() {
            // δMᵢⱼ [arcsec] × ωⱼ [rad/s] = rate error in arcsec/s.
            f[i][IDX_MISALIGNMENT[n]] = -omega[j];
        }
        f
    }

    /// The dense system matrix F at body rate ω.
    #[cfg_attr(not(feature = "internals"), allow(dead_code))] // checked by the integration tests
    pub fn system_matrix(omega: &[f64; 3]) -> Mat18 {
        let rows = Self::theta_rows(omega);
        let mut f = Mat18::zeros();
        for i in 0..3 {
            for k in 0..N {
                f[(IDX_THETA[i], k)] = rows[i][k];
            }
        }
        f
    }

    /// The diagonal noise densities of the five independent sources, in order: gyro angle
    /// random walk (σ_v² on attitude), rate random walk (σ_u² on bias), scale-factor walk,
    /// misalignment walk, tracker misalignment walk.
    pub fn noise_densities(&self) -> [[f64; N]; NOISE_SOURCES] {
        let mut w = [[0.0; N]; NOISE_SOURCES];
        for i in 0..3 {
            w[0][IDX_THETA[i]] = self.sigma_v * self.sigma_v;
            w[1][IDX_BIAS[i]] = self.sigma_u * self.sigma_u;
            w[2][IDX_SCALE_FACTOR[i]] = self.scale_factor_walk_ppm_per_sqrt_s.powi(2);
            w[4][IDX_TRACKER[i]] = self.tracker_walk_arcsec_per_sqrt_s.powi(2);
        }
        for &k in &IDX_MISALIGNMENT {
            w[3][k] = self.misalignment_walk_arcsec_per_sqrt_s.powi(2);
        }
        w
    }
}

/// The propagation of one sub-step grid point: attitude rows of Φ(τ) and attitude variances of
/// each source's Q(τ).
#[derive(Debug, Clone, PartialEq)]
pub struct GridPoint {
    /// Time from the start of the interval, s.
    pub tau_s: f64,
    /// Rows θ₁, θ₂, θ₃ of Φ(τ).
    pub phi_theta: [[f64; N]; 3],
    /// Q(τ)_θᵢθᵢ per noise source.
    pub q_theta: [[f64; 3]; NOISE_SOURCES],
}

/// One piece of an interval with a uniform sub-step (Simpson-ready when its step count is
/// even).
#[derive(Debug, Clone, PartialEq)]
pub struct GridSegment {
    /// Grid points, the first at the segment start.
    pub points: Vec<GridPoint>,
}

/// Φ and the per-source Q of one interval, with its sub-step grid.
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalModel {
    /// Length, s.
    pub dt_s: f64,
    /// Φ(dt).
    pub phi: Mat18,
    /// The attitude rows of Φ(dt) (the others are the identity's).
    pub phi_theta: [[f64; N]; 3],
    /// Q(dt) of each noise source.
    pub q: [Mat18; NOISE_SOURCES],
    /// The grid, segment by segment.
    pub segments: Vec<GridSegment>,
}

/// ΦPΦᵀ for Φ = identity except its attitude rows `rows`.
pub fn propagate_sparse(p: &Mat18, rows: &[[f64; N]; 3]) -> Mat18 {
    let mut b = *p;
    for i in 0..3 {
        for c in 0..N {
            let mut s = 0.0;
            for k in 0..N {
                s += rows[i][k] * p[(k, c)];
            }
            b[(IDX_THETA[i], c)] = s;
        }
    }
    let mut out = b;
    for j in 0..3 {
        for r in 0..N {
            let mut s = 0.0;
            for k in 0..N {
                s += b[(r, k)] * rows[j][k];
            }
            out[(r, IDX_THETA[j])] = s;
        }
    }
    out
}

/// ΦX for Φ = identity except its attitude rows `rows`.
pub fn left_multiply_sparse(x: &Mat18, rows: &[[f64; N]; 3]) -> Mat18 {
    let mut out = *x;
    for i in 0..3 {
        for c in 0..N {
            let mut s = 0.0;
            for k in 0..N {
                s += rows[i][k] * x[(k, c)];
            }
            out[(IDX_THETA[i], c)] = s;
        }
    }
    out
}

impl IntervalModel {
    /// Q(dt) of all sources together.
    pub fn q_total(&self) -> Mat18 {
        self.q.iter().fold(Mat18::zeros(), |a, q| a + q)
    }
}

/// Largest rotation per RK4 sub-step, rad (local error ~ x⁵/120 ≈ 1e-14 relative; a full
/// turn takes ~1600 steps).
pub const MAX_STEP_ANGLE_RAD: f64 = 0.004;
/// Fewest sub-steps per segment (even, for Simpson).
pub const MIN_STEPS: usize = 8;

/// A dense 18×18 array (row-major), the working form of the integration.
type Arr = [[f64; N]; N];
/// The attitude rows of Φ (the other rows of Φ are those of the identity: only the attitude
/// has dynamics).
type Rows = [[f64; N]; 3];

/// The sparse attitude rows of F: (column, coefficient) of the non-zero entries.
fn sparse_rows(omega: &[f64; 3]) -> [Vec<(usize, f64)>; 3] {
    let rows = ExtendedDynamics::theta_rows(omega);
    std::array::from_fn(|i| {
        (0..N)
            .filter(|&k| rows[i][k] != 0.0)
            .map(|k| (k, rows[i][k]))
            .collect()
    })
}

/// (F·X) restricted to its attitude rows, for X given by a row accessor.
#[inline]
fn f_rows(f: &[Vec<(usize, f64)>; 3], x: impl Fn(usize, usize) -> f64) -> Rows {
    let mut y = [[0.0; N]; 3];
    for i in 0..3 {
        for &(k, a) in &f[i] {
            for col in 0..N {
                y[i][col] += a * x(k, col);
            }
        }
    }
    y
}

/// The state of the integration: attitude rows of Φ and the Q of every source.
#[derive(Clone)]
struct State {
    phi: Rows,
    q: [Arr; NOISE_SOURCES],
}

/// Φ entry (k, col) from its attitude rows.
#[inline]
fn phi_entry(phi: &Rows, k: usize, col: usize) -> f64 {
    match k {
        0 => phi[0][col],
        2 => phi[1][col],
        4 => phi[2][col],
        _ => f64::from(u8::from(k == col)),
    }
}

/// dΦ = FΦ (attitude rows) and dQ = FQ + QFᵀ + W (attitude rows/columns and the diagonal W).
struct Deriv {
    phi: Rows,
    /// (FQ) attitude rows per source.
    fq: [Rows; NOISE_SOURCES],
}

fn derivative(f: &[Vec<(usize, f64)>; 3], st: &State) -> Deriv {
    Deriv {
        phi: f_rows(f, |k, c| phi_entry(&st.phi, k, c)),
        fq: std::array::from_fn(|s| f_rows(f, |k, c| st.q[s][k][c])),
    }
}

/// st + h·d (with the noise densities `w`).
fn step_state(st: &State, d: &Deriv, w: &[[f64; N]; NOISE_SOURCES], h: f64) -> State {
    let mut out = st.clone();
    axpy_deriv(&mut out, d, w, h);
    out
}

/// st += h·d.
fn axpy_deriv(st: &mut State, d: &Deriv, w: &[[f64; N]; NOISE_SOURCES], h: f64) {
    for i in 0..3 {
        for c in 0..N {
            st.phi[i][c] += h * d.phi[i][c];
        }
    }
    for s in 0..NOISE_SOURCES {
        let q = &mut st.q[s];
        let a = &d.fq[s];
        for i in 0..3 {
            let r = IDX_THETA[i];
            for c in 0..N {
                q[r][c] += h * a[i][c];
                q[c][r] += h * a[i][c];
            }
        }
        for k in 0..N {
            q[k][k] += h * w[s][k];
        }
    }
}

fn grid_point(tau_s: f64, st: &State) -> GridPoint {
    GridPoint {
        tau_s,
        phi_theta: st.phi,
        q_theta: std::array::from_fn(|s| {
            std::array::from_fn(|i| st.q[s][IDX_THETA[i]][IDX_THETA[i]])
        }),
    }
}

impl ExtendedDynamics {
    /// Φ and Q over [t0, t1] (absolute times), integrated with RK4 on uniform sub-steps in
    /// each piece between manoeuvre boundaries (`maneuvers` sorted, non-overlapping).
    pub fn interval(&self, t0_s: f64, t1_s: f64, maneuvers: &[ManeuverSegment]) -> IntervalModel {
        let w = self.noise_densities();
        let mut st = State {
            phi: std::array::from_fn(|i| {
                std::array::from_fn(|c| f64::from(u8::from(c == IDX_THETA[i])))
            }),
            q: [[[0.0; N]; N]; NOISE_SOURCES],
        };
        let mut segments = Vec::new();
        let mut cuts = vec![t0_s];
        for m in maneuvers {
            for b in [m.start_s, m.end_s] {
                if b > t0_s && b < t1_s {
                    cuts.push(b);
                }
            }
        }
        cuts.push(t1_s);
        for piece in cuts.windows(2) {
            let (a, b) = (piece[0], piece[1]);
            if b <= a {
                continue;
            }
            let mid = 0.5 * (a + b);
            let man = maneuvers.iter().find(|m| mid > m.start_s && mid < m.end_s);
            let rate = man.map_or(0.0, |m| m.rate_rad_s.abs()) + self.orbit_rate_rad_s.abs();
            let mut n = ((rate * (b - a)) / MAX_STEP_ANGLE_RAD).ceil() as usize;
            n = n.max(MIN_STEPS);
            n += n % 2;
            let h = (b - a) / n as f64;
            let mut points = Vec::with_capacity(n + 1);
            points.push(grid_point(a - t0_s, &st));
            // A constant-rate piece has one F for every stage.
            let fixed = man
                .is_none()
                .then(|| sparse_rows(&self.reference_rate_rad_s()));
            for j in 0..n {
                let t = a + j as f64 * h;
                let f_at = |tt: f64| match &fixed {
                    Some(f) => f.clone(),
                    None => sparse_rows(&self.body_rate_rad_s(man, tt)),
                };
                let (f1, f2, f3) = (f_at(t), f_at(t + 0.5 * h), f_at(t + h));
                let k1 = derivative(&f1, &st);
                let k2 = derivative(&f2, &step_state(&st, &k1, &w, 0.5 * h));
                let k3 = derivative(&f2, &step_state(&st, &k2, &w, 0.5 * h));
                let k4 = derivative(&f3, &step_state(&st, &k3, &w, h));
                // W is constant: its four stage terms sum to h·W, added once.
                axpy_deriv(&mut st, &k1, &[[0.0; N]; NOISE_SOURCES], h / 6.0);
                axpy_deriv(&mut st, &k2, &[[0.0; N]; NOISE_SOURCES], h / 3.0);
                axpy_deriv(&mut st, &k3, &[[0.0; N]; NOISE_SOURCES], h / 3.0);
                axpy_deriv(&mut st, &k4, &w, h / 6.0);
                for s in 0..NOISE_SOURCES {
                    for k in 0..N {
                        st.q[s][k][k] += h * (5.0 / 6.0) * w[s][k];
                    }
                }
                let tau = if j + 1 == n { b - t0_s } else { t + h - t0_s };
                points.push(grid_point(tau, &st));
            }
            segments.push(GridSegment { points });
        }
        let mut phi = Mat18::identity();
        for i in 0..3 {
            for c in 0..N {
                phi[(IDX_THETA[i], c)] = st.phi[i][c];
            }
        }
        IntervalModel {
            dt_s: t1_s - t0_s,
            phi,
            phi_theta: st.phi,
            q: std::array::from_fn(|s| {
                Mat18::from_fn(|r, c| 0.5 * (st.q[s][r][c] + st.q[s][c][r]))
            }),
            segments,
        }
    }
}
