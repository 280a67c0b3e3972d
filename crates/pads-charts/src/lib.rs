//! # pads-charts
//!
//! SVG charts of pads results, rendered with plotters. One module per chart; each is a plain
//! function from results to an SVG string, sized by the caller in pixels:
//!
//! - [`sky`]: the sky in the orbit frame — stars by magnitude, the band the gimbal scans over one
//!   orbit, the sun (and moon, earth) exclusion regions, the sighted stars.
//! - [`gaps`]: sightings along the orbit with the largest gap marked, and the gap histogram
//!   (report Fig. 3-1).
//! - [`attitude`]: attitude σ per axis and RSS over time with the update instants
//!   (report Fig. 3-5), and the gyro-bias σ.
//! - [`gyro`]: the gyro's integrated-angle error σ_θ(t) and Allan deviation (report Fig. 3-3).
//! - [`sweep`]: a season sweep, sighting count and largest gap per day.
//! - [`encoder`]: the gimbal encoder readout — reading histograms of the five hardware
//!   configurations (report Fig. 2-4) and the coarse error vs gimbal angle (Figs. 2-2, 2-3).
//! - [`compare`]: tracker kinds compared on one scenario, mean σ per axis as grouped bars.
//! - [`montecarlo`]: a Monte-Carlo check, sample RMS against covariance σ per axis and the NEES
//!   against its χ² interval.
//!
//! Text is laid out with fixed metrics ([`backend`]), so the same inputs give byte-identical SVG
//! natively (CLI, tests) and in WebAssembly (page, Web Worker). Charts draw numbers they are
//! given; they compute nothing but projections and pixel positions.

pub mod attitude;
pub mod backend;
pub mod compare;
pub mod encoder;
pub mod gaps;
pub mod gyro;
pub mod montecarlo;
mod plot;
pub mod sky;
pub mod sweep;

use pads_core::error::ScenarioError;
use pads_core::rules::FieldRule;

/// `width_px` of a chart.
pub const WIDTH_RULE: FieldRule = FieldRule::range(
    "chart.width_px",
    "px",
    200.0,
    4000.0,
    "800",
    "chart width in pixels",
)
.whole();
/// `height_px` of a chart.
pub const HEIGHT_RULE: FieldRule = FieldRule::range(
    "chart.height_px",
    "px",
    150.0,
    4000.0,
    "450",
    "chart height in pixels",
)
.whole();

/// The pixel size of a chart, validated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChartSize {
    /// Width, pixels.
    pub width_px: u32,
    /// Height, pixels.
    pub height_px: u32,
}

impl ChartSize {
    /// Checks a requested size against [`WIDTH_RULE`] and [`HEIGHT_RULE`].
    pub fn new(width_px: f64, height_px: f64) -> Result<Self, ChartError> {
        let w = WIDTH_RULE.check(width_px).map_err(ChartError::Size)?;
        let h = HEIGHT_RULE.check(height_px).map_err(ChartError::Size)?;
        Ok(Self {
            width_px: w as u32,
            height_px: h as u32,
        })
    }
}

/// Why a chart could not be drawn.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum ChartError {
    /// The requested size is out of range.
    Size(ScenarioError),
    /// The data cannot be charted (field, value, what is needed).
    Data(ScenarioError),
    /// plotters failed (not expected: the SVG backend writes to a string).
    Drawing(String),
}

impl std::fmt::Display for ChartError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Size(e) | Self::Data(e) => write!(f, "{e}"),
            Self::Drawing(m) => write!(f, "chart drawing failed: {m}"),
        }
    }
}

impl std::error::Error for ChartError {}

impl ChartError {
    /// The field error behind this chart error, if it is one.
    pub fn field_error(&self) -> Option<&ScenarioError> {
        match self {
            Self::Size(e) | Self::Data(e) => Some(e),
            Self::Drawing(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_validated_with_the_field_name() {
        assert_eq!(
            ChartSize::new(800.0, 450.0),
            Ok(ChartSize {
                width_px: 800,
                height_px: 450
            })
        );
        let e = ChartSize::new(50.0, 450.0).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "chart.width_px");
        let e = ChartSize::new(800.0, 450.5).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "chart.height_px");
        assert!(ChartSize::new(f64::NAN, 450.0).is_err());
    }
}
