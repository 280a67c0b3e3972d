//! The Monte-Carlo of the nonlinear truth + EKF (`pads simulate`) against the covariance
//! analysis: per axis, the RMS estimation error over the runs beside the covariance σ (bars),
//! and the consistency figures — the ratio RMS / σ per axis and the mean NEES over its degrees
//! of freedom — each with its 95 % interval (a consistent covariance puts every dot inside its
//! interval, around 1). [`SimulationChart`] picks the category under the cursor.

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, TickMode,
    layout,
};
use crate::plot::{
    Area, BLUE, DrawResult, GREEN, GREY, INK, Mark, ORANGE, Pen, VERMILLION, draw_over, draw_under,
    fmt_num, render_figure,
};
use crate::ticks::Tick;
use crate::{ChartError, ChartSize};
use pads_core::error::ScenarioError;
use pads_core::simulation::SimulationResult;
use plotters::prelude::*;
use serde::Serialize;

const AXES: [(&str, RGBColor); 3] = [("roll", BLUE), ("pitch", GREEN), ("yaw", ORANGE)];
/// Fraction of a category the bars or the interval take.
const BARS: f64 = 0.7;

/// What the chart shows under the cursor: the category (an axis, or "nees") and its figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SimulationReadout {
    /// "rms" or "consistency".
    pub panel: &'static str,
    /// "roll", "pitch", "yaw" or (consistency panel) "nees".
    pub category: &'static str,
    /// RMS error over runs and window samples, arcsec (an axis).
    pub error_rms_arcsec: Option<f64>,
    /// RMS of the covariance σ over the window samples, arcsec (an axis).
    pub covariance_sigma_arcsec: Option<f64>,
    /// The ratio (an axis) or mean NEES / dof ("nees").
    pub value: Option<f64>,
    /// Its 95 % interval.
    pub bounds_95: Option<[f64; 2]>,
}

/// The chart, laid out.
pub struct SimulationChart<'a> {
    r: &'a SimulationResult,
    fig: Figure,
}

fn named(names: &[&str]) -> AxisSpec {
    let mut a = AxisSpec::bare(0.0, names.len() as f64);
    a.ticks = TickMode::Named(
        names
            .iter()
            .enumerate()
            .map(|(i, n)| Tick {
                value: i as f64 + 0.5,
                label: Some((*n).to_string()),
                major: true,
            })
            .collect(),
    );
    a
}

fn spec(title: String, rms_top: f64, c: (f64, f64)) -> FigureSpec {
    let mut entries: Vec<LegendEntry> = AXES
        .iter()
        .map(|(n, c)| LegendEntry::new(format!("{n} RMS error"), Mark::Region(*c, 1.0)))
        .collect();
    entries.push(LegendEntry::new("covariance σ", Mark::Region(GREY, 1.0)));
    entries.push(LegendEntry::new("ratio, NEES / dof (dots)", Mark::Dot(INK)));
    entries.push(LegendEntry::new("95 % interval", Mark::Dashed(VERMILLION)));
    FigureSpec {
        caption: title,
        blocks: vec![
            Block::Legend(entries),
            Block::Row(RowSpec {
                panels: vec![
                    PanelSpec::new(
                        "rms",
                        named(&["roll", "pitch", "yaw"]),
                        AxisSpec::linear(0.0, rms_top),
                        "",
                        "arcsec",
                    ),
                    PanelSpec::new(
                        "consistency",
                        named(&["roll", "pitch", "yaw", "NEES"]),
                        AxisSpec::linear(c.0, c.1),
                        "",
                        "RMS / σ, NEES / dof",
                    ),
                ],
                weight: 1.0,
                min_plot_h: 150,
                plot_aspect: None,
            }),
        ],
    }
}

fn title(r: &SimulationResult) -> String {
    format!(
        "Nonlinear truth + EKF, {} runs (seed {}, gyro {} Hz): mean NEES {} in {}–{} (95 %)",
        r.runs,
        r.seed,
        fmt_num(r.gyro_rate_hz, 1),
        fmt_num(r.mean_nees, 2),
        fmt_num(r.nees_bounds_95[0], 2),
        fmt_num(r.nees_bounds_95[1], 2),
    )
}

impl<'a> SimulationChart<'a> {
    /// The chart of a result with finite figures.
    pub fn new(r: &'a SimulationResult, size: ChartSize) -> Result<Self, ChartError> {
        let figures = r
            .error_rms_arcsec
            .iter()
            .chain(&r.covariance_sigma_arcsec)
            .chain(&r.ratio)
            .chain(&r.ratio_bounds_95)
            .chain(&r.nees_bounds_95)
            .chain([&r.mean_nees]);
        if r.nees_dof == 0 || figures.clone().any(|v| !v.is_finite()) {
            return Err(ChartError::Data(ScenarioError::new(
                "simulation",
                format!("{} runs", r.runs),
                "finite figures (a window with samples)",
                "nothing to chart",
            )));
        }
        let rms_top = r
            .error_rms_arcsec
            .iter()
            .chain(&r.covariance_sigma_arcsec)
            .fold(1e-6f64, |m, v| m.max(*v))
            * 1.15;
        let (lo, hi) = Self::consistency(r)
            .iter()
            .fold((1.0f64, 1.0f64), |(lo, hi), (v, [a, b])| {
                (lo.min(*v).min(*a), hi.max(*v).max(*b))
            });
        let pad = 0.1 * (hi - lo).max(0.1);
        let spec = spec(title(r), rms_top, ((lo - pad).max(0.0), hi + pad));
        Ok(Self {
            r,
            fig: layout(&spec, size.width_px, size.height_px),
        })
    }

    /// The consistency figures: ratio per axis and NEES / dof, with their 95 % intervals.
    fn consistency(r: &SimulationResult) -> [(f64, [f64; 2]); 4] {
        let dof = r.nees_dof as f64;
        let [rl, rh] = r.ratio_bounds_95;
        [
            (r.ratio[0], [rl, rh]),
            (r.ratio[1], [rl, rh]),
            (r.ratio[2], [rl, rh]),
            (
                r.mean_nees / dof,
                [r.nees_bounds_95[0] / dof, r.nees_bounds_95[1] / dof],
            ),
        ]
    }

    /// Where the caption, legend and panels ("rms": axis index 0…3 × arcsec; "consistency":
    /// index 0…4 × ratio) are; category i spans x ∈ [i, i + 1].
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// The category under the cursor; `None` outside the plots.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<SimulationReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let x = p.x.from_px(x_px);
        let r = self.r;
        let n = if p.id == "rms" { 3 } else { 4 };
        let i = (x.floor().max(0.0) as usize).min(n - 1);
        let c = Self::consistency(r)[i];
        Some(SimulationReadout {
            panel: p.id,
            category: if i < 3 { AXES[i].0 } else { "nees" },
            error_rms_arcsec: (i < 3).then(|| r.error_rms_arcsec[i]),
            covariance_sigma_arcsec: (i < 3).then(|| r.covariance_sigma_arcsec[i]),
            value: Some(c.0),
            bounds_95: Some(c.1),
        })
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let (fig, r) = (&self.fig, self.r);
        draw_under(root, fig)?;
        let pen = Pen {
            area: root,
            panel: fig.panel("rms"),
        };
        let w = BARS / 2.0;
        for (a, (_, colour)) in AXES.iter().enumerate() {
            let x0 = a as f64 + (1.0 - BARS) / 2.0;
            pen.rect(
                (x0, 0.0),
                (x0 + 0.9 * w, r.error_rms_arcsec[a]),
                colour.filled(),
            )?;
            pen.rect(
                (x0 + w, 0.0),
                (x0 + w + 0.9 * w, r.covariance_sigma_arcsec[a]),
                GREY.filled(),
            )?;
        }
        let pen = Pen {
            area: root,
            panel: fig.panel("consistency"),
        };
        pen.line([(0.0, 1.0), (4.0, 1.0)], GREY.stroke_width(1))?;
        for (i, (v, [lo, hi])) in Self::consistency(r).into_iter().enumerate() {
            let (x0, x1) = (i as f64 + (1.0 - BARS) / 2.0, i as f64 + (1.0 + BARS) / 2.0);
            for b in [lo, hi] {
                pen.dashed((x0, b), (x1, b), VERMILLION.stroke_width(2))?;
            }
            let colour = if i < 3 { AXES[i].1 } else { INK };
            pen.dots([(i as f64 + 0.5, v)], 5, colour.filled())?;
        }
        draw_over(root, fig)
    }
}

/// The chart's SVG.
pub fn simulation_chart_svg(r: &SimulationResult, size: ChartSize) -> Result<String, ChartError> {
    SimulationChart::new(r, size)?.svg()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn result() -> SimulationResult {
        SimulationResult {
            runs: 20,
            seed: 3,
            gyro_rate_hz: 10.0,
            gyro_samples_per_run: 864_000,
            updates_per_run: 114,
            ekf_states: 6,
            window_s: [21_600.0, 86_400.0],
            window_samples: 170,
            nees_dof: 6,
            mean_nees: 6.3,
            nees_bounds_95: [4.7, 7.5],
            fraction_nees_inside_95: 0.9,
            mean_ekf_nees: 6.1,
            error_rms_arcsec: [4.0, 8.0, 6.0],
            covariance_sigma_arcsec: [4.2, 7.6, 6.1],
            ekf_sigma_arcsec: [4.1, 7.7, 6.0],
            ratio: [4.0 / 4.2, 8.0 / 7.6, 6.0 / 6.1],
            ratio_bounds_95: [0.69, 1.28],
            bias_error_rms_deg_per_h: [0.001; 3],
            covariance_bias_sigma_deg_per_h: [0.001; 3],
            rejected_measurements: 0,
            first_run: Default::default(),
            notes: vec![],
        }
    }

    /// The chart of a result: its title gives runs, seed, rate and the NEES with its bounds;
    /// two panels; one bar per axis (the axis colour) of height RMS error and one grey of
    /// height σ; the pick names the category under the cursor with its figures (the ratio, or
    /// NEES / dof with the bounds over dof); a result with a non-finite figure is refused.
    #[test]
    fn bars_dots_and_pick() {
        let r = result();
        let c = SimulationChart::new(&r, ChartSize::new(900.0, 500.0).unwrap()).unwrap();
        let svg = c.svg().unwrap();
        assert!(svg.contains("Nonlinear truth + EKF, 20 runs (seed 3, gyro 10.0 Hz): mean NEES 6.30 in 4.70–7.50 (95 %)"));
        let ids: Vec<&str> = c.layout().panels.iter().map(|p| p.id).collect();
        assert_eq!(ids, ["rms", "consistency"]);
        let rms = c.layout().panel("rms").unwrap().clone();
        let (x, y) = rms.to_px(1.3, 1.0);
        let p = c.pick(x, y).unwrap();
        assert_eq!((p.panel, p.category), ("rms", "pitch"));
        assert_eq!(p.error_rms_arcsec, Some(8.0));
        assert_eq!(p.covariance_sigma_arcsec, Some(7.6));
        let cons = c.layout().panel("consistency").unwrap().clone();
        let (x, y) = cons.to_px(3.5, 1.0);
        let p = c.pick(x, y).unwrap();
        assert_eq!(p.category, "nees");
        assert!((p.value.unwrap() - 6.3 / 6.0).abs() < 1e-15);
        assert_eq!(p.bounds_95, Some([4.7 / 6.0, 7.5 / 6.0]));
        assert!(c.pick(1.0, 1.0).is_none());
        let mut bad = result();
        bad.mean_nees = f64::NAN;
        assert!(SimulationChart::new(&bad, ChartSize::new(900.0, 500.0).unwrap()).is_err());
    }
}
