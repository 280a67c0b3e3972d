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
//! outages are the rest, and their time is split by cause ([`OutageTimes`]).
//!
//! The work is split so that many boresights on one orbit share it (the mounting map,
//! [`crate::mounting`]): [`OrbitStars`] holds the stars in the orbit plane's terms (sorted by
//! orbit latitude, so a boresight only looks at the band it can see), [`OrbitExclusions`] the
//! sun, the earth and the moon track;
//! [`head_availability`] is the one-boresight use of the same two. Its measurement is a full attitude with noise-equivalent angles
//! `nea_cross_arcsec` (about each axis across the boresight) and `nea_roll_arcsec` (about it),
//! once every `update_period_s` while available.

use super::arcs::{ArcSet, SweepBuffers, cosine_arc};
use crate::astro::moon;
use crate::astro::time::Epoch;
use crate::catalog::PreparedCatalog;
use crate::orbit::Orbit;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, TAU};

/// Orbit-angle step of the moon test, degrees (the moon moves 0.55° per hour; at GEO one step is
/// 2 minutes).
pub const MOON_STEP_DEG: f64 = 0.5;

/// One body-fixed tracker head (validated).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "HeadOutage"))]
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
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
    /// Outage time by cause over the orbit, s.
    pub outage_by_cause: OutageTimes,
    /// Longest outage, s (an outage through the node counts as one).
    pub max_outage_s: f64,
    /// Update times over one orbit, s from the ascending node.
    pub update_times_s: Vec<f64>,
}

/// Availability of all heads.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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

/// Outage time of one orbit by cause, s. Each instant of an outage is charged to the first
/// cause that applies in the order earth, sun, moon, too few stars (the order of
/// [`Outage::cause`]), so the four add up to the orbit's outage time.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "HeadOutageTimes"))]
pub struct OutageTimes {
    /// Within the sun exclusion, s.
    pub sun_s: f64,
    /// Within the earth limb plus margin, s.
    pub earth_s: f64,
    /// Within the moon exclusion (and not the sun's), s.
    pub moon_s: f64,
    /// Fewer than `min_stars` stars in the field, no exclusion applying, s.
    pub too_few_stars_s: f64,
}

/// (A, R, φ) with s·u(α) = A + R cos(α − φ) for a body-fixed direction b and inertial s.
fn cone_coefficients(orbit: &Orbit, b: &Vector3<f64>, s: &Vector3<f64>) -> (f64, f64, f64) {
    let n = orbit.normal();
    let node = orbit.ascending_node();
    let m = n.cross(&node);
    let (s_node, sm) = (s.dot(&node), s.dot(&m));
    let p = -b.z * s_node - b.x * sm;
    let q = b.x * s_node - b.z * sm;
    (b.y * s.dot(&n), p.hypot(q), q.atan2(p))
}

/// Inertial boresight direction at orbit angle α.
pub fn boresight_inertial(orbit: &Orbit, b: &Vector3<f64>, orbit_angle_rad: f64) -> Vector3<f64> {
    let [x, y, z] = orbit.reference_frame_at(orbit_angle_rad);
    x * b.x + y * b.y + z * b.z
}

/// The stars of a prepared catalog in the terms of one orbit plane, prepared once for every
/// boresight evaluated on that orbit (one head, or every direction of a mounting map).
///
/// With the star's orbit-plane components s·N + i s·(n × N) = ρ e^{iψ} and the boresight's
/// −b_z + i b_x = β e^{iθ}, the cone coefficients of the module documentation are
/// A = b_y (s·n), R = β ρ, φ = ψ + θ: ρ and ψ are computed once per star, so a boresight costs
/// one arccosine per star (the arc's half-width acos((cos h − A)/R)).
///
/// A boresight sweeps the cone s·n = b_y about the orbit normal, so a star of orbit latitude
/// δ_s = asin(s·n) can enter a field of half-angle h only if |δ_s − asin(b_y)| ≤ h: the stars are
/// kept sorted by s·n and a boresight's candidates are the band found by two binary searches
/// (with a margin of 1e-6 rad, far above rounding: stars just outside give no arc anyway).
#[derive(Debug, Clone)]
pub struct OrbitStars {
    /// Per star, sorted by s·n: s·n, ρ, ψ, and the entry in the prepared catalog.
    sn: Vec<f64>,
    rho: Vec<f64>,
    psi: Vec<f64>,
    entry: Vec<u32>,
    /// Magnitudes of the prepared catalog's first entries (the ones kept), ascending.
    mag: Vec<f64>,
}

/// Margin of the star band of [`OrbitStars`], radians (far above rounding, far below any field).
const BAND_MARGIN_RAD: f64 = 1e-6;

impl OrbitStars {
    /// The stars of `catalog` with magnitude ≤ `mag_limit` on `orbit`.
    pub fn new(orbit: &Orbit, catalog: &PreparedCatalog, mag_limit: f64) -> Self {
        let n = orbit.normal();
        let node = orbit.ascending_node();
        let m = n.cross(&node);
        let count = catalog.count_brighter_than(mag_limit);
        let mut order: Vec<(f64, u32)> = (0..count)
            .map(|k| (catalog.unit(k).dot(&n), k as u32))
            .collect();
        order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut out = Self {
            sn: Vec::with_capacity(count),
            rho: Vec::with_capacity(count),
            psi: Vec::with_capacity(count),
            entry: Vec::with_capacity(count),
            mag: catalog.mag[..count].to_vec(),
        };
        for (sn, k) in order {
            let s = catalog.unit(k as usize);
            let (p, q) = (s.dot(&node), s.dot(&m));
            out.sn.push(sn);
            out.rho.push(p.hypot(q));
            out.psi.push(q.atan2(p));
            out.entry.push(k);
        }
        out
    }

    /// The field crossings of a head with boresight `b` (unit): every star's arc as (centre,
    /// half-width), in order of s·n, into `arcs`.
    fn arcs_into(&self, b: &Vector3<f64>, head: &HeadConfig, arcs: &mut Vec<(f64, f64)>) {
        let half_fov = (0.5 * head.fov_deg).to_radians();
        let cos_half_fov = half_fov.cos();
        let count = self.mag.partition_point(|&m| m <= head.mag_limit) as u32;
        let beta = b.x.hypot(b.z);
        let theta = b.x.atan2(-b.z);
        let lat = b.y.clamp(-1.0, 1.0).asin();
        let (lo, hi) = (
            lat - half_fov - BAND_MARGIN_RAD,
            lat + half_fov + BAND_MARGIN_RAD,
        );
        let first = if lo <= -FRAC_PI_2 {
            0
        } else {
            let lo = lo.sin();
            self.sn.partition_point(|&d| d < lo)
        };
        let last = if hi >= FRAC_PI_2 {
            self.sn.len()
        } else {
            let hi = hi.sin();
            self.sn.partition_point(|&d| d <= hi)
        };
        arcs.clear();
        for i in first..last.max(first) {
            if self.entry[i] >= count {
                continue;
            }
            let arc = cosine_arc(
                b.y * self.sn[i],
                beta * self.rho[i],
                self.psi[i] + theta,
                cos_half_fov,
            );
            if let Some(arc) = arc {
                arcs.push(arc);
            }
        }
    }

    /// Where a head with boresight `b` (unit) has at least `min_stars` stars in its field, the
    /// time-average number and the fewest. With `sets = false` only the mean is computed (the
    /// set is empty and the fewest 0): for boresights the earth blinds anyway.
    pub fn coverage(
        &self,
        b: &Vector3<f64>,
        head: &HeadConfig,
        sets: bool,
        scratch: &mut HeadScratch,
    ) -> StarCoverage {
        self.arcs_into(b, head, &mut scratch.arcs);
        if sets {
            let (enough, mean, fewest) =
                ArcSet::at_least_with(&scratch.arcs, head.min_stars, &mut scratch.sweep);
            StarCoverage {
                enough,
                mean_stars_in_fov: mean,
                min_stars_in_fov: fewest,
            }
        } else {
            StarCoverage {
                enough: ArcSet::empty(),
                mean_stars_in_fov: ArcSet::mean_cover(&scratch.arcs),
                min_stars_in_fov: 0,
            }
        }
    }

    /// The candidates' arcs by a scan of every star (no band), for tests of the band.
    #[cfg(test)]
    fn arcs_full_scan(&self, b: &Vector3<f64>, head: &HeadConfig) -> Vec<(f64, f64)> {
        let cos_half_fov = (0.5 * head.fov_deg).to_radians().cos();
        let count = self.mag.partition_point(|&m| m <= head.mag_limit) as u32;
        (0..self.sn.len())
            .filter(|&i| self.entry[i] < count)
            .filter_map(|i| {
                cosine_arc(
                    b.y * self.sn[i],
                    b.x.hypot(b.z) * self.rho[i],
                    self.psi[i] + b.x.atan2(-b.z),
                    cos_half_fov,
                )
            })
            .collect()
    }
}

/// Reusable buffers of [`OrbitStars::coverage`].
#[derive(Debug, Clone, Default)]
pub struct HeadScratch {
    arcs: Vec<(f64, f64)>,
    sweep: SweepBuffers,
}

/// Where a head sees enough stars over one orbit.
#[derive(Debug, Clone, PartialEq)]
pub struct StarCoverage {
    /// Orbit angles with at least `min_stars` stars in the field.
    pub enough: ArcSet,
    /// Time-averaged number of stars in the field.
    pub mean_stars_in_fov: f64,
    /// Fewest stars in the field anywhere on the orbit.
    pub min_stars_in_fov: usize,
}

/// The sun, the earth and the moon over one orbit: the orbit, the sun direction (fixed over the
/// orbit) and, for a run with an epoch and a moon exclusion, the moon seen from the spacecraft
/// with the orbit frame at the middle of each [`MOON_STEP_DEG`] step, computed once for every
/// boresight.
#[derive(Debug, Clone)]
pub struct OrbitExclusions {
    orbit: Orbit,
    sun: Vector3<f64>,
    /// (x_r, y_r, z_r, moon direction) at each step's middle.
    moon: Option<Vec<[Vector3<f64>; 4]>>,
}

impl OrbitExclusions {
    /// The exclusions of `orbit` with the sun at `sun`; the moon track when `with_moon` and an
    /// epoch (of orbit angle 0) are given.
    pub fn new(orbit: &Orbit, sun: &Vector3<f64>, epoch: Option<&Epoch>, with_moon: bool) -> Self {
        let moon = match (with_moon, epoch) {
            (true, Some(e)) => {
                let w0 = orbit.rate_rad_s();
                let steps = (360.0 / MOON_STEP_DEG).round() as usize;
                let h = TAU / steps as f64;
                Some(
                    (0..steps)
                        .map(|i| {
                            let alpha = (i as f64 + 0.5) * h;
                            let t = e.plus_seconds(alpha / w0);
                            let moon_km = moon::moon_direction(&t) * moon::moon_distance_km(&t);
                            let dir =
                                (moon_km - orbit.zenith_at(alpha) * orbit.radius_km).normalize();
                            let [x, y, z] = orbit.reference_frame_at(alpha);
                            [x, y, z, dir]
                        })
                        .collect(),
                )
            }
            _ => None,
        };
        Self {
            orbit: *orbit,
            sun: *sun,
            moon,
        }
    }

    /// The orbit.
    pub fn orbit(&self) -> &Orbit {
        &self.orbit
    }

    /// Whether the earth (limb plus margin) blinds boresight `b` all orbit: its angle from
    /// nadir (+z_r) is fixed.
    pub fn earth_blocks(&self, b: &Vector3<f64>, head: &HeadConfig) -> bool {
        let nadir_angle_deg = b.z.clamp(-1.0, 1.0).acos().to_degrees();
        nadir_angle_deg < self.orbit.earth_angular_radius_deg() + head.earth_margin_deg
    }

    /// A head's availability over the orbit, from its star coverage on the same orbit.
    pub fn head_orbit(
        &self,
        b: &Vector3<f64>,
        head: &HeadConfig,
        stars: StarCoverage,
    ) -> HeadOrbit {
        let orbit = &self.orbit;
        // Sun: excluded where s·u > cos(exclusion).
        let (a, r, phi) = cone_coefficients(orbit, b, &self.sun);
        let sun_arc = cosine_arc(a, r, phi, head.sun_exclusion_deg.to_radians().cos())
            .map_or_else(ArcSet::empty, |(c, h)| ArcSet::centred(c, h));
        let earth_blocked = self.earth_blocks(b, head);
        // Moon: sampled at each step's middle; runs of blocked steps are whole arcs.
        let moon_set = match (head.moon_exclusion_deg, &self.moon) {
            (Some(excl), Some(track)) => {
                let cos_excl = excl.to_radians().cos();
                ArcSet::from_steps(
                    track
                        .iter()
                        .map(|[x, y, z, dir]| (x * b.x + y * b.y + z * b.z).dot(dir) > cos_excl),
                    track.len(),
                )
            }
            _ => ArcSet::empty(),
        };
        let available = if earth_blocked {
            ArcSet::empty()
        } else {
            stars
                .enough
                .intersect(&sun_arc.complement())
                .intersect(&moon_set.complement())
        };
        HeadOrbit {
            rate_rad_s: orbit.rate_rad_s(),
            available,
            earth_blocked,
            sun_arc,
            moon_set,
            stars,
        }
    }
}

/// One head's availability over one orbit, as sets of orbit angle.
#[derive(Debug, Clone, PartialEq)]
pub struct HeadOrbit {
    /// Orbit rate ω₀, rad/s.
    pub rate_rad_s: f64,
    /// Orbit angles with an attitude.
    pub available: ArcSet,
    /// Whether the earth blinds the boresight all orbit.
    pub earth_blocked: bool,
    /// Orbit angles within the sun exclusion.
    pub sun_arc: ArcSet,
    /// Orbit angles within the moon exclusion (sampled steps).
    pub moon_set: ArcSet,
    /// The star coverage.
    pub stars: StarCoverage,
}

impl HeadOrbit {
    /// Fraction of the orbit with an attitude.
    pub fn available_fraction(&self) -> f64 {
        self.available.measure() / TAU
    }

    /// Longest outage, s (an outage through the node counts as one).
    pub fn max_outage_s(&self) -> f64 {
        self.available.complement().longest_wrapping_arc() / self.rate_rad_s
    }

    /// The outage intervals in orbit order, with the cause at each one's middle.
    pub fn outages(&self) -> Vec<Outage> {
        let w0 = self.rate_rad_s;
        self.available
            .complement()
            .arcs()
            .iter()
            .map(|&(s, e)| {
                let mid = 0.5 * (s + e);
                let cause = if self.earth_blocked {
                    OutageCause::Earth
                } else if self.sun_arc.contains(mid) {
                    OutageCause::Sun
                } else if self.moon_set.contains(mid) {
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
            .collect()
    }

    /// Outage time by cause (see [`OutageTimes`]).
    pub fn outage_times(&self) -> OutageTimes {
        let w0 = self.rate_rad_s;
        if self.earth_blocked {
            return OutageTimes {
                earth_s: TAU / w0,
                ..OutageTimes::default()
            };
        }
        let not_sun = self.sun_arc.complement();
        // `+ 0.0`: an empty set's measure is −0.0.
        let time = |set: &ArcSet| set.measure() / w0 + 0.0;
        OutageTimes {
            sun_s: time(&self.sun_arc),
            earth_s: 0.0,
            moon_s: time(&self.moon_set.intersect(&not_sun)),
            too_few_stars_s: time(
                &self
                    .stars
                    .enough
                    .complement()
                    .intersect(&not_sun)
                    .intersect(&self.moon_set.complement()),
            ),
        }
    }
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
    let stars = OrbitStars::new(orbit, catalog, head.mag_limit);
    let exclusions = OrbitExclusions::new(orbit, sun, epoch, head.moon_exclusion_deg.is_some());
    head_availability_on(
        &stars,
        &exclusions,
        head,
        index,
        &mut HeadScratch::default(),
    )
}

/// Availability of one head from an orbit's prepared stars and exclusions.
pub fn head_availability_on(
    stars: &OrbitStars,
    exclusions: &OrbitExclusions,
    head: &HeadConfig,
    index: usize,
    scratch: &mut HeadScratch,
) -> (HeadAvailability, ArcSet) {
    let b = head.boresight();
    let cover = stars.coverage(&b, head, true, scratch);
    let ho = exclusions.head_orbit(&b, head, cover);
    let w0 = ho.rate_rad_s;
    let period = exclusions.orbit().period_s();
    let n_updates = (period / head.update_period_s).ceil() as usize;
    let update_times_s = (0..n_updates)
        .map(|j| j as f64 * head.update_period_s)
        .filter(|&t| t < period && ho.available.contains(t * w0))
        .collect();
    (
        HeadAvailability {
            head: index,
            available_fraction: ho.available_fraction(),
            mean_stars_in_fov: ho.stars.mean_stars_in_fov,
            min_stars_in_fov: ho.stars.min_stars_in_fov,
            outages: ho.outages(),
            outage_by_cause: ho.outage_times(),
            max_outage_s: ho.max_outage_s(),
            update_times_s,
        },
        ho.available,
    )
}

/// Availability of every head and of the heads combined.
pub fn availability(
    orbit: &Orbit,
    heads: &[HeadConfig],
    sun: &Vector3<f64>,
    epoch: Option<&Epoch>,
    catalog: &PreparedCatalog,
) -> FixedHeadAvailability {
    let mag_limit = heads
        .iter()
        .map(|h| h.mag_limit)
        .fold(f64::NEG_INFINITY, f64::max);
    let stars = OrbitStars::new(orbit, catalog, mag_limit);
    let with_moon = heads.iter().any(|h| h.moon_exclusion_deg.is_some());
    let exclusions = OrbitExclusions::new(orbit, sun, epoch, with_moon);
    let mut scratch = HeadScratch::default();
    let mut any = ArcSet::empty();
    let mut out = Vec::with_capacity(heads.len());
    for (i, h) in heads.iter().enumerate() {
        let (ha, set) = head_availability_on(&stars, &exclusions, h, i, &mut scratch);
        any = any.union(&set);
        out.push(ha);
    }
    FixedHeadAvailability {
        orbit_period_s: orbit.period_s(),
        heads: out,
        any_available_fraction: any.measure() / TAU,
        max_combined_outage_s: any.complement().longest_wrapping_arc() / orbit.rate_rad_s(),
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
        let (mut sun_samples, mut star_samples) = (0usize, 0usize);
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
            if !sun_ok {
                sun_samples += 1;
            } else if in_fov < 2 {
                star_samples += 1;
            }
        }
        // Outage time by cause (earth, sun, moon, stars in that order) against the sampled
        // causes: within a sample per arc end.
        let period = orbit.period_s();
        let tol = (2 * (ha.outages.len() + 2)) as f64 / steps as f64;
        let times = ha.outage_by_cause;
        assert!((times.sun_s / period - sun_samples as f64 / steps as f64).abs() <= tol);
        assert!((times.too_few_stars_s / period - star_samples as f64 / steps as f64).abs() <= tol);
        assert!(
            times.sun_s > 0.0 && times.too_few_stars_s > 0.0,
            "{times:?}"
        );
        assert_eq!((times.earth_s, times.moon_s), (0.0, 0.0));
        let sum = times.sun_s + times.earth_s + times.moon_s + times.too_few_stars_s;
        assert!((sum / period + ha.available_fraction - 1.0).abs() < 1e-9);
        // Disagreement only within a sampling step of an arc end: a handful of samples.
        assert!(
            steps - agree <= 2 * (ha.outages.len() + 2),
            "{} of {steps}",
            steps - agree
        );
        assert!(ha.available_fraction > 0.0 && ha.available_fraction <= 1.0);
        let outage_total: f64 = ha.outages.iter().map(|o| o.duration_s).sum();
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

    /// The moon test samples every [`MOON_STEP_DEG`]: a passage of the moon through the
    /// exclusion is one outage as long as its run of blocked steps (the union of per-step
    /// arcs it replaced left 1e-14 rad slivers of "availability" between steps, so a 700 s moon
    /// outage was reported as 21 outages of ≤ 39 s). Compared with a direct count of blocked
    /// steps; exact up to rounding of the step edges.
    #[test]
    fn a_moon_passage_is_one_outage() {
        let orbit = Orbit::circular(6878.137, 97.4, 0.0);
        let epoch = Epoch::parse_iso8601("2026-06-21T06:00:00Z").unwrap();
        let head = HeadConfig {
            boresight_body: [-0.6, 0.2, -0.7],
            mag_limit: 5.0,
            moon_exclusion_deg: Some(30.0),
            ..HeadConfig::example()
        };
        let cat = Catalog::hipparcos();
        let prepared = cat.prepare(Some(&epoch));
        let sun = crate::astro::sun::sun_direction(&epoch);
        let (ha, _) = head_availability(&orbit, &head, 0, &sun, Some(&epoch), &prepared);
        let steps = (360.0 / MOON_STEP_DEG).round() as usize;
        let h = TAU / steps as f64;
        let b = head.boresight();
        let blocked: Vec<bool> = (0..steps)
            .map(|i| {
                let alpha = (i as f64 + 0.5) * h;
                let t = epoch.plus_seconds(alpha / orbit.rate_rad_s());
                let moon_km = moon::moon_direction(&t) * moon::moon_distance_km(&t);
                let dir = (moon_km - orbit.zenith_at(alpha) * orbit.radius_km).normalize();
                boresight_inertial(&orbit, &b, alpha).dot(&dir) > 30f64.to_radians().cos()
            })
            .collect();
        let runs = (0..steps)
            .filter(|&i| blocked[i] && !blocked[(i + steps - 1) % steps])
            .count();
        let n_blocked = blocked.iter().filter(|&&x| x).count();
        assert!(n_blocked > 10, "the case must have a moon passage");
        let moon: Vec<&Outage> = ha
            .outages
            .iter()
            .filter(|o| o.cause == OutageCause::Moon)
            .collect();
        assert_eq!(moon.len(), runs);
        let moon_s: f64 = moon.iter().map(|o| o.duration_s).sum();
        let expected_s = n_blocked as f64 * h / orbit.rate_rad_s();
        assert!(
            (moon_s - expected_s).abs() < 1e-9,
            "{moon_s} vs {expected_s}"
        );
        assert!((ha.outage_by_cause.moon_s - expected_s).abs() < 1e-9);
        assert!((ha.max_outage_s - expected_s).abs() < 1e-9);
    }

    /// The band finds exactly the stars a scan of every star finds (the same arcs, in the same
    /// order), for boresights all over the sphere, fields of 1°–60° and magnitude limits that
    /// cut the prepared list; and the star-phase form of the cone coefficients (A, βρ, ψ + θ)
    /// is [`cone_coefficients`] (to rounding: 1e-12).
    #[test]
    fn the_band_equals_the_full_scan_and_the_phase_form_the_cone() {
        let orbit = Orbit::circular(7000.0, 51.6, 33.0);
        let cat = Catalog::hipparcos();
        let prepared = cat.prepare(None);
        let stars = OrbitStars::new(&orbit, &prepared, 6.5);
        let mut found = 0;
        for i in 0..200 {
            let y = 1.0 - (2 * i + 1) as f64 / 200.0;
            let r = (1.0 - y * y).sqrt();
            let lon = i as f64 * 2.399_963;
            let head = HeadConfig {
                boresight_body: [r * lon.cos(), y, r * lon.sin()],
                fov_deg: [1.0, 8.0, 20.0, 60.0][i % 4],
                mag_limit: [4.0, 5.5, 6.5][i % 3],
                min_stars: 1 + i % 4,
                ..HeadConfig::example()
            };
            let b = head.boresight();
            let mut band = Vec::new();
            stars.arcs_into(&b, &head, &mut band);
            assert_eq!(band, stars.arcs_full_scan(&b, &head), "boresight {b:?}");
            found += band.len();
        }
        assert!(found > 10_000, "{found}");
        let b = Vector3::new(0.3, -0.5, -0.8).normalize();
        let n = orbit.normal();
        let node = orbit.ascending_node();
        let m = n.cross(&node);
        for k in 0..500 {
            let s = prepared.unit(k);
            let (a, r, phi) = cone_coefficients(&orbit, &b, &s);
            let (p, q) = (s.dot(&node), s.dot(&m));
            let (r2, phi2) = (b.x.hypot(b.z) * p.hypot(q), q.atan2(p) + b.x.atan2(-b.z));
            assert!((a - b.y * s.dot(&n)).abs() < 1e-15);
            assert!((r - r2).abs() < 1e-12);
            let d = (phi - phi2).rem_euclid(TAU);
            assert!(d.min(TAU - d) < 1e-12, "{phi} {phi2}");
        }
    }
}
