//! Circular orbits and the orbit reference frame r (spec §2).
//!
//! Elements refer to the mean equator and equinox of the run's epoch. Orbit normal
//! n = (sin i sin Ω, −sin i cos Ω, cos i), ascending-node direction N = (cos Ω, sin Ω, 0); the
//! orbit angle α is the argument of latitude from the ascending node, so the zenith at α is
//! cos α·N + sin α·(n × N). Orbit rate ω₀ = √(μ/a³).
//!
//! Frame r at orbit angle α: z_r = nadir, y_r = +orbit normal, x_r = y_r × z_r.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Earth gravitational parameter used in the corrected analysis, km³/s² (WGS 84 / EGM 96).
pub const MU_EARTH_KM3_S2: f64 = 398_600.441_8;
/// Earth equatorial radius used in the corrected analysis, km (WGS 84).
pub const EARTH_RADIUS_KM: f64 = 6_378.137;
/// Kilometres per international nautical mile.
pub const KM_PER_NMI: f64 = 1.852;
/// The 1974 program's gravitational parameter, nmi³/s² (PADSCO listing: 1.875E5/3).
pub const MU_1974_NMI3_S2: f64 = 62_500.0;
/// The 1974 program's earth radius, nmi (PADSCO listing: 3440).
pub const EARTH_RADIUS_1974_NMI: f64 = 3_440.0;
/// The 1974 program's geosynchronous altitude, nmi (PADSCO listing: H = 19300).
pub const ALTITUDE_1974_NMI: f64 = 19_300.0;
/// Geostationary radius with the corrected constants, km (sidereal-day period).
pub const GEO_RADIUS_KM: f64 = 42_164.17;
/// The earth's second zonal harmonic J₂ (EGM 96, unnormalised: −√5·C̄₂₀).
pub const J2_EARTH: f64 = 1.082_626_68e-3;

/// A circular orbit about the earth.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Orbit {
    /// Orbit radius a, km.
    pub radius_km: f64,
    /// Gravitational parameter μ, km³/s².
    pub mu_km3_s2: f64,
    /// Earth radius used for the earth-limb test, km.
    pub earth_radius_km: f64,
    /// Inclination i, degrees.
    pub inclination_deg: f64,
    /// Right ascension of the ascending node Ω, degrees.
    pub raan_deg: f64,
}

impl Orbit {
    /// The report's geosynchronous orbit with its own constants (H = 19 300 nmi,
    /// μ = 62 500 nmi³/s², R_E = 3440 nmi), equatorial.
    pub fn geo1974() -> Self {
        Self {
            radius_km: (EARTH_RADIUS_1974_NMI + ALTITUDE_1974_NMI) * KM_PER_NMI,
            mu_km3_s2: MU_1974_NMI3_S2 * KM_PER_NMI.powi(3),
            earth_radius_km: EARTH_RADIUS_1974_NMI * KM_PER_NMI,
            inclination_deg: 0.0,
            raan_deg: 0.0,
        }
    }

    /// Geostationary orbit with the corrected constants, equatorial.
    pub fn geo() -> Self {
        Self::circular(GEO_RADIUS_KM, 0.0, 0.0)
    }

    /// A circular orbit of radius `radius_km` with the corrected earth constants.
    pub fn circular(radius_km: f64, inclination_deg: f64, raan_deg: f64) -> Self {
        Self {
            radius_km,
            mu_km3_s2: MU_EARTH_KM3_S2,
            earth_radius_km: EARTH_RADIUS_KM,
            inclination_deg,
            raan_deg,
        }
    }

    /// Altitude above the earth radius, km.
    pub fn altitude_km(&self) -> f64 {
        self.radius_km - self.earth_radius_km
    }

    /// Orbit rate ω₀ = √(μ/a³), rad/s.
    pub fn rate_rad_s(&self) -> f64 {
        (self.mu_km3_s2 / self.radius_km.powi(3)).sqrt()
    }

    /// Orbit period 2π/ω₀, s.
    pub fn period_s(&self) -> f64 {
        std::f64::consts::TAU / self.rate_rad_s()
    }

    /// Angular radius of the earth seen from the orbit, ρ_E = asin(R_E/a), degrees.
    pub fn earth_angular_radius_deg(&self) -> f64 {
        (self.earth_radius_km / self.radius_km).asin().to_degrees()
    }

    /// Secular drift of the ascending node from the earth's oblateness,
    /// dΩ/dt = −(3/2) J₂ (R_E/a)² ω₀ cos i, rad/s (circular orbit; Vallado eq. 9-41). A
    /// sun-synchronous orbit is one where this equals the sun's mean motion, +0.9856°/day.
    pub fn j2_node_rate_rad_s(&self) -> f64 {
        let ratio = self.earth_radius_km / self.radius_km;
        -1.5 * J2_EARTH
            * ratio
            * ratio
            * self.rate_rad_s()
            * self.inclination_deg.to_radians().cos()
    }

    /// The same orbit with its ascending node moved by `delta_deg` (wrapped to [0°, 360°)).
    pub fn with_node_moved_deg(&self, delta_deg: f64) -> Self {
        Self {
            raan_deg: (self.raan_deg + delta_deg).rem_euclid(360.0),
            ..*self
        }
    }

    /// Unit orbit normal n (direction of r × v).
    pub fn normal(&self) -> Vector3<f64> {
        let (si, ci) = self.inclination_deg.to_radians().sin_cos();
        let (so, co) = self.raan_deg.to_radians().sin_cos();
        Vector3::new(si * so, -si * co, ci)
    }

    /// Unit vector to the ascending node N (orbit angle 0).
    pub fn ascending_node(&self) -> Vector3<f64> {
        let (so, co) = self.raan_deg.to_radians().sin_cos();
        Vector3::new(co, so, 0.0)
    }

    /// Unit zenith direction (from the earth's centre to the spacecraft) at orbit angle α.
    pub fn zenith_at(&self, orbit_angle_rad: f64) -> Vector3<f64> {
        let n = self.normal();
        let node = self.ascending_node();
        let (s, c) = orbit_angle_rad.sin_cos();
        node * c + n.cross(&node) * s
    }

    /// Inertial velocity at orbit angle α, km/s: the circular speed r·ω₀ along the direction of
    /// motion (the zenith a quarter orbit later).
    pub fn velocity_km_s_at(&self, orbit_angle_rad: f64) -> Vector3<f64> {
        self.zenith_at(orbit_angle_rad + std::f64::consts::FRAC_PI_2)
            * (self.radius_km * self.rate_rad_s())
    }

    /// The axes (x_r, y_r, z_r) of the orbit reference frame at orbit angle α, in inertial
    /// coordinates: z_r = nadir, y_r = orbit normal, x_r = y_r × z_r.
    pub fn reference_frame_at(&self, orbit_angle_rad: f64) -> [Vector3<f64>; 3] {
        let y = self.normal();
        let z = -self.zenith_at(orbit_angle_rad);
        [y.cross(&z), y, z]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The velocity is the derivative of the position r·zenith(ω₀t) (central difference over
    /// ±0.01 s: truncation (ω₀h)²/6 ≈ 2e-11 relative at LEO, rounding ≈ 1e-16/(ω₀h) ≈ 1e-11),
    /// and its size is √(μ/r).
    #[test]
    fn velocity_is_the_derivative_of_the_position() {
        for o in [Orbit::geo(), Orbit::circular(6_878.137, 97.4, 30.0)] {
            let w = o.rate_rad_s();
            for angle in [0.0f64, 1.0, 2.5, 4.0] {
                let h = 0.01;
                let d = (o.zenith_at(angle + w * h) - o.zenith_at(angle - w * h)) * o.radius_km
                    / (2.0 * h);
                let v = o.velocity_km_s_at(angle);
                assert!((v - d).norm() < 1e-8 * v.norm(), "{angle}");
                assert!((v.norm() - (o.mu_km3_s2 / o.radius_km).sqrt()).abs() < 1e-9);
            }
        }
    }

    /// The report's orbit: ω₀ = √(62500/22740³) rad/s, period ≈ 86 181 s (listing constants).
    #[test]
    fn geo1974_rate_matches_listing() {
        let o = Orbit::geo1974();
        let w0_listing = (62_500.0f64 / 22_740.0f64.powi(3)).sqrt();
        assert!((o.rate_rad_s() / w0_listing - 1.0).abs() < 1e-14);
    }

    /// A geostationary orbit with the WGS 84 μ has a period of one sidereal day (86 164.09 s)
    /// to the 0.01 km given for its radius (δT/T = 1.5 δa/a ≈ 4e-7).
    #[test]
    fn geostationary_period_is_a_sidereal_day() {
        assert!((Orbit::geo().period_s() - 86_164.090_5).abs() < 0.05);
    }

    /// Earth angular radius: asin(6378.137/42164.17) = 8.7005° at GEO; 400 km: asin(6378.137/6778.137) =
    /// 70.2179° (values from an independent calculator evaluation of the same formula).
    #[test]
    fn earth_angular_radius() {
        assert!((Orbit::geo().earth_angular_radius_deg() - 8.7008).abs() < 1e-3);
        let leo = Orbit::circular(EARTH_RADIUS_KM + 400.0, 51.6, 0.0);
        assert!((leo.earth_angular_radius_deg() - 70.2179).abs() < 1e-3);
    }

    #[test]
    fn frame_is_right_handed_and_orthonormal() {
        let o = Orbit::circular(7000.0, 63.4, 123.0);
        for k in 0..12 {
            let [x, y, z] = o.reference_frame_at(k as f64 * 0.5);
            assert!((x.cross(&y) - z).norm() < 1e-14);
            assert!((x.norm() - 1.0).abs() < 1e-14 && (z.norm() - 1.0).abs() < 1e-14);
            assert!(y.dot(&z).abs() < 1e-14);
        }
    }

    /// For a prograde orbit, zenith(α + small) − zenith(α) points along the velocity, which is
    /// n × zenith, i.e. −x_r.
    #[test]
    fn orbit_angle_advances_prograde() {
        let o = Orbit::circular(7000.0, 28.5, 40.0);
        let a = 1.0;
        let v = (o.zenith_at(a + 1e-6) - o.zenith_at(a)) / 1e-6;
        let expected = o.normal().cross(&o.zenith_at(a));
        assert!((v - expected).norm() < 1e-6);
        let [x, _, _] = o.reference_frame_at(a);
        assert!((x + expected).norm() < 1e-6);
    }

    /// The preset "sun-synchronous" orbit (500 km, 97.4°) drifts at the sun's mean motion,
    /// 360°/365.2422 d = 0.98565°/day: 97.4° is the sun-synchronous inclination at 500 km to
    /// the 0.1° it is given to (dΩ/di ≈ −0.0077°/day per 0.1°, so within 0.01°/day).
    #[test]
    fn sun_synchronous_node_rate() {
        let o = Orbit::circular(EARTH_RADIUS_KM + 500.0, 97.4, 0.0);
        let deg_per_day = o.j2_node_rate_rad_s().to_degrees() * 86_400.0;
        assert!(
            (deg_per_day - 360.0 / 365.2422).abs() < 0.01,
            "{deg_per_day}"
        );
        // Prograde orbits regress: ISS-like 420 km, 51.6° ≈ −5.0°/day.
        let iss = Orbit::circular(EARTH_RADIUS_KM + 420.0, 51.6, 0.0);
        let iss_deg_per_day = iss.j2_node_rate_rad_s().to_degrees() * 86_400.0;
        assert!((iss_deg_per_day + 5.0).abs() < 0.1, "{iss_deg_per_day}");
    }
}
