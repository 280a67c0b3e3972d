//! The in-flight calibration filter's σ(t) (spec: calibration): three stacked panels sharing
//! the time axis (hours), log scale — the gyro scale factors (ppm), the six gyro misalignments
//! and the three tracker misalignments (arcsec). Each manoeuvre is marked by a grey line at
//! its start in every panel: a manoeuvre about an axis makes that axis's scale factor and the
//! misalignments coupling its rate into the other two gyros drop; the tracker misalignment
//! stays at its prior.

use crate::layout::{AxisSpec, Block, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, layout};
use crate::montecarlo::log_range;
use crate::plot::{
    Area, BLUE, DrawResult, GREEN, GREY, Mark, ORANGE, PURPLE, Pen, SKY, VERMILLION, draw_over,
    draw_under, render_figure,
};
use crate::{ChartError, ChartSize};
use pads_core::calibration::{CalibrationResult, CalibrationSample};
use pads_core::error::ScenarioError;
use plotters::prelude::*;

const AXES3: [(&str, RGBColor); 3] = [("roll", BLUE), ("pitch", GREEN), ("yaw", ORANGE)];
const MIS: [(&str, RGBColor); 6] = [
    ("M12", BLUE),
    ("M13", SKY),
    ("M21", GREEN),
    ("M23", VERMILLION),
    ("M31", ORANGE),
    ("M32", PURPLE),
];

fn row(panel: PanelSpec, weight: f64) -> Block {
    Block::Row(RowSpec {
        panels: vec![panel],
        weight,
        min_plot_h: 80,
        plot_aspect: None,
    })
}

fn spec(
    caption: String,
    x: (f64, f64),
    sf: (f64, f64),
    mis: (f64, f64),
    tracker: (f64, f64),
) -> FigureSpec {
    let legend3 = |what: &str| -> Vec<LegendEntry> {
        AXES3
            .iter()
            .map(|(n, c)| LegendEntry::new(format!("{what} {n}"), Mark::Line(*c)))
            .collect()
    };
    let mut top = PanelSpec::new(
        "scale_factor",
        AxisSpec::linear(x.0, x.1),
        AxisSpec::log(sf.0, sf.1),
        "",
        "σ, ppm",
    );
    top.x_labels = false;
    let mut mid = PanelSpec::new(
        "misalignment",
        AxisSpec::linear(x.0, x.1),
        AxisSpec::log(mis.0, mis.1),
        "",
        "σ, arcsec",
    );
    mid.x_labels = false;
    let bottom = PanelSpec::new(
        "tracker",
        AxisSpec::linear(x.0, x.1),
        AxisSpec::log(tracker.0, tracker.1),
        "time, h",
        "σ, arcsec",
    );
    let mut sf_legend = legend3("scale factor");
    sf_legend.push(LegendEntry::new("manoeuvre start", Mark::Line(GREY)));
    FigureSpec {
        caption,
        blocks: vec![
            Block::Legend(sf_legend),
            row(top, 0.34),
            Block::Legend(
                MIS.iter()
                    .map(|(n, c)| LegendEntry::new(format!("misalignment {n}"), Mark::Line(*c)))
                    .collect(),
            ),
            row(mid, 0.36),
            Block::Legend(legend3("tracker")),
            row(bottom, 0.30),
        ],
    }
}

fn caption(r: &CalibrationResult) -> String {
    format!(
        "In-flight calibration: σ of the calibration states, {} manoeuvre(s), information rank {} of 18",
        r.config.maneuvers.len(),
        r.information.rank
    )
}

/// The calibration chart, laid out.
pub struct CalibrationChart<'a> {
    r: &'a CalibrationResult,
    fig: Figure,
}

impl<'a> CalibrationChart<'a> {
    /// The chart of a result with at least one history sample.
    pub fn new(r: &'a CalibrationResult, size: ChartSize) -> Result<Self, ChartError> {
        let finite = |s: &CalibrationSample| {
            s.t_s.is_finite()
                && s.scale_factor_sigma_ppm
                    .iter()
                    .chain(&s.misalignment_sigma_arcsec)
                    .chain(&s.tracker_misalignment_sigma_arcsec)
                    .all(|v| v.is_finite())
        };
        if r.history.is_empty() || !r.history.iter().all(finite) {
            return Err(ChartError::Data(ScenarioError::new(
                "history",
                format!("{} samples", r.history.len()),
                "at least 1 sample with finite values",
                "nothing to chart",
            )));
        }
        let h = |t: f64| t / 3600.0;
        let t0 = h(r.history[0].t_s);
        let t1 = h(r.history[r.history.len() - 1].t_s).max(t0 + 1e-3);
        let sf = log_range(r.history.iter().flat_map(|s| s.scale_factor_sigma_ppm));
        let mis = log_range(r.history.iter().flat_map(|s| s.misalignment_sigma_arcsec));
        let tr = log_range(
            r.history
                .iter()
                .flat_map(|s| s.tracker_misalignment_sigma_arcsec),
        );
        let spec = spec(caption(r), (t0, t1), sf, mis, tr);
        Ok(Self {
            r,
            fig: layout(&spec, size.width_px, size.height_px),
        })
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let (fig, r) = (&self.fig, self.r);
        draw_under(root, fig)?;
        let h = |t: f64| t / 3600.0;
        // Log axes: only positive values are drawn (a state with zero prior and walk has σ 0).
        let series = |pen: &Pen<'_, '_>, f: &dyn Fn(&CalibrationSample) -> f64, c: RGBColor| {
            pen.line(
                r.history
                    .iter()
                    .map(|s| (h(s.t_s), f(s)))
                    .filter(|&(_, v)| v > 0.0),
                c.stroke_width(1),
            )
        };
        for id in ["scale_factor", "misalignment", "tracker"] {
            let panel = fig.panel(id);
            let pen = Pen { area: root, panel };
            for m in &r.config.maneuvers {
                let t = h(m.start_s);
                pen.line([(t, panel.y.lo), (t, panel.y.hi)], GREY.stroke_width(1))?;
            }
            match id {
                "scale_factor" => {
                    for (a, (_, c)) in AXES3.iter().enumerate() {
                        series(&pen, &|s| s.scale_factor_sigma_ppm[a], *c)?;
                    }
                }
                "misalignment" => {
                    for (k, (_, c)) in MIS.iter().enumerate() {
                        series(&pen, &|s| s.misalignment_sigma_arcsec[k], *c)?;
                    }
                }
                _ => {
                    for (a, (_, c)) in AXES3.iter().enumerate() {
                        series(&pen, &|s| s.tracker_misalignment_sigma_arcsec[a], *c)?;
                    }
                }
            }
        }
        draw_over(root, fig)
    }
}

/// The calibration chart of a result with at least one history sample.
pub fn calibration_chart_svg(r: &CalibrationResult, size: ChartSize) -> Result<String, ChartError> {
    CalibrationChart::new(r, size)?.svg()
}
