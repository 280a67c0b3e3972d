//! A trade study's chart (`pads_core::analysis::trade`): with one varied input, the metric
//! against the input's values — one line per axis (roll, pitch, yaw) for σ and budget metrics,
//! the goal as a dashed line, the current design marked; with two, a heat map of the metric
//! (one axis, or the worst of the three) over the grid with the goal's pass/fail boundary drawn
//! and the current design marked; with three, one heat map per value of the third input (small
//! multiples, one colour scale). Points not computed yet are left blank, invalid ones hatched:
//! the page draws partial results as they arrive.

use crate::plot::{
    Area, BLUE, CAPTION_SIZE, DrawResult, FONT, GREEN, GREY, INK, LABEL_SIZE, Mark, ORANGE,
    VERMILLION, fmt_num, legend, render,
};
use crate::{ChartError, ChartSize};
use pads_core::analysis::trade::{PlanAxis, PointMetrics, PointOutcome, TradePlan, TradePoint};
use pads_core::error::ScenarioError;
use pads_core::scenario::trade::{FieldKind, Metric, TradeValue};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::{Deserialize, Serialize};

/// Which value of a per-axis metric a heat map shows.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Component {
    /// The largest of the three axes (the one that decides pass or fail).
    #[default]
    Max,
    /// Roll.
    Roll,
    /// Pitch.
    Pitch,
    /// Yaw.
    Yaw,
}

impl Component {
    fn label(self) -> &'static str {
        match self {
            Self::Max => "worst axis",
            Self::Roll => "roll",
            Self::Pitch => "pitch",
            Self::Yaw => "yaw",
        }
    }
}

/// What to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TradeChartOptions {
    /// The metric (one the study computed).
    pub metric: Metric,
    /// For a per-axis metric on a heat map: which axis (default: the worst). A 1-D chart draws
    /// all three. For `margin_arcsec` "worst" is the smallest margin.
    #[serde(default)]
    pub component: Component,
}

/// One point as the chart reads it: its index and metrics (an error, or nothing yet: none).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChartPoint {
    /// Index in grid order.
    pub index: usize,
    /// Its metrics (absent: invalid point).
    #[serde(default)]
    pub metrics: Option<PointMetrics>,
}

impl From<&TradePoint> for ChartPoint {
    fn from(p: &TradePoint) -> Self {
        Self {
            index: p.index,
            metrics: match &p.outcome {
                PointOutcome::Metrics(m) => Some(m.clone()),
                PointOutcome::Error(_) => None,
            },
        }
    }
}

const AXES: [(&str, RGBColor); 3] = [("roll", BLUE), ("pitch", GREEN), ("yaw", ORANGE)];
/// Viridis at nine stops (perceptually uniform, colour-blind safe).
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];
const LIGHT: RGBColor = RGBColor(235, 235, 235);
/// Most panels of a three-input chart.
pub const MAX_PANELS: usize = 12;

fn data_error(field: &str, value: String, allowed: String, reason: &str) -> ChartError {
    ChartError::Data(ScenarioError::new(field, value, allowed, reason))
}

/// A typical trade chart's caption, legend and plot, for sizing ([`crate::size_for_width`]).
pub(crate) fn sample_spec() -> crate::layout::FigureSpec {
    use crate::layout::{AxisSpec, Block, FigureSpec, LegendEntry, PanelSpec, RowSpec};
    FigureSpec {
        caption: "Trade study — mean attitude 1σ (max of the axes), arcsec, over tracker.mag_limit × gyro.sigma_v_arcsec_per_sqrt_s".into(),
        blocks: vec![
            Block::Legend(vec![
                LegendEntry::new("goal", Mark::Dashed(VERMILLION)),
                LegendEntry::new("current design", Mark::Dot(VERMILLION)),
                LegendEntry::new("invalid", Mark::Region(GREY, 0.6)),
            ]),
            Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    "trade",
                    AxisSpec::linear(3.0, 6.0),
                    AxisSpec::linear(0.02, 0.4),
                    "tracker.mag_limit",
                    "gyro.sigma_v_arcsec_per_sqrt_s",
                )],
                weight: 1.0,
                min_plot_h: 200,
                plot_aspect: None,
            }),
        ],
    }
}

/// The trade chart of `points` (any subset of the study's, in any order) of the study `plan`.
pub fn trade_chart_svg(
    plan: &TradePlan,
    points: &[ChartPoint],
    options: &TradeChartOptions,
    size: ChartSize,
) -> Result<String, ChartError> {
    if !plan.metrics.contains(&options.metric) {
        let names: Vec<&str> = plan.metrics.iter().map(|m| m.name()).collect();
        return Err(data_error(
            "options.metric",
            options.metric.name().into(),
            format!("a metric of the study: {}", names.join(", ")),
            "not computed by this study",
        ));
    }
    if plan.axes.is_empty() || plan.axes.len() > 3 {
        return Err(data_error(
            "axes",
            format!("{} inputs", plan.axes.len()),
            "1 to 3 varied inputs".into(),
            "cannot chart",
        ));
    }
    if plan.axes.len() == 3 && plan.axes[2].values.len() > MAX_PANELS {
        return Err(data_error(
            "vary[2].values",
            format!("{} values", plan.axes[2].values.len()),
            format!("at most {MAX_PANELS} values of the third input (one panel each)"),
            "too many panels",
        ));
    }
    if let Some(p) = points.iter().find(|p| p.index >= plan.points) {
        return Err(data_error(
            "points",
            format!("index {}", p.index),
            format!("0 ≤ index < {}", plan.points),
            "not a point of the study",
        ));
    }
    // Each grid cell's metrics: None = not computed, Some(None) = invalid.
    let mut grid: Vec<Option<Option<&PointMetrics>>> = vec![None; plan.points];
    for p in points {
        grid[p.index] = Some(p.metrics.as_ref());
    }
    let chart = Chart {
        plan,
        grid,
        options,
    };
    render(size, |root| {
        if plan.axes.len() == 1 {
            chart.line(root)
        } else {
            chart.heat(root)
        }
    })
}

struct Chart<'a> {
    plan: &'a TradePlan,
    grid: Vec<Option<Option<&'a PointMetrics>>>,
    options: &'a TradeChartOptions,
}

/// The position of an axis's value `i` on the chart: the number, or the index of a name.
fn position(axis: &PlanAxis, i: usize) -> f64 {
    match (&axis.kind, &axis.values[i]) {
        (FieldKind::Number, TradeValue::Number(v)) => *v,
        _ => i as f64,
    }
}

/// The position of the axis's current value, when it is one of the chart's.
fn current_position(axis: &PlanAxis) -> Option<f64> {
    match (&axis.kind, axis.current.as_ref()?) {
        (FieldKind::Number, TradeValue::Number(v)) => Some(*v),
        (_, v) => axis.values.iter().position(|x| x == v).map(|i| i as f64),
    }
}

/// The cell edges of an axis: midway between positions, half a spacing beyond the ends.
fn edges(axis: &PlanAxis) -> Vec<f64> {
    let n = axis.values.len();
    let p: Vec<f64> = (0..n).map(|i| position(axis, i)).collect();
    if n == 1 {
        let h = if p[0] == 0.0 { 0.5 } else { 0.1 * p[0].abs() };
        return vec![p[0] - h, p[0] + h];
    }
    let mut e = Vec::with_capacity(n + 1);
    e.push(p[0] - 0.5 * (p[1] - p[0]));
    for w in p.windows(2) {
        e.push(0.5 * (w[0] + w[1]));
    }
    e.push(p[n - 1] + 0.5 * (p[n - 1] - p[n - 2]));
    e
}

fn axis_title(axis: &PlanAxis) -> String {
    if axis.unit.is_empty() || axis.unit == "—" {
        axis.label.clone()
    } else {
        format!("{}, {}", axis.label, axis.unit)
    }
}

fn value_text(v: &TradeValue) -> String {
    match v {
        TradeValue::Number(x) => {
            let s = fmt_num(*x, 6);
            let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
            if s.is_empty() { "0".into() } else { s }
        }
        TradeValue::Name(n) => n.clone(),
    }
}

fn tick_decimals(span: f64) -> usize {
    if span >= 50.0 {
        0
    } else if span >= 5.0 {
        1
    } else if span >= 0.5 {
        2
    } else if span >= 0.05 {
        3
    } else {
        4
    }
}

fn viridis(t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.5
    };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let mix = |p: u8, q: u8| (p as f64 + f * (q as f64 - p as f64)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

fn dashed_h(
    c: &mut ChartContext<
        '_,
        crate::backend::FixedMetricSvg<'_>,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    x0: f64,
    x1: f64,
    y: f64,
    colour: RGBColor,
) -> DrawResult {
    let n = 60;
    c.draw_series((0..n).step_by(2).map(|s| {
        let a = x0 + (x1 - x0) * s as f64 / n as f64;
        let b = x0 + (x1 - x0) * (s + 1) as f64 / n as f64;
        PathElement::new(vec![(a, y), (b, y)], colour.stroke_width(2))
    }))?;
    Ok(())
}

/// Whether values spanning `lo..hi` are drawn on a logarithmic scale: all positive and more
/// than a factor 30 apart (a few points of a narrow gimbal can be 100× worse than the rest).
fn log_scale(metric: Metric, lo: f64, hi: f64) -> bool {
    !matches!(metric, Metric::Pass | Metric::MarginArcsec) && lo > 0.0 && hi / lo > 30.0
}

/// A tick label of a logarithmic axis at log₁₀ value `t`: the value to 2 significant digits.
fn log_label(t: f64) -> String {
    let v = 10f64.powf(t);
    let magnitude = v.log10().floor() as i32;
    let decimals = (1 - magnitude).clamp(0, 8) as usize;
    fmt_num(v, decimals)
}

impl Chart<'_> {
    fn metric(&self) -> Metric {
        self.options.metric
    }

    /// The numbers of the metric at point `i` (invalid or not computed: none).
    fn numbers(&self, i: usize) -> Option<Vec<f64>> {
        self.grid[i].flatten()?.numbers(self.metric())
    }

    /// The heat map's value at point `i`.
    fn scalar(&self, i: usize) -> Option<f64> {
        let v = self.numbers(i)?;
        if v.len() == 1 {
            return Some(v[0]);
        }
        Some(match self.options.component {
            Component::Roll => v[0],
            Component::Pitch => v[1],
            Component::Yaw => v[2],
            Component::Max if self.metric() == Metric::MarginArcsec => {
                v.iter().copied().fold(f64::INFINITY, f64::min)
            }
            Component::Max => v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        })
    }

    /// Goal − worst budget total at point `i` (≥ 0: passes), when the point has its budget.
    fn goal_margin(&self, i: usize) -> Option<f64> {
        let m = self.grid[i].flatten()?;
        if let Some(margin) = m.margin_arcsec {
            return Some(margin.iter().copied().fold(f64::INFINITY, f64::min));
        }
        let total = m.budget_total_arcsec?;
        Some(self.plan.goal_arcsec? - total.iter().copied().fold(f64::NEG_INFINITY, f64::max))
    }

    fn invalid(&self, i: usize) -> bool {
        matches!(self.grid[i], Some(None))
    }

    /// The reference line of the metric: the goal for totals, zero for margins.
    fn reference(&self) -> Option<(f64, &'static str)> {
        match self.metric() {
            Metric::BudgetTotalArcsec => self.plan.goal_arcsec.map(|g| (g, "goal")),
            Metric::MarginArcsec => Some((0.0, "goal (zero margin)")),
            Metric::MeanSigmaArcsec | Metric::WorstSigmaArcsec | Metric::RssMeanSigmaArcsec => {
                self.plan.goal_arcsec.map(|g| (g, "budget goal"))
            }
            _ => None,
        }
    }

    fn caption(&self) -> String {
        let axes: Vec<&str> = self.plan.axes.iter().map(|a| a.label.as_str()).collect();
        let computed = self.grid.iter().filter(|g| g.is_some()).count();
        let of = if computed < self.plan.points {
            format!(" ({computed} of {} points)", self.plan.points)
        } else {
            String::new()
        };
        let what = if self.plan.axes.len() > 1 && self.metric().per_axis() {
            format!(
                "{}, {}",
                self.metric().label(),
                self.options.component.label()
            )
        } else {
            self.metric().label().to_string()
        };
        format!("{what} over {}{of}", axes.join(" × "))
    }

    /// One input: the metric against its values.
    fn line(&self, root: &Area<'_>) -> DrawResult {
        let axis = &self.plan.axes[0];
        let n = axis.values.len();
        let e = edges(axis);
        let choice = axis.kind == FieldKind::Choice;
        let (x0, x1) = if choice {
            (-0.5, n as f64 - 0.5)
        } else {
            let p0 = position(axis, 0).min(position(axis, n - 1));
            let p1 = position(axis, 0).max(position(axis, n - 1));
            let pad = if p1 > p0 {
                0.04 * (p1 - p0)
            } else {
                (e[1] - e[0]) * 0.5
            };
            (p0 - pad, p1 + pad)
        };
        let pass = self.metric() == Metric::Pass;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for i in 0..n {
            for v in self.numbers(i).unwrap_or_default() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        if let Some((r, _)) = self.reference() {
            lo = lo.min(r);
            hi = hi.max(r);
        }
        if !lo.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        let log = !pass && log_scale(self.metric(), lo, hi);
        // Values as drawn: log₁₀ on a logarithmic axis.
        let y_of = |v: f64| if log { v.log10() } else { v };
        let (y0, y1) = if pass {
            (-0.25, 1.25)
        } else if log {
            let (a, b) = (lo.log10(), hi.log10());
            (a - 0.05 * (b - a), b + 0.1 * (b - a))
        } else {
            let lo = lo.min(0.0);
            let span = (hi - lo).max(1e-9);
            (
                if lo < 0.0 { lo - 0.08 * span } else { 0.0 },
                hi + 0.12 * span,
            )
        };
        let (w, _) = root.dim_in_pixel();
        let (header, body) = root.split_vertically(56);
        header.draw(&Text::new(
            self.caption(),
            ((w / 2) as i32, 8),
            (FONT, CAPTION_SIZE)
                .into_font()
                .color(&INK)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))?;
        let mut c = ChartBuilder::on(&body)
            .margin(10)
            .margin_top(4)
            .margin_right(20)
            .x_label_area_size(if choice { 30 } else { 40 })
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        let xd = tick_decimals(x1 - x0);
        let yd = tick_decimals(y1 - y0);
        let x_fmt = |v: &f64| {
            if choice {
                String::new()
            } else {
                fmt_num(*v, xd)
            }
        };
        let y_fmt = |v: &f64| {
            if pass {
                match v.round() as i64 {
                    1 if (v - 1.0).abs() < 1e-9 => "pass".into(),
                    0 if v.abs() < 1e-9 => "fail".into(),
                    _ => String::new(),
                }
            } else if log {
                log_label(*v)
            } else {
                fmt_num(*v, yd)
            }
        };
        let y_desc = if log {
            format!("{} — log scale", self.metric().label())
        } else {
            self.metric().label().to_string()
        };
        let mut mesh = c.configure_mesh();
        mesh.y_desc(y_desc)
            .label_style((FONT, LABEL_SIZE))
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .light_line_style(LIGHT);
        if !choice {
            mesh.x_desc(axis_title(axis));
        }
        if pass {
            mesh.y_labels(7);
        }
        mesh.draw()?;
        if choice {
            let style = (FONT, LABEL_SIZE)
                .into_font()
                .color(&INK)
                .pos(Pos::new(HPos::Center, VPos::Top));
            for (i, v) in axis.values.iter().enumerate() {
                let (px, py) = c.backend_coord(&(i as f64, y0));
                body.draw(&Text::new(value_text(v), (px, py + 6), style.clone()))?;
            }
        }
        let mut entries: Vec<(String, Mark)> = Vec::new();
        if let Some((r, label)) = self.reference() {
            dashed_h(&mut c, x0, x1, y_of(r), VERMILLION)?;
            entries.push((label.into(), Mark::Dashed(VERMILLION)));
        }
        let components = if self.metric().per_axis() { 3 } else { 1 };
        for k in 0..components {
            let colour = if components == 1 { BLUE } else { AXES[k].1 };
            // Lines between consecutive computed points; a gap at a missing or invalid one.
            let mut run: Vec<(f64, f64)> = Vec::new();
            let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
            for i in 0..n {
                match self.numbers(i) {
                    Some(v) => run.push((position(axis, i), y_of(v[k]))),
                    None => runs.push(std::mem::take(&mut run)),
                }
            }
            runs.push(run);
            for r in runs.iter().filter(|r| !r.is_empty()) {
                if !pass {
                    c.draw_series(LineSeries::new(r.iter().copied(), colour.stroke_width(2)))?;
                }
                c.draw_series(r.iter().map(|&(x, y)| {
                    let fill = if pass && y < 0.5 { VERMILLION } else { colour };
                    Circle::new((x, y), 4, fill.filled())
                }))?;
            }
            if components == 3 {
                entries.push((AXES[k].0.into(), Mark::Line(colour)));
            }
        }
        let invalid: Vec<usize> = (0..n).filter(|&i| self.invalid(i)).collect();
        if !invalid.is_empty() {
            let y = y0 + 0.04 * (y1 - y0);
            c.draw_series(
                invalid
                    .iter()
                    .map(|&i| Cross::new((position(axis, i), y), 5, GREY.stroke_width(2))),
            )?;
            entries.push(("invalid".into(), Mark::Dot(GREY)));
        }
        if let Some(x) = current_position(axis) {
            if x >= x0 && x <= x1 {
                let n = 40;
                c.draw_series((0..n).step_by(2).map(|s| {
                    let a = y0 + (y1 - y0) * s as f64 / n as f64;
                    let b = y0 + (y1 - y0) * (s + 1) as f64 / n as f64;
                    PathElement::new(vec![(x, a), (x, b)], INK.stroke_width(1))
                }))?;
                entries.push(("current design".into(), Mark::Dashed(INK)));
            }
        }
        if !entries.is_empty() {
            legend(&header, w as i32 - 30, 34, &entries)?;
        }
        Ok(())
    }

    /// Two or three inputs: heat maps (one per value of the third input).
    fn heat(&self, root: &Area<'_>) -> DrawResult {
        let pass = self.metric() == Metric::Pass;
        let values: Vec<f64> = (0..self.plan.points)
            .filter_map(|i| self.scalar(i))
            .collect();
        let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (lo, hi) = if values.is_empty() {
            (0.0, 1.0)
        } else {
            (lo, hi)
        };
        let log = log_scale(self.metric(), lo, hi);
        let t = |v: f64| {
            if log {
                (v / lo).ln() / (hi / lo).ln()
            } else {
                (v - lo) / (hi - lo)
            }
        };
        let colour = |v: f64| {
            if pass {
                if v >= 0.5 { GREEN } else { VERMILLION }
            } else if hi > lo {
                viridis(t(v))
            } else {
                viridis(0.5)
            }
        };
        let (w, h) = root.dim_in_pixel();
        let caption_h = 34;
        let bar_w = 150;
        let (title, body) = root.split_vertically(caption_h);
        title.draw(&Text::new(
            self.caption(),
            ((w / 2) as i32, 8),
            (FONT, CAPTION_SIZE)
                .into_font()
                .color(&INK)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))?;
        let (maps, bar) = body.split_horizontally(w.saturating_sub(bar_w));
        let panels = if self.plan.axes.len() == 3 {
            self.plan.axes[2].values.len()
        } else {
            1
        };
        let cols = (panels as f64).sqrt().ceil() as usize;
        let rows = panels.div_ceil(cols);
        let areas = maps.split_evenly((rows, cols));
        let mut boundary = false;
        let mut current = false;
        let mut invalid = false;
        for (k, area) in areas.iter().enumerate().take(panels) {
            let (b, c, inv) = self.panel(area, k, panels > 1, &colour)?;
            boundary |= b;
            current |= c;
            invalid |= inv;
        }
        // The colour scale, and under it the marks' legend.
        let marks = [boundary, current, invalid].iter().filter(|&&b| b).count() as i32;
        let bar_top = 40i32;
        let bar_bottom = (h as i32 - caption_h - 40 - 40 * marks).max(bar_top + 40);
        let x = 14i32;
        let style = (FONT, LABEL_SIZE)
            .into_font()
            .color(&INK)
            .pos(Pos::new(HPos::Left, VPos::Center));
        if pass {
            for (j, (label, c)) in [("pass", GREEN), ("fail", VERMILLION)].iter().enumerate() {
                let y = bar_top + j as i32 * 26;
                bar.draw(&Rectangle::new([(x, y), (x + 18, y + 18)], c.filled()))?;
                bar.draw(&Text::new(
                    label.to_string(),
                    (x + 24, y + 9),
                    style.clone(),
                ))?;
            }
        } else {
            let steps = 48;
            let span = (bar_bottom - bar_top) as f64;
            for s in 0..steps {
                let y0 = bar_top + (span * s as f64 / steps as f64) as i32;
                let y1 = bar_top + (span * (s + 1) as f64 / steps as f64) as i32;
                let t = 1.0 - (s as f64 + 0.5) / steps as f64;
                bar.draw(&Rectangle::new(
                    [(x, y0), (x + 18, y1)],
                    viridis(t).filled(),
                ))?;
            }
            let label = |v: f64| {
                if log {
                    log_label(v.log10())
                } else {
                    fmt_num(v, tick_decimals((hi - lo).abs().max(1e-9)))
                }
            };
            bar.draw(&Text::new(label(hi), (x + 24, bar_top), style.clone()))?;
            bar.draw(&Text::new(label(lo), (x + 24, bar_bottom), style.clone()))?;
            if log {
                let mid = (lo * hi).sqrt();
                let y = (bar_top + bar_bottom) / 2;
                bar.draw(&Text::new(label(mid), (x + 24, y), style.clone()))?;
                bar.draw(&Text::new(
                    "log scale".to_string(),
                    (x, bar_bottom + 14),
                    style.clone(),
                ))?;
            }
            let unit = self.metric().label();
            let unit = unit
                .rsplit_once('(')
                .map(|(_, u)| u.trim_end_matches(')'))
                .unwrap_or("");
            bar.draw(&Text::new(
                unit.to_string(),
                (x, bar_top - 16),
                style.clone(),
            ))?;
        }
        let mut entries: Vec<(String, Mark)> = Vec::new();
        if boundary {
            entries.push((
                "pass/fail boundary".into(),
                Mark::Line(RGBColor(255, 255, 255)),
            ));
        }
        if current {
            entries.push(("current design".into(), Mark::Dot(VERMILLION)));
        }
        if invalid {
            entries.push(("invalid".into(), Mark::Region(GREY, 0.6)));
        }
        let mut y = bar_bottom + if log { 40 } else { 24 };
        for (label, mark) in entries {
            match mark {
                Mark::Line(_) => {
                    bar.draw(&PathElement::new(
                        vec![(x, y + 7), (x + 18, y + 7)],
                        INK.stroke_width(3),
                    ))?;
                }
                Mark::Dot(c) => {
                    bar.draw(&Circle::new((x + 9, y + 7), 5, c.filled()))?;
                }
                Mark::Region(c, a) => {
                    bar.draw(&Rectangle::new(
                        [(x, y), (x + 18, y + 14)],
                        c.mix(a).filled(),
                    ))?;
                }
                Mark::Dashed(_) | Mark::Ring(_) => {}
            }
            bar.draw(&Text::new(label, (x + 24, y + 7), style.clone()))?;
            y += 40;
        }
        Ok(())
    }

    /// One heat map: panel `k` (the third input's value k). Returns whether it drew the
    /// boundary, the current design and invalid cells.
    fn panel(
        &self,
        area: &Area<'_>,
        k: usize,
        titled: bool,
        colour: &dyn Fn(f64) -> RGBColor,
    ) -> Result<(bool, bool, bool), Box<dyn std::error::Error>> {
        let (ax, ay) = (&self.plan.axes[0], &self.plan.axes[1]);
        let (nx, ny) = (ax.values.len(), ay.values.len());
        let nz = self.plan.axes.get(2).map_or(1, |a| a.values.len());
        let index = |i: usize, j: usize| (i * ny + j) * nz + k;
        let (ex, ey) = (edges(ax), edges(ay));
        let (xa, xb) = (ex[0].min(ex[nx]), ex[0].max(ex[nx]));
        let (ya, yb) = (ey[0].min(ey[ny]), ey[0].max(ey[ny]));
        let mut b = ChartBuilder::on(area);
        b.margin(8)
            .x_label_area_size(if ax.kind == FieldKind::Choice { 28 } else { 40 })
            .y_label_area_size(if ay.kind == FieldKind::Choice { 90 } else { 64 });
        if titled {
            let z = &self.plan.axes[2];
            b.caption(
                format!("{} = {}", z.label, value_text(&z.values[k])),
                (FONT, LABEL_SIZE),
            );
        }
        let mut c = b.build_cartesian_2d(xa..xb, ya..yb)?;
        let (xd, yd) = (tick_decimals(xb - xa), tick_decimals(yb - ya));
        let x_fmt = |v: &f64| {
            if ax.kind == FieldKind::Choice {
                String::new()
            } else {
                fmt_num(*v, xd)
            }
        };
        let y_fmt = |v: &f64| {
            if ay.kind == FieldKind::Choice {
                String::new()
            } else {
                fmt_num(*v, yd)
            }
        };
        c.configure_mesh()
            .disable_mesh()
            .x_desc(axis_title(ax))
            .y_desc(axis_title(ay))
            .label_style((FONT, LABEL_SIZE))
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .draw()?;
        let mut invalid = false;
        for i in 0..nx {
            for j in 0..ny {
                let p = index(i, j);
                let rect = [(ex[i], ey[j]), (ex[i + 1], ey[j + 1])];
                if let Some(v) = self.scalar(p) {
                    c.draw_series(std::iter::once(Rectangle::new(rect, colour(v).filled())))?;
                } else if self.invalid(p) {
                    invalid = true;
                    c.draw_series(std::iter::once(Rectangle::new(
                        rect,
                        GREY.mix(0.6).filled(),
                    )))?;
                    c.draw_series(std::iter::once(PathElement::new(
                        vec![rect[0], rect[1]],
                        WHITE.stroke_width(1),
                    )))?;
                }
            }
        }
        let label_style = (FONT, LABEL_SIZE).into_font().color(&INK);
        if ax.kind == FieldKind::Choice {
            for (i, v) in ax.values.iter().enumerate() {
                let (px, py) = c.backend_coord(&(position(ax, i), ya));
                area.draw(&Text::new(
                    value_text(v),
                    (px, py + 6),
                    label_style.clone().pos(Pos::new(HPos::Center, VPos::Top)),
                ))?;
            }
        }
        if ay.kind == FieldKind::Choice {
            for (j, v) in ay.values.iter().enumerate() {
                let (px, py) = c.backend_coord(&(xa, position(ay, j)));
                area.draw(&Text::new(
                    value_text(v),
                    (px - 6, py),
                    label_style.clone().pos(Pos::new(HPos::Right, VPos::Center)),
                ))?;
            }
        }
        // The pass/fail boundary: marching squares on goal − worst total at the cell centres.
        let mut segments: Vec<[(f64, f64); 2]> = Vec::new();
        let f = |i: usize, j: usize| self.goal_margin(index(i, j));
        for i in 0..nx.saturating_sub(1) {
            for j in 0..ny.saturating_sub(1) {
                let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
                let v: Vec<Option<f64>> = corners.iter().map(|&(a, b)| f(a, b)).collect();
                if v.iter().any(|x| x.is_none()) {
                    continue;
                }
                let v: Vec<f64> = v.into_iter().flatten().collect();
                let pos = |(a, b): (usize, usize)| (position(ax, a), position(ay, b));
                let mut crossings = Vec::new();
                for e in 0..4 {
                    let (a, b) = (e, (e + 1) % 4);
                    if (v[a] >= 0.0) != (v[b] >= 0.0) {
                        let t = v[a] / (v[a] - v[b]);
                        let (pa, pb) = (pos(corners[a]), pos(corners[b]));
                        crossings.push((pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1)));
                    }
                }
                match crossings.len() {
                    2 => segments.push([crossings[0], crossings[1]]),
                    4 => {
                        segments.push([crossings[0], crossings[1]]);
                        segments.push([crossings[2], crossings[3]]);
                    }
                    _ => {}
                }
            }
        }
        for s in &segments {
            c.draw_series(std::iter::once(PathElement::new(
                s.to_vec(),
                WHITE.stroke_width(5),
            )))?;
            c.draw_series(std::iter::once(PathElement::new(
                s.to_vec(),
                INK.stroke_width(2),
            )))?;
        }
        let mut current = false;
        let z_current = match self.plan.axes.get(2) {
            Some(z) => current_position(z).is_some_and(|p| p == position(z, k)),
            None => true,
        };
        if let (Some(x), Some(y), true) = (current_position(ax), current_position(ay), z_current) {
            if x >= xa && x <= xb && y >= ya && y <= yb {
                c.draw_series(std::iter::once(Circle::new((x, y), 7, WHITE.filled())))?;
                c.draw_series(std::iter::once(Circle::new((x, y), 5, VERMILLION.filled())))?;
                current = true;
            }
        }
        Ok((!segments.is_empty(), current, invalid))
    }
}

#[cfg(test)]
mod tests {
    //! The charts of synthetic studies: what is drawn for 1-D and 2-D plans (lines per axis,
    //! the goal, the current design, heat-map cells, the boundary between passing and failing
    //! cells), and the refusals naming their field.
    use super::*;
    use pads_core::analysis::trade::PlanAxis;

    fn axis(path: &str, values: Vec<TradeValue>, current: Option<TradeValue>) -> PlanAxis {
        PlanAxis {
            path: path.into(),
            label: path.into(),
            unit: "deg".into(),
            kind: if matches!(values[0], TradeValue::Name(_)) {
                FieldKind::Choice
            } else {
                FieldKind::Number
            },
            values,
            schedule: true,
            current,
        }
    }

    fn nums(v: &[f64]) -> Vec<TradeValue> {
        v.iter().map(|&x| TradeValue::Number(x)).collect()
    }

    fn plan(axes: Vec<PlanAxis>) -> TradePlan {
        let shape: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
        TradePlan {
            points: shape.iter().product(),
            shape,
            axes,
            metrics: Metric::ALL.to_vec(),
            groups: vec![],
            goal_arcsec: Some(3.6),
            max_points: 100_000,
        }
    }

    fn point(index: usize, total: f64) -> ChartPoint {
        ChartPoint {
            index,
            metrics: Some(PointMetrics {
                budget_total_arcsec: Some([total, total * 1.2, total * 0.9]),
                margin_arcsec: Some([3.6 - total, 3.6 - total * 1.2, 3.6 - total * 0.9]),
                pass: Some(total * 1.2 <= 3.6),
                mean_sigma_arcsec: Some([total; 3]),
                ..PointMetrics::default()
            }),
        }
    }

    /// 1-D: three axis lines (one polyline each, one dot per point), the dashed goal, the
    /// current design's marker, an invalid point's cross.
    #[test]
    fn one_input_lines_goal_and_current_design() {
        let p = plan(vec![axis(
            "tracker.gimbal_freedom_deg",
            nums(&[20.0, 40.0, 60.0, 80.0]),
            Some(TradeValue::Number(45.0)),
        )]);
        let mut points: Vec<ChartPoint> = (0..3).map(|i| point(i, 5.0 - i as f64)).collect();
        points.push(ChartPoint {
            index: 3,
            metrics: None,
        });
        let options = TradeChartOptions {
            metric: Metric::BudgetTotalArcsec,
            component: Component::Max,
        };
        let svg =
            trade_chart_svg(&p, &points, &options, ChartSize::new(800.0, 450.0).unwrap()).unwrap();
        // Per axis colour: its line and its legend swatch.
        for colour in ["#0072B2", "#009E73", "#E69F00"] {
            assert_eq!(
                svg.matches(&format!(r#"stroke="{colour}" stroke-width="2" points"#))
                    .count(),
                2,
                "{colour}"
            );
        }
        assert!(svg.contains("goal") && svg.contains("current design") && svg.contains("invalid"));
        assert!(svg.contains("Budget total (arcsec) over tracker.gimbal_freedom_deg"));
        // A metric the study did not compute is refused.
        let mut p2 = p.clone();
        p2.metrics = vec![Metric::SightingsPerOrbit];
        let e = trade_chart_svg(
            &p2,
            &points,
            &options,
            ChartSize::new(800.0, 450.0).unwrap(),
        )
        .unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "options.metric");
    }

    /// 2-D: one cell per computed point in the viridis scale, the boundary between cells that
    /// pass and cells that fail (drawn when both are present, not otherwise), the current
    /// design, the partial count in the caption.
    #[test]
    fn two_inputs_heat_map_and_boundary() {
        let p = plan(vec![
            axis(
                "x",
                nums(&[10.0, 20.0, 30.0]),
                Some(TradeValue::Number(20.0)),
            ),
            axis(
                "gyro.preset",
                vec![TradeValue::Name("a".into()), TradeValue::Name("b".into())],
                Some(TradeValue::Name("b".into())),
            ),
        ]);
        let points: Vec<ChartPoint> = (0..6).map(|i| point(i, 1.0 + i as f64)).collect();
        let options = TradeChartOptions {
            metric: Metric::BudgetTotalArcsec,
            component: Component::Max,
        };
        let size = ChartSize::new(900.0, 500.0).unwrap();
        let svg = trade_chart_svg(&p, &points, &options, size).unwrap();
        assert!(svg.contains("pass/fail boundary"), "both sides present");
        assert!(svg.contains("current design"));
        assert!(
            svg.contains("\na\n") && svg.contains("\nb\n"),
            "choice labels"
        );
        // All passing: no boundary. Half the points: the caption says so.
        let passing: Vec<ChartPoint> = (0..3).map(|i| point(i, 1.0)).collect();
        let svg = trade_chart_svg(&p, &passing, &options, size).unwrap();
        assert!(!svg.contains("pass/fail boundary"));
        assert!(svg.contains("(3 of 6 points)"));
        let e = trade_chart_svg(&p, &[point(9, 1.0)], &options, size).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "points");
    }

    /// 3-D: one titled panel per value of the third input.
    #[test]
    fn three_inputs_small_multiples() {
        let p = plan(vec![
            axis("x", nums(&[1.0, 2.0]), None),
            axis("y", nums(&[1.0, 2.0]), None),
            axis("z", nums(&[5.0, 6.0, 7.0]), None),
        ]);
        let points: Vec<ChartPoint> = (0..12).map(|i| point(i, 1.0 + i as f64 * 0.3)).collect();
        let options = TradeChartOptions {
            metric: Metric::Pass,
            component: Component::Max,
        };
        let svg =
            trade_chart_svg(&p, &points, &options, ChartSize::new(900.0, 600.0).unwrap()).unwrap();
        for z in ["z = 5", "z = 6", "z = 7"] {
            assert!(svg.contains(z), "{z}");
        }
    }
}
