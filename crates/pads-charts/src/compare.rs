//! Tracker kinds compared on one scenario (`pads_core::analysis::compare`): the time-averaged attitude σ
//! per axis of each kind as grouped bars, the budget goal as a dashed line, and each kind's
//! measurements per orbit and largest gap under its group (wrapped to the group's width).
//! [`CompareChart`] picks the kind and bar under the cursor.

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LABEL_LINE_PX, LegendEntry, MARGIN_PX,
    PanelSpec, RowSpec, TICK_PX, layout, wrap_text,
};
use crate::plot::{
    Area, BLUE, DrawResult, GREEN, LABEL_SIZE, Mark, ORANGE, Pen, VERMILLION, draw_over,
    draw_under, fmt_num, px, render_figure, text,
};
use crate::{ChartError, ChartSize};
use pads_core::analysis::compare::{CompareResult, KindSummary};
use pads_core::error::ScenarioError;
use pads_core::tracker::kinds::TrackerKind;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::Serialize;

const AXES: [(&str, RGBColor); 3] = [("roll", BLUE), ("pitch", GREEN), ("yaw", ORANGE)];
/// Width of the three bars of a group, as a fraction of the group.
const BARS: f64 = 0.8;

/// The label of a tracker kind.
pub fn kind_label(kind: TrackerKind) -> &'static str {
    match kind {
        TrackerKind::SingleGimbal => "single-axis gimbal",
        TrackerKind::TwoAxis => "two-axis gimbal",
        TrackerKind::FixedHead => "fixed heads",
    }
}

/// What the comparison chart shows under the cursor: the kind of the group under it (and the
/// axis of the bar, if over one) with its figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CompareReadout {
    /// σ at the cursor's height, arcsec.
    pub cursor_sigma_arcsec: f64,
    /// The kind's label.
    pub label: &'static str,
    /// The axis whose bar is under the cursor ("roll", "pitch", "yaw").
    pub axis: Option<&'static str>,
    /// The kind's figures.
    pub kind: KindSummary,
}

/// The comparison chart, laid out.
pub struct CompareChart<'a> {
    r: &'a CompareResult,
    /// Each group's label lines.
    labels: Vec<Vec<String>>,
    fig: Figure,
}

fn group_lines(k: &KindSummary, width_px: i32) -> Vec<String> {
    let mut lines = wrap_text(kind_label(k.kind), width_px, LABEL_SIZE);
    lines.extend(wrap_text(
        &format!(
            "{} per orbit, gap ≤ {}°",
            k.sightings_per_orbit,
            fmt_num(k.max_gap_deg, 1)
        ),
        width_px,
        LABEL_SIZE,
    ));
    lines
}

fn spec(goal_arcsec: f64, groups: usize, top: f64, label_lines: i32) -> FigureSpec {
    let mut entries: Vec<LegendEntry> = AXES
        .iter()
        .map(|(name, colour)| LegendEntry::new(*name, Mark::Region(*colour, 1.0)))
        .collect();
    entries.push(LegendEntry::new("goal", Mark::Dashed(VERMILLION)));
    let mut panel = PanelSpec::new(
        "kinds",
        AxisSpec::bare(0.0, groups as f64),
        AxisSpec::linear(0.0, top),
        "",
        "mean 1σ, arcsec",
    );
    panel.extra_bottom_lines = label_lines;
    FigureSpec {
        caption: format!(
            "Tracker kinds on this scenario — mean attitude 1σ after settling, goal {}″",
            fmt_num(goal_arcsec, 2)
        ),
        blocks: vec![
            Block::Legend(entries),
            Block::Row(RowSpec {
                panels: vec![panel],
                weight: 1.0,
                min_plot_h: 180,
                plot_aspect: None,
            }),
        ],
    }
}

/// The layout of a typical comparison chart, for sizing.
pub(crate) fn sample_spec() -> FigureSpec {
    spec(3.6, 3, 10.0, 4)
}

/// Estimated width of a group's labels on a chart `width_px` wide with `groups` groups.
fn group_width_px(width_px: u32, groups: usize) -> i32 {
    ((width_px as i32 - 2 * MARGIN_PX - 80) / groups.max(1) as i32 - 6).max(40)
}

impl<'a> CompareChart<'a> {
    /// The chart of a result with at least one kind.
    pub fn new(r: &'a CompareResult, size: ChartSize) -> Result<Self, ChartError> {
        if r.kinds.is_empty()
            || !r.goal_arcsec.is_finite()
            || r.kinds.iter().any(|k| {
                k.mean_sigma_arcsec
                    .iter()
                    .any(|v| !v.is_finite() || *v < 0.0)
            })
        {
            return Err(ChartError::Data(ScenarioError::new(
                "kinds",
                format!("{} kinds", r.kinds.len()),
                "at least 1 kind with finite, non-negative σ",
                "nothing to chart",
            )));
        }
        let top = r
            .kinds
            .iter()
            .flat_map(|k| k.mean_sigma_arcsec)
            .fold(r.goal_arcsec, f64::max)
            .max(1e-6)
            * 1.2;
        let gw = group_width_px(size.width_px, r.kinds.len());
        let labels: Vec<Vec<String>> = r.kinds.iter().map(|k| group_lines(k, gw)).collect();
        let lines = labels.iter().map(Vec::len).max().unwrap_or(2) as i32;
        let spec = spec(r.goal_arcsec, r.kinds.len(), top, lines);
        Ok(Self {
            r,
            labels,
            fig: layout(&spec, size.width_px, size.height_px),
        })
    }

    /// Where the caption, legend and the panel ("kinds": group index 0…n × arcsec) are; group i
    /// spans x ∈ [i, i + 1].
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// The kind (and bar) under the cursor; `None` outside the plot.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<CompareReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let (x, y) = (p.x.from_px(x_px), p.y.from_px(y_px));
        let i = (x.floor().max(0.0) as usize).min(self.r.kinds.len() - 1);
        let k = &self.r.kinds[i];
        let f = (x - i as f64 - (1.0 - BARS) / 2.0) / (BARS / 3.0);
        let axis = (0.0..3.0)
            .contains(&f)
            .then(|| f.floor() as usize)
            .filter(|&a| y <= k.mean_sigma_arcsec[a])
            .map(|a| AXES[a].0);
        Some(CompareReadout {
            cursor_sigma_arcsec: y,
            label: kind_label(k.kind),
            axis,
            kind: k.clone(),
        })
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let fig = &self.fig;
        draw_under(root, fig)?;
        let p = fig.panel("kinds");
        let pen = Pen {
            area: root,
            panel: p,
        };
        let width = BARS / 3.0;
        for (i, k) in self.r.kinds.iter().enumerate() {
            for (a, (_, colour)) in AXES.iter().enumerate() {
                let x0 = i as f64 + (1.0 - BARS) / 2.0 + a as f64 * width;
                pen.rect(
                    (x0, 0.0),
                    (x0 + width * 0.9, k.mean_sigma_arcsec[a]),
                    colour.filled(),
                )?;
            }
            let (cx, _) = p.to_px(i as f64 + 0.5, 0.0);
            for (j, line) in self.labels[i].iter().enumerate() {
                text(
                    root,
                    line,
                    (
                        px(cx),
                        p.plot_px.bottom() + TICK_PX + j as i32 * LABEL_LINE_PX,
                    ),
                    LABEL_SIZE,
                    HPos::Center,
                    VPos::Top,
                )?;
            }
        }
        let n = self.r.kinds.len() as f64;
        pen.dashed(
            (0.0, self.r.goal_arcsec),
            (n, self.r.goal_arcsec),
            VERMILLION.stroke_width(2),
        )?;
        draw_over(root, fig)
    }
}

/// The comparison chart of a result with at least one kind.
pub fn compare_chart_svg(r: &CompareResult, size: ChartSize) -> Result<String, ChartError> {
    CompareChart::new(r, size)?.svg()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::analysis::compare::KindSummary;

    fn kind(kind: TrackerKind, sigma: [f64; 3]) -> KindSummary {
        KindSummary {
            kind,
            sightings_per_orbit: 104,
            max_gap_deg: 12.5,
            max_gap_s: 3000.0,
            mean_sigma_arcsec: sigma,
            rms_sigma_arcsec: sigma,
            max_pre_sigma_after_settle_arcsec: sigma,
            final_bias_sigma_deg_per_h: [0.001; 3],
            budget_total_arcsec: sigma,
            meets_goal: [true; 3],
            dense: None,
            rss_mean_sigma_arcsec: sigma.iter().map(|x| x * x).sum::<f64>().sqrt(),
            hardware: pads_core::hardware::totals(&[], 0),
            on_mass_frontier: true,
            on_power_frontier: true,
            notes: vec![],
        }
    }

    fn three_kinds() -> CompareResult {
        CompareResult {
            kinds: vec![
                kind(TrackerKind::SingleGimbal, [2.0, 3.0, 2.5]),
                kind(TrackerKind::TwoAxis, [1.5, 1.6, 1.7]),
                kind(TrackerKind::FixedHead, [0.8, 0.9, 1.0]),
            ],
            goal_arcsec: 3.6,
            notes: vec![],
        }
    }

    /// Three kinds: one bar per kind and axis (nine filled rectangles of the axis colours, plus
    /// the three legend swatches), each kind's label and figures, the goal in the caption; no
    /// kind is refused with the field name.
    #[test]
    fn draws_a_bar_per_kind_and_axis() {
        let r = three_kinds();
        let size = ChartSize::new(900.0, 450.0).unwrap();
        let svg = compare_chart_svg(&r, size).unwrap();
        assert!(svg.contains("goal 3.60″"), "{svg}");
        for label in ["single-axis gimbal", "two-axis gimbal", "fixed heads"] {
            assert!(svg.contains(label), "{label}");
        }
        assert_eq!(svg.matches("104 per orbit, gap ≤ 12.5°").count(), 3);
        for colour in ["#0072B2", "#009E73", "#E69F00"] {
            let bars = svg.matches(&format!(r#"fill="{colour}""#)).count();
            assert_eq!(bars, 4, "{colour}: three bars and a legend swatch");
        }
        let empty = CompareResult { kinds: vec![], ..r };
        let e = compare_chart_svg(&empty, size).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "kinds");
    }

    /// Pick: over the pitch bar of the second kind, its kind, axis and figures; above the bar
    /// the kind without an axis; at 320 px the group labels wrap and are all drawn.
    #[test]
    fn pick_gives_kind_and_bar() {
        let r = three_kinds();
        let chart = CompareChart::new(&r, ChartSize::new(900.0, 450.0).unwrap()).unwrap();
        let p = chart.layout().panels[0].clone();
        // Pitch bar of kind 1: x from 1 + 0.1 + 0.8/3 to + 0.9·0.8/3.
        let x = p.x.to_px(1.0 + 0.1 + 0.8 / 3.0 + 0.1);
        let pick = chart.pick(x, p.y.to_px(0.5)).unwrap();
        assert_eq!((pick.label, pick.axis), ("two-axis gimbal", Some("pitch")));
        assert_eq!(pick.kind, r.kinds[1]);
        let above = chart.pick(x, p.y.to_px(3.0)).unwrap();
        assert_eq!(above.axis, None);
        let narrow = compare_chart_svg(&r, ChartSize::new(320.0, 330.0).unwrap()).unwrap();
        let texts = crate::test_util::texts(&narrow);
        for word in ["single-axis", "two-axis", "fixed", "heads"] {
            assert!(texts.iter().any(|t| t.contains(word)), "{word}: {texts:?}");
        }
    }
}
