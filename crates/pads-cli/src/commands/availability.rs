//! `pads availability`: sightings over one orbit and their gaps — or, with
//! `"tracker": {"kind": "fixed_head"}`, each head's availability and outage intervals, and with
//! `"two_axis"`, the candidate stars at each update time.

use crate::commands::io_args::ScenarioArgs;
use crate::io::{CliError, catalog_for, print_json, read_resolved, read_user_catalog};

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let catalog = catalog_for(scenario.catalog, user.as_ref())?;
    let prepared = catalog.prepare(scenario.epoch.as_ref());
    print_json(&pads_core::analysis::kind_availability(
        &scenario, &prepared,
    ))
}
