//! The error budget's total (RSS, report Table 3-2's last row) per axis as bars against the
//! goal, with the pinned designs' totals beside the current design's ([`crate::overlay`]):
//! one group per axis, one bar per design (the current design first, in blue; each pinned
//! design in its muted overlay colour), the goal as a dashed line.

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, TICK_PX,
    layout,
};
use crate::overlay::{check_count, colour};
use crate::plot::{
    Area, BLUE, DrawResult, LABEL_SIZE, Mark, Pen, VERMILLION, draw_over, draw_under, fmt_num, px,
    render_figure, text,
};
use crate::{ChartError, ChartSize};
use pads_core::budget::BudgetResult;
use pads_core::error::ScenarioError;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

const AXES: [&str; 3] = ["roll", "pitch", "yaw"];
/// Width of a group's bars, as a fraction of the group.
const BARS: f64 = 0.8;

/// A pinned design's budget drawn beside the current one: its label and total per axis.
#[derive(Debug, Clone, Copy)]
pub struct BudgetOverlay<'a> {
    /// The pinned design's label.
    pub label: &'a str,
    /// Its budget total (RSS) per axis, arcsec.
    pub total_arcsec: [f64; 3],
}

/// The budget-bars chart, laid out.
pub struct BudgetChart {
    /// Totals per design (current first), arcsec.
    totals: Vec<[f64; 3]>,
    goal_arcsec: f64,
    fig: Figure,
}

fn spec(goal_arcsec: f64, current: [f64; 3], labels: &[&str], top: f64) -> FigureSpec {
    let mut entries = vec![LegendEntry::new("current", Mark::Region(BLUE, 1.0))];
    entries.extend(
        labels
            .iter()
            .enumerate()
            .map(|(i, l)| LegendEntry::new(*l, Mark::Region(colour(i), 0.7))),
    );
    entries.push(LegendEntry::new(
        format!("goal {}″", fmt_num(goal_arcsec, 2)),
        Mark::Dashed(VERMILLION),
    ));
    let mut panel = PanelSpec::new(
        "budget",
        AxisSpec::bare(0.0, 3.0),
        AxisSpec::linear(0.0, top),
        "",
        "budget total (RSS) 1σ, arcsec",
    );
    panel.extra_bottom_lines = 1;
    FigureSpec {
        caption: format!(
            "Error budget total per axis — current: roll {}″, pitch {}″, yaw {}″",
            fmt_num(current[0], 2),
            fmt_num(current[1], 2),
            fmt_num(current[2], 2)
        ),
        blocks: vec![
            Block::Legend(entries),
            Block::Row(RowSpec {
                panels: vec![panel],
                weight: 1.0,
                min_plot_h: 160,
                plot_aspect: None,
            }),
        ],
    }
}

/// The layout of a typical budget chart, for sizing.
pub(crate) fn sample_spec() -> FigureSpec {
    spec(3.6, [4.72, 8.53, 6.61], &[], 10.0)
}

impl BudgetChart {
    /// The chart of the current design's budget total per axis and its goal (arcsec), with
    /// pinned designs' totals beside it (at most [`crate::overlay::MAX_OVERLAYS`]).
    pub fn new(
        goal_arcsec: f64,
        total_arcsec: [f64; 3],
        overlays: &[BudgetOverlay<'_>],
        size: ChartSize,
    ) -> Result<Self, ChartError> {
        check_count(overlays.len())?;
        let totals: Vec<[f64; 3]> = std::iter::once(total_arcsec)
            .chain(overlays.iter().map(|o| o.total_arcsec))
            .collect();
        if !goal_arcsec.is_finite() || totals.iter().flatten().any(|v| !v.is_finite() || *v < 0.0) {
            return Err(ChartError::Data(ScenarioError::new(
                "total_arcsec",
                "",
                "finite, non-negative totals and goal",
                "nothing to chart",
            )));
        }
        let top = totals
            .iter()
            .flatten()
            .fold(goal_arcsec, |a, &b| a.max(b))
            .max(1e-6)
            * 1.2;
        let labels: Vec<&str> = overlays.iter().map(|o| o.label).collect();
        let spec = spec(goal_arcsec, total_arcsec, &labels, top);
        Ok(Self {
            totals,
            goal_arcsec,
            fig: layout(&spec, size.width_px, size.height_px),
        })
    }

    /// Where the caption, legend and the panel ("budget": axis index 0…3 × arcsec) are.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let fig = &self.fig;
        draw_under(root, fig)?;
        let p = fig.panel("budget");
        let pen = Pen {
            area: root,
            panel: p,
        };
        let width = BARS / self.totals.len() as f64;
        for (a, axis) in AXES.iter().enumerate() {
            for (d, t) in self.totals.iter().enumerate() {
                let x0 = a as f64 + (1.0 - BARS) / 2.0 + d as f64 * width;
                let style = if d == 0 {
                    BLUE.filled()
                } else {
                    colour(d - 1).mix(0.7).filled()
                };
                pen.rect((x0, 0.0), (x0 + width * 0.9, t[a]), style)?;
            }
            let (cx, _) = p.to_px(a as f64 + 0.5, 0.0);
            text(
                root,
                axis,
                (px(cx), p.plot_px.bottom() + TICK_PX),
                LABEL_SIZE,
                HPos::Center,
                VPos::Top,
            )?;
        }
        pen.dashed(
            (0.0, self.goal_arcsec),
            (3.0, self.goal_arcsec),
            VERMILLION.stroke_width(2),
        )?;
        draw_over(root, fig)
    }
}

/// The budget-bars chart of a budget result (its total and goal) with pinned designs'.
pub fn budget_chart_svg(
    current: &BudgetResult,
    overlays: &[BudgetOverlay<'_>],
    size: ChartSize,
) -> Result<String, ChartError> {
    BudgetChart::new(current.goal_arcsec, current.total_arcsec, overlays, size)?.svg()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One bar per design and axis at its total (heights read back from the layout's own
    /// mapping, to a pixel), the current design in blue, a pin in its overlay colour with its legend
    /// label; the goal's dashes; a 5th pin refused naming `overlays`.
    #[test]
    fn a_bar_per_design_and_axis() {
        let size = ChartSize::new(800.0, 400.0).unwrap();
        let pins = [BudgetOverlay {
            label: "Design A",
            total_arcsec: [2.0, 3.0, 4.0],
        }];
        let chart = BudgetChart::new(3.6, [4.0, 8.0, 6.0], &pins, size).unwrap();
        let svg = chart.svg().unwrap();
        assert!(
            crate::test_util::texts(&svg)
                .iter()
                .any(|t| t == "Design A")
        );
        let p = chart.layout().panel("budget").unwrap().clone();
        let heights = |fill: &str| -> Vec<i32> {
            svg.split("<rect")
                .skip(1)
                .map(|e| e.split("/>").next().unwrap())
                .filter(|e| e.contains(&format!(r#"fill="{fill}""#)))
                .filter_map(|e| {
                    let v = |k: &str| -> Option<i32> {
                        let s = e.find(&format!(r#" {k}=""#))? + k.len() + 3;
                        e[s..s + e[s..].find('"')?].parse().ok()
                    };
                    let (y, h) = (v("y")?, v("height")?);
                    (y >= p.plot_px.top && y + h == p.plot_px.bottom()).then_some(h)
                })
                .collect()
        };
        let expect = |v: f64| (p.plot_px.bottom() as f64 - p.y.to_px(v)).round() as i32;
        // Within a pixel (both ends of a bar are rounded to pixels).
        let near = |got: Vec<i32>, want: [f64; 3]| {
            assert_eq!(got.len(), 3, "{got:?}");
            for (g, w) in got.iter().zip(want.map(expect)) {
                assert!((g - w).abs() <= 1, "{got:?} {want:?}");
            }
        };
        near(heights("#0072B2"), [4.0, 8.0, 6.0]);
        near(heights("#606060"), [2.0, 3.0, 4.0]);
        let five = [pins[0]; 5];
        let e = BudgetChart::new(3.6, [4.0, 8.0, 6.0], &five, size)
            .err()
            .unwrap();
        assert_eq!(e.field_error().unwrap().field, "overlays");
    }
}
