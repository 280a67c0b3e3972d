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

#[cfg(test)]
mod tests {
    //! Compared: the chart's SVG with and without markers — the legend entry, one ring per
    //! printed value inside the view, the σ axis widened to a value outside the data — and a
    //! length mismatch refused naming the field.
    use super::*;
    use crate::attitude::{AttitudeChart, AttitudeHistory};
    use crate::{ChartSize, ChartView};

    fn chart() -> AttitudeChart {
        let t: Vec<f64> = (0..=100).map(|i| i as f64 * 864.0).collect();
        let s: Vec<f64> = t.iter().map(|x| 5.0 + (x / 5000.0).sin()).collect();
        let rss: Vec<f64> = s.iter().map(|v| v * 3f64.sqrt()).collect();
        AttitudeChart::new(
            &AttitudeHistory {
                t_s: &t,
                sigma_arcsec: [&s, &s, &s],
                rss_arcsec: &rss,
                bias_t_s: &[],
                bias_sigma_deg_per_h: [&[], &[], &[]],
                update_t_s: &[],
                goal_arcsec: None,
                settle_s: None,
                title: "markers test",
            },
            ChartView::new(ChartSize::new(800.0, 450.0).unwrap()),
        )
        .unwrap()
    }

    #[test]
    fn printed_values_are_rings_with_a_legend_entry() {
        let plain = chart().svg().unwrap();
        let m = PrintedMarkers {
            label: "printed σ".into(),
            t: vec![3600.0, 7200.0],
            sigma_arcsec: [vec![4.0, 4.5], vec![5.0, 5.5], vec![60.0, 6.0]],
        };
        let marked = chart().with_printed_markers(&m).unwrap();
        let svg = marked.svg().unwrap();
        let circles = |s: &str| s.matches("<circle").count();
        // 6 rings, and the legend's ring.
        assert_eq!(circles(&svg), circles(&plain) + 7);
        assert!(svg.contains("printed σ") && !plain.contains("printed σ"));
        // 60″ is above every σ of the history: the axis now reaches it.
        let y = &marked.layout().panel("attitude").unwrap().y;
        assert!(y.hi >= 60.0, "{y:?}");
        let bad = PrintedMarkers {
            sigma_arcsec: [vec![1.0], vec![1.0, 2.0], vec![1.0, 2.0]],
            ..m
        };
        let e = chart().with_printed_markers(&bad).err().unwrap();
        assert_eq!(e.field_error().unwrap().field, "markers.sigma_arcsec[0]");
    }
}
