//! A Monte-Carlo check of the covariance (spec §7): per update, the sample RMS attitude error
//! of the runs against the covariance σ for each axis (after the update), and the run-averaged
//! NEES against its 95 % χ² interval, two stacked panels sharing the time axis (hours).
//!
//! The covariance σ is drawn as a line per axis, the sample RMS as dots of the same colour: a
//! consistent filter puts the dots on the lines (within the sampling spread of N runs). The
//! NEES panel draws the pre- and post-update averages with the interval as dashed lines and the
//! expected value (the state dimension) as a grey line.

use crate::plot::{
    Area, BLUE, CAPTION_SIZE, DrawResult, FONT, GREEN, GREY, INK, LABEL_SIZE, Mark, ORANGE, PURPLE,
    VERMILLION, fmt_num, legend, render,
};
use crate::{ChartError, ChartSize};
use pads_core::error::ScenarioError;
use pads_core::montecarlo::MonteCarloResult;
use plotters::prelude::*;

const AXES: [(&str, RGBColor); 3] = [("roll", BLUE), ("pitch", GREEN), ("yaw", ORANGE)];

/// The Monte-Carlo chart of a result with at least one update.
pub fn montecarlo_chart_svg(r: &MonteCarloResult, size: ChartSize) -> Result<String, ChartError> {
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
    render(size, |root| draw(root, r))
}

/// Positive finite range of values, padded by a factor on the log axis.
fn log_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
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

fn draw(root: &Area<'_>, r: &MonteCarloResult) -> DrawResult {
    let (w, h) = root.dim_in_pixel();
    let (top, bottom) = root.split_vertically((h as f64 * 0.6) as u32);
    let hours = |t: f64| t / 3600.0;
    let t0 = hours(r.updates[0].t_s);
    let t1 = hours(r.updates[r.updates.len() - 1].t_s).max(t0 + 1e-3);
    let (lo, hi) = log_range(r.updates.iter().flat_map(|u| {
        u.covariance_post_sigma_arcsec
            .into_iter()
            .chain(u.sample_post_rms_arcsec)
    }));
    let title = format!(
        "Monte-Carlo, {} runs (seed {}): mean NEES {} (expected {}), {} % of updates inside the 95 % bound",
        r.runs,
        r.seed,
        fmt_num(r.mean_nees, 2),
        r.nees_dof,
        fmt_num(100.0 * r.fraction_post_nees_inside_95, 0),
    );
    let mut c = ChartBuilder::on(&top)
        .margin(10)
        .margin_top(30)
        .caption(title, (FONT, CAPTION_SIZE))
        .x_label_area_size(20)
        .y_label_area_size(56)
        .build_cartesian_2d(t0..t1, (lo..hi).log_scale())?;
    c.configure_mesh()
        .y_desc("after update, arcsec")
        .y_labels(6)
        .label_style((FONT, LABEL_SIZE))
        .y_label_formatter(&|v| fmt_num(*v, if *v < 1.0 { 2 } else { 1 }))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for (a, (_, colour)) in AXES.iter().enumerate() {
        c.draw_series(LineSeries::new(
            r.updates
                .iter()
                .map(|u| (hours(u.t_s), u.covariance_post_sigma_arcsec[a])),
            colour.stroke_width(1),
        ))?;
        c.draw_series(r.updates.iter().map(|u| {
            Circle::new(
                (hours(u.t_s), u.sample_post_rms_arcsec[a]),
                2,
                colour.filled(),
            )
        }))?;
    }
    let (tw, _) = top.dim_in_pixel();
    let mut entries: Vec<(String, Mark)> = AXES
        .iter()
        .map(|(n, c)| (format!("{n} σ"), Mark::Line(*c)))
        .collect();
    entries.push(("sample RMS (dots)".into(), Mark::Dot(INK)));
    legend(&top, tw as i32 - 12, 8, &entries)?;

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
    let mut n = ChartBuilder::on(&bottom)
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(56)
        .build_cartesian_2d(t0..t1, vmin.max(0.0)..vmax)?;
    n.configure_mesh()
        .x_desc("time, h")
        .y_desc("average NEES")
        .y_labels(5)
        .label_style((FONT, LABEL_SIZE))
        .y_label_formatter(&|v| fmt_num(*v, 1))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    let dof = r.nees_dof as f64;
    n.draw_series(std::iter::once(PathElement::new(
        vec![(t0, dof), (t1, dof)],
        GREY.stroke_width(1),
    )))?;
    let segments = 60;
    for bound in [nlo, nhi] {
        n.draw_series((0..segments).step_by(2).map(|k| {
            let a = t0 + (t1 - t0) * k as f64 / segments as f64;
            let b = t0 + (t1 - t0) * (k + 1) as f64 / segments as f64;
            PathElement::new(vec![(a, bound), (b, bound)], VERMILLION.stroke_width(2))
        }))?;
    }
    n.draw_series(LineSeries::new(
        r.updates.iter().map(|u| (hours(u.t_s), u.nees_pre)),
        PURPLE.stroke_width(1),
    ))?;
    n.draw_series(LineSeries::new(
        r.updates.iter().map(|u| (hours(u.t_s), u.nees_post)),
        INK.stroke_width(1),
    ))?;
    let (bw, _) = bottom.dim_in_pixel();
    legend(
        &bottom,
        bw as i32 - 12,
        4,
        &[
            ("NEES before update".into(), Mark::Line(PURPLE)),
            ("after".into(), Mark::Line(INK)),
            (
                format!(
                    "95 % bound {}–{} (χ², {} dof × {} runs)",
                    fmt_num(nlo, 2),
                    fmt_num(nhi, 2),
                    r.nees_dof,
                    r.runs
                ),
                Mark::Dashed(VERMILLION),
            ),
        ],
    )?;
    let _ = w;
    Ok(())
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
}
