//! Sightings along the orbit with the largest gap marked, and the gap histogram (report
//! Fig. 3-1; spec §3 step 5).
//!
//! Top panel: each sighting at its orbit angle α (degrees from the ascending node) and its gimbal
//! angle relative to the boresight (the encoder reading), the largest gap(s) shaded. Bottom panel:
//! the histogram of gap lengths in the bins of the availability result. [`GapChart`] takes a
//! [`ChartView`]: its x range zooms the sightings panel along the orbit.

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, layout,
};
use crate::overlay::{check_count, colour};
use crate::pick::{SightingReadout, nearest};
use crate::plot::{
    Area, BLUE, DrawResult, INK, Mark, Pen, VERMILLION, draw_over, draw_under, fmt_num,
    render_figure,
};
use crate::{ChartError, ChartSize, ChartView};
use pads_core::availability::{AvailabilityResult, Crossing};
use pads_core::tracker::TrackerConfig;
use plotters::prelude::*;
use serde::Serialize;

/// Gaps this close to the largest (degrees) are marked as largest too: far below a pixel, far
/// above the last-bit differences between platforms.
pub const TIE_DEG: f64 = 1e-6;

/// A sighting under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SightedStarReadout {
    /// Star name.
    pub name: String,
    /// Catalog number (HIP for Hipparcos).
    pub id: u32,
    /// Magnitude, in the catalog's system.
    pub mag: f64,
    /// The sighting.
    pub sighting: SightingReadout,
    /// Distance of the marker from the cursor, pixels.
    pub distance_px: f64,
}

/// A histogram bin under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct GapBin {
    /// Lower edge, deg.
    pub lower_deg: f64,
    /// Upper edge, deg.
    pub upper_deg: f64,
    /// Gaps in the bin.
    pub count: usize,
}

/// What the gap chart shows under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(tag = "panel", rename_all = "snake_case")]
pub enum GapReadout {
    /// The sightings panel: the cursor's orbit and gimbal angles and the nearest sighting.
    Sightings {
        /// Orbit angle at the cursor, deg.
        orbit_angle_deg: f64,
        /// Gimbal angle (relative to the boresight) at the cursor, deg.
        gimbal_relative_deg: f64,
        /// Nearest sighting marker (within [`crate::pick::PICK_RADIUS_PX`]).
        nearest: Option<SightedStarReadout>,
    },
    /// The histogram: the gap length at the cursor and its bin.
    Histogram {
        /// Gap length at the cursor, deg.
        gap_deg: f64,
        /// The bin, if the cursor is over one.
        bin: Option<GapBin>,
    },
}

/// The gap chart of one availability run, laid out; the sightings panel's x axis (orbit angle,
/// deg) follows the view's x range.
pub struct GapChart<'a> {
    result: &'a AvailabilityResult,
    tracker: &'a TrackerConfig,
    overlays: &'a [GapOverlay<'a>],
    fig: Figure,
}

/// A pinned design drawn over the gap chart: its sightings as rings along the orbit and its
/// gap histogram as bin outlines, in its overlay colour.
#[derive(Debug, Clone, Copy)]
pub struct GapOverlay<'a> {
    /// The pinned design's label.
    pub label: &'a str,
    /// Its availability result.
    pub result: &'a AvailabilityResult,
}

/// The legend entry of an overlay: its label, sightings and largest gap.
fn overlay_entry(i: usize, o: &GapOverlay<'_>) -> LegendEntry {
    LegendEntry::new(
        format!(
            "{}: {} sightings, largest gap {}°",
            o.label,
            o.result.sightings.len(),
            fmt_num(o.result.gaps.max_deg, 2)
        ),
        Mark::Ring(colour(i)),
    )
}

fn caption(result: &AvailabilityResult) -> String {
    let g = &result.gaps;
    format!(
        "{} sightings per orbit — largest gap {}° ({} min), mean {}°",
        result.sightings.len(),
        fmt_num(g.max_deg, 2),
        fmt_num(g.max_s / 60.0, 1),
        fmt_num(g.mean_deg, 2),
    )
}

fn spec(
    caption: String,
    overlays: Vec<LegendEntry>,
    x: (f64, f64),
    gimbal: (f64, f64),
    hist: (f64, f64),
) -> FigureSpec {
    let mut entries = vec![
        LegendEntry::new("1st crossing", Mark::Dot(BLUE)),
        LegendEntry::new("2nd crossing", Mark::Dot(VERMILLION)),
        LegendEntry::new("largest gap", Mark::Region(VERMILLION, 0.3)),
    ];
    entries.extend(overlays);
    FigureSpec {
        caption,
        blocks: vec![
            Block::Legend(entries),
            Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    "sightings",
                    AxisSpec::degrees(x.0, x.1),
                    AxisSpec::degrees(gimbal.0, gimbal.1),
                    "orbit angle from the ascending node, deg",
                    "gimbal angle, deg",
                )],
                weight: 0.58,
                min_plot_h: 170,
                plot_aspect: None,
            }),
            Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    "histogram",
                    AxisSpec::linear(0.0, hist.0),
                    AxisSpec::linear(0.0, hist.1),
                    "gap between successive sightings, deg of orbit angle",
                    "number of gaps",
                )],
                weight: 0.42,
                min_plot_h: 100,
                plot_aspect: None,
            }),
        ],
    }
}

/// The layout of a typical gap chart, for sizing.
pub(crate) fn sample_spec() -> FigureSpec {
    spec(
        "114 sightings per orbit — largest gap 19.91° (79.6 min), mean 3.16°".into(),
        vec![],
        (0.0, 360.0),
        (-47.25, 47.25),
        (20.0, 30.0),
    )
}

impl<'a> GapChart<'a> {
    /// The chart of `result` for `tracker` (whose gimbal limits bound the y axis).
    pub fn new(
        result: &'a AvailabilityResult,
        tracker: &'a TrackerConfig,
        view: ChartView,
    ) -> Self {
        Self::build(result, tracker, view, &[])
    }

    /// The chart with pinned designs ([`GapOverlay`], at most
    /// [`crate::overlay::MAX_OVERLAYS`]) drawn over it; none: [`GapChart::new`].
    pub fn with_overlays(
        result: &'a AvailabilityResult,
        tracker: &'a TrackerConfig,
        view: ChartView,
        overlays: &'a [GapOverlay<'a>],
    ) -> Result<Self, ChartError> {
        check_count(overlays.len())?;
        Ok(Self::build(result, tracker, view, overlays))
    }

    fn build(
        result: &'a AvailabilityResult,
        tracker: &'a TrackerConfig,
        view: ChartView,
        overlays: &'a [GapOverlay<'a>],
    ) -> Self {
        let (lo, hi) = (tracker.gimbal_min_deg, tracker.gimbal_max_deg);
        let pad = 0.05 * (hi - lo);
        let hists = std::iter::once(result).chain(overlays.iter().map(|o| o.result));
        let x_max = hists
            .clone()
            .filter_map(|r| r.gaps.histogram.last())
            .map(|b| b.upper_deg)
            .fold(1.0, f64::max);
        let y_max = hists
            .flat_map(|r| r.gaps.histogram.iter())
            .map(|b| b.count)
            .max()
            .unwrap_or(0)
            .max(1) as f64
            * 1.1;
        let spec = spec(
            caption(result),
            overlays
                .iter()
                .enumerate()
                .map(|(i, o)| overlay_entry(i, o))
                .collect(),
            view.x_or(0.0, 360.0),
            (lo - pad, hi + pad),
            (x_max, y_max),
        );
        Self {
            result,
            tracker,
            overlays,
            fig: layout(&spec, view.size.width_px, view.size.height_px),
        }
    }

    /// Where the caption, legend and panels ("sightings": orbit angle, deg × gimbal angle, deg;
    /// "histogram": gap, deg × count) are.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// The sighting nearest to the cursor, or the histogram bin under it; `None` outside both
    /// plots.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<GapReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let (x, y) = (p.x.from_px(x_px), p.y.from_px(y_px));
        if p.id == "histogram" {
            let bin = self
                .result
                .gaps
                .histogram
                .iter()
                .find(|b| x >= b.lower_deg && x < b.upper_deg)
                .map(|b| GapBin {
                    lower_deg: b.lower_deg,
                    upper_deg: b.upper_deg,
                    count: b.count,
                });
            return Some(GapReadout::Histogram { gap_deg: x, bin });
        }
        let sightings = &self.result.sightings;
        let nearest = nearest(
            sightings
                .iter()
                .map(|s| p.to_px(s.orbit_angle_deg, s.gimbal_relative_deg))
                .map(|(a, b)| {
                    if p.plot_px.contains(a, b) {
                        (a, b)
                    } else {
                        (f64::NAN, f64::NAN)
                    }
                }),
            x_px,
            y_px,
        )
        .map(|(i, d)| {
            let s = &sightings[i];
            SightedStarReadout {
                name: s.star.name.clone(),
                id: s.star.id,
                mag: s.star.mag,
                sighting: SightingReadout::from(s),
                distance_px: d,
            }
        });
        Some(GapReadout::Sightings {
            orbit_angle_deg: x,
            gimbal_relative_deg: y,
            nearest,
        })
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let fig = &self.fig;
        draw_under(root, fig)?;
        let (result, tracker) = (self.result, self.tracker);
        let g = &result.gaps;
        let top = fig.panel("sightings");
        let pen = Pen {
            area: root,
            panel: top,
        };
        let (y0, y1) = (top.y.lo, top.y.hi);
        // Every gap within TIE_DEG of the largest is shaded: the 1974 list gives exact ties, and
        // which of two tied gaps is "the" largest depends on the last bit of the arithmetic.
        for sighting in result
            .sightings
            .iter()
            .filter(|s| s.gap_after_deg >= g.max_deg - TIE_DEG)
        {
            let start = sighting.orbit_angle_deg;
            let end = start + sighting.gap_after_deg;
            let spans = if end <= 360.0 {
                vec![(start, end)]
            } else {
                vec![(start, 360.0), (0.0, end - 360.0)]
            };
            for (a, b) in spans {
                pen.rect((a, y0), (b, y1), VERMILLION.mix(0.15).filled())?;
            }
        }
        for limit in [tracker.gimbal_min_deg, tracker.gimbal_max_deg] {
            pen.line(
                [(top.x.lo, limit), (top.x.hi, limit)],
                INK.mix(0.5).stroke_width(1),
            )?;
        }
        for (i, o) in self.overlays.iter().enumerate() {
            pen.dots(
                o.result
                    .sightings
                    .iter()
                    .map(|s| (s.orbit_angle_deg, s.gimbal_relative_deg)),
                4,
                colour(i).stroke_width(1),
            )?;
        }
        for (crossing, c) in [(Crossing::First, BLUE), (Crossing::Second, VERMILLION)] {
            pen.dots(
                result
                    .sightings
                    .iter()
                    .filter(|s| s.crossing == crossing)
                    .map(|s| (s.orbit_angle_deg, s.gimbal_relative_deg)),
                3,
                c.filled(),
            )?;
        }
        let hist = Pen {
            area: root,
            panel: fig.panel("histogram"),
        };
        for b in g.histogram.iter().filter(|b| b.count > 0) {
            hist.rect(
                (b.lower_deg, 0.0),
                (b.upper_deg, b.count as f64),
                BLUE.mix(0.7).filled(),
            )?;
        }
        for (i, o) in self.overlays.iter().enumerate() {
            for b in o.result.gaps.histogram.iter().filter(|b| b.count > 0) {
                hist.rect(
                    (b.lower_deg, 0.0),
                    (b.upper_deg, b.count as f64),
                    colour(i).stroke_width(2),
                )?;
            }
        }
        draw_over(root, fig)
    }
}

/// [`gap_chart_svg`] with pinned designs drawn over it.
pub fn gap_chart_overlay_svg(
    result: &AvailabilityResult,
    tracker: &TrackerConfig,
    overlays: &[GapOverlay<'_>],
    size: ChartSize,
) -> Result<String, ChartError> {
    GapChart::with_overlays(result, tracker, size.into(), overlays)?.svg()
}

/// The gap chart of one availability run (the whole orbit).
pub fn gap_chart_svg(
    result: &AvailabilityResult,
    tracker: &TrackerConfig,
    size: ChartSize,
) -> Result<String, ChartError> {
    GapChart::new(result, tracker, size.into()).svg()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::Scenario;
    use pads_core::availability;
    use pads_core::catalog::Catalog;

    /// The report's App. B.2 case (seed1974 list, GEO, S ±45°, mag 3.5, spring) has 104
    /// sightings per orbit (report Table 3-1): the chart draws one marker per sighting (plus
    /// the legend's three swatches, two of them dots) and names the count in its caption.
    #[test]
    fn one_marker_per_sighting() {
        let s = Scenario::from_json(r#"{"fidelity": "seed1974"}"#)
            .unwrap()
            .resolve()
            .unwrap();
        let prepared = Catalog::seed1974().prepare(s.epoch.as_ref());
        let r = availability::compute(&s.availability_input(), &prepared);
        assert_eq!(r.sightings.len(), 104);
        let svg = gap_chart_svg(&r, &s.tracker, ChartSize::new(800.0, 500.0).unwrap()).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..80]);
        assert!(svg.contains("104 sightings per orbit"));
        assert!(svg.contains(&format!("largest gap {}°", fmt_num(r.gaps.max_deg, 2))));
        assert_eq!(svg.matches("<circle").count(), 104 + 2);
    }

    /// Pick on the report's case: at a sighting's marker (one with no other marker within the
    /// pick radius) the readout is that sighting — its star's name, number and magnitude, time
    /// and gimbal angle; over the first histogram bin, its count; zoomed to 90°–180°, the
    /// sightings panel maps that range and a sighting at 200° is not picked.
    #[test]
    fn pick_names_the_sighting_and_zoom_maps_the_range() {
        let s = Scenario::from_json(r#"{"fidelity": "seed1974"}"#)
            .unwrap()
            .resolve()
            .unwrap();
        let prepared = Catalog::seed1974().prepare(s.epoch.as_ref());
        let r = availability::compute(&s.availability_input(), &prepared);
        let chart = GapChart::new(&r, &s.tracker, ChartSize::new(800.0, 500.0).unwrap().into());
        let p = chart.layout().panel("sightings").unwrap().clone();
        let pos: Vec<(f64, f64)> = r
            .sightings
            .iter()
            .map(|x| p.to_px(x.orbit_angle_deg, x.gimbal_relative_deg))
            .collect();
        let lonely = (0..pos.len())
            .find(|&i| {
                pos.iter().enumerate().all(|(j, q)| {
                    j == i || (q.0 - pos[i].0).hypot(q.1 - pos[i].1) > crate::pick::PICK_RADIUS_PX
                })
            })
            .expect("a sighting apart from the others");
        let GapReadout::Sightings {
            nearest: Some(n), ..
        } = chart.pick(pos[lonely].0, pos[lonely].1).unwrap()
        else {
            panic!("no sighting picked");
        };
        let want = &r.sightings[lonely];
        assert_eq!(
            (n.name.as_str(), n.id, n.mag),
            (want.star.name.as_str(), want.star.id, want.star.mag)
        );
        assert_eq!(n.sighting.t_s, want.t_s);
        assert_eq!(n.sighting.gimbal_deg, want.gimbal_deg);
        let h = chart.layout().panel("histogram").unwrap().clone();
        let b0 = &r.gaps.histogram[0];
        let GapReadout::Histogram { bin: Some(bin), .. } = chart
            .pick(
                h.x.to_px(0.5 * (b0.lower_deg + b0.upper_deg)),
                h.y.to_px(0.5),
            )
            .unwrap()
        else {
            panic!("no bin picked");
        };
        assert_eq!(bin.count, b0.count);

        let view =
            crate::ChartView::with_x_range(ChartSize::new(800.0, 500.0).unwrap(), 90.0, 180.0)
                .unwrap();
        let zoomed = GapChart::new(&r, &s.tracker, view);
        let z = zoomed.layout().panel("sightings").unwrap();
        assert_eq!((z.x.lo, z.x.hi), (90.0, 180.0));
        let svg = zoomed.svg().unwrap();
        let inside = r
            .sightings
            .iter()
            .filter(|x| x.orbit_angle_deg >= 90.0 && x.orbit_angle_deg <= 180.0)
            .count();
        assert_eq!(svg.matches("<circle").count(), inside + 2);
    }
}
