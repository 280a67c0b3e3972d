//! `pads seed-report`: every case of report App. B.2 and Table 3-5 — printed value, 1974-mode
//! value and corrected value side by side (Markdown).

use crate::io::CliError;
use pads_core::analysis::report1974::{b2, table_3_5};

/// Arguments.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Print Table 3-5 only.
    #[arg(long)]
    pub table_3_5_only: bool,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), CliError> {
    let schedule = b2::seed_schedule()?;
    let mut out = String::from(
        "# PADS 1974 report: printed, 1974-mode and corrected values\n\n\
         1974 mode: the PADSCO listing's arithmetic (gimbal angle in degrees used as radians, \
         cross-scan noise (σ_n/2)², its Φ, Q and performance integral; spec §6). Corrected: \
         exact Φ and Q, correct measurement geometry with σ_n on both angles, exact \
         performance integral. Both on the report's sighting sequence (LOOK1 with the 1974 \
         star list, geosynchronous orbit, boresight S ±45°, mag ≤ 3.5, spring).\n\n\
         ## Table 3-5 (performance results; mean σ over 21 600–86 400 s, final bias σ)\n\n",
    );
    out.push_str(&table_3_5::markdown(&table_3_5::compare_all()?));
    if !args.table_3_5_only {
        out.push_str("\n## App. B.2 (covariance histories)\n\n");
        let comparisons = b2::cases()
            .iter()
            .map(|c| b2::compare_case(c, &schedule))
            .collect::<Result<Vec<_>, _>>()?;
        out.push_str(&b2::markdown(&comparisons));
    }
    crate::io::write_stdout(&out)
}
