//! `pads trade`: availability over boresights × gimbal freedoms × magnitude limits × seasons.

use crate::commands::io_args::ScenarioArgs;
use crate::io::{
    CliError, OutputFormat, catalog_for, print_json, read_resolved, read_user_catalog, write_csv,
};
use pads_core::ScenarioError;
use pads_core::analysis::table_trade::{TradeSpec, trade};
use pads_core::error::ValidationErrors;
use pads_core::tracker::BoresightPreset;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Boresights: names (zenith, 45N, N, 45S, S) or degrees, comma-separated.
    #[arg(long, default_value = "zenith,45N,N,45S,S")]
    pub boresights: String,
    /// Symmetric gimbal freedoms ±G, degrees, comma-separated.
    #[arg(long, default_value = "30,45,60")]
    pub gimbals: String,
    /// Magnitude limits, comma-separated.
    #[arg(long, default_value = "3.5,4.0")]
    pub mags: String,
    /// Seasons: names (spring, summer, autumn, winter) or sun longitudes in degrees.
    #[arg(long, default_value = "spring,summer,winter")]
    pub seasons: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Json)]
    pub format: OutputFormat,
}

fn parse_list(
    field: &str,
    text: &str,
    named: &dyn Fn(&str) -> Option<f64>,
) -> Result<Vec<f64>, ScenarioError> {
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|item| {
            named(item)
                .or_else(|| item.parse::<f64>().ok())
                .ok_or_else(|| {
                    ScenarioError::new(field, item, "a name or a number", "cannot read the value")
                })
        })
        .collect()
}

fn boresight_by_name(s: &str) -> Option<f64> {
    BoresightPreset::ALL
        .iter()
        .find(|p| p.name().eq_ignore_ascii_case(s))
        .map(|p| p.boresight_deg())
}

fn season_by_name(s: &str) -> Option<f64> {
    match s.to_ascii_lowercase().as_str() {
        "spring" => Some(0.0),
        "summer" => Some(90.0),
        "autumn" | "fall" => Some(180.0),
        "winter" => Some(270.0),
        _ => None,
    }
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let input_error = |e: Vec<ScenarioError>| CliError::Input(ValidationErrors(e).into());
    let none = |_: &str| None;
    let spec = TradeSpec {
        boresights_deg: parse_list("boresights_deg", &args.boresights, &boresight_by_name)
            .map_err(|e| input_error(vec![e]))?,
        gimbal_freedoms_deg: parse_list("gimbal_freedoms_deg", &args.gimbals, &none)
            .map_err(|e| input_error(vec![e]))?,
        mag_limits: parse_list("mag_limits", &args.mags, &none)
            .map_err(|e| input_error(vec![e]))?,
        sun_longitudes_deg: parse_list("sun_longitudes_deg", &args.seasons, &season_by_name)
            .map_err(|e| input_error(vec![e]))?,
    };
    spec.validate().map_err(input_error)?;
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let catalog = catalog_for(scenario.catalog, user.as_ref())?;
    let prepared = catalog.prepare(None);
    let rows = trade(&scenario, &prepared, &spec);
    match args.format {
        OutputFormat::Json => print_json(&rows),
        _ => write_csv(
            args.format,
            &[
                "boresight_deg",
                "gimbal_freedom_deg",
                "mag_limit",
                "sun_longitude_deg",
                "count",
                "max_gap_deg",
            ],
            rows.iter().map(|r| {
                vec![
                    r.boresight_deg.to_string(),
                    r.gimbal_freedom_deg.to_string(),
                    r.mag_limit.to_string(),
                    r.sun_longitude_deg.to_string(),
                    r.count.to_string(),
                    format!("{:.2}", r.max_gap_deg),
                ]
            }),
        ),
    }
}
