//! Two designs side by side: every summary figure of a baseline and a current design
//! (availability, covariance, budget — [`PointAnalysis`]) with the difference current −
//! baseline. `pads diff --scenario A --scenario B`, and the page's pinned designs.

use super::trade::PointAnalysis;
use serde::Serialize;

/// One figure of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct DiffRow {
    /// The figure ("mean_sigma_arcsec.pitch", "sightings_per_orbit", …).
    pub figure: String,
    /// A label for tables.
    pub label: String,
    /// Its unit ("" when none; "pass = 1" for the verdict).
    pub unit: &'static str,
    /// The baseline's value (absent when the baseline does not have the figure).
    pub baseline: Option<f64>,
    /// The current design's value.
    pub current: Option<f64>,
    /// current − baseline, when both are there.
    pub delta: Option<f64>,
}

/// The comparison of two designs.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct DiffResult {
    /// Every summary figure, in the order of [`figures`].
    pub rows: Vec<DiffRow>,
}

const AXES: [&str; 3] = ["roll", "pitch", "yaw"];

/// The summary figures of an analysis: (figure, label, unit, value), in table order.
pub fn figures(a: &PointAnalysis) -> Vec<(String, String, &'static str, f64)> {
    let mut out = Vec::new();
    let mut one = |f: &str, label: &str, unit: &'static str, v: f64| {
        out.push((f.to_string(), label.to_string(), unit, v))
    };
    let av = &a.availability;
    one(
        "sightings_per_orbit",
        "sightings per orbit",
        "",
        av.sightings_per_orbit as f64,
    );
    one("max_gap_deg", "largest gap", "deg", av.max_gap_deg);
    one("max_gap_s", "largest gap", "s", av.max_gap_s);
    one("mean_gap_deg", "mean gap", "deg", av.mean_gap_deg);
    one("period_s", "schedule period", "s", av.period_s);
    let mut three = |f: &str, label: &str, unit: &'static str, v: [f64; 3]| {
        for (k, axis) in AXES.iter().enumerate() {
            out.push((
                format!("{f}.{axis}"),
                format!("{label}, {axis}"),
                unit,
                v[k],
            ));
        }
    };
    if let Some(c) = &a.covariance {
        three("mean_sigma_arcsec", "mean σ", "arcsec", c.mean_sigma_arcsec);
        three("rms_sigma_arcsec", "RMS σ", "arcsec", c.rms_sigma_arcsec);
        three(
            "worst_sigma_arcsec",
            "worst pre-update σ",
            "arcsec",
            c.max_pre_sigma_after_settle_arcsec,
        );
        three(
            "final_attitude_sigma_arcsec",
            "final σ",
            "arcsec",
            c.final_attitude_sigma_arcsec,
        );
        three(
            "final_bias_sigma_deg_per_h",
            "final bias σ",
            "deg/h",
            c.final_bias_sigma_deg_per_h,
        );
    }
    if let Some(b) = &a.budget {
        three(
            "budget_total_arcsec",
            "budget total",
            "arcsec",
            b.total_arcsec,
        );
        three(
            "margin_arcsec",
            "margin to the goal",
            "arcsec",
            b.margin_arcsec,
        );
    }
    if let Some(c) = &a.covariance {
        out.push((
            "updates".into(),
            "filter updates".into(),
            "",
            c.updates as f64,
        ));
    }
    if let Some(v) = a.metrics.rss_mean_sigma_arcsec {
        out.push((
            "rss_mean_sigma_arcsec".into(),
            "RSS of mean σ".into(),
            "arcsec",
            v,
        ));
    }
    if let Some(b) = &a.budget {
        out.push(("goal_arcsec".into(), "goal".into(), "arcsec", b.goal_arcsec));
        out.push((
            "pass".into(),
            "meets the goal".into(),
            "pass = 1",
            if b.meets_goal.iter().all(|&x| x) {
                1.0
            } else {
                0.0
            },
        ));
    }
    out
}

/// Baseline, current and Δ of every figure either design has.
pub fn diff(baseline: &PointAnalysis, current: &PointAnalysis) -> DiffResult {
    let (b, c) = (figures(baseline), figures(current));
    let mut rows: Vec<DiffRow> = b
        .iter()
        .map(|(f, label, unit, v)| DiffRow {
            figure: f.clone(),
            label: label.clone(),
            unit,
            baseline: Some(*v),
            current: None,
            delta: None,
        })
        .collect();
    for (f, label, unit, v) in c {
        match rows.iter_mut().find(|r| r.figure == f) {
            Some(r) => {
                r.current = Some(v);
                r.delta = r.baseline.map(|b| v - b);
            }
            None => rows.push(DiffRow {
                figure: f,
                label,
                unit,
                baseline: None,
                current: Some(v),
                delta: None,
            }),
        }
    }
    DiffResult { rows }
}
