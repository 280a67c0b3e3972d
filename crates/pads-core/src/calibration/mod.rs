//! In-flight calibration: an extended covariance analysis with gyro scale factors, gyro
//! misalignments and the tracker misalignment as filter states (report §2.1: "in-flight
//! calibration may be utilized to determine compensation for systematic errors").
//!
//! # State (18, this order)
//!
//! | index | state | unit |
//! |---|---|---|
//! | 0–5 | δθ₁, δb₁, δθ₂, δb₂, δθ₃, δb₃ — the 6 states of [`crate::covariance`], same order and signs | arcsec, arcsec/s |
//! | 6–8 | δS₁, δS₂, δS₃ — gyro scale-factor errors (diagonal of the gyro input-axis matrix) | ppm |
//! | 9–14 | δM₁₂, δM₁₃, δM₂₁, δM₂₃, δM₃₁, δM₃₂ — gyro misalignments (its off-diagonal elements; δMᵢⱼ puts rate about axis j into gyro i) | arcsec |
//! | 15–17 | φ₁, φ₂, φ₃ — small rotation of the tracker frame relative to the body | arcsec |
//!
//! 18 = 6 + 3 + 6 + 3: every first-order error of a gyro triad's input axes (a general 3×3
//! matrix I + δS + δM; the symmetric/antisymmetric split of δM into non-orthogonality and a
//! rotation of the triad is left to the user: both are in the six elements) and of the
//! tracker mount.
//!
//! # Dynamics
//!
//! The attitude error δθ is expressed in the body frame; the gyros measure
//! ω_m = (I + δS + δM)ω + b + v, so the gyro errors enter exactly like the bias, with the
//! body rate ω(t):
//!
//!   δθ̇ = −ω×δθ − δb − (δS + δM)ω − v,  δḃ = u,  δṠ = w_S,  δṀ = w_M,  φ̇ = w_φ,
//!
//! v, u the gyro noises of [`crate::covariance::dynamics`] and w_S, w_M, w_φ white (the
//! "stability" random walks). For the earth-pointing spacecraft ω = (0, −κω₀, 0): the rate
//! whose −ω×δθ term is the κω₀ roll/yaw coupling of the 6-state dynamics, physically κ = −1
//! (+ω₀ about y_r = +h of spec §2) for every schedule (κ =
//! [`CalibrationOptions::coupling_sign`]; +1, the report's pitch rate −ω₀ about its y = −h, is
//! wrong in this frame and, through a pitch manoeuvre, wrong by a large factor: the body turns
//! at ρ + ω₀, not ρ − ω₀; the nonlinear simulation shows it). Without manoeuvres the 6-state
//! part of Φ and Q is exactly that of [`crate::covariance::dynamics`] (tested to 1e-10).
//!
//! During a calibration manoeuvre (full turns at rate ρ about a body axis a) the body rate is
//! ω = ρa + C(φ)ω_r with φ = ρ(t − t₀), and Φ, Q are integrated numerically (`model.rs`: RK4,
//! ≤ 0.004 rad of rotation per sub-step). After whole turns the body is back at its nominal
//! attitude, so the measurement rows are unchanged; sightings that fall inside a manoeuvre are
//! skipped (and reported).
//!
//! # Measurements
//!
//! Each scalar row of the tracker model (`h_theta` of [`MeasurementModel`](crate::covariance::measurement::MeasurementModel)) measures the
//! attitude the tracker sees, body attitude plus its misalignment: z = hᵀ(δθ + φ) + n, so the
//! tracker columns equal the attitude columns.
//!
//! # Observability (what the analysis shows)
//!
//! At constant orbit rate ω = (0, w, 0) only three gyro combinations enter the dynamics:
//! δS₂ (pitch scale factor), δM₁₂ and δM₃₂ (pitch rate into roll and yaw), each exactly a
//! constant bias (δb₂ + k_s w δS₂, δb₁ + wδM₁₂, δb₃ + wδM₃₂; k_s = 1e-6 rad/ppm in arcsec):
//! indistinguishable from it. The six others are not excited at all. The tracker misalignment
//! is indistinguishable from a constant attitude offset: (δθ = d, φ = −d, δb = −ω×d) is a
//! null direction (for pitch δb = 0; for roll and yaw a bias of w|d|). [`CalibrationResult`]
//! reports, besides the σ ratios, the eigenvalues of the prior-scaled information matrix and
//! the residual of each of these 12 analytic null vectors in it. A manoeuvre about an axis
//! makes the scale factor of that axis and the misalignments coupling its rate into the other
//! two gyros observable; the tracker misalignment stays unobservable without an external
//! attitude reference.
//!
//! # Contributions and the budget
//!
//! The attitude estimation error splits exactly into independent sources by propagating each
//! source alone through the run's gains (as [`crate::budget`] does): initial attitude/bias
//! uncertainty, tracker noise, angle random walk, rate random walk, and the three calibration
//! groups (each its prior plus its stability walk). Their RMS over the performance window RSS
//! to the RMS of the total. With a `calibration` section the budget's "alignment stability",
//! "scale factor stability" and "tracker alignment" rows take these values.
//!
//! # Defaults
//!
//! Report Table 3-2 gives alignment stability 0.45″ and scale-factor stability 0.9″ as a
//! "uniform change over 20 minutes": the attitude error δ·ω₀T that a parameter change δ makes
//! over T = 1200 s at the (GEO) orbit rate ω₀ = 7.2921e-5 rad/s (ω₀T = 0.0875 rad = 18 050″).
//! Hence δ_S = 0.9″/18 050″ = 49.9 ppm and δ_M = 0.45″/0.0875 = 5.14″ per 20 minutes. As a
//! random walk with that 1σ change over 20 minutes, q = δ/√(1/3 h): 86.4 ppm/√h and
//! 8.91″/√h ([`DEFAULT_SCALE_FACTOR_STABILITY`], [`DEFAULT_MISALIGNMENT_STABILITY`]; a test
//! re-derives them). Priors: 100 ppm and 20″ (a gyro package after ground calibration and
//! launch), tracker-to-body 1″ (assumed: the report carries no tracker alignment row; its
//! 0.44″ "bias" row covers the tracker's electronics). The tracker misalignment walk defaults
//! to 0: an unobservable random walk grows without bound (√t), which is a statement about the
//! run length, not about the system; set it to see that growth.
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

mod config;
internal_mod!(model);
mod result;
internal_mod!(run);

pub use config::*;
pub use result::*;
pub use run::{PROGRESS_REPORTS, run, run_with_progress};
