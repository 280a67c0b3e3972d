//! The nonlinear truth: the spacecraft's attitude, its gyros and its star tracker, simulated
//! without the covariance analysis' Φ, Q or measurement rows.
//!
//! **Attitude.** The body is held on the local-vertical frame r of the circular orbit (spec §2:
//! z nadir, y the orbit normal h), which turns at +ω₀ about its own y axis; during a calibration
//! manoeuvre the body turns relative to r about a body axis a at rate ρ (either sign), so
//! body = r(t)·R(a, φ(t)), φ = ρ(t − t₀). The attitude quaternion q (body → inertial) is
//! integrated from these two rates step by step, each step exactly:
//! q(t+h) = q(t) ⊗ exp(h·ω₀·C(φ)ŷ) ⊗ exp(h·ρ·a), C(φ) = R(a, φ)ᵀ (the orbit rate seen in the
//! turned body). A test compares it with r(t) from [`Orbit::reference_frame_at`].
//!
//! **Gyros** (spec §4; rate-integrating, one per body axis): over a step the output angle is
//! Δθ_m = (I + S + M)·∫ω dt + ∫b dt + ∫v dt with the exact discretisation of the random walks
//! (spec §7): b_{k+1} = b_k + σ_u√h·ξ₁ and ∫(b + v) dt = h(b_k + b_{k+1})/2 + √(σ_v²h + σ_u²h³/12)·ξ₂
//! (ξ standard normal; the second term is the part of ∫b not explained by its end points). ∫ω dt is the closed-form integral of the body rate ω_b = ρa + ω₀C(φ)ŷ.
//! S (diagonal scale-factor errors, ppm) and M (off-diagonal misalignments, arcsec) are drawn
//! from their priors and random-walk at their stabilities when a calibration is given. The
//! gyro's angle white noise σ_sg and quantum q act on its accumulated output angle (each
//! reading carries a fresh σ_sg error and is rounded down to a whole quantum; increments are
//! differences of readings, so neither accumulates).
//!
//! **Tracker.** A gimballed tracker measures the star's line of sight in the tracker frame
//! (the body turned by the tracker misalignment φ_t): a = (sin ε, cos ε sin γ, −cos ε cos γ),
//! ε = asin a_x (cross-scan / inner gimbal), γ = atan2(a_y, −a_z) (gimbal angle), with white
//! noise σ_cross on ε, σ_along/cos ε on γ (σ_along is on the sky) and, with an encoder, the
//! readout error of the encoder simulator's phase counter ([`crate::encoder::counter`]) on γ.
//! A fixed head outputs its attitude, the true head attitude (body · tracker misalignment ·
//! mount) turned by a noise rotation with the head's NEA about its three axes.
//!
//! **Apparent places** (`orbital_aberration`): the tracker sees each star displaced by the
//! spacecraft's orbital velocity β = v/c at the time of the measurement
//! ([`TruthModel::apparent_direction`]; ≤ 2.1″ at GEO, 5.1″ at 500 km), and a fixed head's
//! field turned by ω = b × β ([`TruthModel::field_rotation`]), so the head, matching against the
//! catalog, outputs its attitude turned by −ω. The estimator corrects both from the navigation
//! velocity (what flight software does; `simulation::run`).

use super::quat::Quat;
use crate::astro::aberration::{SPEED_OF_LIGHT_KM_S, aberrate};
use crate::calibration::CalibrationConfig;
use crate::calibration::model::{ARCSEC_PER_S_PER_PPM_RAD_S, MISALIGNMENT_ELEMENTS};
use crate::covariance::measurement::HeadFrame;
use crate::encoder::counter::PhaseCounter;
use crate::encoder::{self, EncoderConfig};
use crate::gyro::GyroModel;
use crate::orbit::Orbit;
use crate::tracker::EncoderReadout;
use crate::units::{ARCSEC_PER_RAD, RAD_PER_ARCSEC};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use rand::Rng;
use rand_distr::StandardNormal;
use rand_xoshiro::Xoshiro256PlusPlus;

/// A standard normal draw.
#[inline]
pub fn normal(rng: &mut Xoshiro256PlusPlus) -> f64 {
    rng.sample::<f64, _>(StandardNormal)
}

fn normal3(rng: &mut Xoshiro256PlusPlus) -> Vector3<f64> {
    Vector3::new(normal(rng), normal(rng), normal(rng))
}

/// The unit vector of body axis `axis` (0 roll, 1 pitch, 2 yaw).
pub fn axis_unit(axis: usize) -> Vector3<f64> {
    let mut a = Vector3::zeros();
    a[axis] = 1.0;
    a
}

/// A turn of the body relative to the orbit frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrueManeuver {
    /// Start, s.
    pub start_s: f64,
    /// End, s.
    pub end_s: f64,
    /// Body axis (0 roll, 1 pitch, 2 yaw).
    pub axis: usize,
    /// Rate about the axis relative to the orbit frame, rad/s (either sign).
    pub rate_rad_s: f64,
}

/// The calibration states of the truth: priors and random walks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationTruth {
    /// Prior 1σ of each scale-factor error, ppm.
    pub scale_factor_sigma_ppm: f64,
    /// Prior 1σ of each misalignment, arcsec.
    pub misalignment_sigma_arcsec: f64,
    /// Prior 1σ of each tracker misalignment angle, arcsec.
    pub tracker_sigma_arcsec: f64,
    /// Scale-factor random walk, ppm/√s.
    pub scale_factor_walk_ppm_per_sqrt_s: f64,
    /// Misalignment random walk, arcsec/√s.
    pub misalignment_walk_arcsec_per_sqrt_s: f64,
    /// Tracker misalignment random walk, arcsec/√s.
    pub tracker_walk_arcsec_per_sqrt_s: f64,
}

impl CalibrationTruth {
    /// From a calibration section (stabilities per √h → per √s).
    pub fn from_config(c: &CalibrationConfig) -> Self {
        Self {
            scale_factor_sigma_ppm: c.gyro_scale_factor_sigma_ppm,
            misalignment_sigma_arcsec: c.gyro_misalignment_sigma_arcsec,
            tracker_sigma_arcsec: c.tracker_misalignment_sigma_arcsec,
            scale_factor_walk_ppm_per_sqrt_s: c.gyro_scale_factor_stability_ppm_per_sqrt_h / 60.0,
            misalignment_walk_arcsec_per_sqrt_s: c.gyro_misalignment_stability_arcsec_per_sqrt_h
                / 60.0,
            tracker_walk_arcsec_per_sqrt_s: c.tracker_misalignment_stability_arcsec_per_sqrt_h
                / 60.0,
        }
    }
}

/// The tracker as the truth sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackerTruth {
    /// 1σ cross-scan (inner-gimbal) noise, arcsec.
    pub noise_cross_scan_arcsec: f64,
    /// 1σ along-scan noise on the sky (sensor only, without the encoder), arcsec.
    pub noise_along_scan_arcsec: f64,
    /// The gimbal encoder, whose simulated readout error adds to the gimbal angle.
    pub encoder: Option<EncoderReadout>,
    /// Boresight β (encoder zero), degrees.
    pub boresight_deg: f64,
    /// Fixed heads (frames and NEA).
    pub heads: Vec<HeadFrame>,
}

/// The encoder readout error source of one run: the phase counter of the default encoder in
/// the chosen configuration, reading the fine channel.
pub struct EncoderError {
    counter: PhaseCounter,
    multi_speed: f64,
    counts_per_rev: f64,
    lsb_fine_arcsec: f64,
}

impl EncoderError {
    /// The counter of `readout`'s configuration, seeded with `seed`.
    pub fn new(readout: &EncoderReadout, seed: u64) -> Self {
        let config = EncoderConfig::default();
        let timing = encoder::timing_summary(&config);
        Self {
            counter: PhaseCounter::new(config.counter, readout.configuration.noise(&config), seed),
            multi_speed: f64::from(config.static_errors.multi_speed),
            counts_per_rev: timing.counts_per_revolution,
            lsb_fine_arcsec: timing.lsb_arcsec_fine,
        }
    }

    /// The readout error of one reading at mechanical angle `angle_deg`, arcsec.
    pub fn error_arcsec(&mut self, angle_deg: f64) -> f64 {
        let phase_rev = (self.multi_speed * angle_deg / 360.0).rem_euclid(1.0);
        let exact = phase_rev * self.counts_per_rev;
        let d = self.counter.read(phase_rev) - exact;
        let d = d - self.counts_per_rev * (d / self.counts_per_rev).round();
        d * self.lsb_fine_arcsec
    }
}

/// The constant parameters of the truth.
#[derive(Debug, Clone, PartialEq)]
pub struct TruthModel {
    /// The orbit.
    pub orbit: Orbit,
    /// The gyro.
    pub gyro: GyroModel,
    /// Manoeuvres in time order.
    pub maneuvers: Vec<TrueManeuver>,
    /// Calibration states (none: S = M = φ_t = 0).
    pub calibration: Option<CalibrationTruth>,
    /// The tracker.
    pub tracker: TrackerTruth,
    /// Whether the tracker sees stars displaced by the spacecraft's orbital velocity
    /// (apparent places; the annual aberration is already in the catalog directions).
    pub orbital_aberration: bool,
}

/// The simulated state of one run.
pub struct Truth {
    /// Body → inertial.
    pub q: Quat,
    /// Gyro bias, arcsec/s.
    pub bias_arcsec_s: [f64; 3],
    /// Scale-factor errors, ppm.
    pub scale_factor_ppm: Vector3<f64>,
    /// Misalignments M12, M13, M21, M23, M31, M32, arcsec.
    pub misalignment_arcsec: [f64; 6],
    /// Tracker misalignment, arcsec.
    pub tracker_arcsec: Vector3<f64>,
    /// Accumulated gyro angle before angle noise and quantisation, rad.
    angle_rad: [f64; 3],
    /// The last output reading, rad.
    reading_rad: [f64; 3],
    encoder: Option<EncoderError>,
}

/// ∫ C(φ) dφ over [φ₀, φ₁] for C(φ) = cos φ I + (1 − cos φ)aaᵀ − sin φ [a×], applied to `v`.
fn integral_c(a: &Vector3<f64>, v: &Vector3<f64>, phi0: f64, phi1: f64) -> Vector3<f64> {
    let ds = phi1.sin() - phi0.sin();
    let dc = phi1.cos() - phi0.cos();
    v * ds + a * (a.dot(v) * ((phi1 - phi0) - ds)) + a.cross(v) * dc
}

/// C(φ)v = R(a, φ)ᵀ v.
fn rotate_into_body(a: &Vector3<f64>, v: &Vector3<f64>, phi: f64) -> Vector3<f64> {
    let (s, c) = phi.sin_cos();
    v * c + a * (a.dot(v) * (1.0 - c)) - a.cross(v) * s
}

/// The orbit frame r at t = 0 as a body → inertial quaternion.
pub fn initial_attitude(orbit: &Orbit) -> UnitQuaternion<f64> {
    let [x, y, z] = orbit.reference_frame_at(0.0);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[x, y, z],
    )))
}

/// (ε, γ) of a unit line of sight in the tracker frame, rad.
pub fn gimbal_angles(a: &Vector3<f64>) -> (f64, f64) {
    (a.x.clamp(-1.0, 1.0).asin(), a.y.atan2(-a.z))
}

/// The head's mount: the rotation head → body with columns (u₁, u₂, b).
pub fn head_mount(h: &HeadFrame) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &h.axes,
    )))
}

/// A small rotation given in arcsec as a quaternion.
pub fn rotation_arcsec(v: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(v * RAD_PER_ARCSEC)
}

impl TruthModel {
    /// The spacecraft's velocity over c at `t_s` (orbit angle ω₀t; zero without
    /// `orbital_aberration`).
    pub fn velocity_over_c(&self, t_s: f64) -> Vector3<f64> {
        if self.orbital_aberration {
            self.orbit.velocity_km_s_at(self.orbit.rate_rad_s() * t_s) / SPEED_OF_LIGHT_KM_S
        } else {
            Vector3::zeros()
        }
    }

    /// The direction the tracker sees a star of catalog direction `s` in at `t_s`: `s` moved
    /// by the orbital-velocity aberration when it is on, else `s`.
    pub fn apparent_direction(&self, s: &Vector3<f64>, t_s: f64) -> Vector3<f64> {
        if self.orbital_aberration {
            aberrate(s, &self.velocity_over_c(t_s))
        } else {
            *s
        }
    }

    /// The rotation ω (inertial, rad) by which the orbital-velocity aberration turns the small
    /// field around boresight `b` at `t_s`: each star there moves by β − (b·β)b = ω × b, so
    /// ω = b × β (first order; the field's scale change, ~β·FOV², is below 1e-9 rad).
    pub fn field_rotation(&self, b: &Vector3<f64>, t_s: f64) -> Vector3<f64> {
        b.cross(&self.velocity_over_c(t_s))
    }

    /// The manoeuvre under way at `t_s` (strictly inside it), with its turned angle.
    fn maneuver_at(&self, t_s: f64) -> Option<(&TrueManeuver, f64)> {
        self.maneuvers
            .iter()
            .find(|m| t_s > m.start_s && t_s < m.end_s)
            .map(|m| (m, m.rate_rad_s * (t_s - m.start_s)))
    }

    /// The start of a run: attitude on r(0), initial bias ~ N(0, σ_b0²) per axis, calibration
    /// states from their priors.
    pub fn start(&self, initial_bias_sigma_arcsec_s: f64, rng: &mut Xoshiro256PlusPlus) -> Truth {
        let bias = normal3(rng) * initial_bias_sigma_arcsec_s;
        let (sf, mis, trk) = match &self.calibration {
            Some(c) => (
                normal3(rng) * c.scale_factor_sigma_ppm,
                std::array::from_fn(|_| normal(rng) * c.misalignment_sigma_arcsec),
                normal3(rng) * c.tracker_sigma_arcsec,
            ),
            None => (Vector3::zeros(), [0.0; 6], Vector3::zeros()),
        };
        let encoder = self
            .tracker
            .encoder
            .as_ref()
            .map(|e| EncoderError::new(e, rng.random::<u64>()));
        Truth {
            q: Quat::from_unit(&initial_attitude(&self.orbit)),
            bias_arcsec_s: [bias.x, bias.y, bias.z],
            scale_factor_ppm: sf,
            misalignment_arcsec: mis,
            tracker_arcsec: trk,
            angle_rad: [0.0; 3],
            reading_rad: [0.0; 3],
            encoder,
        }
    }

    /// The body rate's integral over [t0, t1] (body components, rad) and the attitude increment
    /// of the step, for a step that lies wholly inside or outside every manoeuvre.
    pub fn motion(&self, t0: f64, t1: f64) -> ([f64; 3], Quat) {
        let h = t1 - t0;
        let w0 = self.orbit.rate_rad_s();
        let y = Vector3::y();
        match self.maneuver_at(0.5 * (t0 + t1)) {
            None => {
                let d = [0.0, w0 * h, 0.0];
                (d, Quat::from_rotation_vector(&d))
            }
            Some((m, _)) => {
                let a = axis_unit(m.axis);
                let rho = m.rate_rad_s;
                let phi0 = rho * (t0 - m.start_s);
                let phi1 = rho * (t1 - m.start_s);
                let reference = integral_c(&a, &y, phi0, phi1) * (w0 / rho);
                let integral = a * (rho * h) + reference;
                let r = rotate_into_body(&a, &y, phi0) * (w0 * h);
                let s = a * (rho * h);
                let q = Quat::from_rotation_vector(&[r.x, r.y, r.z])
                    .mul(&Quat::from_rotation_vector(&[s.x, s.y, s.z]));
                ([integral.x, integral.y, integral.z], q)
            }
        }
    }
}

impl Truth {
    /// Advances the truth from `t0` to `t1` and returns the gyro output increment, rad.
    pub fn step(
        &mut self,
        model: &TruthModel,
        t0: f64,
        t1: f64,
        rng: &mut Xoshiro256PlusPlus,
    ) -> [f64; 3] {
        let h = t1 - t0;
        let (ri, dq) = model.motion(t0, t1);
        self.q = self.q.mul(&dq).normalized();
        let g = &model.gyro;
        let (sv, su) = (g.sigma_v_arcsec_per_sqrt_s, g.sigma_u_arcsec_per_s3_2);
        // Input-axis errors: (S + M)·∫ω.
        let mut axis_error = [0.0; 3];
        if model.calibration.is_some() {
            for i in 0..3 {
                axis_error[i] = self.scale_factor_ppm[i]
                    * ri[i]
                    * (ARCSEC_PER_S_PER_PPM_RAD_S * RAD_PER_ARCSEC);
            }
            for (n, &(i, j)) in MISALIGNMENT_ELEMENTS.iter().enumerate() {
                axis_error[i] += self.misalignment_arcsec[n] * RAD_PER_ARCSEC * ri[j];
            }
        }
        let sqh = h.sqrt();
        let white = (sv * sv * h + su * su * h * h * h / 12.0).sqrt();
        let readout = g.angle_white_noise_arcsec > 0.0 || g.quantization_arcsec > 0.0;
        let mut increment = [0.0; 3];
        for i in 0..3 {
            let b0 = self.bias_arcsec_s[i];
            let b1 = b0 + normal(rng) * su * sqh;
            self.bias_arcsec_s[i] = b1;
            let noise_arcsec = (b0 + b1) * (0.5 * h) + normal(rng) * white;
            let d = ri[i] + axis_error[i] + noise_arcsec * RAD_PER_ARCSEC;
            if !readout {
                increment[i] = d;
                continue;
            }
            // The output reading: angle noise, then quantisation of the accumulated angle.
            self.angle_rad[i] += d;
            let mut reading = self.angle_rad[i];
            if g.angle_white_noise_arcsec > 0.0 {
                reading += normal(rng) * g.angle_white_noise_arcsec * RAD_PER_ARCSEC;
            }
            if g.quantization_arcsec > 0.0 {
                let q = g.quantization_arcsec * RAD_PER_ARCSEC;
                reading = (reading / q).floor() * q;
            }
            increment[i] = reading - self.reading_rad[i];
            self.reading_rad[i] = reading;
        }
        if let Some(c) = &model.calibration {
            if c.scale_factor_walk_ppm_per_sqrt_s > 0.0 {
                self.scale_factor_ppm += normal3(rng) * (c.scale_factor_walk_ppm_per_sqrt_s * sqh);
            }
            if c.misalignment_walk_arcsec_per_sqrt_s > 0.0 {
                for m in &mut self.misalignment_arcsec {
                    *m += normal(rng) * c.misalignment_walk_arcsec_per_sqrt_s * sqh;
                }
            }
            if c.tracker_walk_arcsec_per_sqrt_s > 0.0 {
                self.tracker_arcsec += normal3(rng) * (c.tracker_walk_arcsec_per_sqrt_s * sqh);
            }
        }
        increment
    }

    /// The tracker frame → inertial rotation (body turned by the tracker misalignment).
    pub fn tracker_frame(&self) -> UnitQuaternion<f64> {
        self.q.to_unit() * rotation_arcsec(&self.tracker_arcsec)
    }

    /// A gimballed measurement of the star at inertial unit direction `s`: (ε, γ) in rad with
    /// the tracker's noise and encoder error.
    pub fn measure_star(
        &mut self,
        tracker: &TrackerTruth,
        s: &Vector3<f64>,
        rng: &mut Xoshiro256PlusPlus,
    ) -> (f64, f64) {
        let a = self.tracker_frame().inverse_transform_vector(s);
        let (eps, gamma) = gimbal_angles(&a);
        let eps_m = eps + normal(rng) * tracker.noise_cross_scan_arcsec * RAD_PER_ARCSEC;
        let mut gamma_m =
            gamma + normal(rng) * tracker.noise_along_scan_arcsec * RAD_PER_ARCSEC / eps.cos();
        if let Some(e) = self.encoder.as_mut() {
            let relative_deg = crate::tracker::wrap_deg(gamma.to_degrees() - tracker.boresight_deg);
            gamma_m += e.error_arcsec(relative_deg) * RAD_PER_ARCSEC;
        }
        (eps_m, gamma_m)
    }

    /// Head `index`'s attitude output (head → inertial).
    pub fn measure_head(
        &self,
        head: &HeadFrame,
        rng: &mut Xoshiro256PlusPlus,
    ) -> UnitQuaternion<f64> {
        let noise = Vector3::new(
            normal(rng) * head.nea_cross_arcsec,
            normal(rng) * head.nea_cross_arcsec,
            normal(rng) * head.nea_roll_arcsec,
        );
        self.tracker_frame() * head_mount(head) * rotation_arcsec(&noise)
    }
}

/// The small rotation vector of `q` (angle × axis), rad, accurate for tiny angles.
pub fn rotation_vector(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (w, v) = if q.w < 0.0 {
        (-q.w, -q.imag())
    } else {
        (q.w, q.imag())
    };
    let n = v.norm();
    if n < 1e-300 {
        return v * 2.0;
    }
    v * (2.0 * n.atan2(w) / n)
}

/// Arcseconds in `x` radians.
pub fn arcsec(x: f64) -> f64 {
    x * ARCSEC_PER_RAD
}

#[cfg(test)]
mod tests {
    //! The truth against closed forms: the attitude against the orbit frame composed with the
    //! manoeuvre rotation, the gyro noise against the σ_θ(T) of spec §4, the encoder error
    //! against the encoder simulator's own 1σ.
    use super::*;
    use rand::SeedableRng;

    fn model(orbit: Orbit, gyro: GyroModel, maneuvers: Vec<TrueManeuver>) -> TruthModel {
        TruthModel {
            orbit,
            gyro,
            maneuvers,
            calibration: None,
            tracker: TrackerTruth {
                noise_cross_scan_arcsec: 3.0,
                noise_along_scan_arcsec: 3.0,
                encoder: None,
                boresight_deg: -90.0,
                heads: vec![],
            },
            orbital_aberration: false,
        }
    }

    /// The orbital-velocity aberration of the truth: off, the catalog direction; on, the
    /// direction moved toward the velocity by |β| sin θ (first order; exact formula differs by
    /// ~β² = 7e-10 rad), |β| = √(μ/r)/c — 2.1″ at GEO, 5.2″ at 500 km — and the velocity turns
    /// with the orbit (the displacement of a fixed star changes over it).
    #[test]
    fn orbital_aberration_moves_stars_toward_the_velocity() {
        for (orbit, beta_arcsec) in [
            (Orbit::geo(), 2.11),
            (Orbit::circular(6_878.137, 97.4, 0.0), 5.24),
        ] {
            let mut m = model(orbit, GyroModel::new(0.0, 0.0), vec![]);
            let s = Vector3::new(0.3, -0.5, 0.8).normalize();
            assert_eq!(m.apparent_direction(&s, 100.0), s);
            m.orbital_aberration = true;
            let beta = m.velocity_over_c(100.0);
            assert!((beta.norm() * ARCSEC_PER_RAD - beta_arcsec).abs() < 0.01);
            let p = m.apparent_direction(&s, 100.0);
            let sin_theta = s.cross(&beta.normalize()).norm();
            let moved = s.cross(&p).norm() * ARCSEC_PER_RAD;
            assert!(
                (moved - beta.norm() * sin_theta * ARCSEC_PER_RAD).abs() < 1e-3,
                "{moved}"
            );
            // Toward the apex.
            assert!(p.dot(&beta) > s.dot(&beta));
            // Half an orbit later the velocity is reversed.
            let half = orbit.period_s() / 2.0;
            assert!((m.velocity_over_c(100.0 + half) + beta).norm() < 1e-12);
            // The field rotation turns the boresight by the same displacement.
            let w = m.field_rotation(&s, 100.0);
            let turned = s + w.cross(&s);
            assert!((turned.normalize() - p).norm() < 1e-9);
        }
    }

    /// Steps `truth` from t0 to t1 at `h`, splitting at the manoeuvre boundaries.
    fn advance(
        m: &TruthModel,
        truth: &mut Truth,
        t0: f64,
        t1: f64,
        h: f64,
        rng: &mut Xoshiro256PlusPlus,
    ) -> [f64; 3] {
        let mut cuts: Vec<f64> = m
            .maneuvers
            .iter()
            .flat_map(|x| [x.start_s, x.end_s])
            .filter(|&b| b > t0 && b < t1)
            .collect();
        let steps = ((t1 - t0) / h).ceil() as usize;
        cuts.extend((1..steps).map(|k| t0 + k as f64 * h));
        cuts.push(t1);
        cuts.retain(|&c| c > t0 && c <= t1);
        cuts.sort_by(f64::total_cmp);
        let mut sum = [0.0; 3];
        let mut t = t0;
        for c in cuts {
            if c > t {
                let d = truth.step(m, t, c, rng);
                for i in 0..3 {
                    sum[i] += d[i];
                }
                t = c;
            }
        }
        sum
    }

    /// The integrated attitude against r(t)·R(a, φ(t)) (r from the orbit, the manoeuvre
    /// rotation from its closed form) on a LEO over a day with three manoeuvres of both senses:
    /// agreement to 1e-9 rad (the rounding of ~10⁵ quaternion products), and exactly on r(t)
    /// after each whole-turn manoeuvre.
    #[test]
    fn attitude_is_the_orbit_frame_turned_by_the_manoeuvres() {
        let orbit = Orbit::circular(7178.0, 98.6, 30.0);
        let man = vec![
            TrueManeuver {
                start_s: 1000.0,
                end_s: 1000.0 + 720.0,
                axis: 1,
                rate_rad_s: 1f64.to_radians(),
            },
            TrueManeuver {
                start_s: 5000.0,
                end_s: 5000.0 + 360.0 / 0.3,
                axis: 0,
                rate_rad_s: -0.3f64.to_radians(),
            },
            TrueManeuver {
                start_s: 9000.0,
                end_s: 9000.0 + 3600.0,
                axis: 2,
                rate_rad_s: 0.1f64.to_radians(),
            },
        ];
        let m = model(orbit, GyroModel::new(0.0, 0.0), man.clone());
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
        let mut truth = m.start(0.0, &mut rng);
        let mut t = 0.0;
        for &t1 in &[
            500.0, 1333.3, 1720.0, 5400.0, 6200.0, 9999.0, 12_600.0, 40_000.0, 86_400.0,
        ] {
            advance(&m, &mut truth, t, t1, 1.0, &mut rng);
            t = t1;
            let [x, y, z] = orbit.reference_frame_at(orbit.rate_rad_s() * t);
            let r = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
                Matrix3::from_columns(&[x, y, z]),
            ));
            let turn = man
                .iter()
                .find(|x| t > x.start_s && t < x.end_s)
                .map(|x| {
                    UnitQuaternion::from_scaled_axis(
                        axis_unit(x.axis) * (x.rate_rad_s * (t - x.start_s)),
                    )
                })
                .unwrap_or_else(UnitQuaternion::identity);
            let err = rotation_vector(&((r * turn).inverse() * truth.q.to_unit())).norm();
            assert!(err < 1e-9, "t = {t}: {err:e} rad");
        }
    }

    /// The gyro output minus the true rate integral over T, over 600 independent starts: its
    /// variance per axis against σ_θ²(T) = σ_v²T + σ_b²T² + σ_u²T³/3 (spec §4, report Table
    /// 3-4), for steps of 0.1 s and of 10 s (the discretisation is exact for any step). The
    /// 1800 squared errors of a step size give s²/σ² with a χ²(1800)/1800 spread; the bound
    /// 0.85–1.15 is beyond 4σ of it.
    #[test]
    fn gyro_angle_error_grows_as_sigma_theta() {
        let gyro = GyroModel::new(0.1, 1e-3);
        let sigma_b = 0.01;
        let t_total = 300.0;
        let expected = gyro.sigma_theta_arcsec(t_total, sigma_b).powi(2);
        for h in [0.1, 10.0] {
            let m = model(Orbit::geo(), gyro, vec![]);
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
            let mut sum2 = 0.0;
            let mut bias2 = 0.0;
            let runs = 600;
            for _ in 0..runs {
                let mut truth = m.start(sigma_b, &mut rng);
                let b0 = truth.bias_arcsec_s;
                let out = advance(&m, &mut truth, 0.0, t_total, h, &mut rng);
                let true_angle = [0.0, m.orbit.rate_rad_s() * t_total, 0.0];
                for i in 0..3 {
                    sum2 += arcsec(out[i] - true_angle[i]).powi(2);
                    bias2 += (truth.bias_arcsec_s[i] - b0[i]).powi(2);
                }
            }
            let ratio = sum2 / (3.0 * runs as f64) / expected;
            assert!((0.85..1.15).contains(&ratio), "h = {h}: s²/σ_θ² = {ratio}");
            let bias_ratio = bias2 / (3.0 * runs as f64) / (1e-6 * t_total);
            assert!(
                (0.85..1.15).contains(&bias_ratio),
                "h = {h}: bias walk {bias_ratio}"
            );
        }
    }

    /// The encoder readout error against the encoder simulator itself: at fixed gimbal angles
    /// the rms error of 4000 readings equals `fixed_angle_summary`'s rms at that angle (the same
    /// counter reached through the gimbal angle → fine-channel phase mapping; ±10 %: the
    /// readings are correlated through the VCO state, so two 4000-reading rms estimates differ
    /// by a few per cent). The error grows with the
    /// electrical phase (the gate, and the VCO drift it spans, lengthen), so averaged over
    /// random angles it exceeds the 1σ the covariance takes at the simulator's default angle
    /// (1.12″ as built): 3000 random readings give 1.0–1.3 times that. Readings within the
    /// counter's noise of electrical phase zero wrap by whole cycles (hundreds of arcsec, the
    /// hardware's behaviour; see [`crate::encoder::counter`]): rare (< 1 %), excluded from the
    /// rms here and rejected by the filter's innovation gate.
    #[test]
    fn encoder_error_is_the_simulator_reading_error() {
        let readout = EncoderReadout::new(crate::encoder::Variant::AsBuilt);
        let mut e = EncoderError::new(&readout, 5);
        let lsb = encoder::timing_summary(&EncoderConfig::default()).lsb_arcsec_fine;
        for angle_deg in [10.512, 36.412] {
            let mine: f64 = (0..4000)
                .map(|_| e.error_arcsec(angle_deg).powi(2))
                .sum::<f64>();
            let mine = (mine / 4000.0).sqrt();
            let config = EncoderConfig {
                angle_deg,
                readings: 4000,
                ..EncoderConfig::default()
            };
            let noise = readout.configuration.noise(&config);
            let theirs = encoder::fixed_angle_summary(&config, noise).rms_error_counts * lsb;
            assert!(
                (mine / theirs - 1.0).abs() < 0.1,
                "{angle_deg}°: {mine} vs {theirs}"
            );
        }
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(5);
        let n = 3000;
        let errors: Vec<f64> = (0..n)
            .map(|_| e.error_arcsec(rng.random::<f64>() * 90.0 - 45.0))
            .collect();
        let kept: Vec<f64> = errors.iter().copied().filter(|x| x.abs() < 50.0).collect();
        assert!(
            kept.len() as f64 > 0.99 * n as f64,
            "{} wrapped",
            n - kept.len()
        );
        let rms = (kept.iter().map(|x| x * x).sum::<f64>() / kept.len() as f64).sqrt();
        let r = rms / readout.sigma_arcsec;
        assert!((1.0..1.3).contains(&r), "{rms} vs {}", readout.sigma_arcsec);
    }
}
