//! Season sweeps: star availability day by day over a year.
//!
//! A **season sweep** repeats the one-orbit availability analysis for every day of a year: with
//! an epoch, day d starts at epoch + d days (sun and moon from the date; the catalog is
//! prepared once at the start epoch — precession over a year moves stars by 50″, far below any
//! availability effect); with a sun longitude, the sun advances at the mean rate
//! 360°/365.2422 days per day.
//!
//! It uses the availability kernel only (counts and gaps), so a 365-day sweep costs about 365
//! kernel passes over the stars brighter than the limit.

pub use crate::astro::sun::TROPICAL_YEAR_DAYS;
use crate::astro::sun::sun_after_days;
use crate::astro::time::Epoch;
use crate::availability::{AvailabilityInput, RawSighting, count_and_max_gap_deg, raw_sightings};
use crate::catalog::PreparedCatalog;
use crate::error::ScenarioError;
use crate::orbit::Orbit;
use crate::rules::FieldRule;
use crate::tracker::TrackerConfig;
use serde::{Deserialize, Serialize};

/// The `days` argument of a sweep.
pub const SWEEP_DAYS: FieldRule = FieldRule::range(
    "days",
    "day",
    1.0,
    3660.0,
    "365",
    "number of days of a season sweep (argument, not a scenario field)",
)
.whole();

/// One day of a season sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SweepDay {
    /// Day number from the start (0-based).
    pub day: u32,
    /// UTC date-time of the day's orbit start, when the scenario has an epoch.
    pub date_utc: Option<String>,
    /// Sun ecliptic longitude, degrees.
    pub sun_longitude_deg: f64,
    /// Number of sightings in the orbit.
    pub count: usize,
    /// Largest gap, degrees of orbit angle.
    pub max_gap_deg: f64,
}

/// Result of a season sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SweepResult {
    /// Every day, in order.
    pub days: Vec<SweepDay>,
    /// Smallest daily sighting count.
    pub min_count: usize,
    /// Largest daily sighting count.
    pub max_count: usize,
    /// Largest gap over all days, degrees.
    pub worst_max_gap_deg: f64,
    /// Day of the largest gap.
    pub worst_day: u32,
}

/// A sweep stopped by its progress callback.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("cancelled after {done} of {total} days")]
pub struct Cancelled {
    /// Days completed.
    pub done: u32,
    /// Days requested.
    pub total: u32,
}

/// What a season sweep runs: the orbit and tracker, and day 0's time — an epoch (sun and moon
/// from the date), or the report's sun ecliptic longitude with its obliquity.
#[derive(Debug, Clone, Copy)]
pub struct SweepInput<'a> {
    /// The orbit.
    pub orbit: &'a Orbit,
    /// The tracker.
    pub tracker: &'a TrackerConfig,
    /// Epoch of day 0's orbit start, when dated.
    pub epoch: Option<Epoch>,
    /// Sun ecliptic longitude of day 0, degrees (used without an epoch).
    pub sun_longitude_deg: f64,
    /// Obliquity of the ecliptic used with a sun longitude, radians.
    pub obliquity_rad: f64,
}

/// Checks the day count of a sweep.
pub fn check_days(days: u32) -> Result<u32, ScenarioError> {
    SWEEP_DAYS.check(days as f64).map(|d| d as u32)
}

/// Runs a season sweep of `days` days (validate `days` with [`check_days`] first). `progress`
/// is called after each day with (done, total) and may return `false` to cancel.
pub fn season_sweep_with_progress(
    input: &SweepInput<'_>,
    catalog: &PreparedCatalog,
    days: u32,
    progress: &mut dyn FnMut(u32, u32) -> bool,
) -> Result<SweepResult, Cancelled> {
    let mut out = Vec::with_capacity(days as usize);
    let mut raw: Vec<RawSighting> = Vec::new();
    for day in 0..days {
        let (epoch, sun, sun_longitude_deg) = sun_after_days(
            input.epoch.as_ref(),
            input.sun_longitude_deg,
            input.obliquity_rad,
            day as f64,
        );
        let day_input = AvailabilityInput {
            orbit: input.orbit,
            tracker: input.tracker,
            sun,
            epoch,
        };
        raw_sightings(&day_input, catalog, &mut raw);
        let (count, max_gap_deg) = count_and_max_gap_deg(&raw);
        out.push(SweepDay {
            day,
            date_utc: epoch.map(|e| e.to_iso8601()),
            sun_longitude_deg,
            count,
            max_gap_deg,
        });
        if !progress(day + 1, days) {
            return Err(Cancelled {
                done: day + 1,
                total: days,
            });
        }
    }
    Ok(summarise(out))
}

/// Runs a season sweep of `days` days without progress reporting.
pub fn season_sweep(input: &SweepInput<'_>, catalog: &PreparedCatalog, days: u32) -> SweepResult {
    season_sweep_with_progress(input, catalog, days, &mut |_, _| true)
        .unwrap_or_else(|_| unreachable!("the callback never cancels"))
}

fn summarise(days: Vec<SweepDay>) -> SweepResult {
    let min_count = days.iter().map(|d| d.count).min().unwrap_or(0);
    let max_count = days.iter().map(|d| d.count).max().unwrap_or(0);
    let (worst_day, worst_max_gap_deg) =
        days.iter()
            .map(|d| (d.day, d.max_gap_deg))
            .fold(
                (0, f64::NEG_INFINITY),
                |acc, x| if x.1 > acc.1 { x } else { acc },
            );
    SweepResult {
        days,
        min_count,
        max_count,
        worst_max_gap_deg: worst_max_gap_deg.max(0.0),
        worst_day,
    }
}
