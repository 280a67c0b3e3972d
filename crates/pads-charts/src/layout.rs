//! Where everything of a chart goes, computed before anything is drawn: the caption (wrapped to
//! the width), the legends (rows of entries, wrapped to the width, each in its own band between
//! the caption and the plots, so a legend never covers a title or a plot), and the panels (plot
//! rectangles with their axis label areas, and the mapping of data to pixels).
//!
//! The [`ChartLayout`] of a chart is public: the page positions a crosshair or a readout with
//! it, and tests check from it that no legend overlaps a caption or a plot. Drawing and picking
//! use the same layout, so what `pick` reports is what is under the cursor.
//!
//! A chart is a vertical stack: the caption, then blocks — legends and rows of one or two panels.
//! Legend and caption heights follow from the text (fixed metrics, [`crate::backend`]); rows
//! share the rest of the height by weight. Each panel's y tick labels set its left label area
//! (the same for every full-width row, so stacked plots line up); its x ticks follow from the
//! plot width.

use crate::backend::{text_height_px, text_width_px};
use crate::plot::{CAPTION_SIZE, LABEL_SIZE, Mark};
use crate::ticks::{Tick, degree_ticks, linear_ticks, log_ticks};
use serde::Serialize;

/// Margin around the chart, pixels.
pub const MARGIN_PX: i32 = 8;
/// Height of a caption line, pixels.
pub const CAPTION_LINE_PX: i32 = 18;
/// Height of a line of label text (legend rows, tick labels, axis descriptions), pixels.
pub const LABEL_LINE_PX: i32 = 15;
/// Length of a tick mark, pixels.
pub const TICK_PX: i32 = 5;
/// Space right of a plot for the half of its last x tick label, pixels.
const RIGHT_PAD_PX: i32 = 14;
/// Space above a plot for the half of its top y tick label, pixels.
const TOP_PAD_PX: i32 = 8;
/// Gap between two side-by-side panels, pixels.
const COLUMN_GAP_PX: i32 = 16;
/// Legend swatch width, gap to its text, and spacing between entries, pixels.
pub(crate) const SWATCH_PX: i32 = 18;
pub(crate) const SWATCH_GAP_PX: i32 = 6;
const ENTRY_SPACING_PX: i32 = 14;
/// A plot is never given less than this height or width, pixels (a chart asked for less room
/// than its text needs still draws; what does not fit is cut at the bottom edge).
const MIN_PLOT_PX: i32 = 10;
/// Vertical room per y tick label, pixels.
const Y_LABEL_SPACING_PX: i32 = 28;
/// Horizontal gap between x tick labels, pixels.
const X_LABEL_GAP_PX: i32 = 12;
/// The x description wraps at the column width less this (a typical label area), pixels.
const X_DESC_INSET_PX: i32 = 70;
/// At most this many lines of a y description (the rest runs past the plot's height).
const MAX_Y_DESC_LINES: usize = 3;

/// A rectangle in SVG pixels (origin at the top left, y down).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct RectPx {
    /// Left edge.
    pub left: i32,
    /// Top edge.
    pub top: i32,
    /// Width.
    pub width: i32,
    /// Height.
    pub height: i32,
}

impl RectPx {
    /// A rectangle from its edges.
    pub fn from_edges(left: i32, top: i32, right: i32, bottom: i32) -> Self {
        Self {
            left,
            top,
            width: right - left,
            height: bottom - top,
        }
    }
    /// Right edge.
    pub fn right(&self) -> i32 {
        self.left + self.width
    }
    /// Bottom edge.
    pub fn bottom(&self) -> i32 {
        self.top + self.height
    }
    /// Whether the two rectangles share interior points (touching edges do not count).
    pub fn intersects(&self, other: &RectPx) -> bool {
        self.left < other.right()
            && other.left < self.right()
            && self.top < other.bottom()
            && other.top < self.bottom()
    }
    /// Whether the point lies inside or on the edge.
    pub fn contains(&self, x_px: f64, y_px: f64) -> bool {
        x_px >= self.left as f64
            && x_px <= self.right() as f64
            && y_px >= self.top as f64
            && y_px <= self.bottom() as f64
    }
    /// The smallest rectangle holding both.
    pub fn union(&self, other: &RectPx) -> RectPx {
        RectPx::from_edges(
            self.left.min(other.left),
            self.top.min(other.top),
            self.right().max(other.right()),
            self.bottom().max(other.bottom()),
        )
    }
}

/// How an axis maps data to pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Scale {
    /// px = px_at_lo + (v − lo)/(hi − lo)·(px_at_hi − px_at_lo).
    Linear,
    /// The same in log₁₀ v.
    Log10,
}

/// The mapping of one axis: data values `lo`…`hi` to pixels `px_at_lo`…`px_at_hi` (x: left to
/// right; y: bottom to top, so `px_at_lo` > `px_at_hi`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct AxisMap {
    /// Data value at `px_at_lo`.
    pub lo: f64,
    /// Data value at `px_at_hi`.
    pub hi: f64,
    /// Linear or logarithmic.
    pub scale: Scale,
    /// Pixel of `lo`.
    pub px_at_lo: f64,
    /// Pixel of `hi`.
    pub px_at_hi: f64,
}

impl AxisMap {
    fn unit(&self, v: f64) -> f64 {
        match self.scale {
            Scale::Linear => (v - self.lo) / (self.hi - self.lo),
            Scale::Log10 => (v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10()),
        }
    }
    /// Pixel of a data value (NaN for a non-positive value on a log axis).
    pub fn to_px(&self, v: f64) -> f64 {
        if self.scale == Scale::Log10 && v <= 0.0 {
            return f64::NAN;
        }
        self.px_at_lo + self.unit(v) * (self.px_at_hi - self.px_at_lo)
    }
    /// [`AxisMap::to_px`] as a function with the range's logarithms taken once (the same
    /// arithmetic, for mapping many points).
    pub(crate) fn mapper(&self) -> impl Fn(f64) -> f64 + use<> {
        let (px0, span) = (self.px_at_lo, self.px_at_hi - self.px_at_lo);
        let log = self.scale == Scale::Log10;
        let (lo, hi) = if log {
            (self.lo.log10(), self.hi.log10())
        } else {
            (self.lo, self.hi)
        };
        move |v: f64| {
            if log && v <= 0.0 {
                return f64::NAN;
            }
            let x = if log { v.log10() } else { v };
            px0 + (x - lo) / (hi - lo) * span
        }
    }
    /// Data value at a pixel (the inverse of [`AxisMap::to_px`]).
    pub fn from_px(&self, px: f64) -> f64 {
        let u = (px - self.px_at_lo) / (self.px_at_hi - self.px_at_lo);
        match self.scale {
            Scale::Linear => self.lo + u * (self.hi - self.lo),
            Scale::Log10 => 10f64.powf(self.lo.log10() + u * (self.hi.log10() - self.lo.log10())),
        }
    }
}

/// One panel: its plot rectangle and axis mappings.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PanelLayout {
    /// Which panel of the chart ("sightings", "histogram", "attitude", "bias", …).
    pub id: &'static str,
    /// The plot area (inside the axes).
    pub plot_px: RectPx,
    /// The x axis.
    pub x: AxisMap,
    /// The y axis.
    pub y: AxisMap,
}

impl PanelLayout {
    /// Pixel of a data point.
    pub fn to_px(&self, x: f64, y: f64) -> (f64, f64) {
        (self.x.to_px(x), self.y.to_px(y))
    }
}

/// The layout of a chart: where its caption, legends and panels are.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ChartLayout {
    /// Chart width, pixels.
    pub width_px: u32,
    /// Chart height, pixels.
    pub height_px: u32,
    /// Bounding box of the caption's lines.
    pub caption_px: Option<RectPx>,
    /// Bounding box of each legend.
    pub legends_px: Vec<RectPx>,
    /// The panels, top to bottom (left to right within a row).
    pub panels: Vec<PanelLayout>,
}

impl ChartLayout {
    /// The panel whose plot area holds the point, if any.
    pub fn panel_at(&self, x_px: f64, y_px: f64) -> Option<&PanelLayout> {
        self.panels.iter().find(|p| p.plot_px.contains(x_px, y_px))
    }
    /// The panel of an id.
    pub fn panel(&self, id: &str) -> Option<&PanelLayout> {
        self.panels.iter().find(|p| p.id == id)
    }
}

// ---------- the figure builder (crate-internal) ----------

/// A legend entry.
#[derive(Debug, Clone)]
pub(crate) struct LegendEntry {
    pub label: String,
    pub mark: Mark,
}

impl LegendEntry {
    pub fn new(label: impl Into<String>, mark: Mark) -> Self {
        Self {
            label: label.into(),
            mark,
        }
    }
}

/// How an axis is ticked.
#[derive(Debug, Clone)]
pub(crate) enum TickMode {
    /// Linear or log ticks from [`crate::ticks`].
    Auto,
    /// Angle ticks (10°, 15°, 30°, 45°, … steps) on a linear axis.
    Degrees,
    /// No ticks, labels or grid (the chart draws its own).
    None,
    /// These ticks (a category axis: one labelled tick per name).
    Named(Vec<Tick>),
}

/// One axis of a panel.
#[derive(Debug, Clone)]
pub(crate) struct AxisSpec {
    pub lo: f64,
    pub hi: f64,
    pub scale: Scale,
    pub ticks: TickMode,
}

impl AxisSpec {
    pub fn linear(lo: f64, hi: f64) -> Self {
        Self {
            lo,
            hi,
            scale: Scale::Linear,
            ticks: TickMode::Auto,
        }
    }
    pub fn log(lo: f64, hi: f64) -> Self {
        Self {
            lo,
            hi,
            scale: Scale::Log10,
            ticks: TickMode::Auto,
        }
    }
    pub fn degrees(lo: f64, hi: f64) -> Self {
        Self {
            lo,
            hi,
            scale: Scale::Linear,
            ticks: TickMode::Degrees,
        }
    }
    pub fn bare(lo: f64, hi: f64) -> Self {
        Self {
            lo,
            hi,
            scale: Scale::Linear,
            ticks: TickMode::None,
        }
    }
    fn ticks(&self, max_labels: usize) -> Vec<Tick> {
        match (&self.ticks, self.scale) {
            (TickMode::None, _) => vec![],
            (TickMode::Named(t), _) => t.clone(),
            (TickMode::Degrees, _) => degree_ticks(self.lo, self.hi, max_labels),
            (TickMode::Auto, Scale::Linear) => linear_ticks(self.lo, self.hi, max_labels),
            (TickMode::Auto, Scale::Log10) => log_ticks(self.lo, self.hi, max_labels),
        }
    }
}

/// One panel.
#[derive(Debug, Clone)]
pub(crate) struct PanelSpec {
    pub id: &'static str,
    pub x: AxisSpec,
    pub y: AxisSpec,
    pub x_desc: String,
    pub y_desc: String,
    /// Whether the x tick labels are drawn (off when the panel below shares the axis).
    pub x_labels: bool,
    /// Extra lines of text under the x axis (category labels).
    pub extra_bottom_lines: i32,
    /// Whether the plot gets a frame and grid.
    pub frame: bool,
}

impl PanelSpec {
    pub fn new(id: &'static str, x: AxisSpec, y: AxisSpec, x_desc: &str, y_desc: &str) -> Self {
        Self {
            id,
            x,
            y,
            x_desc: x_desc.into(),
            y_desc: y_desc.into(),
            x_labels: true,
            extra_bottom_lines: 0,
            frame: true,
        }
    }
    /// The x description's lines in a column `col_w` wide.
    fn x_desc_lines(&self, col_w: i32) -> Vec<String> {
        wrap_text(&self.x_desc, col_w - X_DESC_INSET_PX, LABEL_SIZE)
    }
    fn bottom_area_px(&self, col_w: i32) -> i32 {
        let mut h = 0;
        if self.x_labels && !matches!(self.x.ticks, TickMode::None) {
            h += TICK_PX + 2 + LABEL_LINE_PX;
        }
        h += self.extra_bottom_lines * LABEL_LINE_PX;
        let lines = self.x_desc_lines(col_w).len() as i32;
        if lines > 0 {
            h += lines * LABEL_LINE_PX + 2;
        }
        h + 4
    }
}

/// A row of panels side by side.
#[derive(Debug, Clone)]
pub(crate) struct RowSpec {
    pub panels: Vec<PanelSpec>,
    /// Share of the free height.
    pub weight: f64,
    /// The plot height below which the chart is cramped ([`crate::size_for_width`] keeps above).
    pub min_plot_h: i32,
    /// The plot height / width ratio [`crate::size_for_width`] aims for, if any.
    pub plot_aspect: Option<f64>,
}

/// A block of the stack.
#[derive(Debug, Clone)]
pub(crate) enum Block {
    Legend(Vec<LegendEntry>),
    Row(RowSpec),
}

/// A chart's text and panels, before layout.
#[derive(Debug, Clone)]
pub(crate) struct FigureSpec {
    pub caption: String,
    pub blocks: Vec<Block>,
}

/// A legend entry placed: swatch at (x, y), text lines from x + swatch + gap.
#[derive(Debug, Clone)]
pub(crate) struct PlacedEntry {
    pub x: i32,
    pub y: i32,
    pub lines: Vec<String>,
    pub mark: Mark,
}

/// A panel's axes as drawn.
#[derive(Debug, Clone)]
pub(crate) struct PanelFrame {
    pub x_ticks: Vec<Tick>,
    pub y_ticks: Vec<Tick>,
    /// Lines of the x description, top to bottom.
    pub x_desc: Vec<String>,
    /// Lines of the y description (rotated), left to right.
    pub y_desc: Vec<String>,
    pub x_labels: bool,
    pub frame: bool,
    /// Left edge of the panel's label area (the y description's column).
    pub outer_left: i32,
    /// Top of the panel's bottom area (= plot bottom).
    pub x_desc_y: i32,
}

/// A chart laid out: the public layout and what drawing needs besides.
#[derive(Debug, Clone)]
pub(crate) struct Figure {
    pub layout: ChartLayout,
    /// Caption lines and their top y (centred on the chart).
    pub caption: Vec<(String, i32)>,
    pub legends: Vec<Vec<PlacedEntry>>,
    pub frames: Vec<PanelFrame>,
}

impl Figure {
    /// The panel layout of an id (the charts' own ids: present by construction).
    pub fn panel(&self, id: &str) -> &PanelLayout {
        self.layout
            .panel(id)
            .unwrap_or_else(|| &self.layout.panels[0])
    }
}

/// Width to reserve for `text` at font size `size`: the fixed metrics' estimate plus 15 % (the
/// metrics are a typical face's; a browser's or rsvg's sans-serif may be wider).
pub(crate) fn safe_width(text: &str, size: f64) -> i32 {
    (text_width_px(text, size) as f64 * 1.15).ceil() as i32
}

/// Greedy word wrap of `text` to `width_px` at font size `size`.
pub(crate) fn wrap_text(text: &str, width_px: i32, size: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut cur = String::new();
    for word in text.split(' ').filter(|w| !w.is_empty()) {
        let candidate = if cur.is_empty() {
            word.to_string()
        } else {
            format!("{cur} {word}")
        };
        if cur.is_empty() || safe_width(&candidate, size) <= width_px {
            cur = candidate;
        } else {
            lines.push(std::mem::take(&mut cur));
            cur = word.to_string();
        }
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

/// Lays the entries out in rows of at most `width_px`, each row right-aligned at `right_px`,
/// starting at `top_px`. Returns the entries and the height used.
fn place_legend(
    entries: &[LegendEntry],
    right_px: i32,
    top_px: i32,
    width_px: i32,
) -> (Vec<PlacedEntry>, i32) {
    let text_room = width_px - SWATCH_PX - SWATCH_GAP_PX;
    let items: Vec<(Vec<String>, i32)> = entries
        .iter()
        .map(|e| {
            let lines = if safe_width(&e.label, LABEL_SIZE) <= text_room {
                vec![e.label.clone()]
            } else {
                wrap_text(&e.label, text_room, LABEL_SIZE)
            };
            let w = lines
                .iter()
                .map(|l| safe_width(l, LABEL_SIZE))
                .max()
                .unwrap_or(0)
                + SWATCH_PX
                + SWATCH_GAP_PX;
            (lines, w)
        })
        .collect();
    // Rows of item indices.
    let mut rows: Vec<Vec<usize>> = Vec::new();
    let mut row_w = 0;
    for (i, (_, w)) in items.iter().enumerate() {
        let needed = if rows.last().is_none_or(|r| r.is_empty()) {
            *w
        } else {
            row_w + ENTRY_SPACING_PX + w
        };
        if rows.is_empty() || needed > width_px {
            rows.push(vec![i]);
            row_w = *w;
        } else {
            rows.last_mut().expect("a row").push(i);
            row_w = needed;
        }
    }
    let mut placed = Vec::new();
    let mut y = top_px;
    for row in rows {
        let total: i32 = row.iter().map(|&i| items[i].1).sum::<i32>()
            + ENTRY_SPACING_PX * (row.len() as i32 - 1);
        let lines = row.iter().map(|&i| items[i].0.len()).max().unwrap_or(1) as i32;
        let mut x = right_px - total;
        for &i in &row {
            placed.push(PlacedEntry {
                x,
                y,
                lines: items[i].0.clone(),
                mark: entries[i].mark,
            });
            x += items[i].1 + ENTRY_SPACING_PX;
        }
        y += lines * LABEL_LINE_PX;
    }
    (placed, y - top_px)
}

/// Bounding box of placed legend entries.
fn legend_box(entries: &[PlacedEntry]) -> Option<RectPx> {
    entries
        .iter()
        .map(|e| {
            let w = e
                .lines
                .iter()
                .map(|l| safe_width(l, LABEL_SIZE))
                .max()
                .unwrap_or(0);
            RectPx {
                left: e.x,
                top: e.y,
                width: SWATCH_PX + SWATCH_GAP_PX + w,
                height: e.lines.len() as i32 * LABEL_LINE_PX,
            }
        })
        .reduce(|a, b| a.union(&b))
}

/// The y description's lines along a plot `plot_h` high.
fn y_desc_lines(p: &PanelSpec, plot_h: i32) -> Vec<String> {
    let mut lines = wrap_text(&p.y_desc, plot_h, LABEL_SIZE);
    if lines.len() > MAX_Y_DESC_LINES {
        let rest = lines.split_off(MAX_Y_DESC_LINES - 1).join(" ");
        lines.push(rest);
    }
    lines
}

/// Width of the label area left of a plot with these y ticks and description lines.
fn left_area_px(y_desc_lines: usize, y_ticks: &[Tick]) -> i32 {
    let labels = y_ticks
        .iter()
        .filter_map(|t| t.label.as_deref())
        .map(|l| safe_width(l, LABEL_SIZE))
        .max();
    let mut w = 4;
    if let Some(l) = labels {
        w += l + TICK_PX + 4;
    }
    w + y_desc_lines as i32 * LABEL_LINE_PX + if y_desc_lines > 0 { 2 } else { 0 }
}

/// Ticks for an x axis of `width_px`: as many labels as fit side by side (neighbouring
/// labels at least [`X_LABEL_GAP_PX`] apart at their positions on the axis).
fn x_ticks_for(axis: &AxisSpec, width_px: i32) -> Vec<Tick> {
    let map = AxisMap {
        lo: axis.lo,
        hi: axis.hi,
        scale: axis.scale,
        px_at_lo: 0.0,
        px_at_hi: width_px as f64,
    };
    let mut n = (width_px / 40).clamp(2, 16) as usize;
    loop {
        let ticks = axis.ticks(n);
        let labelled: Vec<(f64, f64)> = ticks
            .iter()
            .filter_map(|t| {
                let l = t.label.as_deref()?;
                Some((map.to_px(t.value), safe_width(l, LABEL_SIZE) as f64))
            })
            .collect();
        let fits = labelled
            .windows(2)
            .all(|w| w[1].0 - w[0].0 >= 0.5 * (w[0].1 + w[1].1) + X_LABEL_GAP_PX as f64);
        if fits || n <= 2 {
            return ticks;
        }
        n -= 1;
    }
}

/// Width of each column of a row.
fn column_width_px(r: &RowSpec, content_w: i32) -> i32 {
    let columns = r.panels.len().max(1) as i32;
    (content_w - (columns - 1) * COLUMN_GAP_PX) / columns
}

/// Fixed (non-plot) height of a row.
fn row_fixed_px(r: &RowSpec, content_w: i32) -> i32 {
    let col_w = column_width_px(r, content_w);
    TOP_PAD_PX
        + r.panels
            .iter()
            .map(|p| p.bottom_area_px(col_w))
            .max()
            .unwrap_or(0)
}

/// Height of the caption and legend text at width `width_px`.
fn text_heights(spec: &FigureSpec, width_px: i32) -> (Vec<String>, Vec<i32>) {
    let content_w = width_px - 2 * MARGIN_PX;
    let caption = if spec.caption.is_empty() {
        vec![]
    } else {
        wrap_text(&spec.caption, content_w, CAPTION_SIZE)
    };
    let legends = spec
        .blocks
        .iter()
        .map(|b| match b {
            Block::Legend(e) => place_legend(e, width_px - MARGIN_PX, 0, content_w).1 + 4,
            Block::Row(r) => row_fixed_px(r, content_w),
        })
        .collect();
    (caption, legends)
}

/// The height at which every row of the chart gets its minimum plot height (and its aspect,
/// if it has one) at `width_px`.
pub(crate) fn required_height_px(spec: &FigureSpec, width_px: i32) -> i32 {
    let (caption, fixed) = text_heights(spec, width_px);
    let content_w = width_px - 2 * MARGIN_PX;
    let mut h = MARGIN_PX / 2 + caption.len() as i32 * CAPTION_LINE_PX + MARGIN_PX;
    for (b, f) in spec.blocks.iter().zip(fixed) {
        h += f;
        if let Block::Row(r) = b {
            // A typical label area of 60 px (4 px for a panel without y labels).
            let bare = r
                .panels
                .iter()
                .all(|p| matches!(p.y.ticks, TickMode::None) && p.y_desc.is_empty());
            let label_area = if bare { 4 } else { 60 };
            let plot_w = column_width_px(r, content_w) - label_area - RIGHT_PAD_PX;
            let aspect_h = r
                .plot_aspect
                .map_or(0, |a| (a * plot_w as f64).round() as i32);
            h += r.min_plot_h.max(aspect_h);
        }
    }
    h
}

/// Lays a figure out on a chart of `width_px` × `height_px`.
pub(crate) fn layout(spec: &FigureSpec, width_px: u32, height_px: u32) -> Figure {
    let (w, h) = (width_px as i32, height_px as i32);
    let content_w = w - 2 * MARGIN_PX;
    let (caption_lines, fixed) = text_heights(spec, w);
    let mut y = MARGIN_PX / 2;
    let mut caption = Vec::new();
    let mut caption_box: Option<RectPx> = None;
    for line in caption_lines {
        let lw = safe_width(&line, CAPTION_SIZE).min(w);
        let r = RectPx {
            left: (w - lw) / 2,
            top: y,
            width: lw,
            height: text_height_px(CAPTION_SIZE) as i32 + 2,
        };
        caption_box = Some(caption_box.map_or(r, |b| b.union(&r)));
        caption.push((line, y));
        y += CAPTION_LINE_PX;
    }
    let used: i32 = y + fixed.iter().sum::<i32>() + MARGIN_PX;
    let weights: f64 = spec
        .blocks
        .iter()
        .filter_map(|b| match b {
            Block::Row(r) => Some(r.weight),
            _ => None,
        })
        .sum::<f64>()
        .max(1e-9);
    let free = (h - used).max(0) as f64;

    // Vertical positions and y ticks first; then the label areas; then the x ticks.
    struct Pending {
        spec: PanelSpec,
        left: i32,
        right: i32,
        top: i32,
        plot_h: i32,
        y_ticks: Vec<Tick>,
        full_width: bool,
    }
    let mut pending: Vec<Pending> = Vec::new();
    let mut legends = Vec::new();
    let mut legend_boxes = Vec::new();
    for (b, f) in spec.blocks.iter().zip(&fixed) {
        match b {
            Block::Legend(entries) => {
                let (placed, _) = place_legend(entries, w - MARGIN_PX, y, content_w);
                if let Some(r) = legend_box(&placed) {
                    legend_boxes.push(r);
                }
                legends.push(placed);
            }
            Block::Row(r) => {
                let plot_h = ((free * r.weight / weights).floor() as i32).max(MIN_PLOT_PX);
                let columns = r.panels.len().max(1) as i32;
                let col_w = column_width_px(r, content_w);
                for (i, p) in r.panels.iter().enumerate() {
                    let left = MARGIN_PX + i as i32 * (col_w + COLUMN_GAP_PX);
                    let max_labels = (plot_h / Y_LABEL_SPACING_PX).clamp(2, 10) as usize;
                    pending.push(Pending {
                        y_ticks: p.y.ticks(max_labels),
                        spec: p.clone(),
                        left,
                        right: left + col_w,
                        top: y + TOP_PAD_PX,
                        plot_h,
                        full_width: columns == 1,
                    });
                }
                y += plot_h;
            }
        }
        y += f;
    }
    let shared_left = pending
        .iter()
        .filter(|p| p.full_width)
        .map(|p| left_area_px(y_desc_lines(&p.spec, p.plot_h).len(), &p.y_ticks))
        .max()
        .unwrap_or(0);
    let mut panels = Vec::new();
    let mut frames = Vec::new();
    for p in pending {
        let y_desc = y_desc_lines(&p.spec, p.plot_h);
        let area = if p.full_width {
            shared_left
        } else {
            left_area_px(y_desc.len(), &p.y_ticks)
        };
        let plot_left = p.left + area;
        let plot_right = (p.right - RIGHT_PAD_PX).max(plot_left + MIN_PLOT_PX);
        let plot = RectPx::from_edges(plot_left, p.top, plot_right, p.top + p.plot_h);
        let x_ticks = x_ticks_for(&p.spec.x, plot.width);
        panels.push(PanelLayout {
            id: p.spec.id,
            plot_px: plot,
            x: AxisMap {
                lo: p.spec.x.lo,
                hi: p.spec.x.hi,
                scale: p.spec.x.scale,
                px_at_lo: plot.left as f64,
                px_at_hi: plot.right() as f64,
            },
            y: AxisMap {
                lo: p.spec.y.lo,
                hi: p.spec.y.hi,
                scale: p.spec.y.scale,
                px_at_lo: plot.bottom() as f64,
                px_at_hi: plot.top as f64,
            },
        });
        frames.push(PanelFrame {
            x_ticks,
            y_ticks: p.y_ticks,
            x_desc: p.spec.x_desc_lines(p.right - p.left),
            y_desc,
            x_labels: p.spec.x_labels,
            frame: p.spec.frame,
            outer_left: p.left,
            x_desc_y: plot.bottom(),
        });
    }
    Figure {
        layout: ChartLayout {
            width_px,
            height_px,
            caption_px: caption_box,
            legends_px: legend_boxes,
            panels,
        },
        caption,
        legends,
        frames,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Wrapping keeps every word, in order, and each line within the width (a single word wider
    /// than the width stands alone on its line).
    #[test]
    fn wrapping_keeps_words_within_the_width() {
        let text = "Attitude 1σ (corrected) — mean after 6 h: roll 4.72″, pitch 8.53″, yaw 6.61″";
        for width in [60, 150, 300, 2000] {
            let lines = wrap_text(text, width, CAPTION_SIZE);
            assert_eq!(lines.join(" "), text);
            for l in &lines {
                assert!(
                    safe_width(l, CAPTION_SIZE) <= width || !l.contains(' '),
                    "{width}: {l}"
                );
            }
        }
        assert_eq!(wrap_text(text, 2000, CAPTION_SIZE).len(), 1);
    }

    /// Legend rows stay within the width and do not overlap each other.
    #[test]
    fn legend_rows_fit() {
        let entries: Vec<LegendEntry> = ["roll", "pitch", "yaw", "RSS", "goal 3.6″", "settling"]
            .iter()
            .map(|l| LegendEntry::new(*l, Mark::Line(crate::plot::BLUE)))
            .collect();
        for width in [100, 200, 304, 800] {
            let (placed, h) = place_legend(&entries, 8 + width, 0, width);
            let boxes: Vec<RectPx> = placed
                .iter()
                .map(|e| legend_box(std::slice::from_ref(e)).unwrap())
                .collect();
            for (i, a) in boxes.iter().enumerate() {
                assert!(a.left >= 8 && a.right() <= 8 + width, "{width}: {a:?}");
                assert!(a.bottom() <= h);
                for b in &boxes[i + 1..] {
                    assert!(!a.intersects(b), "{width}: {a:?} {b:?}");
                }
            }
        }
    }

    /// The axis maps are inverse to each other, on linear and log axes.
    #[test]
    fn axis_maps_round_trip() {
        let lin = AxisMap {
            lo: -2.0,
            hi: 6.0,
            scale: Scale::Linear,
            px_at_lo: 300.0,
            px_at_hi: 100.0,
        };
        assert_eq!(lin.to_px(-2.0), 300.0);
        assert_eq!(lin.to_px(2.0), 200.0);
        let log = AxisMap {
            lo: 0.1,
            hi: 1000.0,
            scale: Scale::Log10,
            px_at_lo: 0.0,
            px_at_hi: 400.0,
        };
        assert!((log.to_px(10.0) - 200.0).abs() < 1e-9);
        for v in [0.1, 0.5, 3.0, 999.0] {
            assert!((log.from_px(log.to_px(v)) / v - 1.0).abs() < 1e-12);
            assert!((lin.from_px(lin.to_px(v)) - v).abs() < 1e-12);
        }
        assert!(log.to_px(0.0).is_nan());
    }
}
