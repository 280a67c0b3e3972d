//! The star schedule a covariance run processes: one period of sightings (times and gimbal
//! angles), repeated every period until the end of the run (spec §5, §6).
//!
//! From availability (LOOK1: sightings in orbit-angle order over one orbit, repeated every
//! orbit; the 1974 mode derives its intervals from the orbit angles, spec §6) or from the
//! user's own list (`"sightings"` with `"repeat_period_s"` in the scenario). Sighting k of
//! period n is processed at t = n·period + t_k; equal times (double stars) are processed one
//! after the other with no propagation between them.

use super::CovarianceConfig;
use super::engine;
use super::measurement::MeasurementModel;
use crate::availability::{AvailabilityResult, Crossing};
use crate::catalog::PreparedCatalog;
use crate::orbit::Orbit;
use crate::tracker::fixed_head;
use crate::tracker::kinds::PassConfig;
use crate::tracker::two_axis::{self, SelectionPolicy};
use serde::{Deserialize, Serialize};

/// One sighting of the period.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ScheduledSighting {
    /// Time from the start of the period (the ascending node for availability), s.
    pub t_s: f64,
    /// Gimbal-plane angle γ of the star LOS (from zenith toward the orbit normal), degrees.
    pub gimbal_deg: f64,
    /// Orbit angle from the ascending node, degrees (availability schedules).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub orbit_angle_deg: Option<f64>,
    /// The star, for display ("δ Cen (2nd crossing)").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub star: Option<String>,
    /// Angle ε of the LOS out of the scan plane toward +x_r, degrees: a two-axis tracker's inner
    /// gimbal, or a star off-centre in a single gimbal's cross-scan field (absent: 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub inner_deg: Option<f64>,
    /// The fixed head whose attitude output this is (index into the scenario's heads); the
    /// gimbal angles are then unused.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub head: Option<u32>,
}

impl ScheduledSighting {
    /// A sighting at `t_s` with gimbal angle `gimbal_deg` and no star label.
    pub fn at(t_s: f64, gimbal_deg: f64) -> Self {
        Self {
            t_s,
            gimbal_deg,
            orbit_angle_deg: None,
            star: None,
            inner_deg: None,
            head: None,
        }
    }
}

/// One sighting of a user's star schedule.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct UserSighting {
    /// Time from the start of the repeat period, s.
    pub t_s: f64,
    /// Gimbal-plane angle γ of the star's LOS, degrees.
    pub gimbal_deg: f64,
}

/// A user's star schedule (bypassing availability): sightings in time order within one
/// period, repeated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct UserSchedule {
    /// Sightings in time order within one period.
    pub sightings: Vec<UserSighting>,
    /// Repeat period, s.
    pub repeat_period_s: f64,
}

/// Where a schedule came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum ScheduleSource {
    /// Star availability over one orbit (LOOK1).
    Availability,
    /// The scenario's `sightings` list.
    User,
}

/// (gimbal angle, ε) in degrees of a star that crossed the scan plane at gimbal angle
/// `crossing_gimbal_deg`, an orbit angle `w0_tau_rad` = ω₀τ later: its LOS in frame r is
/// (cos γ sin ω₀τ, sin γ, −cos γ cos ω₀τ).
pub fn pass_angles_deg(crossing_gimbal_deg: f64, w0_tau_rad: f64) -> (f64, f64) {
    let (sg, cg) = crossing_gimbal_deg.to_radians().sin_cos();
    let (sw, cw) = w0_tau_rad.sin_cos();
    (
        sg.atan2(cg * cw).to_degrees(),
        (cg * sw).clamp(-1.0, 1.0).asin().to_degrees(),
    )
}

/// One period of sightings, repeated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Schedule {
    /// Repeat period, s (the orbit period for availability).
    pub period_s: f64,
    /// Sightings in time order within one period, 0 ≤ t_s < period_s.
    pub sightings: Vec<ScheduledSighting>,
    /// Where the schedule came from.
    pub source: ScheduleSource,
}

/// Magnitude grid of the cuts the two-axis `best_conditioned` policy also evaluates.
pub const SELECTION_GRID_MAG: f64 = 0.5;
/// Most cuts evaluated (the whole set included).
pub const MAX_SELECTION_CUTS: usize = 24;

impl Schedule {
    /// The sightings of one availability run, in orbit-angle order, repeated every orbit.
    pub fn from_availability(result: &AvailabilityResult) -> Self {
        Self {
            period_s: result.orbit_period_s,
            sightings: result
                .sightings
                .iter()
                .map(|s| ScheduledSighting {
                    t_s: s.t_s,
                    gimbal_deg: s.gimbal_deg,
                    orbit_angle_deg: Some(s.orbit_angle_deg),
                    star: Some(format!(
                        "{} ({})",
                        s.star.name,
                        match s.crossing {
                            Crossing::First => "1st crossing",
                            Crossing::Second => "2nd crossing",
                        }
                    )),
                    inner_deg: None,
                    head: None,
                })
                .collect(),
            source: ScheduleSource::Availability,
        }
    }

    /// The user's schedule (validated where it was read).
    pub fn from_user(user: &UserSchedule) -> Self {
        Self {
            period_s: user.repeat_period_s,
            sightings: user
                .sightings
                .iter()
                .map(|s| ScheduledSighting::at(s.t_s, s.gimbal_deg))
                .collect(),
            source: ScheduleSource::User,
        }
    }

    /// Expands each sighting of a single gimbal with a cross-scan field into
    /// `measurements_per_pass` measurements while the star crosses the field.
    ///
    /// A star crossing the scan plane at gimbal angle γ has, τ seconds later, the LOS
    /// a(τ) = (cos γ sin ω₀τ, sin γ, −cos γ cos ω₀τ) in frame r (the frame turns about y_r at
    /// ω₀; spec §2): ε = asin(cos γ sin ω₀τ) off the scan plane, gimbal angle
    /// atan2(sin γ, cos γ cos ω₀τ). Measurements are centred on the crossing, `pass_interval_s`
    /// apart (default: the pass duration / n); those outside the field (|τ| > duration/2) are
    /// not taken. The pass duration is availability's `pass_duration_s`, at most half a period.
    pub fn with_passes(
        mut self,
        result: &AvailabilityResult,
        passes: &PassConfig,
        w0: f64,
    ) -> Self {
        let n = passes.measurements_per_pass as usize;
        if n <= 1 {
            return self;
        }
        let period = self.period_s;
        let mut out = Vec::with_capacity(self.sightings.len() * n);
        for (s, a) in self.sightings.iter().zip(&result.sightings) {
            let Some(d) = a.pass_duration_s else {
                out.push(s.clone());
                continue;
            };
            let duration = d.min(0.5 * period);
            let step = passes.pass_interval_s.unwrap_or(duration / n as f64);
            for j in 0..n {
                let tau = (j as f64 - 0.5 * (n as f64 - 1.0)) * step;
                if tau.abs() > 0.5 * duration * (1.0 + 1e-12) {
                    continue;
                }
                let (gimbal_deg, inner_deg) = pass_angles_deg(s.gimbal_deg, w0 * tau);
                let mut m = s.clone();
                m.t_s = (s.t_s + tau).rem_euclid(period);
                m.inner_deg = Some(inner_deg);
                m.gimbal_deg = gimbal_deg;
                m.orbit_angle_deg = Some((m.t_s * w0).to_degrees());
                out.push(m);
            }
        }
        out.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
        self.sightings = out;
        self
    }

    /// The two-axis tracker's schedule: at each update time with a candidate, the star its
    /// policy picks. `brightest` takes the first (brightest) candidate; `best_conditioned`
    /// the one whose update most reduces the attitude covariance trace, chosen greedily by the
    /// corrected recursion run from P₀ over two periods, the second period's choices forming
    /// the repeated schedule (so they are made from a near-steady covariance, not from P₀) —
    /// for the whole candidate set and for each magnitude cut on a [`SELECTION_GRID_MAG`] grid
    /// below its faintest candidate, keeping the schedule whose covariance run has the smallest
    /// RSS of the time-averaged σ. So raising the magnitude limit from one grid value to
    /// another never makes that σ worse (a greedy choice alone could).
    pub fn from_two_axis_slots(
        orbit: &Orbit,
        selection: SelectionPolicy,
        covariance: &CovarianceConfig,
        slots: &[two_axis::UpdateSlot],
        catalog: &PreparedCatalog,
    ) -> Self {
        let period_s = orbit.period_s();
        let sighting = |slot: &two_axis::UpdateSlot, c: &two_axis::Candidate| ScheduledSighting {
            t_s: slot.t_s,
            gimbal_deg: c.outer_deg,
            orbit_angle_deg: Some((slot.t_s * orbit.rate_rad_s()).to_degrees()),
            star: Some(catalog.catalog.display_name(catalog.star(c.entry as usize))),
            inner_deg: Some(c.inner_deg),
            head: None,
        };
        let sightings = match selection {
            SelectionPolicy::Brightest => slots
                .iter()
                .filter_map(|slot| slot.candidates.first().map(|c| sighting(slot, c)))
                .collect(),
            SelectionPolicy::BestConditioned => {
                let model = &covariance.tracker;
                let d = super::dynamics_of(covariance, super::dynamics::PHYSICAL_COUPLING_SIGN);
                // The greedy choice among the candidates of magnitude ≤ `cut`.
                let greedy = |cut: f64| {
                    let mut p = super::initial_covariance(&covariance.filter);
                    let mut t_prev = 0.0;
                    let mut chosen = Vec::new();
                    for pass in 0..2 {
                        for slot in slots.iter() {
                            if !slot.candidates.iter().any(|c| c.mag <= cut) {
                                continue;
                            }
                            let t = pass as f64 * period_s + slot.t_s;
                            engine::propagate(
                                &mut p,
                                &d.transition(t - t_prev),
                                &d.process_noise(t - t_prev),
                            );
                            t_prev = t;
                            let mut best: Option<(f64, engine::Cov, &two_axis::Candidate)> = None;
                            for c in slot.candidates.iter().filter(|c| c.mag <= cut) {
                                let mut trial = p;
                                for row in &model.rows(&sighting(slot, c)) {
                                    engine::joseph_update(&mut trial, row);
                                }
                                let trace = trial[0][0] + trial[2][2] + trial[4][4];
                                if best.as_ref().is_none_or(|b| trace < b.0) {
                                    best = Some((trace, trial, c));
                                }
                            }
                            if let Some((_, trial, c)) = best {
                                p = trial;
                                if pass == 1 {
                                    chosen.push(sighting(slot, c));
                                }
                            }
                        }
                    }
                    chosen
                };
                // Monotone in the candidate set: the greedy schedule of every magnitude cut on
                // a fixed grid below the faintest candidate is kept as an alternative (those
                // cuts see the same candidates whatever the limit above them), and the one
                // with the smallest RSS of the time-averaged σ of the covariance run wins. A
                // limit raised from one grid value to another thus never does worse.
                let mags = slots
                    .iter()
                    .flat_map(|s| s.candidates.iter().map(|c| c.mag));
                let (lo, hi) = mags.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), m| {
                    (a.min(m), b.max(m))
                });
                let mut cuts = vec![f64::INFINITY];
                if hi.is_finite() {
                    let mut g = (hi / SELECTION_GRID_MAG).ceil() * SELECTION_GRID_MAG;
                    if g >= hi {
                        g -= SELECTION_GRID_MAG;
                    }
                    while g >= lo && cuts.len() < MAX_SELECTION_CUTS {
                        cuts.push(g);
                        g -= SELECTION_GRID_MAG;
                    }
                }
                let score = |sightings: &[ScheduledSighting]| {
                    let schedule = Schedule {
                        period_s,
                        sightings: sightings.to_vec(),
                        source: ScheduleSource::Availability,
                    };
                    let options = super::RunOptions {
                        dense_points: 0,
                        ..super::RunOptions::default()
                    };
                    super::run_with(covariance, &schedule, &options).map_or(f64::INFINITY, |r| {
                        r.mean_sigma_arcsec.iter().map(|x| x * x).sum::<f64>()
                    })
                };
                if cuts.len() == 1 {
                    greedy(f64::INFINITY)
                } else {
                    let mut best: Option<(f64, Vec<ScheduledSighting>)> = None;
                    for cut in cuts {
                        let chosen = greedy(cut);
                        let sc = score(&chosen);
                        if best.as_ref().is_none_or(|b| sc < b.0) {
                            best = Some((sc, chosen));
                        }
                    }
                    best.map(|b| b.1).unwrap_or_default()
                }
            }
        };
        Self {
            period_s,
            sightings,
            source: ScheduleSource::Availability,
        }
    }

    /// The fixed heads' schedule: every head's attitude outputs over one orbit, in time order
    /// (outputs of several heads at one time one after the other, in head order).
    pub fn from_fixed_heads(a: &fixed_head::FixedHeadAvailability) -> Self {
        let mut sightings: Vec<ScheduledSighting> = a
            .heads
            .iter()
            .flat_map(|h| {
                h.update_times_s.iter().map(move |&t| ScheduledSighting {
                    star: Some(format!("head {}", h.head + 1)),
                    head: Some(h.head as u32),
                    ..ScheduledSighting::at(t, 0.0)
                })
            })
            .collect();
        sightings.sort_by(|x, y| x.t_s.total_cmp(&y.t_s).then(x.head.cmp(&y.head)));
        Self {
            period_s: a.orbit_period_s,
            sightings,
            source: ScheduleSource::Availability,
        }
    }

    /// Number of sightings with t ≤ `duration_s` (the updates of a run).
    pub fn updates_until(&self, duration_s: f64) -> usize {
        let n = self.sightings.len();
        if n == 0 || duration_s < 0.0 {
            return 0;
        }
        let full = (duration_s / self.period_s).floor();
        let rest = duration_s - full * self.period_s;
        full as usize * n + self.sightings.iter().filter(|s| s.t_s <= rest).count()
    }
}
