//! Where to mount fixed star-tracker heads: the availability of a head over every body
//! direction (the **mounting map**), and the best directions for several heads (the
//! **placement search**).
//!
//! A head (field, magnitude limit, minimum stars, sun / earth / moon exclusions) is evaluated at
//! each direction of a near-uniform grid of the body sphere ([`grid`]) on the orbit, over one
//! orbit or over a span of dates. Each direction's figures for one date are exactly those of
//! [`crate::tracker::fixed_head::head_availability`] (what `pads availability` prints for a head
//! with that boresight): the same closed-form field and sun crossings, the same moon steps, the
//! same code ([`crate::tracker::fixed_head::OrbitStars`], `OrbitExclusions`), the stars found
//! through a band index by orbit latitude built once per orbit plane instead of a scan of the
//! catalog per direction.
//!
//! Over several dates ([`span_dates`]) the sun (and moon) move; the catalog is prepared once,
//! at the start epoch (as in the season sweep: precession over a year moves stars by 50″). The
//! orbit plane either stays fixed in inertial space ([`NodeMotion::Fixed`], the sweep's
//! assumption) or its node drifts with the earth's oblateness ([`NodeMotion::J2`], the default:
//! a sun-synchronous orbit keeps its local time, which over a year matters more than anything
//! else on the map). When the plane does not move, a direction's star coverage is computed once
//! and only the sun and moon are redone per date.
//!
//! - [`grid`]: the Fibonacci lattice and the azimuth / elevation convention.
//! - [`map`]: [`map::mount_map`], for all or a subset of directions, with progress.
//! - [`placement`]: joint availability of 2–4 heads and the search for the free heads.

pub mod grid;
pub mod map;
pub mod placement;

use crate::astro::sun::sun_after_days;
use crate::astro::time::Epoch;
use crate::orbit::Orbit;
use crate::rules::FieldRule;
use crate::tracker::fixed_head::HeadConfig;
use crate::units::SECONDS_PER_DAY;
use serde::{Deserialize, Serialize};

pub use map::{MountDirection, MountMap, mount_map};
pub use placement::{PlacementResult, PlacementSpec, place_heads};

/// `dates`: how many dates the map spans.
pub const DATES: FieldRule = FieldRule::range(
    "dates",
    "",
    1.0,
    366.0,
    "1",
    "mounting map / placement: number of dates, one orbit each, spread evenly over span_days from the scenario's start (1: the scenario's orbit alone)",
)
.whole();

/// `span_days`: the span the dates cover.
pub const SPAN_DAYS: FieldRule = FieldRule::range(
    "span_days",
    "day",
    1.0,
    3660.0,
    "365",
    "mounting map / placement: days covered by the dates (date k at k·span_days/dates)",
);

/// Largest number of direction-orbits (directions × dates) of one map or placement search.
pub const MAX_DIRECTION_ORBITS: usize = 400_000;

/// The rules of the mounting arguments.
pub const RULES: &[&FieldRule] = &[
    &grid::RESOLUTION,
    &DATES,
    &SPAN_DAYS,
    &placement::HEADS,
    &placement::MIN_SEPARATION,
    &placement::EXCLUSION_HALF_ANGLE,
];

/// How the orbit plane moves between dates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum NodeMotion {
    /// The node drifts at the J₂ secular rate ([`Orbit::j2_node_rate_rad_s`]).
    #[default]
    J2,
    /// The plane stays fixed in inertial space (as in the season sweep).
    Fixed,
}

/// One date of a map: the orbit (node where it is on that date), the sun, and the epoch of
/// orbit angle 0 (when the run has one: moon, dates).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MountDate {
    /// Days from the start.
    pub day: f64,
    /// UTC date-time of orbit angle 0, when the run has an epoch.
    pub date_utc: Option<String>,
    /// The epoch of orbit angle 0.
    pub epoch: Option<Epoch>,
    /// Sun ecliptic longitude, degrees.
    pub sun_longitude_deg: f64,
    /// Unit vector to the sun (the catalog's frame).
    pub sun: [f64; 3],
    /// The orbit on that date.
    pub orbit: Orbit,
}

/// The plain inputs of a map or placement: the head's settings (its boresight is ignored) and
/// the dates. The catalog, prepared once for the first date's epoch, is passed beside them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MountInputs {
    /// The head's field, magnitude limit, minimum stars and exclusions.
    pub head: HeadConfig,
    /// The dates, at least one.
    pub dates: Vec<MountDate>,
}

/// The start of a run: orbit, epoch, or (without an epoch) the sun's ecliptic longitude and the
/// obliquity it is turned into a direction with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunStart {
    /// The orbit at the start.
    pub orbit: Orbit,
    /// The epoch of orbit angle 0, if the run has one.
    pub epoch: Option<Epoch>,
    /// The sun's ecliptic longitude at the start, degrees (used without an epoch).
    pub sun_longitude_deg: f64,
    /// The obliquity for a given sun longitude, radians.
    pub obliquity_rad: f64,
}

/// `count` dates spread over `span_days` (date k at k·span_days/count days; one date: the start
/// alone); the sun as [`sun_after_days`] gives it. Validate `count` and `span_days` with
/// [`DATES`] and [`SPAN_DAYS`].
pub fn span_dates(
    start: &RunStart,
    count: usize,
    span_days: f64,
    node: NodeMotion,
) -> Vec<MountDate> {
    let count = count.max(1);
    (0..count)
        .map(|k| {
            let day = k as f64 * span_days / count as f64;
            let (epoch, sun, sun_longitude_deg) = sun_after_days(
                start.epoch.as_ref(),
                start.sun_longitude_deg,
                start.obliquity_rad,
                day,
            );
            let orbit = match node {
                NodeMotion::Fixed => start.orbit,
                NodeMotion::J2 if k == 0 => start.orbit,
                NodeMotion::J2 => start.orbit.with_node_moved_deg(
                    (start.orbit.j2_node_rate_rad_s() * day * SECONDS_PER_DAY).to_degrees(),
                ),
            };
            MountDate {
                day,
                date_utc: epoch.map(|e| e.to_iso8601()),
                epoch,
                sun_longitude_deg,
                sun: [sun.x, sun.y, sun.z],
                orbit,
            }
        })
        .collect()
}

/// The arguments of a map (or of the candidates of a placement): grid resolution and dates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MapArgs {
    /// Spacing of the directions, degrees ([`grid::RESOLUTION`]).
    pub resolution_deg: f64,
    /// Number of dates ([`DATES`]).
    pub dates: usize,
    /// Days the dates span ([`SPAN_DAYS`]).
    pub span_days: f64,
    /// How the orbit plane moves between dates.
    pub node: NodeMotion,
}

impl Default for MapArgs {
    fn default() -> Self {
        Self {
            resolution_deg: grid::DEFAULT_RESOLUTION_DEG,
            dates: 1,
            span_days: 365.0,
            node: NodeMotion::J2,
        }
    }
}

impl MapArgs {
    /// Checks each argument against its rule and the work bound ([`MAX_DIRECTION_ORBITS`]).
    pub fn validate(&self) -> Result<(), Vec<crate::error::ScenarioError>> {
        let mut e = Vec::new();
        for (rule, v) in [
            (&grid::RESOLUTION, self.resolution_deg),
            (&DATES, self.dates as f64),
            (&SPAN_DAYS, self.span_days),
        ] {
            if let Err(err) = rule.check(v) {
                e.push(err);
            }
        }
        if e.is_empty() {
            let work = grid::direction_count(self.resolution_deg) * self.dates;
            if work > MAX_DIRECTION_ORBITS {
                e.push(crate::error::ScenarioError::new(
                    "(mount-map)",
                    format!(
                        "{} directions × {} dates = {work}",
                        grid::direction_count(self.resolution_deg),
                        self.dates
                    ),
                    format!("at most {MAX_DIRECTION_ORBITS} direction-orbits"),
                    "too much work: coarsen resolution_deg or use fewer dates",
                ));
            }
        }
        if e.is_empty() { Ok(()) } else { Err(e) }
    }

    /// The grid's directions.
    pub fn directions(&self) -> Vec<[f64; 3]> {
        grid::fibonacci_directions(grid::direction_count(self.resolution_deg))
    }

    /// The dates from `start`.
    pub fn span(&self, start: &RunStart) -> Vec<MountDate> {
        span_dates(start, self.dates, self.span_days, self.node)
    }
}

/// A computation stopped by its progress callback.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("cancelled after {done} of {total} steps")]
pub struct Cancelled {
    /// Steps completed.
    pub done: usize,
    /// Steps in all.
    pub total: usize,
}
