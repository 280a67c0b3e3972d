//! `pads covariance`: the attitude and gyro-bias covariance over the run (PADSCO).

use crate::commands::io_args::ScenarioArgs;
use crate::io::{CliError, print_json, read_resolved, read_user_catalog};
use pads_core::covariance::{self, RunOptions};
use std::time::Instant;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Samples of the dense σ(t) history over the run (0: none).
    #[arg(long, default_value_t = covariance::DEFAULT_DENSE_POINTS)]
    pub dense_points: usize,
    /// Run the analysis N times and report the time per run on standard error.
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub repeat: usize,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let schedule = pads_core::analysis::schedule_by_name(&scenario, user.as_ref())?;
    let options = RunOptions {
        dense_points: args.dense_points,
        ..RunOptions::default()
    };
    let start = Instant::now();
    let mut result = pads_core::analysis::covariance(&scenario, &schedule, &options)?;
    for _ in 1..args.repeat.max(1) {
        result = pads_core::analysis::covariance(&scenario, &schedule, &options)?;
    }
    if args.repeat > 1 {
        let per_run = start.elapsed().as_secs_f64() / args.repeat as f64;
        eprintln!(
            "{{\"runs\": {}, \"seconds_per_run\": {per_run:e}, \"updates_per_second\": {:e}}}",
            args.repeat,
            result.updates as f64 / per_run
        );
    }
    print_json(&result)
}
