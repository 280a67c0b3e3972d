//! A season sweep: sighting count and largest gap for each day of a year (spec §3, "Time of
//! year"), two stacked panels sharing the day axis. [`SweepChart`] takes a [`ChartView`] whose
//! x range (days) zooms the day axis, and picks the day under the cursor.

use crate::layout::{AxisSpec, Block, ChartLayout, Figure, FigureSpec, PanelSpec, RowSpec, layout};
use crate::pick::nearest_index;
use crate::plot::{
    Area, BLUE, DrawResult, Pen, VERMILLION, draw_over, draw_under, fmt_num, render_figure,
};
use crate::{ChartError, ChartSize, ChartView};
use pads_core::error::ScenarioError;
use plotters::prelude::*;
use serde::Serialize;

/// One day of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "SweepDayReadout"))]
pub struct SweepDay {
    /// Day number (0 = the sweep's start).
    pub day: f64,
    /// Sightings per orbit.
    pub count: usize,
    /// Largest gap, degrees of orbit angle.
    pub max_gap_deg: f64,
}

/// What the sweep chart shows under the cursor: the day nearest to the cursor's.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SweepReadout {
    /// "count" or "gap".
    pub panel: &'static str,
    /// Day at the cursor.
    pub cursor_day: f64,
    /// The nearest day of the sweep and its values.
    pub day: SweepDay,
}

/// The sweep chart, laid out; its day axis follows the view's x range.
pub struct SweepChart {
    days: Vec<SweepDay>,
    fig: Figure,
}

fn spec(caption: String, x: (f64, f64), cmax: f64, gmax: f64) -> FigureSpec {
    let mut top = PanelSpec::new(
        "count",
        AxisSpec::linear(x.0, x.1),
        AxisSpec::linear(0.0, cmax),
        "",
        "sightings per orbit",
    );
    top.x_labels = false;
    FigureSpec {
        caption,
        blocks: vec![
            Block::Row(RowSpec {
                panels: vec![top],
                weight: 0.5,
                min_plot_h: 120,
                plot_aspect: None,
            }),
            Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    "gap",
                    AxisSpec::linear(x.0, x.1),
                    AxisSpec::linear(0.0, gmax),
                    "day of the sweep",
                    "largest gap, deg",
                )],
                weight: 0.5,
                min_plot_h: 120,
                plot_aspect: None,
            }),
        ],
    }
}

/// The layout of a typical sweep chart, for sizing.
pub(crate) fn sample_spec() -> FigureSpec {
    spec(
        "Season sweep, 365 days — count 98–131, worst gap 24.3°".into(),
        (0.0, 364.0),
        150.0,
        30.0,
    )
}

impl SweepChart {
    /// The chart of `days` (at least two, finite) in a view (x range in days).
    pub fn new(days: &[SweepDay], title: &str, view: ChartView) -> Result<Self, ChartError> {
        if days.len() < 2
            || days
                .iter()
                .any(|d| !d.day.is_finite() || !d.max_gap_deg.is_finite())
        {
            return Err(ChartError::Data(ScenarioError::new(
                "days",
                format!("{} days", days.len()),
                "at least 2 days with finite values",
                "nothing to chart",
            )));
        }
        let d0 = days.iter().map(|d| d.day).fold(f64::INFINITY, f64::min);
        let d1 = days
            .iter()
            .map(|d| d.day)
            .fold(f64::NEG_INFINITY, f64::max)
            .max(d0 + 1.0);
        let cmax = days.iter().map(|d| d.count).max().unwrap_or(0).max(1) as f64 * 1.1;
        let gworst = days.iter().map(|d| d.max_gap_deg).fold(0.0, f64::max);
        let gmax = gworst.max(1.0) * 1.1;
        let cmin = days.iter().map(|d| d.count).min().unwrap_or(0);
        let caption = format!(
            "{title} — count {}–{}, worst gap {}°",
            cmin,
            days.iter().map(|d| d.count).max().unwrap_or(0),
            fmt_num(gworst, 1)
        );
        let mut days = days.to_vec();
        days.sort_by(|a, b| a.day.total_cmp(&b.day));
        let spec = spec(caption, view.x_or(d0, d1), cmax, gmax);
        Ok(Self {
            days,
            fig: layout(&spec, view.size.width_px, view.size.height_px),
        })
    }

    /// Where the caption and panels ("count": day × sightings; "gap": day × deg) are.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// The day nearest to the cursor's; `None` outside the plots.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<SweepReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let cursor_day = p.x.from_px(x_px);
        let xs: Vec<f64> = self.days.iter().map(|d| d.day).collect();
        let i = nearest_index(&xs, cursor_day)?;
        Some(SweepReadout {
            panel: p.id,
            cursor_day,
            day: self.days[i],
        })
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let fig = &self.fig;
        draw_under(root, fig)?;
        let pen = Pen {
            area: root,
            panel: fig.panel("count"),
        };
        pen.line(
            self.days.iter().map(|d| (d.day, d.count as f64)),
            BLUE.stroke_width(2),
        )?;
        let pen = Pen {
            area: root,
            panel: fig.panel("gap"),
        };
        pen.line(
            self.days.iter().map(|d| (d.day, d.max_gap_deg)),
            VERMILLION.stroke_width(2),
        )?;
        draw_over(root, fig)
    }
}

/// The sweep chart, every day.
pub fn sweep_chart_svg(
    days: &[SweepDay],
    title: &str,
    size: ChartSize,
) -> Result<String, ChartError> {
    SweepChart::new(days, title, size.into())?.svg()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A synthetic year: the caption reports the count range and the worst gap it was given;
    /// one polyline per panel; fewer than two days is refused with the field name.
    #[test]
    fn caption_reports_the_extremes() {
        let days: Vec<SweepDay> = (0..365)
            .map(|d| SweepDay {
                day: d as f64,
                count: 100 + (d % 7),
                max_gap_deg: 10.0 + (d % 11) as f64,
            })
            .collect();
        let svg = sweep_chart_svg(&days, "sweep", ChartSize::new(900.0, 500.0).unwrap()).unwrap();
        assert!(svg.contains("count 100–106, worst gap 20.0°"), "{svg}");
        // The two data lines (blue count, vermillion gap); the mesh is drawn in black and grey.
        assert_eq!(
            svg.matches(r##"stroke="#0072B2" stroke-width="2" points"##)
                .count(),
            1
        );
        assert_eq!(
            svg.matches(r##"stroke="#D55E00" stroke-width="2" points"##)
                .count(),
            1
        );
        let e =
            sweep_chart_svg(&days[..1], "x", ChartSize::new(900.0, 500.0).unwrap()).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "days");
    }

    /// Pick: the day nearest to the cursor with its values; zoom to days 100–130 maps that
    /// range; outside the plots nothing.
    #[test]
    fn pick_and_zoom() {
        let days: Vec<SweepDay> = (0..365)
            .map(|d| SweepDay {
                day: d as f64,
                count: 100 + (d % 7),
                max_gap_deg: 10.0 + (d % 11) as f64,
            })
            .collect();
        let size = ChartSize::new(800.0, 400.0).unwrap();
        let chart = SweepChart::new(
            &days,
            "sweep",
            ChartView::with_x_range(size, 100.0, 130.0).unwrap(),
        )
        .unwrap();
        let p = chart.layout().panel("gap").unwrap().clone();
        assert_eq!((p.x.lo, p.x.hi), (100.0, 130.0));
        let r = chart.pick(p.x.to_px(117.3), p.y.to_px(5.0)).unwrap();
        assert_eq!(r.panel, "gap");
        assert_eq!(r.day, days[117]);
        assert!((r.cursor_day - 117.3).abs() < 1e-9);
        assert!(chart.pick(0.0, 0.0).is_none());
    }
}
