//! Unit conversion constants, in one place; each name says what it converts.
//!
//! The core's units: angles in arcsec (attitude, noise), degrees (geometry at the API) and
//! radians (inside trigonometry); times in seconds; gyro rates in arcsec/s (= °/h); datasheet
//! noise terms per √h or per h^{3/2}. Every constant here is exact in binary floating point
//! except the two π-based ones, which are the nearest doubles.

/// Arcseconds per degree.
pub const ARCSEC_PER_DEG: f64 = 3600.0;
/// Arcseconds per radian (180·3600/π).
pub const ARCSEC_PER_RAD: f64 = 206_264.806_247_096_36;
/// Radians per arcsecond (π/(180·3600)).
pub const RAD_PER_ARCSEC: f64 = std::f64::consts::PI / (180.0 * 3600.0);
/// Radians per milliarcsecond (π/(180·3600·1000)), for proper motions.
pub const RAD_PER_MAS: f64 = std::f64::consts::PI / (180.0 * 3600.0 * 1000.0);
/// Arcseconds per revolution (360·3600).
pub const ARCSEC_PER_REV: f64 = 1_296_000.0;
/// Seconds per hour.
pub const SECONDS_PER_HOUR: f64 = 3600.0;
/// √(seconds per hour) = 60: a density per √h is this many times the same per √s
/// (σ_v[″/√s] = 60·ARW[°/√h]; σ_u[″/s^{3/2}] = RRW[°/h^{3/2}]/60, spec §4).
pub const SQRT_SECONDS_PER_HOUR: f64 = 60.0;
/// Seconds per day.
pub const SECONDS_PER_DAY: f64 = 86_400.0;
/// Kilograms per (international avoirdupois) pound, exactly.
pub const KG_PER_LB: f64 = 0.453_592_37;
/// Millimetres per inch, exactly.
pub const MM_PER_INCH: f64 = 25.4;
/// One part per million.
pub const PER_PPM: f64 = 1e-6;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_are_consistent() {
        assert_eq!(
            SQRT_SECONDS_PER_HOUR * SQRT_SECONDS_PER_HOUR,
            SECONDS_PER_HOUR
        );
        assert_eq!(ARCSEC_PER_REV, 360.0 * ARCSEC_PER_DEG);
        assert!((ARCSEC_PER_RAD * RAD_PER_ARCSEC - 1.0).abs() < 1e-15);
        assert!((ARCSEC_PER_RAD - 180.0 * 3600.0 / std::f64::consts::PI).abs() < 1e-9);
        assert!((RAD_PER_MAS * 1000.0 / RAD_PER_ARCSEC - 1.0).abs() < 1e-15);
    }
}
