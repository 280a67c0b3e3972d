//! The mounting map: a head's availability at every given body direction.
//!
//! [`MountSky`] prepares the orbit stars (band-indexed) and exclusions of every date once;
//! [`MountSky::direction`] evaluates one boresight; [`mount_map`] evaluates a list of them (the
//! whole grid, or any subset — e.g. one share per Web Worker — with the same figures either
//! way) with a progress callback that can cancel.

use super::grid::BodyDirection;
use super::{Cancelled, MountDate, MountInputs};
use crate::catalog::PreparedCatalog;
use crate::tracker::fixed_head::{
    HeadConfig, HeadOrbit, HeadScratch, OrbitExclusions, OrbitStars, OutageTimes, StarCoverage,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The head settings a map is computed for (every field of a head but its boresight).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct HeadSettings {
    /// Full cone angle of the field of view, degrees.
    pub fov_deg: f64,
    /// Faintest magnitude detected, in the catalog's system.
    pub mag_limit: f64,
    /// Fewest stars in the field for an attitude solution.
    pub min_stars: usize,
    /// Smallest boresight–sun angle, degrees.
    pub sun_exclusion_deg: f64,
    /// Margin beyond the earth's angular radius, degrees.
    pub earth_margin_deg: f64,
    /// Smallest boresight–moon angle, degrees (`None`: no moon test).
    pub moon_exclusion_deg: Option<f64>,
}

impl From<&HeadConfig> for HeadSettings {
    fn from(h: &HeadConfig) -> Self {
        Self {
            fov_deg: h.fov_deg,
            mag_limit: h.mag_limit,
            min_stars: h.min_stars,
            sun_exclusion_deg: h.sun_exclusion_deg,
            earth_margin_deg: h.earth_margin_deg,
            moon_exclusion_deg: h.moon_exclusion_deg,
        }
    }
}

/// One direction of the map. Over one date every figure is exactly the single-head analysis's
/// (`HeadAvailability`) for a head with this boresight; over several, the mean / worst over
/// the dates as named.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MountDirection {
    /// Unit vector in the body frame (x against the velocity, y orbit normal, z nadir).
    pub boresight_body: [f64; 3],
    /// Azimuth from the orbit normal toward the velocity, degrees in [0, 360).
    pub azimuth_deg: f64,
    /// Elevation above the local horizontal toward the zenith, degrees.
    pub elevation_deg: f64,
    /// Fraction of the time with an attitude (mean over the dates).
    pub available_fraction: f64,
    /// The smallest one-orbit available fraction of any date.
    pub worst_available_fraction: f64,
    /// Index of that date (the first, if tied).
    pub worst_date: usize,
    /// Longest outage of any date, s.
    pub max_outage_s: f64,
    /// Outage time per orbit by cause (mean over the dates), s.
    pub outage_by_cause: OutageTimes,
    /// Time-averaged number of stars in the field (mean over the dates).
    pub mean_stars_in_fov: f64,
}

/// The map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MountMap {
    /// The head settings.
    pub head: HeadSettings,
    /// The dates (one orbit each).
    pub dates: Vec<MountDate>,
    /// Orbit period, s.
    pub orbit_period_s: f64,
    /// Every direction asked for, in the order given.
    pub directions: Vec<MountDirection>,
    /// Area statistics over the directions.
    pub summary: MapSummary,
}

/// Statistics over a map's directions. On the full grid (equal areas) counts are sphere
/// fractions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MapSummary {
    /// Number of directions.
    pub directions: usize,
    /// Mean available fraction over the directions.
    pub mean_available_fraction: f64,
    /// Share of directions available at least 90 %, 99 %, 100 % of the time.
    pub share_available_at_least: Vec<(f64, f64)>,
    /// Share of directions the earth blinds all the time.
    pub share_earth_blinded: f64,
    /// Indices of the best directions (highest available fraction, then shortest longest
    /// outage), at most five.
    pub best: Vec<usize>,
}

/// Summary of a list of directions (for a map computed in parts, call it on the
/// concatenation).
pub fn summarise(directions: &[MountDirection]) -> MapSummary {
    let n = directions.len().max(1) as f64;
    let share =
        |f: &dyn Fn(&MountDirection) -> bool| directions.iter().filter(|d| f(d)).count() as f64 / n;
    let mut order: Vec<usize> = (0..directions.len()).collect();
    order.sort_by(|&a, &b| {
        let (da, db) = (&directions[a], &directions[b]);
        db.available_fraction
            .total_cmp(&da.available_fraction)
            .then(da.max_outage_s.total_cmp(&db.max_outage_s))
            .then(a.cmp(&b))
    });
    order.truncate(5);
    MapSummary {
        directions: directions.len(),
        mean_available_fraction: directions.iter().map(|d| d.available_fraction).sum::<f64>() / n,
        share_available_at_least: [0.9, 0.99, 1.0]
            .iter()
            .map(|&t| (t, share(&|d| d.available_fraction >= t)))
            .collect(),
        share_earth_blinded: share(&|d| {
            d.outage_by_cause.earth_s > 0.0 && d.available_fraction == 0.0
        }),
        best: order,
    }
}

/// The prepared sky of a map: per date the orbit's exclusions, per distinct orbit plane the
/// band-indexed stars.
#[derive(Debug, Clone)]
pub struct MountSky {
    head: HeadConfig,
    dates: Vec<MountDate>,
    stars: Vec<OrbitStars>,
    star_of_date: Vec<usize>,
    exclusions: Vec<OrbitExclusions>,
}

impl MountSky {
    /// Prepares the dates of `inputs` against `catalog` (prepared for the first date's epoch).
    pub fn new(inputs: &MountInputs, catalog: &PreparedCatalog) -> Self {
        let head = &inputs.head;
        let mut stars: Vec<OrbitStars> = Vec::new();
        let mut star_orbits = Vec::new();
        let mut star_of_date = Vec::with_capacity(inputs.dates.len());
        let mut exclusions = Vec::with_capacity(inputs.dates.len());
        for date in &inputs.dates {
            let index = match star_orbits.iter().position(|o| *o == date.orbit) {
                Some(i) => i,
                None => {
                    stars.push(OrbitStars::new(&date.orbit, catalog, head.mag_limit));
                    star_orbits.push(date.orbit);
                    stars.len() - 1
                }
            };
            star_of_date.push(index);
            exclusions.push(OrbitExclusions::new(
                &date.orbit,
                &Vector3::from(date.sun),
                date.epoch.as_ref(),
                head.moon_exclusion_deg.is_some(),
            ));
        }
        Self {
            head: head.clone(),
            dates: inputs.dates.clone(),
            stars,
            star_of_date,
            exclusions,
        }
    }

    /// The head settings with boresight `b`.
    pub fn head_at(&self, b: [f64; 3]) -> HeadConfig {
        HeadConfig {
            boresight_body: b,
            ..self.head.clone()
        }
    }

    /// The dates.
    pub fn dates(&self) -> &[MountDate] {
        &self.dates
    }

    /// The head's availability on each date with boresight `b` (body frame, unit).
    pub fn head_orbits(&self, b: [f64; 3], scratch: &mut HeadScratch) -> Vec<HeadOrbit> {
        let head = self.head_at(b);
        let bv = head.boresight();
        let mut cache: Vec<Option<StarCoverage>> = vec![None; self.stars.len()];
        self.exclusions
            .iter()
            .zip(&self.star_of_date)
            .map(|(excl, &si)| {
                let cover = cache[si].get_or_insert_with(|| {
                    // Stars behind the earth all orbit only count toward the mean.
                    let sets = !excl.earth_blocks(&bv, &head);
                    self.stars[si].coverage(&bv, &head, sets, scratch)
                });
                excl.head_orbit(&bv, &head, cover.clone())
            })
            .collect()
    }

    /// The map's figures at boresight `b` (body frame, unit).
    pub fn direction(&self, b: [f64; 3], scratch: &mut HeadScratch) -> MountDirection {
        direction_figures(b, &self.head_orbits(b, scratch))
    }
}

/// A direction's figures from its per-date availability.
pub(crate) fn direction_figures(b: [f64; 3], orbits: &[HeadOrbit]) -> MountDirection {
    let n = orbits.len() as f64;
    let mut out = MountDirection {
        boresight_body: b,
        azimuth_deg: 0.0,
        elevation_deg: 0.0,
        available_fraction: 0.0,
        worst_available_fraction: f64::INFINITY,
        worst_date: 0,
        max_outage_s: 0.0,
        outage_by_cause: OutageTimes::default(),
        mean_stars_in_fov: 0.0,
    };
    let dir = BodyDirection::new(b);
    out.azimuth_deg = dir.azimuth_deg;
    out.elevation_deg = dir.elevation_deg;
    let mut sums = [0.0f64; 4];
    for (d, ho) in orbits.iter().enumerate() {
        let f = ho.available_fraction();
        out.available_fraction += f;
        if f < out.worst_available_fraction {
            out.worst_available_fraction = f;
            out.worst_date = d;
        }
        out.max_outage_s = out.max_outage_s.max(ho.max_outage_s());
        let t = ho.outage_times();
        for (s, v) in sums
            .iter_mut()
            .zip([t.sun_s, t.earth_s, t.moon_s, t.too_few_stars_s])
        {
            *s += v;
        }
        out.mean_stars_in_fov += ho.stars.mean_stars_in_fov;
    }
    out.available_fraction /= n;
    out.mean_stars_in_fov /= n;
    out.outage_by_cause = OutageTimes {
        sun_s: sums[0] / n,
        earth_s: sums[1] / n,
        moon_s: sums[2] / n,
        too_few_stars_s: sums[3] / n,
    };
    out
}

/// The map at `directions` (body frame, unit vectors — e.g. [`super::grid::fibonacci_directions`]
/// or a share of them). `progress(done, total)` is called after each direction and may return
/// `false` to cancel.
pub fn mount_map(
    inputs: &MountInputs,
    catalog: &PreparedCatalog,
    directions: &[[f64; 3]],
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<MountMap, Cancelled> {
    let sky = MountSky::new(inputs, catalog);
    let mut scratch = HeadScratch::default();
    let total = directions.len();
    let mut out = Vec::with_capacity(total);
    for (i, &b) in directions.iter().enumerate() {
        out.push(sky.direction(b, &mut scratch));
        if !progress(i + 1, total) {
            return Err(Cancelled { done: i + 1, total });
        }
    }
    Ok(MountMap {
        head: HeadSettings::from(&inputs.head),
        dates: inputs.dates.clone(),
        orbit_period_s: inputs.dates[0].orbit.period_s(),
        summary: summarise(&out),
        directions: out,
    })
}
