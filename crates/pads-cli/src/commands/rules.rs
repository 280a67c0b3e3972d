//! `pads rules`: the validation rule of every scenario field.

use crate::io::{CliError, print_json};
use pads_core::scenario::{rule_sections, rules_reference_markdown};

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Print Markdown tables (as in docs/SCENARIO-RULES.md) instead of JSON.
    #[arg(long)]
    pub markdown: bool,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    if args.markdown {
        crate::io::write_stdout(&rules_reference_markdown())
    } else {
        print_json(&rule_sections())
    }
}
