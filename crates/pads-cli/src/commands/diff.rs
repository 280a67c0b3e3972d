//! `pads diff --scenario A --scenario B`: two designs figure by figure — every summary figure
//! (availability, attitude σ, budget) of the baseline A and the current design B, and B − A.

use crate::commands::trade::Catalogs;
use crate::io::{CliError, OutputFormat, print_json, read_user_catalog, write_csv};
use pads_core::Scenario;
use pads_core::analysis::diff::{DiffResult, diff};
use pads_core::analysis::trade::{PointError, analyse};
use pads_core::error::{PadsError, ScenarioError, ValidationErrors};
use pads_core::rules::json_number;
use pads_core::scenario::ResolvedScenario;
use serde::Serialize;
use std::path::PathBuf;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The baseline, then the current design (scenario JSON files; `-`: standard input).
    #[arg(long, value_name = "FILE", num_args = 1, required = true)]
    pub scenario: Vec<PathBuf>,
    /// A user star catalog (CSV) for scenarios with `"catalog": "user"`.
    #[arg(long, value_name = "FILE")]
    pub catalog_csv: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Json)]
    pub format: OutputFormat,
}

#[derive(Serialize)]
struct Side {
    file: String,
    name: Option<String>,
}

#[derive(Serialize)]
struct Output {
    baseline: Side,
    current: Side,
    #[serde(flatten)]
    diff: DiffResult,
}

fn input(e: PointError) -> CliError {
    CliError::Input(if e.kind == "no_user_catalog" {
        PadsError::NoUserCatalog
    } else {
        PadsError::Validation(ValidationErrors(e.errors))
    })
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    if args.scenario.len() != 2 {
        return Err(CliError::Input(
            ScenarioError::new(
                "--scenario",
                format!("{} files", args.scenario.len()),
                "exactly two: the baseline, then the current design",
                "wrong number of scenarios",
            )
            .into(),
        ));
    }
    let user = read_user_catalog(args.catalog_csv.as_deref())?;
    let catalogs = Catalogs::new(user);
    let provider = |r: &ResolvedScenario| catalogs.get(r);
    let mut sides = Vec::new();
    let mut analyses = Vec::new();
    for path in &args.scenario {
        let doc: Scenario = crate::io::read_scenario(Some(path))?;
        let resolved = doc.resolve().map_err(|e| CliError::Input(e.into()))?;
        analyses.push(analyse(resolved, &provider).map_err(input)?);
        sides.push(Side {
            file: path.display().to_string(),
            name: doc.name,
        });
    }
    let d = diff(&analyses[0], &analyses[1]);
    match args.format {
        OutputFormat::Json => {
            let current = sides.pop().expect("two sides");
            let baseline = sides.pop().expect("two sides");
            print_json(&Output {
                baseline,
                current,
                diff: d,
            })
        }
        format => {
            let markdown = format == OutputFormat::Markdown;
            let cell = |v: Option<f64>| match (v, markdown) {
                (None, _) => String::new(),
                (Some(v), true) => crate::io::markdown_number(v),
                (Some(v), false) => json_number(v),
            };
            write_csv(
                format,
                &["figure", "unit", "baseline", "current", "delta"],
                d.rows.iter().map(|r| {
                    vec![
                        if markdown {
                            r.label.clone()
                        } else {
                            r.figure.clone()
                        },
                        r.unit.to_string(),
                        cell(r.baseline),
                        cell(r.current),
                        cell(r.delta),
                    ]
                }),
            )
        }
    }
}
