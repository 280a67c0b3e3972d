//! A simulated estimation-error trace on the attitude chart (the attitude-error time history):
//! one run of the nonlinear truth + EKF (`pads simulate`'s `first_run`), its error per axis
//! (roll, pitch, yaw) drawn in a panel of its own inside the ±1σ envelope of the covariance
//! analysis at the same samples. The samples are those of the run's history (just before and
//! just after each update), drawn as straight segments between them (linear axis); the readout
//! interpolates the same segments and names the nearest sample with its exact values.

use crate::ChartError;
use crate::layout::LegendEntry;
use crate::pick::{interpolate, nearest_index};
use crate::plot::{DrawResult, GREY, INK, Mark, Pen};
use pads_core::error::ScenarioError;
use pads_core::simulation::ErrorHistory;
use plotters::prelude::*;
use serde::Serialize;

/// One simulated run's attitude-error history and the ±1σ envelope to draw it in. All vectors
/// are indexed like `t_s`.
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorTrace {
    /// The legend's label ("simulated error, seed 3").
    pub label: String,
    /// Sample times, s (non-decreasing; each update time twice: before, after).
    pub t_s: Vec<f64>,
    /// Whether each sample is after its update.
    pub post_update: Vec<bool>,
    /// Estimation error (true − estimated) per axis, arcsec.
    pub error_arcsec: Vec<[f64; 3]>,
    /// The envelope: the covariance analysis' 1σ per axis at the sample, arcsec.
    pub sigma_arcsec: Vec<[f64; 3]>,
}

impl ErrorTrace {
    /// The trace of a simulated run's history, in the envelope of the covariance analysis' σ.
    pub fn from_history(h: &ErrorHistory, label: impl Into<String>) -> Self {
        Self {
            label: label.into(),
            t_s: h.t_s.clone(),
            post_update: h.post_update.clone(),
            error_arcsec: h.error_arcsec.clone(),
            sigma_arcsec: h.covariance_sigma_arcsec.clone(),
        }
    }

    /// Checks lengths (equal, ≥ 2) and finiteness (field `error_trace`).
    pub fn check(&self) -> Result<(), ChartError> {
        let n = self.t_s.len();
        let finite = |v: &[f64; 3]| v.iter().all(|x| x.is_finite());
        if n < 2
            || self.post_update.len() != n
            || self.error_arcsec.len() != n
            || self.sigma_arcsec.len() != n
            || !self.t_s.iter().all(|t| t.is_finite())
            || !self.error_arcsec.iter().all(finite)
            || !self.sigma_arcsec.iter().all(finite)
        {
            return Err(ChartError::Data(ScenarioError::new(
                "error_trace",
                format!(
                    "{n} times, {} errors, {} σ",
                    self.error_arcsec.len(),
                    self.sigma_arcsec.len()
                ),
                "equal lengths ≥ 2, finite values",
                "the error trace cannot be drawn",
            )));
        }
        Ok(())
    }
}

/// The trace in the chart's units (hours).
#[derive(Debug, Clone)]
pub(crate) struct TraceData {
    pub label: String,
    pub t_s: Vec<f64>,
    pub t_h: Vec<f64>,
    pub post_update: Vec<bool>,
    pub error: [Vec<f64>; 3],
    pub sigma: [Vec<f64>; 3],
}

impl TraceData {
    pub(crate) fn new(t: &ErrorTrace) -> Self {
        let axis = |v: &[[f64; 3]], i: usize| v.iter().map(|s| s[i]).collect::<Vec<f64>>();
        Self {
            label: t.label.clone(),
            t_s: t.t_s.clone(),
            t_h: t.t_s.iter().map(|t| t / 3600.0).collect(),
            post_update: t.post_update.clone(),
            error: [0, 1, 2].map(|i| axis(&t.error_arcsec, i)),
            sigma: [0, 1, 2].map(|i| axis(&t.sigma_arcsec, i)),
        }
    }

    /// Symmetric y range covering the errors and the envelope at times inside [t0, t1] (all
    /// samples when none is), padded by 15 %.
    pub(crate) fn y_range(&self, (t0, t1): (f64, f64)) -> (f64, f64) {
        let scan = |window: bool| {
            let mut m = 0.0f64;
            for (k, &t) in self.t_h.iter().enumerate() {
                if !window || (t >= t0 && t <= t1) {
                    for a in 0..3 {
                        m = m.max(self.error[a][k].abs()).max(self.sigma[a][k].abs());
                    }
                }
            }
            m
        };
        let mut m = scan(true);
        if m <= 0.0 {
            m = scan(false);
        }
        let m = if m > 0.0 { 1.15 * m } else { 1.0 };
        (-m, m)
    }

    /// The legend entries of the trace's panel.
    pub(crate) fn legend(&self) -> Vec<LegendEntry> {
        vec![
            LegendEntry::new(format!("{} (per axis)", self.label), Mark::Line(INK)),
            LegendEntry::new("±1σ covariance (light)", Mark::Line(GREY)),
        ]
    }

    /// Draws the envelope (±σ per axis, light) and the error per axis.
    pub(crate) fn draw(&self, pen: &Pen<'_, '_>, colours: [RGBColor; 3]) -> DrawResult {
        let (x0, x1) = (pen.panel.x.lo, pen.panel.x.hi);
        pen.line([(x0, 0.0), (x1, 0.0)], GREY.stroke_width(1))?;
        for (a, c) in colours.iter().enumerate() {
            for sign in [1.0, -1.0] {
                pen.line(
                    self.t_h
                        .iter()
                        .copied()
                        .zip(self.sigma[a].iter().map(|s| sign * s)),
                    c.mix(0.35).stroke_width(1),
                )?;
            }
        }
        for (a, c) in colours.iter().enumerate() {
            pen.line(
                self.t_h.iter().copied().zip(self.error[a].iter().copied()),
                c.stroke_width(1),
            )?;
        }
        Ok(())
    }

    /// The trace's values at `t_h`: interpolated as drawn, and the nearest sample.
    pub(crate) fn pick(&self, t_h: f64) -> Option<TraceReadout> {
        let three = |s: &[Vec<f64>; 3]| -> Option<[f64; 3]> {
            Some([
                interpolate(&self.t_h, &s[0], t_h, false)?,
                interpolate(&self.t_h, &s[1], t_h, false)?,
                interpolate(&self.t_h, &s[2], t_h, false)?,
            ])
        };
        let index = nearest_index(&self.t_h, t_h)?;
        let at = |s: &[Vec<f64>; 3]| [s[0][index], s[1][index], s[2][index]];
        Some(TraceReadout {
            error_arcsec: three(&self.error),
            sigma_arcsec: three(&self.sigma),
            sample: TraceSample {
                index,
                t_s: self.t_s[index],
                post_update: self.post_update[index],
                error_arcsec: at(&self.error),
                sigma_arcsec: at(&self.sigma),
            },
        })
    }
}

/// The simulated error under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TraceReadout {
    /// Error per axis at the cursor's time (interpolated as drawn), arcsec (`None` outside the
    /// run).
    pub error_arcsec: Option<[f64; 3]>,
    /// The envelope's 1σ per axis there, arcsec.
    pub sigma_arcsec: Option<[f64; 3]>,
    /// The sample nearest in time, with its exact values.
    pub sample: TraceSample,
}

/// One sample of the simulated run (`first_run` of `pads simulate`, at `index`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TraceSample {
    /// Index in the run's history.
    pub index: usize,
    /// Time, s.
    pub t_s: f64,
    /// Whether after the update.
    pub post_update: bool,
    /// Error per axis, arcsec.
    pub error_arcsec: [f64; 3],
    /// The covariance analysis' 1σ per axis, arcsec.
    pub sigma_arcsec: [f64; 3],
}
