//! IAU 1976 precession (Lieske et al. 1977) between two epochs.
//!
//! The rotation takes a direction in the mean equator and equinox of one epoch to the mean
//! equator and equinox of another: `v_to = P · v_from`, with P = R₃(−z)·R₂(θ)·R₃(−ζ) and the
//! angles ζ, z, θ of Lieske's expansion in T (from J2000 to the starting epoch) and t (the
//! interval), in Julian centuries of TT.

use super::time::{DAYS_PER_JULIAN_CENTURY, J2000_JD};
use nalgebra::Matrix3;

use crate::units::RAD_PER_ARCSEC as ARCSEC_TO_RAD;

/// Rotation about axis 2 (y) by `a` radians (frame rotation, as in the Almanac).
fn r2(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}

/// Rotation about axis 3 (z) by `a` radians (frame rotation).
fn r3(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

/// The precession angles (ζ, z, θ) in radians from `from_jd_tt` to `to_jd_tt` (Lieske 1977).
pub fn precession_angles_rad(from_jd_tt: f64, to_jd_tt: f64) -> (f64, f64, f64) {
    let big_t = (from_jd_tt - J2000_JD) / DAYS_PER_JULIAN_CENTURY;
    let t = (to_jd_tt - from_jd_tt) / DAYS_PER_JULIAN_CENTURY;
    let w = 2306.2181 + 1.39656 * big_t - 0.000139 * big_t * big_t;
    let zeta = w * t + (0.30188 - 0.000344 * big_t) * t * t + 0.017998 * t * t * t;
    let z = w * t + (1.09468 + 0.000066 * big_t) * t * t + 0.018203 * t * t * t;
    let theta = (2004.3109 - 0.85330 * big_t - 0.000217 * big_t * big_t) * t
        - (0.42665 + 0.000217 * big_t) * t * t
        - 0.041833 * t * t * t;
    (
        zeta * ARCSEC_TO_RAD,
        z * ARCSEC_TO_RAD,
        theta * ARCSEC_TO_RAD,
    )
}

/// Precession matrix taking mean-of-`from` directions to mean-of-`to` directions (TT Julian dates).
pub fn precession_matrix(from_jd_tt: f64, to_jd_tt: f64) -> Matrix3<f64> {
    let (zeta, z, theta) = precession_angles_rad(from_jd_tt, to_jd_tt);
    r3(-z) * r2(theta) * r3(-zeta)
}
