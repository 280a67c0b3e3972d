//! Body-fixed (strapdown, CCD/APS) star tracker heads: where and when they see enough stars.
//!
//! A head has a fixed boresight b in the body frame (nominally the orbit frame r: x_r, y_r =
//! orbit normal, z_r = nadir; spec §2), a circular field of view of full angle `fov_deg`, a
//! limiting magnitude, and needs at least `min_stars` catalog stars in its field to give an
//! attitude. As the spacecraft turns once per orbit the boresight sweeps a cone about the orbit
//! normal: in inertial space
//! u(α) = b₂ n + N (b₁ sin α − b₃ cos α) + M (−b₁ cos α − b₃ sin α), with N the ascending node
//! and M = n × N, so for any fixed direction s, s·u(α) = A + R cos(α − φ). Each star is
//! therefore in the field over one arc of orbit angle, found in closed form, and so is the sun
//! exclusion; the earth is at a fixed angle from a body-fixed boresight (seen or not for the
//! whole orbit); the moon moves, and is evaluated every [`MOON_STEP_DEG`] of orbit angle from
//! the spacecraft's position.
//!
//! A head is available where ≥ `min_stars` stars are in its field and no exclusion applies;
//! outages are the rest. Its measurement is a full attitude with noise-equivalent angles
//! `nea_cross_arcsec` (about each axis across the boresight) and `nea_roll_arcsec` (about it),
//! once every `update_period_s` while available.

use super::arcs::{ArcSet, cosine_arc};
use crate::astro::moon;
use crate::astro::time::Epoch;
use crate::catalog::PreparedCatalog;
use crate::orbit::Orbit;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Orbit-angle step of the moon test, degrees (the moon moves 0.55° per hour; at GEO one step is
/// 2 minutes).
pub const MOON_STEP_DEG: f64 = 0.5;

/// One body-fixed tracker head (validated).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HeadConfig {
    /// Boresight unit vector in the body frame (x_r, y_r = orbit normal, z_r = nadir).
    pub boresight_body: [f64; 3],
    /// Full cone angle of the circular field of view, degrees.
    pub fov_deg: f64,
    /// Faintest magnitude detected, in the catalog's system.
    pub mag_limit: f64,
    /// Fewest stars in the field for an attitude solution.
    pub min_stars: usize,
    /// Noise-equivalent angle about each axis across the boresight, arcsec (1σ).
    pub nea_cross_arcsec: f64,
    /// Noise-equivalent angle about the boresight, arcsec (1σ).
    pub nea_roll_arcsec: f64,
    /// Time between attitude outputs, s.
    pub update_period_s: f64,
    /// Smallest boresight–sun angle, degrees.
    pub sun_exclusion_deg: f64,
    /// Margin beyond the earth's angular radius the boresight keeps from nadir, degrees.
    pub earth_margin_deg: f64,
    /// Smallest boresight–moon angle, degrees (`None`: no moon test).
    pub moon_exclusion_deg: Option<f64>,
}

impl HeadConfig {
    /// A representative modern head: boresight 45° from zenith toward −orbit normal (away from
    /// the "N" side), 20° field, V ≤ 6.0, 3 stars, 5″ across / 35″ about the boresight, 10 s
    /// updates, sun 45°, earth margin 15°. These are illustrative values, not a datasheet.
    pub fn example() -> Self {
        let s = std::f64::consts::FRAC_1_SQRT_2;
        Self {
            boresight_body: [0.0, -s, -s],
            fov_deg: 20.0,
            mag_limit: 6.0,
            min_stars: 3,
            nea_cross_arcsec: 5.0,
            nea_roll_arcsec: 35.0,
            update_period_s: 10.0,
            sun_exclusion_deg: 45.0,
            earth_margin_deg: 15.0,
            moon_exclusion_deg: None,
        }
    }

    /// Boresight as a unit vector.
    pub fn boresight(&self) -> Vector3<f64> {
        Vector3::from(self.boresight_body).normalize()
    }
}

/// Why a head had no attitude over an outage (checked at the outage's middle).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutageCause {
    /// The boresight is within the sun exclusion.
    Sun,
    /// The boresight is within the earth limb plus margin (all orbit).
    Earth,
    /// The boresight is within the moon exclusion.
    Moon,
    /// Fewer than `min_stars` stars in the field.
    TooFewStars,
}

/// An interval without attitude from a head.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Outage {
    /// Orbit angle where it starts, degrees.
    pub start_deg: f64,
    /// Orbit angle where it ends, degrees.
    pub end_deg: f64,
    /// Start time from the ascending node, s.
    pub start_s: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// The cause at its middle.
    pub cause: OutageCause,
}

/// One head's availability over an orbit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HeadAvailability {
    /// Index of the head.
    pub head: usize,
    /// Fraction of the orbit with an attitude.
    pub available_fraction: f64,
    /// Time-averaged number of stars (within the magnitude limit) in the field.
    pub mean_stars_in_fov: f64,
    /// Fewest stars in the field anywhere on the orbit.
    pub min_stars_in_fov: usize,
    /// Outages, in orbit order (one through the ascending node is split in two).
    pub outages: Vec<Outage>,
    /// Longest outage, s (an outage through the node counts as one).
    pub max_outage_s: f64,
    /// Update times over one orbit, s from the ascending node.
    pub update_times_s: Vec<f64>,
}

/// Availability of all heads.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FixedHeadAvailability {
    /// Orbit period, s.
    pub orbit_period_s: f64,
    /// Per head.
    pub heads: Vec<HeadAvailability>,
    /// Fraction of the orbit with at least one head available.
    pub any_available_fraction: f64,
    /// Longest interval with no head available, s.
    pub max_combined_outage_s: f64,
}

/// (A, R, φ) with s·u(α) = A + R cos(α − φ) for a body-fixed direction b and inertial s.
fn cone_coefficients(orbit: &Orbit, b: &Vector3<f64>, s: &Vector3<f64>) -> (f64, f64, f64) {
    let n = orbit.normal();
    let node = orbit.ascending_node();
    let m = n.cross(&node);
    let (sn, s_node, sm) = (s.dot(&n), s.dot(&node), s.dot(&m));
    let p = -b.z * s_node - b.x * sm;
    let q = b.x * s_node - b.z * sm;
    (b.y * sn, p.hypot(q), q.atan2(p))
}

/// Inertial boresight direction at orbit angle α.
pub fn boresight_inertial(orbit: &Orbit, b: &Vector3<f64>, orbit_angle_rad: f64) -> Vector3<f64> {
    let [x, y, z] = orbit.reference_frame_at(orbit_angle_rad);
    x * b.x + y * b.y + z * b.z
}

fn longest_circular_gap(outages: &ArcSet) -> f64 {
    let arcs = outages.arcs();
    if arcs.is_empty() {
        return 0.0;
    }
    if arcs.len() == 1 && arcs[0] == (0.0, TAU) {
        return TAU;
    }
    let mut longest = arcs.iter().map(|(a, b)| b - a).fold(0.0, f64::max);
    // Join the pieces through 0.
    if let (Some(first), Some(last)) = (arcs.first(), arcs.last()) {
        if first.0 == 0.0 && last.1 == TAU && arcs.len() > 1 {
            longest = longest.max(first.1 + (TAU - last.0));
        }
    }
    longest
}

/// Availability of one head.
pub fn head_availability(
    orbit: &Orbit,
    head: &HeadConfig,
    index: usize,
    sun: &Vector3<f64>,
    epoch: Option<&Epoch>,
    catalog: &PreparedCatalog,
) -> (HeadAvailability, ArcSet) {
    let b = head.boresight();
    let w0 = orbit.rate_rad_s();
    let cos_half_fov = (0.5 * head.fov_deg).to_radians().cos();
    let count = catalog.count_brighter_than(head.mag_limit);
    let arcs: Vec<(f64, f64)> = (0..count)
        .filter_map(|k| {
            let (a, r, phi) = cone_coefficients(orbit, &b, &catalog.unit(k));
            cosine_arc(a, r, phi, cos_half_fov)
        })
        .collect();
    let (enough, mean_stars, fewest) = ArcSet::at_least(&arcs, head.min_stars);

    // Sun: excluded where s·u > cos(exclusion).
    let (a, r, phi) = cone_coefficients(orbit, &b, sun);
    let sun_arc = cosine_arc(a, r, phi, head.sun_exclusion_deg.to_radians().cos())
        .map_or_else(ArcSet::empty, |(c, h)| ArcSet::centred(c, h));
    // Earth: the boresight's angle from nadir (+z_r) is fixed.
    let nadir_angle_deg = b.z.clamp(-1.0, 1.0).acos().to_degrees();
    let earth_blocked = nadir_angle_deg < orbit.earth_angular_radius_deg() + head.earth_margin_deg;
    // Moon: sampled.
    let moon_set = match (head.moon_exclusion_deg, epoch) {
        (Some(excl), Some(e)) => {
            let cos_excl = excl.to_radians().cos();
            let steps = (360.0 / MOON_STEP_DEG).round() as usize;
            let h = TAU / steps as f64;
            let mut blocked = ArcSet::empty();
            for i in 0..steps {
                let alpha = (i as f64 + 0.5) * h;
                let t = e.plus_seconds(alpha / w0);
                let moon_km = moon::moon_direction(&t) * moon::moon_distance_km(&t);
                let dir = (moon_km - orbit.zenith_at(alpha) * orbit.radius_km).normalize();
                if boresight_inertial(orbit, &b, alpha).dot(&dir) > cos_excl {
                    blocked = union(&blocked, &ArcSet::centred(alpha, 0.5 * h));
                }
            }
            blocked
        }
        _ => ArcSet::empty(),
    };
    let available = if earth_blocked {
        ArcSet::empty()
    } else {
        enough
            .intersect(&sun_arc.complement())
            .intersect(&moon_set.complement())
    };
    let outage_set = available.complement();
    let outages = outage_set
        .arcs()
        .iter()
        .map(|&(s, e)| {
            let mid = 0.5 * (s + e);
            let cause = if earth_blocked {
                OutageCause::Earth
            } else if sun_arc.contains(mid) {
                OutageCause::Sun
            } else if moon_set.contains(mid) {
                OutageCause::Moon
            } else {
                OutageCause::TooFewStars
            };
            Outage {
                start_deg: s.to_degrees(),
                end_deg: e.to_degrees(),
                start_s: s / w0,
                duration_s: (e - s) / w0,
                cause,
            }
        })
        .collect();
    let period = orbit.period_s();
    let n_updates = (period / head.update_period_s).ceil() as usize;
    let update_times_s = (0..n_updates)
        .map(|j| j as f64 * head.update_period_s)
        .filter(|&t| t < period && available.contains(t * w0))
        .collect();
    (
        HeadAvailability {
            head: index,
            available_fraction: available.measure() / TAU,
            mean_stars_in_fov: mean_stars,
            min_stars_in_fov: fewest,
            outages,
            max_outage_s: longest_circular_gap(&outage_set) / w0,
            update_times_s,
        },
        available,
    )
}

fn union(a: &ArcSet, b: &ArcSet) -> ArcSet {
    a.complement().intersect(&b.complement()).complement()
}

/// Availability of every head and of the heads combined.
pub fn availability(
    orbit: &Orbit,
    heads: &[HeadConfig],
    sun: &Vector3<f64>,
    epoch: Option<&Epoch>,
    catalog: &PreparedCatalog,
) -> FixedHeadAvailability {
    let mut any = ArcSet::empty();
    let mut out = Vec::with_capacity(heads.len());
    for (i, h) in heads.iter().enumerate() {
        let (ha, set) = head_availability(orbit, h, i, sun, epoch, catalog);
        any = union(&any, &set);
        out.push(ha);
    }
    FixedHeadAvailability {
        orbit_period_s: orbit.period_s(),
        heads: out,
        any_available_fraction: any.measure() / TAU,
        max_combined_outage_s: longest_circular_gap(&any.complement()) / orbit.rate_rad_s(),
    }
}

#[cfg(test)]
mod tests {
    //! The closed-form arcs are checked against direct evaluation of the boresight direction
    //! along the orbit (dense sampling; agreement to the sampling step), and a hand-built case
    //! with a known answer.
    use super::*;
    use crate::catalog::Catalog;

    #[test]
    fn cone_coefficients_match_direct_evaluation() {
        let orbit = Orbit::circular(7000.0, 51.6, 80.0);
        let b = Vector3::new(0.3, -0.5, -0.8).normalize();
        let s = Vector3::new(-0.2, 0.7, 0.4).normalize();
        let (a, r, phi) = cone_coefficients(&orbit, &b, &s);
        for k in 0..100 {
            let alpha = k as f64 * 0.0731;
            let direct = boresight_inertial(&orbit, &b, alpha).dot(&s);
            assert!((direct - (a + r * (alpha - phi).cos())).abs() < 1e-12);
        }
    }

    #[test]
    fn star_count_and_outages_against_sampling() {
        let orbit = Orbit::circular(7000.0, 28.5, 10.0);
        let cat = Catalog::seed1974();
        let prepared = cat.prepare(None);
        let head = HeadConfig {
            mag_limit: 3.0,
            min_stars: 2,
            ..HeadConfig::example()
        };
        let sun = crate::catalog::unit_vector(30.0, 10.0);
        let (ha, available) = head_availability(&orbit, &head, 0, &sun, None, &prepared);
        let b = head.boresight();
        let steps = 20_000;
        let mut agree = 0;
        for i in 0..steps {
            let alpha = (i as f64 + 0.5) * TAU / steps as f64;
            let u = boresight_inertial(&orbit, &b, alpha);
            let in_fov = (0..prepared.count_brighter_than(3.0))
                .filter(|&k| prepared.unit(k).dot(&u) >= (10f64).to_radians().cos())
                .count();
            let sun_ok = u.dot(&sun) <= 45f64.to_radians().cos();
            let nadir_deg = b.z.acos().to_degrees();
            let earth_ok = nadir_deg >= orbit.earth_angular_radius_deg() + 15.0;
            let direct = in_fov >= 2 && sun_ok && earth_ok;
            if direct == available.contains(alpha) {
                agree += 1;
            }
        }
        // Disagreement only within a sampling step of an arc end: a handful of samples.
        assert!(
            steps - agree <= 2 * (ha.outages.len() + 2),
            "{} of {steps}",
            steps - agree
        );
        assert!(ha.available_fraction > 0.0 && ha.available_fraction <= 1.0);
        let outage_total: f64 = ha.outages.iter().map(|o| o.duration_s).sum();
        let period = orbit.period_s();
        assert!((outage_total / period + ha.available_fraction - 1.0).abs() < 1e-9);
        for t in &ha.update_times_s {
            assert!(available.contains(t * orbit.rate_rad_s()));
        }
    }

    #[test]
    fn a_head_looking_at_the_earth_is_never_available() {
        let orbit = Orbit::circular(6878.0, 97.4, 0.0);
        let head = HeadConfig {
            boresight_body: [0.0, 0.0, 1.0],
            ..HeadConfig::example()
        };
        let cat = Catalog::seed1974();
        let r = availability(&orbit, &[head], &Vector3::x(), None, &cat.prepare(None));
        assert_eq!(r.heads[0].available_fraction, 0.0);
        assert_eq!(r.heads[0].outages[0].cause, OutageCause::Earth);
        assert!((r.max_combined_outage_s - orbit.period_s()).abs() < 1e-6);
    }

    #[test]
    fn a_star_on_the_boresight_cone_axis_is_always_in_view() {
        // Boresight along the orbit normal: u(α) = n for all α; a star at n is always seen.
        let orbit = Orbit::geo();
        let cat = Catalog::from_csv("ra_deg,dec_deg,vmag\n0,90,1\n0,89,1\n10,80,1\n", "t").unwrap();
        let head = HeadConfig {
            boresight_body: [0.0, 1.0, 0.0],
            min_stars: 2,
            fov_deg: 4.0,
            sun_exclusion_deg: 10.0,
            ..HeadConfig::example()
        };
        let r = availability(&orbit, &[head], &Vector3::x(), None, &cat.prepare(None));
        assert_eq!(r.heads[0].available_fraction, 1.0);
        assert!((r.heads[0].mean_stars_in_fov - 2.0).abs() < 1e-12);
        assert_eq!(r.heads[0].min_stars_in_fov, 2);
        assert!(r.heads[0].outages.is_empty());
    }
}
