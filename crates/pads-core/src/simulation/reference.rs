//! The covariance analysis a simulation is compared with: its attitude-and-bias covariance
//! (6×6, the covariance analysis' state order) before and after every update.

use crate::covariance::Schedule;
use crate::covariance::calibration::CalibrationTrace;
use crate::covariance::dynamics::{Dynamics, Mat6};
use crate::covariance::engine::{self, CorrectedInputs, Cov, Trace};
use crate::covariance::measurement::MeasurementModel;

/// P before and after each update of a covariance run.
#[derive(Debug, Clone, PartialEq)]
pub struct CovarianceReference {
    /// Update times, s.
    pub t_s: Vec<f64>,
    /// Attitude/bias covariance before each update.
    pub pre: Vec<Mat6>,
    /// After each update.
    pub post: Vec<Mat6>,
    /// States of the covariance run the blocks come from (6, or 18 for the calibration filter).
    pub states: usize,
}

/// The attitude/bias block (indices 0–5) of an N×N covariance.
fn block6<const N: usize>(p: &nalgebra::SMatrix<f64, N, N>) -> Mat6 {
    Mat6::from_fn(|i, j| p[(i, j)])
}

impl CovarianceReference {
    /// No updates.
    pub fn empty() -> Self {
        Self {
            t_s: vec![],
            pre: vec![],
            post: vec![],
            states: 6,
        }
    }

    /// From the replay trace of a 6-state run.
    pub fn from_trace(trace: &Trace) -> Self {
        Self {
            t_s: trace.steps.iter().map(|s| s.t_s).collect(),
            pre: trace.steps.iter().map(|s| s.p_pre).collect(),
            post: trace.steps.iter().map(|s| s.p_post).collect(),
            states: 6,
        }
    }

    /// From the trace of an 18-state calibration run (P before an update is ΦP⁺Φᵀ + Q of the
    /// interval before it).
    pub fn from_calibration_trace(trace: &CalibrationTrace) -> Self {
        let mut previous = trace.p0;
        let mut out = Self {
            t_s: Vec::with_capacity(trace.steps.len()),
            pre: Vec::with_capacity(trace.steps.len()),
            post: Vec::with_capacity(trace.steps.len()),
            states: 18,
        };
        for s in &trace.steps {
            let pre = s.phi * previous * s.phi.transpose() + s.q;
            out.t_s.push(s.t_s);
            out.pre.push(block6(&pre));
            out.post.push(block6(&s.p_post));
            previous = s.p_post;
        }
        out
    }

    /// The corrected 6-state recursion with `dynamics` (its coupling sign and noise as given:
    /// a test can hand it a wrong model) over `schedule` for `duration_s`.
    pub fn corrected<M: MeasurementModel>(
        dynamics: Dynamics,
        model: &M,
        p0: Cov,
        schedule: &Schedule,
        duration_s: f64,
    ) -> Self {
        let inputs = CorrectedInputs {
            dynamics,
            model,
            p0,
            duration_s,
            settle_s: duration_s,
        };
        let raw = engine::run_corrected(&inputs, schedule, 0, true);
        raw.trace
            .as_ref()
            .map(Self::from_trace)
            .unwrap_or_else(Self::empty)
    }

    /// 1σ attitude (roll, pitch, yaw) of a 6×6 block, arcsec.
    pub fn attitude_sigma(p: &Mat6) -> [f64; 3] {
        [0, 2, 4].map(|i| p[(i, i)].max(0.0).sqrt())
    }

    /// 1σ bias of a 6×6 block, arcsec/s.
    pub fn bias_sigma(p: &Mat6) -> [f64; 3] {
        [1, 3, 5].map(|i| p[(i, i)].max(0.0).sqrt())
    }
}
