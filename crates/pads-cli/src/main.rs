//! `pads`: the PADS analyses from JSON scenarios, for batch work.
//!
//! Every command reads a scenario (`--scenario FILE`, or standard input when the option is
//! absent or `-`) and prints JSON on standard output. Bad input prints the validation errors
//! (field, value, allowed range) as JSON on standard error and exits with status 2.

mod commands;
mod io;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// PADS: star availability, covariance analysis, error budgets and trade studies for gimballed
/// or fixed star trackers with strapdown gyros.
#[derive(Parser)]
#[command(name = "pads", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print a scenario: `--default` for the default document.
    Scenario(commands::scenario::Args),
    /// Validate a scenario and print the resolved inputs (or every error).
    Validate(commands::io_args::ScenarioArgs),
    /// Print the validation rule of every scenario field.
    Rules(commands::rules::Args),
    /// Star sightings over one orbit and the gaps between them (LOOK1).
    Availability(commands::availability::Args),
    /// Availability for every day of a year (count and largest gap per day).
    Sweep(commands::sweep::Args),
    /// A trade study: every combination of 1–3 varied inputs (`--vary PATH=SPEC`), each design
    /// point's availability, attitude σ and budget verdict (or its error), on every core.
    /// Without `--vary`: report Table 3-1's availability lists (boresights × gimbals × mags ×
    /// seasons).
    Trade(commands::trade::Args),
    /// JSON-lines scenarios on standard input → one JSON-lines summary (or error) per line,
    /// in order; exit 2 at the end if any line was bad.
    Batch(commands::batch::Args),
    /// Two designs figure by figure: `--scenario BASELINE --scenario CURRENT` → baseline,
    /// current and Δ of every summary figure.
    Diff(commands::diff::Args),
    /// Report Table 3-1 recomputed with the 1974 list and with Hipparcos, beside the printed rows.
    Table31(commands::table31::Args),
    /// Attitude and gyro-bias covariance over the run (PADSCO).
    Covariance(commands::covariance::Args),
    /// Every App. B.2 and Table 3-5 case: printed, 1974-mode and corrected values (Markdown).
    SeedReport(commands::seed_report::Args),
    /// Monte-Carlo check of the covariance (sample errors, NEES).
    Montecarlo(commands::montecarlo::Args),
    /// Nonlinear truth + EKF runs against the covariance analysis (NEES, RMS error vs σ).
    Simulate(commands::simulate::Args),
    /// The attitude error budget (report Tables 3-2, 3-3).
    Budget(commands::budget::Args),
    /// In-flight calibration: observability of gyro scale factors, misalignments and the
    /// tracker misalignment, and their share of the attitude error.
    Calibration(commands::calibration::Args),
    /// The gimbal encoder readout simulator (report §2.2).
    Encoder(commands::encoder::Args),
    /// A fixed head's availability over every body direction (where to mount a tracker).
    MountMap(commands::mount_map::Args),
    /// The best directions for 2–4 fixed heads: joint availability, runners-up, tolerances.
    PlaceHeads(commands::place_heads::Args),
    /// Single-axis gimbal vs two-axis gimbal vs fixed heads on one scenario.
    Compare(commands::compare::Args),
    /// Render a chart as SVG.
    Chart(commands::chart::Args),
    /// Print a star catalog (shipped or user CSV) as CSV or JSON.
    Catalog(commands::catalog::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Scenario(a) => commands::scenario::run(a),
        Command::Validate(a) => commands::validate::run(a),
        Command::Rules(a) => commands::rules::run(a),
        Command::Availability(a) => commands::availability::run(a),
        Command::Sweep(a) => commands::sweep::run(a),
        Command::Trade(a) => commands::trade::run(a),
        Command::Batch(a) => match commands::batch::run(a) {
            Ok(code) => return code,
            Err(e) => Err(e),
        },
        Command::Diff(a) => commands::diff::run(a),
        Command::Table31(a) => commands::table31::run(a),
        Command::Covariance(a) => commands::covariance::run(a),
        Command::SeedReport(a) => commands::seed_report::run(a),
        Command::Montecarlo(a) => commands::montecarlo::run(a),
        Command::Simulate(a) => commands::simulate::run(a),
        Command::Budget(a) => commands::budget::run(a),
        Command::Calibration(a) => commands::calibration::run(a),
        Command::Encoder(a) => commands::encoder::run(a),
        Command::MountMap(a) => commands::mount_map::run(a),
        Command::PlaceHeads(a) => commands::place_heads::run(a),
        Command::Compare(a) => commands::compare::run(a),
        Command::Chart(a) => commands::chart::run(a),
        Command::Catalog(a) => commands::catalog::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => e.report(),
    }
}
