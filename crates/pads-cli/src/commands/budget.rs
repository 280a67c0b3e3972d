//! `pads budget`: the attitude error budget (report Tables 3-2, 3-3), random terms from the
//! covariance analysis.

use crate::commands::io_args::ScenarioArgs;
use crate::io::{CliError, print_json, read_resolved, read_user_catalog};

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Print a Markdown table instead of JSON.
    #[arg(long)]
    pub markdown: bool,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let schedule = pads_core::analysis::schedule_by_name(&scenario, user.as_ref())?;
    let result = pads_core::analysis::budget(&scenario, &schedule)?;
    if args.markdown {
        crate::io::write_stdout(&result.markdown())
    } else {
        print_json(&result)
    }
}
