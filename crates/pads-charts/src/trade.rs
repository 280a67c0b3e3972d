//! A trade study's chart (`pads_core::analysis::trade`): with one varied input, the metric
//! against the input's values — one line per axis (roll, pitch, yaw) for σ and budget metrics,
//! the goal as a dashed line, the current design marked; with two, a heat map of the metric
//! (one axis, or the worst of the three) over the grid with the goal's pass/fail boundary drawn
//! and the current design marked; with three, one heat map per value of the third input (small
//! multiples, one colour scale). Points not computed yet are left blank, invalid ones hatched:
//! the page draws partial results as they arrive.
//!
//! [`TradeChart`] is laid out with [`crate::layout`] like every chart (caption, one legend band
//! holding the colour scale and the marks, the panels) and picks the design point under the
//! cursor ([`TradeChart::pick`]: its inputs and every metric, or its error).

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, MARGIN_PX, PanelSpec, RowSpec,
    TickMode, layout, required_height_px,
};
use crate::plot::{
    Area, BLUE, DrawResult, GREEN, GREY, INK, Mark, ORANGE, Pen, VERMILLION, draw_over, draw_under,
    fmt_num, render_figure,
};
use crate::ticks::{Tick, linear_ticks, log_ticks};
use crate::{ChartError, ChartSize};
use pads_core::analysis::trade::{PlanAxis, PointMetrics, PointOutcome, TradePlan, TradePoint};
use pads_core::error::ScenarioError;
use pads_core::scenario::trade::{FieldKind, Metric, TradeValue};
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

/// Which value of a per-axis metric a heat map shows.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct TradeChartOptions {
    /// The metric (one the study computed).
    pub metric: Metric,
    /// For a per-axis metric on a heat map: which axis (default: the worst). A 1-D chart draws
    /// all three. For `margin_arcsec` "worst" is the smallest margin.
    #[serde(default)]
    pub component: Component,
}

/// Why a point has no metrics, as the chart keeps it: the first field error of the point's
/// (what `trade()` returns flattened under `"error"`).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PointFailure {
    /// "validation", "no_user_catalog", "catalog" or "cancelled".
    #[serde(default)]
    pub kind: String,
    /// The field (document path).
    #[serde(default)]
    pub field: String,
    /// Its value.
    #[serde(default)]
    pub value: String,
    /// The allowed values.
    #[serde(default)]
    pub allowed: String,
    /// What is wrong.
    #[serde(default)]
    pub reason: String,
}

/// One point as the chart reads it: its index and metrics, or its error.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ChartPoint {
    /// Index in grid order.
    pub index: usize,
    /// Its metrics (absent: invalid point).
    #[serde(default)]
    pub metrics: Option<PointMetrics>,
    /// Why it has none.
    #[serde(default)]
    pub error: Option<PointFailure>,
}

impl From<&TradePoint> for ChartPoint {
    fn from(p: &TradePoint) -> Self {
        let (metrics, error) = match &p.outcome {
            PointOutcome::Metrics(m) => (Some(m.clone()), None),
            PointOutcome::Error(e) => (
                None,
                Some(PointFailure {
                    kind: e.kind.clone(),
                    field: e.first.field.clone(),
                    value: e.first.value.clone(),
                    allowed: e.first.allowed.clone(),
                    reason: e.first.reason.clone(),
                }),
            ),
        };
        Self {
            index: p.index,
            metrics,
            error,
        }
    }
}

/// One varied input of the point under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ReadoutInput {
    /// Document path.
    pub path: String,
    /// Label.
    pub label: String,
    /// Unit ("" for choices).
    pub unit: String,
    /// The point's value.
    pub value: TradeValue,
}

/// What the trade chart shows under the cursor: the design point there.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TradeReadout {
    /// The panel ("trade" for one input, "map-0"… for heat maps).
    pub panel: &'static str,
    /// The point's index in grid order.
    pub index: usize,
    /// Its value of each varied input.
    pub inputs: Vec<ReadoutInput>,
    /// "computed", "invalid" or "pending" (not computed yet).
    pub status: &'static str,
    /// Every metric the study computed for it.
    pub metrics: Option<PointMetrics>,
    /// Why it has none (an invalid point).
    pub error: Option<PointFailure>,
    /// The point's centre on the chart, pixels.
    pub x_px: f64,
    /// The point's centre on the chart, pixels.
    pub y_px: f64,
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
/// Most panels of a three-input chart.
pub const MAX_PANELS: usize = 12;
/// The panel ids of a heat-map chart (one per value of the third input).
const MAP_IDS: [&str; MAX_PANELS] = [
    "map-0", "map-1", "map-2", "map-3", "map-4", "map-5", "map-6", "map-7", "map-8", "map-9",
    "map-10", "map-11",
];
/// A filler panel (no frame, never picked) that keeps the last row of small multiples as wide
/// as the others.
const BLANK_ID: &str = "blank";
/// The tallest chart drawn for small multiples, pixels (the engine's height bound).
const MAX_HEIGHT_PX: i32 = 4000;
/// A small multiple is at least this wide, pixels (more panels per row only when they fit).
const MIN_PANEL_W_PX: i32 = 300;

fn data_error(field: &str, value: String, allowed: String, reason: &str) -> ChartError {
    ChartError::Data(ScenarioError::new(field, value, allowed, reason))
}

/// A typical trade chart's caption, legend and plot, for sizing ([`crate::size_for_width`]).
pub(crate) fn sample_spec() -> FigureSpec {
    let mut entries: Vec<LegendEntry> = ["2.0", "3.0", "4.0", "5.0", "6.0"]
        .iter()
        .enumerate()
        .map(|(i, l)| LegendEntry::new(*l, Mark::Region(viridis(i as f64 / 4.0), 1.0)))
        .collect();
    entries.push(LegendEntry::new("pass/fail boundary", Mark::Line(INK)));
    entries.push(LegendEntry::new("current design", Mark::Dot(VERMILLION)));
    entries.push(LegendEntry::new("invalid", Mark::Region(GREY, 0.6)));
    FigureSpec {
        caption: "Budget total (arcsec), worst axis over Gimbal freedom × Gyro white noise σ_v (12 of 400 points)".into(),
        blocks: vec![
            Block::Legend(entries),
            Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    MAP_IDS[0],
                    AxisSpec::linear(15.0, 95.0),
                    AxisSpec::linear(0.02, 0.4),
                    "Gimbal freedom, deg",
                    "Gyro white noise σ_v, arcsec/√s",
                )],
                weight: 1.0,
                min_plot_h: 200,
                plot_aspect: None,
            }),
        ],
    }
}

/// Whether an axis is drawn by the index of its values (names, or numbers not in strictly
/// increasing or decreasing order) rather than by the numbers.
fn by_index(axis: &PlanAxis) -> bool {
    if axis.kind == FieldKind::Choice {
        return true;
    }
    let v: Option<Vec<f64>> = axis.values.iter().map(TradeValue::number).collect();
    let Some(v) = v else { return true };
    let up = v.windows(2).all(|w| w[1] > w[0]);
    let down = v.windows(2).all(|w| w[1] < w[0]);
    !(up || down)
}

/// The position of an axis's value `i` on the chart: the number, or its index.
fn position(axis: &PlanAxis, i: usize) -> f64 {
    match (by_index(axis), &axis.values[i]) {
        (false, TradeValue::Number(v)) => *v,
        _ => i as f64,
    }
}

/// The position of the axis's current value, when it is one of the chart's.
fn current_position(axis: &PlanAxis) -> Option<f64> {
    match (by_index(axis), axis.current.as_ref()?) {
        (false, TradeValue::Number(v)) => Some(*v),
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

/// The cell of `v` between `edges` (ascending or descending), if inside.
fn cell_of(edges: &[f64], v: f64) -> Option<usize> {
    (0..edges.len() - 1).find(|&i| {
        let (a, b) = (edges[i].min(edges[i + 1]), edges[i].max(edges[i + 1]));
        v >= a && v <= b
    })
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

/// The axis of an input: its numbers (from `lo` to `hi`), or its names as category ticks.
fn input_axis(axis: &PlanAxis, lo: f64, hi: f64) -> AxisSpec {
    if by_index(axis) {
        let ticks = axis
            .values
            .iter()
            .enumerate()
            .map(|(i, v)| Tick {
                value: i as f64,
                label: Some(value_text(v)),
                major: true,
            })
            .collect();
        AxisSpec {
            ticks: TickMode::Named(ticks),
            ..AxisSpec::linear(lo, hi)
        }
    } else {
        AxisSpec::linear(lo, hi)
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

/// Whether values spanning `lo..hi` are drawn on a logarithmic scale: all positive and more
/// than a factor 30 apart (a few points of a narrow gimbal can be 100× worse than the rest).
fn log_scale(metric: Metric, lo: f64, hi: f64) -> bool {
    !matches!(metric, Metric::Pass | Metric::MarginArcsec) && lo > 0.0 && hi / lo > 30.0
}

/// The colour scale of a heat map: the metric's range over the computed points.
#[derive(Debug, Clone, Copy)]
struct ColourScale {
    lo: f64,
    hi: f64,
    log: bool,
    pass: bool,
}

impl ColourScale {
    fn colour(&self, v: f64) -> RGBColor {
        if self.pass {
            return if v >= 0.5 { GREEN } else { VERMILLION };
        }
        if self.hi <= self.lo {
            return viridis(0.5);
        }
        viridis(if self.log {
            (v / self.lo).ln() / (self.hi / self.lo).ln()
        } else {
            (v - self.lo) / (self.hi - self.lo)
        })
    }

    /// The legend of the scale: a swatch at each labelled tick within the range.
    fn entries(&self, any: bool) -> Vec<LegendEntry> {
        if self.pass {
            return vec![
                LegendEntry::new("pass", Mark::Region(GREEN, 1.0)),
                LegendEntry::new("fail", Mark::Region(VERMILLION, 1.0)),
            ];
        }
        if !any {
            return vec![];
        }
        if self.hi <= self.lo {
            let l = fmt_num(self.lo, 3);
            return vec![LegendEntry::new(l, Mark::Region(viridis(0.5), 1.0))];
        }
        let ticks = if self.log {
            log_ticks(self.lo, self.hi, 5)
        } else {
            linear_ticks(self.lo, self.hi, 5)
        };
        let mut out: Vec<LegendEntry> = ticks
            .iter()
            .filter(|t| t.value >= self.lo && t.value <= self.hi)
            .filter_map(|t| {
                let l = t.label.clone()?;
                Some(LegendEntry::new(l, Mark::Region(self.colour(t.value), 1.0)))
            })
            .collect();
        if out.len() < 2 {
            out = [self.lo, self.hi]
                .iter()
                .map(|&v| LegendEntry::new(fmt_num(v, 3), Mark::Region(self.colour(v), 1.0)))
                .collect();
        }
        out
    }
}

/// The boundary segments of one heat-map panel, data coordinates.
type Segments = Vec<[(f64, f64); 2]>;

/// What one input is drawn as.
enum Mode {
    /// One input: lines over "trade"; the x range and the y axis's reference line.
    Line {
        x: (f64, f64),
        y: (f64, f64),
        log: bool,
    },
    /// Two or three inputs: heat maps, one per panel, with their boundaries.
    Heat {
        scale: ColourScale,
        boundaries: Vec<Segments>,
    },
}

/// The trade chart, laid out.
pub struct TradeChart<'a> {
    plan: &'a TradePlan,
    /// Each grid point's chart point (none: not computed yet).
    grid: Vec<Option<&'a ChartPoint>>,
    options: TradeChartOptions,
    mode: Mode,
    fig: Figure,
}

impl<'a> TradeChart<'a> {
    /// The chart of `points` (any subset of the study's, in any order) of the study `plan`.
    pub fn new(
        plan: &'a TradePlan,
        points: &'a [ChartPoint],
        options: &TradeChartOptions,
        size: ChartSize,
    ) -> Result<Self, ChartError> {
        if !plan.metrics.contains(&options.metric) {
            let names = plan.metric_names();
            return Err(data_error(
                "options.metric",
                options.metric.name().into(),
                format!("a metric of the study: {}", names.join(", ")),
                "not computed by this study",
            ));
        }
        if plan.axes.is_empty()
            || plan.axes.len() > 3
            || plan.axes.iter().any(|a| a.values.is_empty())
        {
            return Err(data_error(
                "axes",
                format!("{} inputs", plan.axes.len()),
                "1 to 3 varied inputs, each with values".into(),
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
        let mut grid: Vec<Option<&ChartPoint>> = vec![None; plan.points];
        for p in points {
            grid[p.index] = Some(p);
        }
        let mut chart = Self {
            plan,
            grid,
            options: *options,
            mode: Mode::Heat {
                scale: ColourScale {
                    lo: 0.0,
                    hi: 1.0,
                    log: false,
                    pass: false,
                },
                boundaries: vec![],
            },
            fig: layout(
                &FigureSpec {
                    caption: String::new(),
                    blocks: vec![],
                },
                size.width_px,
                size.height_px,
            ),
        };
        let spec = if plan.axes.len() == 1 {
            chart.line_spec()
        } else {
            chart.heat_spec(size.width_px)
        };
        // Never cramped: at least the height its rows need (small multiples stack rows).
        let height_px = size
            .height_px
            .max(required_height_px(&spec, size.width_px as i32).min(MAX_HEIGHT_PX) as u32);
        chart.fig = layout(&spec, size.width_px, height_px);
        Ok(chart)
    }

    /// Where the caption, the legend and the panels are: "trade" (one input: input × metric),
    /// or "map-k" (input 1 × input 2 at the third input's value k), plus "blank" fillers.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| match &self.mode {
            Mode::Line { .. } => self.draw_line(root),
            Mode::Heat { .. } => self.draw_heat(root),
        })
    }

    /// The design point under the cursor (one input: the nearest value; heat maps: the cell);
    /// `None` outside the plots.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<TradeReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let x = p.x.from_px(x_px);
        let index = match &self.mode {
            Mode::Line { .. } => {
                let axis = &self.plan.axes[0];
                (0..axis.values.len()).min_by(|&a, &b| {
                    (position(axis, a) - x)
                        .abs()
                        .total_cmp(&(position(axis, b) - x).abs())
                })?
            }
            Mode::Heat { .. } => {
                let k = MAP_IDS.iter().position(|id| *id == p.id)?;
                let (ax, ay) = (&self.plan.axes[0], &self.plan.axes[1]);
                let i = cell_of(&edges(ax), x)?;
                let j = cell_of(&edges(ay), p.y.from_px(y_px))?;
                self.grid_index(i, j, k)
            }
        };
        Some(self.readout(p.id, index))
    }

    /// The readout of point `index` (its inputs, metrics or error, and where it is drawn).
    pub fn readout(&self, panel: &'static str, index: usize) -> TradeReadout {
        let idx = self.axis_indices(index);
        let inputs = self
            .plan
            .axes
            .iter()
            .zip(&idx)
            .map(|(a, &i)| ReadoutInput {
                path: a.path.clone(),
                label: a.label.clone(),
                unit: a.unit.clone(),
                value: a.values[i].clone(),
            })
            .collect();
        let point = self.grid.get(index).copied().flatten();
        let status = match point {
            None => "pending",
            Some(p) if p.metrics.is_some() => "computed",
            Some(_) => "invalid",
        };
        let (x_px, y_px) = match &self.mode {
            Mode::Line { .. } => {
                let p = self.fig.panel("trade");
                let y = self
                    .numbers(index)
                    .map(|v| v[0])
                    .unwrap_or((p.y.lo + p.y.hi) / 2.0);
                p.to_px(position(&self.plan.axes[0], idx[0]), y)
            }
            Mode::Heat { .. } => {
                let k = idx.get(2).copied().unwrap_or(0);
                let p = self.fig.panel(MAP_IDS[k]);
                p.to_px(
                    position(&self.plan.axes[0], idx[0]),
                    position(&self.plan.axes[1], idx[1]),
                )
            }
        };
        TradeReadout {
            panel,
            index,
            inputs,
            status,
            metrics: point.and_then(|p| p.metrics.clone()),
            error: point.and_then(|p| p.error.clone()),
            x_px,
            y_px,
        }
    }

    fn metric(&self) -> Metric {
        self.options.metric
    }

    /// The index of each axis's value at grid point `index` (row-major, the last axis fastest).
    fn axis_indices(&self, index: usize) -> Vec<usize> {
        let mut rest = index;
        let mut out = vec![0; self.plan.axes.len()];
        for (a, axis) in self.plan.axes.iter().enumerate().rev() {
            let n = axis.values.len();
            out[a] = rest % n;
            rest /= n;
        }
        out
    }

    /// The grid index of heat-map cell (i, j) in panel k.
    fn grid_index(&self, i: usize, j: usize, k: usize) -> usize {
        let ny = self.plan.axes[1].values.len();
        let nz = self.plan.axes.get(2).map_or(1, |a| a.values.len());
        (i * ny + j) * nz + k
    }

    fn metrics(&self, i: usize) -> Option<&PointMetrics> {
        self.grid[i]?.metrics.as_ref()
    }

    /// The numbers of the metric at point `i` (invalid or not computed: none).
    fn numbers(&self, i: usize) -> Option<Vec<f64>> {
        self.metrics(i)?.numbers(self.metric())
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
        let m = self.metrics(i)?;
        if let Some(margin) = m.margin_arcsec {
            return Some(margin.iter().copied().fold(f64::INFINITY, f64::min));
        }
        let total = m.budget_total_arcsec?;
        Some(self.plan.goal_arcsec? - total.iter().copied().fold(f64::NEG_INFINITY, f64::max))
    }

    fn invalid(&self, i: usize) -> bool {
        self.grid[i].is_some_and(|p| p.metrics.is_none())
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

    /// One input: the axes, the legend, and the mode (ranges) of the line chart.
    fn line_spec(&mut self) -> FigureSpec {
        let axis = &self.plan.axes[0];
        let n = axis.values.len();
        let (x0, x1) = if by_index(axis) {
            (-0.5, n as f64 - 0.5)
        } else {
            let e = edges(axis);
            let p0 = position(axis, 0).min(position(axis, n - 1));
            let p1 = position(axis, 0).max(position(axis, n - 1));
            let pad = if p1 > p0 {
                0.04 * (p1 - p0)
            } else {
                (e[1] - e[0]).abs() * 0.5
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
        let (y0, y1) = if pass {
            (-0.25, 1.25)
        } else if log {
            let (a, b) = (lo.log10(), hi.log10());
            (
                10f64.powf(a - 0.05 * (b - a)),
                10f64.powf(b + 0.1 * (b - a)),
            )
        } else {
            let lo = lo.min(0.0);
            let span = (hi - lo).max(1e-9);
            (
                if lo < 0.0 { lo - 0.08 * span } else { 0.0 },
                hi + 0.12 * span,
            )
        };
        let y_axis = if pass {
            AxisSpec {
                ticks: TickMode::Named(vec![
                    Tick {
                        value: 0.0,
                        label: Some("fail".into()),
                        major: true,
                    },
                    Tick {
                        value: 1.0,
                        label: Some("pass".into()),
                        major: true,
                    },
                ]),
                ..AxisSpec::linear(y0, y1)
            }
        } else if log {
            AxisSpec::log(y0, y1)
        } else {
            AxisSpec::linear(y0, y1)
        };
        let y_desc = if log {
            format!("{} — log scale", self.metric().label())
        } else {
            self.metric().label().to_string()
        };
        let mut entries: Vec<LegendEntry> = Vec::new();
        if let Some((_, label)) = self.reference() {
            entries.push(LegendEntry::new(label, Mark::Dashed(VERMILLION)));
        }
        if self.metric().per_axis() {
            for (name, colour) in AXES {
                entries.push(LegendEntry::new(name, Mark::Line(colour)));
            }
        }
        if (0..n).any(|i| self.invalid(i)) {
            entries.push(LegendEntry::new("invalid", Mark::Ring(GREY)));
        }
        if current_position(axis).is_some_and(|x| x >= x0 && x <= x1) {
            entries.push(LegendEntry::new("current design", Mark::Dashed(INK)));
        }
        let mut blocks = Vec::new();
        if !entries.is_empty() {
            blocks.push(Block::Legend(entries));
        }
        blocks.push(Block::Row(RowSpec {
            panels: vec![PanelSpec::new(
                "trade",
                input_axis(axis, x0, x1),
                y_axis,
                &axis_title(axis),
                &y_desc,
            )],
            weight: 1.0,
            min_plot_h: 200,
            plot_aspect: None,
        }));
        self.mode = Mode::Line {
            x: (x0, x1),
            y: (y0, y1),
            log,
        };
        FigureSpec {
            caption: self.caption(),
            blocks,
        }
    }

    /// Two or three inputs: the colour scale, the boundaries, the legend and the panels (one
    /// per value of the third input, as many to a row as are at least [`MIN_PANEL_W_PX`] wide).
    fn heat_spec(&mut self, width_px: u32) -> FigureSpec {
        let pass = self.metric() == Metric::Pass;
        let values: Vec<f64> = (0..self.plan.points)
            .filter_map(|i| self.scalar(i))
            .collect();
        let (lo, hi) = if values.is_empty() {
            (0.0, 1.0)
        } else {
            (
                values.iter().copied().fold(f64::INFINITY, f64::min),
                values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        let scale = ColourScale {
            lo,
            hi,
            log: log_scale(self.metric(), lo, hi),
            pass,
        };
        let (ax, ay) = (&self.plan.axes[0], &self.plan.axes[1]);
        let nz = self.plan.axes.get(2).map_or(1, |a| a.values.len());
        let boundaries: Vec<Segments> = (0..nz).map(|k| self.boundary(k)).collect();
        let (ex, ey) = (edges(ax), edges(ay));
        let (nx, ny) = (ax.values.len(), ay.values.len());
        let (xa, xb) = (ex[0].min(ex[nx]), ex[0].max(ex[nx]));
        let (ya, yb) = (ey[0].min(ey[ny]), ey[0].max(ey[ny]));
        let mut entries = scale.entries(!values.is_empty());
        if boundaries.iter().any(|b| !b.is_empty()) {
            entries.push(LegendEntry::new("pass/fail boundary", Mark::Line(INK)));
        }
        if (0..nz).any(|k| self.current_cell(k).is_some()) {
            entries.push(LegendEntry::new("current design", Mark::Dot(VERMILLION)));
        }
        if (0..self.plan.points).any(|i| self.invalid(i)) {
            entries.push(LegendEntry::new("invalid", Mark::Region(GREY, 0.6)));
        }
        let content_w = width_px as i32 - 2 * MARGIN_PX;
        let cols = ((content_w / MIN_PANEL_W_PX).max(1) as usize).min(nz);
        let rows = nz.div_ceil(cols);
        let mut blocks = Vec::new();
        if !entries.is_empty() {
            blocks.push(Block::Legend(entries));
        }
        for r in 0..rows {
            let mut panels = Vec::new();
            for c in 0..cols {
                let k = r * cols + c;
                if k >= nz {
                    let mut blank = PanelSpec::new(
                        BLANK_ID,
                        AxisSpec::bare(0.0, 1.0),
                        AxisSpec::bare(0.0, 1.0),
                        "",
                        "",
                    );
                    blank.frame = false;
                    panels.push(blank);
                    continue;
                }
                let x_desc = match self.plan.axes.get(2) {
                    Some(z) => format!(
                        "{} — at {} = {}",
                        axis_title(ax),
                        z.label,
                        value_text(&z.values[k])
                    ),
                    None => axis_title(ax),
                };
                panels.push(PanelSpec::new(
                    MAP_IDS[k],
                    input_axis(ax, xa, xb),
                    input_axis(ay, ya, yb),
                    &x_desc,
                    &axis_title(ay),
                ));
            }
            blocks.push(Block::Row(RowSpec {
                panels,
                weight: 1.0,
                min_plot_h: if nz > 1 { 150 } else { 200 },
                plot_aspect: None,
            }));
        }
        self.mode = Mode::Heat { scale, boundaries };
        let caption = if scale.log {
            format!("{} — log colour scale", self.caption())
        } else {
            self.caption()
        };
        FigureSpec { caption, blocks }
    }

    /// The current design's cell position in panel `k`, when it is on the chart.
    fn current_cell(&self, k: usize) -> Option<(f64, f64)> {
        let (ax, ay) = (&self.plan.axes[0], &self.plan.axes[1]);
        if let Some(z) = self.plan.axes.get(2) {
            if current_position(z) != Some(position(z, k)) {
                return None;
            }
        }
        let (x, y) = (current_position(ax)?, current_position(ay)?);
        let (ex, ey) = (edges(ax), edges(ay));
        (cell_of(&ex, x).is_some() && cell_of(&ey, y).is_some()).then_some((x, y))
    }

    /// The pass/fail boundary of panel `k`: marching squares on goal − worst total at the cell
    /// centres.
    fn boundary(&self, k: usize) -> Segments {
        let (ax, ay) = (&self.plan.axes[0], &self.plan.axes[1]);
        let (nx, ny) = (ax.values.len(), ay.values.len());
        let f = |i: usize, j: usize| self.goal_margin(self.grid_index(i, j, k));
        let mut segments = Vec::new();
        for i in 0..nx.saturating_sub(1) {
            for j in 0..ny.saturating_sub(1) {
                let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
                let v: Option<Vec<f64>> = corners.iter().map(|&(a, b)| f(a, b)).collect();
                let Some(v) = v else { continue };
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
        segments
    }

    /// One input: the metric against its values.
    fn draw_line(&self, root: &Area<'_>) -> DrawResult {
        let Mode::Line { x, y, log } = self.mode else {
            return Ok(());
        };
        let fig = &self.fig;
        draw_under(root, fig)?;
        let pen = Pen {
            area: root,
            panel: fig.panel("trade"),
        };
        let axis = &self.plan.axes[0];
        let n = axis.values.len();
        let pass = self.metric() == Metric::Pass;
        if let Some((r, _)) = self.reference() {
            pen.dashed((x.0, r), (x.1, r), VERMILLION.stroke_width(2))?;
        }
        let components = if self.metric().per_axis() { 3 } else { 1 };
        for k in 0..components {
            let colour = if components == 1 { BLUE } else { AXES[k].1 };
            // Lines between consecutive computed points; a gap at a missing or invalid one.
            let mut runs: Vec<Vec<(f64, f64)>> = vec![vec![]];
            for i in 0..n {
                match self.numbers(i) {
                    Some(v) => runs
                        .last_mut()
                        .expect("a run")
                        .push((position(axis, i), v[k])),
                    None => runs.push(vec![]),
                }
            }
            for r in runs.iter().filter(|r| !r.is_empty()) {
                if !pass {
                    pen.line(r.iter().copied(), colour.stroke_width(2))?;
                }
                pen.dots(
                    r.iter().copied().filter(|p| !pass || p.1 >= 0.5),
                    4,
                    colour.filled(),
                )?;
                if pass {
                    pen.dots(
                        r.iter().copied().filter(|p| p.1 < 0.5),
                        4,
                        VERMILLION.filled(),
                    )?;
                }
            }
        }
        let near_bottom = if log {
            y.0 * (y.1 / y.0).powf(0.04)
        } else {
            y.0 + 0.04 * (y.1 - y.0)
        };
        let invalid = (0..n)
            .filter(|&i| self.invalid(i))
            .map(|i| (position(axis, i), near_bottom));
        pen.dots(invalid, 5, GREY.stroke_width(2))?;
        if let Some(c) = current_position(axis).filter(|c| *c >= x.0 && *c <= x.1) {
            pen.dashed((c, y.0), (c, y.1), INK.stroke_width(1))?;
        }
        draw_over(root, fig)
    }

    /// Two or three inputs: heat maps (one per value of the third input).
    fn draw_heat(&self, root: &Area<'_>) -> DrawResult {
        let Mode::Heat { scale, boundaries } = &self.mode else {
            return Ok(());
        };
        let fig = &self.fig;
        draw_under(root, fig)?;
        let (ax, ay) = (&self.plan.axes[0], &self.plan.axes[1]);
        let (ex, ey) = (edges(ax), edges(ay));
        for (k, segments) in boundaries.iter().enumerate() {
            let pen = Pen {
                area: root,
                panel: fig.panel(MAP_IDS[k]),
            };
            for i in 0..ax.values.len() {
                for j in 0..ay.values.len() {
                    let p = self.grid_index(i, j, k);
                    let (a, b) = ((ex[i], ey[j]), (ex[i + 1], ey[j + 1]));
                    if let Some(v) = self.scalar(p) {
                        pen.rect(a, b, scale.colour(v).filled())?;
                    } else if self.invalid(p) {
                        pen.rect(a, b, GREY.mix(0.6).filled())?;
                        pen.line([a, b], WHITE.stroke_width(1))?;
                    }
                }
            }
            for s in segments {
                pen.line(s.iter().copied(), WHITE.stroke_width(5))?;
                pen.line(s.iter().copied(), INK.stroke_width(2))?;
            }
            if let Some(c) = self.current_cell(k) {
                pen.dots([c], 7, WHITE.filled())?;
                pen.dots([c], 5, VERMILLION.filled())?;
            }
        }
        draw_over(root, fig)
    }
}

/// The trade chart of `points` (any subset of the study's, in any order) of the study `plan`.
pub fn trade_chart_svg(
    plan: &TradePlan,
    points: &[ChartPoint],
    options: &TradeChartOptions,
    size: ChartSize,
) -> Result<String, ChartError> {
    TradeChart::new(plan, points, options, size)?.svg()
}

#[cfg(test)]
mod tests {
    //! The charts of synthetic studies: what is drawn for 1-D and 2-D plans (lines per axis,
    //! the goal, the current design, heat-map cells, the boundary between passing and failing
    //! cells), the refusals naming their field, and the pick (the point under the cursor is the
    //! one drawn there: its grid index, inputs and metrics, exactly as given).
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
            error: None,
        }
    }

    fn invalid(index: usize) -> ChartPoint {
        ChartPoint {
            index,
            metrics: None,
            error: Some(PointFailure {
                kind: "validation".into(),
                field: "tracker.gimbal_max_deg".into(),
                value: "100".into(),
                allowed: "-180 ≤ x ≤ 180 deg".into(),
                reason: "out of range".into(),
            }),
        }
    }

    const BUDGET: TradeChartOptions = TradeChartOptions {
        metric: Metric::BudgetTotalArcsec,
        component: Component::Max,
    };

    /// 1-D: three axis lines (one polyline each plus its legend swatch), the dashed goal, the
    /// current design's marker, an invalid point's ring, all named in the legend; a metric the
    /// study did not compute is refused naming `options.metric`.
    #[test]
    fn one_input_lines_goal_and_current_design() {
        let p = plan(vec![axis(
            "tracker.gimbal_freedom_deg",
            nums(&[20.0, 40.0, 60.0, 80.0]),
            Some(TradeValue::Number(45.0)),
        )]);
        let mut points: Vec<ChartPoint> = (0..3).map(|i| point(i, 5.0 - i as f64)).collect();
        points.push(invalid(3));
        let size = ChartSize::new(800.0, 450.0).unwrap();
        let svg = trade_chart_svg(&p, &points, &BUDGET, size).unwrap();
        for colour in ["#0072B2", "#009E73", "#E69F00"] {
            assert_eq!(
                svg.matches(&format!(r#"stroke="{colour}" stroke-width="2" points"#))
                    .count(),
                2,
                "{colour}: the data line and the legend swatch"
            );
        }
        let texts = crate::test_util::texts(&svg);
        for t in ["goal", "current design", "invalid", "roll", "pitch", "yaw"] {
            assert!(texts.iter().any(|x| x == t), "{t}: {texts:?}");
        }
        assert!(svg.contains("Budget total (arcsec) over tracker.gimbal_freedom_deg"));
        let mut p2 = p.clone();
        p2.metrics = vec![Metric::SightingsPerOrbit];
        let e = trade_chart_svg(&p2, &points, &BUDGET, size).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "options.metric");
    }

    /// 1-D pick: the cursor between 40 and 60 but nearer 60 reads point 2 with its metrics as
    /// given; over the invalid point its error; outside the plot nothing.
    #[test]
    fn one_input_pick() {
        let p = plan(vec![axis(
            "tracker.gimbal_freedom_deg",
            nums(&[20.0, 40.0, 60.0, 80.0]),
            None,
        )]);
        let mut points: Vec<ChartPoint> = (0..3).map(|i| point(i, 5.0 - i as f64)).collect();
        points.push(invalid(3));
        let chart =
            TradeChart::new(&p, &points, &BUDGET, ChartSize::new(800.0, 450.0).unwrap()).unwrap();
        let panel = chart.layout().panel("trade").unwrap().clone();
        let r = chart.pick(panel.x.to_px(53.0), panel.y.to_px(1.0)).unwrap();
        assert_eq!((r.index, r.status), (2, "computed"));
        assert_eq!(r.metrics, points[2].metrics);
        assert_eq!(r.inputs[0].value, TradeValue::Number(60.0));
        assert!((r.x_px - panel.x.to_px(60.0)).abs() < 1e-9);
        let r = chart.pick(panel.x.to_px(79.0), panel.y.to_px(1.0)).unwrap();
        assert_eq!((r.index, r.status), (3, "invalid"));
        assert_eq!(r.error.unwrap().field, "tracker.gimbal_max_deg");
        assert!(chart.pick(1.0, 1.0).is_none());
    }

    /// 2-D: one cell per computed point in the viridis scale, the boundary between cells that
    /// pass and cells that fail (drawn when both are present, not otherwise), the current
    /// design, the choice names as tick labels, the partial count in the caption.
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
        let size = ChartSize::new(900.0, 500.0).unwrap();
        let svg = trade_chart_svg(&p, &points, &BUDGET, size).unwrap();
        let texts = crate::test_util::texts(&svg);
        for t in ["pass/fail boundary", "current design", "a", "b"] {
            assert!(texts.iter().any(|x| x == t), "{t}: {texts:?}");
        }
        let passing: Vec<ChartPoint> = (0..3).map(|i| point(i, 1.0)).collect();
        let svg = trade_chart_svg(&p, &passing, &BUDGET, size).unwrap();
        assert!(!svg.contains("pass/fail boundary"));
        assert!(svg.contains("(3 of 6 points)"));
        let e = trade_chart_svg(&p, &[point(9, 1.0)], &BUDGET, size).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "points");
    }

    /// 2-D pick: the centre of every cell reads that cell's grid index (row-major, the second
    /// input fastest) and its inputs; a point not computed yet reads "pending".
    #[test]
    fn two_inputs_pick_every_cell() {
        let p = plan(vec![
            axis("x", nums(&[10.0, 20.0, 30.0]), None),
            axis("y", nums(&[0.5, 1.0]), None),
        ]);
        let points: Vec<ChartPoint> = (0..5).map(|i| point(i, 1.0 + i as f64)).collect();
        let chart =
            TradeChart::new(&p, &points, &BUDGET, ChartSize::new(900.0, 500.0).unwrap()).unwrap();
        let panel = chart.layout().panel("map-0").unwrap().clone();
        for (i, x) in [10.0, 20.0, 30.0].iter().enumerate() {
            for (j, y) in [0.5, 1.0].iter().enumerate() {
                let r = chart.pick(panel.x.to_px(*x), panel.y.to_px(*y)).unwrap();
                assert_eq!(r.index, i * 2 + j);
                assert_eq!(
                    r.inputs.iter().map(|v| v.value.clone()).collect::<Vec<_>>(),
                    nums(&[*x, *y])
                );
                if r.index < 5 {
                    assert_eq!(r.metrics, points[r.index].metrics);
                } else {
                    assert_eq!(r.status, "pending");
                }
            }
        }
    }

    /// 3-D: one panel per value of the third input, each named under its x axis; a pick in
    /// the third panel reads a point with the third value.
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
        let chart =
            TradeChart::new(&p, &points, &options, ChartSize::new(900.0, 600.0).unwrap()).unwrap();
        let svg = chart.svg().unwrap();
        for z in ["z = 5", "z = 6", "z = 7"] {
            assert!(svg.contains(z), "{z}");
        }
        let panel = chart.layout().panel("map-2").unwrap().clone();
        let r = chart.pick(panel.x.to_px(2.0), panel.y.to_px(1.0)).unwrap();
        // Cell (i, j) = (1, 0) of panel k = 2: (i·ny + j)·nz + k = (2 + 0)·3 + 2.
        assert_eq!(r.index, 8);
        assert_eq!(r.inputs[2].value, TradeValue::Number(7.0));
    }
}
