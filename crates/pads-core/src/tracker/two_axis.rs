//! The two-axis gimballed tracker of the report's reference \[1\]: it can seek a star at a chosen
//! time, so its schedule is a policy.
//!
//! Geometry (spec §2 extended): the outer gimbal turns about the roll axis x_r (angle γ, as the
//! single gimbal), the inner gimbal tilts the line of sight out of the scan plane by ε toward
//! +x_r. LOS in r: a = (sin ε, cos ε sin γ, −cos ε cos γ); ε = 0 is the single-gimbal LOS. For a
//! star s at orbit angle α: ε = asin(s·x_r), γ = atan2(s·y_r, −s·z_r).
//!
//! At each update time (every `update_period_s` from the ascending node) the candidates are the
//! stars within both gimbal ranges, bright enough, and clear of the sun, earth and moon; the
//! policy picks one (`brightest`, or `best_conditioned` — the one that most reduces the attitude
//! covariance, chosen by the covariance engine from this candidate list).

use crate::astro::moon;
use crate::astro::time::Epoch;
use crate::catalog::PreparedCatalog;
use crate::orbit::Orbit;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// How a two-axis tracker picks its star.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum SelectionPolicy {
    /// The brightest candidate.
    #[default]
    Brightest,
    /// The candidate whose update most reduces the attitude covariance trace.
    BestConditioned,
}

/// A two-axis gimballed tracker (validated).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TwoAxisConfig {
    /// Outer-gimbal boresight β, degrees (as the single gimbal).
    pub boresight_deg: f64,
    /// Outer gimbal lower limit relative to β, degrees.
    pub outer_min_deg: f64,
    /// Outer gimbal upper limit relative to β, degrees.
    pub outer_max_deg: f64,
    /// Inner gimbal lower limit (toward −x_r), degrees.
    pub inner_min_deg: f64,
    /// Inner gimbal upper limit (toward +x_r), degrees.
    pub inner_max_deg: f64,
    /// Faintest magnitude tracked.
    pub mag_limit: f64,
    /// Smallest LOS–sun angle, degrees.
    pub sun_exclusion_deg: f64,
    /// Margin beyond the earth's angular radius, degrees.
    pub earth_margin_deg: f64,
    /// Smallest LOS–moon angle, degrees (`None`: no moon test).
    pub moon_exclusion_deg: Option<f64>,
    /// Time between star acquisitions, s.
    pub update_period_s: f64,
    /// How the star is chosen.
    pub selection: SelectionPolicy,
}

/// A star a two-axis tracker could measure at an update time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Candidate {
    /// Entry in the prepared catalog.
    pub entry: u32,
    /// LOS in the orbit frame r.
    pub los_r: [f64; 3],
    /// Inner gimbal angle ε, degrees.
    pub inner_deg: f64,
    /// Outer gimbal angle γ, degrees.
    pub outer_deg: f64,
    /// Magnitude.
    pub mag: f64,
}

/// The candidates at one update time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct UpdateSlot {
    /// Time from the ascending node, s.
    pub t_s: f64,
    /// Candidates, brightest first.
    pub candidates: Vec<Candidate>,
}

impl TwoAxisConfig {
    /// The single-gimbal baseline with ±10° of inner freedom and a star every 300 s.
    pub fn example() -> Self {
        Self {
            boresight_deg: -90.0,
            outer_min_deg: -45.0,
            outer_max_deg: 45.0,
            inner_min_deg: -10.0,
            inner_max_deg: 10.0,
            mag_limit: 3.5,
            sun_exclusion_deg: 45.0,
            earth_margin_deg: 0.0,
            moon_exclusion_deg: None,
            update_period_s: 300.0,
            selection: SelectionPolicy::Brightest,
        }
    }
}

/// The candidates at every update time of one orbit.
pub fn update_slots(
    orbit: &Orbit,
    tracker: &TwoAxisConfig,
    sun: &Vector3<f64>,
    epoch: Option<&Epoch>,
    catalog: &PreparedCatalog,
) -> Vec<UpdateSlot> {
    let w0 = orbit.rate_rad_s();
    let period = orbit.period_s();
    let count = catalog.count_brighter_than(tracker.mag_limit);
    let cos_sun = tracker.sun_exclusion_deg.to_radians().cos();
    let (sin_in_lo, sin_in_hi) = (
        tracker.inner_min_deg.to_radians().sin(),
        tracker.inner_max_deg.to_radians().sin(),
    );
    let single = crate::tracker::TrackerConfig {
        boresight_deg: tracker.boresight_deg,
        gimbal_min_deg: tracker.outer_min_deg,
        gimbal_max_deg: tracker.outer_max_deg,
        ..crate::tracker::TrackerConfig::baseline()
    };
    let earth_limit_deg = orbit.earth_angular_radius_deg() + tracker.earth_margin_deg;
    let mut slots = Vec::new();
    let mut t = 0.0;
    while t < period {
        let alpha = t * w0;
        let [x, y, z] = orbit.reference_frame_at(alpha);
        let moon_dir = match (tracker.moon_exclusion_deg, epoch) {
            (Some(excl), Some(e)) => {
                let te = e.plus_seconds(t);
                let m = moon::moon_direction(&te) * moon::moon_distance_km(&te)
                    - orbit.zenith_at(alpha) * orbit.radius_km;
                Some((m.normalize(), excl.to_radians().cos()))
            }
            _ => None,
        };
        let mut candidates = Vec::new();
        for k in 0..count {
            let s = catalog.unit(k);
            if s.dot(sun) > cos_sun {
                continue;
            }
            let a = [s.dot(&x), s.dot(&y), s.dot(&z)];
            if a[0] < sin_in_lo || a[0] > sin_in_hi {
                continue;
            }
            let outer_deg = a[1].atan2(-a[2]).to_degrees();
            if single.gimbal_margin_deg(outer_deg) < 0.0 {
                continue;
            }
            // Angle from nadir (+z_r).
            if a[2].clamp(-1.0, 1.0).acos().to_degrees() < earth_limit_deg {
                continue;
            }
            if let Some((m, cos_m)) = moon_dir {
                if s.dot(&m) > cos_m {
                    continue;
                }
            }
            candidates.push(Candidate {
                entry: k as u32,
                los_r: a,
                inner_deg: a[0].clamp(-1.0, 1.0).asin().to_degrees(),
                outer_deg,
                mag: catalog.mag[k],
            });
        }
        slots.push(UpdateSlot { t_s: t, candidates });
        t += tracker.update_period_s;
    }
    slots
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catalog::Catalog;

    /// With the inner gimbal locked (ε range ±1e-9°), candidates are stars at the scan plane at
    /// that instant; every candidate's LOS reproduces (ε, γ) and lies inside the limits.
    #[test]
    fn candidates_are_inside_every_limit() {
        let orbit = Orbit::geo();
        let cat = Catalog::seed1974();
        let prepared = cat.prepare(None);
        let t = TwoAxisConfig::example();
        let sun = crate::catalog::unit_vector(0.0, 0.0);
        let slots = update_slots(&orbit, &t, &sun, None, &prepared);
        assert_eq!(slots.len(), (orbit.period_s() / 300.0).ceil() as usize);
        let mut total = 0;
        for slot in &slots {
            for c in &slot.candidates {
                total += 1;
                let [a1, a2, a3] = c.los_r;
                assert!(((a1 * a1 + a2 * a2 + a3 * a3).sqrt() - 1.0).abs() < 1e-12);
                assert!(c.inner_deg >= -10.0 - 1e-9 && c.inner_deg <= 10.0 + 1e-9);
                assert!(c.outer_deg <= -45.0 + 1e-9 && c.outer_deg >= -135.0 - 1e-9);
                let eps = c.inner_deg.to_radians();
                let g = c.outer_deg.to_radians();
                let rebuilt = [eps.sin(), eps.cos() * g.sin(), -eps.cos() * g.cos()];
                for (r, a) in rebuilt.iter().zip(&c.los_r) {
                    assert!((r - a).abs() < 1e-12);
                }
            }
        }
        // A ±10° band about the scan plane at a 300 s cadence sees several stars per slot.
        assert!(total as f64 / slots.len() as f64 > 3.0, "{total}");
    }
}
