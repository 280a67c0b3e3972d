//! The gyro's integrated-angle error σ_θ(t) and its Allan deviation σ_A(τ) (report Fig. 3-3,
//! spec §4), log–log, side by side.
//!
//! The chart draws the curves it is given (normally the core gyro model's σ_θ(t) =
//! √(σ_sg² + σ_v² t + σ_b² t² + σ_u² t³/3) and σ_A(τ) = √(σ_v²/τ + σ_u² τ/3) for one or several
//! gyros), each with its label. Charts narrower than [`SIDE_BY_SIDE_MIN_WIDTH_PX`] stack the
//! panels. [`GyroChart`] gives the layout and picks τ and σ at the cursor.

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, layout,
};
use crate::overlay::{check_count, colour, dashed_entries, dashed_line};
use crate::pick::interpolate;
use crate::plot::{
    Area, BLUE, DrawResult, GREEN, Mark, ORANGE, PURPLE, Pen, VERMILLION, draw_over, draw_under,
    render_figure,
};
use crate::{ChartError, ChartSize};
use pads_core::error::ScenarioError;
use pads_core::gyro::GyroModel;
use plotters::prelude::*;
use serde::Serialize;

/// One curve.
#[derive(Debug, Clone, Copy)]
pub struct Curve<'a> {
    /// Legend label.
    pub label: &'a str,
    /// Abscissae (t or τ), s, positive.
    pub x_s: &'a [f64],
    /// Ordinates, positive.
    pub y: &'a [f64],
}

/// The two panels' curves.
#[derive(Debug, Clone, Copy)]
pub struct GyroCurves<'a> {
    /// σ_θ(t), arcsec, against sampling time t, s.
    pub sigma_theta_arcsec: &'a [Curve<'a>],
    /// Allan deviation, deg/h, against averaging time τ, s.
    pub allan_deg_per_h: &'a [Curve<'a>],
    /// Caption.
    pub title: &'a str,
}

const COLOURS: [RGBColor; 5] = [BLUE, VERMILLION, GREEN, ORANGE, PURPLE];

/// Charts at least this wide put the two panels side by side; narrower ones stack them.
pub const SIDE_BY_SIDE_MIN_WIDTH_PX: i32 = 660;

fn check(curves: &[Curve<'_>], panel: &str) -> Result<(), ChartError> {
    for (i, c) in curves.iter().enumerate() {
        let ok = c.x_s.len() == c.y.len()
            && c.x_s.len() >= 2
            && c.x_s.iter().chain(c.y).all(|v| v.is_finite() && *v > 0.0);
        if !ok {
            return Err(ChartError::Data(ScenarioError::new(
                format!("{panel}[{i}]"),
                format!("{} x, {} y", c.x_s.len(), c.y.len()),
                "equal lengths ≥ 2, positive finite values (log–log axes)",
                "curve cannot be drawn",
            )));
        }
    }
    Ok(())
}

/// Sampling times of [`gyro_model_svg`]: 1 s to 10⁵ s (report Fig. 3-3 spans 1–10⁴ s).
pub const MODEL_CURVE_T_S: (f64, f64) = (1.0, 1e5);
/// Points of each curve of [`gyro_model_svg`].
pub const MODEL_CURVE_POINTS: usize = 121;

/// A curve's value under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CurveValue {
    /// The curve's label.
    pub label: String,
    /// Its value at the cursor's abscissa (interpolated as drawn, in log–log), `None` outside
    /// the curve.
    pub value: Option<f64>,
}

/// What the gyro chart shows under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct GyroReadout {
    /// "sigma_theta" (σ_θ, arcsec, against t) or "allan" (Allan deviation, deg/h, against τ).
    pub panel: &'static str,
    /// t or τ at the cursor, s.
    pub x_s: f64,
    /// Each curve's value there.
    pub curves: Vec<CurveValue>,
}

#[derive(Debug, Clone)]
struct OwnedCurve {
    label: String,
    x_s: Vec<f64>,
    y: Vec<f64>,
}

/// The gyro chart, laid out.
pub struct GyroChart {
    theta: Vec<OwnedCurve>,
    allan: Vec<OwnedCurve>,
    /// Pinned designs' curves (σ_θ, Allan), drawn dashed.
    overlays: Vec<(OwnedCurve, OwnedCurve)>,
    fig: Figure,
}

/// A pinned design's gyro drawn over the gyro chart: its label and its gyro model.
#[derive(Debug, Clone, Copy)]
pub struct GyroOverlay<'a> {
    /// The pinned design's label.
    pub label: &'a str,
    /// Its gyro model.
    pub model: &'a GyroModel,
}

/// Range of a panel's curves: (x range, padded y range).
fn ranges(curves: &[(&[f64], &[f64])]) -> ((f64, f64), (f64, f64)) {
    let range = |values: &mut dyn Iterator<Item = f64>| {
        let (lo, hi) = values.fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
        if lo.is_finite() && hi > lo {
            (lo, hi)
        } else {
            (1.0, 10.0)
        }
    };
    let x = range(&mut curves.iter().flat_map(|c| c.0.iter().copied()));
    let y = range(&mut curves.iter().flat_map(|c| c.1.iter().copied()));
    (x, (y.0 / 1.2, y.1 * 1.2))
}

fn spec(
    title: &str,
    labels: Vec<String>,
    overlay_labels: &[&str],
    theta: ((f64, f64), (f64, f64)),
    allan: ((f64, f64), (f64, f64)),
    width_px: i32,
) -> FigureSpec {
    let mut entries: Vec<LegendEntry> = labels
        .into_iter()
        .zip(COLOURS.iter().cycle())
        .map(|(l, c)| LegendEntry::new(l, Mark::Line(*c)))
        .collect();
    entries.extend(dashed_entries(overlay_labels.iter().copied(), ""));
    let left = PanelSpec::new(
        "sigma_theta",
        AxisSpec::log(theta.0.0, theta.0.1),
        AxisSpec::log(theta.1.0, theta.1.1),
        "sampling time t, s",
        "σ_θ, arcsec",
    );
    let right = PanelSpec::new(
        "allan",
        AxisSpec::log(allan.0.0, allan.0.1),
        AxisSpec::log(allan.1.0, allan.1.1),
        "averaging time τ, s",
        "Allan deviation, deg/h",
    );
    let row = |panels: Vec<PanelSpec>| {
        Block::Row(RowSpec {
            panels,
            weight: 1.0,
            min_plot_h: 150,
            plot_aspect: None,
        })
    };
    let mut blocks = vec![Block::Legend(entries)];
    if width_px >= SIDE_BY_SIDE_MIN_WIDTH_PX {
        blocks.push(row(vec![left, right]));
    } else {
        blocks.push(row(vec![left]));
        blocks.push(row(vec![right]));
    }
    FigureSpec {
        caption: title.to_string(),
        blocks,
    }
}

/// The layout of a typical gyro chart, for sizing.
pub(crate) fn sample_spec(width_px: i32) -> FigureSpec {
    spec(
        "Gyro: integrated-angle error σ_θ(t) and Allan deviation (report Fig. 3-3)",
        vec!["σ_v 0.05 ″/√s, σ_u 1.600e-5 ″/s^1.5".into()],
        &[],
        ((1.0, 1e5), (0.04, 3000.0)),
        ((1.0, 1e5), (0.002, 0.06)),
        width_px,
    )
}

impl GyroChart {
    /// The chart of the curves at `size`.
    pub fn new(g: &GyroCurves<'_>, size: ChartSize) -> Result<Self, ChartError> {
        Self::with_overlays(g, &[], size)
    }

    /// The chart of the curves with pinned designs' curves (label, σ_θ curve, Allan curve)
    /// drawn dashed over them (at most [`crate::overlay::MAX_OVERLAYS`]); none: [`Self::new`].
    pub fn with_overlays(
        g: &GyroCurves<'_>,
        overlays: &[(Curve<'_>, Curve<'_>)],
        size: ChartSize,
    ) -> Result<Self, ChartError> {
        check_count(overlays.len())?;
        let theta_o: Vec<Curve<'_>> = overlays.iter().map(|o| o.0).collect();
        let allan_o: Vec<Curve<'_>> = overlays.iter().map(|o| o.1).collect();
        check(&theta_o, "overlays.sigma_theta_arcsec")?;
        check(&allan_o, "overlays.allan_deg_per_h")?;
        check(g.sigma_theta_arcsec, "sigma_theta_arcsec")?;
        check(g.allan_deg_per_h, "allan_deg_per_h")?;
        let own = |c: &[Curve<'_>]| -> Vec<OwnedCurve> {
            c.iter()
                .map(|c| OwnedCurve {
                    label: c.label.to_string(),
                    x_s: c.x_s.to_vec(),
                    y: c.y.to_vec(),
                })
                .collect()
        };
        let (theta, allan) = (own(g.sigma_theta_arcsec), own(g.allan_deg_per_h));
        let overlays: Vec<(OwnedCurve, OwnedCurve)> =
            own(&theta_o).into_iter().zip(own(&allan_o)).collect();
        fn pairs<'c>(c: impl Iterator<Item = &'c OwnedCurve>) -> ((f64, f64), (f64, f64)) {
            ranges(
                &c.map(|c| (c.x_s.as_slice(), c.y.as_slice()))
                    .collect::<Vec<_>>(),
            )
        }
        // One legend entry per curve index (both panels draw curve i in colour i); a label that
        // differs between the panels gets its own entry.
        let mut labels: Vec<String> = Vec::new();
        for i in 0..theta.len().max(allan.len()) {
            for c in [theta.get(i), allan.get(i)].into_iter().flatten() {
                if labels.last() != Some(&c.label) {
                    labels.push(c.label.clone());
                }
            }
        }
        let overlay_labels: Vec<&str> = overlays.iter().map(|o| o.0.label.as_str()).collect();
        let spec = spec(
            g.title,
            labels,
            &overlay_labels,
            pairs(theta.iter().chain(overlays.iter().map(|o| &o.0))),
            pairs(allan.iter().chain(overlays.iter().map(|o| &o.1))),
            size.width_px as i32,
        );
        let fig = layout(&spec, size.width_px, size.height_px);
        Ok(Self {
            theta,
            allan,
            overlays,
            fig,
        })
    }

    /// Where the caption, legend and panels ("sigma_theta", "allan"; log–log) are.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// t (or τ) at the cursor and each curve's value there; `None` outside the plots.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<GyroReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let x_s = p.x.from_px(x_px);
        let curves = if p.id == "allan" {
            &self.allan
        } else {
            &self.theta
        };
        Some(GyroReadout {
            panel: p.id,
            x_s,
            curves: curves
                .iter()
                .map(|c| {
                    let ln_x: Vec<f64> = c.x_s.iter().map(|v| v.ln()).collect();
                    CurveValue {
                        label: c.label.clone(),
                        value: interpolate(&ln_x, &c.y, x_s.ln(), true),
                    }
                })
                .collect(),
        })
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let fig = &self.fig;
        draw_under(root, fig)?;
        for (id, curves) in [("sigma_theta", &self.theta), ("allan", &self.allan)] {
            let pen = Pen {
                area: root,
                panel: fig.panel(id),
            };
            for (i, o) in self.overlays.iter().enumerate() {
                let c = if id == "allan" { &o.1 } else { &o.0 };
                dashed_line(
                    &pen,
                    c.x_s.iter().copied().zip(c.y.iter().copied()),
                    colour(i).stroke_width(2),
                )?;
            }
            for (c, colour) in curves.iter().zip(COLOURS.iter().cycle()) {
                pen.line(
                    c.x_s.iter().copied().zip(c.y.iter().copied()),
                    colour.stroke_width(2),
                )?;
            }
        }
        draw_over(root, fig)
    }
}

/// The chart of one gyro model: σ_θ(t) without initial bias uncertainty (as report Fig. 3-3)
/// and the Allan deviation, from the core's model curves.
pub fn gyro_model_chart(g: &GyroModel, size: ChartSize) -> Result<GyroChart, ChartError> {
    gyro_model_chart_with_overlays(g, &[], size)
}

/// A gyro model's σ_θ(t) and Allan deviation curves, as [`gyro_model_chart`] draws them.
fn model_curves(g: &GyroModel) -> Result<pads_core::gyro::GyroCurves, ChartError> {
    g.curves(
        MODEL_CURVE_T_S.0,
        MODEL_CURVE_T_S.1,
        MODEL_CURVE_POINTS,
        0.0,
    )
    .map_err(ChartError::Data)
}

/// [`gyro_model_chart`] with pinned designs' gyro models (their curves dashed, labelled with
/// the pinned design's label) over it.
pub fn gyro_model_chart_with_overlays(
    g: &GyroModel,
    overlays: &[GyroOverlay<'_>],
    size: ChartSize,
) -> Result<GyroChart, ChartError> {
    check_count(overlays.len())?;
    let curves = model_curves(g)?;
    let pinned = overlays
        .iter()
        .map(|o| model_curves(o.model))
        .collect::<Result<Vec<_>, _>>()?;
    let pinned_curves: Vec<(Curve<'_>, Curve<'_>)> = overlays
        .iter()
        .zip(&pinned)
        .map(|(o, c)| {
            (
                Curve {
                    label: o.label,
                    x_s: &c.t_s,
                    y: &c.sigma_theta_arcsec,
                },
                Curve {
                    label: o.label,
                    x_s: &c.t_s,
                    y: &c.allan_deviation_arcsec_per_s,
                },
            )
        })
        .collect();
    let label = format!(
        "σ_v {} ″/√s, σ_u {:.3e} ″/s^1.5",
        g.sigma_v_arcsec_per_sqrt_s, g.sigma_u_arcsec_per_s3_2
    );
    let theta = [Curve {
        label: &label,
        x_s: &curves.t_s,
        y: &curves.sigma_theta_arcsec,
    }];
    let allan = [Curve {
        label: &label,
        x_s: &curves.t_s,
        y: &curves.allan_deviation_arcsec_per_s,
    }];
    GyroChart::with_overlays(
        &GyroCurves {
            sigma_theta_arcsec: &theta,
            allan_deg_per_h: &allan,
            title: "Gyro: integrated-angle error σ_θ(t) and Allan deviation (report Fig. 3-3)",
        },
        &pinned_curves,
        size,
    )
}

/// The SVG of [`gyro_model_chart_with_overlays`].
pub fn gyro_model_overlay_svg(
    g: &GyroModel,
    overlays: &[GyroOverlay<'_>],
    size: ChartSize,
) -> Result<String, ChartError> {
    gyro_model_chart_with_overlays(g, overlays, size)?.svg()
}

/// The SVG of [`gyro_model_chart`].
pub fn gyro_model_svg(g: &GyroModel, size: ChartSize) -> Result<String, ChartError> {
    gyro_model_chart(g, size)?.svg()
}

/// The gyro chart.
pub fn gyro_curve_svg(g: &GyroCurves<'_>, size: ChartSize) -> Result<String, ChartError> {
    GyroChart::new(g, size)?.svg()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Curves of the spec §4 model for the report's Fig. 3-3 fit (σ_v = 0.05, σ_u = 1.6e-5):
    /// both panels are drawn with their labels; a non-positive value is refused (log axes).
    #[test]
    fn draws_both_panels_and_refuses_non_positive_values() {
        let t: Vec<f64> = (0..50).map(|k| 10f64.powf(k as f64 / 10.0)).collect();
        let sig: Vec<f64> = t
            .iter()
            .map(|t| (0.05f64.powi(2) * t + 1.6e-5f64.powi(2) * t.powi(3) / 3.0).sqrt())
            .collect();
        let allan: Vec<f64> = t
            .iter()
            .map(|t| (0.05f64.powi(2) / t + 1.6e-5f64.powi(2) * t / 3.0).sqrt())
            .collect();
        let a = [Curve {
            label: "Fig. 3-3 fit",
            x_s: &t,
            y: &sig,
        }];
        let b = [Curve {
            label: "Fig. 3-3 fit",
            x_s: &t,
            y: &allan,
        }];
        let g = GyroCurves {
            sigma_theta_arcsec: &a,
            allan_deg_per_h: &b,
            title: "gyro test",
        };
        let svg = gyro_curve_svg(&g, ChartSize::new(900.0, 400.0).unwrap()).unwrap();
        assert!(svg.contains("gyro test"));
        // One legend entry for the curve both panels draw.
        assert_eq!(svg.matches("Fig. 3-3 fit").count(), 1);
        let mut bad = allan.clone();
        bad[3] = 0.0;
        let b = [Curve {
            label: "x",
            x_s: &t,
            y: &bad,
        }];
        let g = GyroCurves {
            allan_deg_per_h: &b,
            ..g
        };
        let e = gyro_curve_svg(&g, ChartSize::new(900.0, 400.0).unwrap()).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "allan_deg_per_h[0]");
    }

    /// A gyro without angle noise (σ_v = 0.05 ″/√s, σ_u = 1.6e-5 ″/s^1.5): on the Allan
    /// panel, the pick at the pixel of τ = 100 s (a sample of the log grid, 24 per decade) gives
    /// τ = 100 s and σ_A = √(σ_v²/τ + σ_u²τ/3) to 1e-9; at τ = 150 s (between samples, a chord
    /// of the log–log curve 0.04 decade long) to 1e-3 relative. Outside the plots: nothing.
    #[test]
    fn pick_reads_tau_and_sigma() {
        let g = GyroModel {
            sigma_v_arcsec_per_sqrt_s: 0.05,
            sigma_u_arcsec_per_s3_2: 1.6e-5,
            angle_white_noise_arcsec: 0.0,
            quantization_arcsec: 0.0,
        };
        let chart = gyro_model_chart(&g, ChartSize::new(800.0, 340.0).unwrap()).unwrap();
        let p = chart.layout().panel("allan").unwrap().clone();
        let y = (p.plot_px.top + p.plot_px.bottom()) as f64 / 2.0;
        for (tau, tol) in [(100.0, 1e-9), (150.0, 1e-3)] {
            let r = chart.pick(p.x.to_px(tau), y).unwrap();
            assert_eq!(r.panel, "allan");
            assert!((r.x_s / tau - 1.0).abs() < 1e-9);
            let expected = (0.05f64.powi(2) / tau + 1.6e-5f64.powi(2) * tau / 3.0).sqrt();
            let v = r.curves[0].value.unwrap();
            assert!((v / expected - 1.0).abs() < tol, "{tau}: {v} {expected}");
        }
        let left = chart.layout().panel("sigma_theta").unwrap();
        let r = chart.pick(left.x.to_px(10.0), y).unwrap();
        assert_eq!(r.panel, "sigma_theta");
        assert!(chart.pick(1.0, 1.0).is_none());
    }
}
