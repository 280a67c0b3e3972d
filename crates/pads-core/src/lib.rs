//! # pads-core
//!
//! Mission-design analysis for spacecraft attitude determination with a single-axis gimballed
//! star tracker and strapdown gyros — a re-creation, correction and generalisation of the 1974
//! NASA/TRW "Precision Attitude Determination System" study.
//!
//! Modules follow the data flow:
//! [`catalog`] → [`astro`] (time, sun, moon, precession) → [`orbit`] → [`tracker`] →
//! [`availability`] (sightings, gaps, season sweeps, trades) → [`gyro`] → [`covariance`] →
//! [`montecarlo`] → [`budget`] → [`compare`] (single gimbal vs two-axis vs fixed heads); plus the gimbal [`encoder`] model, the [`scenario`] document
//! (inputs, defaults, validation), the [`report1974`] reproduction tables and [`error`]s.
//! Conventions and equations: `PADS-SPEC.md` sections cited in each module.
//!
//! No I/O, threads or platform code: everything here runs natively and in WebAssembly.

#![warn(missing_docs)]

pub mod analysis;
pub mod astro;
pub mod availability;
pub mod budget;
pub mod catalog;
pub mod compare;
pub mod covariance;
pub mod encoder;
pub mod error;
pub mod gyro;
pub mod montecarlo;
pub mod mounting;
pub mod orbit;
pub mod report1974;
/// The validation rules (re-exported from the scenario module until they move to a leaf module).
pub mod rules {
    pub use crate::scenario::rules::*;
}
pub mod scenario;
pub mod sweep;
pub mod tracker;

pub use error::{CatalogError, PadsError, ScenarioError, ValidationErrors};
pub use scenario::{ResolvedScenario, Scenario};
