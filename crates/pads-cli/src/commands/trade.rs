//! `pads trade`: a trade study — every combination of 1–3 varied inputs
//! (`--vary PATH=SPEC`), each design point's metrics (availability, attitude σ, budget verdict)
//! or its error, on every core (`--jobs`).
//!
//! Without `--vary` (or `--definition`), the report Table 3-1 form: availability only over
//! lists of boresights × gimbal freedoms × magnitude limits × seasons (`--boresights`,
//! `--gimbals`, `--mags`, `--seasons`), its output unchanged.

use crate::commands::io_args::ScenarioArgs;
use crate::io::{
    CliError, OutputFormat, catalog_for, print_json, read_resolved, read_scenario, read_text,
    read_user_catalog, write_csv,
};
use pads_core::ScenarioError;
use pads_core::analysis::table_trade::{TradeSpec, trade};
use pads_core::analysis::trade::{EvalContext, PointOutcome, TradePoint, TradeStudy};
use pads_core::catalog::{Catalog, CatalogName, PreparedCatalog};
use pads_core::error::{PadsError, ValidationErrors};
use pads_core::scenario::ResolvedScenario;
use pads_core::scenario::trade::{Metric, TradeDefinition, ValuesInput, VaryInput};
use pads_core::tracker::BoresightPreset;
use serde::Serialize;
use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// Report Table 3-1 form defaults.
const BORESIGHTS: &str = "zenith,45N,N,45S,S";
const GIMBALS: &str = "30,45,60";
const MAGS: &str = "3.5,4.0";
const SEASONS: &str = "spring,summer,winter";

/// The arguments that define a study (shared with `pads chart trade`).
#[derive(clap::Args, Debug, Clone)]
pub struct StudyArgs {
    /// A varied input: a document path and its values, `start:stop:step`, `a,b,c` or one
    /// value (e.g. `tracker.gimbal_freedom_deg=20:90:10`, `gyro.preset=stim300,ln200s`). 1 to 3.
    #[arg(long, value_name = "PATH=SPEC")]
    pub vary: Vec<String>,
    /// The metrics, comma-separated (default: all): sightings_per_orbit, max_gap_deg,
    /// mean_gap_deg, mean_sigma_arcsec, rss_mean_sigma_arcsec, worst_sigma_arcsec,
    /// final_bias_sigma_deg_per_h, budget_total_arcsec, pass, margin_arcsec, mass_kg, power_w.
    #[arg(long, value_name = "M1,M2,...")]
    pub metrics: Option<String>,
    /// A trade definition (JSON: `{"scenario": {…}, "vary": [{"path", "values"}], "metrics"}`,
    /// what the page exports) instead of `--scenario` and `--vary`.
    #[arg(long, value_name = "FILE")]
    pub definition: Option<PathBuf>,
    /// Threads (0: every core).
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
}

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    #[command(flatten)]
    pub study: StudyArgs,
    /// Only points START to START+COUNT−1 of the grid (to split a study over machines).
    #[arg(long, value_name = "START:COUNT")]
    pub range: Option<String>,
    /// List the inputs a study may vary (path, label, unit, allowed, default range) and exit.
    #[arg(long)]
    pub fields: bool,
    /// Table 3-1 form: boresights, names (zenith, 45N, N, 45S, S) or degrees [default:
    /// zenith,45N,N,45S,S].
    #[arg(long)]
    pub boresights: Option<String>,
    /// Table 3-1 form: symmetric gimbal freedoms ±G, degrees [default: 30,45,60].
    #[arg(long)]
    pub gimbals: Option<String>,
    /// Table 3-1 form: magnitude limits [default: 3.5,4.0].
    #[arg(long)]
    pub mags: Option<String>,
    /// Table 3-1 form: seasons, names (spring, summer, autumn, winter) or sun longitudes in
    /// degrees [default: spring,summer,winter].
    #[arg(long)]
    pub seasons: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Json)]
    pub format: OutputFormat,
}

fn input_error(e: Vec<ScenarioError>) -> CliError {
    CliError::Input(ValidationErrors(e).into())
}

/// The study of `--definition`, or of `--scenario` with `--vary` and `--metrics`.
pub fn study(args: &StudyArgs, scenario: Option<&Path>) -> Result<TradeStudy, CliError> {
    let definition = match &args.definition {
        Some(path) => {
            if !args.vary.is_empty() || scenario.is_some() {
                return Err(input_error(vec![ScenarioError::new(
                    "--definition",
                    path.display().to_string(),
                    "a definition alone (its own scenario and inputs), or --scenario with --vary",
                    "both given",
                )]));
            }
            let mut d = TradeDefinition::from_json(&read_text(Some(path))?)
                .map_err(|e| CliError::Input(e.into()))?;
            if let Some(m) = &args.metrics {
                d.metrics = Some(parse_metrics(m)?);
            }
            d
        }
        None => {
            let vary = args
                .vary
                .iter()
                .enumerate()
                .map(|(i, v)| match v.split_once('=') {
                    Some((path, spec)) => Ok(VaryInput {
                        path: path.trim().to_string(),
                        values: ValuesInput::Spec(spec.trim().to_string()),
                    }),
                    None => Err(ScenarioError::new(
                        format!("--vary[{i}]"),
                        v.clone(),
                        "PATH=SPEC, e.g. tracker.mag_limit=3:5:0.5",
                        "no '='",
                    )),
                })
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| input_error(vec![e]))?;
            TradeDefinition {
                scenario: read_scenario(scenario)?,
                vary,
                metrics: args.metrics.as_deref().map(parse_metrics).transpose()?,
            }
        }
    };
    TradeStudy::new(&definition).map_err(|e| CliError::Input(e.into()))
}

fn parse_metrics(text: &str) -> Result<Vec<Metric>, CliError> {
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|m| {
            Metric::from_name(m).ok_or_else(|| {
                let names: Vec<&str> = Metric::ALL.iter().map(|m| m.name()).collect();
                input_error(vec![ScenarioError::new(
                    "--metrics",
                    m,
                    format!("one of {}", names.join(", ")),
                    "unknown metric",
                )])
            })
        })
        .collect()
}

/// A catalog, an epoch (its Julian date's bits) and whether apparent places are on.
type CatalogKey = (CatalogName, Option<u64>, bool);

/// Prepared catalogs by catalog and epoch, prepared once each.
pub struct Catalogs {
    user: Option<Arc<Catalog>>,
    prepared: RefCell<Vec<(CatalogKey, Arc<PreparedCatalog>)>>,
}

impl Catalogs {
    /// The shipped catalogs and `user`.
    pub fn new(user: Option<Arc<Catalog>>) -> Self {
        Self {
            user,
            prepared: RefCell::new(Vec::new()),
        }
    }

    /// The catalog of `r`, prepared for its epoch.
    pub fn get(&self, r: &ResolvedScenario) -> Result<Arc<PreparedCatalog>, PadsError> {
        let key = (
            r.catalog,
            r.epoch.map(|e| e.jd_tt().to_bits()),
            r.apparent_places,
        );
        if let Some((_, p)) = self.prepared.borrow().iter().find(|(k, _)| *k == key) {
            return Ok(p.clone());
        }
        let p = Arc::new(r.prepare_catalog(&Catalog::by_name(r.catalog, self.user.as_ref())?));
        self.prepared.borrow_mut().push((key, p.clone()));
        Ok(p)
    }

    /// How many were prepared.
    pub fn count(&self) -> usize {
        self.prepared.borrow().len()
    }
}

/// How long a study took.
#[derive(Debug, Clone, Serialize)]
pub struct Timing {
    /// Wall time of the evaluation, s.
    pub seconds: f64,
    /// Points evaluated.
    pub points: usize,
    /// Points per second.
    pub points_per_second: f64,
    /// Threads used.
    pub jobs: usize,
    /// Star schedules computed (points of one schedule share it).
    pub schedules: usize,
    /// Catalogs prepared for an epoch.
    pub prepared_catalogs: usize,
}

/// Evaluates points `indices` of `study`.
pub fn run_study(
    study: &TradeStudy,
    indices: &[usize],
    user: Option<Arc<Catalog>>,
    jobs: usize,
) -> (Vec<TradePoint>, Timing) {
    let catalogs = Catalogs::new(user);
    let provider = |r: &ResolvedScenario| catalogs.get(r);
    let mut context = EvalContext::new(&provider, jobs);
    let start = Instant::now();
    let points = study
        .run(indices, &mut context, &mut |_, _| true)
        .expect("no cancel without a callback that cancels");
    let seconds = start.elapsed().as_secs_f64();
    let timing = Timing {
        seconds,
        points: points.len(),
        points_per_second: points.len() as f64 / seconds.max(1e-9),
        jobs: context.threads(),
        schedules: context.cache.schedules_computed,
        prepared_catalogs: catalogs.count(),
    };
    (points, timing)
}

/// The `--range START:COUNT` indices of a study of `points` points.
fn range(text: Option<&str>, points: usize) -> Result<Vec<usize>, CliError> {
    let Some(text) = text else {
        return Ok((0..points).collect());
    };
    let bad = || {
        input_error(vec![ScenarioError::new(
            "--range",
            text,
            format!("START:COUNT with START + COUNT ≤ {points} (the study's points)"),
            "not a range of points",
        )])
    };
    let (s, c) = text.split_once(':').ok_or_else(bad)?;
    let (s, c): (usize, usize) = (
        s.trim().parse().map_err(|_| bad())?,
        c.trim().parse().map_err(|_| bad())?,
    );
    if s.checked_add(c).is_none_or(|e| e > points) {
        return Err(bad());
    }
    Ok((s..s + c).collect())
}

#[derive(Serialize)]
struct Output<'a> {
    axes: Vec<pads_core::analysis::trade::ResultAxis<'a>>,
    metrics: Vec<&'static str>,
    points: &'a [TradePoint],
    timing: Timing,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    if args.fields {
        let scenario = read_scenario(args.input.scenario.as_deref())?;
        return print_json(&pads_core::analysis::trade::field_infos(&scenario));
    }
    let table31 = [&args.boresights, &args.gimbals, &args.mags, &args.seasons]
        .iter()
        .any(|o| o.is_some());
    if args.study.vary.is_empty() && args.study.definition.is_none() {
        return table_3_1(&args);
    }
    if table31 {
        return Err(input_error(vec![ScenarioError::new(
            "--vary",
            args.study.vary.join(" "),
            "--vary, or the Table 3-1 lists (--boresights, --gimbals, --mags, --seasons)",
            "both given",
        )]));
    }
    let study = study(&args.study, args.input.scenario.as_deref())?;
    let plan = study.plan();
    let indices = range(args.range.as_deref(), study.points())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let (points, timing) = run_study(&study, &indices, user, args.study.jobs);
    match args.format {
        OutputFormat::Json => print_json(&Output {
            axes: plan.result_axes(),
            metrics: plan.metric_names(),
            points: &points,
            timing,
        }),
        format => {
            let mut header: Vec<String> = plan.axes.iter().map(|a| a.path.clone()).collect();
            for m in &plan.metrics {
                if m.per_axis() {
                    for axis in ["roll", "pitch", "yaw"] {
                        header.push(format!("{}.{axis}", m.name()));
                    }
                } else {
                    header.push(m.name().into());
                }
            }
            header.push("error".into());
            let markdown = format == OutputFormat::Markdown;
            let cell = |v: f64| {
                if markdown {
                    crate::io::markdown_number(v)
                } else {
                    pads_core::rules::json_number(v)
                }
            };
            let rows = points.iter().map(|p| {
                let mut row: Vec<String> = p.values.iter().map(|v| v.text()).collect();
                match &p.outcome {
                    PointOutcome::Metrics(m) => {
                        for metric in &plan.metrics {
                            match (metric, m.numbers(*metric)) {
                                (Metric::Pass, Some(v)) => {
                                    row.push((if v[0] == 1.0 { "true" } else { "false" }).into())
                                }
                                (Metric::SightingsPerOrbit, Some(v)) => {
                                    row.push(format!("{}", v[0]))
                                }
                                (_, Some(v)) => row.extend(v.into_iter().map(cell)),
                                (_, None) => {}
                            }
                        }
                        row.push(String::new());
                    }
                    PointOutcome::Error(e) => {
                        let n = header.len() - row.len() - 1;
                        row.extend(std::iter::repeat_n(String::new(), n));
                        row.push(format!(
                            "{} = {}: {} (allowed: {})",
                            e.first.field, e.first.value, e.first.reason, e.first.allowed
                        ));
                    }
                }
                row
            });
            let header: Vec<&str> = header.iter().map(String::as_str).collect();
            write_csv(format, &header, rows)
        }
    }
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

/// The report Table 3-1 form: availability over four lists.
fn table_3_1(args: &Args) -> Result<(), CliError> {
    let none = |_: &str| None;
    let list =
        |field: &str, text: &Option<String>, default: &str, named: &dyn Fn(&str) -> Option<f64>| {
            parse_list(field, text.as_deref().unwrap_or(default), named)
                .map_err(|e| input_error(vec![e]))
        };
    let spec = TradeSpec {
        boresights_deg: list(
            "boresights_deg",
            &args.boresights,
            BORESIGHTS,
            &boresight_by_name,
        )?,
        gimbal_freedoms_deg: list("gimbal_freedoms_deg", &args.gimbals, GIMBALS, &none)?,
        mag_limits: list("mag_limits", &args.mags, MAGS, &none)?,
        sun_longitudes_deg: list(
            "sun_longitudes_deg",
            &args.seasons,
            SEASONS,
            &season_by_name,
        )?,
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
