//! `pads encoder`: the gimbal encoder readout simulator (report §2.2).
//!
//! Reads an encoder document (`--config FILE`, or standard input when absent or `-`; `{}` or
//! empty input = the defaults) and prints the result as JSON: the five configurations
//! (`as_built`, `passive_phase_shifter`, `quiet_amplifiers`, `crystal_vco`, `both_fixes`) with
//! their statistics and histograms, the error-vs-angle curves and the comparison with the
//! report's figures. Bad input: the errors (field, value, allowed range) on standard error,
//! exit status 2.

use crate::io::{CliError, print_json, read_text};
use pads_core::encoder::{self, EncoderInput};
use pads_core::error::PadsError;
use pads_core::rules::markdown_table;
use std::path::PathBuf;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Encoder document (JSON; `-` or absent: standard input; `{}` or empty: the defaults).
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Leave out the bulky series (error-curve samples, noise-vs-phase sweeps).
    #[arg(long)]
    pub compact: bool,
    /// Print the rule of every field of the document (Markdown) and exit.
    #[arg(long)]
    pub rules: bool,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    if args.rules {
        return crate::io::write_stdout(&markdown_table(encoder::RULES));
    }
    let text = read_text(args.config.as_deref())?;
    let config = EncoderInput::from_json(&text)
        .and_then(|i| i.resolve())
        .map_err(|e| CliError::Input(PadsError::Validation(e)))?;
    let mut result = encoder::simulate(&config);
    if args.compact {
        for c in &mut result.static_errors {
            c.samples.clear();
        }
        for c in &mut result.configurations {
            c.phase_sweep.clear();
        }
    }
    print_json(&result)
}
