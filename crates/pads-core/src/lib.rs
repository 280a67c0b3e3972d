//! # pads-core
//!
//! Mission-design analysis for spacecraft attitude determination with gimballed or fixed star
//! trackers and strapdown gyros — a re-creation, correction and generalisation of the 1974
//! NASA/TRW "Precision Attitude Determination System" study: where the tracker finds stars
//! (availability), how well a Kalman filter then knows the attitude (covariance analysis), and
//! what that buys against an attitude goal (the error budget).
//!
//! ```
//! use pads_core::prelude::*;
//!
//! // The report's baseline (GEO, spring, boresight S, mag ≤ 3.5) with a ±60° gimbal.
//! let scenario = Scenario::from_json(
//!     r#"{"tracker": {"gimbal_min_deg": -60, "gimbal_max_deg": 60}}"#,
//! )?
//! .resolve()?;
//! // The shipped Hipparcos catalog, prepared for the run (unit vectors, sorted by magnitude).
//! let catalog = Catalog::hipparcos().prepare(scenario.epoch.as_ref());
//! // Where the gimbal finds stars over one orbit.
//! let found = availability::compute(&scenario.availability_input(), &catalog);
//! assert!(found.sightings.len() > 100 && found.gaps.max_deg < 30.0);
//! // The filter's attitude σ over a day of those sightings, repeated every orbit.
//! let schedule = Schedule::from_availability(&found);
//! let run = covariance::run(&scenario.covariance_config(), &schedule)?;
//! assert!(run.mean_sigma_arcsec.iter().all(|&s| s > 0.5 && s < 20.0));
//! // The error budget (report Table 3-2) against the 3.6″ goal, per axis.
//! let budget = analysis::budget(&scenario, &schedule)?;
//! println!("total {:?}″, meets the goal: {:?}", budget.total_arcsec, budget.meets_goal);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Layers
//!
//! Dependencies point one way (enforced by `tests/layers.rs`; `docs/ARCHITECTURE.md`):
//!
//! - **leaf modules**: [`units`], [`rules`] (field validation rules), [`error`], [`fidelity`],
//!   [`astro`] (time, sun, moon, precession), [`orbit`], [`catalog`], [`gyro`], [`tracker`]
//!   (single gimbal, two-axis gimbal, fixed heads), [`encoder`] (the gimbal encoder readout),
//!   [`hardware`] (mass, power and envelope of each tracker kind);
//! - **analyses**, on plain typed inputs: [`availability`], [`sweep`], [`mounting`] (where to
//!   mount fixed heads: the map over every body direction, the placement of several),
//!   [`covariance`], [`montecarlo`], [`calibration`], [`budget`], [`simulation`] (nonlinear truth
//!   + EKF against the covariance);
//! - [`scenario`]: the JSON document a user writes — defaults, validation (every error names
//!   the field, the value and the allowed range) and resolution into the analyses' inputs;
//! - [`analysis`]: the composition — the analyses of a resolved scenario, the comparison of
//!   tracker kinds, the report's tables recomputed, and [`analysis::Engine`], the stateful
//!   engine of interactive callers.
//!
//! Conventions and equations: `docs/PADS-SPEC.md`, cited by section in each module. No I/O,
//! threads or platform code: everything here runs natively and in WebAssembly.

#![warn(missing_docs)]

/// Declares a module that is internal to the crate — public only with the `internals` feature,
/// which the crate's own integration tests and benchmarks enable to check these parts directly.
macro_rules! internal_mod {
    ($name:ident) => {
        #[cfg(feature = "internals")]
        #[doc(hidden)]
        pub mod $name;
        #[cfg(not(feature = "internals"))]
        pub(crate) mod $name;
    };
}

pub mod analysis;
pub mod astro;
pub mod availability;
pub mod budget;
pub mod calibration;
pub mod catalog;
pub mod covariance;
pub mod encoder;
pub mod error;
pub mod fidelity;
pub mod gyro;
pub mod hardware;
pub mod montecarlo;
pub mod mounting;
pub mod orbit;
pub mod rules;
pub mod scenario;
pub mod simulation;
pub mod sweep;
pub mod tracker;
pub mod units;

pub mod prelude;

pub use error::{CatalogError, PadsError, ScenarioError, ValidationErrors};
pub use scenario::{ResolvedScenario, Scenario};
