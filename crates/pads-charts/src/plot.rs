//! Shared drawing helpers: the SVG render loop, the palette, the caption, legends and axes of a
//! laid-out figure ([`crate::layout`]), data drawing clipped to a plot, and polygon clipping.

use crate::backend::{FixedMetricSvg, text_height_px, text_width_px};
use crate::layout::{
    Figure, LABEL_LINE_PX, PanelLayout, RectPx, SWATCH_GAP_PX, SWATCH_PX, TICK_PX,
};
use crate::{ChartError, ChartSize};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontTransform;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The drawing area of a chart.
pub type Area<'a> = DrawingArea<FixedMetricSvg<'a>, Shift>;

/// Result of drawing code (plotters errors boxed).
pub type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// Font family of every text.
pub const FONT: &str = "sans-serif";
/// Font size of captions (plotters units).
pub const CAPTION_SIZE: f64 = 17.0;
/// Font size of axis labels and legends.
pub const LABEL_SIZE: f64 = 14.0;

/// Axis colours (colour-blind-safe Okabe–Ito palette): roll, pitch, yaw, RSS.
pub const BLUE: RGBColor = RGBColor(0, 114, 178);
/// Okabe–Ito orange.
pub const ORANGE: RGBColor = RGBColor(230, 159, 0);
/// Okabe–Ito bluish green.
pub const GREEN: RGBColor = RGBColor(0, 158, 115);
/// Okabe–Ito vermillion.
pub const VERMILLION: RGBColor = RGBColor(213, 94, 0);
/// Okabe–Ito reddish purple.
pub const PURPLE: RGBColor = RGBColor(204, 121, 167);
/// Okabe–Ito sky blue.
pub const SKY: RGBColor = RGBColor(86, 180, 233);
/// Dark grey for text-like marks.
pub const INK: RGBColor = RGBColor(40, 40, 40);
/// Mid grey.
pub const GREY: RGBColor = RGBColor(150, 150, 150);
/// Grid line at a major tick.
pub const GRID_MAJOR: RGBColor = RGBColor(222, 222, 222);
/// Grid line at a minor tick.
pub const GRID_MINOR: RGBColor = RGBColor(240, 240, 240);
/// Plot frame (top and right edges).
pub const FRAME: RGBColor = RGBColor(200, 200, 200);

/// Draws into a fresh SVG of `size` and returns its text.
pub fn render(
    size: ChartSize,
    draw: impl FnOnce(&Area<'_>) -> DrawResult,
) -> Result<String, ChartError> {
    let mut buf = String::new();
    {
        let root = FixedMetricSvg::with_string(&mut buf, (size.width_px, size.height_px))
            .into_drawing_area();
        root.fill(&WHITE)
            .map_err(|e| ChartError::Drawing(e.to_string()))?;
        draw(&root).map_err(|e| ChartError::Drawing(e.to_string()))?;
        root.present()
            .map_err(|e| ChartError::Drawing(e.to_string()))?;
    }
    Ok(buf)
}

/// Draws a laid-out figure into a fresh SVG of its size.
pub(crate) fn render_figure(
    fig: &Figure,
    draw: impl FnOnce(&Area<'_>) -> DrawResult,
) -> Result<String, ChartError> {
    let size = ChartSize {
        width_px: fig.layout.width_px,
        height_px: fig.layout.height_px,
    };
    render(size, draw)
}

/// What a legend entry shows.
#[derive(Debug, Clone, Copy)]
pub enum Mark {
    /// A line.
    Line(RGBColor),
    /// A dashed line.
    Dashed(RGBColor),
    /// A filled box (region), with opacity.
    Region(RGBColor, f64),
    /// A dot.
    Dot(RGBColor),
    /// A ring.
    Ring(RGBColor),
}

fn anchored(size: f64, h: HPos, v: VPos) -> TextStyle<'static> {
    (FONT, size).into_font().color(&INK).pos(Pos::new(h, v))
}

/// Text at a pixel position with an anchor.
pub fn text(
    area: &Area<'_>,
    s: &str,
    (x, y): (i32, i32),
    size: f64,
    h: HPos,
    v: VPos,
) -> DrawResult {
    area.draw(&Text::new(s.to_string(), (x, y), anchored(size, h, v)))?;
    Ok(())
}

/// A legend swatch of `mark` whose row starts at (x, top).
fn swatch(area: &Area<'_>, mark: Mark, x: i32, top: i32) -> DrawResult {
    let h = text_height_px(LABEL_SIZE) as i32;
    let ymid = top + h / 2 + 1;
    match mark {
        Mark::Line(c) => {
            area.draw(&PathElement::new(
                vec![(x, ymid), (x + SWATCH_PX, ymid)],
                c.stroke_width(2),
            ))?;
        }
        Mark::Dashed(c) => {
            for k in 0..3 {
                let x0 = x + k * 7;
                area.draw(&PathElement::new(
                    vec![(x0, ymid), (x0 + 4, ymid)],
                    c.stroke_width(2),
                ))?;
            }
        }
        Mark::Region(c, a) => {
            area.draw(&Rectangle::new(
                [(x, top + 1), (x + SWATCH_PX, top + h + 1)],
                c.mix(a).filled(),
            ))?;
        }
        Mark::Dot(c) => {
            area.draw(&Circle::new((x + SWATCH_PX / 2, ymid), 4, c.filled()))?;
        }
        Mark::Ring(c) => {
            area.draw(&Circle::new(
                (x + SWATCH_PX / 2, ymid),
                5,
                c.stroke_width(2),
            ))?;
        }
    }
    Ok(())
}

/// Draws the caption, the legends and the grids of a laid-out figure (under the data).
pub(crate) fn draw_under(area: &Area<'_>, fig: &Figure) -> DrawResult {
    let w = fig.layout.width_px as i32;
    for (line, y) in &fig.caption {
        text(
            area,
            line,
            (w / 2, *y),
            CAPTION_SIZE,
            HPos::Center,
            VPos::Top,
        )?;
    }
    for legend in &fig.legends {
        for e in legend {
            swatch(area, e.mark, e.x, e.y)?;
            for (i, l) in e.lines.iter().enumerate() {
                text(
                    area,
                    l,
                    (
                        e.x + SWATCH_PX + SWATCH_GAP_PX,
                        e.y + i as i32 * LABEL_LINE_PX,
                    ),
                    LABEL_SIZE,
                    HPos::Left,
                    VPos::Top,
                )?;
            }
        }
    }
    for (p, f) in fig.layout.panels.iter().zip(&fig.frames) {
        if !f.frame {
            continue;
        }
        let r = p.plot_px;
        let grid = |x0: i32, y0: i32, x1: i32, y1: i32, major: bool| {
            let c = if major { GRID_MAJOR } else { GRID_MINOR };
            area.draw(&PathElement::new(
                vec![(x0, y0), (x1, y1)],
                c.stroke_width(1),
            ))
        };
        for t in &f.x_ticks {
            let x = px(p.x.to_px(t.value));
            if x > r.left && x < r.right() {
                grid(x, r.top, x, r.bottom(), t.major)?;
            }
        }
        for t in &f.y_ticks {
            let y = px(p.y.to_px(t.value));
            if y > r.top && y < r.bottom() {
                grid(r.left, y, r.right(), y, t.major)?;
            }
        }
    }
    Ok(())
}

/// Draws the axes of a laid-out figure: frames, tick marks, tick labels, axis descriptions
/// (over the data).
pub(crate) fn draw_over(area: &Area<'_>, fig: &Figure) -> DrawResult {
    let w = fig.layout.width_px as i32;
    for (p, f) in fig.layout.panels.iter().zip(&fig.frames) {
        if !f.frame {
            continue;
        }
        let r = p.plot_px;
        area.draw(&Rectangle::new(
            [(r.left, r.top), (r.right(), r.bottom())],
            FRAME.stroke_width(1),
        ))?;
        let axis = INK.stroke_width(1);
        area.draw(&PathElement::new(
            vec![
                (r.left, r.top),
                (r.left, r.bottom()),
                (r.right(), r.bottom()),
            ],
            axis,
        ))?;
        for t in &f.x_ticks {
            let x = px(p.x.to_px(t.value));
            let len = if t.major { TICK_PX } else { TICK_PX - 2 };
            area.draw(&PathElement::new(
                vec![(x, r.bottom()), (x, r.bottom() + len)],
                axis,
            ))?;
            if let (Some(l), true) = (&t.label, f.x_labels) {
                // Kept inside the chart.
                let half = text_width_px(l, LABEL_SIZE) as i32 * 115 / 200;
                let x = x.clamp(half + 1, w - half - 1);
                text(
                    area,
                    l,
                    (x, r.bottom() + TICK_PX + 2),
                    LABEL_SIZE,
                    HPos::Center,
                    VPos::Top,
                )?;
            }
        }
        for t in &f.y_ticks {
            let y = px(p.y.to_px(t.value));
            let len = if t.major { TICK_PX } else { TICK_PX - 2 };
            area.draw(&PathElement::new(
                vec![(r.left - len, y), (r.left, y)],
                axis,
            ))?;
            if let Some(l) = &t.label {
                text(
                    area,
                    l,
                    (r.left - TICK_PX - 3, y),
                    LABEL_SIZE,
                    HPos::Right,
                    VPos::Center,
                )?;
            }
        }
        let labels = if f.x_labels && !f.x_ticks.is_empty() {
            TICK_PX + 2 + LABEL_LINE_PX
        } else {
            2
        };
        for (i, line) in f.x_desc.iter().enumerate() {
            text(
                area,
                line,
                (
                    (r.left + r.right()) / 2,
                    f.x_desc_y + labels + i as i32 * LABEL_LINE_PX,
                ),
                LABEL_SIZE,
                HPos::Center,
                VPos::Top,
            )?;
        }
        for (i, line) in f.y_desc.iter().enumerate() {
            let style =
                anchored(LABEL_SIZE, HPos::Center, VPos::Top).transform(FontTransform::Rotate270);
            area.draw(&Text::new(
                line.clone(),
                (
                    f.outer_left + 2 + i as i32 * LABEL_LINE_PX,
                    (r.top + r.bottom()) / 2,
                ),
                style,
            ))?;
        }
    }
    Ok(())
}

/// A pixel coordinate (rounded; NaN and infinities go far outside, where nothing is drawn).
pub fn px(v: f64) -> i32 {
    if v.is_finite() {
        v.round().clamp(-1e6, 1e6) as i32
    } else {
        -1_000_000
    }
}

/// Liang–Barsky: the part of segment a–b inside `r`, if any.
fn clip_segment(r: &RectPx, a: (f64, f64), b: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - r.left as f64),
        (dx, r.right() as f64 - a.0),
        (-dy, a.1 - r.top as f64),
        (dy, r.bottom() as f64 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    Some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

/// The pieces of a polyline (pixel coordinates) inside `r`, rounded to pixels, consecutive
/// repeats removed. Non-finite points break the line.
pub fn clip_polyline(
    points: impl IntoIterator<Item = (f64, f64)>,
    r: &RectPx,
) -> Vec<Vec<(i32, i32)>> {
    let mut pieces: Vec<Vec<(i32, i32)>> = Vec::new();
    let mut cur: Vec<(i32, i32)> = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    let mut flush = |cur: &mut Vec<(i32, i32)>| {
        if cur.len() >= 2 {
            pieces.push(std::mem::take(cur));
        } else {
            cur.clear();
        }
    };
    let push = |cur: &mut Vec<(i32, i32)>, p: (f64, f64)| {
        let q = (px(p.0), px(p.1));
        if cur.last() != Some(&q) {
            cur.push(q);
        }
    };
    for p in points {
        if !(p.0.is_finite() && p.1.is_finite()) {
            flush(&mut cur);
            prev = None;
            continue;
        }
        if let Some(a) = prev {
            match clip_segment(r, a, p) {
                Some((s, e)) => {
                    if s != a || cur.is_empty() {
                        flush(&mut cur);
                        push(&mut cur, s);
                    }
                    push(&mut cur, e);
                    if e != p {
                        flush(&mut cur);
                    }
                }
                None => flush(&mut cur),
            }
        }
        prev = Some(p);
    }
    flush(&mut cur);
    // A piece that rounds to a single pixel still draws as a dot-sized line.
    pieces
}

/// Clips a polygon (pixel coordinates) to `r` (Sutherland–Hodgman on the four edges).
pub fn clip_polygon(poly: &[(f64, f64)], r: &RectPx) -> Vec<(f64, f64)> {
    let edges: [(usize, f64, bool); 4] = [
        (0, r.left as f64, true),
        (0, r.right() as f64, false),
        (1, r.top as f64, true),
        (1, r.bottom() as f64, false),
    ];
    let mut out: Vec<(f64, f64)> = poly.to_vec();
    for (axis, edge, keep_above) in edges {
        if out.len() < 3 {
            return vec![];
        }
        let coord = |p: (f64, f64)| if axis == 0 { p.0 } else { p.1 };
        let inside = |p: (f64, f64)| {
            if keep_above {
                coord(p) >= edge
            } else {
                coord(p) <= edge
            }
        };
        let input = std::mem::take(&mut out);
        for i in 0..input.len() {
            let cur = input[i];
            let prev = input[(i + input.len() - 1) % input.len()];
            let cross = || {
                let t = (edge - coord(prev)) / (coord(cur) - coord(prev));
                (prev.0 + t * (cur.0 - prev.0), prev.1 + t * (cur.1 - prev.1))
            };
            match (inside(prev), inside(cur)) {
                (true, true) => out.push(cur),
                (true, false) => out.push(cross()),
                (false, true) => {
                    out.push(cross());
                    out.push(cur);
                }
                (false, false) => {}
            }
        }
    }
    if out.len() < 3 { vec![] } else { out }
}

/// Drawing of data in one panel: data coordinates mapped by the panel's axes, clipped to its
/// plot area.
pub(crate) struct Pen<'a, 'b> {
    pub area: &'a Area<'b>,
    pub panel: &'a PanelLayout,
}

impl Pen<'_, '_> {
    /// Pixel of a data point.
    pub fn at(&self, x: f64, y: f64) -> (f64, f64) {
        self.panel.to_px(x, y)
    }
    /// A polyline through data points.
    pub fn line(
        &self,
        points: impl IntoIterator<Item = (f64, f64)>,
        style: ShapeStyle,
    ) -> DrawResult {
        let (fx, fy) = (self.panel.x.mapper(), self.panel.y.mapper());
        let pts = points.into_iter().map(|(x, y)| (fx(x), fy(y)));
        for piece in clip_polyline(pts, &self.panel.plot_px) {
            self.area.draw(&PathElement::new(piece, style))?;
        }
        Ok(())
    }
    /// A dashed line from one data point to another (dashes of 8 px, gaps of 5 px).
    pub fn dashed(&self, a: (f64, f64), b: (f64, f64), style: ShapeStyle) -> DrawResult {
        let (pa, pb) = (self.at(a.0, a.1), self.at(b.0, b.1));
        let Some((pa, pb)) = clip_segment(&self.panel.plot_px, pa, pb) else {
            return Ok(());
        };
        let len = (pb.0 - pa.0).hypot(pb.1 - pa.1);
        let (ux, uy) = ((pb.0 - pa.0) / len.max(1e-9), (pb.1 - pa.1) / len.max(1e-9));
        let mut s = 0.0;
        while s < len {
            let e = (s + 8.0).min(len);
            self.area.draw(&PathElement::new(
                vec![
                    (px(pa.0 + ux * s), px(pa.1 + uy * s)),
                    (px(pa.0 + ux * e), px(pa.1 + uy * e)),
                ],
                style,
            ))?;
            s += 13.0;
        }
        Ok(())
    }
    /// Circles of `radius_px` at data points inside the plot.
    pub fn dots(
        &self,
        points: impl IntoIterator<Item = (f64, f64)>,
        radius_px: u32,
        style: ShapeStyle,
    ) -> DrawResult {
        let r = self.panel.plot_px;
        let circles: Vec<Circle<(i32, i32), u32>> = points
            .into_iter()
            .map(|(x, y)| self.at(x, y))
            .filter(|&(x, y)| r.contains(x, y))
            .map(|(x, y)| Circle::new((px(x), px(y)), radius_px, style))
            .collect();
        for c in circles {
            self.area.draw(&c)?;
        }
        Ok(())
    }
    /// A rectangle between two data corners, clipped to the plot.
    pub fn rect(&self, a: (f64, f64), b: (f64, f64), style: ShapeStyle) -> DrawResult {
        let r = self.panel.plot_px;
        let (pa, pb) = (self.at(a.0, a.1), self.at(b.0, b.1));
        let x0 = pa.0.min(pb.0).max(r.left as f64);
        let x1 = pa.0.max(pb.0).min(r.right() as f64);
        let y0 = pa.1.min(pb.1).max(r.top as f64);
        let y1 = pa.1.max(pb.1).min(r.bottom() as f64);
        if !(x1 > x0 && y1 > y0) {
            return Ok(());
        }
        self.area
            .draw(&Rectangle::new([(px(x0), px(y0)), (px(x1), px(y1))], style))?;
        Ok(())
    }
    /// A filled polygon through data points, clipped to the plot.
    pub fn polygon(&self, points: &[(f64, f64)], style: ShapeStyle) -> DrawResult {
        let pix: Vec<(f64, f64)> = points.iter().map(|&(x, y)| self.at(x, y)).collect();
        let clipped = clip_polygon(&pix, &self.panel.plot_px);
        if clipped.len() >= 3 {
            let pts: Vec<(i32, i32)> = clipped.iter().map(|&(x, y)| (px(x), px(y))).collect();
            self.area.draw(&Polygon::new(pts, style))?;
        }
        Ok(())
    }
}

/// Clips a polygon to the vertical strip `x_min ≤ x ≤ x_max` (Sutherland–Hodgman on the two
/// edges). Returns an empty list when nothing is left.
pub fn clip_to_strip(poly: &[(f64, f64)], x_min: f64, x_max: f64) -> Vec<(f64, f64)> {
    let clip = |input: &[(f64, f64)], inside: &dyn Fn(f64) -> bool, edge: f64| {
        let mut out = Vec::with_capacity(input.len() + 2);
        for i in 0..input.len() {
            let cur = input[i];
            let prev = input[(i + input.len() - 1) % input.len()];
            let cross = |a: (f64, f64), b: (f64, f64)| {
                let t = (edge - a.0) / (b.0 - a.0);
                (edge, a.1 + t * (b.1 - a.1))
            };
            match (inside(prev.0), inside(cur.0)) {
                (true, true) => out.push(cur),
                (true, false) => out.push(cross(prev, cur)),
                (false, true) => {
                    out.push(cross(prev, cur));
                    out.push(cur);
                }
                (false, false) => {}
            }
        }
        out
    };
    if poly.len() < 3 {
        return vec![];
    }
    let a = clip(poly, &|x| x >= x_min, x_min);
    if a.len() < 3 {
        return vec![];
    }
    let b = clip(&a, &|x| x <= x_max, x_max);
    if b.len() < 3 { vec![] } else { b }
}

/// Formats a number with `decimals` decimals, without a trailing "-0".
pub fn fmt_num(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_keeps_the_inside_part() {
        // A square from x = -10 to 10 clipped to [0, 360] keeps x in [0, 10].
        let sq = [(-10.0, -5.0), (10.0, -5.0), (10.0, 5.0), (-10.0, 5.0)];
        let c = clip_to_strip(&sq, 0.0, 360.0);
        assert!(c.iter().all(|p| p.0 >= 0.0 && p.0 <= 10.0));
        let area: f64 = (0..c.len())
            .map(|i| {
                let (a, b) = (c[i], c[(i + 1) % c.len()]);
                a.0 * b.1 - b.0 * a.1
            })
            .sum::<f64>()
            * 0.5;
        assert!((area.abs() - 100.0).abs() < 1e-9, "{area}");
        assert!(clip_to_strip(&[(400.0, 0.0), (410.0, 0.0), (405.0, 5.0)], 0.0, 360.0).is_empty());
    }

    #[test]
    fn numbers() {
        assert_eq!(fmt_num(-0.0001, 2), "0.00");
        assert_eq!(fmt_num(12.345, 1), "12.3");
        assert_eq!(fmt_num(-3.0, 0), "-3");
    }
}
