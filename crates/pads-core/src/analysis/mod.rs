//! Composition: the analyses of a resolved scenario, built from its plain inputs.

pub mod simulation;
