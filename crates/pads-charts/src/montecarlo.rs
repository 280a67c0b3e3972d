//! A Monte-Carlo check of the covariance (spec §7): per update, the sample RMS attitude error
//! of the runs against the covariance σ for each axis (after the update), and the run-averaged
//! NEES against its 95 % χ² interval, two stacked panels sharing the time axis (hours).
//!
//! The covariance σ is drawn as a line per axis, the sample RMS as dots of the same colour: a
//! consistent filter puts the dots on the lines (within the sampling spread of N runs). The
//! NEES panel draws the pre- and post-update averages with the interval as dashed lines and the
//! expected value (the state dimension) as a grey line. [`MonteCarloChart`] picks the update
//! nearest to the cursor.

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, layout,
};
use crate::pick::nearest_index;
use crate::plot::{
    Area, BLUE, DrawResult, GREEN, GREY, INK, Mark, ORANGE, PURPLE, Pen, VERMILLION, draw_over,
    draw_under, fmt_num, render_figure,
};
use crate::{ChartError, ChartSize};
use pads_core::error::ScenarioError;
use pads_core::montecarlo::{McUpdate, MonteCarloResult};
use plotters::prelude::*;
use serde::Serialize;

const AXES: [(&str, RGBColor); 3] = [("roll", BLUE), ("pitch", GREEN), ("yaw", ORANGE)];

/// Positive finite range of values, padded by a factor on the log axis.
pub(crate) fn log_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for v in values {
        if v.is_finite() && v > 0.0 {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() || hi <= 0.0 {
        return (0.1, 10.0);
    }
    (lo / 1.3, (hi * 1.3).max(lo * 2.0))
}

/// What the Monte-Carlo chart shows under the cursor: the update nearest in time.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MonteCarloReadout {
    /// "sigma" or "nees".
    pub panel: &'static str,
    /// Time at the cursor, h.
    pub cursor_t_h: f64,
    /// Index of the nearest update.
    pub index: usize,
    /// Its time, h.
    pub t_h: f64,
    /// Its figures (covariance σ and sample RMS before and after, NEES before and after).
    pub update: McUpdate,
}

/// The Monte-Carlo chart, laid out.
pub struct MonteCarloChart<'a> {
    r: &'a MonteCarloResult,
    fig: Figure,
}

fn title(r: &MonteCarloResult) -> String {
    format!(
        "Monte-Carlo, {} runs (seed {}): mean NEES {} (expected {}), {} % of updates inside the 95 % bound",
        r.runs,
        r.seed,
        fmt_num(r.mean_nees, 2),
        r.nees_dof,
        fmt_num(100.0 * r.fraction_post_nees_inside_95, 0),
    )
}

fn spec(
    title: String,
    bound: String,
    x: (f64, f64),
    sigma: (f64, f64),
    nees: (f64, f64),
) -> FigureSpec {
    let mut top_entries: Vec<LegendEntry> = AXES
        .iter()
        .map(|(n, c)| LegendEntry::new(format!("{n} σ"), Mark::Line(*c)))
        .collect();
    top_entries.push(LegendEntry::new("sample RMS (dots)", Mark::Dot(INK)));
    let mut top = PanelSpec::new(
        "sigma",
        AxisSpec::linear(x.0, x.1),
        AxisSpec::log(sigma.0, sigma.1),
        "",
        "after update, arcsec",
    );
    top.x_labels = false;
    FigureSpec {
        caption: title,
        blocks: vec![
            Block::Legend(top_entries),
            Block::Row(RowSpec {
                panels: vec![top],
                weight: 0.6,
                min_plot_h: 150,
                plot_aspect: None,
            }),
            Block::Legend(vec![
                LegendEntry::new("NEES before update", Mark::Line(PURPLE)),
                LegendEntry::new("after", Mark::Line(INK)),
                LegendEntry::new(bound, Mark::Dashed(VERMILLION)),
            ]),
            Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    "nees",
                    AxisSpec::linear(x.0, x.1),
                    AxisSpec::linear(nees.0, nees.1),
                    "time, h",
                    "average NEES",
                )],
                weight: 0.4,
                min_plot_h: 100,
                plot_aspect: None,
            }),
        ],
    }
}

fn bound_label(r: &MonteCarloResult) -> String {
    let [nlo, nhi] = r.nees_interval_95;
    format!(
        "95 % bound {}–{} (χ², {} dof × {} runs)",
        fmt_num(nlo, 2),
        fmt_num(nhi, 2),
        r.nees_dof,
        r.runs
    )
}

/// The layout of a typical Monte-Carlo chart, for sizing.
pub(crate) fn sample_spec() -> FigureSpec {
    spec(
        "Monte-Carlo, 200 runs (seed 7): mean NEES 6.02 (expected 6), 95 % of updates inside the 95 % bound".into(),
        "95 % bound 5.25–6.81 (χ², 6 dof × 200 runs)".into(),
        (0.0, 24.0),
        (1.0, 20.0),
        (4.0, 8.0),
    )
}

impl<'a> MonteCarloChart<'a> {
    /// The chart of a result with at least one update.
    pub fn new(r: &'a MonteCarloResult, size: ChartSize) -> Result<Self, ChartError> {
        let finite = |v: &[f64; 3]| v.iter().all(|x| x.is_finite());
        if r.updates.is_empty()
            || r.updates.iter().any(|u| {
                !u.t_s.is_finite()
                    || !finite(&u.covariance_post_sigma_arcsec)
                    || !finite(&u.sample_post_rms_arcsec)
                    || !u.nees_pre.is_finite()
                    || !u.nees_post.is_finite()
            })
        {
            return Err(ChartError::Data(ScenarioError::new(
                "updates",
                format!("{} updates", r.updates.len()),
                "at least 1 update with finite values",
                "nothing to chart",
            )));
        }
        let hours = |t: f64| t / 3600.0;
        let t0 = hours(r.updates[0].t_s);
        let t1 = hours(r.updates[r.updates.len() - 1].t_s).max(t0 + 1e-3);
        let sigma = log_range(r.updates.iter().flat_map(|u| {
            u.covariance_post_sigma_arcsec
                .into_iter()
                .chain(u.sample_post_rms_arcsec)
        }));
        let [nlo, nhi] = r.nees_interval_95;
        let vmax = r
            .updates
            .iter()
            .map(|u| u.nees_pre.max(u.nees_post))
            .fold(nhi, f64::max)
            * 1.1;
        let vmin = r
            .updates
            .iter()
            .map(|u| u.nees_pre.min(u.nees_post))
            .fold(nlo, f64::min)
            * 0.9;
        let vmin = vmin.max(0.0);
        let vmax = vmax.max(vmin + 1e-6);
        let spec = spec(title(r), bound_label(r), (t0, t1), sigma, (vmin, vmax));
        Ok(Self {
            r,
            fig: layout(&spec, size.width_px, size.height_px),
        })
    }

    /// Where the caption, legends and panels ("sigma": h × arcsec, log; "nees": h × NEES) are.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// The update nearest in time to the cursor; `None` outside the plots.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<MonteCarloReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let cursor_t_h = p.x.from_px(x_px);
        let ts: Vec<f64> = self.r.updates.iter().map(|u| u.t_s / 3600.0).collect();
        let index = nearest_index(&ts, cursor_t_h)?;
        Some(MonteCarloReadout {
            panel: p.id,
            cursor_t_h,
            index,
            t_h: ts[index],
            update: self.r.updates[index].clone(),
        })
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let (fig, r) = (&self.fig, self.r);
        draw_under(root, fig)?;
        let hours = |t: f64| t / 3600.0;
        let pen = Pen {
            area: root,
            panel: fig.panel("sigma"),
        };
        for (a, (_, colour)) in AXES.iter().enumerate() {
            pen.line(
                r.updates
                    .iter()
                    .map(|u| (hours(u.t_s), u.covariance_post_sigma_arcsec[a])),
                colour.stroke_width(1),
            )?;
            pen.dots(
                r.updates
                    .iter()
                    .map(|u| (hours(u.t_s), u.sample_post_rms_arcsec[a])),
                2,
                colour.filled(),
            )?;
        }
        let n = fig.panel("nees");
        let pen = Pen {
            area: root,
            panel: n,
        };
        let (t0, t1) = (n.x.lo, n.x.hi);
        let dof = r.nees_dof as f64;
        pen.line([(t0, dof), (t1, dof)], GREY.stroke_width(1))?;
        for bound in r.nees_interval_95 {
            pen.dashed((t0, bound), (t1, bound), VERMILLION.stroke_width(2))?;
        }
        pen.line(
            r.updates.iter().map(|u| (hours(u.t_s), u.nees_pre)),
            PURPLE.stroke_width(1),
        )?;
        pen.line(
            r.updates.iter().map(|u| (hours(u.t_s), u.nees_post)),
            INK.stroke_width(1),
        )?;
        draw_over(root, fig)
    }
}

/// The Monte-Carlo chart of a result with at least one update.
pub fn montecarlo_chart_svg(r: &MonteCarloResult, size: ChartSize) -> Result<String, ChartError> {
    MonteCarloChart::new(r, size)?.svg()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::fidelity::Fidelity;
    use pads_core::montecarlo::McUpdate;

    fn result(updates: Vec<McUpdate>) -> MonteCarloResult {
        MonteCarloResult {
            fidelity: Fidelity::Corrected,
            runs: 200,
            seed: 7,
            updates,
            nees_dof: 6,
            nees_interval_95: [5.25, 6.81],
            fraction_pre_nees_inside_95: 0.9,
            fraction_post_nees_inside_95: 0.95,
            mean_nees: 6.02,
            variance_ratio_bounds_99_family: [0.7, 1.4],
            all_variance_ratios_within_bounds: true,
            max_variance_ratio_deviation: 0.2,
            notes: vec![],
        }
    }

    /// Synthetic updates: the caption carries the figures given; one σ line per axis and one
    /// dot per update and axis; the bound values are in the legend; no update is refused.
    #[test]
    fn draws_lines_dots_and_bounds() {
        let updates: Vec<McUpdate> = (0..40)
            .map(|k| {
                let s = 2.0 + 10.0 / (1.0 + k as f64);
                McUpdate {
                    t_s: k as f64 * 800.0,
                    covariance_pre_sigma_arcsec: [s * 1.1; 3],
                    sample_pre_rms_arcsec: [s * 1.1; 3],
                    covariance_post_sigma_arcsec: [s; 3],
                    sample_post_rms_arcsec: [s * 1.02; 3],
                    covariance_post_bias_sigma_deg_per_h: [0.01; 3],
                    sample_post_bias_rms_deg_per_h: [0.01; 3],
                    nees_pre: 6.1,
                    nees_post: 5.9,
                }
            })
            .collect();
        let size = ChartSize::new(900.0, 500.0).unwrap();
        let svg = montecarlo_chart_svg(&result(updates.clone()), size).unwrap();
        assert!(
            svg.contains("Monte-Carlo, 200 runs (seed 7): mean NEES 6.02"),
            "{svg}"
        );
        assert!(svg.contains("95 % bound 5.25–6.81"));
        for colour in ["#0072B2", "#009E73", "#E69F00"] {
            let line = format!(r#"stroke="{colour}" stroke-width="1" points"#);
            assert_eq!(svg.matches(&line).count(), 1, "{colour}");
            // 40 dots per axis (legend swatches of the axes are lines).
            assert_eq!(
                svg.matches(&format!(r#"r="2" opacity="1" fill="{colour}""#))
                    .count(),
                40,
                "{colour}"
            );
        }
        let e = montecarlo_chart_svg(&result(vec![]), size).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "updates");
    }

    /// Pick: the update nearest in time, with its figures.
    #[test]
    fn pick_gives_the_nearest_update() {
        let updates: Vec<McUpdate> = (0..40)
            .map(|k| McUpdate {
                t_s: k as f64 * 800.0,
                covariance_pre_sigma_arcsec: [3.0; 3],
                sample_pre_rms_arcsec: [3.0; 3],
                covariance_post_sigma_arcsec: [2.0 + k as f64 * 0.01; 3],
                sample_post_rms_arcsec: [2.1; 3],
                covariance_post_bias_sigma_deg_per_h: [0.01; 3],
                sample_post_bias_rms_deg_per_h: [0.01; 3],
                nees_pre: 6.1,
                nees_post: 5.9,
            })
            .collect();
        let r = result(updates.clone());
        let chart = MonteCarloChart::new(&r, ChartSize::new(800.0, 450.0).unwrap()).unwrap();
        let p = chart.layout().panel("nees").unwrap().clone();
        let x = p.x.to_px(10.0 * 800.0 / 3600.0 + 0.05);
        let pick = chart.pick(x, p.y.to_px(6.0)).unwrap();
        assert_eq!((pick.panel, pick.index), ("nees", 10));
        assert_eq!(pick.update, updates[10]);
    }
}
