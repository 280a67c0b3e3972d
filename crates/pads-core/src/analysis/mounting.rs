//! The mounting map and head placement of a resolved scenario: the scenario's orbit and start
//! (epoch, or sun longitude), and the settings of its first fixed head (`tracker.heads[0]`, or
//! the default head when the scenario lists none) for every head.

use crate::mounting::{MapArgs, MountInputs, RunStart};
use crate::scenario::ResolvedScenario;

/// The start of the scenario's run.
pub fn run_start(scenario: &ResolvedScenario) -> RunStart {
    RunStart {
        orbit: scenario.orbit,
        epoch: scenario.epoch,
        sun_longitude_deg: scenario.sun_longitude_deg,
        obliquity_rad: scenario.obliquity_rad,
    }
}

/// The map inputs of a scenario: `tracker.heads[0]`'s settings and `args`' dates.
pub fn mount_inputs(scenario: &ResolvedScenario, args: &MapArgs) -> MountInputs {
    MountInputs {
        head: scenario.tracker_kinds.heads[0].clone(),
        dates: args.span(&run_start(scenario)),
    }
}
