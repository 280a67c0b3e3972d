//! `pads simulate`: nonlinear truth + EKF runs against the covariance analysis (NEES, RMS error
//! vs σ per axis, the first run's error history).

use crate::commands::io_args::ScenarioArgs;
use crate::io::{CliError, print_json, read_resolved, read_user_catalog};
use pads_core::analysis::simulation;
use pads_core::simulation::{DEFAULT_GYRO_RATE_HZ, SimulationConfig};

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Number of runs.
    #[arg(long, default_value_t = 20)]
    pub runs: usize,
    /// Seed of the random streams.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Gyro sample rate, Hz.
    #[arg(long, default_value_t = DEFAULT_GYRO_RATE_HZ)]
    pub gyro_rate_hz: f64,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let config = SimulationConfig {
        runs: args.runs,
        seed: args.seed,
        gyro_rate_hz: args.gyro_rate_hz,
    };
    print_json(&simulation::simulate(
        &scenario,
        user.as_ref(),
        &config,
        |_, _| true,
    )?)
}
