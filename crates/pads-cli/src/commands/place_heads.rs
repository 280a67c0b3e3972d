//! `pads place-heads`: the best directions for 2–4 fixed heads (some may be given).
//!
//! Every head has the settings of the scenario's `tracker.heads[0]` (the default head when it
//! lists none); `--fixed x,y,z` gives a head's boresight (repeatable; they count toward
//! `--heads`), the others are searched on the map's grid, at least `--min-separation-deg`
//! from every other head and outside every `--exclude x,y,z,half_angle_deg` cone.

use crate::commands::io_args::ScenarioArgs;
use crate::commands::mount_map::{CONVENTIONS, Conventions, GridArgs};
use crate::io::{CliError, catalog_for, print_json, read_resolved, read_user_catalog};
use pads_core::ScenarioError;
use pads_core::analysis::mounting::mount_inputs;
use pads_core::error::ValidationErrors;
use pads_core::mounting::placement::{
    ExclusionCone, HEADS, Objective, PlacementError, PlacementHead, PlacementSpec, place_heads,
};
use pads_core::tracker::fixed_head::HeadConfig;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Number of heads, fixed ones included (2–4).
    #[arg(long, default_value_t = 2)]
    pub heads: usize,
    /// Smallest angle between a free head and any other head, degrees.
    #[arg(long, default_value_t = 0.0)]
    pub min_separation_deg: f64,
    /// A head with a given boresight `x,y,z` (body frame; repeatable).
    #[arg(long, value_name = "X,Y,Z")]
    pub fixed: Vec<String>,
    /// A cone no free head may point into, `x,y,z,half_angle_deg` (repeatable).
    #[arg(long, value_name = "X,Y,Z,HALF_ANGLE_DEG")]
    pub exclude: Vec<String>,
    /// What to maximise first.
    #[arg(long, value_enum, default_value_t = ObjectiveArg::AtLeastOne)]
    pub objective: ObjectiveArg,
    /// Starts of the search (1–16).
    #[arg(long, default_value_t = 4)]
    pub starts: usize,
    /// Runners-up to report (0–20).
    #[arg(long, default_value_t = 5)]
    pub runner_ups: usize,
    #[command(flatten)]
    pub grid: GridArgs,
}

/// `--objective`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ObjectiveArg {
    /// At least one head available.
    AtLeastOne,
    /// At least two heads available.
    AtLeastTwo,
}

#[derive(serde::Serialize)]
struct Output<'a> {
    conventions: Conventions,
    resolution_deg: f64,
    #[serde(flatten)]
    result: &'a pads_core::mounting::PlacementResult,
}

/// Reads comma-separated numbers: exactly `n` finite values.
fn numbers(field: &str, text: &str, n: usize, what: &str) -> Result<Vec<f64>, ScenarioError> {
    let values: Vec<Option<f64>> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect();
    if values.len() != n || values.iter().any(Option::is_none) {
        return Err(ScenarioError::new(
            field,
            text,
            what,
            "cannot read the value",
        ));
    }
    Ok(values.into_iter().flatten().collect())
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let input_error = |e: Vec<ScenarioError>| CliError::Input(ValidationErrors(e).into());
    let map_args = args.grid.map_args()?;
    let mut errors = Vec::new();
    if let Err(e) = HEADS.check(args.heads as f64) {
        errors.push(e);
    }
    let mut lists = |name: &str, texts: &[String], n: usize, what: &str| -> Vec<Vec<f64>> {
        texts
            .iter()
            .enumerate()
            .filter_map(|(i, t)| {
                numbers(&format!("{name}[{i}]"), t, n, what)
                    .map_err(|e| errors.push(e))
                    .ok()
            })
            .collect()
    };
    let fixed: Vec<[f64; 3]> = lists("fixed", &args.fixed, 3, "three numbers x,y,z (a direction)")
        .into_iter()
        .map(|v| [v[0], v[1], v[2]])
        .collect();
    let exclusions: Vec<ExclusionCone> = lists(
        "exclude",
        &args.exclude,
        4,
        "four numbers x,y,z,half_angle_deg",
    )
    .into_iter()
    .map(|v| ExclusionCone {
        axis_body: [v[0], v[1], v[2]],
        half_angle_deg: v[3],
    })
    .collect();
    if errors.is_empty() && args.fixed.len() >= args.heads {
        errors.push(ScenarioError::new(
            "fixed",
            format!("{} fixed heads", args.fixed.len()),
            format!("fewer than --heads = {}", args.heads),
            "nothing to place",
        ));
    }
    if !errors.is_empty() {
        return Err(input_error(errors));
    }
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let catalog = catalog_for(scenario.catalog, user.as_ref())?;
    let prepared = catalog.prepare(scenario.epoch.as_ref());
    let inputs = mount_inputs(&scenario, &map_args);
    let head = |b: Option<[f64; 3]>| PlacementHead {
        config: HeadConfig {
            boresight_body: b.unwrap_or(inputs.head.boresight_body),
            ..inputs.head.clone()
        },
        fixed: b.is_some(),
    };
    let mut heads: Vec<PlacementHead> = fixed.iter().map(|&b| head(Some(b))).collect();
    heads.extend((fixed.len()..args.heads).map(|_| head(None)));
    let mut spec = PlacementSpec::new(heads, map_args.directions());
    spec.min_separation_deg = args.min_separation_deg;
    spec.exclusions = exclusions;
    spec.objective = match args.objective {
        ObjectiveArg::AtLeastOne => Objective::AtLeastOne,
        ObjectiveArg::AtLeastTwo => Objective::AtLeastTwo,
    };
    spec.starts = args.starts;
    spec.runner_ups = args.runner_ups;
    match place_heads(&inputs.dates, &prepared, &spec, &mut |_, _| true) {
        Ok(result) => print_json(&Output {
            conventions: CONVENTIONS,
            resolution_deg: map_args.resolution_deg,
            result: &result,
        }),
        Err(PlacementError::Invalid(e)) => Err(input_error(e)),
        Err(PlacementError::Infeasible) => Err(input_error(vec![ScenarioError::new(
            "min_separation_deg",
            pads_core::rules::json_number(args.min_separation_deg),
            "a separation and exclusions that leave room for every head",
            "no placement satisfies the exclusions and the minimum separation",
        )])),
        Err(PlacementError::Cancelled(e)) => Err(CliError::Io(e.to_string())),
    }
}
