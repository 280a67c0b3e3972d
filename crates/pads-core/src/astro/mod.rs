//! Astronomy for the availability analysis: time scales, the sun and the moon, and precession.
//!
//! Frame: unless stated otherwise, directions are unit vectors in the mean equator and equinox
//! of the run's epoch ("of date"); for runs without an epoch (sun given by its ecliptic longitude)
//! that frame is J2000 (spec §2, §3). Angles are degrees at the API, radians inside.
//!
//! - [`time`]: UTC calendar dates ↔ Julian dates, TT.
//! - [`sun`]: low-precision solar position (spec §3, Astronomical Almanac).
//! - [`moon`]: low-precision lunar position.
//! - [`precession`]: IAU 1976 precession between two epochs.
//! - [`aberration`]: the aberration of light (apparent places).

pub mod aberration;
pub mod moon;
pub mod precession;
pub mod sun;
pub mod time;

pub use time::Epoch;
