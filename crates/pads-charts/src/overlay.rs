//! Pinned designs drawn over a chart (the page's A/B comparison, "Pin as baseline"): each
//! overlay is a pinned design's label and its data, drawn dashed (lines) or as rings (markers)
//! in a muted colour of its own, with a legend entry. At most [`MAX_OVERLAYS`] per chart. A
//! chart given no overlays is drawn exactly as without them (byte-identical SVG).
//!
//! The charts take their own overlay data: [`OverlaySeries`] (a label and x/y values: the
//! attitude chart's RSS σ history), [`crate::gyro::GyroOverlay`] (a gyro model),
//! [`crate::gaps::GapOverlay`] (an availability result).

use crate::ChartError;
use crate::layout::LegendEntry;
use crate::plot::{DrawResult, Mark, Pen, px};
use pads_core::error::ScenarioError;
use plotters::prelude::*;

/// Most overlays on one chart (the page pins at most 4 designs).
pub const MAX_OVERLAYS: usize = 4;

/// The overlay colours, muted and distinct from the charts' own (Okabe–Ito) series colours:
/// a dark grey, a slate blue, a plum and an olive brown.
pub const OVERLAY_COLOURS: [RGBColor; MAX_OVERLAYS] = [
    RGBColor(96, 96, 96),
    RGBColor(88, 110, 160),
    RGBColor(150, 90, 140),
    RGBColor(140, 120, 60),
];

/// Dash and gap lengths of an overlay line, pixels.
const DASH_PX: f64 = 7.0;
const GAP_PX: f64 = 4.0;

/// One pinned design's series: its label and its (x, y) values.
#[derive(Debug, Clone, PartialEq)]
pub struct OverlaySeries {
    /// The pinned design's label (its name on the page).
    pub label: String,
    /// Abscissae (the chart's x unit).
    pub x: Vec<f64>,
    /// Ordinates (the chart's y unit), one per abscissa.
    pub y: Vec<f64>,
}

/// The colour of overlay `i`.
pub(crate) fn colour(i: usize) -> RGBColor {
    OVERLAY_COLOURS[i % MAX_OVERLAYS]
}

/// Checks the number of overlays (field `overlays`).
pub fn check_count(n: usize) -> Result<(), ChartError> {
    if n > MAX_OVERLAYS {
        return Err(ChartError::Data(ScenarioError::new(
            "overlays",
            format!("{n} designs"),
            format!("at most {MAX_OVERLAYS}"),
            "too many pinned designs to overlay",
        )));
    }
    Ok(())
}

/// Checks overlay series: their number, equal lengths (≥ 2).
pub fn check_series(series: &[OverlaySeries]) -> Result<(), ChartError> {
    check_count(series.len())?;
    for (i, s) in series.iter().enumerate() {
        if s.x.len() != s.y.len() || s.x.len() < 2 {
            return Err(ChartError::Data(ScenarioError::new(
                format!("overlays[{i}]"),
                format!("{} x, {} y", s.x.len(), s.y.len()),
                "equal lengths ≥ 2",
                "overlay series cannot be drawn",
            )));
        }
    }
    Ok(())
}

/// Legend entries of overlays drawn as dashed lines, labelled "label" + `suffix`.
pub(crate) fn dashed_entries<'a>(
    labels: impl IntoIterator<Item = &'a str>,
    suffix: &str,
) -> Vec<LegendEntry> {
    labels
        .into_iter()
        .enumerate()
        .map(|(i, l)| LegendEntry::new(format!("{l}{suffix}"), Mark::Dashed(colour(i))))
        .collect()
}

/// Legend entries of `n` overlays with labels as long as the page's ("Design A (baseline):
/// 104 sightings, largest gap 19.91°" on the gap chart), for sizing.
pub(crate) fn sample_entries(n: usize) -> Vec<LegendEntry> {
    (0..n.min(MAX_OVERLAYS))
        .map(|i| {
            LegendEntry::new(
                "Design A (baseline): 104 sightings, largest gap 19.91°",
                Mark::Dashed(colour(i)),
            )
        })
        .collect()
}

/// A dashed polyline through data points (dashes of [`DASH_PX`], gaps of [`GAP_PX`], the
/// pattern running on along the line), clipped to the pen's plot.
pub(crate) fn dashed_line(
    pen: &Pen<'_, '_>,
    points: impl IntoIterator<Item = (f64, f64)>,
    style: ShapeStyle,
) -> DrawResult {
    let (fx, fy) = (pen.panel.x.mapper(), pen.panel.y.mapper());
    let pts = points.into_iter().map(|(x, y)| (fx(x), fy(y)));
    for piece in crate::plot::clip_polyline(pts, &pen.panel.plot_px) {
        // Position along the dash pattern, px; `on` whether inside a dash.
        let (mut phase, mut dash): (f64, Vec<(f64, f64)>) = (0.0, Vec::new());
        let period = DASH_PX + GAP_PX;
        for w in piece.windows(2) {
            let (a, b) = (
                (w[0].0 as f64, w[0].1 as f64),
                (w[1].0 as f64, w[1].1 as f64),
            );
            let len = (b.0 - a.0).hypot(b.1 - a.1);
            let at = |s: f64| (a.0 + (b.0 - a.0) * s / len, a.1 + (b.1 - a.1) * s / len);
            let mut s = 0.0;
            while s < len {
                let in_dash = phase < DASH_PX;
                let left = if in_dash {
                    DASH_PX - phase
                } else {
                    period - phase
                };
                let step = left.min(len - s);
                if in_dash {
                    if dash.is_empty() {
                        dash.push(at(s));
                    }
                    dash.push(at(s + step));
                }
                s += step;
                phase += step;
                if in_dash && phase >= DASH_PX {
                    flush(pen, &mut dash, style)?;
                }
                if phase >= period {
                    phase = 0.0;
                }
            }
        }
        flush(pen, &mut dash, style)?;
    }
    Ok(())
}

fn flush(pen: &Pen<'_, '_>, dash: &mut Vec<(f64, f64)>, style: ShapeStyle) -> DrawResult {
    let mut pts: Vec<(i32, i32)> = dash.drain(..).map(|(x, y)| (px(x), px(y))).collect();
    pts.dedup();
    if pts.len() >= 2 {
        pen.area.draw(&PathElement::new(pts, style))?;
    }
    Ok(())
}
