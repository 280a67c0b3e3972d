//! `pads montecarlo`: Monte-Carlo check of the covariance (sample errors, NEES).

use crate::commands::io_args::ScenarioArgs;
use crate::io::{CliError, print_json, read_resolved, read_user_catalog};
use pads_core::montecarlo::MonteCarloConfig;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Number of runs.
    #[arg(long, default_value_t = 1000)]
    pub runs: usize,
    /// Seed of the random streams.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let schedule = pads_core::analysis::schedule_by_name(&scenario, user.as_ref())?;
    let config = MonteCarloConfig {
        runs: args.runs,
        seed: args.seed,
    };
    print_json(&pads_core::analysis::montecarlo(
        &scenario, &schedule, &config,
    )?)
}
