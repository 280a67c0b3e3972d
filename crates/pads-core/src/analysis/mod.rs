//! The composition layer: the analyses of a resolved scenario.
//!
//! - [`mounting`]: the mounting map and head placement of a scenario.

pub mod mounting;
