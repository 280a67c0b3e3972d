//! `pads table31`: report Table 3-1 recomputed with both catalogs, beside the printed values.

use crate::io::{CliError, OutputFormat, print_json};
use pads_core::analysis::report1974::table_3_1;

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Output format (markdown or json).
    #[arg(long, value_enum, default_value_t = OutputFormat::Markdown)]
    pub format: OutputFormat,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let rows = table_3_1::compare();
    match args.format {
        OutputFormat::Json => print_json(&rows),
        _ => crate::io::write_stdout(&table_3_1::markdown(&rows)),
    }
}
