//! The measurement events of a simulated run: every sighting of a [`Schedule`] over the run,
//! with what the tracker looks at — the catalog star (an inertial direction) for a gimballed
//! tracker, the head for a fixed head.
//!
//! A schedule describes a sighting by its time and gimbal angles in the orbit frame r; the star
//! behind it is recovered by geometry: at time t the line of sight a(γ, ε) in r is the inertial
//! direction d = R_r(ω₀t)·a, and the catalog entry within [`MATCH_TOLERANCE_RAD`] of d is the
//! star (availability computed γ, ε from that entry, so the match is exact to rounding). A
//! schedule that repeats every orbit sees the same star at the same point of every orbit, so the
//! match is made once per sighting of the period. A user schedule (or a sighting no catalog
//! star explains) is measured on the synthetic direction d itself, recomputed for every event
//! (its period need not be the orbit's).

use crate::catalog::PreparedCatalog;
use crate::covariance::Schedule;
use crate::covariance::measurement::gimbal_los;
use crate::covariance::schedule::{ScheduleSource, ScheduledSighting};
use crate::orbit::Orbit;
use nalgebra::Vector3;

/// Largest angle between a sighting's line of sight and its catalog star, rad (0.2″; the
/// schedules reproduce the star to ~1e-12 rad).
pub const MATCH_TOLERANCE_RAD: f64 = 1e-6;

/// What a measurement looks at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// A star: unit vector in the catalog's inertial frame (mean equator and equinox of the run).
    Star {
        /// The direction.
        direction: [f64; 3],
        /// Entry in the prepared catalog (`None`: a synthetic direction of a user schedule).
        entry: Option<u32>,
    },
    /// The attitude output of fixed head `index`.
    Head {
        /// Index into the tracker's heads.
        index: usize,
    },
}

/// One measurement of the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event {
    /// Time from the start of the run, s.
    pub t_s: f64,
    /// What is measured.
    pub target: Target,
}

/// The events of a run in time order, and the sightings left out.
#[derive(Debug, Clone, PartialEq)]
pub struct Timeline {
    /// Events in time order (equal times in schedule order).
    pub events: Vec<Event>,
    /// Length of the run, s.
    pub duration_s: f64,
    /// Sightings inside a calibration manoeuvre, not measured.
    pub skipped_inside_maneuvers: usize,
    /// Gimbal sightings of an availability schedule that no catalog star explained (measured on
    /// their synthetic direction).
    pub unmatched_sightings: usize,
}

/// The inertial direction of a gimballed sighting's line of sight at time `t_s`.
pub fn sighting_direction(orbit: &Orbit, s: &ScheduledSighting, t_s: f64) -> Vector3<f64> {
    let [a, _, _] = gimbal_los(s.gimbal_deg, s.inner_deg.unwrap_or(0.0));
    let [x, y, z] = orbit.reference_frame_at(orbit.rate_rad_s() * t_s);
    x * a.x + y * a.y + z * a.z
}

/// The entry of `catalog` among its first `count` within `tol_rad` of `d` (the closest).
pub fn match_star(catalog: &PreparedCatalog, count: usize, d: &Vector3<f64>) -> Option<u32> {
    let cos_tol = MATCH_TOLERANCE_RAD.cos();
    let mut best: Option<(f64, u32)> = None;
    for k in 0..count.min(catalog.len()) {
        let c = catalog.x[k] * d.x + catalog.y[k] * d.y + catalog.z[k] * d.z;
        if c >= cos_tol && best.is_none_or(|b| c > b.0) {
            best = Some((c, k as u32));
        }
    }
    best.map(|b| b.1)
}

impl Timeline {
    /// The events of `schedule` (repeated every period) over `[0, duration_s]`, leaving out
    /// sightings inside any `(start_s, end_s)` manoeuvre interval (closed, as the calibration
    /// filter does). Stars are matched in the first `catalog_count` entries of `catalog`
    /// (those bright enough for the tracker).
    pub fn from_schedule(
        schedule: &Schedule,
        orbit: &Orbit,
        duration_s: f64,
        catalog: Option<(&PreparedCatalog, usize)>,
        maneuvers: &[(f64, f64)],
    ) -> Self {
        let repeats_per_orbit = schedule.source == ScheduleSource::Availability;
        let mut unmatched = 0;
        // Per sighting of the period: the matched target (availability schedules).
        let period_targets: Vec<Option<Target>> = schedule
            .sightings
            .iter()
            .map(|s| {
                if let Some(h) = s.head {
                    return Some(Target::Head { index: h as usize });
                }
                if !repeats_per_orbit {
                    return None;
                }
                let d = sighting_direction(orbit, s, s.t_s);
                let entry = catalog.and_then(|(c, n)| match_star(c, n, &d));
                if entry.is_none() {
                    unmatched += 1;
                }
                let direction = match (entry, catalog) {
                    (Some(k), Some((c, _))) => c.unit(k as usize),
                    _ => d,
                };
                Some(Target::Star {
                    direction: [direction.x, direction.y, direction.z],
                    entry,
                })
            })
            .collect();
        let mut events = Vec::new();
        let mut skipped = 0;
        let mut period = 0usize;
        'outer: while !schedule.sightings.is_empty() && schedule.period_s > 0.0 {
            for (k, s) in schedule.sightings.iter().enumerate() {
                let t = period as f64 * schedule.period_s + s.t_s;
                // Past the run, or past the simulation's bound (refused by its size check).
                if t > duration_s || events.len() > super::MAX_UPDATES {
                    break 'outer;
                }
                if maneuvers.iter().any(|&(a, b)| t >= a && t <= b) {
                    skipped += 1;
                    continue;
                }
                let target = period_targets[k].unwrap_or_else(|| {
                    let d = sighting_direction(orbit, s, t);
                    Target::Star {
                        direction: [d.x, d.y, d.z],
                        entry: None,
                    }
                });
                events.push(Event { t_s: t, target });
            }
            period += 1;
        }
        Self {
            events,
            duration_s,
            skipped_inside_maneuvers: skipped,
            unmatched_sightings: unmatched,
        }
    }

    /// Number of events up to and including `t_s`.
    pub fn count_until(&self, t_s: f64) -> usize {
        self.events.partition_point(|e| e.t_s <= t_s)
    }
}
