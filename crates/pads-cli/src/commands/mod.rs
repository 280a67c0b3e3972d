//! One module per subcommand; each parses its arguments and delegates to pads-core.

pub mod availability;
pub mod batch;
pub mod budget;
pub mod calibration;
pub mod catalog;
pub mod chart;
pub mod compare;
pub mod covariance;
pub mod diff;
pub mod encoder;
pub mod io_args;
pub mod montecarlo;
pub mod mount_map;
pub mod place_heads;
pub mod rules;
pub mod scenario;
pub mod seed_report;
pub mod simulate;
pub mod sweep;
pub mod table31;
pub mod trade;
pub mod validate;
