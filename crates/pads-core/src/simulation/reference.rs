//! The covariance analysis a simulation is compared with: its attitude-and-bias covariance
//! (6×6, the covariance analysis' state order) before and after every update.

use crate::calibration::{CalibrationConfig, CalibrationOptions, CalibrationTrace};
use crate::covariance::dynamics::Mat6;
use crate::covariance::engine::{self, Trace};
use crate::covariance::{CovarianceConfig, RunOptions, Schedule};
use crate::error::PadsError;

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
    pub(crate) fn from_trace(trace: &Trace) -> Self {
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

    /// The 6-state covariance run of `config` over `schedule` with roll/yaw coupling sign
    /// `coupling_sign` (the physical −1, or another to show what a wrong model does; `config`
    /// may be deliberately wrong too).
    pub fn covariance(
        config: &CovarianceConfig,
        schedule: &Schedule,
        coupling_sign: f64,
    ) -> Result<Self, PadsError> {
        let options = RunOptions {
            dense_points: 0,
            coupling_sign,
            ..RunOptions::default()
        };
        let raw = engine::run_raw(config, schedule, &options, true)?;
        Ok(raw
            .trace
            .as_ref()
            .map(Self::from_trace)
            .unwrap_or_else(Self::empty))
    }

    /// The 18-state calibration run of `config` and `calibration` over `schedule` with
    /// coupling sign `coupling_sign`.
    pub fn calibration(
        config: &CovarianceConfig,
        calibration: &CalibrationConfig,
        schedule: &Schedule,
        coupling_sign: f64,
    ) -> Result<Self, PadsError> {
        let options = CalibrationOptions {
            coupling_sign,
            history_points: 0,
            trace: true,
        };
        let raw = crate::calibration::run::run_raw(config, calibration, schedule, &options)?;
        Ok(raw
            .trace
            .as_ref()
            .map(Self::from_calibration_trace)
            .unwrap_or_else(Self::empty))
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
