//! `pads batch`: JSON-lines scenarios on standard input → one JSON line per input line on
//! standard output, in input order: the line number and the analysis summary (the trade
//! metrics, the availability, covariance and budget summaries), or the line's error. The other
//! lines still run; the exit status is 2 at the end if any line was bad.
//!
//! Lines that share a star schedule share its computation (and their catalog's preparation),
//! and the lines run on every core (`--jobs`), read and written in blocks so that an input of
//! any length streams. This is how a study too large for one machine is split: give each
//! machine some of the lines (`split -l`), concatenate the outputs in order.

use crate::commands::trade::Catalogs;
use crate::io::{CliError, read_user_catalog, write_stdout};
use pads_core::Scenario;
use pads_core::analysis::schedule_inputs;
use pads_core::analysis::trade::{EvalContext, PointError, PointJob, evaluate};
use pads_core::error::ScenarioError;
use pads_core::scenario::ResolvedScenario;
use pads_core::scenario::trade::MetricNeeds;
use serde::Serialize;
use std::collections::HashMap;
use std::io::BufRead;
use std::path::PathBuf;
use std::process::ExitCode;

/// Lines read, analysed and written at a time.
const BLOCK_LINES: usize = 4096;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// A user star catalog (CSV) for lines with `"catalog": "user"`.
    #[arg(long, value_name = "FILE")]
    pub catalog_csv: Option<PathBuf>,
    /// Threads (0: every core).
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
}

#[derive(Serialize)]
struct Line<'a, T: Serialize> {
    line: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    name: Option<&'a str>,
    #[serde(flatten)]
    result: T,
}

#[derive(Serialize)]
struct Error<'a> {
    error: &'a PointError,
}

fn parse(text: &str) -> Result<(Option<String>, ResolvedScenario), PointError> {
    if text.trim().is_empty() {
        return Err(PointError::from(pads_core::error::ValidationErrors::from(
            ScenarioError::new(
                "(line)",
                "",
                "a scenario document (a JSON object) on every line",
                "empty line",
            ),
        )));
    }
    let s = Scenario::from_json(text).map_err(PointError::from)?;
    let r = s.resolve().map_err(PointError::from)?;
    Ok((s.name, r))
}

/// Runs the command; the exit status is 2 if any line was bad.
pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let user = read_user_catalog(args.catalog_csv.as_deref())?;
    let catalogs = Catalogs::new(user);
    let provider = |r: &ResolvedScenario| catalogs.get(r);
    let mut context = EvalContext::new(&provider, args.jobs);
    let stdin = std::io::stdin();
    let mut lines = stdin.lock().lines();
    let mut number = 0usize;
    let mut bad = false;
    loop {
        let mut block: Vec<String> = Vec::new();
        for line in lines.by_ref() {
            let line =
                line.map_err(|e| CliError::Io(format!("cannot read standard input: {e}")))?;
            block.push(line);
            if block.len() == BLOCK_LINES {
                break;
            }
        }
        if block.is_empty() {
            break;
        }
        let parsed: Vec<_> = block.iter().map(|t| parse(t)).collect();
        // Lines with the same schedule inputs in one group.
        let mut groups: HashMap<String, usize> = HashMap::new();
        let jobs: Vec<PointJob> = parsed
            .iter()
            .map(|p| match p {
                Ok((_, r)) => {
                    let key = serde_json::to_string(&schedule_inputs(r)).unwrap_or_default();
                    let n = groups.len();
                    PointJob {
                        resolved: Ok(r.clone()),
                        group: *groups.entry(key).or_insert(n),
                    }
                }
                Err(e) => PointJob {
                    resolved: Err(e.clone()),
                    group: usize::MAX,
                },
            })
            .collect();
        let results = evaluate(jobs, MetricNeeds::Budget, &mut context, &mut |_, _| true)
            .map_err(|_| CliError::Io("cancelled".into()))?;
        let mut out = String::new();
        for (p, r) in parsed.iter().zip(&results) {
            number += 1;
            let name = p.as_ref().ok().and_then(|(n, _)| n.as_deref());
            let text = match r {
                Ok(a) => serde_json::to_string(&Line {
                    line: number,
                    name,
                    result: a,
                }),
                Err(e) => {
                    bad = true;
                    serde_json::to_string(&Line {
                        line: number,
                        name,
                        result: Error { error: e },
                    })
                }
            }
            .map_err(|e| CliError::Io(format!("cannot serialise a result: {e}")))?;
            out.push_str(&text);
            out.push('\n');
        }
        write_stdout(&out)?;
    }
    Ok(if bad {
        ExitCode::from(2)
    } else {
        ExitCode::SUCCESS
    })
}
