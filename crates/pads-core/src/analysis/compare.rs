//! The report's argument, quantified: the single-axis gimbal, the two-axis gimbal and fixed
//! heads on one scenario (same orbit, date, gyros, filter and budget).
//!
//! Each kind is described by the scenario's `tracker` section (see
//! [`crate::tracker::kinds`]); for each, the availability schedule of one orbit, the
//! corrected covariance over it and the error budget. `max_gap_deg` is the largest orbit angle
//! between consecutive measurements (wrapping) — for the single gimbal without passes exactly
//! availability's largest gap.

use crate::catalog::{Catalog, PreparedCatalog};
use crate::covariance::{self, RunOptions, Schedule};
use crate::error::PadsError;
use crate::fidelity::Fidelity;
use crate::hardware::{self, HardwareTotals};
use crate::scenario::ResolvedScenario;
use crate::tracker::kinds::TrackerKind;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// One tracker kind's figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct KindSummary {
    /// The tracker kind.
    pub kind: TrackerKind,
    /// Measurements (sightings or attitude outputs) per orbit.
    pub sightings_per_orbit: usize,
    /// Largest orbit angle without a measurement, degrees (360 with none).
    pub max_gap_deg: f64,
    /// The same as a time, s.
    pub max_gap_s: f64,
    /// Time-averaged attitude σ per axis (roll, pitch, yaw) over the performance window, arcsec.
    pub mean_sigma_arcsec: [f64; 3],
    /// √(time average of σ²) per axis over the window, arcsec.
    pub rms_sigma_arcsec: [f64; 3],
    /// Largest pre-update σ per axis after the settling time, arcsec.
    pub max_pre_sigma_after_settle_arcsec: [f64; 3],
    /// 1σ gyro-bias error per axis at the end of the run, °/h.
    pub final_bias_sigma_deg_per_h: [f64; 3],
    /// Error-budget total per axis, arcsec.
    pub budget_total_arcsec: [f64; 3],
    /// Whether each axis meets the budget goal.
    pub meets_goal: [bool; 3],
    /// σ(t) samples for plotting: times, s, and σ per axis, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub dense: Option<covariance::DenseHistory>,
    /// √(Σ mean σ²) over the three axes, arcsec.
    pub rss_mean_sigma_arcsec: f64,
    /// The kind's hardware: total mass, power and known volume (the scenario's `hardware`).
    pub hardware: HardwareTotals,
    /// No other kind is both at most as heavy and at most as inaccurate (RSS mean σ), one of
    /// them strictly: the kind is on the accuracy–mass frontier.
    pub on_mass_frontier: bool,
    /// The same for power.
    pub on_power_frontier: bool,
    /// Remarks (no measurements, tracker-specific budget rows, …).
    pub notes: Vec<String>,
}

/// The comparison.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CompareResult {
    /// One entry per kind: single_gimbal, two_axis, fixed_head.
    pub kinds: Vec<KindSummary>,
    /// The budget goal, arcsec.
    pub goal_arcsec: f64,
    /// Remarks on the comparison.
    pub notes: Vec<String>,
}

/// The hardware totals of tracker kind `kind` on scenario `s` (its `hardware` section; a fixed
/// head's per-head assemblies counted once per head of `tracker.heads`).
pub fn kind_hardware(s: &ResolvedScenario, kind: TrackerKind) -> HardwareTotals {
    let assemblies = match kind {
        TrackerKind::SingleGimbal => &s.hardware.single_gimbal,
        TrackerKind::TwoAxis => &s.hardware.two_axis,
        TrackerKind::FixedHead => &s.hardware.fixed_head,
    };
    let heads = if kind == TrackerKind::FixedHead {
        s.tracker_kinds.heads.len()
    } else {
        0
    };
    hardware::totals(assemblies, heads)
}

/// Largest interval between consecutive measurement times of a repeating schedule, s.
pub fn max_gap_s(schedule: &Schedule) -> f64 {
    let s = &schedule.sightings;
    if s.is_empty() {
        return schedule.period_s;
    }
    let mut gap = schedule.period_s - s[s.len() - 1].t_s + s[0].t_s;
    for w in s.windows(2) {
        gap = gap.max(w[1].t_s - w[0].t_s);
    }
    gap
}

/// One kind on `scenario` (its `tracker.kind` is ignored) with `catalog` prepared for the
/// scenario's epoch; `dense_points` samples of σ(t) (0: none).
pub fn summarise(
    scenario: &ResolvedScenario,
    kind: TrackerKind,
    catalog: &PreparedCatalog,
    dense_points: usize,
) -> Result<KindSummary, PadsError> {
    let mut s = scenario.clone();
    s.fidelity = Fidelity::Corrected;
    s.tracker_kinds.kind = kind;
    s.schedule = None;
    let schedule = super::kind_schedule(&s, kind, catalog, None);
    let gap = max_gap_s(&schedule);
    let mut notes = Vec::new();
    if schedule.sightings.is_empty() {
        notes.push("no measurement over the orbit: attitude is gyro-only".to_string());
    }
    let options = RunOptions {
        dense_points,
        ..RunOptions::default()
    };
    let (cov, b) = super::covariance_and_budget(&s, &schedule, &options)?;
    if kind == TrackerKind::FixedHead {
        notes.push(
            "budget: the default star-tracker bias and random rows are the report's gimballed \
             tracker's (Table 3-2); set budget.rows for a head's own figures"
                .to_string(),
        );
    }
    Ok(KindSummary {
        kind,
        sightings_per_orbit: schedule.sightings.len(),
        max_gap_deg: 360.0 * gap / schedule.period_s,
        max_gap_s: gap,
        mean_sigma_arcsec: cov.mean_sigma_arcsec,
        rms_sigma_arcsec: cov.performance.rms_sigma_arcsec,
        max_pre_sigma_after_settle_arcsec: cov.max_pre_sigma_after_settle_arcsec,
        final_bias_sigma_deg_per_h: cov.final_bias_sigma_deg_per_h,
        budget_total_arcsec: b.total_arcsec,
        meets_goal: b.meets_goal,
        dense: cov.dense,
        rss_mean_sigma_arcsec: cov
            .mean_sigma_arcsec
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt(),
        hardware: kind_hardware(&s, kind),
        on_mass_frontier: true,
        on_power_frontier: true,
        notes,
    })
}

/// Whether `(cost, sigma)` is dominated by another point of `points`: no worse in both and
/// better in one.
fn dominated(i: usize, points: &[(f64, f64)]) -> bool {
    let (c, s) = points[i];
    points
        .iter()
        .enumerate()
        .any(|(j, &(cj, sj))| j != i && cj <= c && sj <= s && (cj < c || sj < s))
}

/// Marks the kinds on the accuracy–mass and accuracy–power frontiers.
fn mark_frontiers(kinds: &mut [KindSummary]) {
    let mass: Vec<(f64, f64)> = kinds
        .iter()
        .map(|k| (k.hardware.mass_kg, k.rss_mean_sigma_arcsec))
        .collect();
    let power: Vec<(f64, f64)> = kinds
        .iter()
        .map(|k| (k.hardware.power_w, k.rss_mean_sigma_arcsec))
        .collect();
    for (i, k) in kinds.iter_mut().enumerate() {
        k.on_mass_frontier = !dominated(i, &mass);
        k.on_power_frontier = !dominated(i, &power);
    }
}

/// Every kind on `scenario` with `catalog` (prepared here for the scenario's epoch, once for
/// every kind).
pub fn compare(
    scenario: &ResolvedScenario,
    catalog: &Arc<Catalog>,
    dense_points: usize,
) -> Result<CompareResult, PadsError> {
    compare_prepared(scenario, &scenario.prepare_catalog(catalog), dense_points)
}

/// [`compare`] with the catalog already prepared for the scenario's epoch.
pub fn compare_prepared(
    scenario: &ResolvedScenario,
    prepared: &PreparedCatalog,
    dense_points: usize,
) -> Result<CompareResult, PadsError> {
    let mut kinds = TrackerKind::ALL
        .iter()
        .map(|&k| summarise(scenario, k, prepared, dense_points))
        .collect::<Result<Vec<_>, _>>()?;
    mark_frontiers(&mut kinds);
    let mut notes = vec![
        "corrected analysis for every kind; the same orbit, epoch, gyros, filter and budget"
            .to_string(),
    ];
    if scenario.fidelity == Fidelity::Seed1974 {
        notes.push("the scenario asks for the 1974 arithmetic; the comparison is corrected".into());
    }
    if scenario.schedule.is_some() {
        notes.push("the scenario's sightings list is not used: each kind's availability is".into());
    }
    Ok(CompareResult {
        kinds,
        goal_arcsec: scenario.budget.goal_arcsec,
        notes,
    })
}
