//! Values printed in the 1974 report drawn as markers over the attitude chart: the App. B.2
//! PADSCO post-update σ per axis at the printed sighting times (the page's "Reproduce the
//! report" guide). Each axis's printed values are rings in that axis's colour, with one legend
//! entry; a chart given no markers is drawn exactly as without them (byte-identical SVG).

use crate::ChartError;
use crate::layout::LegendEntry;
use crate::plot::{DrawResult, INK, Mark, Pen};
use pads_core::error::ScenarioError;
use plotters::prelude::*;

/// Ring radius of a printed value, pixels.
const RING_PX: u32 = 4;

/// Printed σ values per axis at printed times.
#[derive(Debug, Clone, PartialEq)]
pub struct PrintedMarkers {
    /// Legend text ("report App. B.2 case C1, printed σ after each update").
    pub label: String,
    /// Times of the printed rows (the chart's x unit: s when given, h once in a chart).
    pub t: Vec<f64>,
    /// Printed 1σ per axis (roll, pitch, yaw), arcsec, one per time.
    pub sigma_arcsec: [Vec<f64>; 3],
}

impl PrintedMarkers {
    /// Checks equal lengths (field `markers`).
    pub fn check(&self) -> Result<(), ChartError> {
        for (i, s) in self.sigma_arcsec.iter().enumerate() {
            if s.len() != self.t.len() {
                return Err(ChartError::Data(ScenarioError::new(
                    format!("markers.sigma_arcsec[{i}]"),
                    format!("{} values", s.len()),
                    format!("{} values (one per time)", self.t.len()),
                    "printed markers cannot be drawn",
                )));
            }
        }
        Ok(())
    }

    /// The markers with times scaled by `factor` (s → h).
    pub(crate) fn scaled(&self, factor: f64) -> Self {
        Self {
            label: self.label.clone(),
            t: self.t.iter().map(|t| t * factor).collect(),
            sigma_arcsec: self.sigma_arcsec.clone(),
        }
    }

    /// The legend entry (a ring).
    pub(crate) fn legend(&self) -> LegendEntry {
        LegendEntry::new(self.label.clone(), Mark::Ring(INK))
    }

    /// Positive values inside the x window, for the σ axis range.
    pub(crate) fn values_in(&self, (x0, x1): (f64, f64)) -> impl Iterator<Item = f64> + '_ {
        self.sigma_arcsec.iter().flat_map(move |s| {
            self.t
                .iter()
                .zip(s)
                .filter(move |(t, v)| **t >= x0 && **t <= x1 && v.is_finite() && **v > 0.0)
                .map(|(_, v)| *v)
        })
    }

    /// Rings at the printed values, one colour per axis.
    pub(crate) fn draw(&self, pen: &Pen<'_, '_>, colours: [RGBColor; 3]) -> DrawResult {
        for (s, c) in self.sigma_arcsec.iter().zip(colours) {
            pen.dots(
                self.t.iter().copied().zip(s.iter().copied()),
                RING_PX,
                c.stroke_width(2),
            )?;
        }
        Ok(())
    }
}
