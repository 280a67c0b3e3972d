//! `pads chart KIND`: a chart of a scenario as SVG on standard output — the same function, and so
//! the same bytes, as the page's (`pads-charts`).
//!
//! `sky` (sky map in the orbit frame) and `gaps` (sightings along the orbit and the gap histogram,
//! report Fig. 3-1) draw the availability result, `sweep` a season sweep of `--days` days,
//! `attitude` the covariance run (report Fig. 3-5), `gyro` the gyro model (report Fig. 3-3).
//! `encoder-histogram` (reading histograms of the five configurations, report Fig. 2-4) and
//! `encoder-error` (coarse error vs gimbal angle, Figs. 2-2/2-3) draw the encoder simulator's
//! result for the encoder document `--config FILE` (absent or `-`: standard input; `{}` or
//! empty: the defaults), as `pads encoder` reads it.

use crate::commands::io_args::ScenarioArgs;
use crate::io::{CliError, catalog_for, read_resolved, read_text, read_user_catalog};
use pads_charts::sweep::SweepDay;
use pads_charts::{ChartError, ChartSize};
use pads_core::covariance::Schedule;
use pads_core::encoder::{self, EncoderInput};
use pads_core::error::PadsError;
use pads_core::{availability, sweep};

/// Which chart.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Sky map: stars, scanned band, exclusions, sightings.
    Sky,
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
}

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The chart to draw.
    #[arg(value_enum)]
    pub kind: Kind,
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Width, pixels (200–4000).
    #[arg(long, default_value_t = 800.0)]
    pub width: f64,
    /// Height, pixels (150–4000).
    #[arg(long, default_value_t = 450.0)]
    pub height: f64,
    /// Days of a `sweep` chart (1–3660).
    #[arg(long, default_value_t = 365)]
    pub days: u32,
    /// Encoder document of the `encoder-*` charts (JSON; `-` or absent: standard input).
    #[arg(long, value_name = "FILE")]
    pub config: Option<std::path::PathBuf>,
}

fn chart_error(e: ChartError) -> CliError {
    match e.field_error() {
        Some(f) => CliError::Input(f.clone().into()),
        None => CliError::Io(e.to_string()),
    }
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let size = ChartSize::new(args.width, args.height).map_err(chart_error)?;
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
    let scenario = read_resolved(args.input.scenario.as_deref())?;
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let catalog = catalog_for(scenario.catalog, user.as_ref())?;
    let prepared = catalog.prepare(scenario.epoch.as_ref());
    let result = availability::compute(&scenario.availability_input(), &prepared);
    let svg = match args.kind {
        Kind::Sky => pads_charts::sky::sky_map_svg(&scenario, &prepared, &result, size),
        Kind::Gaps => pads_charts::gaps::gap_chart_svg(&result, &scenario.tracker, size),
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
            pads_charts::sweep::sweep_chart_svg(&points, &title, size)
        }
        Kind::Attitude => {
            let schedule = match &scenario.schedule {
                Some(user) => Schedule::from_user(user),
                None => Schedule::from_availability(&result),
            };
            let c = pads_core::covariance::run(&scenario.covariance_config(), &schedule)?;
            pads_charts::attitude::covariance_history_svg(&scenario, &c, size)
        }
        Kind::Gyro => pads_charts::gyro::gyro_model_svg(&scenario.gyro, size),
        // Drawn from the encoder document, above.
        Kind::EncoderHistogram | Kind::EncoderError => {
            return Err(CliError::Io("an encoder chart needs --config".into()));
        }
    }
    .map_err(chart_error)?;
    write_svg(&svg)
}

fn write_svg(svg: &str) -> Result<(), CliError> {
    crate::io::write_stdout(&format!("{svg}\n"))
}
