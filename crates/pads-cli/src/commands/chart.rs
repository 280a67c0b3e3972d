//! `pads chart KIND`: a chart of a scenario as SVG on standard output — the same function, and so
//! the same bytes, as the page's (`pads-charts`).
//!
//! `sky` (sky map in the orbit frame), `celestial` (the whole sky in RA/Dec, Hammer–Aitoff) and
//! `gaps` (sightings along the orbit and the gap histogram, report Fig. 3-1) draw the
//! availability result, `sweep` a season sweep of `--days` days, `attitude` the covariance run
//! (report Fig. 3-5), `gyro` the gyro model (report Fig. 3-3).
//! `encoder-histogram` (reading histograms of the five configurations, report Fig. 2-4) and
//! `encoder-error` (coarse error vs gimbal angle, Figs. 2-2/2-3) draw the encoder simulator's
//! result for the encoder document `--config FILE` (absent or `-`: standard input; `{}` or
//! empty: the defaults), as `pads encoder` reads it.
//!
//! `--width` is 320–4000 px; without `--height` the chart takes the height `size_for_width`
//! gives it (its desktop aspect, taller on narrow widths where its caption and legend wrap).
//! `--x-range LO HI` zooms the time-axis charts: `attitude` (hours), `gaps` (orbit angle of the
//! sightings panel, deg) and `sweep` (days).

use crate::commands::io_args::ScenarioArgs;
use crate::io::{CliError, catalog_for, read_resolved, read_text, read_user_catalog};
use pads_charts::sweep::SweepDay;
use pads_charts::{ChartError, ChartKind, ChartSize, ChartView, size_for_width};
use pads_core::analysis;
use pads_core::covariance::RunOptions;
use pads_core::encoder::{self, EncoderInput};
use pads_core::error::PadsError;
use pads_core::error::ScenarioError;
use pads_core::{availability, sweep};

/// Which chart.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Sky map in the orbit frame: stars, scanned band, exclusions, sightings.
    Sky,
    /// The whole sky in RA/Dec (Hammer–Aitoff): stars, swept band, exclusions, sightings.
    Celestial,
    /// Sightings along the orbit, largest gap, gap histogram (report Fig. 3-1).
    Gaps,
    /// Attitude σ over time (report Fig. 3-5).
    Attitude,
    /// Gyro σ_θ(t) and Allan deviation (report Fig. 3-3).
    Gyro,
    /// Season sweep: count and largest gap per day.
    Sweep,
    /// Encoder reading histograms of the five configurations (report Fig. 2-4).
    EncoderHistogram,
    /// Encoder coarse error vs gimbal angle (report Figs. 2-2, 2-3).
    EncoderError,
    /// A trade study (`--vary PATH=SPEC`, 1–3 inputs; `--metric`): a metric against one input,
    /// a heat map over two with the pass/fail boundary, small multiples over three.
    Trade,
    /// The mounting map: a fixed head's available fraction at every body direction
    /// (Hammer–Aitoff), the scenario's heads drawn on it (`--resolution-deg`, `--dates`, … as
    /// `pads mount-map`).
    MountMap,
}

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The chart to draw.
    #[arg(value_enum)]
    pub kind: Kind,
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Width, pixels (320–4000).
    #[arg(long, default_value_t = 800.0)]
    pub width: f64,
    /// Height, pixels (120–4000; default: the chart's height for the width).
    #[arg(long)]
    pub height: Option<f64>,
    /// The x range drawn by `attitude` (hours), `gaps` (orbit angle, deg) and `sweep` (days).
    #[arg(long, num_args = 2, value_names = ["LO", "HI"], allow_negative_numbers = true)]
    pub x_range: Option<Vec<f64>>,
    /// Days of a `sweep` chart (1–3660).
    #[arg(long, default_value_t = 365)]
    pub days: u32,
    /// Encoder document of the `encoder-*` charts (JSON; `-` or absent: standard input).
    #[arg(long, value_name = "FILE")]
    pub config: Option<std::path::PathBuf>,
    /// The study of a `trade` chart.
    #[command(flatten)]
    pub study: crate::commands::trade::StudyArgs,
    /// The metric a `trade` chart draws.
    #[arg(long, default_value = "budget_total_arcsec")]
    pub metric: String,
    /// The axis of a per-axis metric a `trade` heat map shows: max (the worst), roll, pitch,
    /// yaw.
    #[arg(long, default_value = "max")]
    pub component: String,
    /// The grid and dates of a `mount-map` chart.
    #[command(flatten)]
    pub grid: crate::commands::mount_map::GridArgs,
}

fn chart_error(e: ChartError) -> CliError {
    match e.field_error() {
        Some(f) => CliError::Input(f.clone().into()),
        None => CliError::Io(e.to_string()),
    }
}

impl Kind {
    /// The chart of the kind.
    fn chart(self) -> ChartKind {
        match self {
            Self::Sky => ChartKind::Sky,
            Self::Celestial => ChartKind::Celestial,
            Self::Gaps => ChartKind::Gaps,
            Self::Attitude => ChartKind::Attitude,
            Self::Gyro => ChartKind::Gyro,
            Self::Sweep => ChartKind::Sweep,
            Self::EncoderHistogram => ChartKind::EncoderHistogram,
            Self::EncoderError => ChartKind::EncoderError,
            Self::Trade => ChartKind::Trade,
            Self::MountMap => ChartKind::MountMap,
        }
    }
}

/// The view of the arguments: size (derived from the width when no height is given) and x range.
fn view_of(args: &Args) -> Result<ChartView, CliError> {
    let size = match args.height {
        Some(h) => ChartSize::new(args.width, h),
        None => size_for_width(args.kind.chart(), args.width),
    }
    .map_err(chart_error)?;
    match args.x_range.as_deref() {
        None => Ok(ChartView::new(size)),
        Some(&[lo, hi]) => {
            if !matches!(args.kind, Kind::Attitude | Kind::Gaps | Kind::Sweep) {
                return Err(CliError::Input(
                    ScenarioError::new(
                        "view.x_range",
                        format!("{lo} {hi} for a {} chart", args.kind.chart().name()),
                        "only with attitude, gaps or sweep",
                        "the chart has no time axis to zoom",
                    )
                    .into(),
                ));
            }
            ChartView::with_x_range(size, lo, hi).map_err(chart_error)
        }
        // clap takes exactly two values.
        Some(_) => Err(CliError::Io("--x-range takes two numbers".into())),
    }
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let view = view_of(&args)?;
    let size = view.size;
    if matches!(args.kind, Kind::EncoderHistogram | Kind::EncoderError) {
        let text = read_text(args.config.as_deref())?;
        let config = EncoderInput::from_json(&text)
            .and_then(|i| i.resolve())
            .map_err(|e| CliError::Input(PadsError::Validation(e)))?;
        let r = encoder::simulate(&config);
        let svg = if args.kind == Kind::EncoderHistogram {
            pads_charts::encoder::encoder_histogram_svg(&r, size)
        } else {
            pads_charts::encoder::encoder_error_curve_svg(&r, size)
        }
        .map_err(chart_error)?;
        return write_svg(&svg);
    }
    if args.kind == Kind::Trade {
        return trade_chart(&args, size);
    }
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let catalog = catalog_for(scenario.catalog, user.as_ref())?;
    let prepared = catalog.prepare(scenario.epoch.as_ref());
    if args.kind == Kind::MountMap {
        let map_args = args.grid.map_args()?;
        let inputs = pads_core::analysis::mounting::mount_inputs(&scenario, &map_args);
        let map = pads_core::mounting::mount_map(
            &inputs,
            &prepared,
            &map_args.directions(),
            &mut |_, _| true,
        )
        .map_err(|e| CliError::Io(e.to_string()))?;
        let heads: Vec<[f64; 3]> = scenario
            .tracker_kinds
            .heads
            .iter()
            .map(|h| h.boresight_body)
            .collect();
        let svg = pads_charts::mount::mount_map_svg(&map, &heads, size).map_err(chart_error)?;
        return write_svg(&svg);
    }
    let result = availability::compute(&scenario.availability_input(), &prepared);
    let svg = match args.kind {
        Kind::Sky => pads_charts::sky::sky_map_svg(&scenario, &prepared, &result, size),
        Kind::Celestial => pads_charts::celestial::celestial_map_svg(
            &scenario.availability_input(),
            &prepared,
            &result,
            size,
        ),
        Kind::Gaps => pads_charts::gaps::GapChart::new(&result, &scenario.tracker, view).svg(),
        Kind::Sweep => {
            let days = sweep::check_days(args.days).map_err(|e| CliError::Input(e.into()))?;
            let r = pads_core::sweep::season_sweep(&scenario.sweep_input(), &prepared, days);
            let points: Vec<SweepDay> = r
                .days
                .iter()
                .map(|d| SweepDay {
                    day: d.day as f64,
                    count: d.count,
                    max_gap_deg: d.max_gap_deg,
                })
                .collect();
            let title = format!("Season sweep, {} days", r.days.len());
            pads_charts::sweep::SweepChart::new(&points, &title, view).and_then(|c| c.svg())
        }
        Kind::Attitude => {
            // The schedule of the scenario's tracker kind (the sky moving over dated multi-orbit
            // runs), as `pads covariance` and the page compute it.
            let schedule = analysis::schedule_prepared(&scenario, &prepared, Some(&result));
            let c = analysis::covariance(&scenario, &schedule, &RunOptions::default())?;
            pads_charts::attitude::covariance_chart(
                &c,
                Some(scenario.budget.goal_arcsec),
                Some(scenario.filter.settle_s),
                view,
            )
            .and_then(|c| c.svg())
        }
        Kind::Gyro => pads_charts::gyro::gyro_model_svg(&scenario.gyro, size),
        // Drawn from the encoder document or the study, above.
        Kind::EncoderHistogram | Kind::EncoderError | Kind::Trade | Kind::MountMap => {
            return Err(CliError::Io("an encoder chart needs --config".into()));
        }
    }
    .map_err(chart_error)?;
    write_svg(&svg)
}

/// The chart of a trade study (evaluated on `--jobs` threads).
fn trade_chart(args: &Args, size: ChartSize) -> Result<(), CliError> {
    use pads_charts::trade::{ChartPoint, TradeChartOptions};
    let options: TradeChartOptions = serde_json::from_value(serde_json::json!({
        "metric": args.metric, "component": args.component
    }))
    .map_err(|e| {
        CliError::Input(
            pads_core::ScenarioError::new(
                "--metric/--component",
                format!("{} {}", args.metric, args.component),
                "a metric name (pads trade --help) and max, roll, pitch or yaw",
                e.to_string(),
            )
            .into(),
        )
    })?;
    let study = crate::commands::trade::study(&args.study, args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let all: Vec<usize> = (0..study.points()).collect();
    let (points, _) = crate::commands::trade::run_study(&study, &all, user, args.study.jobs);
    let points: Vec<ChartPoint> = points.iter().map(ChartPoint::from).collect();
    let svg = pads_charts::trade::trade_chart_svg(&study.plan(), &points, &options, size)
        .map_err(chart_error)?;
    write_svg(&svg)
}

fn write_svg(svg: &str) -> Result<(), CliError> {
    crate::io::write_stdout(&format!("{svg}\n"))
}
