//! Star availability over one orbit — the report's LOOK1 (App. A), generalised (spec §3).
//!
//! For each star s (unit vector, mean equator and equinox of the run's epoch) brighter than the
//! magnitude limit and outside the sun exclusion, the two scan-plane crossings are found
//! analytically: with n the orbit normal and w = normalize(s − (s·n)n), the zenith points along w
//! at orbit angle α₁ = atan2(n·(N × w), N·w) and the star is seen at γ₁ = atan2(s·n, s·w); half an
//! orbit later the zenith is −w and γ₂ = atan2(s·n, −s·w). A crossing is a sighting when γ lies in
//! the gimbal freedom, the LOS clears the earth limb by the margin, and (if enabled) the moon
//! exclusion. Sightings are sorted by orbit angle; t = α/ω₀ from the ascending node; gaps are the
//! differences of successive α, wrapping at 360°.
//!
//! The kernel avoids trigonometry for rejected stars: a crossing's LOS in the scan plane has
//! (sin γ, cos γ) = (s·n, ±√(1 − (s·n)²)), and "γ inside an arc of half-width h about γ_c" is
//! cos(γ − γ_c) ≥ cos h. Angles are computed only for the sightings kept.
//!
//! The sun direction is held fixed over the orbit (as in LOOK1); the moon is evaluated at each
//! sighting's time, seen from the spacecraft (parallax matters at GEO: up to 6°).

use crate::astro::moon;
use crate::astro::time::Epoch;
use crate::catalog::{CatalogInfo, PreparedCatalog};
use crate::orbit::Orbit;
use crate::tracker::TrackerConfig;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Gaps within this of the largest count as tied with it, degrees (far above rounding, far
/// below any physical difference: 1e-9° is 0.1 ms of GEO orbit motion).
pub const GAP_TIE_DEG: f64 = 1e-9;

/// Width of the gap-histogram bins, degrees of orbit angle (report Fig. 3-1 uses whole degrees).
pub const GAP_HISTOGRAM_BIN_DEG: f64 = 2.0;

/// Which scan-plane crossing of a star a sighting is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Crossing {
    /// Zenith along the star's orbit-plane projection: γ = atan2(s·n, +|s_⊥|), |γ| ≤ 90°.
    First,
    /// Half an orbit later: γ = atan2(s·n, −|s_⊥|), |γ| ≥ 90°.
    Second,
}

/// The star of a sighting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SightedStar {
    /// Catalog number.
    pub id: u32,
    /// Display name.
    pub name: String,
    /// Magnitude in the catalog's magnitude system (named in the result's `catalog`).
    pub mag: f64,
    /// Index in the catalog's star list.
    pub catalog_index: u32,
}

/// Signed margins of a sighting to each constraint, degrees (> 0: satisfied).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Margins {
    /// To the nearer gimbal limit.
    pub gimbal_deg: f64,
    /// To the sun exclusion cone.
    pub sun_deg: f64,
    /// To the earth limb plus margin.
    pub earth_deg: f64,
    /// To the moon exclusion cone (when enabled).
    pub moon_deg: Option<f64>,
}

/// One star sighting: a scan-plane crossing inside every constraint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Sighting {
    /// Time from the ascending-node crossing, s.
    pub t_s: f64,
    /// Orbit angle α from the ascending node, degrees in [0, 360).
    pub orbit_angle_deg: f64,
    /// Gimbal-plane angle γ of the LOS (from zenith toward the orbit normal), degrees.
    pub gimbal_deg: f64,
    /// Gimbal angle relative to the boresight, degrees.
    pub gimbal_relative_deg: f64,
    /// Which crossing.
    pub crossing: Crossing,
    /// The star.
    pub star: SightedStar,
    /// Margins to the constraints.
    pub margins: Margins,
    /// Orbit angle to the next sighting (wrapping), degrees.
    pub gap_after_deg: f64,
    /// Time the star stays in a cross-scan field of view, s (when a FOV is given).
    pub pass_duration_s: Option<f64>,
}

/// Counts of rejected stars and crossings, by the first test that failed (spec §3 order).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Rejections {
    /// Stars fainter than the magnitude limit.
    pub magnitude: usize,
    /// Stars inside the sun exclusion.
    pub sun: usize,
    /// Stars on the orbit normal (no defined crossing; always in the scan plane).
    pub on_orbit_normal: usize,
    /// Crossings outside the gimbal freedom.
    pub gimbal: usize,
    /// Crossings with the LOS too close to the earth.
    pub earth: usize,
    /// Crossings inside the moon exclusion.
    pub moon: usize,
}

/// One bin of the gap histogram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct HistogramBin {
    /// Lower edge, degrees (inclusive).
    pub lower_deg: f64,
    /// Upper edge, degrees (exclusive).
    pub upper_deg: f64,
    /// Number of gaps in the bin.
    pub count: usize,
}

/// Gap statistics over one orbit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct GapStats {
    /// Number of gaps: one after each sighting, wrapping (0 without sightings).
    pub count: usize,
    /// Largest gap, degrees of orbit angle (360 without sightings).
    pub max_deg: f64,
    /// Largest gap, s.
    pub max_s: f64,
    /// Mean gap, degrees (360 / count).
    pub mean_deg: f64,
    /// Orbit angle where the largest gap starts, degrees (`None` without sightings); of tied
    /// largest gaps, the first in orbit order.
    pub max_start_deg: Option<f64>,
    /// Orbit angle where the largest gap ends, degrees.
    pub max_end_deg: Option<f64>,
    /// Histogram of gap lengths (report Fig. 3-1), bins of [`GAP_HISTOGRAM_BIN_DEG`].
    pub histogram: Vec<HistogramBin>,
}

/// Result of one availability analysis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct AvailabilityResult {
    /// Orbit period, s.
    pub orbit_period_s: f64,
    /// Orbit rate ω₀, rad/s.
    pub orbit_rate_rad_s: f64,
    /// Earth angular radius seen from the orbit, degrees.
    pub earth_angular_radius_deg: f64,
    /// The catalog used (and the magnitude system of every `mag`).
    pub catalog: CatalogInfo,
    /// Sun unit vector used (frame of the run).
    pub sun_direction: [f64; 3],
    /// Sightings, in orbit-angle order.
    pub sightings: Vec<Sighting>,
    /// Gap statistics.
    pub gaps: GapStats,
    /// Why the other stars and crossings were not sighted.
    pub rejections: Rejections,
}

/// Inputs of one availability run.
#[derive(Debug, Clone, Copy)]
pub struct AvailabilityInput<'a> {
    /// The orbit.
    pub orbit: &'a Orbit,
    /// The tracker.
    pub tracker: &'a TrackerConfig,
    /// Unit vector to the sun (frame of the run).
    pub sun: Vector3<f64>,
    /// The epoch of orbit angle 0, when the run has a date (needed for the moon test).
    pub epoch: Option<Epoch>,
}

/// A crossing kept by the kernel (before names and margins are attached). Kept to 16 bytes:
/// on million-star catalogs sorting these dominates the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RawSighting {
    /// Orbit angle, radians in [0, 2π).
    pub orbit_angle_rad: f64,
    /// Entry in the prepared catalog.
    pub entry: u32,
    /// Which crossing.
    pub crossing: Crossing,
}

impl RawSighting {
    /// (sin γ, cos γ) of the crossing's gimbal angle: (s·n, ±√(1 − (s·n)²)).
    pub fn gimbal_sin_cos(&self, catalog: &PreparedCatalog, orbit: &Orbit) -> (f64, f64) {
        let d = catalog.unit(self.entry as usize).dot(&orbit.normal());
        let c = (1.0 - d * d).max(0.0).sqrt();
        match self.crossing {
            Crossing::First => (d, c),
            Crossing::Second => (d, -c),
        }
    }
}

/// Precomputed constants of the kernel.
struct Kernel {
    n: Vector3<f64>,
    node: Vector3<f64>,
    n_cross_node: Vector3<f64>,
    sun: Vector3<f64>,
    cos_sun_exclusion: f64,
    sin_centre: f64,
    cos_centre: f64,
    cos_half_span: f64,
    full_circle: bool,
    min_cos_gimbal_earth: f64,
}

impl Kernel {
    fn new(input: &AvailabilityInput<'_>) -> Self {
        let t = input.tracker;
        let n = input.orbit.normal();
        let node = input.orbit.ascending_node();
        let centre = t.gimbal_centre_deg().to_radians();
        let half_span = 0.5 * t.gimbal_span_deg();
        // LOS at γ is blocked by the earth when 180° − |γ| < ρ_E + margin, i.e. when
        // cos γ < −cos(ρ_E + margin).
        let limit = input.orbit.earth_angular_radius_deg() + t.earth_margin_deg;
        Self {
            n,
            node,
            n_cross_node: n.cross(&node),
            sun: input.sun,
            cos_sun_exclusion: t.sun_exclusion_deg.to_radians().cos(),
            sin_centre: centre.sin(),
            cos_centre: centre.cos(),
            cos_half_span: half_span.to_radians().cos(),
            full_circle: half_span >= 180.0,
            min_cos_gimbal_earth: -limit.min(180.0).to_radians().cos(),
        }
    }

    /// Whether (sin γ, cos γ) lies within the gimbal freedom.
    #[inline(always)]
    fn in_gimbal(&self, sin_g: f64, cos_g: f64) -> bool {
        self.full_circle || cos_g * self.cos_centre + sin_g * self.sin_centre >= self.cos_half_span
    }
}

/// Finds the crossings of the first `count` prepared stars that pass every geometric test
/// except the moon's, appending them (unsorted) to `out`, and counts rejections.
fn scan(
    kernel: &Kernel,
    catalog: &PreparedCatalog,
    count: usize,
    out: &mut Vec<RawSighting>,
    rejections: &mut Rejections,
) {
    let (xs, ys, zs) = (
        &catalog.x[..count],
        &catalog.y[..count],
        &catalog.z[..count],
    );
    let (n, sun) = (&kernel.n, &kernel.sun);
    for k in 0..count {
        let (x, y, z) = (xs[k], ys[k], zs[k]);
        if x * sun.x + y * sun.y + z * sun.z > kernel.cos_sun_exclusion {
            rejections.sun += 1;
            continue;
        }
        let d = x * n.x + y * n.y + z * n.z;
        let c2 = 1.0 - d * d;
        if c2 <= 1e-24 {
            rejections.on_orbit_normal += 1;
            continue;
        }
        let c = c2.sqrt();
        // Orbit angle of the first crossing: the zenith along w ∝ s − d n. Since N and n × N are
        // both ⊥ n, α₁ = atan2((n × N)·s, N·s); the second crossing is half an orbit later.
        let mut alpha_first = None;
        for (cos_g, crossing) in [(c, Crossing::First), (-c, Crossing::Second)] {
            if !kernel.in_gimbal(d, cos_g) {
                rejections.gimbal += 1;
            } else if cos_g < kernel.min_cos_gimbal_earth {
                rejections.earth += 1;
            } else {
                let a1 = *alpha_first.get_or_insert_with(|| {
                    let p = x * kernel.node.x + y * kernel.node.y + z * kernel.node.z;
                    let q = x * kernel.n_cross_node.x
                        + y * kernel.n_cross_node.y
                        + z * kernel.n_cross_node.z;
                    q.atan2(p)
                });
                // a1 ∈ [−π, π]: map both crossings to [0, 2π) without a division.
                let alpha = match crossing {
                    Crossing::First if a1 < 0.0 => a1 + std::f64::consts::TAU,
                    Crossing::First => a1,
                    Crossing::Second => a1 + std::f64::consts::PI,
                };
                out.push(RawSighting {
                    orbit_angle_rad: if alpha >= std::f64::consts::TAU {
                        0.0
                    } else {
                        alpha
                    },
                    entry: k as u32,
                    crossing,
                });
            }
        }
    }
}

/// Gap statistics of sorted orbit angles (radians).
fn gap_stats(sorted_angles_rad: &[f64], orbit_rate_rad_s: f64) -> (GapStats, Vec<f64>) {
    let n = sorted_angles_rad.len();
    if n == 0 {
        return (
            GapStats {
                count: 0,
                max_deg: 360.0,
                max_s: std::f64::consts::TAU / orbit_rate_rad_s,
                mean_deg: 360.0,
                max_start_deg: None,
                max_end_deg: None,
                histogram: histogram(&[360.0]),
            },
            vec![],
        );
    }
    let gaps_deg: Vec<f64> = (0..n)
        .map(|i| {
            let next = if i + 1 < n {
                sorted_angles_rad[i + 1]
            } else {
                sorted_angles_rad[0] + std::f64::consts::TAU
            };
            (next - sorted_angles_rad[i]).to_degrees()
        })
        .collect();
    let max_deg = gaps_deg.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    // Gaps that are equal in exact arithmetic (symmetric star pairs) can differ in the last bit
    // between platforms' math libraries: the largest gap is the first, in orbit order, within
    // [`GAP_TIE_DEG`] of the maximum, so its position is the same everywhere.
    let imax = gaps_deg
        .iter()
        .position(|&g| g >= max_deg - GAP_TIE_DEG)
        .expect("n > 0");
    let start = sorted_angles_rad[imax].to_degrees();
    (
        GapStats {
            count: n,
            max_deg,
            max_s: max_deg.to_radians() / orbit_rate_rad_s,
            mean_deg: 360.0 / n as f64,
            max_start_deg: Some(start),
            max_end_deg: Some((start + max_deg).rem_euclid(360.0)),
            histogram: histogram(&gaps_deg),
        },
        gaps_deg,
    )
}

fn histogram(gaps_deg: &[f64]) -> Vec<HistogramBin> {
    let max = gaps_deg.iter().cloned().fold(0.0, f64::max);
    let bins = ((max / GAP_HISTOGRAM_BIN_DEG).floor() as usize + 1).min(181);
    let mut counts = vec![0usize; bins];
    for g in gaps_deg {
        let b = ((g / GAP_HISTOGRAM_BIN_DEG).floor() as usize).min(bins - 1);
        counts[b] += 1;
    }
    counts
        .into_iter()
        .enumerate()
        .map(|(i, count)| HistogramBin {
            lower_deg: i as f64 * GAP_HISTOGRAM_BIN_DEG,
            upper_deg: (i + 1) as f64 * GAP_HISTOGRAM_BIN_DEG,
            count,
        })
        .collect()
}

/// Unit vector from the spacecraft to the moon at orbit angle α (radians) of a run at `epoch`.
fn moon_from_spacecraft(orbit: &Orbit, epoch: &Epoch, orbit_angle_rad: f64) -> Vector3<f64> {
    let t = epoch.plus_seconds(orbit_angle_rad / orbit.rate_rad_s());
    let moon_km = moon::moon_direction(&t) * moon::moon_distance_km(&t);
    let sc_km = orbit.zenith_at(orbit_angle_rad) * orbit.radius_km;
    (moon_km - sc_km).normalize()
}

/// LOS unit vector (inertial) of a sighting with gimbal angle (sin γ, cos γ).
fn los_inertial(orbit: &Orbit, raw: &RawSighting, (sin_g, cos_g): (f64, f64)) -> Vector3<f64> {
    let [_, y, z] = orbit.reference_frame_at(raw.orbit_angle_rad);
    y * sin_g - z * cos_g
}

/// Applies the moon test (when enabled) and sorts by orbit angle.
fn finish_raw(
    input: &AvailabilityInput<'_>,
    catalog: &PreparedCatalog,
    raw: &mut Vec<RawSighting>,
    rejections: &mut Rejections,
) {
    if let (Some(excl), Some(epoch)) = (input.tracker.moon_exclusion_deg, input.epoch.as_ref()) {
        let cos_excl = excl.to_radians().cos();
        let before = raw.len();
        raw.retain(|r| {
            let moon = moon_from_spacecraft(input.orbit, epoch, r.orbit_angle_rad);
            los_inertial(input.orbit, r, r.gimbal_sin_cos(catalog, input.orbit)).dot(&moon)
                <= cos_excl
        });
        rejections.moon += before - raw.len();
    }
    sort_by_orbit_angle(raw);
}

/// Orders raw sightings by (orbit angle, catalog entry) — keys are unique, so the order is
/// deterministic.
fn by_angle_then_entry(a: &RawSighting, b: &RawSighting) -> std::cmp::Ordering {
    a.orbit_angle_rad
        .total_cmp(&b.orbit_angle_rad)
        .then(a.entry.cmp(&b.entry))
}

/// Sorts raw sightings by (orbit angle, entry).
///
/// Small sets use a comparison sort. Large ones (million-star catalogs give ~10⁶ sightings, and
/// sorting then dominates the run) use an LSD radix sort on the angle quantised to 2π/2³², in
/// three 11-bit passes over the 16-byte records, then a pass with the exact comparator over each
/// run sharing a quantum (rare) — the result is exactly the comparison sort's.
fn sort_by_orbit_angle(raw: &mut Vec<RawSighting>) {
    const RADIX_MIN: usize = 4096;
    let n = raw.len();
    if n < RADIX_MIN || n > u32::MAX as usize {
        raw.sort_unstable_by(by_angle_then_entry);
        return;
    }
    let scale = 4_294_967_296.0 / std::f64::consts::TAU;
    let quantum = |r: &RawSighting| ((r.orbit_angle_rad * scale) as u64).min(u32::MAX as u64);
    let mut buffer = raw.clone();
    for pass in 0..3 {
        let shift = 11 * pass;
        let digit = |r: &RawSighting| ((quantum(r) >> shift) & 2047) as usize;
        let mut count = [0usize; 2048];
        for r in raw.iter() {
            count[digit(r)] += 1;
        }
        let mut offset = 0;
        for c in count.iter_mut() {
            let here = *c;
            *c = offset;
            offset += here;
        }
        for r in raw.iter() {
            let d = digit(r);
            buffer[count[d]] = *r;
            count[d] += 1;
        }
        std::mem::swap(raw, &mut buffer);
    }
    // Only sightings sharing a quantum can be out of exact order: sort each such run.
    let mut start = 0;
    while start < n {
        let q = quantum(&raw[start]);
        let mut end = start + 1;
        while end < n && quantum(&raw[end]) == q {
            end += 1;
        }
        if end - start > 1 {
            raw[start..end].sort_unstable_by(by_angle_then_entry);
        }
        start = end;
    }
}

/// The kernel alone: sorted raw sightings and rejection counts (used by sweeps and trades).
pub fn raw_sightings(
    input: &AvailabilityInput<'_>,
    catalog: &PreparedCatalog,
    out: &mut Vec<RawSighting>,
) -> Rejections {
    out.clear();
    let kernel = Kernel::new(input);
    let count = catalog.count_brighter_than(input.tracker.mag_limit);
    let mut rejections = Rejections {
        magnitude: catalog.len() - count,
        ..Rejections::default()
    };
    scan(&kernel, catalog, count, out, &mut rejections);
    finish_raw(input, catalog, out, &mut rejections);
    rejections
}

/// Count and largest gap (degrees) of sorted raw sightings.
pub fn count_and_max_gap_deg(sorted: &[RawSighting]) -> (usize, f64) {
    let n = sorted.len();
    if n == 0 {
        return (0, 360.0);
    }
    let mut max = sorted[0].orbit_angle_rad + std::f64::consts::TAU - sorted[n - 1].orbit_angle_rad;
    for w in sorted.windows(2) {
        max = max.max(w[1].orbit_angle_rad - w[0].orbit_angle_rad);
    }
    (n, max.to_degrees())
}

/// All sightings over one orbit, with gaps and rejection counts.
pub fn compute(input: &AvailabilityInput<'_>, catalog: &PreparedCatalog) -> AvailabilityResult {
    let mut raw = Vec::new();
    let rejections = raw_sightings(input, catalog, &mut raw);
    let w0 = input.orbit.rate_rad_s();
    let angles: Vec<f64> = raw.iter().map(|r| r.orbit_angle_rad).collect();
    let (gaps, gaps_deg) = gap_stats(&angles, w0);
    let rho_e = input.orbit.earth_angular_radius_deg();
    let t = input.tracker;
    let sightings = raw
        .iter()
        .zip(&gaps_deg)
        .map(|(r, &gap_after_deg)| {
            let (sin_g, cos_g) = r.gimbal_sin_cos(catalog, input.orbit);
            let gimbal_deg = sin_g.atan2(cos_g).to_degrees();
            let star = catalog.star(r.entry as usize);
            let s = catalog.unit(r.entry as usize);
            let sun_deg =
                s.dot(&input.sun).clamp(-1.0, 1.0).acos().to_degrees() - t.sun_exclusion_deg;
            let moon_deg = match (t.moon_exclusion_deg, input.epoch.as_ref()) {
                (Some(excl), Some(epoch)) => {
                    let moon = moon_from_spacecraft(input.orbit, epoch, r.orbit_angle_rad);
                    let los = los_inertial(input.orbit, r, (sin_g, cos_g));
                    Some(los.dot(&moon).clamp(-1.0, 1.0).acos().to_degrees() - excl)
                }
                _ => None,
            };
            // A star at angle δ' = asin(s·n) from the orbit plane crosses the scan plane at
            // ω₀ cos δ'.
            let pass_duration_s = t
                .cross_scan_fov_deg
                .map(|fov| fov.to_radians() / (w0 * cos_g.abs().max(1e-12)));
            Sighting {
                t_s: r.orbit_angle_rad / w0,
                orbit_angle_deg: r.orbit_angle_rad.to_degrees(),
                gimbal_deg,
                gimbal_relative_deg: t.gimbal_relative_deg(gimbal_deg),
                crossing: r.crossing,
                star: SightedStar {
                    id: star.id,
                    name: catalog.catalog.display_name(star),
                    mag: star.mag,
                    catalog_index: catalog.star_index[r.entry as usize],
                },
                margins: Margins {
                    gimbal_deg: t.gimbal_margin_deg(gimbal_deg),
                    sun_deg,
                    earth_deg: t.earth_margin_at_deg(gimbal_deg, rho_e),
                    moon_deg,
                },
                gap_after_deg,
                pass_duration_s,
            }
        })
        .collect();
    AvailabilityResult {
        orbit_period_s: input.orbit.period_s(),
        orbit_rate_rad_s: w0,
        earth_angular_radius_deg: rho_e,
        catalog: catalog.catalog.info(),
        sun_direction: [input.sun.x, input.sun.y, input.sun.z],
        sightings,
        gaps,
        rejections,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The radix path must give exactly the comparison sort's order, ties and near-ties
    /// included.
    #[test]
    fn radix_sort_equals_comparison_sort() {
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(7);
        for &n in &[4096usize, 10_000, 100_000] {
            let mut raw: Vec<RawSighting> = (0..n)
                .map(|i| {
                    let a: f64 = match i % 5 {
                        0 => 1.0,                      // exact ties
                        1 => 1.0 + (i as f64) * 1e-12, // below the quantum
                        _ => rng.random_range(0.0..std::f64::consts::TAU),
                    };
                    RawSighting {
                        orbit_angle_rad: a,
                        entry: (n - i) as u32,
                        crossing: Crossing::First,
                    }
                })
                .collect();
            let mut expected = raw.clone();
            expected.sort_unstable_by(by_angle_then_entry);
            sort_by_orbit_angle(&mut raw);
            assert_eq!(raw, expected);
        }
    }
}
