//! The sun's direction (spec §3).
//!
//! From a date: the Astronomical Almanac's low-precision formula (section C, "Low precision
//! formulas for the Sun"; about 0.01° over 1950–2050), returned in the mean equator and equinox of
//! date. From an ecliptic longitude: LOOK1's input (report App. A), with a given obliquity — LOOK1
//! used ε = 0.408 rad.

use super::time::{Epoch, J2000_JD};
use crate::units::SECONDS_PER_DAY;
use nalgebra::Vector3;

/// The obliquity LOOK1 used, in radians (report App. A listing: `COS(.408)`).
pub const LOOK1_OBLIQUITY_RAD: f64 = 0.408;

/// Days (TT) since J2000.0, the `n` of the Almanac formulas.
fn days_since_j2000(epoch: &Epoch) -> f64 {
    epoch.jd_tt() - J2000_JD
}

/// Mean obliquity of the ecliptic at the epoch, degrees (Almanac: ε = 23.439° − 4e-7°·n).
pub fn mean_obliquity_deg(epoch: &Epoch) -> f64 {
    23.439 - 4.0e-7 * days_since_j2000(epoch)
}

/// Ecliptic longitude of the sun at the epoch, degrees in [0, 360): mean equinox of date,
/// aberration included, nutation not (the Almanac formula's λ; within 0.01° of the apparent
/// longitude less nutation, tested against Meeus ex. 25.b and USNO equinox times).
pub fn sun_ecliptic_longitude_deg(epoch: &Epoch) -> f64 {
    let n = days_since_j2000(epoch);
    let l = 280.460 + 0.985_647_4 * n;
    let g = (357.528 + 0.985_600_3 * n).to_radians();
    let lambda = l + 1.915 * g.sin() + 0.020 * (2.0 * g).sin();
    lambda.rem_euclid(360.0)
}

/// Sun distance from the earth at the epoch, in astronomical units (Almanac).
pub fn sun_distance_au(epoch: &Epoch) -> f64 {
    let g = (357.528 + 0.985_600_3 * days_since_j2000(epoch)).to_radians();
    1.000_14 - 0.016_71 * g.cos() - 0.000_14 * (2.0 * g).cos()
}

/// Unit vector to the sun in the equator-and-equinox frame of an ecliptic of obliquity
/// `obliquity_rad`, for a sun at ecliptic longitude `lambda_deg` (latitude 0).
pub fn sun_direction_from_ecliptic_longitude(lambda_deg: f64, obliquity_rad: f64) -> Vector3<f64> {
    let l = lambda_deg.to_radians();
    Vector3::new(
        l.cos(),
        l.sin() * obliquity_rad.cos(),
        l.sin() * obliquity_rad.sin(),
    )
}

/// Unit vector to the sun at the epoch, mean equator and equinox of date.
pub fn sun_direction(epoch: &Epoch) -> Vector3<f64> {
    sun_direction_from_ecliptic_longitude(
        sun_ecliptic_longitude_deg(epoch),
        mean_obliquity_deg(epoch).to_radians(),
    )
}

/// Mean length of the tropical year, days (the sun's mean motion is 360° per this).
pub const TROPICAL_YEAR_DAYS: f64 = 365.242_2;

/// The sun `days` after a run's start: with an epoch, the epoch moved by `days` (UTC) and the
/// sun of that date; without one, the start's ecliptic longitude advanced at the mean rate
/// 360°/[`TROPICAL_YEAR_DAYS`] and turned into a direction with `obliquity_rad`. Returns the
/// epoch (if any), the unit vector to the sun and its ecliptic longitude in [0°, 360°).
pub fn sun_after_days(
    epoch: Option<&Epoch>,
    sun_longitude_deg: f64,
    obliquity_rad: f64,
    days: f64,
) -> (Option<Epoch>, Vector3<f64>, f64) {
    let epoch = epoch.map(|e| e.plus_seconds(days * SECONDS_PER_DAY));
    let (sun, longitude) = match &epoch {
        Some(e) => (sun_direction(e), sun_ecliptic_longitude_deg(e)),
        None => {
            let l = (sun_longitude_deg + days * 360.0 / TROPICAL_YEAR_DAYS).rem_euclid(360.0);
            (sun_direction_from_ecliptic_longitude(l, obliquity_rad), l)
        }
    };
    (epoch, sun, longitude)
}

/// The earth's velocity about the sun at the epoch, astronomical units per day, in the mean
/// equator and equinox of date: the time derivative of −(the sun's geocentric position) of the
/// Almanac formula above, differentiated term by term (ecliptic longitude and distance; the
/// obliquity's drift, 4e-7° a day, is below 1e-9 of the speed). Heliocentric, not barycentric,
/// and without the moon's and planets' perturbations: it differs from ERFA's `eraEpv00`
/// barycentric velocity by about 1e-4 of its 0.0172 au/day (the sun's barycentric motion,
/// ≈ 13 m/s, and the earth's motion about the earth–moon barycentre, ≈ 12 m/s), i.e. a few
/// hundredths of an arcsecond of the 20.5″ annual aberration.
pub fn earth_velocity_au_per_day(epoch: &Epoch) -> Vector3<f64> {
    let n = days_since_j2000(epoch);
    let g_rate = 0.985_600_3f64.to_radians();
    let l_rate = 0.985_647_4f64.to_radians();
    let g = (357.528 + 0.985_600_3 * n).to_radians();
    let lambda = sun_ecliptic_longitude_deg(epoch).to_radians();
    // λ = L + 1.915° sin g + 0.020° sin 2g: the equation of centre's terms in degrees, times
    // dg/dt in rad/day.
    let lambda_rate = l_rate + (1.915 * g.cos() + 0.040 * (2.0 * g).cos()).to_radians() * g_rate;
    let r = sun_distance_au(epoch);
    let r_rate = (0.016_71 * g.sin() + 0.000_28 * (2.0 * g).sin()) * g_rate;
    let eps = mean_obliquity_deg(epoch).to_radians();
    let (sl, cl) = lambda.sin_cos();
    let (se, ce) = eps.sin_cos();
    // d/dt of R·(cos λ, sin λ cos ε, sin λ sin ε), then negated (earth = −sun).
    let sun_rate = Vector3::new(cl, sl * ce, sl * se) * r_rate
        + Vector3::new(-sl, cl * ce, cl * se) * (r * lambda_rate);
    -sun_rate
}
