//! Aberration of light: the direction a moving observer sees a star in (spec §3, apparent
//! places).
//!
//! An observer moving at velocity v (β = v/c) sees the star of natural direction p at the
//! proper direction p′ = (p/γ + (1 + p·β/(1 + 1/γ)) β) / (1 + p·β), 1/γ = √(1 − β²) (the
//! relativistic formula of ERFA's `eraAb`, without its gravitational term of order
//! 2GM☉/(c²·1 au)·β ≈ 2e-12 rad). The displacement is toward the apex, |β| sin θ to first order:
//! up to 20.5″ for the earth's orbital motion (annual aberration), 2.1″ for a geostationary
//! spacecraft's 3.07 km/s and 5.1″ for a 500 km orbit's 7.6 km/s.

use nalgebra::Vector3;

/// Speed of light, km/s (exact).
pub const SPEED_OF_LIGHT_KM_S: f64 = 299_792.458;
/// The astronomical unit, km (IAU 2012, exact).
pub const AU_KM: f64 = 149_597_870.700;
/// Speed of light, astronomical units per day.
pub const SPEED_OF_LIGHT_AU_PER_DAY: f64 = SPEED_OF_LIGHT_KM_S * 86_400.0 / AU_KM;

/// The proper direction (unit vector) of a star of natural direction `p` (unit vector) seen by
/// an observer with velocity `beta` = v/c (same frame; |β| < 1).
pub fn aberrate(p: &Vector3<f64>, beta: &Vector3<f64>) -> Vector3<f64> {
    let inv_gamma = (1.0 - beta.norm_squared()).sqrt();
    let pdb = p.dot(beta);
    let w = 1.0 + pdb / (1.0 + inv_gamma);
    ((p * inv_gamma + beta * w) / (1.0 + pdb)).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// To first order the displacement is β sin θ toward the apex (θ the angle from it); the
    /// exact formula differs at order β² (≈ 1e-8 rad for the earth's β ≈ 1e-4), and the result
    /// is a unit vector.
    #[test]
    fn first_order_displacement_is_beta_sin_theta() {
        let beta = Vector3::new(1e-4, 0.0, 0.0);
        for theta_deg in [10.0f64, 45.0, 90.0, 135.0, 170.0] {
            let t = theta_deg.to_radians();
            let p = Vector3::new(t.cos(), t.sin(), 0.0);
            let q = aberrate(&p, &beta);
            assert!((q.norm() - 1.0).abs() < 1e-15);
            let moved = p.cross(&q).z.asin();
            // Toward the apex (+x): the angle from +x decreases.
            assert!(
                (-moved - 1e-4 * t.sin()).abs() < 2e-8,
                "{theta_deg}: {moved}"
            );
        }
        // Along the apex, no displacement.
        let q = aberrate(&Vector3::x(), &beta);
        assert!((q - Vector3::x()).norm() < 1e-15);
    }
}
