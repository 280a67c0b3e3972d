//! `pads compare`: the single-axis gimbal, the two-axis gimbal and fixed heads on one scenario.

use crate::commands::io_args::ScenarioArgs;
use crate::io::{CliError, catalog_for, print_json, read_resolved, read_user_catalog};
use pads_core::analysis::compare;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Samples of each kind's dense σ(t) history (0: none).
    #[arg(long, default_value_t = 0)]
    pub dense_points: usize,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let catalog = catalog_for(scenario.catalog, user.as_ref())?;
    let result = compare::compare(&scenario, &catalog, args.dense_points)?;
    print_json(&result)
}
