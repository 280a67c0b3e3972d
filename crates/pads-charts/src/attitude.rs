//! Attitude σ per axis and RSS over time, with the update instants (report Fig. 3-5), and the
//! gyro-bias σ per axis (spec §5).
//!
//! The chart draws the σ(t) history it is given — normally the dense history of a covariance
//! run, whose saw-tooth between sightings is the propagated variance — on a logarithmic σ axis,
//! with time in hours. Update instants are ticks along the bottom; the goal (when given) is a
//! dashed line; the settling time (start of the performance window) is a vertical line.
//! [`AttitudeChart`] takes a [`ChartView`] whose x range (hours) zooms the time axis (the σ
//! axes then fit the values inside it), gives its layout, and picks the values at the cursor.

use crate::error_trace::{ErrorTrace, TraceData, TraceReadout};
use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, layout,
};
use crate::overlay::{OverlaySeries, check_series, colour, dashed_entries, dashed_line};
use crate::pick::{interpolate, nearest_index};
use crate::plot::{
    Area, BLUE, DrawResult, GREEN, GREY, INK, Mark, ORANGE, Pen, VERMILLION, draw_over, draw_under,
    fmt_num, render_figure,
};
use crate::printed::PrintedMarkers;
use crate::{ChartError, ChartSize, ChartView};
use pads_core::ResolvedScenario;
use pads_core::covariance::CovarianceResult;
use pads_core::error::ScenarioError;
use pads_core::fidelity::Fidelity;
use plotters::prelude::*;
use serde::Serialize;

/// A σ history to chart. All slices indexed like `t_s`.
#[derive(Debug, Clone, Copy)]
pub struct AttitudeHistory<'a> {
    /// Times, s (non-decreasing).
    pub t_s: &'a [f64],
    /// 1σ attitude error per axis (roll, pitch, yaw), arcsec.
    pub sigma_arcsec: [&'a [f64]; 3],
    /// RSS of the three axes, arcsec.
    pub rss_arcsec: &'a [f64],
    /// Times of the bias values, s (normally the update times; empty: no bias panel).
    pub bias_t_s: &'a [f64],
    /// 1σ gyro-bias error per axis at `bias_t_s`, deg/h.
    pub bias_sigma_deg_per_h: [&'a [f64]; 3],
    /// Times of the measurement updates, s.
    pub update_t_s: &'a [f64],
    /// The attitude goal (RSS), arcsec, if any.
    pub goal_arcsec: Option<f64>,
    /// Start of the performance-measure window, s, if any.
    pub settle_s: Option<f64>,
    /// Caption.
    pub title: &'a str,
}

fn check(h: &AttitudeHistory<'_>) -> Result<(), ChartError> {
    let n = h.t_s.len();
    let bad = |field: &str, len: usize| {
        ChartError::Data(ScenarioError::new(
            field,
            format!("{len} values"),
            format!("{n} values (one per time) and at least 2"),
            "history lengths differ",
        ))
    };
    if n < 2 {
        return Err(bad("t_s", n));
    }
    for (i, s) in h.sigma_arcsec.iter().enumerate() {
        if s.len() != n {
            return Err(bad(&format!("sigma_arcsec[{i}]"), s.len()));
        }
    }
    if h.rss_arcsec.len() != n {
        return Err(bad("rss_arcsec", h.rss_arcsec.len()));
    }
    let nb = h.bias_t_s.len();
    for (i, s) in h.bias_sigma_deg_per_h.iter().enumerate() {
        if s.len() != nb {
            return Err(ChartError::Data(ScenarioError::new(
                format!("bias_sigma_deg_per_h[{i}]"),
                format!("{} values", s.len()),
                format!("{nb} values (one per bias time)"),
                "history lengths differ",
            )));
        }
    }
    Ok(())
}

/// Positive finite range of the values at times inside [t0, t1] (all values when none is),
/// padded by a factor on the log axis.
fn log_range(t_s: &[f64], series: &[&[f64]], (t0, t1): (f64, f64)) -> (f64, f64) {
    let scan = |window: bool| {
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for s in series {
            for (&t, &v) in t_s.iter().zip(s.iter()) {
                if v.is_finite() && v > 0.0 && (!window || (t >= t0 && t <= t1)) {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
        }
        (lo, hi)
    };
    let (mut lo, mut hi) = scan(true);
    if !lo.is_finite() {
        (lo, hi) = scan(false);
    }
    if !lo.is_finite() || hi <= 0.0 {
        return (0.1, 10.0);
    }
    (lo / 1.3, (hi * 1.3).max(lo * 2.0))
}

/// The chart's own copy of the history (it is small: a dense history of ~1000 samples).
#[derive(Debug, Clone)]
struct Data {
    t_h: Vec<f64>,
    sigma: [Vec<f64>; 3],
    rss: Vec<f64>,
    bias_t_h: Vec<f64>,
    bias: [Vec<f64>; 3],
    update_t_h: Vec<f64>,
    goal_arcsec: Option<f64>,
    settle_h: Option<f64>,
    /// Pinned designs' RSS σ, x in hours.
    overlays: Vec<OverlaySeries>,
    /// The report's printed σ values (the page's guide), x in hours.
    markers: Option<PrintedMarkers>,
    /// A simulated run's error, drawn in the "error" panel.
    trace: Option<TraceData>,
}

/// What the attitude chart shows under the cursor: the values at the cursor's time
/// (interpolated as drawn: in log σ between samples) and the nearest update.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct AttitudeReadout {
    /// The panel under the cursor: "attitude" or "bias".
    pub panel: &'static str,
    /// Time at the cursor, h.
    pub t_h: f64,
    /// 1σ per axis (roll, pitch, yaw) at that time, arcsec (`None` outside the history).
    pub sigma_arcsec: Option<[f64; 3]>,
    /// RSS at that time, arcsec.
    pub rss_arcsec: Option<f64>,
    /// Gyro-bias 1σ per axis at that time, deg/h (when the chart has a bias panel).
    pub bias_sigma_deg_per_h: Option<[f64; 3]>,
    /// The update nearest in time.
    pub nearest_update: Option<UpdateReadout>,
    /// The simulated error at that time (when the chart draws a trace).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub simulated: Option<TraceReadout>,
}

/// A measurement update.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct UpdateReadout {
    /// Index in the update list (the covariance result's `history`).
    pub index: usize,
    /// Time, h.
    pub t_h: f64,
}

/// The attitude-history chart, laid out; its time axis (hours) follows the view's x range.
pub struct AttitudeChart {
    data: Data,
    fig: Figure,
    title: String,
    view: ChartView,
}

const AXES: [(&str, RGBColor); 3] = [("roll", BLUE), ("pitch", GREEN), ("yaw", ORANGE)];

#[allow(clippy::too_many_arguments)]
fn spec(
    title: &str,
    overlays: &[OverlaySeries],
    markers: Option<&PrintedMarkers>,
    goal_arcsec: Option<f64>,
    settle: bool,
    updates: bool,
    x: (f64, f64),
    y: (f64, f64),
    bias_y: Option<(f64, f64)>,
    trace: Option<(&TraceData, (f64, f64))>,
) -> FigureSpec {
    let mut entries: Vec<LegendEntry> = AXES
        .iter()
        .map(|(n, c)| LegendEntry::new(*n, Mark::Line(*c)))
        .collect();
    entries.push(LegendEntry::new("RSS", Mark::Line(INK)));
    if let Some(g) = goal_arcsec {
        entries.push(LegendEntry::new(
            format!("goal {}″", fmt_num(g, 1)),
            Mark::Dashed(VERMILLION),
        ));
    }
    if settle {
        entries.push(LegendEntry::new("settled", Mark::Line(GREY)));
    }
    if updates {
        entries.push(LegendEntry::new("updates", Mark::Line(INK)));
    }
    entries.extend(dashed_entries(
        overlays.iter().map(|o| o.label.as_str()),
        " (RSS)",
    ));
    entries.extend(markers.map(PrintedMarkers::legend));
    let mut top = PanelSpec::new(
        "attitude",
        AxisSpec::linear(x.0, x.1),
        AxisSpec::log(y.0, y.1),
        "time, h",
        "attitude 1σ, arcsec",
    );
    let mut blocks = vec![Block::Legend(entries)];
    let top_weight = if trace.is_some() { 0.4 } else { 0.64 };
    let trace_row = trace.map(|(t, y)| {
        let mut p = PanelSpec::new(
            "error",
            AxisSpec::linear(x.0, x.1),
            AxisSpec::linear(y.0, y.1),
            "time, h",
            "simulated error, arcsec",
        );
        if bias_y.is_some() {
            p.x_labels = false;
            p.x_desc.clear();
        }
        (
            Block::Legend(t.legend()),
            Block::Row(RowSpec {
                panels: vec![p],
                weight: 0.3,
                min_plot_h: 90,
                plot_aspect: None,
            }),
        )
    });
    if trace_row.is_some() && bias_y.is_none() {
        top.x_labels = false;
        top.x_desc.clear();
    }
    let push_trace = |blocks: &mut Vec<Block>| {
        if let Some((legend, row)) = trace_row {
            blocks.push(legend);
            blocks.push(row);
        }
    };
    match bias_y {
        Some(b) => {
            top.x_labels = false;
            top.x_desc.clear();
            blocks.push(Block::Row(RowSpec {
                panels: vec![top],
                weight: top_weight,
                min_plot_h: 160,
                plot_aspect: None,
            }));
            push_trace(&mut blocks);
            blocks.push(Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    "bias",
                    AxisSpec::linear(x.0, x.1),
                    AxisSpec::log(b.0, b.1),
                    "time, h",
                    "bias 1σ, deg/h",
                )],
                weight: if trace.is_some() { 0.3 } else { 0.36 },
                min_plot_h: 90,
                plot_aspect: None,
            }));
        }
        None => {
            blocks.push(Block::Row(RowSpec {
                panels: vec![top],
                weight: if trace.is_some() { 0.6 } else { 1.0 },
                min_plot_h: 160,
                plot_aspect: None,
            }));
            push_trace(&mut blocks);
        }
    }
    FigureSpec {
        caption: title.to_string(),
        blocks,
    }
}

/// The layout of a typical covariance chart, for sizing.
pub(crate) fn sample_spec() -> FigureSpec {
    spec(
        "Attitude 1σ (corrected) — mean after 6.0 h: roll 4.72″, pitch 8.53″, yaw 6.61″; final bias 0.0030 °/h",
        &[],
        None,
        Some(3.6),
        true,
        true,
        (0.0, 24.0),
        (1.0, 40.0),
        Some((1e-3, 0.05)),
        None,
    )
}

impl AttitudeChart {
    /// The chart of a history in a view (x range in hours).
    pub fn new(h: &AttitudeHistory<'_>, view: ChartView) -> Result<Self, ChartError> {
        Self::with_overlays(h, view, &[])
    }

    /// The chart of a history with pinned designs' RSS σ histories (`x`: time, s; `y`:
    /// arcsec) drawn dashed over it (at most [`crate::overlay::MAX_OVERLAYS`]); no overlays:
    /// the chart of [`AttitudeChart::new`].
    pub fn with_overlays(
        h: &AttitudeHistory<'_>,
        view: ChartView,
        overlays: &[OverlaySeries],
    ) -> Result<Self, ChartError> {
        Self::with_layers(h, view, overlays, None)
    }

    /// [`AttitudeChart::with_overlays`] with, when given, a simulated run's error per axis in
    /// the ±1σ envelope drawn in a panel "error" below the σ panel; no trace: the chart of
    /// [`AttitudeChart::with_overlays`] (byte-identical).
    pub fn with_layers(
        h: &AttitudeHistory<'_>,
        view: ChartView,
        overlays: &[OverlaySeries],
        trace: Option<&ErrorTrace>,
    ) -> Result<Self, ChartError> {
        check(h)?;
        check_series(overlays)?;
        if let Some(t) = trace {
            t.check()?;
        }
        let hours = |v: &[f64]| v.iter().map(|t| t / 3600.0).collect::<Vec<f64>>();
        let data = Data {
            t_h: hours(h.t_s),
            sigma: h.sigma_arcsec.map(|s| s.to_vec()),
            rss: h.rss_arcsec.to_vec(),
            bias_t_h: hours(h.bias_t_s),
            bias: h.bias_sigma_deg_per_h.map(|s| s.to_vec()),
            update_t_h: hours(h.update_t_s),
            goal_arcsec: h.goal_arcsec,
            settle_h: h.settle_s.map(|s| s / 3600.0),
            overlays: overlays
                .iter()
                .map(|o| OverlaySeries {
                    label: o.label.clone(),
                    x: hours(&o.x),
                    y: o.y.clone(),
                })
                .collect(),
            markers: None,
            trace: trace.map(TraceData::new),
        };
        Ok(Self::lay_out(data, h.title, view))
    }

    /// The chart with the report's printed σ values drawn as rings over it (`t` in s), the σ
    /// axis widened to show them and a legend entry; replaces earlier markers.
    pub fn with_printed_markers(self, markers: &PrintedMarkers) -> Result<Self, ChartError> {
        markers.check()?;
        let mut data = self.data;
        data.markers = Some(markers.scaled(1.0 / 3600.0));
        Ok(Self::lay_out(data, &self.title, self.view))
    }

    /// Ranges and layout of the chart's data in a view.
    fn lay_out(data: Data, title: &str, view: ChartView) -> Self {
        let t0 = data.t_h[0];
        let t_end = data.t_h[data.t_h.len() - 1].max(t0 + 1e-6);
        let x = view.x_or(t0, t_end);
        let series: Vec<&[f64]> = data
            .sigma
            .iter()
            .map(|v| v.as_slice())
            .chain([data.rss.as_slice()])
            .collect();
        let (mut lo, mut hi) = log_range(&data.t_h, &series, x);
        for o in &data.overlays {
            let (a, b) = log_range(&o.x, &[o.y.as_slice()], x);
            (lo, hi) = (lo.min(a), hi.max(b));
        }
        if let Some(m) = &data.markers {
            for v in m.values_in(x) {
                (lo, hi) = (lo.min(v / 1.3), hi.max(v * 1.3));
            }
        }
        if let Some(g) = data.goal_arcsec {
            lo = lo.min(g / 1.3);
            hi = hi.max(g * 1.3);
        }
        let bias_y = (data.bias_t_h.len() >= 2).then(|| {
            let b: Vec<&[f64]> = data.bias.iter().map(|v| v.as_slice()).collect();
            log_range(&data.bias_t_h, &b, x)
        });
        let spec = spec(
            title,
            &data.overlays,
            data.markers.as_ref(),
            data.goal_arcsec,
            data.settle_h.is_some(),
            !data.update_t_h.is_empty(),
            x,
            (lo, hi),
            bias_y,
            // The error axis fits the settled part of the view (the initial transient, far
            // larger, is clipped; zoom shows it).
            data.trace.as_ref().map(|t| {
                let from = data.settle_h.map_or(x.0, |s| s.max(x.0));
                (t, t.y_range(if from < x.1 { (from, x.1) } else { x }))
            }),
        );
        Self {
            fig: layout(&spec, view.size.width_px, view.size.height_px),
            data,
            title: title.to_string(),
            view,
        }
    }

    /// Where the caption, legend and panels ("attitude": h × arcsec, log; "error": h × arcsec,
    /// when a trace is drawn; "bias": h × deg/h, log) are.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// Time and σ at the cursor, and the nearest update; `None` outside the plots.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<AttitudeReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let d = &self.data;
        let t_h = p.x.from_px(x_px);
        let at = |s: &[f64], ts: &[f64]| interpolate(ts, s, t_h, true);
        let three = |s: &[Vec<f64>; 3], ts: &[f64]| -> Option<[f64; 3]> {
            Some([at(&s[0], ts)?, at(&s[1], ts)?, at(&s[2], ts)?])
        };
        Some(AttitudeReadout {
            panel: p.id,
            t_h,
            sigma_arcsec: three(&d.sigma, &d.t_h),
            rss_arcsec: at(&d.rss, &d.t_h),
            bias_sigma_deg_per_h: (d.bias_t_h.len() >= 2)
                .then(|| three(&d.bias, &d.bias_t_h))
                .flatten(),
            nearest_update: nearest_index(&d.update_t_h, t_h).map(|index| UpdateReadout {
                index,
                t_h: d.update_t_h[index],
            }),
            simulated: d.trace.as_ref().and_then(|tr| tr.pick(t_h)),
        })
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let fig = &self.fig;
        let d = &self.data;
        draw_under(root, fig)?;
        let top = fig.panel("attitude");
        let pen = Pen {
            area: root,
            panel: top,
        };
        let (lo, hi) = (top.y.lo, top.y.hi);
        if let Some(settle) = d.settle_h {
            pen.line([(settle, lo), (settle, hi)], GREY.stroke_width(1))?;
        }
        // Update ticks along the bottom (a short segment each, at 1/40 of the log span).
        let tick_top = lo * (hi / lo).powf(1.0 / 40.0);
        for &t in &d.update_t_h {
            pen.line([(t, lo), (t, tick_top)], INK.mix(0.6).stroke_width(1))?;
        }
        if let Some(g) = d.goal_arcsec {
            pen.dashed((top.x.lo, g), (top.x.hi, g), VERMILLION.stroke_width(2))?;
        }
        for (i, o) in d.overlays.iter().enumerate() {
            dashed_line(
                &pen,
                o.x.iter().copied().zip(o.y.iter().copied()),
                colour(i).stroke_width(2),
            )?;
        }
        for (s, (_, c)) in d.sigma.iter().zip(AXES) {
            pen.line(
                d.t_h.iter().copied().zip(s.iter().copied()),
                c.stroke_width(1),
            )?;
        }
        pen.line(
            d.t_h.iter().copied().zip(d.rss.iter().copied()),
            INK.stroke_width(2),
        )?;
        if let Some(m) = &d.markers {
            m.draw(&pen, AXES.map(|(_, c)| c))?;
        }
        if let (Some(panel), Some(t)) = (fig.layout.panel("error"), &d.trace) {
            t.draw(&Pen { area: root, panel }, AXES.map(|(_, c)| c))?;
        }
        if let Some(bottom) = fig.layout.panel("bias") {
            let pen = Pen {
                area: root,
                panel: bottom,
            };
            for (s, (_, c)) in d.bias.iter().zip(AXES) {
                pen.line(
                    d.bias_t_h.iter().copied().zip(s.iter().copied()),
                    c.stroke_width(1),
                )?;
            }
        }
        draw_over(root, fig)
    }
}

/// The chart of a covariance run: its dense σ(t) history (RSS of the three axes per sample),
/// the update instants, the post-update bias σ, the budget goal and settling time (either may
/// be absent), in a view.
pub fn covariance_chart(
    c: &CovarianceResult,
    goal_arcsec: Option<f64>,
    settle_s: Option<f64>,
    view: ChartView,
) -> Result<AttitudeChart, ChartError> {
    covariance_chart_with_overlays(c, goal_arcsec, settle_s, view, &[])
}

/// The dense history of a covariance run (the error when it has none).
fn dense_of(c: &CovarianceResult) -> Result<&pads_core::covariance::DenseHistory, ChartError> {
    c.dense.as_ref().ok_or_else(|| {
        ChartError::Data(ScenarioError::new(
            "dense",
            "none",
            "a covariance run with a dense history",
            "nothing to chart",
        ))
    })
}

/// A pinned design's overlay on the attitude chart: the RSS of its covariance run's dense
/// σ(t) history (time in s, arcsec), labelled `label`.
pub fn covariance_overlay(label: &str, c: &CovarianceResult) -> Result<OverlaySeries, ChartError> {
    let dense = dense_of(c)?;
    Ok(OverlaySeries {
        label: label.to_string(),
        x: dense.t_s.clone(),
        y: dense
            .sigma_arcsec
            .iter()
            .map(|s| (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt())
            .collect(),
    })
}

/// [`covariance_chart`] with pinned designs' RSS histories ([`covariance_overlay`]) dashed
/// over it.
pub fn covariance_chart_with_overlays(
    c: &CovarianceResult,
    goal_arcsec: Option<f64>,
    settle_s: Option<f64>,
    view: ChartView,
    overlays: &[OverlaySeries],
) -> Result<AttitudeChart, ChartError> {
    covariance_chart_with_layers(c, goal_arcsec, settle_s, view, overlays, None)
}

/// [`covariance_chart_with_overlays`] with a simulated run's error trace ([`ErrorTrace`]) in
/// its ±1σ envelope, when given.
pub fn covariance_chart_with_layers(
    c: &CovarianceResult,
    goal_arcsec: Option<f64>,
    settle_s: Option<f64>,
    view: ChartView,
    overlays: &[OverlaySeries],
    trace: Option<&ErrorTrace>,
) -> Result<AttitudeChart, ChartError> {
    let dense = dense_of(c)?;
    let axis = |i: usize| {
        dense
            .sigma_arcsec
            .iter()
            .map(|s| s[i])
            .collect::<Vec<f64>>()
    };
    let (roll, pitch, yaw) = (axis(0), axis(1), axis(2));
    let rss: Vec<f64> = dense
        .sigma_arcsec
        .iter()
        .map(|s| (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt())
        .collect();
    let updates: Vec<f64> = c.history.iter().map(|r| r.t_s).collect();
    let bias = |i: usize| {
        c.history
            .iter()
            .map(|r| r.post_bias_sigma_deg_per_h[i])
            .collect::<Vec<f64>>()
    };
    let (b0, b1, b2) = (bias(0), bias(1), bias(2));
    let m = &c.performance.mean_sigma_arcsec;
    let settled = match settle_s {
        Some(s) => format!("mean after {} h", fmt_num(s / 3600.0, 1)),
        None => "mean".into(),
    };
    let title = format!(
        "Attitude 1σ ({}) — {settled}: roll {}″, pitch {}″, yaw {}″; final bias {} °/h",
        match c.fidelity {
            Fidelity::Corrected => "corrected",
            Fidelity::Seed1974 => "1974 arithmetic",
        },
        fmt_num(m[0], 2),
        fmt_num(m[1], 2),
        fmt_num(m[2], 2),
        fmt_num(
            c.final_bias_sigma_deg_per_h
                .iter()
                .cloned()
                .fold(0.0, f64::max),
            4
        ),
    );
    AttitudeChart::with_layers(
        &AttitudeHistory {
            t_s: &dense.t_s,
            sigma_arcsec: [&roll, &pitch, &yaw],
            rss_arcsec: &rss,
            bias_t_s: &updates,
            bias_sigma_deg_per_h: [&b0, &b1, &b2],
            update_t_s: &updates,
            goal_arcsec,
            settle_s,
            title: &title,
        },
        view,
        overlays,
        trace,
    )
}

/// The chart of a covariance run of a scenario (its budget goal and settling time), whole run.
pub fn covariance_history_svg(
    scenario: &ResolvedScenario,
    c: &CovarianceResult,
    size: ChartSize,
) -> Result<String, ChartError> {
    covariance_chart(
        c,
        Some(scenario.budget.goal_arcsec),
        Some(scenario.filter.settle_s),
        size.into(),
    )?
    .svg()
}

/// [`covariance_history_svg`] with pinned designs' RSS histories dashed over it.
pub fn covariance_history_overlay_svg(
    scenario: &ResolvedScenario,
    c: &CovarianceResult,
    overlays: &[OverlaySeries],
    size: ChartSize,
) -> Result<String, ChartError> {
    covariance_chart_with_overlays(
        c,
        Some(scenario.budget.goal_arcsec),
        Some(scenario.filter.settle_s),
        size.into(),
        overlays,
    )?
    .svg()
}

/// The attitude-history chart, whole history.
pub fn attitude_history_svg(
    h: &AttitudeHistory<'_>,
    size: ChartSize,
) -> Result<String, ChartError> {
    AttitudeChart::new(h, size.into())?.svg()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Series of a synthetic history: times (`n` + 1 samples `step_s` apart), σ and bias laws,
    /// the RSS of three equal axes.
    struct Series {
        t: Vec<f64>,
        s: Vec<f64>,
        rss: Vec<f64>,
        b: Vec<f64>,
    }

    fn series(
        n: usize,
        step_s: f64,
        sigma: impl Fn(f64) -> f64,
        bias: impl Fn(f64) -> f64,
    ) -> Series {
        let t: Vec<f64> = (0..=n).map(|k| k as f64 * step_s).collect();
        let s: Vec<f64> = t.iter().map(|&t| sigma(t)).collect();
        let rss = s.iter().map(|v| v * 3f64.sqrt()).collect();
        let b = t.iter().map(|&t| bias(t)).collect();
        Series { t, s, rss, b }
    }

    /// The history of `x` with every axis equal, the report's goal and a 6 h settling time.
    fn history<'a>(x: &'a Series, updates: &'a [f64], title: &'a str) -> AttitudeHistory<'a> {
        AttitudeHistory {
            t_s: &x.t,
            sigma_arcsec: [&x.s, &x.s, &x.s],
            rss_arcsec: &x.rss,
            bias_t_s: &x.t,
            bias_sigma_deg_per_h: [&x.b, &x.b, &x.b],
            update_t_s: updates,
            goal_arcsec: Some(3.6),
            settle_s: Some(21_600.0),
            title,
        }
    }

    /// Synthetic saw-tooth history: the chart names its title, draws one polyline per axis plus
    /// RSS (and three bias lines), one tick per update, and rejects histories of unequal length.
    #[test]
    fn draws_every_series_and_checks_lengths() {
        let x = series(
            100,
            864.0,
            |t| 2.0 + (t % 3000.0) / 1000.0,
            |t| 0.05 / (1.0 + t / 3600.0),
        );
        let updates: Vec<f64> = (0..29).map(|k| k as f64 * 3000.0).collect();
        let h = history(&x, &updates, "test history");
        let svg = attitude_history_svg(&h, ChartSize::new(900.0, 500.0).unwrap()).unwrap();
        assert!(svg.contains("test history"));
        assert!(svg.contains("goal 3.6″"));
        // Roll (blue), pitch (green), yaw (orange): one attitude and one bias line each; the RSS
        // line and the legend swatches of RSS and the updates are the only 2-px dark ones
        // (legend swatches are 2 px).
        for colour in ["#0072B2", "#009E73", "#E69F00"] {
            let line = format!(r#"stroke="{colour}" stroke-width="1" points"#);
            assert_eq!(svg.matches(&line).count(), 2, "{colour}");
        }
        assert_eq!(
            svg.matches(r##"stroke="#282828" stroke-width="2" points"##)
                .count(),
            3
        );
        let short = AttitudeHistory {
            rss_arcsec: &x.rss[..10],
            ..h
        };
        let e = attitude_history_svg(&short, ChartSize::new(900.0, 500.0).unwrap()).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "rss_arcsec");
    }

    /// A history σ(t) = 2 exp(t / 20000 s) on every axis (straight on the log axis, so the
    /// readout's log interpolation between samples is exact): at the pixel of t = 3 h the pick
    /// gives t = 3 h (from the layout's own mapping, to 1e-9 h) and σ = 2 exp(10800/20000) to
    /// 1e-9 relative, RSS √3 times that, the bias of the synthetic bias law, and the update
    /// nearest to 3 h (updates every 3000 s: 12000 s, index 4). Outside the plots: nothing.
    #[test]
    fn pick_reads_the_values_at_the_cursor() {
        let x = series(
            100,
            864.0,
            |t| 2.0 * (t / 20_000.0).exp(),
            |t| 0.05 * (-t / 40_000.0).exp(),
        );
        let updates: Vec<f64> = (0..29).map(|k| k as f64 * 3000.0).collect();
        let h = history(&x, &updates, "pick test");
        let chart = AttitudeChart::new(&h, ChartSize::new(800.0, 450.0).unwrap().into()).unwrap();
        let top = chart.layout().panel("attitude").unwrap().clone();
        let x = top.x.to_px(3.0);
        let y = (top.plot_px.top + top.plot_px.bottom()) as f64 / 2.0;
        let r = chart.pick(x, y).unwrap();
        assert_eq!(r.panel, "attitude");
        assert!((r.t_h - 3.0).abs() < 1e-9, "{}", r.t_h);
        let expected = 2.0 * (10_800.0f64 / 20_000.0).exp();
        for v in r.sigma_arcsec.unwrap() {
            assert!((v / expected - 1.0).abs() < 1e-9, "{v} {expected}");
        }
        assert!((r.rss_arcsec.unwrap() / (expected * 3f64.sqrt()) - 1.0).abs() < 1e-9);
        let bias = 0.05 * (-10_800.0f64 / 40_000.0).exp();
        assert!((r.bias_sigma_deg_per_h.unwrap()[0] / bias - 1.0).abs() < 1e-9);
        let u = r.nearest_update.unwrap();
        assert_eq!(u.index, 4);
        assert!((u.t_h - 12_000.0 / 3600.0).abs() < 1e-12);
        let bottom = chart.layout().panel("bias").unwrap();
        let r = chart
            .pick(
                x,
                (bottom.plot_px.top + bottom.plot_px.bottom()) as f64 / 2.0,
            )
            .unwrap();
        assert_eq!(r.panel, "bias");
        assert!(chart.pick(1.0, 1.0).is_none());
    }

    /// Zoom: a view of 2–5 h maps exactly that range to the plot, labels the time axis inside
    /// it with the decimals of its step (0.2 h on 730 px: "2.0", "2.2", …, "5.0"), and clips every data line to the plot area (no polyline point of the
    /// axis colours outside the plot of its panel, 1 px for rounding). The default view is the
    /// view of the data's own range: identical SVG.
    #[test]
    fn zoom_draws_only_the_range() {
        let x = series(
            200,
            432.0,
            |t| 2.0 + (t % 3000.0) / 1000.0,
            |t| 0.05 / (1.0 + t / 3600.0),
        );
        let h = AttitudeHistory {
            update_t_s: &[],
            goal_arcsec: None,
            settle_s: None,
            ..history(&x, &[], "zoom test")
        };
        let size = ChartSize::new(800.0, 450.0).unwrap();
        let zoomed =
            AttitudeChart::new(&h, ChartView::with_x_range(size, 2.0, 5.0).unwrap()).unwrap();
        let l = zoomed.layout();
        for p in &l.panels {
            assert_eq!((p.x.lo, p.x.hi), (2.0, 5.0));
        }
        let svg = zoomed.svg().unwrap();
        let texts = crate::test_util::texts(&svg);
        for label in ["2.0", "2.2", "3.0", "4.0", "5.0"] {
            assert!(texts.iter().any(|t| t == label), "{label}: {texts:?}");
        }
        assert!(!texts.iter().any(|t| t == "1.8" || t == "5.2"), "{texts:?}");
        let panels = [l.panel("attitude").unwrap(), l.panel("bias").unwrap()];
        for colour in ["#0072B2", "#009E73", "#E69F00"] {
            let lines = crate::test_util::polylines(&svg, colour);
            // Data lines (the legend swatch is a two-point line in the legend band).
            let data: Vec<_> = lines.iter().filter(|l| l.len() > 2).collect();
            assert!(!data.is_empty(), "{colour}");
            for line in data {
                let inside = |r: &crate::layout::RectPx| {
                    line.iter().all(|&(x, y)| {
                        x >= r.left - 1
                            && x <= r.right() + 1
                            && y >= r.top - 1
                            && y <= r.bottom() + 1
                    })
                };
                assert!(
                    panels.iter().any(|p| inside(&p.plot_px)),
                    "{colour}: {line:?}"
                );
            }
        }
        let full = AttitudeChart::new(&h, ChartView::with_x_range(size, 0.0, 24.0).unwrap())
            .unwrap()
            .svg()
            .unwrap();
        assert_eq!(attitude_history_svg(&h, size).unwrap(), full);
    }

    /// A simulated error trace: an "error" panel (linear, symmetric about 0, covering the
    /// envelope) between the σ and bias panels, one 1-px polyline per axis colour inside it for
    /// the error and two lighter ones for ±σ, the legend naming the trace; the readout at a
    /// sample's time gives that sample exactly (index, time, values) and the linear
    /// interpolation between samples elsewhere; a trace of unequal lengths is refused naming
    /// `error_trace`.
    #[test]
    fn error_trace_is_drawn_and_picked() {
        let x = series(100, 864.0, |_| 2.0, |_| 0.01);
        let h = history(&x, &[], "trace test");
        let size = ChartSize::new(800.0, 560.0).unwrap();
        let t_s: Vec<f64> = (0..=40).map(|k| k as f64 * 2000.0).collect();
        let err: Vec<[f64; 3]> = t_s
            .iter()
            .map(|t| [t / 40_000.0, -t / 80_000.0, (t / 9000.0).sin()])
            .collect();
        let trace = ErrorTrace {
            label: "simulated error, seed 9".into(),
            post_update: vec![false; t_s.len()],
            error_arcsec: err.clone(),
            sigma_arcsec: vec![[2.5, 2.5, 2.5]; t_s.len()],
            t_s: t_s.clone(),
        };
        let chart = AttitudeChart::with_layers(&h, size.into(), &[], Some(&trace)).unwrap();
        let l = chart.layout();
        let ids: Vec<&str> = l.panels.iter().map(|p| p.id).collect();
        assert_eq!(ids, ["attitude", "error", "bias"]);
        let p = l.panel("error").unwrap().clone();
        assert!(
            p.y.hi >= 2.5 && (p.y.lo + p.y.hi).abs() < 1e-12,
            "{:?}",
            p.y
        );
        let svg = chart.svg().unwrap();
        assert!(svg.contains("simulated error, seed 9 (per axis)"));
        for colour in ["#0072B2", "#009E73", "#E69F00"] {
            let inside: Vec<_> = crate::test_util::polylines(&svg, colour)
                .into_iter()
                .filter(|l| {
                    l.len() > 20
                        && l.iter()
                            .all(|&(_, y)| y >= p.plot_px.top - 1 && y <= p.plot_px.bottom() + 1)
                })
                .collect();
            assert!(inside.len() >= 3, "{colour}: error and ±σ lines");
        }
        let (px, py) = p.to_px(t_s[10] / 3600.0, 0.0);
        let r = chart.pick(px, py).unwrap();
        assert_eq!(r.panel, "error");
        let s = r.simulated.as_ref().unwrap();
        assert_eq!(s.sample.index, 10);
        assert_eq!(s.sample.t_s, t_s[10]);
        assert_eq!(s.sample.error_arcsec, err[10]);
        let mid = (t_s[10] + t_s[11]) / 2.0;
        let (px, py) = p.to_px(mid / 3600.0, 0.0);
        let r = chart.pick(px, py).unwrap();
        let t = r.t_h * 3600.0;
        let want = err[10][0] + (err[11][0] - err[10][0]) * (t - t_s[10]) / 2000.0;
        let got = r.simulated.unwrap().error_arcsec.unwrap()[0];
        assert!((got - want).abs() < 1e-12, "{got} {want}");
        let bad = ErrorTrace {
            sigma_arcsec: vec![[1.0; 3]; 3],
            ..trace
        };
        let e = AttitudeChart::with_layers(&h, size.into(), &[], Some(&bad))
            .err()
            .unwrap();
        assert_eq!(e.field_error().unwrap().field, "error_trace");
    }

    /// Overlays (pinned designs): none draws exactly the plain chart; one at a constant 100″
    /// (far above the data) widens the σ axis to include it, gets a dashed legend entry, and is
    /// drawn as dashes of at most 7 px (8 with rounding) with gaps between them, in the first
    /// overlay colour, spanning the plot's width; a 5th overlay is refused naming `overlays`.
    #[test]
    fn overlays_are_dashed_with_a_legend_entry() {
        let x = series(100, 864.0, |_| 2.0, |_| 0.01);
        let h = history(&x, &[], "overlay test");
        let size = ChartSize::new(800.0, 450.0).unwrap();
        let plain = attitude_history_svg(&h, size).unwrap();
        assert_eq!(
            AttitudeChart::with_overlays(&h, size.into(), &[])
                .unwrap()
                .svg()
                .unwrap(),
            plain
        );
        let o = OverlaySeries {
            label: "pin A".into(),
            x: x.t.clone(),
            y: vec![100.0; x.t.len()],
        };
        let chart =
            AttitudeChart::with_overlays(&h, size.into(), std::slice::from_ref(&o)).unwrap();
        let top = chart.layout().panel("attitude").unwrap().clone();
        assert!(top.y.hi >= 100.0, "{}", top.y.hi);
        let svg = chart.svg().unwrap();
        assert!(
            crate::test_util::texts(&svg)
                .iter()
                .any(|t| t == "pin A (RSS)")
        );
        let dashes: Vec<_> = crate::test_util::polylines(&svg, "#606060")
            .into_iter()
            .filter(|l| {
                l.iter()
                    .all(|p| top.plot_px.contains(p.0 as f64, p.1 as f64))
            })
            .collect();
        let span = top.plot_px.width as f64;
        assert!(dashes.len() as f64 >= 0.8 * span / 11.0, "{}", dashes.len());
        for d in &dashes {
            let len: f64 = d
                .windows(2)
                .map(|w| ((w[1].0 - w[0].0) as f64).hypot((w[1].1 - w[0].1) as f64))
                .sum();
            assert!(len <= 8.0, "{d:?}");
        }
        let five = vec![o; 5];
        let e = AttitudeChart::with_overlays(&h, size.into(), &five)
            .err()
            .unwrap();
        assert_eq!(e.field_error().unwrap().field, "overlays");
    }
}
