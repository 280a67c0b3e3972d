//! `pads calibration`: the in-flight calibration filter (18 states: attitude, gyro bias, gyro
//! scale factors and misalignments, tracker misalignment) — which calibration states the
//! sightings (and manoeuvres) make observable, and what each group adds to the attitude error.
//! A scenario without a `calibration` section gets the default one.

use crate::commands::io_args::ScenarioArgs;
use crate::io::{CliError, print_json, read_scenario, read_user_catalog};
use pads_core::calibration::{self, CalibrationOptions, CalibrationResult};
use pads_core::scenario::calibration::CalibrationInput;

/// Output format.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// A readable table.
    Table,
    /// The full result as JSON.
    Json,
}

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: ScenarioArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Largest number of samples of the σ(t) history (0: none).
    #[arg(long, default_value_t = calibration::DEFAULT_HISTORY_POINTS)]
    pub history_points: usize,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let mut doc = read_scenario(args.input.scenario.as_deref())?;
    if doc.calibration.is_none() {
        doc.calibration = Some(CalibrationInput::default());
    }
    let scenario = doc.resolve().map_err(|e| CliError::Input(e.into()))?;
    let config = scenario.calibration.clone().unwrap_or_default();
    let user = read_user_catalog(args.input.catalog_csv.as_deref())?;
    let schedule = pads_core::analysis::schedule_by_name(&scenario, user.as_ref())?;
    let options = CalibrationOptions {
        history_points: args.history_points,
        ..Default::default()
    };
    let result = pads_core::analysis::calibration(&scenario, &config, &schedule, &options)?;
    match args.format {
        Format::Json => print_json(&result),
        Format::Table => crate::io::write_stdout(&table(&result)),
    }
}

fn axes(v: &[f64; 3]) -> String {
    format!("{:8.3} {:8.3} {:8.3}", v[0], v[1], v[2])
}

/// The readable summary.
pub fn table(r: &CalibrationResult) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "In-flight calibration filter: {} updates, {} sightings skipped inside {} manoeuvre(s)\n\n",
        r.updates,
        r.skipped_sightings.len(),
        r.config.maneuvers.len()
    ));
    s.push_str(&format!(
        "{:<52} {:>6} {:>10} {:>10} {:>10} {:>7} {:>7}  observable (best < {})\n",
        "state",
        "unit",
        "prior σ",
        "open σ",
        "final σ",
        "final/o",
        "best/o",
        r.observable_ratio_threshold
    ));
    for st in &r.states {
        s.push_str(&format!(
            "{:<52} {:>6} {:>10.3} {:>10.3} {:>10.3} {:>7.3} {:>7.3}  {}\n",
            st.state,
            st.unit,
            st.prior_sigma,
            st.open_loop_sigma,
            st.final_sigma,
            st.sigma_ratio,
            st.best_sigma_ratio,
            if st.observable { "yes" } else { "no" }
        ));
    }
    s.push_str(&format!(
        "\nInformation (no process noise, prior-scaled): rank {} of 18, {} unobservable direction(s)\n",
        r.information.rank, r.information.unobservable_directions
    ));
    for c in &r.information.null_checks {
        s.push_str(&format!(
            "  {:<72} residual {:9.2e}{}\n",
            c.direction,
            c.relative_residual,
            if c.relative_residual < 1e-9 {
                "  (null)"
            } else {
                ""
            }
        ));
    }
    let c = &r.contributions;
    s.push_str(&format!(
        "\nRMS attitude σ over {}–{} s by source (roll pitch yaw, arcsec)\n",
        r.performance.window_start_s,
        r.performance.window_start_s + r.performance.window_s
    ));
    for (name, v) in [
        ("initial uncertainty", &c.initial_uncertainty_arcsec),
        ("tracker noise", &c.tracker_noise_arcsec),
        ("gyro angle random walk", &c.gyro_angle_random_walk_arcsec),
        ("gyro rate random walk", &c.gyro_rate_random_walk_arcsec),
        ("gyro scale factors", &c.gyro_scale_factor_arcsec),
        ("gyro misalignments", &c.gyro_misalignment_arcsec),
        ("tracker misalignment", &c.tracker_misalignment_arcsec),
        ("total (RSS)", &c.total_rms_arcsec),
    ] {
        s.push_str(&format!("  {name:<24} {}\n", axes(v)));
    }
    s.push_str(&format!(
        "  {:<24} {}\n",
        "mean σ",
        axes(&r.performance.mean_sigma_arcsec)
    ));
    for n in &r.notes {
        s.push_str(&format!("\nnote: {n}"));
    }
    s.push('\n');
    s
}
