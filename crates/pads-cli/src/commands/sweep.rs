//! `pads sweep`: availability for every day of a year (count and largest gap per day).

use crate::commands::io_args::ScenarioArgs;
use crate::io::{
    CliError, OutputFormat, catalog_for, print_json, read_resolved, read_user_catalog, write_csv,
};
use pads_core::sweep;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Number of days (1–3660).
    #[arg(long, default_value_t = 365)]
    pub days: u32,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Json)]
    pub format: OutputFormat,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let days = sweep::check_days(args.days).map_err(|e| CliError::Input(e.into()))?;
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let catalog = catalog_for(scenario.catalog, user.as_ref())?;
    let prepared = scenario.prepare_catalog(&catalog);
    let result = pads_core::sweep::season_sweep(&scenario.sweep_input(), &prepared, days);
    match args.format {
        // The per-day rows; the summary (min/max count, worst gap) is derivable from them.
        OutputFormat::Json => print_json(&result.days),
        OutputFormat::Csv | OutputFormat::Markdown => write_csv(
            args.format,
            &[
                "day",
                "date_utc",
                "sun_longitude_deg",
                "count",
                "max_gap_deg",
            ],
            result.days.iter().map(|d| {
                vec![
                    d.day.to_string(),
                    d.date_utc.clone().unwrap_or_default(),
                    format!("{:.4}", d.sun_longitude_deg),
                    d.count.to_string(),
                    format!("{:.4}", d.max_gap_deg),
                ]
            }),
        ),
    }
}
