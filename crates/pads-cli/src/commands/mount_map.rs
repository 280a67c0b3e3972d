//! `pads mount-map`: a fixed head's availability over every body direction (the mounting map).
//!
//! The head's settings (field, magnitude limit, minimum stars, sun / earth / moon exclusions)
//! are the scenario's `tracker.heads[0]` (the default head when it lists none); its boresight
//! is what the map varies. Directions: the Fibonacci lattice of `--resolution-deg`, as body
//! unit vectors (x against the velocity, y orbit normal, z nadir) and as azimuth (from the
//! orbit normal toward the velocity) / elevation (above the local horizontal toward the zenith).

use crate::commands::io_args::ScenarioArgs;
use crate::io::{
    CliError, OutputFormat, catalog_for, print_json, read_resolved, read_user_catalog, write_csv,
};
use pads_core::analysis::mounting::mount_inputs;
use pads_core::error::ValidationErrors;
use pads_core::mounting::{self, MapArgs, MountMap, NodeMotion, grid};
use serde::Serialize;

/// The grid and date arguments shared with `pads place-heads`.
#[derive(clap::Args, Debug, Clone)]
pub struct GridArgs {
    /// Spacing of the directions, degrees (1–30; 4 gives 2 578 directions).
    #[arg(long, default_value_t = grid::DEFAULT_RESOLUTION_DEG)]
    pub resolution_deg: f64,
    /// Number of dates, one orbit each, spread over --span-days from the scenario's start.
    #[arg(long, default_value_t = 1)]
    pub dates: usize,
    /// Days the dates cover.
    #[arg(long, default_value_t = 365.0)]
    pub span_days: f64,
    /// Orbit plane between dates: `j2` (node drifts with the earth's oblateness) or `fixed`.
    #[arg(long, value_enum, default_value_t = Node::J2)]
    pub node: Node,
}

/// `--node`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Node {
    /// J₂ secular node drift.
    J2,
    /// Fixed in inertial space.
    Fixed,
}

impl GridArgs {
    /// The validated map arguments.
    pub fn map_args(&self) -> Result<MapArgs, CliError> {
        let args = MapArgs {
            resolution_deg: self.resolution_deg,
            dates: self.dates,
            span_days: self.span_days,
            node: match self.node {
                Node::J2 => NodeMotion::J2,
                Node::Fixed => NodeMotion::Fixed,
            },
        };
        args.validate()
            .map_err(|e| CliError::Input(ValidationErrors(e).into()))?;
        Ok(args)
    }
}

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    #[command(flatten)]
    pub grid: GridArgs,
    /// Output format (`csv`: one row per direction).
    #[arg(long, value_enum, default_value_t = OutputFormat::Json)]
    pub format: OutputFormat,
}

/// The conventions, printed with the map and the placements.
#[derive(Serialize)]
pub struct Conventions {
    body_frame: &'static str,
    azimuth: &'static str,
    elevation: &'static str,
    grid: &'static str,
    dates: &'static str,
}

pub const CONVENTIONS: Conventions = Conventions {
    body_frame: "orbit frame r of an earth-pointing spacecraft: +z nadir, +y orbit normal, +x = y × z (against the velocity)",
    azimuth: "in the local horizontal plane from the orbit normal (+y) toward the velocity (−x), 0–360°: 0 orbit normal, 90 ram, 180 anti-normal, 270 anti-ram",
    elevation: "above the local horizontal toward the zenith (−z): +90 zenith, −90 nadir",
    grid: "Fibonacci lattice about +y, N = round(4π/R²) directions of equal area",
    dates: "one orbit per date from orbit angle 0 (ascending node); fractions are means over the dates, max_outage_s the longest of any date, outage_by_cause mean seconds per orbit",
};

#[derive(Serialize)]
struct Output<'a> {
    conventions: Conventions,
    resolution_deg: f64,
    #[serde(flatten)]
    map: &'a MountMap,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let map_args = args.grid.map_args()?;
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let catalog = catalog_for(scenario.catalog, user.as_ref())?;
    let prepared = scenario.prepare_catalog(&catalog);
    let inputs = mount_inputs(&scenario, &map_args);
    let map = mounting::mount_map(&inputs, &prepared, &map_args.directions(), &mut |_, _| true)
        .map_err(|e| CliError::Io(e.to_string()))?;
    match args.format {
        OutputFormat::Json => print_json(&Output {
            conventions: CONVENTIONS,
            resolution_deg: map_args.resolution_deg,
            map: &map,
        }),
        _ => write_csv(
            args.format,
            &[
                "x",
                "y",
                "z",
                "azimuth_deg",
                "elevation_deg",
                "available_fraction",
                "worst_available_fraction",
                "worst_date",
                "max_outage_s",
                "sun_s",
                "earth_s",
                "moon_s",
                "too_few_stars_s",
                "mean_stars_in_fov",
            ],
            map.directions.iter().map(|d| {
                let [x, y, z] = d.boresight_body;
                let c = &d.outage_by_cause;
                [
                    x,
                    y,
                    z,
                    d.azimuth_deg,
                    d.elevation_deg,
                    d.available_fraction,
                    d.worst_available_fraction,
                    d.worst_date as f64,
                    d.max_outage_s,
                    c.sun_s,
                    c.earth_s,
                    c.moon_s,
                    c.too_few_stars_s,
                    d.mean_stars_in_fov,
                ]
                .iter()
                .map(|v| v.to_string())
                .collect()
            }),
        ),
    }
}
