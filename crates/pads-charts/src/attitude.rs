//! Attitude σ per axis and RSS over time, with the update instants (report Fig. 3-5), and the
//! gyro-bias σ per axis (spec §5).
//!
//! The chart draws the σ(t) history it is given — normally the dense history of a covariance
//! run, whose saw-tooth between sightings is the propagated variance — on a logarithmic σ axis,
//! with time in hours. Update instants are ticks along the bottom; the goal (when given) is a
//! dashed line; the settling time (start of the performance window) is a vertical line.

use crate::plot::{
    Area, BLUE, CAPTION_SIZE, DrawResult, FONT, GREEN, INK, LABEL_SIZE, Mark, ORANGE, VERMILLION,
    fmt_num, legend, render,
};
use crate::{ChartError, ChartSize};
use pads_core::ResolvedScenario;
use pads_core::covariance::CovarianceResult;
use pads_core::error::ScenarioError;
use pads_core::fidelity::Fidelity;
use plotters::prelude::*;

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

/// Positive finite range of some series, padded by a factor on the log axis.
fn log_range<'a>(series: impl Iterator<Item = &'a [f64]>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for s in series {
        for &v in s {
            if v.is_finite() && v > 0.0 {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if !lo.is_finite() || hi <= 0.0 {
        return (0.1, 10.0);
    }
    (lo / 1.3, (hi * 1.3).max(lo * 2.0))
}

/// The chart of a covariance run: its dense σ(t) history (RSS of the three axes per sample),
/// the update instants, the post-update bias σ, the scenario's budget goal and settling time.
pub fn covariance_history_svg(
    scenario: &ResolvedScenario,
    c: &CovarianceResult,
    size: ChartSize,
) -> Result<String, ChartError> {
    let Some(dense) = c.dense.as_ref() else {
        return Err(ChartError::Data(ScenarioError::new(
            "dense",
            "none",
            "a covariance run with a dense history",
            "nothing to chart",
        )));
    };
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
    let title = format!(
        "Attitude 1σ ({}) — mean after {} h: roll {}″, pitch {}″, yaw {}″; final bias {} °/h",
        match c.fidelity {
            Fidelity::Corrected => "corrected",
            Fidelity::Seed1974 => "1974 arithmetic",
        },
        fmt_num(scenario.filter.settle_s / 3600.0, 1),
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
    attitude_history_svg(
        &AttitudeHistory {
            t_s: &dense.t_s,
            sigma_arcsec: [&roll, &pitch, &yaw],
            rss_arcsec: &rss,
            bias_t_s: &updates,
            bias_sigma_deg_per_h: [&b0, &b1, &b2],
            update_t_s: &updates,
            goal_arcsec: Some(scenario.budget.goal_arcsec),
            settle_s: Some(scenario.filter.settle_s),
            title: &title,
        },
        size,
    )
}

/// The attitude-history chart.
pub fn attitude_history_svg(
    h: &AttitudeHistory<'_>,
    size: ChartSize,
) -> Result<String, ChartError> {
    check(h)?;
    render(size, |root| draw(root, h))
}

const AXES: [(&str, RGBColor); 3] = [("roll", BLUE), ("pitch", GREEN), ("yaw", ORANGE)];

fn draw(root: &Area<'_>, h: &AttitudeHistory<'_>) -> DrawResult {
    let has_bias = h.bias_t_s.len() >= 2;
    let (_, height) = root.dim_in_pixel();
    let (top, bottom) = if has_bias {
        let (a, b) = root.split_vertically((height as f64 * 0.66) as u32);
        (a, Some(b))
    } else {
        (root.clone(), None)
    };
    let hours = |t: f64| t / 3600.0;
    let t_end = hours(*h.t_s.last().unwrap_or(&1.0)).max(1e-6);
    let t0 = hours(h.t_s[0]);
    let (mut lo, mut hi) = log_range(h.sigma_arcsec.iter().copied().chain([h.rss_arcsec]));
    if let Some(g) = h.goal_arcsec {
        lo = lo.min(g / 1.3);
        hi = hi.max(g * 1.3);
    }
    let mut chart = ChartBuilder::on(&top)
        .margin(10)
        .margin_top(30)
        .caption(h.title, (FONT, CAPTION_SIZE))
        .x_label_area_size(if has_bias { 20 } else { 36 })
        .y_label_area_size(56)
        .build_cartesian_2d(t0..t_end, (lo..hi).log_scale())?;
    chart
        .configure_mesh()
        .y_desc("attitude 1σ, arcsec")
        .y_labels(6)
        .x_desc(if has_bias { "" } else { "time, h" })
        .label_style((FONT, LABEL_SIZE))
        .y_label_formatter(&|v| fmt_num(*v, if *v < 1.0 { 2 } else { 1 }))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    if let Some(settle) = h.settle_s {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(hours(settle), lo), (hours(settle), hi)],
            INK.mix(0.4).stroke_width(1),
        )))?;
    }
    // Update ticks along the bottom (a short segment each, at 1/40 of the log span).
    let tick_top = lo * (hi / lo).powf(1.0 / 40.0);
    chart.draw_series(
        h.update_t_s
            .iter()
            .map(|&t| PathElement::new(vec![(hours(t), lo), (hours(t), tick_top)], INK.mix(0.6))),
    )?;
    if let Some(g) = h.goal_arcsec {
        let n = 60;
        chart.draw_series((0..n).step_by(2).map(|k| {
            let a = t0 + (t_end - t0) * k as f64 / n as f64;
            let b = t0 + (t_end - t0) * (k + 1) as f64 / n as f64;
            PathElement::new(vec![(a, g), (b, g)], VERMILLION.stroke_width(2))
        }))?;
    }
    for (s, (_, c)) in h.sigma_arcsec.iter().zip(AXES) {
        chart.draw_series(LineSeries::new(
            h.t_s.iter().zip(s.iter()).map(|(&t, &v)| (hours(t), v)),
            c.stroke_width(1),
        ))?;
    }
    chart.draw_series(LineSeries::new(
        h.t_s.iter().zip(h.rss_arcsec).map(|(&t, &v)| (hours(t), v)),
        INK.stroke_width(2),
    ))?;
    let (w, _) = top.dim_in_pixel();
    let mut entries: Vec<(String, Mark)> = AXES
        .iter()
        .map(|(n, c)| (n.to_string(), Mark::Line(*c)))
        .collect();
    entries.push(("RSS".into(), Mark::Line(INK)));
    if let Some(g) = h.goal_arcsec {
        entries.push((format!("goal {}″", fmt_num(g, 1)), Mark::Dashed(VERMILLION)));
    }
    legend(&top, w as i32 - 12, 8, &entries)?;

    if let Some(bottom) = bottom {
        let (blo, bhi) = log_range(h.bias_sigma_deg_per_h.iter().copied());
        let mut b = ChartBuilder::on(&bottom)
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(t0..t_end, (blo..bhi).log_scale())?;
        b.configure_mesh()
            .x_desc("time, h")
            .y_desc("bias 1σ, deg/h")
            .y_labels(4)
            .label_style((FONT, LABEL_SIZE))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (s, (_, c)) in h.bias_sigma_deg_per_h.iter().zip(AXES) {
            b.draw_series(LineSeries::new(
                h.bias_t_s
                    .iter()
                    .zip(s.iter())
                    .map(|(&t, &v)| (hours(t), v)),
                c.stroke_width(1),
            ))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Synthetic saw-tooth history: the chart names its title, draws one polyline per axis plus
    /// RSS (and three bias lines), one tick per update, and rejects histories of unequal length.
    #[test]
    fn draws_every_series_and_checks_lengths() {
        let t: Vec<f64> = (0..=100).map(|k| k as f64 * 864.0).collect();
        let s: Vec<f64> = t.iter().map(|t| 2.0 + (t % 3000.0) / 1000.0).collect();
        let rss: Vec<f64> = s.iter().map(|v| v * 3f64.sqrt()).collect();
        let b: Vec<f64> = t.iter().map(|t| 0.05 / (1.0 + t / 3600.0)).collect();
        let updates: Vec<f64> = (0..29).map(|k| k as f64 * 3000.0).collect();
        let h = AttitudeHistory {
            t_s: &t,
            sigma_arcsec: [&s, &s, &s],
            rss_arcsec: &rss,
            bias_t_s: &t,
            bias_sigma_deg_per_h: [&b, &b, &b],
            update_t_s: &updates,
            goal_arcsec: Some(3.6),
            settle_s: Some(21_600.0),
            title: "test history",
        };
        let svg = attitude_history_svg(&h, ChartSize::new(900.0, 500.0).unwrap()).unwrap();
        assert!(svg.contains("test history"));
        assert!(svg.contains("goal 3.6″"));
        // Roll (blue), pitch (green), yaw (orange): one attitude and one bias line each; the RSS
        // line and its legend swatch are the only 2-px dark ones (legend swatches are 2 px).
        for colour in ["#0072B2", "#009E73", "#E69F00"] {
            let line = format!(r#"stroke="{colour}" stroke-width="1" points"#);
            assert_eq!(svg.matches(&line).count(), 2, "{colour}");
        }
        assert_eq!(
            svg.matches(r##"stroke="#282828" stroke-width="2" points"##)
                .count(),
            2
        );
        let short = AttitudeHistory {
            rss_arcsec: &rss[..10],
            ..h
        };
        let e = attitude_history_svg(&short, ChartSize::new(900.0, 500.0).unwrap()).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "rss_arcsec");
    }
}
